#include "app/edit.hpp"
#include "app/history.hpp"
#include "app/layers.hpp"

#include <sketchform/anim/keyframes.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace sf::editor {
namespace {

Component lathe(const std::string& name = "vase") {
    Component c = starterLathe(name);
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 8;
    return c;
}

sf::Key keyOf(float frame, const Component& c, EasingKind easing = EasingKind::Linear) {
    sf::Key k;
    k.frame = frame;
    k.inputs = inputsOf(c);
    k.easing.kind = easing;
    return k;
}

// A lathe keyed at frames 1 (sample length 0.25, x = 0, Sine to the next key) and 11 (sample length
// 0.45, x = 10, Elastic, unused on the last key). Its own saved inputs are those of frame 1.
struct Animated {
    EditorSession session;
    ComponentId id = kNoComponent;
};

Animated animated() {
    Animated a;
    Component base = lathe();
    Component later = base;
    later.lathe.sampleLength = 0.45f;
    later.transform.translate.x = 10.0f;
    base.track.keys = {keyOf(1.0f, base, EasingKind::Sine), keyOf(11.0f, later, EasingKind::Elastic)};
    a.id = *a.session.addComponent(base, "Add lathe");
    return a;
}

const Component& in(const EditorSession& session, ComponentId id) {
    return *session.document().find(id);
}

// Equal content: every field but the revision, which every Document::update bumps (an undo included).
::testing::AssertionResult sameContent(Component a, Component b) {
    a.revision = 0;
    b.revision = 0;
    if (a == b) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << a.name << "' and '" << b.name << "' differ";
}

TEST(ShownAt, IsTheComponentItselfWhenStatic) {
    const Component c = lathe();
    EXPECT_EQ(shownAt(c, 5.0f), c);
}

TEST(ShownAt, PosesAnAnimatedComponentAndKeepsItsKeys) {
    Animated a = animated();
    const Component& base = in(a.session, a.id);
    const Component at1 = shownAt(base, 1.0f);
    EXPECT_FLOAT_EQ(at1.lathe.sampleLength, 0.25f);
    const Component at11 = shownAt(base, 11.0f);
    EXPECT_FLOAT_EQ(at11.lathe.sampleLength, 0.45f);
    EXPECT_FLOAT_EQ(at11.transform.translate.x, 10.0f);
    const Component mid = shownAt(base, 6.0f);  // u = 0.5, Sine: t = 0.5
    EXPECT_NEAR(mid.transform.translate.x, 5.0f, 1e-5f);
    EXPECT_EQ(mid.track, base.track) << "the panels show the keys too";
    EXPECT_EQ(mid.name, base.name);
}

TEST(ApplyEdit, EditsAStaticComponentInPlace) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    Component edited = shownAt(in(session, id), 7.0f);
    edited.lathe.sampleLength = 0.3f;
    edited.colour = {0.1f, 0.2f, 0.3f};
    ASSERT_TRUE(applyEdit(session, id, edited, 7.0f, "Sample length").ok());
    const Component& now = in(session, id);
    EXPECT_FLOAT_EQ(now.lathe.sampleLength, 0.3f);
    EXPECT_EQ(now.colour, (glm::vec3{0.1f, 0.2f, 0.3f}));
    EXPECT_TRUE(now.track.keys.empty()) << "a static component is not keyed by an edit";
    EXPECT_EQ(session.undoSteps(), 2u);
    EXPECT_EQ(session.undoLabel(), "Sample length");
}

TEST(ApplyEdit, IgnoresKeysInTheEditedCopyOfAStaticComponent) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    Component edited = in(session, id);
    edited.track.keys = {keyOf(3.0f, edited)};
    ASSERT_TRUE(applyEdit(session, id, edited, 3.0f, "Edit").ok());
    EXPECT_TRUE(in(session, id).track.keys.empty()) << "keys change through the key functions only";
}

