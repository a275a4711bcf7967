#include <sketchform/anim/evaluate.hpp>
#include <sketchform/anim/interpolate.hpp>

#include "anim/anim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace sf {
namespace {

using testing::keyAt;
using testing::latheComponent;
using testing::sweepComponent;

Component leaned(float lean) {
    Component c = latheComponent();
    c.lathe.lean = lean;
    return c;
}

TEST(Evaluate, ComponentWithoutKeysIsStatic) {
    const Component base = leaned(0.3f);
    const Result<Component> c = evaluateAt(base, Track{}, 12.0f);
    ASSERT_TRUE(c);
    EXPECT_EQ(*c, base);
}

TEST(Evaluate, FramesBeforeTheFirstKeyAndAfterTheLastHoldThem) {
    Component base = leaned(0.0f);
    base.id = 4;
    base.name = "arm";
    const Track track{{keyAt(10, leaned(1.0f)), keyAt(20, leaned(2.0f))}, false};
    EXPECT_EQ(evaluateAt(base, track, -100.0f)->lathe.lean, 1.0f);
    EXPECT_EQ(evaluateAt(base, track, 10.0f)->lathe.lean, 1.0f);
    EXPECT_EQ(evaluateAt(base, track, 20.0f)->lathe.lean, 2.0f);
    EXPECT_EQ(evaluateAt(base, track, 1e6f)->lathe.lean, 2.0f);
    const Component mid = *evaluateAt(base, track, 12.5f);
    EXPECT_FLOAT_EQ(mid.lathe.lean, 1.25f);
    EXPECT_EQ(mid.id, 4u) << "identity stays the base's";
    EXPECT_EQ(mid.name, "arm");
}

TEST(Evaluate, EachSegmentUsesTheEasingOfTheKeyItStartsAt) {
    Track track{{keyAt(0, leaned(0.0f), EasingKind::Linear), keyAt(10, leaned(1.0f), EasingKind::Sine),
                 keyAt(20, leaned(2.0f))},
                false};
    EXPECT_FLOAT_EQ(evaluateAt(latheComponent(), track, 2.5f)->lathe.lean, 0.25f);
    // Sine at u = 0.25: (1 - cos(pi/4)) / 2.
    EXPECT_NEAR(evaluateAt(latheComponent(), track, 12.5f)->lathe.lean, 1.0f + 0.5f - 0.5f * std::sqrt(0.5f),
                1e-6f);
}

TEST(Evaluate, RunCycleMiddleFrameComesOnlyFromInterpolation) {
    // The paper's Figure 15: keys on frames 1 and 3 only, frame 2 is t = 0.5.
    Component stride = latheComponent({{0, 1}, {2, 1}});
    stride.transform.rotateDegrees = {0, 0, -30};
    Component reach = latheComponent({{0, 3}, {1, 3.5f}, {2, 3}});
    reach.transform.rotateDegrees = {0, 0, 30};
    const Track track{{keyAt(1, stride), keyAt(3, reach)}, false};
    const Component middle = *evaluateAt(stride, track, 2.0f);
    EXPECT_EQ(middle.lathe,
              interpolateInputs(ComponentKind::Lathe, inputsOf(stride), inputsOf(reach), 0.5f).lathe);
    EXPECT_EQ(middle.transform.rotateDegrees, glm::vec3(0));
    EXPECT_NE(middle.lathe, stride.lathe);
    EXPECT_NE(middle.lathe, reach.lathe);
}

TEST(Evaluate, HoldSegmentGivesBitwiseIdenticalComponentsAtEveryFrame) {
    Component a = latheComponent({{0, 1}, {0.7f, 1.6f}, {2, 1}});
    a.lathe.yOffset = Polyline{{{2, 0}, {0, 1}}, false};
    Component b = latheComponent({{0, 2}, {2, 3}});
    b.transform.translate = {5, 0, 0};
    for (bool constant : {false, true}) {
        const Track track{{keyAt(0, a, EasingKind::Stepped), keyAt(24, b)}, constant};
        const Component first = *evaluateAt(a, track, 0.0f);
        for (int f = 0; f < 24; ++f) {
            const Component c = *evaluateAt(a, track, static_cast<float>(f) + 0.5f);
            EXPECT_EQ(c, first) << "frame " << f << (constant ? " constant topology" : "");
            ASSERT_EQ(c.lathe.profile.size(), first.lathe.profile.size());
            EXPECT_EQ(std::memcmp(c.lathe.profile.points.data(), first.lathe.profile.points.data(),
                                  sizeof(glm::vec2) * c.lathe.profile.size()),
                      0);
        }
        if (!constant) {
            EXPECT_EQ(first, a) << "the hold is the key itself";
        }
        EXPECT_EQ(evaluateAt(a, track, 24.0f)->transform.translate.x, 5.0f) << "the next key still arrives";
    }
}

TEST(Evaluate, ConstantTopologyKeepsTheVertexCountAtEveryFrame) {
    // Profiles of different lengths (2 and about 6.5 units) and point counts: without the lock the ring
    // count would grow from 9 to 27.
    Component a = latheComponent({{0, 1}, {2, 1}});
    a.lathe.pointsPerRing = 12;
    Component b = latheComponent({{0, 1}, {1, 2}, {2.5f, 0.5f}, {4, 2}, {6, 1}});
    b.lathe.pointsPerRing = 24;
    b.lathe.capEnd = true;
    const Track track{{keyAt(0, a, EasingKind::Elastic), keyAt(29, b)}, true};
    Mesh first;
    ASSERT_TRUE(generateComponent(*evaluateAt(a, track, 0.0f), first));
    ASSERT_EQ(first.positions.size(), 9u * 12u);
    for (int f = 0; f < 30; ++f) {
        const Result<Component> c = evaluateAt(a, track, static_cast<float>(f));
        ASSERT_TRUE(c) << c.error().message;
        Mesh mesh;
        ASSERT_TRUE(generateComponent(*c, mesh));
        EXPECT_EQ(mesh.positions.size(), first.positions.size()) << "frame " << f;
        EXPECT_EQ(mesh.faceCount(), first.faceCount()) << "frame " << f;
    }
    // Without the lock the topology changes, and that works too.
    Track free = track;
    free.constantTopology = false;
    Mesh last;
    ASSERT_TRUE(generateComponent(*evaluateAt(a, free, 29.0f), last));
    EXPECT_NE(last.positions.size(), first.positions.size());
}

TEST(Evaluate, ConstantTopologyHoldsWhileTwistScaleAndGradientChange) {
    Component a = latheComponent({{0, 1}, {2, 1}, {4, 1}});
    a.lathe.pointsPerRing = 12;
    Component b = a;
    b.lathe.along.twist = Polyline{{{0, 0}, {0.3f, 40}, {0.7f, -20}, {1, 360}}, false};
    b.lathe.along.scale = Polyline{{{0, 1}, {1, 0}}, false};
    b.lathe.along.colours = {{0.0f, {1, 0, 0}}, {0.5f, {0, 1, 0}}, {1.0f, {0, 0, 1}}};
    const Track track{{keyAt(0, a, EasingKind::Elastic), keyAt(29, b)}, true};
    Mesh first;
    ASSERT_TRUE(generateComponent(*evaluateAt(a, track, 0.0f), first));
    EXPECT_TRUE(first.colours.empty());
    for (int f = 1; f < 30; ++f) {
        const Result<Component> c = evaluateAt(a, track, static_cast<float>(f));
        ASSERT_TRUE(c) << c.error().message;
        EXPECT_EQ(c->lathe.along.twist.size(), 4u) << "resampled to the most points any key has";
        Mesh mesh;
        ASSERT_TRUE(generateComponent(*c, mesh)) << "frame " << f;
        EXPECT_EQ(mesh.positions.size(), first.positions.size()) << "frame " << f;
        EXPECT_EQ(mesh.colours.size(), mesh.positions.size()) << "frame " << f;
    }
}

TEST(Evaluate, ConstantTopologyHoldsASweepsRingCount) {
    Component a = sweepComponent(1.0f);
    Component b = sweepComponent(2.0f);
    b.sweep.central = Polyline{{{0.5f, 0}, {2, 0.3f}, {3.8f, 0}}, false};
    b.sweep.sampleLength = 0.1f;
    const Track track{{keyAt(0, a), keyAt(10, b)}, true};
    Mesh first;
    ASSERT_TRUE(generateComponent(*evaluateAt(a, track, 0.0f), first));
    for (int f = 0; f <= 10; ++f) {
        Mesh mesh;
        const Result<Component> c = evaluateAt(a, track, static_cast<float>(f));
        ASSERT_TRUE(c) << c.error().message;
        ASSERT_TRUE(generateComponent(*c, mesh));
        EXPECT_EQ(mesh.positions.size(), first.positions.size()) << "frame " << f;
    }
}

TEST(Evaluate, DrawnEasingBouncesTheMorph) {
    Easing bouncy{EasingKind::Drawn, Polyline{{{0, 0}, {50, 150}, {100, 100}}, false}};
    Track track{{keyAt(0, leaned(0.0f)), keyAt(10, leaned(1.0f))}, false};
    track.keys[0].easing = bouncy;
    EXPECT_FLOAT_EQ(evaluateAt(latheComponent(), track, 5.0f)->lathe.lean, 1.5f);
}

TEST(Evaluate, RejectsANanFrame) {
    const Track track{{keyAt(0, latheComponent())}, false};
    const Result<Component> r = evaluateAt(latheComponent(), track, std::numeric_limits<float>::quiet_NaN());
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("not a finite number"), std::string::npos) << r.error().message;
}

