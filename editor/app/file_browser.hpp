// app/file_browser.hpp: the window-free logic of the editor's file dialog (issue 5: a file dialog that
// works on a plain Linux desktop without extra services): listing a folder, going up, the breadcrumb,
// and turning what the user typed into the file to open or save. window/file_dialog.cpp draws it.
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Rules: every path handed out is absolute and lexically normal ("/a/b", never "/a/./b/"). Nothing here
// throws; what can fail because of the file system (a folder that vanished, permission denied, a name
// that points into a missing folder) returns a Result whose error is one sentence naming the path.
// Nothing here creates, changes or removes a file: the caller saves.
#pragma once

#include "app/paths.hpp"

#include <sketchform/core/result.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sf::editor {

// Whether the dialog picks an existing file (Open) or a name to write (Save).
enum class BrowseMode : unsigned char { Open, Save };

struct FileEntry {
    std::string name;           // the name inside the folder, no separators
    bool isFolder = false;      // a folder (or a link to one)
    std::uintmax_t size = 0;    // bytes; 0 for folders
    std::int64_t modified = 0;  // last modification, seconds since 1970-01-01 UTC; 0 when unknown
    bool operator==(const FileEntry&) const = default;
};

struct ListOptions {
    // Files shown: those whose name ends with this (".sketchform", compared case-insensitively), or with
    // any of several separated by spaces (".png .jpg .jpeg"); empty shows every file. Folders are always
    // shown. resolveChoice takes the same form (Save adds the first).
    std::string extension;
    bool showHidden = false;  // names starting with '.' are left out unless this is set
};

// Lists `folder`: folders first, then files, each in case-insensitive name order (ties in exact byte
// order, so the order is stable). Links are followed; entries that cannot be examined (a dangling link,
// no permission to look at them) and things that are neither files nor folders (sockets, devices) are
// left out. Fails, naming the folder, when it does not exist ("no longer exists"), is not a folder, or
// cannot be read (the system's reason, e.g. "Permission denied").
[[nodiscard]] Result<std::vector<FileEntry>> listFolder(const std::filesystem::path& folder,
                                                        const ListOptions& options);

// The folder above `folder` (lexically: "/a/b" gives "/a"); "/" gives "/".
[[nodiscard]] std::filesystem::path parentFolder(const std::filesystem::path& folder);

// One button of the path bar: what it shows and the folder it opens.
struct Crumb {
    std::string label;             // "/" for the root, else one folder's name
    std::filesystem::path folder;  // absolute
    bool operator==(const Crumb&) const = default;
};
// The path bar for an absolute folder: "/home/me" gives {"/", "/"}, {"home", "/home"},
// {"me", "/home/me"}. A relative or empty path gives an empty bar.
[[nodiscard]] std::vector<Crumb> breadcrumb(const std::filesystem::path& folder);

// The user's home folder: $HOME when it is an absolute path, else "/".
[[nodiscard]] std::filesystem::path homeFolder(const EnvLookup& env = processEnvironment());

// Where the dialog starts for `start`: the folder itself if it exists, else its nearest existing
// parent; `home` when `start` is empty or relative, or nothing of it exists; "/" when `home` is no
// folder either. A file given as `start` gives the folder it is in.
[[nodiscard]] std::filesystem::path nearestExistingFolder(const std::filesystem::path& start,
                                                          const std::filesystem::path& home);

// What the user typed, as an absolute, lexically normal path: surrounding blanks trimmed; "~" and a
// leading "~/" mean `home`; an absolute path stays; anything else is relative to `folder`. "~name"
// (another user's home) is not expanded: it is a file called "~name". Fails for an empty name and for
// "~" when `home` is empty. Does not look at the file system.
[[nodiscard]] Result<std::filesystem::path> expandTyped(std::string_view typed,
                                                        const std::filesystem::path& folder,
                                                        const std::filesystem::path& home);

// Whether `path` names an existing folder (following links).
[[nodiscard]] bool isFolder(const std::filesystem::path& path);

// The file the user chose by typing `typed` in `folder` (expandTyped's rules), checked against the
// file system:
//   - a name ending in '/', ".", ".." or naming an existing folder is refused ("is a folder");
//   - Save: `extension` is added when the name does not end with it (case-insensitively; a trailing
//     '.' is dropped first, so "scene." gives "scene.sketchform"); the folder it goes in must exist
//     and be a folder ("the folder ... does not exist");
//   - Open: the file must exist; when it does not but the name with `extension` added does, that one
//     is chosen (typing "scene" opens "scene.sketchform").
// Fails with a sentence naming the path for all of these and for expandTyped's failures.
[[nodiscard]] Result<std::filesystem::path> resolveChoice(std::string_view typed,
                                                          const std::filesystem::path& folder,
                                                          BrowseMode mode, std::string_view extension,
                                                          const std::filesystem::path& home);

// True when something already exists at `path` (the Save dialog then asks before replacing it). A
// path that cannot be examined counts as existing, so the user is asked rather than surprised.
[[nodiscard]] bool wouldOverwrite(const std::filesystem::path& path);

// Sizes and dates for the list: "0 B", "999 B", "1.5 KiB", "12 KiB", "3.4 MiB", "2.0 GiB" (one
// decimal below 10, whole numbers above, powers of 1024); the date as "2024-05-01 14:03" in the local
// time zone, "" for 0.
[[nodiscard]] std::string formatSize(std::uintmax_t bytes);
[[nodiscard]] std::string formatModified(std::int64_t secondsSince1970);

// A folder being browsed: the current folder, its listing and the options. The dialog keeps one and
// draws from it each frame; the listing is read only when the folder changes or refresh() is called.
class FolderBrowser {
public:
    // Starts at nearestExistingFolder(folder, home) and lists it. When even that cannot be listed the
    // listing is empty and the error says why (the dialog shows it and the user can go elsewhere).
    Result<void> start(const std::filesystem::path& folder, ListOptions options, std::filesystem::path home);
    // Moves into `folder` (absolute, or relative to the current folder) and lists it. On failure
    // nothing changes (the old folder and its listing stay) and the error says why.
    Result<void> enter(const std::filesystem::path& folder);
    // enter(parentFolder(folder())); at "/" it stays and succeeds.
    Result<void> up();
    // Lists the current folder again. When it vanished, moves to its nearest existing parent, lists
    // that, and still fails with the sentence saying the folder no longer exists. When it exists but
    // cannot be read any more, the listing is emptied and the error says why.
    Result<void> refresh();
    // Changes whether hidden names show and lists again.
    Result<void> setShowHidden(bool show);

    // resolveChoice() in the current folder with this browser's extension and home.
    [[nodiscard]] Result<std::filesystem::path> choose(std::string_view typed, BrowseMode mode) const;

    [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
    [[nodiscard]] const std::vector<FileEntry>& entries() const { return entries_; }
    [[nodiscard]] const ListOptions& options() const { return options_; }
    [[nodiscard]] const std::filesystem::path& home() const { return home_; }

private:
    std::filesystem::path folder_ = "/";
    std::vector<FileEntry> entries_;
    ListOptions options_;
    std::filesystem::path home_ = "/";
};

}  // namespace sf::editor
