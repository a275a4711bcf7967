// window/panels.hpp: the editor's side and bottom panels (issue 5, "Components and properties",
// "Timeline"). Each draws the contents of an ImGui window the app has begun (position and size are the
// app's layout), reading and editing the Document through EditorState.
//
// Who may include: editor/window only.
#pragma once

#include "window/state.hpp"

namespace sf::editor {

// A drag as one undo step: begin() opens the session's edit when a widget is activated (unless an edit is
// already open), end() commits it on release. Each panel keeps its own, so it closes only what it began.
struct PanelEdit {
    bool open = false;  // this panel began the session's open edit
    void begin(EditorState& state, const char* label) {
        if (open || state.session.editing()) return;
        open = state.session.begin(label).ok();
    }
    void end(EditorState& state) {
        if (!open) return;
        open = false;
        state.session.commit();
    }
};

// The component tree: hierarchy, selection (click), rename (double click), hide (eye toggle), parent
// by dragging one row onto another (or onto the root), per-component generation errors in red with the
// message in a tooltip, and buttons for new lathe / new sweep / duplicate / delete.
void drawComponentsPanel(EditorState& state);

// The selected component's properties: name, colour, sample length, points per ring, lean, caps,
// transform, the canvas layer to draw into (and the cross section / position it targets). A drag is one
// undo step (begin on activation, commit on release).
void drawPropertiesPanel(EditorState& state);

// The timeline: frame range, fps, current frame (scrub), play/pause/loop, the selected component's keys
// on a track (add, move by dragging, delete), the easing of the segment after the selected key (presets,
// or Drawn, which switches the canvas to the Easing layer), and the frame time split.
void drawTimelinePanel(EditorState& state);

}  // namespace sf::editor
