#include <sketchform/geometry/function.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sf {
namespace {

PiecewiseFunction make(std::vector<glm::vec2> points) {
    Result<PiecewiseFunction> f = PiecewiseFunction::create(Polyline{std::move(points), false});
    EXPECT_TRUE(f) << (f ? "" : f.error().message);
    return f ? *f : *PiecewiseFunction::create(Polyline{{{0, 0}, {1, 0}}, false});
}

TEST(PiecewiseFunction, EvaluatesLinearlyBetweenPointsAndFlatOutside) {
    const PiecewiseFunction f = make({{0, 0}, {1, 2}, {3, 0}});
    EXPECT_FLOAT_EQ(f.evaluate(0.5f), 1.0f);
    EXPECT_FLOAT_EQ(f.evaluate(2.0f), 1.0f);
    EXPECT_FLOAT_EQ(f.evaluate(-5.0f), 0.0f);
    EXPECT_FLOAT_EQ(f.evaluate(10.0f), 0.0f);
    EXPECT_FLOAT_EQ(f.evaluate(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(PiecewiseFunction, SlopeIsContinuousAcrossVertices) {
    const PiecewiseFunction f = make({{0, 0}, {1, 2}, {3, 0}});
    EXPECT_FLOAT_EQ(f.slope(0.0f), 2.0f);
    EXPECT_FLOAT_EQ(f.slope(1.0f), 0.5f);  // mean of 2 and -1
    EXPECT_NEAR(f.slope(0.999f), f.slope(1.001f), 0.01f);
    EXPECT_FLOAT_EQ(f.slope(3.0f), -1.0f);
    EXPECT_FLOAT_EQ(f.slope(4.0f), 0.0f) << "flat outside the drawn range";
    const PiecewiseFunction line = make({{0, 1}, {2, 5}});
    EXPECT_FLOAT_EQ(line.slope(0.7f), 2.0f);
}

TEST(PiecewiseFunction, StrokesDrawnRightToLeftAreReversed) {
    const PiecewiseFunction f = make({{3, 0}, {1, 2}, {0, 0}});
    EXPECT_FLOAT_EQ(f.minX(), 0.0f);
    EXPECT_FLOAT_EQ(f.evaluate(0.5f), 1.0f);
}

TEST(PiecewiseFunction, BacktrackingIsIgnoredUntilThePenPassesTheFurthestX) {
    // The pen goes right to 2, loops back to 1, then continues to 4.
    const PiecewiseFunction f = make({{0, 0}, {2, 2}, {1, 5}, {1.5f, 9}, {3, 3}, {4, 4}});
    ASSERT_EQ(f.points().size(), 4u);
    EXPECT_EQ(f.points()[2], glm::vec2(3, 3));
    EXPECT_FLOAT_EQ(f.evaluate(1.0f), 1.0f);
    for (std::size_t i = 1; i < f.points().size(); ++i) EXPECT_GT(f.points()[i].x, f.points()[i - 1].x);
}

TEST(PiecewiseFunction, RejectsStrokesThatAreNotFunctions) {
    auto error = [](std::vector<glm::vec2> points) {
        Result<PiecewiseFunction> f = PiecewiseFunction::create(Polyline{std::move(points), false});
        return f ? std::string() : f.error().message;
    };
    EXPECT_EQ(error({}), "function stroke has 0 points; it needs at least 2");
    EXPECT_EQ(error({{1, 1}}), "function stroke has 1 point; it needs at least 2");
    EXPECT_EQ(error({{1, 0}, {1, 3}, {1, -2}}),
              "function stroke has no extent in x: draw it from left to right");
    EXPECT_EQ(error({{0, 0}, {1, std::numeric_limits<float>::infinity()}}),
              "function stroke point 1 is not a finite number");
}

}  // namespace
}  // namespace sf
