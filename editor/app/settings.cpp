// app/settings.cpp: the preferences and recent-files text formats, their loading (keymap.cpp's .bad
// policy) and atomic saving. See app/settings.hpp for the formats and the contract.
#include "app/settings.hpp"

#include "app/appearance.hpp"

#include <sketchform/io/atomic_file.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>
#include <utility>

namespace sf::editor {
namespace {

constexpr std::string_view kPreferencesHeader = "sketchform-preferences 1";
constexpr std::string_view kRecentHeader = "sketchform-recent 1";
// Both files are a few hundred bytes; a megabyte means the path points at something else.
constexpr std::size_t kMaxSettingsBytes = std::size_t{1} << 20;

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

// Splits off the next line (without its '\n' and a Windows '\r').
std::string_view nextLine(std::string_view& text) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

// Values quoted in messages are cut short so a binary file does not make a page-long sentence.
std::string quoted(std::string_view value) {
    std::string text(1, '\'');
    text.append(value.substr(0, 60));
    text.append(value.size() > 60 ? "...'" : "'");
    return text;
}

std::string formatFloat(float value) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

// The reason a value does not fit, or nothing when it was stored.
using Setter = std::optional<std::string> (*)(Preferences&, std::string_view);

std::optional<std::string> setBool(bool& field, std::string_view value) {
    for (const char* yes : {"true", "yes", "on", "1"}) {
        if (equalsIgnoringCase(value, yes)) {
            field = true;
            return std::nullopt;
        }
    }
    for (const char* no : {"false", "no", "off", "0"}) {
        if (equalsIgnoringCase(value, no)) {
            field = false;
            return std::nullopt;
        }
    }
    return quoted(value) + " is not true or false";
}

std::optional<std::string> setInt(int& field, std::string_view value, int lo, int hi) {
    int parsed = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    if (value.empty() || ec == std::errc::invalid_argument || end != value.data() + value.size()) {
        return quoted(value) + " is not a whole number";
    }
    if (ec == std::errc::result_out_of_range || parsed < lo || parsed > hi) {
        return quoted(value) + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")";
    }
    field = parsed;
    return std::nullopt;
}

std::optional<std::string> setFloat(float& field, std::string_view value, float lo, float hi) {
    float parsed = 0.0f;
    // from_chars reads "nan" and "inf" too; the range check below refuses them, as it must: a NaN
    // frame budget would make every frame look over budget.
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    if (value.empty() || ec == std::errc::invalid_argument || end != value.data() + value.size()) {
        return quoted(value) + " is not a number";
    }
    if (ec == std::errc::result_out_of_range || !std::isfinite(parsed) || parsed < lo || parsed > hi) {
        return quoted(value) + " is out of range (" + formatFloat(lo) + " to " + formatFloat(hi) + ")";
    }
    field = parsed;
    return std::nullopt;
}

struct PreferenceInfo {
    const char* name;
    Setter set;
    std::string (*get)(const Preferences&);
};

std::string boolText(bool value) {
    return value ? "true" : "false";
}

// One table: the file lists the preferences in this order, and the parser looks names up here.
const std::array<PreferenceInfo, 13> kPreferences{{
    {"autosave-minutes",
     [](Preferences& p, std::string_view v) { return setInt(p.autosaveMinutes, v, 1, 60); },
     [](const Preferences& p) { return std::to_string(p.autosaveMinutes); }},
    {"show-grid", [](Preferences& p, std::string_view v) { return setBool(p.showGrid, v); },
     [](const Preferences& p) { return boolText(p.showGrid); }},
    {"vsync", [](Preferences& p, std::string_view v) { return setBool(p.vsync, v); },
     [](const Preferences& p) { return boolText(p.vsync); }},
    {"msaa-samples",
     [](Preferences& p, std::string_view v) -> std::optional<std::string> {
         int samples = 0;
         std::optional<std::string> bad = setInt(samples, v, 1, 8);
         if (bad) return bad;
         if (samples != 1 && samples != 2 && samples != 4 && samples != 8) {
             return quoted(v) + " is not 1, 2, 4 or 8";
         }
         p.msaaSamples = samples;
         return std::nullopt;
     },
     [](const Preferences& p) { return std::to_string(p.msaaSamples); }},
    {"screen-detail", [](Preferences& p, std::string_view v) { return setBool(p.screenDetail, v); },
     [](const Preferences& p) { return boolText(p.screenDetail); }},
    {"preview-detail", [](Preferences& p, std::string_view v) { return setBool(p.previewDetail, v); },
     [](const Preferences& p) { return boolText(p.previewDetail); }},
    {"frame-budget-ms",
     [](Preferences& p, std::string_view v) { return setFloat(p.frameBudgetMs, v, 4.0f, 1000.0f); },
     [](const Preferences& p) { return formatFloat(p.frameBudgetMs); }},
    {"ui-scale", [](Preferences& p, std::string_view v) { return setFloat(p.uiScale, v, 0.5f, 3.0f); },
     [](const Preferences& p) { return formatFloat(p.uiScale); }},
    {"theme",
     [](Preferences& p, std::string_view v) -> std::optional<std::string> {
         Theme theme = Theme::Dark;
         if (!parseTheme(v, theme)) return quoted(v) + " is not dark or light";
         p.theme = toString(theme);
         return std::nullopt;
     },
     [](const Preferences& p) { return p.theme; }},
    {"onion-skins", [](Preferences& p, std::string_view v) { return setBool(p.onionSkins, v); },
     [](const Preferences& p) { return boolText(p.onionSkins); }},
    {"onion-skins-all-layers",
     [](Preferences& p, std::string_view v) { return setBool(p.onionSkinsAllLayers, v); },
     [](const Preferences& p) { return boolText(p.onionSkinsAllLayers); }},
    {"threads", [](Preferences& p, std::string_view v) { return setInt(p.threads, v, 0, 256); },
     [](const Preferences& p) { return std::to_string(p.threads); }},
    {"vertex-pass",
     [](Preferences& p, std::string_view v) -> std::optional<std::string> {
         if (v != "auto" && v != "cpu" && v != "gpu") return quoted(v) + " is not auto, cpu or gpu";
         p.vertexPass = std::string(v);
         return std::nullopt;
     },
     [](const Preferences& p) { return p.vertexPass; }},
}};

Result<void> createParent(const std::filesystem::path& path) {
    if (!path.has_parent_path()) return {};
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return fail("cannot create ", path.parent_path().string(), ": ", ec.message());
    return {};
}

// keymap.cpp's policy: the file that could not be used goes to <file>.bad, so nothing the user wrote
// is lost and the next save does not overwrite it. Returns the sentence for `problem`.
std::string moveAside(const std::filesystem::path& path, const std::string& fallback,
                      const std::string& why) {
    std::filesystem::path bad = path;
    bad += ".bad";
    std::error_code ec;
    std::filesystem::rename(path, bad, ec);
    return fallback + ": " + why +
           (ec ? " (and the file could not be moved aside: " + ec.message() + ")"
               : " (the file was kept as " + bad.string() + ")");
}

// Absolute and lexically normal, without a trailing separator, so "/a/./b.sketchform" and
// "/a/b.sketchform" are one entry. Empty when the path cannot be made absolute (no current folder)
// or cannot be written as one line of the file.
std::filesystem::path normalized(const std::filesystem::path& path) {
    if (path.empty()) return {};
    std::error_code ec;
    std::filesystem::path absolute = path.is_absolute() ? path : std::filesystem::absolute(path, ec);
    if (ec || !absolute.is_absolute()) return {};
    absolute = absolute.lexically_normal();
    if (!absolute.has_filename() && absolute != absolute.root_path()) absolute = absolute.parent_path();
    const std::string text = absolute.string();
    if (text.find('\n') != std::string::npos || text.find('\r') != std::string::npos) return {};
    return absolute;
}

}  // namespace

std::string serializePreferences(const Preferences& preferences) {
    std::string text = "# Sketchform preferences: one \"name = value\" a line.\n";
    text += kPreferencesHeader;
    text += '\n';
    for (const PreferenceInfo& info : kPreferences) {
        text += info.name;
        text += " = ";
        text += info.get(preferences);
        text += '\n';
    }
    return text;
}

Result<ParsedPreferences> parsePreferences(std::string_view text) {
    ParsedPreferences parsed;
    std::array<bool, kPreferences.size()> named{};
    bool header = false;
    std::size_t lineNumber = 0;
    while (!text.empty()) {
        const std::string_view line = trim(nextLine(text));
        ++lineNumber;
        if (line.empty() || line.front() == '#') continue;
        auto bad = [lineNumber](const auto&... parts) { return fail("line ", lineNumber, ": ", parts...); };
        if (!header) {
            if (line != kPreferencesHeader) {
                return bad("expected '", std::string(kPreferencesHeader), "' (the file's first line), found ",
                           quoted(line));
            }
            header = true;
            continue;
        }
        const std::size_t equals = line.find('=');
        if (equals == std::string_view::npos) return bad("expected 'name = value', found ", quoted(line));
        const std::string_view name = trim(line.substr(0, equals));
        const std::string_view value = trim(line.substr(equals + 1));
        if (name.empty()) return bad("expected 'name = value', found ", quoted(line));
        const auto known = std::find_if(kPreferences.begin(), kPreferences.end(),
                                        [name](const PreferenceInfo& info) { return name == info.name; });
        if (known == kPreferences.end()) {
            parsed.notes.push_back("line " + std::to_string(lineNumber) + ": unknown preference " +
                                   quoted(name) + " skipped");
            continue;
        }
        const auto index = static_cast<std::size_t>(known - kPreferences.begin());
        if (named[index]) return bad(known->name, " is set twice");
        named[index] = true;
        if (std::optional<std::string> why = known->set(parsed.preferences, value)) {
            return bad(known->name, ": ", *why);
        }
    }
    if (!header) return fail("the file is empty; expected '", std::string(kPreferencesHeader), "'");
    return parsed;
}

PreferencesLoad loadPreferences(const std::filesystem::path& path) {
    PreferencesLoad load{Preferences{}, {}, {}};
    std::error_code ec;
    if (!std::filesystem::exists(path, ec) && !ec) return load;
    Result<std::string> text = readFile(path, kMaxSettingsBytes);
    if (!text) {
        load.problem = moveAside(path, "using the default preferences", text.error().message);
        return load;
    }
    Result<ParsedPreferences> parsed = parsePreferences(*text);
    if (!parsed) {
        load.problem =
            moveAside(path, "using the default preferences", path.string() + ": " + parsed.error().message);
        return load;
    }
    load.preferences = parsed->preferences;
    load.notes = std::move(parsed->notes);
    return load;
}

Result<void> savePreferences(const Preferences& preferences, const std::filesystem::path& path) {
    if (Result<void> made = createParent(path); !made) return made;
    return writeFileAtomically(path, serializePreferences(preferences));
}

std::filesystem::path preferencesFile(const std::filesystem::path& configDir) {
    return configDir / "preferences.txt";
}

void RecentFiles::add(const std::filesystem::path& path) {
    std::filesystem::path entry = normalized(path);
    if (entry.empty()) return;
    std::erase(items_, entry);
    items_.insert(items_.begin(), std::move(entry));
    if (items_.size() > kMaxRecentFiles) items_.resize(kMaxRecentFiles);
}

bool RecentFiles::remove(const std::filesystem::path& path) {
    const std::filesystem::path entry = normalized(path);
    if (entry.empty()) return false;
    return std::erase(items_, entry) > 0;
}

std::string serializeRecentFiles(const RecentFiles& recent) {
    std::string text = "# Sketchform recent files, newest first.\n";
    text += kRecentHeader;
    text += '\n';
    for (const std::filesystem::path& item : recent.items()) {
        text += item.string();
        text += '\n';
    }
    return text;
}

Result<RecentFiles> parseRecentFiles(std::string_view text) {
    std::vector<std::filesystem::path> entries;
    bool header = false;
    std::size_t lineNumber = 0;
    while (!text.empty()) {
        // Only leading blanks go: a file name may end in a space, but an absolute path cannot start
        // with one.
        std::string_view line = nextLine(text);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
        ++lineNumber;
        if (line.empty() || line.front() == '#') continue;
        if (!header) {
            if (trim(line) != kRecentHeader) {
                return fail("line ", lineNumber, ": expected '", std::string(kRecentHeader),
                            "' (the file's first line), found ", quoted(line));
            }
            header = true;
            continue;
        }
        const std::filesystem::path path(line);
        if (!path.is_absolute())
            return fail("line ", lineNumber, ": ", quoted(line), " is not an absolute path");
        entries.push_back(path);
    }
    if (!header) return fail("the file is empty; expected '", std::string(kRecentHeader), "'");
    // add() puts each entry first, so adding oldest to newest leaves the file's order, with the first
    // (newest) mention of a duplicate winning and entries beyond the limit dropped.
    RecentFiles recent;
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) recent.add(*it);
    return recent;
}

RecentFilesLoad loadRecentFiles(const std::filesystem::path& path) {
    RecentFilesLoad load;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec) && !ec) return load;
    Result<std::string> text = readFile(path, kMaxSettingsBytes);
    if (!text) {
        load.problem = moveAside(path, "starting with no recent files", text.error().message);
        return load;
    }
    Result<RecentFiles> parsed = parseRecentFiles(*text);
    if (!parsed) {
        load.problem =
            moveAside(path, "starting with no recent files", path.string() + ": " + parsed.error().message);
        return load;
    }
    load.recent = std::move(*parsed);
    return load;
}

Result<void> saveRecentFiles(const RecentFiles& recent, const std::filesystem::path& path) {
    if (Result<void> made = createParent(path); !made) return made;
    return writeFileAtomically(path, serializeRecentFiles(recent));
}

std::filesystem::path recentFilesFile(const std::filesystem::path& configDir) {
    return configDir / "recent.txt";
}

}  // namespace sf::editor
