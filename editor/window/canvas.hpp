// window/canvas.hpp: the 2D canvas (issue 5, "Canvas"), drawn with ImGui's draw lists.
//
// Who may include: editor/window only.
//
// What it shows: the grid, the lathe's axis of revolution (the profile's x axis, y = 0) and the
// function axis (y = 0) of the offset and easing layers, the selected component posed at the current
// key frame with the active layer's curve bold and its other layers faint, its cross sections where
// they were drawn with a mark where each is keyed on the generating curve, onion skins of the previous
// and next keys while the component has keys (Preferences::onionSkins), the stroke being drawn, and a
// legend with a hint; under all of them the view's reference image (scene/reference.hpp) when it has a
// shown one (the app's picture layer: App::referenceLayer). With EditorState::adjustReference, a left drag
// moves the picture instead of drawing, the wheel scales it about the pointer and Shift + wheel turns it
// (each one undo step).
//
// Input (through ImGui's io, while the mouse is over the canvas): left drag draws into the active
// layer (one undo step on release; a refused stroke is reported and changes nothing; with nothing
// selected a profile stroke makes a new lathe and selects it); middle drag or Alt + left drag pans; the
// wheel zooms about the cursor; Home or a middle double click frames the shown curves, and so does
// selecting another component (not the lathe a stroke just made: the view stays where it was drawn), and
// Home frames the reference image with the curves. A second
// button, Escape or the window losing focus cancels a stroke. The logic lives in app/canvas_view.hpp (tested
// there); this class feeds it and draws.
#pragma once

#include "app/canvas_view.hpp"
#include "window/state.hpp"

#include <array>

namespace sf::editor {

// The canvas's background, (28, 30, 34) as ImGui colours are written (linear values into the sRGB
// frame). The app clears the canvas's rectangle to it under the UI, or copies in the picture layer
// composed over it (frame_loop.cpp); the canvas draws no background quad of its own.
inline constexpr std::array<float, 4> kCanvasBackground{28.0f / 255.0f, 30.0f / 255.0f, 34.0f / 255.0f, 1.0f};

class Canvas {
public:
    // Draws the canvas into the current ImGui window's content region and handles its mouse input:
    // strokes into the active layer of the selected component, pan and zoom.
    void draw(EditorState& state);
    // True while a stroke is being drawn or the reference image dragged (the app keeps drawing frames
    // continuously then).
    [[nodiscard]] bool busy() const { return drawing_ || adjusting_; }
    // True while a stroke is being drawn (its button still held).
    [[nodiscard]] bool drawing() const { return recorder_.active(); }
    // Undo pressed while drawing: the stroke is dropped, nothing is changed and nothing else undone (as
    // Undo while a transform tool runs cancels the tool). The rest of the drag draws nothing.
    void cancelStroke(EditorState& state);
    // The view as last drawn (a new reference image is placed in the middle of it).
    [[nodiscard]] const CanvasView& view() const { return view_; }

private:
    void handleInput(EditorState& state, glm::vec2 mouse, bool mouseValid, bool hovered);
    void finishStroke(EditorState& state, glm::vec2 mouse);
    void frameShown(const EditorState& state);
    // EditorState::adjustReference: the mouse moves, scales and rotates the view's reference image.
    void adjustReference(EditorState& state, glm::vec2 mouse, bool mouseValid, bool hovered);

    bool drawing_ = false;  // recorder_.active(), kept in step for busy()
    CanvasView view_;
    StrokeRecorder recorder_;
    bool panning_ = false;                  // a middle or Alt + left drag is moving the view
    bool adjusting_ = false;                // a left drag is moving the reference image (one undo step)
    ComponentId framedFor_ = kNoComponent;  // the selection the view was last framed for
    bool framedScene_ = false;              // the empty canvas was set to the scene's scale
    bool frameRequest_ = false;             // Home or a middle double click this frame
};

}  // namespace sf::editor
