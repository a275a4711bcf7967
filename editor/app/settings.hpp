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

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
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
    // 4..1000: the frame time the viewport's shedding (samples first, then preview detail) aims for; 16
    // for 60 frames a second, issue 13's aim for playing in the editor.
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

// What the viewport draws its pixels with this frame (issue 13, multisampling that adapts). On a CPU
// device a pixel's samples cost more than its geometry, so pixels are what frame-time pressure sheds
// first: while the view moves with the preview preference on, one sample from pressure 1, and half the
// resolution too from pressure 3; the geometry's preview rule starts a level later (geometryPressure).
// Once shed, one sample holds until the view is still, whatever the pressure does meanwhile: going back
// to the chosen count while the view still moves would switch between smooth and stepped edges every
// time the pressure fell and rose again. A still view is always at the chosen samples and full
// resolution, so its picture returns to full quality as soon as it stops.
struct ViewportPixels {
    std::uint32_t samples = 4;
    float resolution = 1.0f;
    bool operator==(const ViewportPixels&) const = default;
};
class ViewportShedding {
public:
    // The pixels of this frame, from the pressure of the frames before and whether the view moves.
    [[nodiscard]] ViewportPixels next(const Preferences& preferences, std::uint8_t pressure, bool moving);
    [[nodiscard]] bool shed() const { return shed_; }

private:
    bool shed_ = false;  // one sample until the view is still
};
// What the frame-time pressure is told of a frame (render/detail.hpp, updatePressure, which rises a level
// on every frame over budget and falls only after 30 calm frames, which a view fast enough at its level
// but not twice as fast never has: each rise holds until the view is still). Told every frame as it
// came, a view whose frames jitter about the budget (a shared machine's frames come in bursts) would
// ratchet itself up to half resolution and coarse meshes within seconds. So a slow frame raises the
// pressure only when the median of the frames since the last rise or new viewport target is over the
// budget too, taken over the last kPressureWindow of them once there are kPressureMinFrames (about 0.15
// s at 60 frames a second), or over the last three when that is over twice the budget (a view far too
// slow sheds at once); otherwise it is told as exactly the budget (within it, without room: the level
// holds). A frame that drew into a new viewport target, because the samples or resolution changed
// (images allocated, perhaps pipelines compiled), says nothing of the new level's cost and is not told
// at all. Frames within budget are told as they are, so the calm count that lowers the pressure is
// unchanged. (Replayed over 1,200 frames of the 21-lathe scene playing at one sample, 12-13 ms with
// bursts to 21, a window of 9 rose twice for nothing; this one never.)
inline constexpr std::size_t kPressureWindow = 15;
inline constexpr std::size_t kPressureMinFrames = 9;
inline constexpr std::size_t kPressureFastFrames = 3;
class PressureInput {
public:
    [[nodiscard]] std::optional<float> told(float frameMs, float budgetMs, bool newTarget);

private:
    std::array<float, kPressureWindow> window_{};  // the last frames' times, a ring
    std::size_t count_ = 0;                        // of them since the last rise or new target
    std::size_t next_ = 0;                         // where the next one goes
};

// The pressure level the geometry's preview rule sees (render/detail.hpp, DetailFrame::pressure) with
// screen detail: one less than the frame's while the viewport has samples to shed (more than one chosen,
// the preview preference on), so the first level costs the edges their smoothness and not the shapes
// their detail: no component changes its mesh (pops) until one sample a pixel is not fast enough.
[[nodiscard]] std::uint8_t geometryPressure(const Preferences& preferences, std::uint8_t pressure);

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
