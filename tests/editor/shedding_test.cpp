// view/shedding.hpp: what the editor's viewport sheds under frame-time pressure (issue 13,
// multisampling that adapts), and what the pressure is told of each frame.
#include "view/shedding.hpp"

#include <sketchform/render/detail.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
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
    for (int i = 0; i < 4; ++i) EXPECT_EQ(input.told(12.0f, 16.0f, false, 0), 12.0f);
    EXPECT_EQ(input.told(40.0f, 16.0f, false, 0), 16.0f) << "a lone slow frame holds, however slow";
    for (int i = 0; i < 3; ++i) EXPECT_EQ(input.told(20.0f, 16.0f, false, 0), 16.0f);
    EXPECT_EQ(input.told(12.0f, 16.0f, false, 0), 12.0f);
    EXPECT_EQ(input.told(20.0f, 16.0f, false, 0), 16.0f) << "5 of the last 10 slow: not most";
    EXPECT_EQ(input.told(20.0f, 16.0f, false, 0), 20.0f) << "6 of the last 11 slow: the median is over";
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(input.told(20.0f, 16.0f, false, 0), 16.0f) << "the count starts again after a rise: " << i;
    }
    EXPECT_EQ(input.told(20.0f, 16.0f, false, 0), 20.0f) << "nine slow frames at the new level: raises";
    for (int i = 0; i < 15; ++i) {
        EXPECT_EQ(input.told(i % 2 ? 20.0f : 12.0f, 16.0f, false, 0), i % 2 ? 16.0f : 12.0f)
            << "the median of 15 alternating frames, 7 slow, is within budget: " << i;
    }
    EXPECT_EQ(input.told(90.0f, 16.0f, true, 0), std::nullopt) << "a new target's frame is not told";
    EXPECT_EQ(input.told(40.0f, 16.0f, false, 0), 16.0f) << "counted again";
    EXPECT_EQ(input.told(12.0f, 16.0f, false, 0), 12.0f);
    EXPECT_EQ(input.told(12.0f, 16.0f, false, 0), 12.0f);
    EXPECT_EQ(input.told(40.0f, 16.0f, false, 0), 16.0f) << "1 of the last 3 far over: not yet";
    EXPECT_EQ(input.told(40.0f, 16.0f, false, 0), 40.0f) << "2 of the last 3 far over budget: at once";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(std::isnan(*input.told(nan, 16.0f, false, 0))) << "passed on: updatePressure counts it calm";
    for (int i = 0; i < 9; ++i) (void)input.told(nan, 16.0f, false, 0);
    EXPECT_EQ(input.told(40.0f, 16.0f, false, 0), 16.0f) << "NaNs are not slow frames";
    EXPECT_EQ(input.told(40.0f, 16.0f, false, 0), 40.0f) << "two far over among the last three are";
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
        pressure =
            updatePressure(pressure, *input.told(ms, budget.frameBudgetMs, false, pressure.level), budget);
    }
    EXPECT_EQ(pressure.level, 0);
    for (int i = 0; i < 18; ++i) {
        pressure =
            updatePressure(pressure, *input.told(25.0f, budget.frameBudgetMs, false, pressure.level), budget);
    }
    EXPECT_EQ(pressure.level, 2);
}

// A level is given back once the level below is predicted to fit again: a view at one sample (level 1)
// on a machine that gets busy (frames 1.5 times slower) rises to level 2, and when the machine is quiet
// again falls back to 1, and stays there (level 0, four samples, would not fit); updatePressure alone
// would have kept it at 2 (its frames never fall under half the budget).
TEST(PressureInput, GivesALevelBackOnceTheLevelBelowIsPredictedToFit) {
    PressureInput input;
    DetailSettings budget;
    budget.frameBudgetMs = 16.0f;
    DetailPressure pressure;
    const std::array<float, kMaxPressure + 1> cost = {20.0f, 12.0f, 8.0f, 5.0f, 4.0f};  // ms a level
    int changes = 0;
    const auto play = [&](int frames, float load) {
        for (int i = 0; i < frames; ++i) {
            const std::uint8_t before = pressure.level;
            if (const std::optional<float> told =
                    input.told(cost[pressure.level] * load, budget.frameBudgetMs, false, pressure.level)) {
                pressure = updatePressure(pressure, *told, budget);
            }
            if (input.relax(budget.frameBudgetMs, pressure.level)) {
                --pressure.level;
                pressure.calmFrames = 0;
            }
            if (pressure.level != before) ++changes;
        }
    };
    play(60, 1.0f);
    EXPECT_EQ(pressure.level, 1) << "four samples do not fit, one does";
    play(60, 1.5f);
    EXPECT_EQ(pressure.level, 2) << "busy: one sample is over budget";
    play(60, 1.0f);
    EXPECT_EQ(pressure.level, 1) << "quiet again: the level below fits and is given back";
    changes = 0;
    play(600, 1.0f);
    EXPECT_EQ(pressure.level, 1);
    EXPECT_EQ(changes, 0) << "and it holds: no level is tried and dropped again";

    DetailPressure alone{2, 0};  // the same quiet frames told to updatePressure only
    for (int i = 0; i < 600; ++i) alone = updatePressure(alone, cost[alone.level], budget);
    EXPECT_EQ(alone.level, 2);
}

// relax() says nothing for a level told() has not seen, nor at level 0, nor before a full window.
TEST(PressureInput, RelaxNeedsTheLevelItSawRiseAndAFullWindow) {
    PressureInput input;
    EXPECT_FALSE(input.relax(16.0f, 0));
    for (int i = 0; i < 30; ++i) (void)input.told(4.0f, 16.0f, false, 2);
    EXPECT_FALSE(input.relax(16.0f, 2)) << "level 2 was never seen rising: nothing to predict from";
    PressureInput rising;
    for (int i = 0; i < 9; ++i) (void)rising.told(30.0f, 16.0f, false, 0);  // the ninth raises
    for (int i = 0; i < 14; ++i) {
        (void)rising.told(2.0f, 16.0f, false, 1);
        EXPECT_FALSE(rising.relax(16.0f, 1)) << "before a full window: " << i;
    }
    (void)rising.told(2.0f, 16.0f, false, 1);
    EXPECT_FALSE(rising.relax(16.0f, 1)) << "30 ms x 2 / 2 = 30 ms: level 0 would not fit";
    EXPECT_FALSE(rising.relax(16.0f, 2)) << "a level other than the one it saw";
}

}  // namespace
}  // namespace sf
