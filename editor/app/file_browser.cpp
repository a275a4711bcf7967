// app/file_browser.cpp: folder listing and typed-name resolution for the file dialog. See
// app/file_browser.hpp for the contract.
//
// Everything goes through the std::filesystem overloads that take an std::error_code: the throwing
// ones would let a folder that vanishes between two calls (another program deleting it while the
// dialog is open) escape as an exception.
#include "app/file_browser.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <system_error>
#include <utility>

namespace sf::editor {
namespace fs = std::filesystem;
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

char lower(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

bool endsWithIgnoringCase(std::string_view text, std::string_view suffix) {
    if (suffix.size() > text.size()) return false;
    const std::string_view tail = text.substr(text.size() - suffix.size());
    return std::equal(tail.begin(), tail.end(), suffix.begin(),
                      [](char a, char b) { return lower(a) == lower(b); });
}

// `list` is one extension or several separated by spaces (".png .jpg .jpeg").
std::vector<std::string_view> extensionsOf(std::string_view list) {
    std::vector<std::string_view> out;
    while (!list.empty()) {
        const std::size_t space = list.find(' ');
        const std::string_view one = list.substr(0, space);
        if (!one.empty()) out.push_back(one);
        if (space == std::string_view::npos) break;
        list.remove_prefix(space + 1);
    }
    return out;
}

bool hasExtension(std::string_view name, std::string_view list) {
    const std::vector<std::string_view> extensions = extensionsOf(list);
    return extensions.empty() || std::any_of(extensions.begin(), extensions.end(), [&](std::string_view e) {
               return endsWithIgnoringCase(name, e);
           });
}

bool lessIgnoringCase(const std::string& a, const std::string& b) {
    const bool less = std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                                   [](char x, char y) { return lower(x) < lower(y); });
    const bool greater = std::lexicographical_compare(b.begin(), b.end(), a.begin(), a.end(),
                                                      [](char x, char y) { return lower(x) < lower(y); });
    if (less || greater) return less;
    return a < b;  // "Readme" and "README": any fixed order, so the list does not shuffle on refresh
}

// Lexically normal without a trailing separator ("/a/b/" would otherwise stay "/a/b/", whose
// filename() is empty and whose parent_path() is "/a/b").
fs::path normal(const fs::path& path) {
    fs::path p = path.lexically_normal();
    if (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
    return p;
}

std::int64_t toUnixSeconds(fs::file_time_type time) {
    const auto system = std::chrono::file_clock::to_sys(time);
    return std::chrono::duration_cast<std::chrono::seconds>(system.time_since_epoch()).count();
}

// The sentence for a folder that stat() or opendir() refused.
Error folderError(const fs::path& folder, const std::error_code& ec) {
    if (ec == std::errc::no_such_file_or_directory)
        return fail("the folder ", folder.string(), " does not exist");
    if (ec == std::errc::not_a_directory) return fail(folder.string(), " is not a folder");
    return fail("cannot read the folder ", folder.string(), ": ", ec.message());
}

Error folderRefused(const fs::path& path) {
    return fail(path.string(), " is a folder; choose or type a file name in it");
}

// Whether the folder a new file would go in is usable; the error names it.
Result<void> checkParent(const fs::path& file) {
    const fs::path parent = file.parent_path();
    std::error_code ec;
    const fs::file_status status = fs::status(parent, ec);
    if (status.type() == fs::file_type::not_found)
        return fail("the folder ", parent.string(), " does not exist");
    if (ec) return fail("cannot use the folder ", parent.string(), ": ", ec.message());
    if (!fs::is_directory(status)) return fail(parent.string(), " is not a folder");
    return {};
}

}  // namespace

Result<std::vector<FileEntry>> listFolder(const fs::path& folder, const ListOptions& options) {
    std::error_code ec;
    const fs::file_status status = fs::status(folder, ec);
    if (status.type() == fs::file_type::not_found)
        return fail("the folder ", folder.string(), " does not exist");
    if (ec) return folderError(folder, ec);
    if (!fs::is_directory(status)) return fail(folder.string(), " is not a folder");

    std::vector<FileEntry> folders;
    std::vector<FileEntry> files;
    fs::directory_iterator it(folder, ec);
    if (ec) return folderError(folder, ec);
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        FileEntry entry;
        entry.name = it->path().filename().string();
        if (!options.showHidden && !entry.name.empty() && entry.name.front() == '.') continue;
        std::error_code entryError;
        const fs::file_status entryStatus = it->status(entryError);  // follows links
        if (entryError) continue;
        const fs::file_time_type modified = it->last_write_time(entryError);
        entry.modified = entryError ? 0 : toUnixSeconds(modified);
        if (fs::is_directory(entryStatus)) {
            entry.isFolder = true;
            folders.push_back(std::move(entry));
        } else if (fs::is_regular_file(entryStatus)) {
            if (!hasExtension(entry.name, options.extension)) continue;
            entryError.clear();
            const std::uintmax_t size = it->file_size(entryError);
            entry.size = entryError ? 0 : size;
            files.push_back(std::move(entry));
        }
    }
    if (ec) return folderError(folder, ec);