TEST(ApplyEdit, AnimatedEditBetweenKeysAddsAKeyWithTheEarlierKeysEasing) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    Component edited = shownAt(before, 6.0f);
    edited.lathe.sampleLength = 0.3f;
    ASSERT_TRUE(applyEdit(a.session, a.id, edited, 6.0f, "Sample length").ok());
    const Component& now = in(a.session, a.id);
    ASSERT_EQ(now.track.keys.size(), 3u);
    const sf::Key& added = now.track.keys[1];
    EXPECT_FLOAT_EQ(added.frame, 6.0f);
    EXPECT_EQ(added.easing.kind, EasingKind::Sine) << "it splits a Sine segment, and keeps its character";
    EXPECT_FLOAT_EQ(added.inputs.lathe.sampleLength, 0.3f);
    EXPECT_NEAR(added.inputs.transform.translate.x, 5.0f, 1e-5f) << "the rest is the pose at the frame";
    EXPECT_EQ(now.track.keys[0], before.track.keys[0]);
    EXPECT_EQ(now.track.keys[2], before.track.keys[1]);
    EXPECT_EQ(now.lathe, before.lathe) << "the component's own inputs do not change";
    EXPECT_EQ(now.transform, before.transform);
    EXPECT_FLOAT_EQ(shownAt(now, 6.0f).lathe.sampleLength, 0.3f);
}

TEST(ApplyEdit, AnimatedEditBeforeTheFirstKeyAddsALinearKey) {
    Animated a = animated();
    Component edited = shownAt(in(a.session, a.id), -4.0f);
    edited.colour = {1.0f, 0.0f, 0.0f};
    ASSERT_TRUE(applyEdit(a.session, a.id, edited, -4.0f, "Colour").ok());
    const Component& now = in(a.session, a.id);
    ASSERT_EQ(now.track.keys.size(), 3u);
    EXPECT_FLOAT_EQ(now.track.keys[0].frame, -4.0f);
    EXPECT_EQ(now.track.keys[0].easing.kind, EasingKind::Linear) << "no segment to take an easing from";
    EXPECT_EQ(now.track.keys[0].inputs.colour, (glm::vec3{1.0f, 0.0f, 0.0f}));
}

TEST(ApplyEdit, AnimatedEditAtAKeyReplacesItKeepingItsEasing) {
    Animated a = animated();
    Component edited = shownAt(in(a.session, a.id), 11.0f);
    edited.lathe.pointsPerRing = 12;
    ASSERT_TRUE(applyEdit(a.session, a.id, edited, 11.0f, "Points per ring").ok());
    const Component& now = in(a.session, a.id);
    ASSERT_EQ(now.track.keys.size(), 2u);
    EXPECT_FLOAT_EQ(now.track.keys[1].frame, 11.0f);
    EXPECT_EQ(now.track.keys[1].inputs.lathe.pointsPerRing, 12);
    EXPECT_FLOAT_EQ(now.track.keys[1].inputs.lathe.sampleLength, 0.45f);
    EXPECT_EQ(now.track.keys[1].easing.kind, EasingKind::Elastic);
    EXPECT_EQ(now.track.keys[0].inputs.lathe.pointsPerRing, 8) << "the other key is untouched";
}

TEST(ApplyEdit, NameParentAndTopologyGoToTheComponentItself) {
    Animated a = animated();
    const ComponentId parent = *a.session.addComponent(lathe("base"), "Add lathe");
    Component edited = shownAt(in(a.session, a.id), 1.0f);
    edited.name = "jar";
    edited.parent = parent;
    edited.track.constantTopology = true;
    ASSERT_TRUE(applyEdit(a.session, a.id, edited, 1.0f, "Rename").ok());
    const Component& now = in(a.session, a.id);
    EXPECT_EQ(now.name, "jar");
    EXPECT_EQ(now.parent, parent);
    EXPECT_TRUE(now.track.constantTopology);
    EXPECT_EQ(now.track.keys.size(), 2u) << "at a key's frame, no key is added";
    EXPECT_EQ(shownAt(now, 6.0f).name, "jar") << "every frame shows the new name";
}

TEST(ApplyEdit, ADragIsOneUndoStep) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    const std::size_t steps = a.session.undoSteps();
    ASSERT_TRUE(a.session.begin("Lean").ok());
    for (int i = 1; i <= 10; ++i) {
        Component edited = shownAt(in(a.session, a.id), 6.0f);
        edited.lathe.lean = 0.1f * static_cast<float>(i);
        ASSERT_TRUE(applyEdit(a.session, a.id, edited, 6.0f, "Lean").ok());
    }
    EXPECT_TRUE(a.session.commit());
    EXPECT_EQ(a.session.undoSteps(), steps + 1);
    EXPECT_EQ(a.session.undoLabel(), "Lean");
    const Component& now = in(a.session, a.id);
    ASSERT_EQ(now.track.keys.size(), 3u) << "the key added by the first frame is replaced by the others";
    EXPECT_FLOAT_EQ(now.track.keys[1].inputs.lathe.lean, 1.0f);
    EXPECT_EQ(now.track.keys[1].easing.kind, EasingKind::Sine);
    EXPECT_TRUE(a.session.undo());
    EXPECT_TRUE(sameContent(in(a.session, a.id), before))
        << "one undo takes the whole drag back, key included";
}

