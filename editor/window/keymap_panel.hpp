// window/keymap_panel.hpp: the keybinding editor (issue 5, "Keys and settings"): every action with its
// chord, change by pressing the new chord, conflicts shown with the action that has it.
//
// Who may include: editor/window only.
//
// Listening: "Change" on a row makes the next key press (state.keysPressed) that row's chord, and while
// it listens state.keysCaptured is set so the app runs no shortcut; Escape cancels. A chord another
// action has is not taken silently: the editor asks ("Ctrl+S is bound to Save": Replace / Cancel).
// The editor's own state (which row listens, the open question, the filter) is view state, not saved;
// its decisions are app/keymap_editing.hpp's, tested without a window.
#pragma once

#include "app/keymap_editing.hpp"
#include "window/state.hpp"

#include <string>

namespace sf::editor {

class KeymapEditor {
public:
    // Draws the editor as its own window while *open. Edits state.keymap; returns true on a frame where
    // the keymap changed (the app then saves it to the config directory).
    bool draw(EditorState& state, bool* open);

private:
    KeymapEditing editing_;  // listening, the open question, the last note
    std::string filter_;
};

}  // namespace sf::editor
