// The components panel's Fuse takes the selected subtree, or every visible component
// (app/fuse_selection.hpp).
#include "app/fuse_selection.hpp"

#include <gtest/gtest.h>

namespace sf::editor {
namespace {

Component lathe(const char* name, ComponentId parent = kNoComponent, bool visible = true) {
    Component c;
    c.name = name;
    c.lathe.profile.points = {{0.0f, 0.5f}, {1.0f, 0.5f}};
    c.parent = parent;
    c.visible = visible;
    return c;
}

TEST(FuseSelection, NothingSelectedTakesEveryVisibleComponent) {
    Document doc;
    const ComponentId a = *doc.add(lathe("a"));
    const ComponentId b = *doc.add(lathe("b", kNoComponent, false));
    const ComponentId c = *doc.add(lathe("c", b));  // visible child of a hidden parent
    EXPECT_EQ(fuseSelection(doc, kNoComponent), (std::vector<ComponentId>{a, c}));
    EXPECT_EQ(fuseSelection(doc, 999), (std::vector<ComponentId>{a, c}));  // a stale selection
}

TEST(FuseSelection, ASelectionTakesItsVisibleDescendantsAndItself) {
    Document doc;
    const ComponentId body = *doc.add(lathe("body", kNoComponent, false));
    const ComponentId arm = *doc.add(lathe("arm", body));
    const ComponentId hand = *doc.add(lathe("hand", arm, false));
    const ComponentId finger = *doc.add(lathe("finger", hand));
    const ComponentId other = *doc.add(lathe("other"));
    // A child before its parent in document order: `other` re-parented under the later `late`.
    const ComponentId late = *doc.add(lathe("late"));
    ASSERT_TRUE(doc.setParent(other, late).ok());
    EXPECT_EQ(fuseSelection(doc, body), (std::vector<ComponentId>{body, arm, finger}));
    EXPECT_EQ(fuseSelection(doc, hand), (std::vector<ComponentId>{hand, finger}));
    EXPECT_EQ(fuseSelection(doc, late), (std::vector<ComponentId>{other, late}));
}

}  // namespace
}  // namespace sf::editor
