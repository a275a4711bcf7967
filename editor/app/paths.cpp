#include "app/paths.hpp"

#include <cstdlib>
#include <string>

namespace sf::editor {
namespace {

// Relative values are ignored (XDG base directory specification: "If an implementation encounters a
// relative path in any of these variables it should consider the path invalid and ignore it").
const char* absolute(const char* value) {
    return value && value[0] == '/' ? value : nullptr;
}

Result<std::filesystem::path> baseDirectory(const EnvLookup& env, const char* xdgVariable,
                                            const char* homeFallback) {
    if (const char* xdg = absolute(env(xdgVariable))) return std::filesystem::path(xdg) / "sketchform";
    if (const char* home = absolute(env("HOME")))
        return std::filesystem::path(home) / homeFallback / "sketchform";
    return fail("cannot tell where to keep Sketchform's files: neither ", xdgVariable,
                " nor HOME is set to an absolute path");
}

}  // namespace

EnvLookup processEnvironment() {
    return [](const char* name) -> const char* { return std::getenv(name); };
}

Result<std::filesystem::path> configDirectory(const EnvLookup& env) {
    return baseDirectory(env, "XDG_CONFIG_HOME", ".config");
}

Result<std::filesystem::path> recoveryDirectory(const EnvLookup& env) {
    Result<std::filesystem::path> state = baseDirectory(env, "XDG_STATE_HOME", ".local/state");
    if (!state) return state;
    return *state / "recovery";
}

std::filesystem::path keymapFile(const std::filesystem::path& configDir) {
    return configDir / "keymap.txt";
}

}  // namespace sf::editor