    auto byName = [](const FileEntry& a, const FileEntry& b) { return lessIgnoringCase(a.name, b.name); };
    std::sort(folders.begin(), folders.end(), byName);
    std::sort(files.begin(), files.end(), byName);
    folders.insert(folders.end(), std::make_move_iterator(files.begin()),
                   std::make_move_iterator(files.end()));
    return folders;
}

fs::path parentFolder(const fs::path& folder) {
    const fs::path p = normal(folder);
    if (p == p.root_path() || !p.has_parent_path()) return p;
    return p.parent_path();
}

std::vector<Crumb> breadcrumb(const fs::path& folder) {
    const fs::path p = normal(folder);
    if (!p.is_absolute()) return {};
    std::vector<Crumb> crumbs;
    fs::path soFar = p.root_path();
    crumbs.push_back(Crumb{soFar.string(), soFar});
    for (const fs::path& part : p.relative_path()) {
        if (part.empty()) continue;
        soFar /= part;
        crumbs.push_back(Crumb{part.string(), soFar});
    }
    return crumbs;
}

fs::path homeFolder(const EnvLookup& env) {
    const char* home = env("HOME");
    if (home && home[0] == '/') return normal(home);
    return "/";
}

bool isFolder(const fs::path& path) {
    std::error_code ec;
    return fs::is_directory(path, ec);
}

fs::path nearestExistingFolder(const fs::path& start, const fs::path& home) {
    if (!start.empty() && start.is_absolute()) {
        fs::path p = normal(start);
        while (true) {
            if (isFolder(p)) return p;
            if (p == p.root_path() || !p.has_parent_path()) break;
            p = p.parent_path();
        }
    }
    if (!home.empty() && home.is_absolute() && isFolder(home)) return normal(home);
    return "/";
}

Result<fs::path> expandTyped(std::string_view typed, const fs::path& folder, const fs::path& home) {
    const std::string_view text = trim(typed);
    if (text.empty()) return fail("type a file name");
    fs::path path;
    if (text == "~" || text.starts_with("~/")) {
        if (home.empty()) return fail("cannot expand '~': the home folder is not known");
        path = home / fs::path(text.substr(text.size() > 1 ? 2 : 1));
    } else if (fs::path(text).is_absolute()) {
        path = fs::path(text);
    } else {
        path = folder / fs::path(text);
    }
    return normal(path);
}

