#include "app/file_browser.hpp"

#include <sketchform/io/atomic_file.hpp>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

namespace sf::editor {
namespace {

namespace fs = std::filesystem;

// A folder tree for one test:
//     alpha/  Beta/  proj.sketchform/  .hidden/  link-to-alpha -> alpha  dangling -> missing
//     A.SKETCHFORM (10 bytes)  b.sketchform (100 bytes)  c.obj  readme.txt  .secret.sketchform  fifo
class Tree {
public:
    Tree() {
        root_ = fs::temp_directory_path() /
                ("sf-file-browser-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
        fs::remove_all(root_);
        for (const char* folder : {"alpha", "Beta", "proj.sketchform", ".hidden"})
            fs::create_directories(root_ / folder);
        file("A.SKETCHFORM", 10);
        file("b.sketchform", 100);
        file("c.obj", 3);
        file("readme.txt", 4);
        file(".secret.sketchform", 5);
        file("alpha/inner.sketchform", 1);
        fs::create_directory_symlink(root_ / "alpha", root_ / "link-to-alpha");
        fs::create_symlink(root_ / "missing", root_ / "dangling");
        ::mkfifo((root_ / "fifo").c_str(), 0600);
    }
    ~Tree() {
        std::error_code ec;
        fs::permissions(root_ / "locked", fs::perms::owner_all, ec);
        fs::remove_all(root_, ec);
    }
    const fs::path& root() const { return root_; }
    void file(const std::string& name, std::size_t bytes) const {
        ASSERT_TRUE(writeFileAtomically(root_ / name, std::string(bytes, 'x')).ok());
    }

private:
    static inline int counter_ = 0;
    fs::path root_;
};

std::vector<std::string> names(const std::vector<FileEntry>& entries) {
    std::vector<std::string> out;
    for (const FileEntry& entry : entries) out.push_back(entry.isFolder ? entry.name + "/" : entry.name);
    return out;
}

ListOptions only(std::string extension, bool hidden = false) {
    ListOptions options;
    options.extension = std::move(extension);
    options.showHidden = hidden;
    return options;
}

TEST(FileBrowser, ListsFoldersFirstThenMatchingFilesInCaseInsensitiveOrder) {
    Tree tree;
    Result<std::vector<FileEntry>> listed = listFolder(tree.root(), only(".sketchform"));
    ASSERT_TRUE(listed.ok()) << listed.error().message;
    const std::vector<std::string> expected{"alpha/",           "Beta/",        "link-to-alpha/",
                                            "proj.sketchform/", "A.SKETCHFORM", "b.sketchform"};
    EXPECT_EQ(names(*listed), expected);
}

TEST(FileBrowser, ListsEveryFileWithoutAnExtensionButNoSpecialOrDanglingEntries) {
    Tree tree;
    Result<std::vector<FileEntry>> listed = listFolder(tree.root(), only(""));
    ASSERT_TRUE(listed.ok()) << listed.error().message;
    const std::vector<std::string> expected{
        "alpha/",       "Beta/",        "link-to-alpha/", "proj.sketchform/",
        "A.SKETCHFORM", "b.sketchform", "c.obj",          "readme.txt"};
    EXPECT_EQ(names(*listed), expected);
}

TEST(FileBrowser, SeveralExtensionsSeparatedBySpacesEachShow) {
    Tree tree;
    Result<std::vector<FileEntry>> listed = listFolder(tree.root(), only(".obj .txt"));
    ASSERT_TRUE(listed.ok()) << listed.error().message;
    const std::vector<std::string> expected{"alpha/",           "Beta/", "link-to-alpha/",
                                            "proj.sketchform/", "c.obj", "readme.txt"};
    EXPECT_EQ(names(*listed), expected);
    // Open finds a name with any of them added; Save adds the first.
    EXPECT_EQ(*resolveChoice("readme", tree.root(), BrowseMode::Open, ".obj .txt", tree.root()),
              tree.root() / "readme.txt");
    EXPECT_EQ(*resolveChoice("c", tree.root(), BrowseMode::Open, ".obj .txt", tree.root()),
              tree.root() / "c.obj");
    EXPECT_EQ(*resolveChoice("shot", tree.root(), BrowseMode::Save, ".png .jpg", tree.root()),
              tree.root() / "shot.png");
    EXPECT_EQ(*resolveChoice("shot.JPG", tree.root(), BrowseMode::Save, ".png .jpg", tree.root()),
              tree.root() / "shot.JPG");
}

TEST(FileBrowser, HiddenNamesShowOnlyWhenAsked) {
    Tree tree;
    Result<std::vector<FileEntry>> listed = listFolder(tree.root(), only(".sketchform", true));
    ASSERT_TRUE(listed.ok()) << listed.error().message;
    const std::vector<std::string> expected{".hidden/",       "alpha/",           "Beta/",
                                            "link-to-alpha/", "proj.sketchform/", ".secret.sketchform",
                                            "A.SKETCHFORM",   "b.sketchform"};
    EXPECT_EQ(names(*listed), expected);
}

TEST(FileBrowser, EntriesCarrySizeAndModificationTime) {
    Tree tree;
    const auto when = std::chrono::sys_seconds(std::chrono::seconds(1700000000));
    fs::last_write_time(tree.root() / "b.sketchform", std::chrono::file_clock::from_sys(when));
    Result<std::vector<FileEntry>> listed = listFolder(tree.root(), only(".sketchform"));
    ASSERT_TRUE(listed.ok()) << listed.error().message;
    std::map<std::string, FileEntry> byName;
    for (const FileEntry& entry : *listed) byName[entry.name] = entry;
    EXPECT_EQ(byName["b.sketchform"].size, 100u);
    EXPECT_EQ(byName["b.sketchform"].modified, 1700000000);
    EXPECT_FALSE(byName["b.sketchform"].isFolder);
    EXPECT_EQ(byName["A.SKETCHFORM"].size, 10u);
    EXPECT_GT(byName["A.SKETCHFORM"].modified, 1700000000);
    EXPECT_TRUE(byName["alpha"].isFolder);
    EXPECT_EQ(byName["alpha"].size, 0u);
}

TEST(FileBrowser, ListingAMissingFolderOrAFileFailsWithASentence) {
    Tree tree;
    Result<std::vector<FileEntry>> listed = listFolder(tree.root() / "gone", only(""));
    ASSERT_FALSE(listed.ok());
    EXPECT_EQ(listed.error().message, "the folder " + (tree.root() / "gone").string() + " does not exist");
    listed = listFolder(tree.root() / "c.obj", only(""));
    ASSERT_FALSE(listed.ok());
    EXPECT_EQ(listed.error().message, (tree.root() / "c.obj").string() + " is not a folder");
    // A folder that vanishes after being shown.
    fs::remove_all(tree.root() / "Beta");
    listed = listFolder(tree.root() / "Beta", only(""));
    ASSERT_FALSE(listed.ok());
    EXPECT_EQ(listed.error().message, "the folder " + (tree.root() / "Beta").string() + " does not exist");
}

// Runs listFolder on a folder this process may not read. As root (where permissions do not apply) it
// runs in a child that has dropped to the "nobody" user; the message comes back through a pipe.
std::string listUnreadable(const fs::path& folder) {
    fs::permissions(folder, fs::perms::owner_all);  // 0700: only the owner may look inside
    if (::geteuid() != 0) {
        fs::permissions(folder, fs::perms::none);
        Result<std::vector<FileEntry>> listed = listFolder(folder, only(""));
        return listed.ok() ? "listed" : listed.error().message;
    }
    int fds[2];
    if (::pipe(fds) != 0) return "no pipe";
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(fds[0]);
        std::string message = "could not drop privileges";
        if (::setgid(65534) == 0 && ::setuid(65534) == 0) {
            Result<std::vector<FileEntry>> listed = listFolder(folder, only(""));
            message = listed.ok() ? "listed" : listed.error().message;
        }
        const ssize_t written = ::write(fds[1], message.data(), message.size());
        ::_exit(written < 0 ? 1 : 0);
    }
    ::close(fds[1]);
    std::string message;
    char buffer[256];
    ssize_t n = 0;
    while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0)
        message.append(buffer, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    return message;
}

TEST(FileBrowser, AFolderWithoutPermissionFailsWithTheSystemsReason) {
    Tree tree;
    const fs::path locked = tree.root() / "locked";
    fs::create_directories(locked / "inside");
    EXPECT_EQ(listUnreadable(locked), "cannot read the folder " + locked.string() + ": Permission denied");
}

TEST(FileBrowser, ParentFolderIsLexical) {
    EXPECT_EQ(parentFolder("/a/b"), fs::path("/a"));
    EXPECT_EQ(parentFolder("/a/b/"), fs::path("/a"));
    EXPECT_EQ(parentFolder("/a/./b/../c"), fs::path("/a"));
    EXPECT_EQ(parentFolder("/a"), fs::path("/"));
    EXPECT_EQ(parentFolder("/"), fs::path("/"));
}

TEST(FileBrowser, BreadcrumbHasOneButtonPerFolder) {
    const std::vector<Crumb> expected{{"/", "/"}, {"home", "/home"}, {"me", "/home/me"}};
    EXPECT_EQ(breadcrumb("/home/me"), expected);
    EXPECT_EQ(breadcrumb("/home/./me/"), expected);
    EXPECT_EQ(breadcrumb("/"), (std::vector<Crumb>{{"/", "/"}}));
    EXPECT_TRUE(breadcrumb("relative/path").empty());
    EXPECT_TRUE(breadcrumb("").empty());
}

TEST(FileBrowser, HomeFolderComesFromAnAbsoluteHome) {
    EXPECT_EQ(homeFolder([](const char*) -> const char* { return "/home/me/"; }), fs::path("/home/me"));
    EXPECT_EQ(homeFolder([](const char*) -> const char* { return nullptr; }), fs::path("/"));
    EXPECT_EQ(homeFolder([](const char*) -> const char* { return "relative"; }), fs::path("/"));
}

TEST(FileBrowser, NearestExistingFolderWalksUpThenFallsBackToHome) {
    Tree tree;
    const fs::path home = tree.root() / "Beta";
    EXPECT_EQ(nearestExistingFolder(tree.root() / "alpha", home), tree.root() / "alpha");
    EXPECT_EQ(nearestExistingFolder(tree.root() / "alpha" / "missing" / "deeper", home),
              tree.root() / "alpha");
    EXPECT_EQ(nearestExistingFolder(tree.root() / "b.sketchform", home), tree.root());
    EXPECT_EQ(nearestExistingFolder(tree.root() / "alpha/../alpha/./", home), tree.root() / "alpha");
    EXPECT_EQ(nearestExistingFolder("", home), home);
    EXPECT_EQ(nearestExistingFolder("relative/folder", home), home);
    EXPECT_EQ(nearestExistingFolder("", tree.root() / "no-home"), fs::path("/"));
}

TEST(FileBrowser, ExpandsWhatWasTyped) {
    const fs::path folder = "/work/models";
    const fs::path home = "/home/me";
    EXPECT_EQ(*expandTyped("  scene.sketchform ", folder, home), fs::path("/work/models/scene.sketchform"));
    EXPECT_EQ(*expandTyped("sub/../x", folder, home), fs::path("/work/models/x"));
    EXPECT_EQ(*expandTyped("../y", folder, home), fs::path("/work/y"));
    EXPECT_EQ(*expandTyped("/abs/./p", folder, home), fs::path("/abs/p"));
    EXPECT_EQ(*expandTyped("~", folder, home), home);
    EXPECT_EQ(*expandTyped("~/", folder, home), home);
    EXPECT_EQ(*expandTyped("~/art/s", folder, home), fs::path("/home/me/art/s"));
    EXPECT_EQ(*expandTyped("~bob", folder, home), fs::path("/work/models/~bob"));
    Result<fs::path> empty = expandTyped("   ", folder, home);
    ASSERT_FALSE(empty.ok());
    EXPECT_EQ(empty.error().message, "type a file name");
    Result<fs::path> noHome = expandTyped("~/x", folder, "");
    ASSERT_FALSE(noHome.ok());
    EXPECT_EQ(noHome.error().message, "cannot expand '~': the home folder is not known");
}

TEST(FileBrowser, SaveAddsTheExtensionWhenMissing) {
    Tree tree;
    const fs::path& r = tree.root();
    const fs::path home = r / "Beta";
    auto save = [&](std::string_view typed) {
        return resolveChoice(typed, r, BrowseMode::Save, ".sketchform", home);
    };
    EXPECT_EQ(*save("scene"), r / "scene.sketchform");
    EXPECT_EQ(*save("scene."), r / "scene.sketchform");
    EXPECT_EQ(*save("scene.SketchForm"), r / "scene.SketchForm");
    EXPECT_EQ(*save("b.sketchform"), r / "b.sketchform")
        << "an existing file may be chosen (the dialog asks)";
    EXPECT_EQ(*save("alpha/new"), r / "alpha" / "new.sketchform");
    EXPECT_EQ(*save("~/h"), home / "h.sketchform");
    EXPECT_EQ(*save((r / "alpha" / "abs").string()), r / "alpha" / "abs.sketchform");
    EXPECT_EQ(*resolveChoice("shot", r, BrowseMode::Save, ".png", home), r / "shot.png");
    EXPECT_EQ(*resolveChoice("any.name", r, BrowseMode::Save, "", home), r / "any.name");
}

TEST(FileBrowser, SaveRefusesEmptyNamesFoldersAndMissingFolders) {
    Tree tree;
    const fs::path& r = tree.root();
    auto saveError = [&](std::string_view typed) {
        Result<fs::path> chosen = resolveChoice(typed, r, BrowseMode::Save, ".sketchform", r);
        return chosen.ok() ? "chose " + chosen->string() : chosen.error().message;
    };
    const std::string folderTail = " is a folder; choose or type a file name in it";
    EXPECT_EQ(saveError(""), "type a file name");
    EXPECT_EQ(saveError("  "), "type a file name");
    EXPECT_EQ(saveError("alpha"), (r / "alpha").string() + folderTail);
    EXPECT_EQ(saveError("alpha/"), (r / "alpha").string() + folderTail);
    EXPECT_EQ(saveError("newfolder/"), (r / "newfolder").string() + folderTail);
    EXPECT_EQ(saveError("."), r.string() + folderTail);
    EXPECT_EQ(saveError(".."), r.parent_path().string() + folderTail);
    EXPECT_EQ(saveError("~"), r.string() + folderTail);
    EXPECT_EQ(saveError("proj"), (r / "proj.sketchform").string() + folderTail)
        << "the name with its extension";
    EXPECT_EQ(saveError("link-to-alpha"), (r / "link-to-alpha").string() + folderTail);
    EXPECT_EQ(saveError("missing/deeper/scene"),
              "the folder " + (r / "missing" / "deeper").string() + " does not exist");
    EXPECT_EQ(saveError("c.obj/scene"), (r / "c.obj").string() + " is not a folder");
}

TEST(FileBrowser, OpenNeedsAnExistingFileAndTriesTheExtension) {
    Tree tree;
    const fs::path& r = tree.root();
    auto open = [&](std::string_view typed) {
        Result<fs::path> chosen = resolveChoice(typed, r, BrowseMode::Open, ".sketchform", r);
        return chosen.ok() ? chosen->string() : "error: " + chosen.error().message;
    };
    EXPECT_EQ(open("b.sketchform"), (r / "b.sketchform").string());
    EXPECT_EQ(open("b"), (r / "b.sketchform").string());
    EXPECT_EQ(open("readme.txt"), (r / "readme.txt").string()) << "the user may open any file by name";
    EXPECT_EQ(open(" alpha/inner "), (r / "alpha" / "inner.sketchform").string());
    EXPECT_EQ(open("link-to-alpha/inner.sketchform"), (r / "link-to-alpha" / "inner.sketchform").string());
    EXPECT_EQ(open("nothing"), "error: there is no file " + (r / "nothing").string());
    EXPECT_EQ(open("missing/x.sketchform"),
              "error: the folder " + (r / "missing").string() + " does not exist");
    EXPECT_EQ(open("alpha"),
              "error: " + (r / "alpha").string() + " is a folder; choose or type a file name in it");
    EXPECT_EQ(open("proj"), "error: there is no file " + (r / "proj").string()) << "a folder is never opened";
    EXPECT_EQ(open(""), "error: type a file name");
}

TEST(FileBrowser, WouldOverwriteAnythingThatExists) {
    Tree tree;
    EXPECT_TRUE(wouldOverwrite(tree.root() / "b.sketchform"));
    EXPECT_TRUE(wouldOverwrite(tree.root() / "dangling"));
    EXPECT_FALSE(wouldOverwrite(tree.root() / "new.sketchform"));
    EXPECT_FALSE(wouldOverwrite(tree.root() / "missing" / "new.sketchform"));
}

TEST(FileBrowser, FormatsSizes) {
    EXPECT_EQ(formatSize(0), "0 B");
    EXPECT_EQ(formatSize(1023), "1023 B");
    EXPECT_EQ(formatSize(1024), "1.0 KiB");
    EXPECT_EQ(formatSize(1536), "1.5 KiB");
    EXPECT_EQ(formatSize(10 * 1024), "10 KiB");
    EXPECT_EQ(formatSize(512 * 1024), "512 KiB");
    EXPECT_EQ(formatSize(std::uintmax_t{5} << 20), "5.0 MiB");
    EXPECT_EQ(formatSize(std::uintmax_t{3} << 30), "3.0 GiB");
    EXPECT_EQ(formatSize(std::uintmax_t{40} << 40), "40 TiB");
}

TEST(FileBrowser, FormatsDatesInLocalTime) {
    const char* oldTz = std::getenv("TZ");
    const std::string saved = oldTz ? oldTz : "";
    ::setenv("TZ", "UTC", 1);
    ::tzset();
    EXPECT_EQ(formatModified(1700000000), "2023-11-14 22:13");
    ::setenv("TZ", "Europe/Berlin", 1);
    ::tzset();
    const std::string berlin = formatModified(1700000000);
    if (oldTz) {
        ::setenv("TZ", saved.c_str(), 1);
    } else {
        ::unsetenv("TZ");
    }
    ::tzset();
    EXPECT_EQ(formatModified(0), "");
    // Without time zone data the library falls back to UTC; with it, Berlin is an hour ahead in November.
    if (fs::exists("/usr/share/zoneinfo/Europe/Berlin")) {
        EXPECT_EQ(berlin, "2023-11-14 23:13");
    }
}

TEST(FolderBrowser, StartsAtTheNearestExistingFolderAndEntersFolders) {
    Tree tree;
    FolderBrowser browser;
    ASSERT_TRUE(browser.start(tree.root() / "alpha" / "gone", only(".sketchform"), tree.root()).ok());
    EXPECT_EQ(browser.folder(), tree.root() / "alpha");
    EXPECT_EQ(names(browser.entries()), std::vector<std::string>{"inner.sketchform"});
    EXPECT_EQ(browser.home(), tree.root());

    ASSERT_TRUE(browser.up().ok());
    EXPECT_EQ(browser.folder(), tree.root());
    EXPECT_EQ(browser.entries().size(), 6u);
    ASSERT_TRUE(browser.enter("link-to-alpha").ok()) << "relative to the current folder";
    EXPECT_EQ(browser.folder(), tree.root() / "link-to-alpha");
    ASSERT_TRUE(browser.enter(tree.root() / "Beta").ok());
    EXPECT_EQ(browser.folder(), tree.root() / "Beta");
    EXPECT_TRUE(browser.entries().empty());
    EXPECT_EQ(*browser.choose("x", BrowseMode::Save), tree.root() / "Beta" / "x.sketchform");
}

TEST(FolderBrowser, AFailedEnterChangesNothing) {
    Tree tree;
    FolderBrowser browser;
    ASSERT_TRUE(browser.start(tree.root(), only(".sketchform"), tree.root()).ok());
    const std::vector<FileEntry> before = browser.entries();
    Result<void> entered = browser.enter("nope");
    ASSERT_FALSE(entered.ok());
    EXPECT_EQ(entered.error().message, "the folder " + (tree.root() / "nope").string() + " does not exist");
    EXPECT_FALSE(browser.enter("c.obj").ok());
    EXPECT_EQ(browser.folder(), tree.root());
    EXPECT_EQ(browser.entries(), before);
}

TEST(FolderBrowser, UpAtTheRootStaysThere) {
    FolderBrowser browser;
    ASSERT_TRUE(browser.start("/", only(""), "/").ok());
    ASSERT_TRUE(browser.up().ok());
    EXPECT_EQ(browser.folder(), fs::path("/"));
}

TEST(FolderBrowser, RefreshAfterTheFolderVanishedMovesUpAndSaysSo) {
    Tree tree;
    FolderBrowser browser;
    ASSERT_TRUE(browser.start(tree.root() / "alpha", only(".sketchform"), tree.root()).ok());
    fs::remove_all(tree.root() / "alpha");
    Result<void> refreshed = browser.refresh();
    ASSERT_FALSE(refreshed.ok());
    EXPECT_EQ(refreshed.error().message, "the folder " + (tree.root() / "alpha").string() +
                                             " no longer exists; showing " + tree.root().string());
    EXPECT_EQ(browser.folder(), tree.root());
    EXPECT_EQ(names(browser.entries()),
              (std::vector<std::string>{"Beta/", "proj.sketchform/", "A.SKETCHFORM", "b.sketchform"}))
        << "the dangling link-to-alpha is left out now";
    // A new file shows on the next refresh.
    tree.file("new.sketchform", 1);
    ASSERT_TRUE(browser.refresh().ok());
    EXPECT_EQ(browser.entries().back().name, "new.sketchform");
}

TEST(FolderBrowser, ShowHiddenListsAgain) {
    Tree tree;
    FolderBrowser browser;
    ASSERT_TRUE(browser.start(tree.root(), only(".sketchform"), tree.root()).ok());
    EXPECT_EQ(browser.entries().size(), 6u);
    ASSERT_TRUE(browser.setShowHidden(true).ok());
    EXPECT_TRUE(browser.options().showHidden);
    EXPECT_EQ(browser.entries().size(), 8u);
    EXPECT_EQ(browser.entries().front().name, ".hidden");
}

}  // namespace
}  // namespace sf::editor
