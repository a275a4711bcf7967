#include "app/stroke.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace sf::editor {
namespace {

std::vector<StrokeSample> samplesAlong(std::vector<glm::vec2> points) {
    std::vector<StrokeSample> samples;
    double t = 0.0;
    for (glm::vec2 p : points) samples.push_back({p, t += 0.01});
    return samples;
}

// A wobbly horizontal line from (0, 0) to (length, 0), `count` samples.
std::vector<StrokeSample> wobblyLine(int count, float length, float wobble) {
    std::vector<glm::vec2> points;
    for (int i = 0; i < count; ++i) {
        const float x = length * static_cast<float>(i) / static_cast<float>(count - 1);
        const float y = (i == 0 || i == count - 1) ? 0.0f : wobble * std::sin(static_cast<float>(i) * 2.3f);
        points.push_back({x, y});
    }
    return samplesAlong(points);
}

Polyline line(std::vector<glm::vec2> points, bool closed = false) {
    return Polyline{std::move(points), closed};
}

float maxDistanceToCurve(const Polyline& curve, const std::vector<glm::vec2>& points) {
    float worst = 0.0f;
    for (glm::vec2 p : points) worst = std::max(worst, nearestPoint(curve, p).distance);
    return worst;
}

TEST(CleanStroke, RejectsEmptyAndSinglePointStrokes) {
    Result<Polyline> none = cleanStroke({});
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("no points"), std::string::npos);
    const std::vector<StrokeSample> click = samplesAlong({{1, 1}});
    EXPECT_FALSE(cleanStroke(click).ok());
    const std::vector<StrokeSample> jitter = samplesAlong({{1, 1}, {1.001f, 1}, {1, 1.001f}, {1, 1}});
    Result<Polyline> tiny = cleanStroke(jitter);
    ASSERT_FALSE(tiny.ok()) << "a click with hand jitter is not a stroke";
    EXPECT_NE(tiny.error().message.find("too short"), std::string::npos);
}

TEST(CleanStroke, DropsNaNInfiniteAndAbsurdSamplesButKeepsTheRest) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<StrokeSample> samples =
        samplesAlong({{0, 0}, {nan, 1}, {1, 0}, {inf, 0}, {1e30f, 0}, {2, 0}, {3, nan}});
    Result<Polyline> cleaned = cleanStroke(samples);
    ASSERT_TRUE(cleaned.ok()) << cleaned.error().message;
    for (glm::vec2 p : cleaned->points) {
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
        EXPECT_LE(std::abs(p.x), kMaxCoordinate);
    }
    EXPECT_EQ(cleaned->points.front(), glm::vec2(0, 0));
    EXPECT_EQ(cleaned->points.back(), glm::vec2(2, 0));
    const std::vector<StrokeSample> allBad = samplesAlong({{nan, nan}, {inf, 1}});
    Result<Polyline> bad = cleanStroke(allBad);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("no usable points"), std::string::npos);
}

TEST(CleanStroke, DropsSamplesThatGoBackInTime) {
    std::vector<StrokeSample> samples = samplesAlong({{0, 0}, {1, 0}, {2, 0}});
    samples.insert(samples.begin() + 2, StrokeSample{{1.5f, 5.0f}, 0.0});  // a glitch from the past
    Result<Polyline> cleaned = cleanStroke(samples);
    ASSERT_TRUE(cleaned.ok());
    for (glm::vec2 p : cleaned->points) EXPECT_LT(p.y, 1.0f);
}

TEST(CleanStroke, KeepsBothEndsExactly) {
    const std::vector<StrokeSample> samples = wobblyLine(200, 4.0f, 0.02f);
    Result<Polyline> cleaned = cleanStroke(samples);
    ASSERT_TRUE(cleaned.ok());
    EXPECT_EQ(cleaned->points.front(), glm::vec2(0, 0));
    EXPECT_EQ(cleaned->points.back(), glm::vec2(4, 0));
    EXPECT_FALSE(cleaned->closed);
}

