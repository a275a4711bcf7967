#include "app/keymap_editing.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sf::editor {
namespace {

const Chord kCtrlW{Key::W, kCtrl};
const Chord kCtrlS{Key::S, kCtrl};
const Chord kEscape{Key::Escape, 0};

TEST(KeymapEditing, TheNextChordAfterChangeBindsTheAction) {
    Keymap keymap = Keymap::defaults();
    KeymapEditing editing;
    EXPECT_FALSE(editing.capturing());
    EXPECT_FALSE(editing.takeKeys(keymap, std::vector<Chord>{kCtrlW})) << "not listening: keys are shortcuts";
    editing.listen(Action::Save);
    EXPECT_TRUE(editing.capturing());
    EXPECT_TRUE(editing.takeKeys(keymap, std::vector<Chord>{kCtrlW}));
    EXPECT_EQ(keymap.chordFor(Action::Save), kCtrlW);
    EXPECT_EQ(keymap.actionFor(kCtrlS), std::nullopt) << "Save's old chord is free";
    EXPECT_FALSE(editing.capturing());
    EXPECT_EQ(editing.note(), "Save is now Ctrl+W");
}

TEST(KeymapEditing, EscapeCancelsListeningAndChangesNothing) {
    Keymap keymap = Keymap::defaults();
    KeymapEditing editing;
    editing.listen(Action::Save);
    EXPECT_FALSE(editing.takeKeys(keymap, std::vector<Chord>{kEscape, kCtrlW}));
    EXPECT_EQ(keymap, Keymap::defaults());
    EXPECT_FALSE(editing.capturing());
}

TEST(KeymapEditing, AChordAnotherActionHasAsksAndReplaceMovesIt) {
    Keymap keymap = Keymap::defaults();
    KeymapEditing editing;
    editing.listen(Action::Quit);
    EXPECT_FALSE(editing.takeKeys(keymap, std::vector<Chord>{kCtrlS})) << "a question, not a change";
    ASSERT_TRUE(editing.conflict().has_value());
    EXPECT_EQ(editing.conflict()->owner, Action::Save);
    EXPECT_EQ(editing.conflict()->action, Action::Quit);
    EXPECT_TRUE(editing.capturing()) << "keys are answers while it asks";
    EXPECT_FALSE(editing.takeKeys(keymap, std::vector<Chord>{kCtrlW})) << "only Escape answers by key";
    EXPECT_EQ(keymap, Keymap::defaults());
    EXPECT_TRUE(editing.replace(keymap));
    EXPECT_EQ(keymap.chordFor(Action::Quit), kCtrlS);
    EXPECT_EQ(keymap.chordFor(Action::Save), std::nullopt);
    EXPECT_EQ(editing.note(), "Quit is now Ctrl+S; Save is unbound");
    EXPECT_FALSE(editing.replace(keymap)) << "no question left";
}

TEST(KeymapEditing, CancelOrEscapeLeavesAConflictUnanswered) {
    Keymap keymap = Keymap::defaults();
    KeymapEditing editing;
    ASSERT_FALSE(editing.offer(keymap, Action::Quit, kCtrlS));
    editing.cancel();
    EXPECT_FALSE(editing.conflict().has_value());
    ASSERT_FALSE(editing.offer(keymap, Action::Quit, kCtrlS));
    EXPECT_FALSE(editing.takeKeys(keymap, std::vector<Chord>{kEscape}));
    EXPECT_FALSE(editing.conflict().has_value());
    EXPECT_EQ(keymap, Keymap::defaults());
}

TEST(KeymapEditing, ClearDefaultAndResetAll) {
    Keymap keymap = Keymap::defaults();
    KeymapEditing editing;
    EXPECT_TRUE(editing.clear(keymap, Action::Save));
    EXPECT_EQ(keymap.chordFor(Action::Save), std::nullopt);
    EXPECT_EQ(editing.note(), "Save is unbound");
    EXPECT_FALSE(editing.clear(keymap, Action::Save)) << "already unbound";
    EXPECT_TRUE(editing.restoreDefault(keymap, Action::Save));
    EXPECT_EQ(keymap.chordFor(Action::Save), kCtrlS);
    EXPECT_FALSE(editing.restoreDefault(keymap, Action::Save)) << "already the default";
    // A default another action took meanwhile is a question, as any chord is.
    ASSERT_TRUE(editing.clear(keymap, Action::Save));
    editing.listen(Action::Quit);
    ASSERT_TRUE(editing.takeKeys(keymap, std::vector<Chord>{kCtrlS}));  // Ctrl+S is free: no question
    EXPECT_EQ(keymap.chordFor(Action::Quit), kCtrlS);
    EXPECT_FALSE(editing.restoreDefault(keymap, Action::Save));
    ASSERT_TRUE(editing.conflict().has_value());
    EXPECT_EQ(editing.conflict()->owner, Action::Quit);
    EXPECT_TRUE(editing.resetAll(keymap));
    EXPECT_EQ(keymap, Keymap::defaults());
    EXPECT_FALSE(editing.conflict().has_value());
    EXPECT_FALSE(editing.resetAll(keymap)) << "nothing to reset";
}

}  // namespace
}  // namespace sf::editor