TEST(Evaluate, RejectsDuplicateKeysNamingTheFrame) {
    const Track track{{keyAt(3, latheComponent()), keyAt(3, latheComponent())}, false};
    const Result<Component> r = evaluateAt(latheComponent(), track, 3.0f);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "frame 3: two keys are at frame 3; a frame can hold one key");
}

TEST(Evaluate, InterpolatedInputsThatDoNotValidateNameTheFrame) {
    Component bad = leaned(std::numeric_limits<float>::quiet_NaN());
    const Track track{{keyAt(0, leaned(0.0f)), keyAt(10, bad)}, false};
    const Result<Component> r = evaluateAt(latheComponent(), track, 4.0f);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message.rfind("frame 4: component 'lathe': lean", 0), 0u) << r.error().message;
    // A profile that collapses to a point on the way (mirror images meet).
    const Track collapsing{
        {keyAt(0, latheComponent({{0, 1}, {2, 1}})), keyAt(2, latheComponent({{2, 1}, {0, 1}}))}, false};
    const Result<Component> c = evaluateAt(latheComponent(), collapsing, 1.0f);
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().message.rfind("frame 1: ", 0), 0u) << c.error().message;
}

TEST(Evaluate, BadSegmentEasingIsAnErrorNotACrash) {
    Track track{{keyAt(0, leaned(0.0f)), keyAt(10, leaned(1.0f))}, false};
    track.keys[0].easing = Easing{EasingKind::Drawn, Polyline{{{0, 0}}, false}};
    const Result<Component> r = evaluateAt(latheComponent(), track, 5.0f);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("key at frame 0: drawn easing"), std::string::npos) << r.error().message;
    EXPECT_TRUE(evaluateAt(latheComponent(), track, 0.0f)) << "on the key itself the easing is not used";
}

