// app/paths.hpp: where the editor keeps its files, following the XDG base directory specification.
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Settings (key bindings, preferences): $XDG_CONFIG_HOME/sketchform, else $HOME/.config/sketchform.
// Recovery autosaves and the running-session marker: $XDG_STATE_HOME/sketchform/recovery, else
// $HOME/.local/state/sketchform/recovery. As the specification says, an XDG variable that is unset,
// empty or not an absolute path is ignored. Nothing here creates a directory; the code that writes
// there does (keymap saving, Autosaver::create).
//
// The environment is read through an EnvLookup so tests can pass their own; the default reads the
// process environment (std::getenv).
#pragma once

#include <sketchform/core/result.hpp>

#include <filesystem>
#include <functional>

namespace sf::editor {

// Returns the variable's value or null when it is unset.
using EnvLookup = std::function<const char*(const char*)>;
[[nodiscard]] EnvLookup processEnvironment();

// Fail only when neither the XDG variable nor an absolute $HOME is set.
[[nodiscard]] Result<std::filesystem::path> configDirectory(const EnvLookup& env = processEnvironment());
[[nodiscard]] Result<std::filesystem::path> recoveryDirectory(const EnvLookup& env = processEnvironment());

// The key bindings file inside a config directory.
[[nodiscard]] std::filesystem::path keymapFile(const std::filesystem::path& configDir);

}  // namespace sf::editor
