#include "app/selection.hpp"

#include "app/layers.hpp"

#include <gtest/gtest.h>

namespace sf::editor {
namespace {

TEST(Selection, AClickSelectsOneAndShiftClickTogglesMembers) {
    Selection s;
    clickSelect(s, 3, false);
    EXPECT_EQ(s, (Selection{3, {}}));
    clickSelect(s, 5, true);
    EXPECT_EQ(s, (Selection{5, {3}})) << "joins and becomes active";
    clickSelect(s, 7, true);
    EXPECT_EQ(s, (Selection{7, {3, 5}}));
    clickSelect(s, 3, true);
    EXPECT_EQ(s, (Selection{7, {5}})) << "a member leaves";
    clickSelect(s, 7, true);
    EXPECT_EQ(s, (Selection{5, {}})) << "the active one leaves, the last added takes over";
    clickSelect(s, kNoComponent, true);
    EXPECT_EQ(s, (Selection{5, {}})) << "shift+click on nothing changes nothing";
    clickSelect(s, 5, true);
    EXPECT_EQ(s, (Selection{kNoComponent, {}}));
    clickSelect(s, 2, true);
    EXPECT_EQ(s, (Selection{2, {}}));
    clickSelect(s, 9, false);
    EXPECT_EQ(s, (Selection{9, {}})) << "a plain click replaces";
    clickSelect(s, kNoComponent, false);
    EXPECT_EQ(s, (Selection{}));
    EXPECT_FALSE(isSelected(s, kNoComponent));
}

TEST(Selection, MembersAreWhatIsStillInTheDocumentActiveFirst) {
    Document doc;
    const ComponentId a = *doc.add(starterLathe("A"));
    const ComponentId b = *doc.add(starterLathe("B"));
    const ComponentId c = *doc.add(starterLathe("C"));
    Selection s{b, {a, c, 99}};
    EXPECT_EQ(members(s, doc), (std::vector<ComponentId>{b, a, c}));
    EXPECT_EQ(s.others, (std::vector<ComponentId>{a, c})) << "99 is gone";
    ASSERT_TRUE(doc.remove(b).ok());
    EXPECT_EQ(members(s, doc), (std::vector<ComponentId>{a, c})) << "the active one vanished: the next leads";
    EXPECT_EQ(s.active, a);
    EXPECT_TRUE(isSelected(s, c));
    EXPECT_FALSE(isSelected(s, b));
}

}  // namespace
}  // namespace sf::editor
