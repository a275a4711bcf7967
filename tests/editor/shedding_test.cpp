// view/shedding.hpp: what the editor's viewport sheds under frame-time pressure (issue 13,
// multisampling that adapts), and what the pressure is told of each frame.
#include "view/shedding.hpp"

#include <sketchform/render/detail.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

namespace sf {
namespace {

// Issue 13: the viewport drops to one sample (and at pressure 3 to half resolution) only while the view
// moves under pressure, stays at one sample until the view is still, and is back at the chosen samples
// once it is.
TEST(ViewportShedding, OneSampleFromTheFirstLevelUntilTheViewIsStill) {
    ViewportShedding shedding;
    EXPECT_EQ(shedding.next(4, true, 0, true), (ViewportPixels{4, 1.0f})) << "no pressure";
    EXPECT_FALSE(shedding.shed());
    EXPECT_EQ(shedding.next(4, true, 1, true), (ViewportPixels{1, 1.0f}));
    EXPECT_TRUE(shedding.shed());
    EXPECT_EQ(shedding.next(4, true, 0, true), (ViewportPixels{1, 1.0f}))
        << "the pressure fell while the view moves: still one sample, no switching edges";
    EXPECT_EQ(shedding.next(4, true, 3, true), (ViewportPixels{1, 0.5f}));
    EXPECT_EQ(shedding.next(4, true, 2, true), (ViewportPixels{1, 1.0f}))
        << "full resolution below pressure 3";
    EXPECT_EQ(shedding.next(4, true, 4, false), (ViewportPixels{4, 1.0f})) << "still: the chosen count again";
    EXPECT_FALSE(shedding.shed());
    EXPECT_EQ(shedding.next(4, true, 0, true), (ViewportPixels{4, 1.0f}))
        << "moving again, no pressure: kept";
    EXPECT_EQ(shedding.next(4, false, 4, true), (ViewportPixels{4, 1.0f})) << "not allowed: never shed";
    EXPECT_FALSE(shedding.shed());
    EXPECT_EQ(shedding.next(1, true, 0, false).samples, 1u);
    EXPECT_EQ(shedding.next(1, true, 2, true), (ViewportPixels{1, 1.0f}));
    EXPECT_EQ(shedding.next(0, true, 0, false).samples, 1u) << "0 counts as 1";
}

// The geometry's preview rule starts one pressure level after the samples, when there are samples to shed.
TEST(ViewportShedding, GeometryComesCoarseOneLevelAfterTheSamples) {
    EXPECT_EQ(geometryPressure(4, true, 0), 0);
    EXPECT_EQ(geometryPressure(4, true, 1), 0) << "the first level is the samples' alone";
    EXPECT_EQ(geometryPressure(4, true, 2), 1);
    EXPECT_EQ(geometryPressure(4, true, kMaxPressure), kMaxPressure - 1);
    EXPECT_EQ(geometryPressure(1, true, 1), 1) << "no samples to shed: the geometry takes the first level";
    EXPECT_EQ(geometryPressure(4, false, 2), 2) << "shedding not allowed: the level is passed on";
}

// What the pressure is told: a slow frame as the budget (it holds) unless the median of the frames since
// the last rise or new target (at least 9 of them, at most the last 15) is over budget too, or that of
// the last three over twice the budget, when it is told as it is (it raises) and the count starts
// again; frames within budget as they are (the calm count); a frame with a new viewport target not at
// all, which also starts the count again.
TEST(PressureInput, RaisesOnlyWhenMostRecentFramesAreSlowAndNothingOfANewTarget) {
    PressureInput input;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(input.told(12.0f, 16.0f, false), 12.0f);
    EXPECT_EQ(input.told(40.0f, 16.0f, false), 16.0f) << "a lone slow frame holds, however slow";
    for (int i = 0; i < 3; ++i) EXPECT_EQ(input.told(20.0f, 16.0f, false), 16.0f);
    EXPECT_EQ(input.told(12.0f, 16.0f, false), 12.0f);
    EXPECT_EQ(input.told(20.0f, 16.0f, false), 16.0f) << "5 of the last 10 slow: not most";
    EXPECT_EQ(input.told(20.0f, 16.0f, false), 20.0f) << "6 of the last 11 slow: the median is over";
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(input.told(20.0f, 16.0f, false), 16.0f) << "the count starts again after a rise: " << i;
    }
    EXPECT_EQ(input.told(20.0f, 16.0f, false), 20.0f) << "nine slow frames at the new level: raises";
    for (int i = 0; i < 15; ++i) {
        EXPECT_EQ(input.told(i % 2 ? 20.0f : 12.0f, 16.0f, false), i % 2 ? 16.0f : 12.0f)
            << "the median of 15 alternating frames, 7 slow, is within budget: " << i;
    }
    EXPECT_EQ(input.told(90.0f, 16.0f, true), std::nullopt) << "a new target's frame is not told";
    EXPECT_EQ(input.told(40.0f, 16.0f, false), 16.0f) << "counted again";
    EXPECT_EQ(input.told(12.0f, 16.0f, false), 12.0f);
    EXPECT_EQ(input.told(12.0f, 16.0f, false), 12.0f);
    EXPECT_EQ(input.told(40.0f, 16.0f, false), 16.0f) << "1 of the last 3 far over: not yet";
    EXPECT_EQ(input.told(40.0f, 16.0f, false), 40.0f) << "2 of the last 3 far over budget: at once";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(std::isnan(*input.told(nan, 16.0f, false))) << "passed on: updatePressure counts it calm";
    for (int i = 0; i < 9; ++i) (void)input.told(nan, 16.0f, false);
    EXPECT_EQ(input.told(40.0f, 16.0f, false), 16.0f) << "NaNs are not slow frames";
    EXPECT_EQ(input.told(40.0f, 16.0f, false), 40.0f) << "two far over among the last three are";
}

// Through the pressure itself: frames that jitter about a median within budget, even in bursts of three
// slow ones, never raise it; frames slow for good raise it one level per nine.
TEST(PressureInput, JitterAboutTheBudgetDoesNotRatchetThePressureUp) {
    PressureInput input;
    DetailSettings budget;
    budget.frameBudgetMs = 16.0f;
    DetailPressure pressure;
    for (int i = 0; i < 600; ++i) {
        const float ms = i % 10 < 3 ? 21.0f : 12.0f;  // three frames in ten over budget, in a row
        pressure = updatePressure(pressure, *input.told(ms, budget.frameBudgetMs, false), budget);
    }
    EXPECT_EQ(pressure.level, 0);
    for (int i = 0; i < 18; ++i) {
        pressure = updatePressure(pressure, *input.told(25.0f, budget.frameBudgetMs, false), budget);
    }
    EXPECT_EQ(pressure.level, 2);
}

}  // namespace
}  // namespace sf
