#include <sketchform/anim/easing.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {
namespace {

Easing preset(EasingKind kind) {
    return Easing{kind, {}};
}

Easing drawn(std::vector<glm::vec2> points) {
    return Easing{EasingKind::Drawn, Polyline{std::move(points)}};
}

TEST(Easing, LinearIsTheIdentity) {
    const Easing e = preset(EasingKind::Linear);
    EXPECT_EQ(ease(e, 0.0f), 0.0f);
    EXPECT_EQ(ease(e, 0.25f), 0.25f);
    EXPECT_EQ(ease(e, 0.5f), 0.5f);
    EXPECT_EQ(ease(e, 1.0f), 1.0f);
}

TEST(Easing, ClampsTAndReadsNanAsTheStart) {
    const Easing e = preset(EasingKind::Linear);
    EXPECT_EQ(ease(e, -3.0f), 0.0f);
    EXPECT_EQ(ease(e, 7.0f), 1.0f);
    EXPECT_EQ(ease(e, std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(Easing, SineEasesInAndOut) {
    const Easing e = preset(EasingKind::Sine);
    EXPECT_NEAR(ease(e, 0.0f), 0.0f, 1e-7f);
    EXPECT_NEAR(ease(e, 0.5f), 0.5f, 1e-6f);
    EXPECT_NEAR(ease(e, 1.0f), 1.0f, 1e-7f);
    // (1 - cos(pi/4)) / 2
    EXPECT_NEAR(ease(e, 0.25f), 0.5f - 0.5f * std::sqrt(0.5f), 1e-6f);
    EXPECT_LT(ease(e, 0.1f), 0.1f) << "slow start";
    EXPECT_GT(ease(e, 0.9f), 0.9f) << "slow end";
}

TEST(Easing, ElasticOvershootsAboveOneAndLandsExactly) {
    const Easing e = preset(EasingKind::Elastic);
    EXPECT_NEAR(ease(e, 0.0f), 0.0f, 1e-6f);
    EXPECT_EQ(ease(e, 1.0f), 1.0f);
    EXPECT_NEAR(ease(e, 0.5f), 1.0f + 1.0f / 64.0f, 1e-5f);
    EXPECT_NEAR(ease(e, 0.15f), 1.0f + std::exp2(-1.5f), 1e-5f) << "the first, largest overshoot";
    float peak = 0.0f;
    for (int i = 0; i <= 100; ++i) peak = std::max(peak, ease(e, static_cast<float>(i) / 100.0f));
    EXPECT_GT(peak, 1.3f);
}

TEST(Easing, SteppedHoldsUntilTheEnd) {
    const Easing e = preset(EasingKind::Stepped);
    for (float t : {0.0f, 0.25f, 0.5f, 0.999f}) EXPECT_EQ(ease(e, t), 0.0f) << t;
    EXPECT_EQ(ease(e, 1.0f), 1.0f);
}

TEST(Easing, DrawnCurveIsMappedOntoZeroToOneInBothAxes) {
    // Drawn far from the origin at canvas size: x 100..300, y 50..150, a straight line.
    const Easing e = drawn({{100, 50}, {300, 150}});
    ASSERT_TRUE(validateEasing(e));
    EXPECT_EQ(ease(e, 0.0f), 0.0f);
    EXPECT_EQ(ease(e, 1.0f), 1.0f);
    EXPECT_NEAR(ease(e, 0.5f), 0.5f, 1e-6f);
    EXPECT_NEAR(ease(e, 0.25f), 0.25f, 1e-6f);
}

TEST(Easing, DrawnCurveMayOvershoot) {
    // Up to twice the final height at the middle, then back down: a bounce.
    const Easing e = drawn({{0, 0}, {1, 2}, {2, 1}});
    ASSERT_TRUE(validateEasing(e));
    EXPECT_NEAR(ease(e, 0.5f), 2.0f, 1e-6f);
    EXPECT_NEAR(ease(e, 0.75f), 1.5f, 1e-6f);
    EXPECT_EQ(ease(e, 1.0f), 1.0f);
}

TEST(Easing, DrawnRightToLeftEqualsTheSameCurveDrawnLeftToRight) {
    std::vector<glm::vec2> points = {{0, 0}, {0.3f, 0.8f}, {0.6f, 1.3f}, {1, 1}};
    const Easing forward = drawn(points);
    std::reverse(points.begin(), points.end());
    const Easing backward = drawn(points);
    ASSERT_TRUE(validateEasing(backward));
    for (int i = 0; i <= 20; ++i) {
        const float t = static_cast<float>(i) / 20.0f;
        EXPECT_EQ(ease(forward, t), ease(backward, t)) << t;
    }
}

TEST(Easing, DrawnCurveIgnoresBacktracking) {
    const Easing clean = drawn({{0, 0}, {0.5f, 0.5f}, {1, 1}});
    // A hook back to x = 0.2 before going on: ignored until the pen passes x = 0.5 again.
    const Easing hooked = drawn({{0, 0}, {0.5f, 0.5f}, {0.2f, 3.0f}, {1, 1}});
    ASSERT_TRUE(validateEasing(hooked));
    for (float t : {0.1f, 0.3f, 0.5f}) EXPECT_NEAR(ease(clean, t), ease(hooked, t), 1e-6f) << t;
}

TEST(Easing, RejectsBadDrawnCurvesWithAMessage) {
    const Result<void> none = validateEasing(drawn({}));
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().message.find("drawn easing"), std::string::npos) << none.error().message;

    const Result<void> onePoint = validateEasing(drawn({{0, 0}}));
    ASSERT_FALSE(onePoint);
    EXPECT_NE(onePoint.error().message.find("drawn easing"), std::string::npos);

    const Result<void> vertical = validateEasing(drawn({{1, 0}, {1, 1}}));
    ASSERT_FALSE(vertical);
    EXPECT_NE(vertical.error().message.find("no extent in x"), std::string::npos) << vertical.error().message;

    const Result<void> nan = validateEasing(drawn({{0, 0}, {1, std::numeric_limits<float>::quiet_NaN()}}));
    EXPECT_FALSE(nan);

    const Result<void> flat = validateEasing(drawn({{0, 0}, {0.5f, 1}, {1, 0}}));
    ASSERT_FALSE(flat);
    EXPECT_NE(flat.error().message.find("ends at the height it starts"), std::string::npos)
        << flat.error().message;
}

TEST(Easing, UnvalidatedDrawnCurveFallsBackToLinearInsteadOfCrashing) {
    EXPECT_EQ(ease(drawn({}), 0.3f), 0.3f);
    EXPECT_EQ(ease(drawn({{0, 0}, {1, 0}}), 0.3f), 0.3f);
}

TEST(Easing, RejectsAnUnknownKind) {
    const Result<void> bad = validateEasing(Easing{static_cast<EasingKind>(42), {}});
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("42"), std::string::npos);
}

TEST(Easing, PresetsIgnoreAStoredDrawing) {
    Easing e = drawn({{0, 0}, {1, 0}});  // invalid as a drawing
    e.kind = EasingKind::Sine;
    EXPECT_TRUE(validateEasing(e));
    EXPECT_STREQ(toString(e.kind), "sine");
}

}  // namespace
}  // namespace sf
