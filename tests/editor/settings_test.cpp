#include "app/settings.hpp"

#include <sketchform/io/atomic_file.hpp>

#include "editor/temp_dir.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace sf::editor {
namespace {

using test::read;
using test::TempDir;

Preferences changedPreferences() {
    Preferences p;
    p.autosaveMinutes = 17;
    p.showGrid = false;
    p.vsync = false;
    p.msaaSamples = 8;
    p.previewDetail = false;
    p.frameBudgetMs = 16.6f;
    p.uiScale = 1.25f;
    p.onionSkins = false;
    p.onionSkinsAllLayers = false;
    p.theme = "light";
    p.threads = 3;
    p.vertexPass = "gpu";
    return p;
}

// The default budget is 60 frames a second's (issue 13's aim for playing in the editor).
TEST(Preferences, TheDefaultFrameBudgetAimsAtSixtyFramesASecond) {
    EXPECT_LE(Preferences{}.frameBudgetMs, 1000.0f / 60.0f);
    EXPECT_GE(Preferences{}.frameBudgetMs, 4.0f);
}

TEST(Preferences, DefaultsAndChangedValuesRoundTrip) {
    for (const Preferences& p : {Preferences{}, changedPreferences()}) {
        Result<ParsedPreferences> back = parsePreferences(serializePreferences(p));
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_EQ(back->preferences, p);
        EXPECT_TRUE(back->notes.empty());
    }
}

TEST(Preferences, WritesTheHeaderAndOneNamedLineEach) {
    const std::string text = serializePreferences(changedPreferences());
    EXPECT_NE(text.find("\nsketchform-preferences 1\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nautosave-minutes = 17\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nshow-grid = false\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nmsaa-samples = 8\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nframe-budget-ms = 16.6\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nui-scale = 1.25\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nthreads = 3\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nvertex-pass = gpu\n"), std::string::npos) << text;
}

TEST(Preferences, MissingNamesKeepTheirDefaultsAndLooseSpellingReads) {
    Result<ParsedPreferences> parsed = parsePreferences(
        "# mine\r\n\n  sketchform-preferences 1  \r\nvsync=OFF\r\n   show-grid =   no\nui-scale = 2\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    Preferences expected;
    expected.vsync = false;
    expected.showGrid = false;
    expected.uiScale = 2.0f;
    EXPECT_EQ(parsed->preferences, expected);
}

TEST(Preferences, UnknownNamesAreSkippedWithANote) {
    Result<ParsedPreferences> parsed =
        parsePreferences("sketchform-preferences 1\nsound = loud\nthreads = 5\nhdr = on\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    EXPECT_EQ(parsed->preferences.threads, 5);
    ASSERT_EQ(parsed->notes.size(), 2u);
    EXPECT_EQ(parsed->notes[0], "line 2: unknown preference 'sound' skipped");
    EXPECT_EQ(parsed->notes[1], "line 4: unknown preference 'hdr' skipped");
}

TEST(Preferences, RangeEdgesAreAccepted) {
    Result<ParsedPreferences> parsed = parsePreferences(
        "sketchform-preferences 1\nautosave-minutes = 60\nframe-budget-ms = 4\nui-scale = 0.5\nthreads = "
        "256\n"
        "msaa-samples = 1\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    EXPECT_EQ(parsed->preferences.autosaveMinutes, 60);
    EXPECT_EQ(parsed->preferences.frameBudgetMs, 4.0f);
    EXPECT_EQ(parsed->preferences.uiScale, 0.5f);
    EXPECT_EQ(parsed->preferences.threads, 256);
    EXPECT_EQ(parsed->preferences.msaaSamples, 1);
    parsed = parsePreferences(
        "sketchform-preferences 1\nautosave-minutes = 1\nframe-budget-ms = 1000\n"
        "ui-scale = 3\nthreads = 0\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    EXPECT_EQ(parsed->preferences.autosaveMinutes, 1);
    EXPECT_EQ(parsed->preferences.frameBudgetMs, 1000.0f);
    EXPECT_EQ(parsed->preferences.uiScale, 3.0f);
    EXPECT_EQ(parsed->preferences.threads, 0);
}

TEST(Preferences, RejectsBadValuesNamingTheLine) {
    struct Case {
        const char* line;
        const char* says;
    };
    const Case cases[] = {
        {"autosave-minutes = 0", "line 3: autosave-minutes: '0' is out of range (1 to 60)"},
        {"autosave-minutes = 61", "line 3: autosave-minutes: '61' is out of range (1 to 60)"},
        {"autosave-minutes = 2.5", "line 3: autosave-minutes: '2.5' is not a whole number"},
        {"autosave-minutes = ", "line 3: autosave-minutes: '' is not a whole number"},
        {"autosave-minutes = 99999999999", "is out of range (1 to 60)"},
        {"autosave-minutes = ten", "'ten' is not a whole number"},
        {"show-grid = maybe", "line 3: show-grid: 'maybe' is not true or false"},
        {"vsync = 2", "vsync: '2' is not true or false"},
        {"preview-detail = ", "preview-detail: '' is not true or false"},
        {"onion-skins = yesplease", "onion-skins: 'yesplease' is not true or false"},
        {"theme = purple", "theme: 'purple' is not dark or light"},
        {"msaa-samples = 3", "line 3: msaa-samples: '3' is not 1, 2, 4 or 8"},
        {"msaa-samples = 16", "msaa-samples: '16' is out of range (1 to 8)"},
        {"msaa-samples = 0", "msaa-samples: '0' is out of range (1 to 8)"},
        {"frame-budget-ms = 3.9", "line 3: frame-budget-ms: '3.9' is out of range (4 to 1000)"},
        {"frame-budget-ms = 1000.5", "frame-budget-ms: '1000.5' is out of range (4 to 1000)"},
        {"frame-budget-ms = nan", "frame-budget-ms: 'nan' is out of range (4 to 1000)"},
        {"frame-budget-ms = inf", "frame-budget-ms: 'inf' is out of range (4 to 1000)"},
        {"frame-budget-ms = 1e999", "frame-budget-ms: '1e999' is out of range (4 to 1000)"},
        {"frame-budget-ms = 33ms", "frame-budget-ms: '33ms' is not a number"},
        {"ui-scale = 0.4", "ui-scale: '0.4' is out of range (0.5 to 3)"},
        {"ui-scale = 3.01", "ui-scale: '3.01' is out of range (0.5 to 3)"},
        {"ui-scale = big", "ui-scale: 'big' is not a number"},
        {"threads = -1", "threads: '-1' is out of range (0 to 256)"},
        {"threads = 257", "threads: '257' is out of range (0 to 256)"},
        {"threads = +4", "threads: '+4' is not a whole number"},
        {"threads = 4 4", "threads: '4 4' is not a whole number"},
        {"threads = 4\nthreads = 5", "line 4: threads is set twice"},
        {"vertex-pass = fast", "line 3: vertex-pass: 'fast' is not auto, cpu or gpu"},
        {"vertex-pass = GPU", "vertex-pass: 'GPU' is not auto, cpu or gpu"},
        {"vertex-pass = ", "vertex-pass: '' is not auto, cpu or gpu"},
        {"threads 4", "line 3: expected 'name = value', found 'threads 4'"},
        {"= 4", "line 3: expected 'name = value', found '= 4'"},
    };
    for (const Case& c : cases) {
        const std::string text = std::string("sketchform-preferences 1\n# comment\n") + c.line + "\n";
        Result<ParsedPreferences> parsed = parsePreferences(text);
        ASSERT_FALSE(parsed.ok()) << c.line;
        EXPECT_NE(parsed.error().message.find(c.says), std::string::npos)
            << c.line << " -> " << parsed.error().message;
    }
}

TEST(Preferences, RejectsAMissingOrWrongHeader) {
    Result<ParsedPreferences> parsed = parsePreferences("");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.error().message, "the file is empty; expected 'sketchform-preferences 1'");
    EXPECT_FALSE(parsePreferences("# only a comment\n\n").ok());
    parsed = parsePreferences("threads = 4\n");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.error().message,
              "line 1: expected 'sketchform-preferences 1' (the file's first line), found 'threads = 4'");
    parsed = parsePreferences("sketchform-preferences 2\nthreads = 4\n");
    ASSERT_FALSE(parsed.ok());
    EXPECT_NE(parsed.error().message.find("found 'sketchform-preferences 2'"), std::string::npos);
}

TEST(PreferencesFile, NoFileMeansDefaultsWithoutComplaint) {
    TempDir dir("settings");
    PreferencesLoad load = loadPreferences(preferencesFile(dir.path()));
    EXPECT_EQ(load.preferences, Preferences{});
    EXPECT_TRUE(load.problem.empty());
    EXPECT_TRUE(load.notes.empty());
}

TEST(PreferencesFile, SavesAtomicallyCreatingTheFolderAndLoadsBack) {
    TempDir dir("settings");
    const std::filesystem::path config = dir.path() / "nested" / "sketchform";
    const std::filesystem::path path = preferencesFile(config);
    EXPECT_EQ(path, config / "preferences.txt");
    ASSERT_TRUE(savePreferences(changedPreferences(), path).ok());
    PreferencesLoad load = loadPreferences(path);
    EXPECT_TRUE(load.problem.empty()) << load.problem;
    EXPECT_EQ(load.preferences, changedPreferences());
    for (const auto& entry : std::filesystem::directory_iterator(config)) {
        EXPECT_EQ(entry.path().filename(), "preferences.txt") << "no temporary file left behind";
    }
    // Saving again replaces the file.
    ASSERT_TRUE(savePreferences(Preferences{}, path).ok());
    EXPECT_EQ(loadPreferences(path).preferences, Preferences{});
}

TEST(PreferencesFile, UnknownNamesLoadWithNotesAndTheFileStays) {
    TempDir dir("settings");
    const std::filesystem::path path = preferencesFile(dir.path());
    ASSERT_TRUE(writeFileAtomically(path, "sketchform-preferences 1\nthreads = 7\nfuture-thing = 1\n").ok());
    PreferencesLoad load = loadPreferences(path);
    EXPECT_TRUE(load.problem.empty()) << load.problem;
    EXPECT_EQ(load.preferences.threads, 7);
    ASSERT_EQ(load.notes.size(), 1u);
    EXPECT_EQ(load.notes[0], "line 3: unknown preference 'future-thing' skipped");
    EXPECT_TRUE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "preferences.txt.bad"));
}

TEST(PreferencesFile, ABadValueLoadsDefaultsAndIsKeptAsBad) {
    TempDir dir("settings");
    const std::filesystem::path path = preferencesFile(dir.path());
    const std::string mine = "sketchform-preferences 1\nthreads = 7\nui-scale = 9\n";
    ASSERT_TRUE(writeFileAtomically(path, mine).ok());
    PreferencesLoad load = loadPreferences(path);
    EXPECT_EQ(load.preferences, Preferences{}) << "nothing half-applied";
    EXPECT_EQ(load.problem, "using the default preferences: " + path.string() +
                                ": line 3: ui-scale: '9' is out of range (0.5 to 3) (the file was kept as " +
                                path.string() + ".bad)");
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(read(dir.path() / "preferences.txt.bad"), mine) << "nothing the user wrote is lost";

    // Saving writes a fresh file and leaves the .bad one alone; an older .bad is replaced next time.
    ASSERT_TRUE(savePreferences(load.preferences, path).ok());
    EXPECT_EQ(read(dir.path() / "preferences.txt.bad"), mine);
    EXPECT_TRUE(loadPreferences(path).problem.empty());
    ASSERT_TRUE(writeFileAtomically(path, "garbage\n").ok());
    EXPECT_FALSE(loadPreferences(path).problem.empty());
    EXPECT_EQ(read(dir.path() / "preferences.txt.bad"), "garbage\n");
}

TEST(PreferencesFile, AnUnreadableFileLoadsDefaultsAndSaysWhy) {
    TempDir dir("settings");
    const std::filesystem::path path = preferencesFile(dir.path());
    std::filesystem::create_directories(path);  // a folder where the file should be
    PreferencesLoad load = loadPreferences(path);
    EXPECT_EQ(load.preferences, Preferences{});
    EXPECT_EQ(load.problem.rfind("using the default preferences: ", 0), 0u) << load.problem;
}

TEST(PreferencesFile, SavingFailsWithAReasonWhenTheFolderCannotBeMade) {
    TempDir dir("settings");
    ASSERT_TRUE(writeFileAtomically(dir.path() / "file", "x").ok());
    Result<void> saved = savePreferences(Preferences{}, dir.path() / "file" / "sub" / "preferences.txt");
    ASSERT_FALSE(saved.ok());
    EXPECT_NE(saved.error().message.find("cannot create"), std::string::npos) << saved.error().message;
}

TEST(RecentFiles, NewestFirstWithoutDuplicates) {
    RecentFiles recent;
    recent.add("/p/a.sketchform");
    recent.add("/p/b.sketchform");
    recent.add("/p/c.sketchform");
    recent.add("/p/./x/../a.sketchform");  // the same file as the first, written another way
    const std::vector<std::filesystem::path> expected{"/p/a.sketchform", "/p/c.sketchform",
                                                      "/p/b.sketchform"};
    EXPECT_EQ(recent.items(), expected);
}

TEST(RecentFiles, KeepsTheNewestTen) {
    RecentFiles recent;
    for (int i = 0; i < 13; ++i) recent.add("/p/" + std::to_string(i) + ".sketchform");
    ASSERT_EQ(recent.items().size(), kMaxRecentFiles);
    EXPECT_EQ(recent.items().front(), "/p/12.sketchform");
    EXPECT_EQ(recent.items().back(), "/p/3.sketchform");
    // Re-adding one already there does not push anything out.
    recent.add("/p/3.sketchform");
    ASSERT_EQ(recent.items().size(), kMaxRecentFiles);
    EXPECT_EQ(recent.items().front(), "/p/3.sketchform");
    EXPECT_EQ(recent.items().back(), "/p/4.sketchform");
}

TEST(RecentFiles, RelativePathsAreMadeAbsolute) {
    RecentFiles recent;
    recent.add("models/../scene.sketchform");
    ASSERT_EQ(recent.items().size(), 1u);
    EXPECT_EQ(recent.items()[0], (std::filesystem::current_path() / "scene.sketchform").lexically_normal());
    EXPECT_TRUE(recent.items()[0].is_absolute());
    // The same file given absolutely is the same entry.
    recent.add(std::filesystem::current_path() / "scene.sketchform");
    EXPECT_EQ(recent.items().size(), 1u);
}

TEST(RecentFiles, IgnoresEmptyAndUnwritablePaths) {
    RecentFiles recent;
    recent.add("");
    recent.add("/p/two\nlines.sketchform");
    EXPECT_TRUE(recent.items().empty());
}

TEST(RecentFiles, RemoveFindsTheEntryHoweverItIsWritten) {
    RecentFiles recent;
    recent.add("/p/a.sketchform");
    recent.add("/p/b.sketchform");
    EXPECT_TRUE(recent.remove("/p/sub/../a.sketchform"));
    EXPECT_EQ(recent.items(), std::vector<std::filesystem::path>{"/p/b.sketchform"});
    EXPECT_FALSE(recent.remove("/p/a.sketchform"));
    EXPECT_FALSE(recent.remove(""));
    recent.clear();
    EXPECT_TRUE(recent.items().empty());
}

TEST(RecentFiles, RoundTripsThroughText) {
    RecentFiles recent;
    recent.add("/home/me/old.sketchform");
    recent.add("/home/me/with space .sketchform");
    recent.add("/home/me/new.sketchform");
    const std::string text = serializeRecentFiles(recent);
    EXPECT_NE(text.find("sketchform-recent 1\n/home/me/new.sketchform\n/home/me/with space .sketchform\n"
                        "/home/me/old.sketchform\n"),
              std::string::npos)
        << text;
    Result<RecentFiles> back = parseRecentFiles(text);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, recent);
    Result<RecentFiles> empty = parseRecentFiles(serializeRecentFiles(RecentFiles{}));
    ASSERT_TRUE(empty.ok());
    EXPECT_TRUE(empty->items().empty());
}

