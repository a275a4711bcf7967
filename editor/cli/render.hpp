// editor/cli/render.hpp: `sketchform render` and `--list-devices`: the renderer without a window.
//
// A frame is made the way the editor makes it: the document evaluated at the frame (eval Evaluator:
// animated inputs, transforms and colours; only changed components regenerate between frames of a
// sequence), turned into draw items (visible components with a mesh, at their placements), drawn into
// an offscreen target (render SceneRenderer) and read back. Without --frame or --frames a .png is the
// saved scene, animation ignored, as export writes it, and a video or folder is the whole timeline (as
// --frames start-end). --frame N is a still: only to a .png. Rendered files are always at full detail.
//
// Camera: --camera picks the direction; the distance and target frame the scene's world bounds (for a
// sequence, the union of the bounds at up to nine frames spread over the range, so the camera holds
// still while the model moves).
//
// Vertex pass: RenderOptions::regen (chooseVertexPass); the report line ends in ", vertices by the GPU
// vertex pass" when that path ran.
//
// Validation: with the environment variable SKETCHFORM_VALIDATION=1 the Khronos validation layer is on
// (=sync adds its synchronisation checks), and any warning or error it reports is printed and makes the
// exit status 1 (the tests run this way).
#pragma once

#include "cli/args.hpp"

#include <sketchform/eval/evaluator.hpp>
#include <sketchform/render/scene_renderer.hpp>
#include <sketchform/scene/document.hpp>

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace sf::cli {

struct RenderOptions {
    std::filesystem::path file;
    std::filesystem::path output;  // .png, or (with `frames`, or for the whole timeline) a folder (ending
                                   // in '/'), .mp4 or .gif
    std::optional<float> frame;
    std::optional<FrameRange> frames;
    // With `frames`: only part `chunk` of the range (camera and file names stay those of the whole
    // range, so every frame's file is the same in any chunk), and with `skipExisting` only the frames
    // whose file is missing. `join`: encode the range's PNG frames, already under `output`, into this
    // .mp4 or .gif instead of rendering (every frame must exist; the missing ones are named).
    std::optional<Chunk> chunk;
    bool skipExisting = false;
    std::filesystem::path join;
    std::optional<int> threads;  // the Evaluator's workers; absent: the machine's cores
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    CameraChoice camera;
    std::string device;     // empty: SKETCHFORM_DEVICE or the renderer's choice
    bool progress = false;  // draw a progress bar on `err`
    RegenMode regen = RegenMode::Auto;
    // --detail: full (the default: files are final output), screen (each frame at screen detail, chosen
    // afresh from that frame's full-detail errors, so a frame does not depend on the frames before it)
    // or preview (the preview rule at the budget's first pressure level). --samples: 1 or 4.
    DetailMode detail = DetailMode::Full;
    std::uint32_t samples = 4;
};

// Exit code: kExitOk; kExitFailure when the file cannot be loaded, the device cannot be created, a file
// cannot be written, ffmpeg is missing or fails, a component fails to generate (the others are drawn),
// or validation reported a message; kExitUsage when OUT is the input or has the wrong extension.
int runRender(const RenderOptions& options, std::ostream& out, std::ostream& err);

// Prints every Vulkan device, marks the one a render would use, and says why a device is unusable.
int runListDevices(std::ostream& out, std::ostream& err);

// The ContextInfo a command line run uses: validation from SKETCHFORM_VALIDATION=1, the device name.
[[nodiscard]] ContextInfo contextInfo(const std::string& device);

// A SceneRenderer with the vertex pass `regen` asks for (chooseVertexPass), and that decision. Fails for
// --regen gpu on a device that cannot run it. When auto falls back to the CPU on a GPU that cannot run
// the GPU pass, one line on `err` says why (lavapipe taking the CPU path is the plan, not a fallback).
struct ChosenRenderer {
    SceneRenderer renderer;
    VertexPassDecision decision;
};
[[nodiscard]] Result<ChosenRenderer> makeRenderer(Context& context, RegenMode regen, std::ostream& err);

// The draw items of a frame for the renderer's path: with the GPU vertex pass, rings and faces from an
// Evaluator in VertexPass::Gpu (see drawItems).
[[nodiscard]] VertexPass vertexPassOf(const ChosenRenderer& chosen);

}  // namespace sf::cli