TEST(PoseAt, PosesEveryComponentAtTheFrameAndClearsTheTracks) {
    Document doc;
    Component animated = leaned(0.0f);
    animated.name = "arm";
    animated.track.keys = {keyAt(10, leaned(1.0f)), keyAt(20, leaned(2.0f))};
    const ComponentId arm = *doc.add(animated);
    Component mover = latheComponent();
    mover.name = "mover";
    Component moved = mover;
    moved.transform.translate = {0, 4, 0};
    mover.track.keys = {keyAt(10, mover), keyAt(20, moved)};
    const ComponentId moving = *doc.add(mover);
    ASSERT_TRUE(doc.setParent(moving, arm));
    Component still = sweepComponent();
    const ComponentId stillId = *doc.add(still);
    Timeline timeline;
    timeline.endFrame = 30;
    doc.setTimeline(timeline);

    const Result<PosedDocument> posed = poseAt(doc, 15.0f);
    ASSERT_TRUE(posed) << posed.error().message;
    EXPECT_TRUE(posed->errors.empty());
    const Document& pose = posed->document;
    ASSERT_EQ(pose.size(), 3u);
    EXPECT_EQ(pose.timeline(), timeline);
    EXPECT_FLOAT_EQ(pose.find(arm)->lathe.lean, 1.5f);
    EXPECT_FLOAT_EQ(pose.find(moving)->transform.translate.y, 2.0f);
    EXPECT_EQ(pose.find(moving)->parent, arm);
    EXPECT_EQ(pose.find(moving)->name, "mover");
    EXPECT_EQ(pose.find(stillId)->sweep, doc.find(stillId)->sweep);
    for (const Component& c : pose.components()) EXPECT_TRUE(c.track.keys.empty()) << c.name;
}

