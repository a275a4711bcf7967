// window/keymap_panel.hpp: the keybinding editor (issue 5, "Keys and settings"): every action with its
// chord, change by pressing the new chord, conflicts shown with the action that has it.
//
// Who may include: editor/window only.
//
// Listening: "Change" on a row makes the next key press (state.keysPressed) that row's chord, and while
// it listens state.keysCaptured is set so the app runs no shortcut; Escape cancels. A chord another
// action has is not taken silently: the editor asks ("Ctrl+S is bound to Save": Replace / Cancel).
// The editor's own state (which row listens, the open question, the filter) is view state, not saved.
#pragma once

#include "window/state.hpp"

#include <optional>
#include <string>

namespace sf::editor {

class KeymapEditor {
public:
    // Draws the editor as its own window while *open. Edits state.keymap; returns true on a frame where
    // the keymap changed (the app then saves it to the config directory).
    bool draw(EditorState& state, bool* open);

private:
    // A chord the user chose for `action` that `owner` already has, waiting for Replace or Cancel.
    struct Conflict {
        Action action = Action::Undo;
        Chord chord;
        Action owner = Action::Undo;
    };
    // Binds `chord` to `action`, or asks first when another action has it. True when the keymap changed.
    bool offer(EditorState& state, Action action, Chord chord);
    // Reads this frame's key presses while listening or asking. True when the keymap changed.
    bool takeKeys(EditorState& state);
    void stop();

    std::optional<Action> listening_;  // the row waiting for a key press
    std::optional<Conflict> conflict_;
    std::string filter_;
    std::string note_;  // the last outcome ("Save is now unbound"), shown under the buttons
};

}  // namespace sf::editor
