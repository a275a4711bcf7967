// window/app.hpp: the editor's window (issue 5): `sketchform` and `sketchform FILE` open it.
//
// Who may include: editor/ (main.cpp). The one entry point into GLFW, ImGui and the swapchain.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace sf::editor {

struct EditorOptions {
    // The project to open. A file that does not exist yet is a new, empty project that Save writes
    // there. Empty: the default scene, opened as an untitled copy (Save asks where to write it, so
    // the shipped example is never overwritten).
    std::filesystem::path file;
    std::filesystem::path defaultScene;  // what an empty `file` opens
    std::uint32_t width = 1600;          // the window, in screen coordinates
    std::uint32_t height = 900;
    std::string device;  // --device: part of a Vulkan device's name; empty: the renderer's choice
    // --regen: "auto", "cpu" or "gpu", over the vertex-pass preference for this run; empty: the
    // preference. "gpu" on a device that cannot run the GPU vertex pass stops the editor saying why;
    // the preference asking for it falls back to the CPU path with a message instead.
    std::string regen;
    bool play = false;           // --play: start playing the timeline
    std::optional<float> frame;  // --frame N: the frame shown at the start (default: the timeline's start)
    // --benchmark N: draw N frames as fast as they come (no waiting for events, no autosave, no
    // dialogs; every frame presented, even one identical to the last, which the editor otherwise skips),
    // then print the frame time split (median and 95th percentile of UI, regeneration,
    // drawing, presenting and the whole frame) and exit. Quitting asks nothing in this mode.
    std::optional<int> benchmarkFrames;
    // --draw (with --benchmark): meanwhile the mouse draws strokes across the canvas, one every 34 frames,
    // each committed on release into the selected component's active layer (or a new lathe).
    bool benchmarkDraws = false;
    // --print-layout: print on stdout "present shm|swapchain" (how frames reach the window) and "layout
    // canvas X Y W H viewport X Y W H" (window pixels) once the first frames are drawn, "selected ID NAME"
    // when the selection changes, "saved PATH" after each save, "error MESSAGE" when a file fails to open and
    // "offer-recovery PATH" when a crashed session's autosave is offered: how scripts and the end-to-end test
    // find their way around the window.
    bool printLayout = false;
};

// Runs the editor until the user quits. Exit code: 0 after a normal quit, and after SIGTERM or SIGINT
// (which first write a recovery autosave when something is unsaved; the next start offers it); 1 when no
// window can be opened (no display, no Vulkan device: the message says which and that the subcommands
// still work) or when validation (SKETCHFORM_VALIDATION=1) reported any message.
int runEditor(const EditorOptions& options, std::ostream& out, std::ostream& err);

}  // namespace sf::editor