TEST(RecentFiles, ParsingDropsDuplicatesAndEntriesBeyondTheLimit) {
    std::string text = "sketchform-recent 1\r\n/p/a\r\n/p/b\n/p/./a\n";
    for (int i = 0; i < 12; ++i) text += "/p/" + std::to_string(i) + "\n";
    Result<RecentFiles> parsed = parseRecentFiles(text);
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    ASSERT_EQ(parsed->items().size(), kMaxRecentFiles);
    EXPECT_EQ(parsed->items()[0], "/p/a");
    EXPECT_EQ(parsed->items()[1], "/p/b");
    EXPECT_EQ(parsed->items()[2], "/p/0");
    EXPECT_EQ(parsed->items()[9], "/p/7");
}

TEST(RecentFiles, ParsingRejectsABadHeaderOrARelativePath) {
    Result<RecentFiles> parsed = parseRecentFiles("");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.error().message, "the file is empty; expected 'sketchform-recent 1'");
    parsed = parseRecentFiles("/p/a\n");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.error().message,
              "line 1: expected 'sketchform-recent 1' (the file's first line), found '/p/a'");
    parsed = parseRecentFiles("sketchform-recent 1\n/p/a\nrelative/b.sketchform\n");
    ASSERT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.error().message, "line 3: 'relative/b.sketchform' is not an absolute path");
}

