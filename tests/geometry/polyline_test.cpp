#include <sketchform/geometry/polyline.hpp>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <limits>

namespace sf {
namespace {

Polyline lShape() {
    return Polyline{{{0, 0}, {3, 0}, {3, 1}}, false};
}  // length 4
Polyline unitSquare() {
    return Polyline{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true};
}

TEST(Polyline, ArcLengthOfOpenAndClosedLines) {
    EXPECT_FLOAT_EQ(arcLength(lShape()), 4.0f);
    EXPECT_FLOAT_EQ(arcLength(unitSquare()), 4.0f);
    EXPECT_FLOAT_EQ(arcLength(Polyline{{{2, 2}}, false}), 0.0f);
    EXPECT_FLOAT_EQ(arcLength(Polyline{}), 0.0f);
    EXPECT_EQ(segmentCount(lShape()), 2u);
    EXPECT_EQ(segmentCount(unitSquare()), 4u);
    EXPECT_EQ(cumulativeLengths(unitSquare()).size(), 5u);
}

TEST(Polyline, PointAtProportionWalksTheArc) {
    const Polyline l = lShape();
    const auto c = cumulativeLengths(l);
    EXPECT_EQ(pointAtProportion(l, c, 0.0), glm::vec2(0, 0));
    EXPECT_EQ(pointAtProportion(l, c, 0.5), glm::vec2(2, 0));
    EXPECT_EQ(pointAtProportion(l, c, 0.875), glm::vec2(3, 0.5f));
    EXPECT_EQ(pointAtProportion(l, c, 1.0), glm::vec2(3, 1));
    EXPECT_EQ(pointAtProportion(l, c, 7.0), glm::vec2(3, 1)) << "clamped";
    const Polyline s = unitSquare();
    const auto cs = cumulativeLengths(s);
    EXPECT_EQ(pointAtProportion(s, cs, 0.875), glm::vec2(0, 0.5f)) << "on the closing segment";
    EXPECT_EQ(pointAtProportion(s, cs, 1.0), glm::vec2(0, 0));
}

TEST(Polyline, ResampleToCountKeepsEndsAndEvenSpacing) {
    const Polyline r = resampleToCount(lShape(), 9);
    ASSERT_EQ(r.size(), 9u);
    EXPECT_EQ(r.points.front(), glm::vec2(0, 0));
    EXPECT_EQ(r.points.back(), glm::vec2(3, 1));
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(r.points[i].x, 0.5f * static_cast<float>(i), 1e-6f);
    EXPECT_NEAR(r.points[7].y, 0.5f, 1e-6f);
    const Polyline sq = resampleToCount(unitSquare(), 8);
    ASSERT_EQ(sq.size(), 8u);
    EXPECT_TRUE(sq.closed);
    EXPECT_EQ(sq.points[0], glm::vec2(0, 0));
    EXPECT_NEAR(glm::distance(sq.points[7], glm::vec2(0, 0.5f)), 0.0f, 1e-6f);
    const Polyline still = resampleToCount(Polyline{{{1, 2}, {1, 2}}, false}, 3);
    EXPECT_EQ(still.points, (std::vector<glm::vec2>{{1, 2}, {1, 2}, {1, 2}}));
}

TEST(Polyline, ResampleBySpacingDividesTheArcEvenly) {
    EXPECT_EQ(sampleCountForSpacing(lShape(), 1.0f), 5u);
    EXPECT_EQ(sampleCountForSpacing(lShape(), 0.9f), 5u);    // 4 / 0.9 = 4.4 -> 4 steps
    EXPECT_EQ(sampleCountForSpacing(lShape(), 0.7f), 7u);    // 5.7 -> 6 steps
    EXPECT_EQ(sampleCountForSpacing(lShape(), 100.0f), 2u);  // never fewer than both ends
    EXPECT_EQ(sampleCountForSpacing(unitSquare(), 100.0f), 3u);
    EXPECT_EQ(sampleCountForSpacing(lShape(), 1e-30f), std::size_t{4294967295u} + 1)
        << "saturates, no overflow";
    const Polyline r = resampleBySpacing(lShape(), 0.7f);
    ASSERT_EQ(r.size(), 7u);
    for (std::size_t i = 0; i < r.size(); ++i) {
        const float s = 4.0f * static_cast<float>(i) / 6.0f;  // arc length of sample i
        const glm::vec2 expected = s <= 3.0f ? glm::vec2(s, 0.0f) : glm::vec2(3.0f, s - 3.0f);
        EXPECT_NEAR(glm::distance(r.points[i], expected), 0.0f, 1e-5f) << "sample " << i;
    }
    EXPECT_NEAR(r.points[3].x, 2.0f, 1e-5f);
}

TEST(Polyline, InterpolationMatchesPointsByProportionOfArcLength) {
    // Same line, sampled very differently: interpolating at any t gives the same line.
    const Polyline a{{{0, 0}, {1, 0}, {4, 0}}, false};
    const Polyline b{{{0, 2}, {3, 2}, {3.5f, 2}, {4, 2}}, false};
    const Polyline mid = interpolate(a, b, 0.5f, 5);
    ASSERT_EQ(mid.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_NEAR(mid.points[i].x, static_cast<float>(i), 1e-5f);
        EXPECT_NEAR(mid.points[i].y, 1.0f, 1e-6f);
    }
    const Polyline atZero = interpolate(a, b, 0.0f, 5);
    EXPECT_EQ(atZero.points.back(), glm::vec2(4, 0));
    const Polyline overshoot = interpolate(a, b, 1.5f, 3);
    EXPECT_NEAR(overshoot.points[1].y, 3.0f, 1e-6f) << "t is not clamped: easing may overshoot";
    EXPECT_EQ(interpolate(a, b, 0.5f).size(), 4u) << "count defaults to the larger input";
}

TEST(Polyline, ClosedCurvesLineUpWhateverTheirStartAndDirection) {
    Polyline ccw, cwShifted;
    ccw.closed = cwShifted.closed = true;
    for (int i = 0; i < 40; ++i) {
        const float t = 2.0f * glm::pi<float>() * static_cast<float>(i) / 40.0f;
        ccw.points.emplace_back(std::cos(t), std::sin(t));
        const float u = -2.0f * glm::pi<float>() * static_cast<float>(i + 13) / 40.0f;
        cwShifted.points.emplace_back(2.0f * std::cos(u) + 5.0f, 2.0f * std::sin(u));
    }
    const Polyline ca = canonicalizeClosed(ccw);
    const Polyline cb = canonicalizeClosed(cwShifted);
    EXPECT_GT(signedArea(cb), 0.0);
    EXPECT_NEAR(ca.points[0].x, 1.0f, 1e-3f);
    EXPECT_NEAR(cb.points[0].x, 7.0f, 1e-2f);
    EXPECT_NEAR(cb.points[0].y, 0.0f, 1e-4f);
    EXPECT_NEAR(arcLength(cb), arcLength(cwShifted), 1e-4f) << "canonical form keeps the shape";
    // Halfway between a circle and the same circle drawn backwards from elsewhere is that circle.
    const Polyline mid = interpolate(ccw, Polyline{cwShifted.points, true}, 0.0f, 16);
    for (const glm::vec2& p : mid.points) EXPECT_NEAR(glm::length(p), 1.0f, 0.02f);
    Polyline reversed = ccw;
    std::reverse(reversed.points.begin(), reversed.points.end());
    const Polyline blend = interpolate(ccw, reversed, 0.5f, 16);
    for (const glm::vec2& p : blend.points)
        EXPECT_NEAR(glm::length(p), 1.0f, 0.02f) << "no twist, no collapse";
}

TEST(Polyline, SignedAreaAndCentroid) {
    EXPECT_DOUBLE_EQ(signedArea(unitSquare()), 1.0);
    Polyline cw = unitSquare();
    std::reverse(cw.points.begin(), cw.points.end());
    EXPECT_DOUBLE_EQ(signedArea(cw), -1.0);
    EXPECT_NEAR(glm::distance(centroid(unitSquare()), glm::vec2(0.5f)), 0.0f, 1e-6f);
    // An L-shaped polygon's centroid is not its vertex mean.
    const Polyline l{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, true};
    EXPECT_NEAR(centroid(l).x, 5.0f / 6.0f, 1e-5f);
}

TEST(Polyline, ValidateCurveNamesWhatIsWrong) {
    EXPECT_TRUE(validateCurve(lShape(), "profile"));
    auto message = [](const Polyline& l, std::size_t minPoints = 2) {
        Result<void> r = validateCurve(l, "profile", minPoints);
        return r ? std::string() : r.error().message;
    };
    EXPECT_EQ(message(Polyline{}), "profile has 0 points; it needs at least 2");
    EXPECT_EQ(message(Polyline{{{1, 1}}, false}), "profile has 1 point; it needs at least 2");
    EXPECT_EQ(message(unitSquare(), 5), "profile has 4 points; it needs at least 5");
    EXPECT_EQ(message(Polyline{{{1, 1}, {1, 1}}, false}),
              "profile has zero length (all its points are the same)");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(message(Polyline{{{0, 0}, {nan, 0}}, false}), "profile point 1 is not a finite number");
    EXPECT_EQ(message(Polyline{{{0, 0}, {0, -2e6f}}, false}),
              "profile point 1 is farther than 1000000 units from the origin");
    Polyline huge;
    huge.points.resize(kMaxCurvePoints + 1, glm::vec2(0.0f));
    EXPECT_NE(message(huge).find("more than the limit"), std::string::npos);
}

}  // namespace
}  // namespace sf
