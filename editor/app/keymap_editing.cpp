#include "app/keymap_editing.hpp"

namespace sf::editor {

namespace {

const Keymap& defaultKeymap() {
    static const Keymap defaults = Keymap::defaults();
    return defaults;
}

}  // namespace

void KeymapEditing::listen(Action action) {
    listening_ = action;
    conflict_.reset();
    note_.clear();
}

void KeymapEditing::stop() {
    listening_.reset();
    conflict_.reset();
}

void KeymapEditing::cancel() {
    conflict_.reset();
}

bool KeymapEditing::offer(Keymap& keymap, Action action, Chord chord) {
    const std::optional<Action> owner = keymap.actionFor(chord);
    if (owner && *owner != action) {
        conflict_ = Conflict{action, chord, *owner};
        note_.clear();
        return false;
    }
    if (keymap.chordFor(action) == chord) {
        note_ = std::string(actionLabel(action)) + " already has " + toString(chord);
        return false;
    }
    Result<void> bound = keymap.bind(action, chord);
    note_ = bound ? std::string(actionLabel(action)) + " is now " + toString(chord) : bound.error().message;
    return bound.ok();
}

bool KeymapEditing::takeKeys(Keymap& keymap, std::span<const Chord> pressed) {
    for (const Chord& chord : pressed) {
        const bool escape = chord.key == Key::Escape && chord.modifiers == 0;
        if (conflict_) {
            if (!escape) continue;
            conflict_.reset();
            return false;
        }
        if (!listening_) return false;
        if (escape) {
            listening_.reset();
            note_.clear();
            return false;
        }
        const Action action = *listening_;
        listening_.reset();
        return offer(keymap, action, chord);
    }
    return false;
}

bool KeymapEditing::replace(Keymap& keymap) {
    if (!conflict_) return false;
    const Conflict question = *conflict_;
    conflict_.reset();
    const std::optional<Action> lost = keymap.bindReplacing(question.action, question.chord);
    note_ = std::string(actionLabel(question.action)) + " is now " + toString(question.chord);
    if (lost) note_ += "; " + std::string(actionLabel(*lost)) + " is unbound";
    return true;
}

bool KeymapEditing::clear(Keymap& keymap, Action action) {
    stop();
    if (!keymap.chordFor(action)) return false;
    keymap.unbind(action);
    note_ = std::string(actionLabel(action)) + " is unbound";
    return true;
}

bool KeymapEditing::restoreDefault(Keymap& keymap, Action action) {
    stop();
    const std::optional<Chord> chord = defaultKeymap().chordFor(action);
    if (!chord) return false;
    return offer(keymap, action, *chord);
}

bool KeymapEditing::resetAll(Keymap& keymap) {
    stop();
    if (keymap == defaultKeymap()) return false;
    keymap = defaultKeymap();
    note_ = "Every action has its default key again";
    return true;
}

}  // namespace sf::editor