TEST(ApplyEdit, StaticEditUndoesInOneStep) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    const Component before = in(session, id);
    Component edited = before;
    edited.transform.rotateDegrees.y = 45.0f;
    ASSERT_TRUE(applyEdit(session, id, edited, 1.0f, "Rotate").ok());
    EXPECT_TRUE(session.undo());
    EXPECT_TRUE(sameContent(in(session, id), before));
}

TEST(ApplyEdit, RejectsABadFrameChangingNothing) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    const std::size_t steps = a.session.undoSteps();
    Component edited = shownAt(before, 6.0f);
    edited.lathe.lean = 0.5f;
    for (const float frame : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                              2.0f * kMaxFrame}) {
        Result<void> done = applyEdit(a.session, a.id, edited, frame, "Lean");
        ASSERT_FALSE(done.ok()) << frame;
        EXPECT_NE(done.error().message.find("frame"), std::string::npos) << done.error().message;
    }
    EXPECT_TRUE(sameContent(in(a.session, a.id), before));
    EXPECT_EQ(a.session.undoSteps(), steps);
}

// Renaming on an in-between frame changes the name only: no key is added, so the motion stays as it was.
TEST(ApplyEdit, ARenameBetweenKeysAddsNoKey) {
    Animated a = animated();
    Component edited = shownAt(in(a.session, a.id), 6.0f);
    edited.name = "jar";
    ASSERT_TRUE(applyEdit(a.session, a.id, edited, 6.0f, "Rename").ok());
    const Component& now = in(a.session, a.id);
    EXPECT_EQ(now.name, "jar");
    EXPECT_EQ(now.track.keys.size(), 2u);
    EXPECT_EQ(now.track.keys[0].easing.kind, EasingKind::Sine) << "the segment keeps its easing";
}

TEST(ApplyEdit, AStaticComponentKeepsTheConstantTopologyFlagItWasGiven) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    Component edited = in(session, id);
    edited.track.constantTopology = true;
    ASSERT_TRUE(applyEdit(session, id, edited, 1.0f, "Constant topology").ok());
    EXPECT_TRUE(in(session, id).track.constantTopology);
    EXPECT_TRUE(in(session, id).track.keys.empty());
}

TEST(ApplyEdit, TheSubdivisionLevelIsTheComponentsOwnAndNeverKeyed) {
    Animated a = animated();
    const std::size_t steps = a.session.undoSteps();
    Component edited = shownAt(in(a.session, a.id), 6.0f);
    edited.subdivision = 2;
    ASSERT_TRUE(applyEdit(a.session, a.id, edited, 6.0f, "Subdivision").ok());
    EXPECT_EQ(in(a.session, a.id).subdivision, 2);
    EXPECT_EQ(in(a.session, a.id).track.keys.size(), 2u) << "a change of topology adds no key";
    EXPECT_EQ(shownAt(in(a.session, a.id), 3.0f).subdivision, 2) << "every frame has it";
    EXPECT_EQ(a.session.undoSteps(), steps + 1);
    ASSERT_TRUE(a.session.undo());
    EXPECT_EQ(in(a.session, a.id).subdivision, 0);
    edited.subdivision = 4;  // past kMaxSubdivisionLevel: refused, nothing changes
    EXPECT_FALSE(applyEdit(a.session, a.id, edited, 6.0f, "Subdivision").ok());
    EXPECT_EQ(in(a.session, a.id).subdivision, 0);
}

TEST(ApplyEdit, AStaticComponentRejectsABadFrameToo) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    const Component before = in(session, id);
    Component edited = before;
    edited.lathe.lean = 0.5f;
    EXPECT_FALSE(applyEdit(session, id, edited, std::numeric_limits<float>::quiet_NaN(), "Lean").ok());
    EXPECT_TRUE(sameContent(in(session, id), before));
}

