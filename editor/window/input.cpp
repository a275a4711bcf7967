#include "window/input.hpp"

#include <GLFW/glfw3.h>

namespace sf::editor {

Key keyFromGlfw(int k) {
    if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z)
        return static_cast<Key>(static_cast<int>(Key::A) + (k - GLFW_KEY_A));
    if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) {
        return static_cast<Key>(static_cast<int>(Key::Num0) + (k - GLFW_KEY_0));
    }
    if (k >= GLFW_KEY_F1 && k <= GLFW_KEY_F12) {
        return static_cast<Key>(static_cast<int>(Key::F1) + (k - GLFW_KEY_F1));
    }
    if (k >= GLFW_KEY_KP_0 && k <= GLFW_KEY_KP_9) {
        return static_cast<Key>(static_cast<int>(Key::Keypad0) + (k - GLFW_KEY_KP_0));
    }
    switch (k) {
        case GLFW_KEY_SPACE:
            return Key::Space;
        case GLFW_KEY_ENTER:
            return Key::Enter;
        case GLFW_KEY_KP_ENTER:
            return Key::Enter;
        case GLFW_KEY_ESCAPE:
            return Key::Escape;
        case GLFW_KEY_TAB:
            return Key::Tab;
        case GLFW_KEY_BACKSPACE:
            return Key::Backspace;
        case GLFW_KEY_DELETE:
            return Key::Delete;
        case GLFW_KEY_INSERT:
            return Key::Insert;
        case GLFW_KEY_HOME:
            return Key::Home;
        case GLFW_KEY_END:
            return Key::End;
        case GLFW_KEY_PAGE_UP:
            return Key::PageUp;
        case GLFW_KEY_PAGE_DOWN:
            return Key::PageDown;
        case GLFW_KEY_LEFT:
            return Key::Left;
        case GLFW_KEY_RIGHT:
            return Key::Right;
        case GLFW_KEY_UP:
            return Key::Up;
        case GLFW_KEY_DOWN:
            return Key::Down;
        case GLFW_KEY_KP_DECIMAL:
            return Key::KeypadDecimal;
        case GLFW_KEY_MINUS:
            return Key::Minus;
        case GLFW_KEY_EQUAL:
            return Key::Equal;
        case GLFW_KEY_COMMA:
            return Key::Comma;
        case GLFW_KEY_PERIOD:
            return Key::Period;
        case GLFW_KEY_SLASH:
            return Key::Slash;
        default:
            return Key::None;
    }
}

std::uint8_t modifiersFromGlfw(int mods) {
    std::uint8_t out = 0;
    if (mods & GLFW_MOD_CONTROL) out |= kCtrl;
    if (mods & GLFW_MOD_SHIFT) out |= kShift;
    if (mods & GLFW_MOD_ALT) out |= kAlt;
    if (mods & GLFW_MOD_SUPER) out |= kSuper;
    return out;
}

bool isModifierKey(int k) {
    switch (k) {
        case GLFW_KEY_LEFT_CONTROL:
        case GLFW_KEY_RIGHT_CONTROL:
        case GLFW_KEY_LEFT_SHIFT:
        case GLFW_KEY_RIGHT_SHIFT:
        case GLFW_KEY_LEFT_ALT:
        case GLFW_KEY_RIGHT_ALT:
        case GLFW_KEY_LEFT_SUPER:
        case GLFW_KEY_RIGHT_SUPER:
            return true;
        default:
            return false;
    }
}

}  // namespace sf::editor