TEST(RecentFilesFile, SavesLoadsAndKeepsABadFile) {
    TempDir dir("settings");
    const std::filesystem::path path = recentFilesFile(dir.path() / "config");
    EXPECT_EQ(path.filename(), "recent.txt");
    RecentFilesLoad none = loadRecentFiles(path);
    EXPECT_TRUE(none.recent.items().empty());
    EXPECT_TRUE(none.problem.empty());

    RecentFiles recent;
    recent.add("/p/a.sketchform");
    recent.add("/p/b.sketchform");
    ASSERT_TRUE(saveRecentFiles(recent, path).ok());
    RecentFilesLoad load = loadRecentFiles(path);
    EXPECT_TRUE(load.problem.empty()) << load.problem;
    EXPECT_EQ(load.recent, recent);

    const std::string mine = "sketchform-recent 1\nnot/absolute\n";
    ASSERT_TRUE(writeFileAtomically(path, mine).ok());
    load = loadRecentFiles(path);
    EXPECT_TRUE(load.recent.items().empty());
    EXPECT_EQ(load.problem, "starting with no recent files: " + path.string() +
                                ": line 2: 'not/absolute' is not an absolute path (the file was kept as " +
                                path.string() + ".bad)");
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(read(dir.path() / "config" / "recent.txt.bad"), mine);
}

}  // namespace
}  // namespace sf::editor