TEST(CleanStroke, ThinsAStraightishStrokeToFewPointsThatStayClose) {
    const std::vector<StrokeSample> samples = wobblyLine(500, 4.0f, 0.001f);
    Result<Polyline> cleaned = cleanStroke(samples);
    ASSERT_TRUE(cleaned.ok());
    EXPECT_LE(cleaned->size(), 4u) << "a straight line needs two points";
    std::vector<glm::vec2> raw;
    for (const StrokeSample& s : samples) raw.push_back(s.position);
    EXPECT_LT(maxDistanceToCurve(*cleaned, raw), 0.01f);
}

TEST(CleanStroke, KeepsTheShapeOfACircle) {
    std::vector<glm::vec2> points;
    for (int i = 0; i <= 400; ++i) {
        const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / 400.0f;
        points.push_back({std::cos(a), std::sin(a)});
    }
    Result<Polyline> cleaned = cleanStroke(samplesAlong(points));
    ASSERT_TRUE(cleaned.ok());
    EXPECT_LT(cleaned->size(), 200u);
    EXPECT_GT(cleaned->size(), 12u);
    for (glm::vec2 p : cleaned->points) EXPECT_NEAR(glm::length(p), 1.0f, 0.02f);
}

TEST(CleanStroke, SmoothingReducesJitter) {
    const std::vector<StrokeSample> samples = wobblyLine(100, 4.0f, 0.05f);
    StrokeOptions rough;
    rough.smoothingPasses = 0;
    rough.tolerance = 0.0f;
    StrokeOptions smooth = rough;
    smooth.smoothingPasses = 4;
    auto wobble = [](const Polyline& p) {
        float worst = 0.0f;
        for (glm::vec2 q : p.points) worst = std::max(worst, std::abs(q.y));
        return worst;
    };
    EXPECT_LT(wobble(*cleanStroke(samples, smooth)), 0.6f * wobble(*cleanStroke(samples, rough)));
}

TEST(CleanStroke, NoTwoConsecutivePointsAreEqual) {
    std::vector<glm::vec2> points;
    for (int i = 0; i < 50; ++i) {
        points.push_back({static_cast<float>(i) * 0.1f, 0.0f});
        points.push_back({static_cast<float>(i) * 0.1f, 0.0f});
    }
    Result<Polyline> cleaned = cleanStroke(samplesAlong(points));
    ASSERT_TRUE(cleaned.ok());
    for (std::size_t i = 1; i < cleaned->size(); ++i) EXPECT_NE(cleaned->points[i], cleaned->points[i - 1]);
}

TEST(CleanStroke, HandlesAMillionSamplesAndRefusesMore) {
    std::vector<StrokeSample> samples(kMaxStrokeSamples);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(samples.size());
        samples[i] = {{10.0f * t, std::sin(40.0f * t)}, static_cast<double>(i)};
    }
    Result<Polyline> cleaned = cleanStroke(samples);
    ASSERT_TRUE(cleaned.ok()) << cleaned.error().message;
    EXPECT_LT(cleaned->size(), 5000u);
    samples.push_back({{11, 0}, 1e9});
    Result<Polyline> tooMany = cleanStroke(samples);
    ASSERT_FALSE(tooMany.ok());
    EXPECT_NE(tooMany.error().message.find("limit"), std::string::npos);
}

TEST(CleanStroke, RejectsOptionsOutOfRange) {
    const std::vector<StrokeSample> samples = wobblyLine(20, 1.0f, 0.0f);
    StrokeOptions o;
    o.minSpacing = 0.0f;
    EXPECT_FALSE(cleanStroke(samples, o).ok());
    o = {};
    o.smoothingPasses = 100;
    EXPECT_FALSE(cleanStroke(samples, o).ok());
    o = {};
    o.smoothingWeight = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(cleanStroke(samples, o).ok());
    o = {};
    o.tolerance = -1.0f;
    EXPECT_FALSE(cleanStroke(samples, o).ok());
    o = {};
    o.angleToleranceDegrees = 180.0f;
    EXPECT_FALSE(cleanStroke(samples, o).ok());
    EXPECT_TRUE(cleanStroke(samples, StrokeOptions::forPixelSize(0.01f)).ok());
}

