// app/settings.hpp: the editor's preferences and recent files, kept in the user's config directory
// (app/paths.hpp) beside the key bindings (issue 5, "Keys and settings", "recent files").
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Files, UTF-8 text, in the config directory:
//     preferences.txt    "sketchform-preferences 1", then "name = value" lines ('#' comments allowed)
//     recent.txt         "sketchform-recent 1", then one absolute path a line, newest first
// Loading follows keymap.hpp's policy: no file gives the defaults and no problem; a file that cannot be
// read or parsed gives the defaults, is moved aside to <file>.bad, and `problem` says why and where,
// so nothing the user wrote is lost. Unknown preference names are skipped with a note (a newer
// Sketchform's file still loads); a known name with a bad or out-of-range value fails the parse, naming
// the line. Saving is atomic (io/atomic_file.hpp) and creates the directory.
#pragma once

#include <sketchform/core/result.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sf::editor {

struct Preferences {
    int autosaveMinutes = 2;    // 1..60: how often unsaved work is written to the recovery folder
    bool showGrid = true;       // the viewport's grid and axes
    bool vsync = true;          // present in step with the display (off: as fast as it can)
    int msaaSamples = 4;        // 1, 2, 4 or 8: the viewport's multisampling (clamped to the device)
    bool screenDetail = true;   // each component as coarse as the screen cannot tell (render/detail.hpp)
    bool previewDetail = true;  // coarser meshes while the frame time is over budget (render/detail.hpp)
    // 4..1000: the frame time the viewport's shedding (view/shedding.hpp: samples first, then the
    // preview detail) aims for; 16 for 60 frames a second, issue 13's aim for playing in the editor.
    float frameBudgetMs = 16.0f;
    float uiScale = 1.0f;             // 0.5..3: the size of text and widgets
    std::string theme = "dark";       // "dark" or "light" (app/appearance.hpp)
    bool onionSkins = true;           // the canvas shows the previous and next keys' curves while animating
    bool onionSkinsAllLayers = true;  // of every layer of the selected component (false: the active one)
    int threads = 0;                  // 0..256 regeneration threads; 0: the machine's cores
    // Where vertices are made each frame: "auto", "cpu" or "gpu" (render/scene_renderer.hpp,
    // chooseVertexPass); the command line's --regen wins for that run.
    std::string vertexPass = "auto";
    bool operator==(const Preferences&) const = default;
};

[[nodiscard]] std::string serializePreferences(const Preferences& preferences);
struct ParsedPreferences {
    Preferences preferences;
    std::vector<std::string> notes;  // unknown names skipped
};
[[nodiscard]] Result<ParsedPreferences> parsePreferences(std::string_view text);

struct PreferencesLoad {
    Preferences preferences;  // always usable: the file's, or the defaults
    std::string problem;      // empty, or why the file was not used and where it was moved
    std::vector<std::string> notes;
};
[[nodiscard]] PreferencesLoad loadPreferences(const std::filesystem::path& path);
[[nodiscard]] Result<void> savePreferences(const Preferences& preferences, const std::filesystem::path& path);
[[nodiscard]] std::filesystem::path preferencesFile(const std::filesystem::path& configDir);

// The most recently opened or saved project files, newest first, at most kMaxRecentFiles, no
// duplicates (compared after making the path absolute and lexically normal).
inline constexpr std::size_t kMaxRecentFiles = 10;
class RecentFiles {
public:
    // Puts `path` (made absolute) first, removing an older entry for it and the oldest beyond the limit.
    void add(const std::filesystem::path& path);
    // Removes an entry (the menu does this for a file that no longer opens). False when absent.
    bool remove(const std::filesystem::path& path);
    void clear() { items_.clear(); }
    [[nodiscard]] const std::vector<std::filesystem::path>& items() const { return items_; }
    bool operator==(const RecentFiles&) const = default;

private:
    std::vector<std::filesystem::path> items_;
};

[[nodiscard]] std::string serializeRecentFiles(const RecentFiles& recent);
// Fails for a missing or unknown header or a line that is not an absolute path; extra entries beyond
// kMaxRecentFiles and duplicates are dropped.
[[nodiscard]] Result<RecentFiles> parseRecentFiles(std::string_view text);
struct RecentFilesLoad {
    RecentFiles recent;
    std::string problem;
};
[[nodiscard]] RecentFilesLoad loadRecentFiles(const std::filesystem::path& path);
[[nodiscard]] Result<void> saveRecentFiles(const RecentFiles& recent, const std::filesystem::path& path);
[[nodiscard]] std::filesystem::path recentFilesFile(const std::filesystem::path& configDir);

}  // namespace sf::editor
