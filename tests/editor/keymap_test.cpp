#include "app/keymap.hpp"

#include <sketchform/io/atomic_file.hpp>

#include "editor/temp_dir.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <set>
#include <string>

namespace sf::editor {
namespace {

using test::read;
using test::TempDir;

TEST(Chord, PrintsAndParsesBack) {
    EXPECT_EQ(toString(Chord{Key::Z, kCtrl | kShift}), "Ctrl+Shift+Z");
    EXPECT_EQ(toString(Chord{Key::Space, 0}), "Space");
    for (std::size_t k = 1; k < static_cast<std::size_t>(Key::Count_); ++k) {
        for (std::uint8_t mods : std::initializer_list<std::uint8_t>{0, 1, 3, 15}) {
            const Chord chord{static_cast<Key>(k), mods};
            Result<Chord> back = parseChord(toString(chord));
            ASSERT_TRUE(back.ok()) << toString(chord) << ": " << back.error().message;
            EXPECT_EQ(*back, chord) << toString(chord);
        }
    }
}

TEST(Chord, ParsesLooselyWrittenChords) {
    EXPECT_EQ(*parseChord("ctrl + shift + z"), (Chord{Key::Z, kCtrl | kShift}));
    EXPECT_EQ(*parseChord("Control+s"), (Chord{Key::S, kCtrl}));
    EXPECT_EQ(*parseChord("Cmd+Q"), (Chord{Key::Q, kSuper}));
    EXPECT_EQ(*parseChord("esc"), (Chord{Key::Escape, 0}));
    EXPECT_EQ(*parseChord("-"), (Chord{Key::Minus, 0}));
}

TEST(Chord, RejectsNonsense) {
    for (const char* bad :
         {"", "   ", "Ctrl+", "Hyper+Z", "Ctrl+Ctrl+Z", "Ctrl+Shift", "Banana", "None", "+Z", "Ctrl+Z+X"}) {
        EXPECT_FALSE(parseChord(bad).ok()) << "'" << bad << "'";
    }
}

TEST(Keymap, DefaultsBindTheCommonActionsWithoutConflicts) {
    const Keymap keymap = Keymap::defaults();
    EXPECT_EQ(keymap.chordFor(Action::Undo), (Chord{Key::Z, kCtrl}));
    EXPECT_EQ(keymap.chordFor(Action::Redo), (Chord{Key::Z, kCtrl | kShift}));
    EXPECT_EQ(keymap.chordFor(Action::Save), (Chord{Key::S, kCtrl}));
    EXPECT_EQ(keymap.chordFor(Action::PlayPause), (Chord{Key::Space, 0}));
    EXPECT_EQ(keymap.chordFor(Action::Grab), (Chord{Key::G, 0}));
    EXPECT_EQ(keymap.actionFor(Chord{Key::R, 0}), Action::Rotate);
    EXPECT_EQ(keymap.chordFor(Action::Mirror), (Chord{Key::M, kShift}));
    EXPECT_EQ(keymap.chordFor(Action::ExportGltf), (Chord{Key::E, kCtrl | kShift}));
    EXPECT_EQ(actionName(Action::ExportGltf), std::string("export-gltf"));
    EXPECT_EQ(actionName(Action::Mirror), std::string("mirror"));
    EXPECT_EQ(actionLabel(Action::Mirror), std::string("Mirror"));
    std::set<std::string> chords;
    for (std::size_t a = 0; a < kActionCount; ++a) {
        const auto chord = keymap.chordFor(static_cast<Action>(a));
        ASSERT_TRUE(chord.has_value()) << actionName(static_cast<Action>(a));
        EXPECT_TRUE(chords.insert(toString(*chord)).second) << "two defaults on " << toString(*chord);
        EXPECT_EQ(actionFromName(actionName(static_cast<Action>(a))), static_cast<Action>(a));
    }
}

TEST(Keymap, RebindingMovesTheActionsChord) {
    Keymap keymap = Keymap::defaults();
    ASSERT_TRUE(keymap.bind(Action::Grab, Chord{Key::M, 0}).ok());
    EXPECT_EQ(keymap.chordFor(Action::Grab), (Chord{Key::M, 0}));
    EXPECT_EQ(keymap.actionFor(Chord{Key::G, 0}), std::nullopt) << "the old chord is free";
    EXPECT_TRUE(keymap.bind(Action::Grab, Chord{Key::M, 0}).ok()) << "binding the same chord again is fine";
}

TEST(Keymap, AConflictIsReportedNotSilentlyOverwritten) {
    Keymap keymap = Keymap::defaults();
    Result<void> conflict = keymap.bind(Action::Grab, Chord{Key::S, kCtrl});
    ASSERT_FALSE(conflict.ok());
    EXPECT_NE(conflict.error().message.find("Ctrl+S is already bound to Save"), std::string::npos)
        << conflict.error().message;
    EXPECT_EQ(keymap, Keymap::defaults()) << "nothing changed";
    EXPECT_FALSE(keymap.bind(Action::Grab, Chord{Key::None, kCtrl}).ok());

    const std::optional<Action> displaced = keymap.bindReplacing(Action::Grab, Chord{Key::S, kCtrl});
    EXPECT_EQ(displaced, Action::Save);
    EXPECT_EQ(keymap.chordFor(Action::Save), std::nullopt);
    EXPECT_EQ(keymap.actionFor(Chord{Key::S, kCtrl}), Action::Grab);
    keymap.unbind(Action::Grab);
    EXPECT_EQ(keymap.actionFor(Chord{Key::S, kCtrl}), std::nullopt);
}

TEST(KeymapFile, RoundTripsIncludingUnboundActions) {
    Keymap keymap = Keymap::defaults();
    ASSERT_TRUE(keymap.bind(Action::Undo, Chord{Key::U, kAlt}).ok());
    keymap.unbind(Action::Hide);
    Result<ParsedKeymap> back = parseKeymap(serializeKeymap(keymap));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->keymap, keymap);
    EXPECT_TRUE(back->notes.empty());
}

TEST(KeymapFile, AMissingActionGetsItsDefaultUnlessTheChordIsTaken) {
    Result<ParsedKeymap> parsed = parseKeymap("# mine\nsketchform-keymap 1\nsave = Ctrl+Z\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    EXPECT_EQ(parsed->keymap.chordFor(Action::Save), (Chord{Key::Z, kCtrl}));
    EXPECT_EQ(parsed->keymap.chordFor(Action::Undo), std::nullopt) << "its default went to Save";
    EXPECT_EQ(parsed->keymap.chordFor(Action::Grab), (Chord{Key::G, 0}));
    ASSERT_EQ(parsed->notes.size(), 1u);
    EXPECT_NE(parsed->notes[0].find("Undo is unbound"), std::string::npos) << parsed->notes[0];
}

TEST(KeymapFile, RejectsBrokenFilesNamingTheLine) {
    struct Case {
        const char* text;
        const char* says;
    };
    for (const Case& c : {Case{"", "empty"}, Case{"undo = Ctrl+Z\n", "line 1"},
                          Case{"sketchform-keymap 1\nfly = F\n", "unknown action 'fly'"},
                          Case{"sketchform-keymap 1\nundo Ctrl+Z\n", "line 2"},
                          Case{"sketchform-keymap 1\nundo = Ctrl+Banana\n", "Banana"},
                          Case{"sketchform-keymap 1\nundo = U\nundo = V\n", "bound twice"},
                          Case{"sketchform-keymap 1\nundo = U\nredo = u\n", "bound to both undo and redo"},
                          Case{"sketchform-keymap 2\n", "line 1"}, Case{"\x01\x02\xff garbage", "line 1"}}) {
        Result<ParsedKeymap> parsed = parseKeymap(c.text);
        ASSERT_FALSE(parsed.ok()) << c.text;
        EXPECT_NE(parsed.error().message.find(c.says), std::string::npos) << parsed.error().message;
    }
}

TEST(KeymapFile, NoFileMeansDefaultsWithoutComplaint) {
    TempDir dir("keymap");
    KeymapLoad load = loadKeymap(dir.path() / "keymap.txt");
    EXPECT_EQ(load.keymap, Keymap::defaults());
    EXPECT_TRUE(load.problem.empty());
}

TEST(KeymapFile, SavesAtomicallyCreatingTheFolderAndLoadsBack) {
    TempDir dir("keymap");
    const std::filesystem::path path = dir.path() / "nested" / "sketchform" / "keymap.txt";
    Keymap keymap = Keymap::defaults();
    ASSERT_TRUE(keymap.bind(Action::PlayPause, Chord{Key::P, 0}).ok());
    ASSERT_TRUE(saveKeymap(keymap, path).ok());
    KeymapLoad load = loadKeymap(path);
    EXPECT_TRUE(load.problem.empty()) << load.problem;
    EXPECT_EQ(load.keymap, keymap);
    for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
        EXPECT_EQ(entry.path().filename(), "keymap.txt") << "no temporary file left behind";
    }
}

TEST(KeymapFile, ACorruptFileLoadsDefaultsAndIsKeptAsBad) {
    TempDir dir("keymap");
    const std::filesystem::path path = dir.path() / "keymap.txt";
    const std::string mine = "sketchform-keymap 1\nundo = Ctrl+U\nteleport = T\n";
    ASSERT_TRUE(writeFileAtomically(path, mine).ok());
    KeymapLoad load = loadKeymap(path);
    EXPECT_EQ(load.keymap, Keymap::defaults());
    EXPECT_NE(load.problem.find("unknown action 'teleport'"), std::string::npos) << load.problem;
    EXPECT_NE(load.problem.find("keymap.txt.bad"), std::string::npos) << load.problem;
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(read(dir.path() / "keymap.txt.bad"), mine) << "nothing the user wrote is lost";

    // Saving now writes a fresh file and leaves the .bad one alone.
    ASSERT_TRUE(saveKeymap(load.keymap, path).ok());
    EXPECT_EQ(read(dir.path() / "keymap.txt.bad"), mine);
    EXPECT_TRUE(loadKeymap(path).problem.empty());
}

TEST(KeymapFile, AnUnreadableFileLoadsDefaultsAndSaysWhy) {
    TempDir dir("keymap");
    const std::filesystem::path path = dir.path() / "keymap.txt";
    std::filesystem::create_directories(path);  // a folder where the file should be
    KeymapLoad load = loadKeymap(path);
    EXPECT_EQ(load.keymap, Keymap::defaults());
    EXPECT_FALSE(load.problem.empty());
}

}  // namespace
}  // namespace sf::editor
