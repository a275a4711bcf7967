// app/keymap_editing.hpp: the keybinding editor's decisions without a window (issue 5, "a keybinding
// editor where every binding can be changed, with conflicts shown"): listening for a chord, a conflict
// waiting for Replace or Cancel, clearing, defaults. The ImGui window (window/keymap_panel.cpp) draws
// this state and forwards clicks and key presses; every rule about chords is app/keymap.hpp's.
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
#pragma once

#include "app/keymap.hpp"

#include <optional>
#include <span>
#include <string>

namespace sf::editor {

class KeymapEditing {
public:
    // A chord the user chose for `action` that `owner` already has, waiting for Replace or Cancel.
    struct Conflict {
        Action action = Action::Undo;
        Chord chord;
        Action owner = Action::Undo;
    };

    // "Change" on a row: the next chord pressed goes to `action` (any open question is dropped).
    void listen(Action action);
    // Reads key presses while listening or asking; true when the keymap changed. While listening, the
    // first chord is offered to the action (Escape alone cancels). While a conflict waits, only Escape
    // counts (it cancels). Returns false and does nothing when neither.
    bool takeKeys(Keymap& keymap, std::span<const Chord> pressed);
    // Binds `chord` to `action`, or opens a conflict when another action has it. True when changed.
    bool offer(Keymap& keymap, Action action, Chord chord);
    // Answers to a conflict. replace(): the action gets the chord and its owner is unbound (the note
    // says so); true when changed. cancel(): nothing changes.
    bool replace(Keymap& keymap);
    void cancel();
    // "Clear" and "Default" on a row, and "Reset all to defaults". Each stops listening and asking.
    bool clear(Keymap& keymap, Action action);
    bool restoreDefault(Keymap& keymap, Action action);
    bool resetAll(Keymap& keymap);
    // Stops listening and asking (the window was closed or collapsed).
    void stop();

    // True while keys are answers, not shortcuts (listening or a conflict open).
    [[nodiscard]] bool capturing() const { return listening_.has_value() || conflict_.has_value(); }
    [[nodiscard]] const std::optional<Action>& listening() const { return listening_; }
    [[nodiscard]] const std::optional<Conflict>& conflict() const { return conflict_; }
    // The last outcome ("Save is now Ctrl+W; Close is unbound"), empty when there is none.
    [[nodiscard]] const std::string& note() const { return note_; }

private:
    std::optional<Action> listening_;
    std::optional<Conflict> conflict_;
    std::string note_;
};

}  // namespace sf::editor
