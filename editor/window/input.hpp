// window/input.hpp: GLFW's keys as the keymap's (app/keymap.hpp keeps its own Key enum so the editor's
// logic is tested without GLFW; this is the one table between the two).
//
// Who may include: editor/window only.
#pragma once

#include "app/keymap.hpp"

#include <cstdint>

namespace sf::editor {

// Key::None for a GLFW key code the keymap has no name for (and for GLFW_KEY_UNKNOWN).
[[nodiscard]] Key keyFromGlfw(int glfwKey);
// GLFW_MOD_* bits as Modifier bits (Caps Lock and Num Lock are ignored).
[[nodiscard]] std::uint8_t modifiersFromGlfw(int glfwMods);
// True for a GLFW key code that is itself a modifier (a press of Ctrl alone is not a chord).
[[nodiscard]] bool isModifierKey(int glfwKey);

}  // namespace sf::editor
