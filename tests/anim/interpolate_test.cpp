#include <sketchform/anim/interpolate.hpp>
#include <sketchform/generate/along.hpp>
#include <sketchform/geometry/function.hpp>

#include "anim/anim_fixtures.hpp"

#include <gtest/gtest.h>

namespace sf {
namespace {

using testing::latheComponent;
using testing::square;
using testing::sweepComponent;

ComponentInputs latheInputs() {
    return inputsOf(latheComponent());
}

TEST(Interpolate, NumbersLerpInT) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.lean = 0.0f;
    b.lathe.lean = 2.0f;
    a.transform.translate = {0, 0, 0};
    b.transform.translate = {4, -2, 8};
    b.transform.rotateDegrees = {0, 360, 0};
    b.transform.scale = {3, 3, 3};
    a.colour = {0, 0, 0};
    b.colour = {1, 0.5f, 0};
    const ComponentInputs m = interpolateInputs(ComponentKind::Lathe, a, b, 0.25f);
    EXPECT_FLOAT_EQ(m.lathe.lean, 0.5f);
    EXPECT_EQ(m.transform.translate, glm::vec3(1, -0.5f, 2));
    EXPECT_EQ(m.transform.rotateDegrees, glm::vec3(0, 90, 0)) << "Euler degrees lerp: 0 -> 360 turns";
    EXPECT_EQ(m.transform.scale, glm::vec3(1.5f));
    EXPECT_EQ(m.colour, glm::vec3(0.25f, 0.125f, 0));
}

TEST(Interpolate, EqualGeneratorInputsComeBackExactlyWhileTheTransformMoves) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.profile.points = {{0, 1}, {0.7f, 1.3f}, {1.9f, 0.4f}, {3, 1}};  // resampling would move these
    b.lathe = a.lathe;
    b.transform.translate = {5, 0, 0};
    for (float t : {0.1f, 0.37f, 0.5f, 0.93f}) {
        const ComponentInputs m = interpolateInputs(ComponentKind::Lathe, a, b, t);
        EXPECT_EQ(m.lathe, a.lathe) << "t = " << t;
        EXPECT_FLOAT_EQ(m.transform.translate.x, 5.0f * t);
    }
}

TEST(Interpolate, OvershootExtrapolatesShapeButNotResolutionOrColour) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.lean = 0.0f;
    b.lathe.lean = 1.0f;
    a.lathe.sampleLength = 0.1f;
    b.lathe.sampleLength = 0.2f;
    a.lathe.pointsPerRing = 8;
    b.lathe.pointsPerRing = 16;
    b.colour = {1, 1, 1};
    const ComponentInputs m = interpolateInputs(ComponentKind::Lathe, a, b, 1.5f);
    EXPECT_FLOAT_EQ(m.lathe.lean, 1.5f);
    EXPECT_FLOAT_EQ(m.lathe.sampleLength, 0.2f);
    EXPECT_EQ(m.lathe.pointsPerRing, 16);
    EXPECT_EQ(m.colour, glm::vec3(1));
}

TEST(Interpolate, PointsPerRingRoundsToNearestWithTiesAwayFromZero) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.pointsPerRing = 8;
    b.lathe.pointsPerRing = 9;
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.49f).lathe.pointsPerRing, 8);
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.5f).lathe.pointsPerRing, 9);
    b.lathe.pointsPerRing = 20;                                                              // 8 + 12 t
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.3f).lathe.pointsPerRing, 12);  // 11.6
}

TEST(Interpolate, FlagsSwitchAtTheMiddle) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    b.lathe.capStart = true;
    b.lathe.capEnd = true;
    b.visible = false;
    const ComponentInputs before = interpolateInputs(ComponentKind::Lathe, a, b, 0.499f);
    EXPECT_FALSE(before.lathe.capStart);
    EXPECT_FALSE(before.lathe.capEnd);
    EXPECT_TRUE(before.visible);
    const ComponentInputs at = interpolateInputs(ComponentKind::Lathe, a, b, 0.5f);
    EXPECT_TRUE(at.lathe.capStart);
    EXPECT_TRUE(at.lathe.capEnd);
    EXPECT_FALSE(at.visible);
}

TEST(Interpolate, CurveHalfwayBetweenTwoLinesIsTheMiddleLineByArcLength) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.profile = Polyline{{{0, 1}, {2, 1}}, false};
    // Seven points bunched towards the start: the result must not follow their spacing.
    b.lathe.profile =
        Polyline{{{0, 3}, {0.1f, 3}, {0.2f, 3}, {0.3f, 3}, {0.4f, 3}, {1.0f, 3}, {2, 3}}, false};
    const Polyline m = interpolateInputs(ComponentKind::Lathe, a, b, 0.5f).lathe.profile;
    ASSERT_EQ(m.size(), 7u) << "count = max of the two sizes";
    for (std::size_t i = 0; i < m.size(); ++i) {
        EXPECT_NEAR(m.points[i].y, 2.0f, 1e-6f) << i;
        EXPECT_NEAR(m.points[i].x, 2.0f * static_cast<float>(i) / 6.0f, 1e-5f) << i;
    }
    // Swapping the point counts gives the same line.
    const Polyline swapped = interpolateInputs(ComponentKind::Lathe, b, a, 0.5f).lathe.profile;
    ASSERT_EQ(swapped.size(), m.size());
    for (std::size_t i = 0; i < m.size(); ++i)
        EXPECT_NEAR(glm::distance(swapped.points[i], m.points[i]), 0, 1e-5f);
}