TEST(PoseAt, AComponentThatFailsToEvaluateIsHiddenAndNamed) {
    Document doc;
    Component broken = leaned(0.0f);
    broken.name = "tangled";
    broken.track.keys = {keyAt(20, leaned(1.0f)), keyAt(10, leaned(2.0f))};  // out of order
    const ComponentId bad = *doc.add(broken);
    const ComponentId good = *doc.add(latheComponent());
    const Result<PosedDocument> posed = poseAt(doc, 15.0f);
    ASSERT_TRUE(posed) << posed.error().message;
    ASSERT_EQ(posed->errors.size(), 1u);
    EXPECT_TRUE(posed->errors.front().starts_with("tangled: frame 15")) << posed->errors.front();
    EXPECT_FALSE(posed->document.find(bad)->visible);
    EXPECT_EQ(posed->document.find(bad)->lathe, broken.lathe) << "keeps its saved inputs";
    EXPECT_TRUE(posed->document.find(good)->visible);
}

TEST(PoseAt, RejectsANonFiniteFrameForEveryAnimatedComponent) {
    Document doc;
    Component c = leaned(0.0f);
    c.track.keys = {keyAt(1, leaned(1.0f)), keyAt(2, leaned(2.0f))};
    ASSERT_TRUE(doc.add(c));
    const Result<PosedDocument> posed = poseAt(doc, std::numeric_limits<float>::quiet_NaN());
    ASSERT_TRUE(posed);
    EXPECT_EQ(posed->errors.size(), 1u);
}

TEST(PoseAt, AMirrorGetsThePosedSourcesShapeAndItsReflectedPlace) {
    Document doc;
    Component arm = leaned(0.0f);
    arm.name = "right arm";
    Component moved = leaned(2.0f);
    moved.transform.translate = {3, 0, 0};
    arm.track.keys = {keyAt(10, arm), keyAt(20, moved)};
    const ComponentId right = *doc.add(arm);
    Component mirror = latheComponent();
    mirror.name = "left arm";
    mirror.colour = {0.1f, 0.2f, 0.3f};
    mirror.mirrorOf = right;
    const ComponentId left = *doc.add(mirror);

    const Result<PosedDocument> posed = poseAt(doc, 15.0f);
    ASSERT_TRUE(posed) << posed.error().message;
    EXPECT_TRUE(posed->errors.empty());
    const Document& pose = posed->document;
    EXPECT_FLOAT_EQ(pose.find(right)->lathe.lean, 1.0f);
    EXPECT_EQ(pose.find(left)->lathe, pose.find(right)->lathe)
        << "the posed source's shape, not the saved one";
    EXPECT_NE(pose.find(left)->lathe, doc.find(left)->lathe);
    EXPECT_EQ(pose.find(left)->mirrorOf, right);
    EXPECT_EQ(pose.find(left)->colour, mirror.colour) << "its own colour";
    const glm::vec4 at = pose.worldMatrix(left) * glm::vec4(0, 0, 0, 1);
    EXPECT_FLOAT_EQ(at.x, -1.5f) << "the source's posed translation, reflected across x";
}

TEST(PoseAt, AMirrorOfASourceThatFailsIsHiddenToo) {
    Document doc;
    Component broken = leaned(0.0f);
    broken.name = "tangled";
    broken.track.keys = {keyAt(20, leaned(1.0f)), keyAt(10, leaned(2.0f))};  // out of order
    const ComponentId bad = *doc.add(broken);
    Component mirror = latheComponent();
    mirror.name = "twin";
    mirror.mirrorOf = bad;
    const ComponentId twin = *doc.add(mirror);
    const Result<PosedDocument> posed = poseAt(doc, 15.0f);
    ASSERT_TRUE(posed) << posed.error().message;
    ASSERT_EQ(posed->errors.size(), 2u);
    EXPECT_EQ(posed->errors[1], "twin: its source 'tangled' could not be evaluated at this frame");
    EXPECT_FALSE(posed->document.find(twin)->visible);
}

}  // namespace
}  // namespace sf