TEST(ApplyEdit, RejectsAnUnknownIdAndAChangeOfKind) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    const std::size_t steps = a.session.undoSteps();
    Result<void> unknown = applyEdit(a.session, a.id + 100, before, 1.0f, "Edit");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("no component"), std::string::npos) << unknown.error().message;
    Component sweep = starterSweep("s");
    Result<void> kind = applyEdit(a.session, a.id, sweep, 1.0f, "Edit");
    ASSERT_FALSE(kind.ok());
    EXPECT_NE(kind.error().message.find("kind"), std::string::npos) << kind.error().message;
    EXPECT_TRUE(sameContent(in(a.session, a.id), before));
    EXPECT_EQ(a.session.undoSteps(), steps);
}

TEST(ApplyEdit, RefusesAnEditTheSessionRefuses) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    const Component before = in(session, id);
    Component edited = before;
    edited.lathe.sampleLength = 1e-7f;  // far past the vertex limit
    edited.lathe.pointsPerRing = kMaxPointsPerRing;
    EXPECT_FALSE(applyEdit(session, id, edited, 1.0f, "Sample length").ok());
    EXPECT_TRUE(sameContent(in(session, id), before));

    Animated a = animated();
    const Component keyed = in(a.session, a.id);
    Component bad = shownAt(keyed, 6.0f);
    bad.lathe.sampleLength = 1e-7f;
    bad.lathe.pointsPerRing = kMaxPointsPerRing;
    EXPECT_FALSE(applyEdit(a.session, a.id, bad, 6.0f, "Sample length").ok()) << "a bad key is refused too";
    EXPECT_TRUE(sameContent(in(a.session, a.id), keyed));
}

TEST(AddKeyAt, KeysAStaticComponentWithItsCurrentInputs) {
    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    const Component before = in(session, id);
    ASSERT_TRUE(addKeyAt(session, id, 5.0f).ok());
    const Component& now = in(session, id);
    ASSERT_EQ(now.track.keys.size(), 1u);
    EXPECT_FLOAT_EQ(now.track.keys[0].frame, 5.0f);
    EXPECT_EQ(now.track.keys[0].inputs, inputsOf(before));
    EXPECT_EQ(now.track.keys[0].easing.kind, EasingKind::Linear);
    EXPECT_EQ(session.undoLabel(), "Add key");
    EXPECT_TRUE(session.undo());
    EXPECT_TRUE(in(session, id).track.keys.empty());
}

TEST(AddKeyAt, KeysAnAnimatedComponentsPoseBetweenKeys) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    ASSERT_TRUE(addKeyAt(a.session, a.id, 6.0f).ok());
    const Component& now = in(a.session, a.id);
    ASSERT_EQ(now.track.keys.size(), 3u);
    const sf::Key& added = now.track.keys[1];
    EXPECT_FLOAT_EQ(added.frame, 6.0f);
    EXPECT_EQ(added.inputs, inputsOf(shownAt(before, 6.0f))) << "the pose at the frame, as it was shown";
    EXPECT_EQ(added.easing.kind, EasingKind::Sine);
}

TEST(AddKeyAt, AtAnExistingKeyRecordsNothing) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    const std::size_t steps = a.session.undoSteps();
    ASSERT_TRUE(addKeyAt(a.session, a.id, 11.0f).ok());
    EXPECT_TRUE(sameContent(in(a.session, a.id), before)) << "the key already holds that pose";
    EXPECT_EQ(a.session.undoSteps(), steps);
}

TEST(AddKeyAt, RejectsABadFrameAndAnUnknownId) {
    Animated a = animated();
    const Component before = in(a.session, a.id);
    EXPECT_FALSE(addKeyAt(a.session, a.id, std::numeric_limits<float>::quiet_NaN()).ok());
    EXPECT_FALSE(addKeyAt(a.session, a.id, -2.0f * kMaxFrame).ok());
    EXPECT_FALSE(addKeyAt(a.session, a.id + 100, 3.0f).ok());
    EXPECT_TRUE(sameContent(in(a.session, a.id), before));

    EditorSession session;
    const ComponentId id = *session.addComponent(lathe(), "Add lathe");
    EXPECT_FALSE(addKeyAt(session, id, std::numeric_limits<float>::infinity()).ok());
    EXPECT_TRUE(in(session, id).track.keys.empty());
}