TEST(Interpolate, EndsGiveTheKeysExactly) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    b.lathe.profile.points = {{0, 2}, {1, 3}, {2, 2}};
    b.lathe.lean = 3.0f;
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.0f), a);
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 1.0f), b);
}

TEST(Interpolate, OpenAndClosedCurvesSwitchAtTheMiddle) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    b.lathe.profile = Polyline{{{0, 1}, {1, 2}, {2, 1}}, true};
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.4f).lathe.profile, a.lathe.profile);
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.6f).lathe.profile, b.lathe.profile);
}

TEST(Interpolate, OffsetGrowsInFromEmpty) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    b.lathe.yOffset = Polyline{{{0, 0}, {1, 2}, {2, 0}}, false};
    for (float t : {0.25f, 0.5f, 0.75f}) {
        const Polyline y = interpolateInputs(ComponentKind::Lathe, a, b, t).lathe.yOffset;
        ASSERT_EQ(y.size(), 3u);
        const PiecewiseFunction f = *PiecewiseFunction::create(y);
        EXPECT_FLOAT_EQ(f.evaluate(1.0f), 2.0f * t) << "the peak scales with t";
        EXPECT_FLOAT_EQ(f.evaluate(0.5f), 1.0f * t);
        EXPECT_FLOAT_EQ(f.minX(), 0.0f) << "x samples stay put";
        EXPECT_FLOAT_EQ(f.maxX(), 2.0f);
    }
    // And fades out towards an empty key.
    const Polyline out = interpolateInputs(ComponentKind::Lathe, b, a, 0.75f).lathe.yOffset;
    EXPECT_FLOAT_EQ(PiecewiseFunction::create(out)->evaluate(1.0f), 0.5f);
    EXPECT_TRUE(interpolateInputs(ComponentKind::Lathe, a, a, 0.5f).lathe.zOffset.empty());
}

TEST(Interpolate, OffsetsDrawnInOppositeDirectionsInterpolateAsFunctions) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.yOffset = Polyline{{{0, 0}, {2, 0}}, false};
    b.lathe.yOffset = Polyline{{{2, 2}, {0, 2}}, false};  // right to left: f = 2
    const Polyline y = interpolateInputs(ComponentKind::Lathe, a, b, 0.5f).lathe.yOffset;
    const PiecewiseFunction f = *PiecewiseFunction::create(y);
    EXPECT_FLOAT_EQ(f.minX(), 0.0f);
    EXPECT_FLOAT_EQ(f.maxX(), 2.0f) << "not collapsed to the middle";
    EXPECT_FLOAT_EQ(f.evaluate(1.0f), 1.0f);
}

TEST(Interpolate, TwistAndScaleLerpAsCurvesAndGrowInFromTheirIdentity) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.along.twist = Polyline{{{0, 0}, {1, 90}}, false};
    b.lathe.along.twist = Polyline{{{0, 0}, {1, 270}}, false};
    b.lathe.along.scale = Polyline{{{0, 2}, {1, 0.5f}}, false};
    const AlongParams m = interpolateInputs(ComponentKind::Lathe, a, b, 0.5f).lathe.along;
    ASSERT_TRUE(validateAlong(m));
    EXPECT_FLOAT_EQ(alongValue(m.twist, 1.0f), 180.0f);
    EXPECT_FLOAT_EQ(alongValue(m.twist, 0.0f), 0.0f);
    // Scale against none: the partner is scale 1 at the same t, so the values move half way to it.
    EXPECT_FLOAT_EQ(alongValue(m.scale, 0.0f), 1.5f);
    EXPECT_FLOAT_EQ(alongValue(m.scale, 1.0f), 0.75f);
    EXPECT_FLOAT_EQ(m.scale.points.back().x, 1.0f) << "t samples stay put";
    // Equal keys come back exactly; both empty stay empty.
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, a, 0.3f).lathe.along, a.lathe.along);
    EXPECT_TRUE(interpolateInputs(ComponentKind::Lathe, a, b, 0.3f).lathe.along.colours.empty());
}