TEST(CloseIfEndsMeet, ClosesALoopAndLeavesAnOpenStrokeAlone) {
    Polyline loop = line({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.05f, 0.02f}});
    Polyline closed = closeIfEndsMeet(loop, 0.1f);
    EXPECT_TRUE(closed.closed);
    EXPECT_EQ(closed.size(), 4u);
    Polyline open = closeIfEndsMeet(line({{0, 0}, {1, 0}, {1, 1}, {0, 2}}), 0.1f);
    EXPECT_FALSE(open.closed);
    EXPECT_EQ(open.size(), 4u);
}

TEST(NearestPoint, FindsTheArcPositionIncludingTheClosingSegment) {
    const Polyline square = line({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    const CurvePoint onClosing = nearestPoint(square, {-0.1f, 0.5f});
    EXPECT_NEAR(onClosing.arc, 3.5, 1e-5);
    EXPECT_NEAR(onClosing.distance, 0.1f, 1e-5f);
    EXPECT_EQ(onClosing.segment, 3u);
    const CurvePoint mid = nearestPoint(square, {0.5f, -1.0f});
    EXPECT_NEAR(mid.arc, 0.5, 1e-5);
}

// The existing curve for the oversketch tests: x from 0 to 10 along y = 0, a vertex every unit.
Polyline tenUnits() {
    Polyline p;
    for (int i = 0; i <= 10; ++i) p.points.push_back({static_cast<float>(i), 0.0f});
    return p;
}

TEST(Oversketch, ReplacesThePartBetweenTheEndsOfAnOpenCurve) {
    const Polyline bump = line({{3, 0.05f}, {4, 1}, {5, 1}, {6, 0.05f}});
    Result<OversketchResult> r = oversketch(tenUnits(), bump, 0.2f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kind, OversketchKind::ReplacedPart);
    const auto& p = r->curve.points;
    EXPECT_EQ(p.front(), glm::vec2(0, 0));
    EXPECT_EQ(p.back(), glm::vec2(10, 0));
    EXPECT_FALSE(r->curve.closed);
    // 0, 1, 2, then the bump with its ends snapped onto the curve, then 7..10.
    ASSERT_EQ(p.size(), 3u + 4u + 4u);
    EXPECT_EQ(p[3], glm::vec2(3, 0));
    EXPECT_EQ(p[4], glm::vec2(4, 1));
    EXPECT_EQ(p[6], glm::vec2(6, 0));
    for (glm::vec2 q : p) EXPECT_FALSE(q.x > 3.5f && q.x < 5.5f && q.y == 0.0f) << "the old part is gone";
}

TEST(Oversketch, AStrokeDrawnBackwardsGivesTheSameCurve) {
    const Polyline bump = line({{3, 0.05f}, {4, 1}, {5, 1}, {6, 0.05f}});
    const Polyline backwards = line({{6, 0.05f}, {5, 1}, {4, 1}, {3, 0.05f}});
    EXPECT_EQ(oversketch(tenUnits(), bump, 0.2f)->curve, oversketch(tenUnits(), backwards, 0.2f)->curve);
}

TEST(Oversketch, StartingNearTheEndExtendsTheCurve) {
    const Polyline more = line({{10.05f, 0.0f}, {11, 1}, {12, 2}});
    Result<OversketchResult> r = oversketch(tenUnits(), more, 0.2f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kind, OversketchKind::Extended);
    EXPECT_EQ(r->curve.points.front(), glm::vec2(0, 0));
    EXPECT_EQ(r->curve.points.back(), glm::vec2(12, 2));
    EXPECT_EQ(r->curve.size(), 11u + 2u) << "the stroke's first point is snapped onto the curve's end";
}

TEST(Oversketch, StartingNearTheMiddleReplacesTheNearerTail) {
    const Polyline tail = line({{7, 0.1f}, {8, 3}, {9, 5}});
    Result<OversketchResult> r = oversketch(tenUnits(), tail, 0.2f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kind, OversketchKind::Extended);
    EXPECT_EQ(r->curve.points.front(), glm::vec2(0, 0));
    EXPECT_EQ(r->curve.points.back(), glm::vec2(9, 5));
    for (glm::vec2 q : r->curve.points) EXPECT_FALSE(q.x > 7.5f && q.y == 0.0f) << "the old tail is gone";

    const Polyline head = line({{2, 0.1f}, {1, 3}, {0, 5}});
    Result<OversketchResult> h = oversketch(tenUnits(), head, 0.2f);
    ASSERT_TRUE(h.ok());
    EXPECT_EQ(h->curve.points.front(), glm::vec2(0, 5)) << "the curve still starts at its (new) start";
    EXPECT_EQ(h->curve.points.back(), glm::vec2(10, 0));
}

TEST(Oversketch, AStrokeThatEndsNearButStartsFarIsReadBackwards) {
    const Polyline towards = line({{9, 5}, {8, 3}, {7, 0.1f}});
    const Polyline away = line({{7, 0.1f}, {8, 3}, {9, 5}});
    EXPECT_EQ(oversketch(tenUnits(), towards, 0.2f)->curve, oversketch(tenUnits(), away, 0.2f)->curve);
}

TEST(Oversketch, AStrokeAwayFromTheCurveReplacesIt) {
    const Polyline elsewhere = line({{0, 5}, {5, 6}, {10, 5}});
    Result<OversketchResult> r = oversketch(tenUnits(), elsewhere, 0.2f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kind, OversketchKind::NewCurve);
    EXPECT_EQ(r->curve, elsewhere);
    Result<OversketchResult> first = oversketch(Polyline{}, elsewhere, 0.2f);
    ASSERT_TRUE(first.ok());
    EXPECT_EQ(first->kind, OversketchKind::NewCurve);
}

Polyline square4() {
    // Counter-clockwise square of side 4 with a vertex every unit.
    Polyline p;
    for (int i = 0; i < 4; ++i) p.points.push_back({static_cast<float>(i), 0.0f});
    for (int i = 0; i < 4; ++i) p.points.push_back({4.0f, static_cast<float>(i)});
    for (int i = 0; i < 4; ++i) p.points.push_back({static_cast<float>(4 - i), 4.0f});
    for (int i = 0; i < 4; ++i) p.points.push_back({0.0f, static_cast<float>(4 - i)});
    p.closed = true;
    return p;
}

TEST(Oversketch, ReplacesTheShorterArcOfAClosedCurveInEitherDirection) {
    // A dent pushed into the bottom side, from (1, 0) to (3, 0).
    const Polyline dent = line({{1, 0.05f}, {2, 1}, {3, 0.05f}});
    const Polyline dentBackwards = line({{3, 0.05f}, {2, 1}, {1, 0.05f}});
    for (const Polyline& stroke : {dent, dentBackwards}) {
        Result<OversketchResult> r = oversketch(square4(), stroke, 0.2f);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->kind, OversketchKind::ReplacedPart);
        EXPECT_TRUE(r->curve.closed);
        EXPECT_GT(signedArea(r->curve), 0.0) << "still counter-clockwise, as the curve was";
        EXPECT_NEAR(signedArea(r->curve), 16.0 - 1.0, 1e-4) << "the dent's ends were snapped onto the side";
        bool hasDent = false;
        for (glm::vec2 q : r->curve.points) hasDent = hasDent || q == glm::vec2(2, 1);
        EXPECT_TRUE(hasDent);
        for (glm::vec2 q : r->curve.points) EXPECT_NE(q, glm::vec2(2, 0)) << "the replaced part is gone";
        EXPECT_NE(r->curve.points.back(), r->curve.points.front());
    }
}

TEST(Oversketch, ReplacesAcrossTheStartOfAClosedCurve) {
    // The first vertex (0, 0) lies inside the replaced part: from (0, 1) on the left side to (1, 0).
    const Polyline corner = line({{0.05f, 1.0f}, {0.8f, 0.8f}, {1.0f, 0.05f}});
    Result<OversketchResult> r = oversketch(square4(), corner, 0.2f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kind, OversketchKind::ReplacedPart);
    for (glm::vec2 q : r->curve.points) EXPECT_NE(q, glm::vec2(0, 0)) << "the corner was cut";
    EXPECT_NEAR(signedArea(r->curve), 15.2, 1e-4);
    EXPECT_EQ(r->curve.size(), square4().size() - 3 + 3);
}

TEST(Oversketch, ALoopDrawnOverAClosedCurveReplacesIt) {
    const Polyline loop = line({{0.05f, 0}, {2, -1}, {4, 0}, {2, 5}, {0.06f, 0.05f}});
    Result<OversketchResult> r = oversketch(square4(), loop, 0.2f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kind, OversketchKind::NewCurve);
    const Polyline oneEnd = line({{0.05f, 0}, {-3, -3}, {-5, -5}});
    EXPECT_EQ(oversketch(square4(), oneEnd, 0.2f)->kind, OversketchKind::NewCurve)
        << "a loop has no tail to extend";
}

TEST(Oversketch, RejectsBadInput) {
    EXPECT_FALSE(oversketch(tenUnits(), line({{1, 1}}), 0.2f).ok());
    EXPECT_FALSE(oversketch(tenUnits(), line({}), 0.2f).ok());
    EXPECT_FALSE(
        oversketch(tenUnits(), line({{1, 1}, {2, 2}}), std::numeric_limits<float>::quiet_NaN()).ok());
}

}  // namespace
}  // namespace sf::editor