Result<fs::path> resolveChoice(std::string_view typed, const fs::path& folder, BrowseMode mode,
                               std::string_view extension, const fs::path& home) {
    Result<fs::path> expanded = expandTyped(typed, folder, home);
    if (!expanded) return expanded;
    fs::path path = std::move(*expanded);
    // What was typed names a folder by its spelling ("a/", "..", "~") even when the folder does not
    // exist: a file cannot be called that.
    const std::string_view text = trim(typed);
    const std::string lastPart = fs::path(text).filename().string();
    if (text.ends_with('/') || text == "~" || lastPart == "." || lastPart == ".." || isFolder(path)) {
        return folderRefused(path);
    }

    if (mode == BrowseMode::Save) {
        std::string name = path.filename().string();
        const std::vector<std::string_view> extensions = extensionsOf(extension);
        if (!extensions.empty() && !hasExtension(name, extension)) {
            if (extensions.front().front() == '.' && name.ends_with('.')) name.pop_back();
            name += extensions.front();
            path = path.parent_path() / name;
            if (isFolder(path)) return folderRefused(path);
        }
        if (Result<void> parent = checkParent(path); !parent) return parent.error();
        return path;
    }

    std::error_code ec;
    if (fs::exists(path, ec)) return path;
    if (!hasExtension(path.filename().string(), extension)) {
        for (std::string_view one : extensionsOf(extension)) {
            fs::path withExtension = path;
            withExtension += std::string(one);
            if (fs::exists(withExtension, ec) && !isFolder(withExtension)) return withExtension;
        }
    }
    if (Result<void> parent = checkParent(path); !parent) return parent.error();
    return fail("there is no file ", path.string());
}

bool wouldOverwrite(const fs::path& path) {
    std::error_code ec;
    // symlink_status: a dangling link is still something the save would replace.
    const fs::file_status status = fs::symlink_status(path, ec);
    return status.type() != fs::file_type::not_found;
}

std::string formatSize(std::uintmax_t bytes) {
    if (bytes < 1024) return std::to_string(bytes) + " B";
    constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double value = static_cast<double>(bytes) / 1024.0;
    std::size_t unit = 0;
    while (value >= 1024.0 && unit + 1 < std::size(kUnits)) {
        value /= 1024.0;
        ++unit;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, value < 9.95 ? "%.1f %s" : "%.0f %s", value, kUnits[unit]);
    return buffer;
}

std::string formatModified(std::int64_t secondsSince1970) {
    if (secondsSince1970 == 0) return {};
    const auto time = static_cast<std::time_t>(secondsSince1970);
    std::tm local{};
    if (!localtime_r(&time, &local)) return {};
    char buffer[32];
    const std::size_t length = std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M", &local);
    return std::string(buffer, length);
}

Result<void> FolderBrowser::start(const fs::path& folder, ListOptions options, fs::path home) {
    options_ = std::move(options);
    home_ = home.is_absolute() ? normal(home) : fs::path("/");
    folder_ = nearestExistingFolder(folder, home_);
    Result<std::vector<FileEntry>> listed = listFolder(folder_, options_);
    if (!listed) {
        entries_.clear();
        return listed.error();
    }
    entries_ = std::move(*listed);
    return {};
}

Result<void> FolderBrowser::enter(const fs::path& folder) {
    const fs::path target = normal(folder.is_absolute() ? folder : folder_ / folder);
    Result<std::vector<FileEntry>> listed = listFolder(target, options_);
    if (!listed) return listed.error();
    folder_ = target;
    entries_ = std::move(*listed);
    return {};
}

Result<void> FolderBrowser::up() {
    if (folder_ == folder_.root_path()) return {};
    return enter(parentFolder(folder_));
}

Result<void> FolderBrowser::refresh() {
    Result<std::vector<FileEntry>> listed = listFolder(folder_, options_);
    if (listed) {
        entries_ = std::move(*listed);
        return {};
    }
    entries_.clear();
    if (isFolder(folder_)) return listed.error();
    const fs::path gone = folder_;
    folder_ = nearestExistingFolder(gone, home_);
    listed = listFolder(folder_, options_);
    if (listed) entries_ = std::move(*listed);
    return fail("the folder ", gone.string(), " no longer exists; showing ", folder_.string());
}

Result<void> FolderBrowser::setShowHidden(bool show) {
    options_.showHidden = show;
    return refresh();
}

Result<fs::path> FolderBrowser::choose(std::string_view typed, BrowseMode mode) const {
    return resolveChoice(typed, folder_, mode, options_.extension, home_);
}

}  // namespace sf::editor