TEST(Interpolate, GradientsLerpStopByStopOrAtTheUnionOfTheirPositions) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.sweep = sweepComponent().sweep;
    b.sweep = a.sweep;
    a.sweep.along.colours = {{0.0f, {1, 0, 0}}, {1.0f, {0, 0, 1}}};
    b.sweep.along.colours = {{0.5f, {0, 1, 0}}, {1.0f, {0, 0, 0}}};
    const std::vector<ColourStop> same =
        interpolateInputs(ComponentKind::Sweep, a, b, 0.5f).sweep.along.colours;
    ASSERT_EQ(same.size(), 2u);
    EXPECT_FLOAT_EQ(same[0].position, 0.25f);
    EXPECT_EQ(same[0].colour, glm::vec3(0.5f, 0.5f, 0));
    // Three stops against two: sampled at 0, 0.5 and 1, each keeping its own look at its key.
    b.sweep.along.colours = {{0.0f, {0, 1, 0}}, {0.5f, {1, 1, 1}}, {1.0f, {0, 1, 0}}};
    const std::vector<ColourStop> mixed =
        interpolateInputs(ComponentKind::Sweep, a, b, 0.5f).sweep.along.colours;
    ASSERT_EQ(mixed.size(), 3u);
    EXPECT_FLOAT_EQ(mixed[1].position, 0.5f);
    EXPECT_EQ(mixed[1].colour, glm::vec3(0.75f, 0.5f, 0.75f));  // (0.5, 0, 0.5) against (1, 1, 1)
    // An overshooting easing keeps colours in 0..1.
    const std::vector<ColourStop> over =
        interpolateInputs(ComponentKind::Sweep, a, b, 1.6f).sweep.along.colours;
    for (const ColourStop& s : over) {
        for (int c = 0; c < 3; ++c) EXPECT_TRUE(s.colour[c] >= 0.0f && s.colour[c] <= 1.0f);
    }
    // Against none it fades from white.
    b.sweep.along.colours.clear();
    const std::vector<ColourStop> fade =
        interpolateInputs(ComponentKind::Sweep, b, a, 0.25f).sweep.along.colours;
    ASSERT_EQ(fade.size(), 2u);
    EXPECT_EQ(fade[0].colour, glm::vec3(1.0f, 0.75f, 0.75f));
}

TEST(Interpolate, CrossSectionsWithTheSameCountLerpByIndex) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.crossSections = {{0.0f, square(1)}, {0.5f, square(1)}};
    b.lathe.crossSections = {{0.2f, square(3)}, {1.0f, square(1)}};
    const auto m = interpolateInputs(ComponentKind::Lathe, a, b, 0.5f).lathe.crossSections;
    ASSERT_EQ(m.size(), 2u);
    EXPECT_FLOAT_EQ(m[0].position, 0.1f);
    EXPECT_FLOAT_EQ(m[1].position, 0.75f);
    EXPECT_TRUE(m[0].shape.closed);
    ASSERT_EQ(m[0].shape.size(), 4u);
    // Halfway between squares of half-size 1 and 3: every point on the square of half-size 2 (the
    // canonical start is the edge midpoint on +x, so the samples are edge midpoints, not corners).
    for (const glm::vec2& p : m[0].shape.points) {
        EXPECT_NEAR(std::max(std::abs(p.x), std::abs(p.y)), 2.0f, 1e-5f) << p.x << ", " << p.y;
    }
    // Positions stay in 0..1 under overshoot.
    EXPECT_FLOAT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 1.4f).lathe.crossSections[1].position,
                    1.0f);
}

TEST(Interpolate, CrossSectionsWithDifferentCountsHoldTheEarlierListUntilTheMiddle) {
    ComponentInputs a = latheInputs(), b = latheInputs();
    a.lathe.crossSections = {{0.5f, square(1)}};
    b.lathe.crossSections = {{0.1f, square(2)}, {0.9f, square(2)}};
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.49f).lathe.crossSections,
              a.lathe.crossSections);
    EXPECT_EQ(interpolateInputs(ComponentKind::Lathe, a, b, 0.5f).lathe.crossSections, b.lathe.crossSections);
}

TEST(Interpolate, OnlyTheComponentsOwnKindIsInterpolated) {
    ComponentInputs a = inputsOf(sweepComponent(1.0f)), b = inputsOf(sweepComponent(3.0f));
    b.lathe.lean = 5.0f;  // unused by a sweep: carried from a
    const ComponentInputs m = interpolateInputs(ComponentKind::Sweep, a, b, 0.5f);
    EXPECT_EQ(m.lathe, a.lathe);
    ASSERT_EQ(m.sweep.bounding.size(), 4u);
    EXPECT_TRUE(m.sweep.bounding.closed);
    EXPECT_NEAR(signedArea(m.sweep.bounding), 8.0, 1e-4) << "outline of half-height 2: area 4 * 2";
}

TEST(Interpolate, EmptyCentralCurveMeansTheAutomaticOne) {
    ComponentInputs a = inputsOf(sweepComponent()), b = a;
    a.sweep.central = {};
    b.sweep.central = Polyline{{{0.5f, 0.5f}, {3.5f, 0.5f}}, false};
    const Polyline m = interpolateInputs(ComponentKind::Sweep, a, b, 0.5f).sweep.central;
    ASSERT_GE(m.size(), 2u);
    // The automatic centre of this symmetric outline lies on y = 0, so halfway is y = 0.25.
    for (const glm::vec2& p : m.points) EXPECT_NEAR(p.y, 0.25f, 1e-4f);
}

}  // namespace
}  // namespace sf