namespace sf::editor {
namespace {

TEST(Snap, EndsWithinTheToleranceLandOnTheAxisAndOthersStay) {
    Polyline stroke{{{0, 0.04f}, {1, 1}, {2, -0.03f}}, false};
    const AxisSnap both = snapEndsToAxis(stroke, 0.05f);
    EXPECT_TRUE(both.start && both.end);
    EXPECT_EQ(stroke.points.front(), glm::vec2(0, 0));
    EXPECT_EQ(stroke.points.back(), glm::vec2(2, 0));
    EXPECT_EQ(stroke.points[1], glm::vec2(1, 1)) << "only the ends";
    Polyline far{{{0, 0.2f}, {1, 0.01f}, {2, 0.3f}}, false};
    const AxisSnap none = snapEndsToAxis(far, 0.05f);
    EXPECT_FALSE(none.start || none.end);
    EXPECT_EQ(far.points[1], glm::vec2(1, 0.01f));
    Polyline nan{{{0, 0.0f}, {1, 0.0f}}, false};
    EXPECT_FALSE(snapEndsToAxis(nan, std::numeric_limits<float>::quiet_NaN()).start);
}

TEST(Snap, TheGridMovesEveryPointToItsNearestGridPointAndDropsRepeats) {
    const Polyline stroke{{{0.1f, 0.1f}, {0.2f, 0.1f}, {0.6f, 0.4f}, {1.1f, 0.9f}}, false};
    const Polyline snapped = snapToGrid(stroke, 0.5f);
    ASSERT_EQ(snapped.size(), 3u);
    EXPECT_EQ(snapped.points[0], glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(snapped.points[1], glm::vec2(0.5f, 0.5f));
    EXPECT_EQ(snapped.points[2], glm::vec2(1.0f, 1.0f));
    EXPECT_EQ(snapToGrid(stroke, 0.0f), stroke) << "no grid: unchanged";
    EXPECT_EQ(snapToGrid(stroke, std::numeric_limits<float>::infinity()), stroke);
    EXPECT_EQ(snapToGrid(Polyline{{{0.1f, 0.1f}, {0.2f, 0.2f}}, false}, 1.0f).size(), 1u);
}

}  // namespace
}  // namespace sf::editor