TEST(MirrorComponent, AddsAMirrorAsOneUndoStep) {
    EditorSession session;
    Component arm = lathe("arm");
    arm.colour = {0.2f, 0.4f, 0.6f};
    arm.transform.translate = {2, 0, 0};
    const ComponentId source = *session.addComponent(arm);
    const std::size_t steps = session.undoSteps();
    Result<ComponentId> made = mirrorComponent(session, source, 0);
    ASSERT_TRUE(made.ok()) << made.error().message;
    const Component* mirror = session.document().find(*made);
    ASSERT_NE(mirror, nullptr);
    EXPECT_EQ(mirror->name, "arm mirror");
    EXPECT_EQ(mirror->mirrorOf, source);
    EXPECT_EQ(mirror->mirrorAxis, 0);
    EXPECT_EQ(mirror->lathe, arm.lathe);
    EXPECT_EQ(mirror->colour, arm.colour);
    EXPECT_EQ(mirror->parent, kNoComponent);
    EXPECT_TRUE(mirror->track.keys.empty());
    EXPECT_FLOAT_EQ((session.document().worldMatrix(*made) * glm::vec4(0, 0, 0, 1)).x, -2.0f);
    EXPECT_EQ(session.undoSteps(), steps + 1);
    EXPECT_EQ(session.undoLabel(), "Mirror");
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(*made), nullptr);
    EXPECT_EQ(session.document().size(), 1u);
}

TEST(MirrorComponent, RefusesAMirrorSourceAndABadAxis) {
    EditorSession session;
    const ComponentId source = *session.addComponent(lathe("arm"));
    const ComponentId mirror = *mirrorComponent(session, source, 1);
    const std::size_t steps = session.undoSteps();
    Result<ComponentId> again = mirrorComponent(session, mirror, 0);
    ASSERT_FALSE(again.ok());
    EXPECT_EQ(again.error().message, "'arm mirror' is a mirror of 'arm': mirror 'arm' instead");
    EXPECT_FALSE(mirrorComponent(session, source, 3).ok());
    EXPECT_FALSE(mirrorComponent(session, source, -1).ok());
    EXPECT_FALSE(mirrorComponent(session, 99, 0).ok());
    EXPECT_EQ(session.undoSteps(), steps) << "nothing refused was recorded";
    EXPECT_EQ(session.document().size(), 2u);
}

TEST(MirrorComponent, ANameAtTheLimitIsShortenedToFit) {
    EditorSession session;
    const ComponentId source = *session.addComponent(lathe(std::string(kMaxNameLength, 'a')));
    Result<ComponentId> made = mirrorComponent(session, source, 0);
    ASSERT_TRUE(made.ok()) << made.error().message;
    const std::string& name = session.document().find(*made)->name;
    EXPECT_EQ(name.size(), kMaxNameLength);
    EXPECT_TRUE(name.ends_with(" mirror"));
}

TEST(DetachMirror, KeepsTheSourcesCurrentShapeAndPlace) {
    EditorSession session;
    Component arm = lathe("arm");
    arm.transform.translate = {2, 1, 0};
    arm.transform.rotateDegrees = {0, 0, 30};
    const ComponentId source = *session.addComponent(arm);
    const ComponentId mirror = *mirrorComponent(session, source, 0);
    Component edited = *session.document().find(source);
    edited.lathe.lean = 0.5f;
    ASSERT_TRUE(session.updateComponent(source, edited).ok());
    const glm::mat4 shown = session.document().worldMatrix(mirror);
    ASSERT_TRUE(detachMirror(session, mirror).ok());
    const Component* detached = session.document().find(mirror);
    EXPECT_EQ(detached->mirrorOf, kNoComponent);
    EXPECT_EQ(detached->lathe, edited.lathe);
    EXPECT_EQ(session.undoLabel(), "Detach mirror");
    const glm::mat4 now = session.document().worldMatrix(mirror);
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(now[c][r], shown[c][r], 1e-5f);
    }
    // Now ordinary: an edit of the old source no longer reaches it.
    edited.lathe.lean = 0.9f;
    ASSERT_TRUE(session.updateComponent(source, edited).ok());
    EXPECT_FLOAT_EQ(session.document().find(mirror)->lathe.lean, 0.5f);
    EXPECT_FALSE(detachMirror(session, mirror).ok()) << "no longer a mirror";
    EXPECT_FALSE(detachMirror(session, 99).ok());
}

}  // namespace
}  // namespace sf::editor
