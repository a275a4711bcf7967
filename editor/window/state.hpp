// window/state.hpp: what the editor's panels share each frame (issue 5, "Layout").
//
// Who may include: editor/window only. No ImGui, GLFW or Vulkan in this header.
//
// Panels read and write the Document through `session` each frame and keep no copy of it (DESIGN.md:
// the Document is the only state that is saved). What is not the Document (the selection, the active
// layer, the current frame, playback) lives here and is not saved with the project. A panel that needs
// something done outside itself (save, open a file, quit, start G/S/R) asks with request(): the app runs
// requests after the panels have drawn, in order, so a panel never re-enters another.
//
// Edits of a component's inputs go through app/edit.hpp's applyEdit with `frame`, so animated
// components are keyed where they are edited. The selection may name a component that an undo removed:
// check it with selectedComponent().
#pragma once

#include "app/canvas_view.hpp"
#include "app/clipboard.hpp"
#include "app/history.hpp"
#include "app/keymap.hpp"
#include "app/layers.hpp"
#include "app/selection.hpp"
#include "app/settings.hpp"

#include <sketchform/eval/evaluator.hpp>
#include <sketchform/scene/document.hpp>
#include <sketchform/scene/reference.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sf::editor {

// The ImGui drag-and-drop payload that carries a ComponentId: the component list's rows are its source;
// the rows (to parent) and the viewport (to drop onto a surface) are its targets.
inline constexpr const char* kComponentPayload = "SF_COMPONENT";

// The frame time split, milliseconds (the UI / regeneration / drawing / presenting), as shown:
// means over the last half second, updated twice a second.
struct FrameTimes {
    double uiMs = 0.0;       // building the panels (ImGui calls and the edits they make)
    double regenMs = 0.0;    // Evaluator::evaluate: interpolation and regeneration
    double drawMs = 0.0;     // recording and submitting the viewport's 3D frame
    double presentMs = 0.0;  // ImGui's draw data into the window and vkQueuePresentKHR (waits for vsync)
    double totalMs = 0.0;    // from the start of one frame to the start of the next
    FrameStats regen;        // what the Evaluator did on the last frame of that half second
    int detailPressure = 0;  // render/detail.hpp's pressure level (0: full detail)
};

// A view's reference image as the window has it (window/reference_images.cpp keeps it in step with the
// Document): read and decoded, or why not.
struct ReferenceShown {
    std::filesystem::path path;  // the picture these describe; empty: none
    bool ready = false;          // decoded: the canvas shows it (App::referenceLayer)
    float aspect = 1.0f;         // width over height
    int sourceWidth = 0, sourceHeight = 0;
    std::string problem;  // why it is not ready (a missing file, not a picture)
};

struct EditorState {
    EditorSession session;
    std::filesystem::path path;  // the file the document was opened from or saved to; empty: untitled

    ComponentId selected = kNoComponent;  // the active component (app/selection.hpp)
    // Selected with it (Shift+click). Code that sets `selected` directly selects just that: the others
    // are dropped on the next call of selection() (select() keeps them where it should).
    std::vector<ComponentId> alsoSelected;
    ComponentId selectionActive = kNoComponent;  // `selected` as select() last left it

    // A click on `clicked` in the viewport or the component list; `add` is Shift (clickSelect).
    void select(ComponentId clicked, bool add) {
        Selection s = selectionNow();
        clickSelect(s, clicked, add);
        selected = selectionActive = s.active;
        alsoSelected = std::move(s.others);
    }
    // Every selected component still in the document, the active one first (members()).
    std::vector<ComponentId> selection() {
        Selection s = selectionNow();
        std::vector<ComponentId> out = members(s, session.document());
        selected = selectionActive = s.active;
        alsoSelected = std::move(s.others);
        return out;
    }
    [[nodiscard]] bool isSelected(ComponentId id) const {
        if (selected != selectionActive) return id != kNoComponent && id == selected;
        return editor::isSelected(Selection{selected, alsoSelected}, id);
    }
    LayerTarget layer;                        // what the canvas draws into (app/layers.hpp)
    std::optional<CurveClipboard> clipboard;  // Ctrl+C's curve (app/clipboard.hpp)
    SceneScale scene;      // where the viewport looks and how much it shows (app/canvas_view.hpp), each frame
    float frame = 1.0f;    // the current frame, whole numbers except while playing
    bool playing = false;  // the timeline advances at its frames per second

    Keymap keymap = Keymap::defaults();
    Preferences preferences;
    RecentFiles recent;

    // Set by the app before the panels draw; valid for this frame only.
    const Evaluator* evaluator = nullptr;  // this frame's meshes and per-component errors
    FrameTimes times;

    // This frame's key presses, in order (from GLFW's key callback, as keymap.hpp chords), for the
    // shortcuts and for the keybinding editor while it listens. A panel that consumes them (the keymap
    // editor capturing a chord) sets keysCaptured, and the app then runs no shortcut this frame. The app
    // leaves them out while ImGui has a text field active.
    std::vector<Chord> keysPressed;
    bool keysCaptured = false;

    // Requests for the app (see the top of this file).
    std::vector<Action> requests;
    std::optional<std::filesystem::path> openRequest;  // a recent file or a dialog's choice to open
    void request(Action action) { requests.push_back(action); }
    // Fuse (a component row's menu, Edit > Fuse): the app asks where to export the fused mesh
    // (window/fuse_action.cpp).
    bool fuseRequested = false;
    // File > Reference image, or Choose in its window: the app asks for a picture for the canvas's view.
    bool referenceRequested = false;

    // The reference images (scene/reference.hpp), per view, as drawn; the Reference image window is open;
    // the canvas's mouse moves, scales and rotates the picture instead of drawing.
    std::array<ReferenceShown, kReferenceViewCount> referenceShown;
    bool showReferenceWindow = false;
    bool adjustReference = false;

    // One line for the status bar, and whether it is an error (shown in red, kept longer).
    std::string status;
    bool statusIsError = false;
    void report(std::string message, bool error = false) {
        status = std::move(message);
        statusIsError = error;
    }

    [[nodiscard]] const Component* selectedComponent() const { return session.document().find(selected); }

private:
    // The selection as select() left it, or just `selected` when other code has set that since.
    [[nodiscard]] Selection selectionNow() const {
        if (selected != selectionActive) return Selection{selected, {}};
        return Selection{selected, alsoSelected};
    }

public:
    // The current frame as a key frame: whole while paused (keys land on frames the timeline shows).
    [[nodiscard]] float keyFrame() const { return playing ? frame : std::round(frame); }
};

}  // namespace sf::editor
