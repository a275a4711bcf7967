#include "app/timeline_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace sf::editor {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// 200 pixels, 10 of margin each side, frames 1..11: 18 pixels per frame, frame f at 10 + 18 (f - 1).
TrackLayout elevenFrames() {
    TrackLayout layout;
    layout.width = 200.0f;
    layout.margin = 10.0f;
    layout.firstFrame = 1.0f;
    layout.lastFrame = 11.0f;
    return layout;
}

float pixelOf(float frame) {
    return 10.0f + 18.0f * (frame - 1.0f);
}

std::vector<sf::Key> keysAt(std::initializer_list<float> frames) {
    std::vector<sf::Key> keys;
    for (const float frame : frames) {
        sf::Key key;
        key.frame = frame;
        keys.push_back(key);
    }
    return keys;
}

Timeline timeline(int start, int end, bool loop, float fps = 24.0f) {
    Timeline t;
    t.startFrame = start;
    t.endFrame = end;
    t.loop = loop;
    t.framesPerSecond = fps;
    return t;
}

TEST(TrackLayout, MapsTheRangeBetweenTheMargins) {
    const TrackLayout layout = elevenFrames();
    EXPECT_FLOAT_EQ(layout.pixelsPerFrame(), 18.0f);
    EXPECT_FLOAT_EQ(layout.frameToPixel(1.0f), 10.0f);
    EXPECT_FLOAT_EQ(layout.frameToPixel(11.0f), 190.0f);
    EXPECT_FLOAT_EQ(layout.frameToPixel(6.0f), 100.0f);
    EXPECT_FLOAT_EQ(layout.frameToPixel(0.0f), -8.0f) << "frames outside the range map outside the margins";
    EXPECT_FLOAT_EQ(layout.pixelToFrame(100.0f), 6.0f);
    EXPECT_FLOAT_EQ(layout.pixelToFrame(19.0f), 1.5f);
    for (const float frame : {-3.0f, 1.0f, 2.25f, 7.5f, 11.0f, 30.0f}) {
        EXPECT_NEAR(layout.pixelToFrame(layout.frameToPixel(frame)), frame, 1e-5f);
    }
}

TEST(TrackLayout, OfATimelineShowsItsFrames) {
    const TrackLayout layout = TrackLayout::of(timeline(5, 25, true), 420.0f, 10.0f);
    EXPECT_FLOAT_EQ(layout.firstFrame, 5.0f);
    EXPECT_FLOAT_EQ(layout.lastFrame, 25.0f);
    EXPECT_FLOAT_EQ(layout.width, 420.0f);
    EXPECT_FLOAT_EQ(layout.margin, 10.0f);
    EXPECT_FLOAT_EQ(layout.pixelsPerFrame(), 20.0f);
}

TEST(TrackLayout, DegenerateLayoutsStayFinite) {
    TrackLayout oneFrame = elevenFrames();
    oneFrame.lastFrame = 1.0f;
    EXPECT_FLOAT_EQ(oneFrame.pixelsPerFrame(), 180.0f) << "a one-frame range counts as one frame";
    EXPECT_FLOAT_EQ(oneFrame.frameToPixel(1.0f), 10.0f);

    TrackLayout narrow = elevenFrames();
    narrow.width = 5.0f;  // less than the margins
    EXPECT_FLOAT_EQ(narrow.pixelsPerFrame(), 0.1f) << "a usable width under 1 pixel counts as 1";

    TrackLayout broken;
    broken.width = kNaN;
    broken.margin = kNaN;
    broken.firstFrame = kNaN;
    broken.lastFrame = kInf;
    EXPECT_TRUE(std::isfinite(broken.pixelsPerFrame()));
    EXPECT_GT(broken.pixelsPerFrame(), 0.0f);
    EXPECT_FLOAT_EQ(broken.frameToPixel(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(broken.pixelToFrame(0.0f), 0.0f);

    TrackLayout reversed = elevenFrames();
    reversed.firstFrame = 11.0f;
    reversed.lastFrame = 1.0f;
    EXPECT_FLOAT_EQ(reversed.pixelsPerFrame(), 180.0f);
    EXPECT_FLOAT_EQ(reversed.frameAtPixel(500.0f), 11.0f) << "no whole frames after the first: the first";
}

TEST(TrackLayout, NonFiniteInputMapsToTheStart) {
    const TrackLayout layout = elevenFrames();
    EXPECT_FLOAT_EQ(layout.frameToPixel(kNaN), 10.0f);
    EXPECT_FLOAT_EQ(layout.frameToPixel(kInf), 10.0f);
    EXPECT_FLOAT_EQ(layout.pixelToFrame(kNaN), 1.0f);
    EXPECT_FLOAT_EQ(layout.frameAtPixel(kNaN), 1.0f);
    EXPECT_FLOAT_EQ(layout.frameAtPixel(-kInf), 1.0f);
}

TEST(TrackLayout, FrameAtPixelRoundsAndClamps) {
    const TrackLayout layout = elevenFrames();
    EXPECT_FLOAT_EQ(layout.frameAtPixel(pixelOf(3.4f)), 3.0f);
    EXPECT_FLOAT_EQ(layout.frameAtPixel(pixelOf(3.6f)), 4.0f);
    EXPECT_FLOAT_EQ(layout.frameAtPixel(-50.0f), 1.0f);
    EXPECT_FLOAT_EQ(layout.frameAtPixel(1000.0f), 11.0f);

    TrackLayout fractional = elevenFrames();
    fractional.firstFrame = 0.5f;
    fractional.lastFrame = 3.5f;
    EXPECT_FLOAT_EQ(fractional.frameAtPixel(-100.0f), 1.0f) << "the first whole frame of the range";
    EXPECT_FLOAT_EQ(fractional.frameAtPixel(1000.0f), 3.0f) << "the last whole frame of the range";
}

TEST(KeyNear, FindsTheNearestKeyWithinTheTolerance) {
    const TrackLayout layout = elevenFrames();
    const std::vector<sf::Key> keys = keysAt({2.0f, 4.0f, 9.5f});
    EXPECT_EQ(keyNear(layout, keys, pixelOf(2.0f) + 3.0f, 5.0f), 0u);
    EXPECT_EQ(keyNear(layout, keys, pixelOf(4.0f) - 5.0f, 5.0f), 1u) << "the tolerance is inclusive";
    EXPECT_EQ(keyNear(layout, keys, pixelOf(9.5f), 0.0f), 2u);
    EXPECT_EQ(keyNear(layout, keys, pixelOf(3.0f), 18.0f), 0u) << "a tie goes to the earlier key";
    EXPECT_EQ(keyNear(layout, keys, pixelOf(3.1f), 18.0f), 1u);
    EXPECT_FALSE(keyNear(layout, keys, pixelOf(6.0f), 5.0f).has_value());
}

TEST(KeyNear, RejectsBadInput) {
    const TrackLayout layout = elevenFrames();
    const std::vector<sf::Key> keys = keysAt({2.0f});
    EXPECT_FALSE(keyNear(layout, {}, pixelOf(2.0f), 5.0f).has_value());
    EXPECT_FALSE(keyNear(layout, keys, kNaN, 5.0f).has_value());
    EXPECT_FALSE(keyNear(layout, keys, pixelOf(2.0f), kNaN).has_value());
    EXPECT_FALSE(keyNear(layout, keys, pixelOf(2.0f), -1.0f).has_value());
}

TEST(DragTarget, LandsOnTheWholeFrameUnderTheMouse) {
    const TrackLayout layout = elevenFrames();
    const std::vector<sf::Key> keys = keysAt({2.0f, 4.0f, 5.0f});
    EXPECT_EQ(dragTarget(layout, keys, 0, pixelOf(3.2f)), 3.0f);
    EXPECT_EQ(dragTarget(layout, keys, 0, pixelOf(8.0f)), 8.0f) << "a free frame past another key is fine";
    EXPECT_EQ(dragTarget(layout, keys, 2, 1000.0f), 11.0f) << "clamped to the range";
    EXPECT_EQ(dragTarget(layout, keys, 1, -1000.0f), 1.0f);
    EXPECT_EQ(dragTarget(layout, keys, 1, pixelOf(4.0f)), 4.0f) << "its own frame is not another key's";
}

TEST(DragTarget, NeverLandsOnAnotherKey) {
    const TrackLayout layout = elevenFrames();
    const std::vector<sf::Key> keys = keysAt({2.0f, 4.0f, 5.0f});
    EXPECT_EQ(dragTarget(layout, keys, 0, pixelOf(4.0f)), 3.0f) << "stops just short of the key it meets";
    EXPECT_EQ(dragTarget(layout, keys, 0, pixelOf(5.0f)), 3.0f) << "steps back over a run of keys";
    EXPECT_EQ(dragTarget(layout, keys, 2, pixelOf(4.0f)), 5.0f) << "no free frame before its own: stays";
    EXPECT_EQ(dragTarget(layout, keys, 1, pixelOf(5.0f)), 4.0f);

    const std::vector<sf::Key> fractional = keysAt({2.5f, 4.0f});
    EXPECT_EQ(dragTarget(layout, fractional, 0, pixelOf(4.0f)), 3.0f);
    EXPECT_EQ(dragTarget(layout, fractional, 1, pixelOf(2.5f)), 3.0f) << "2.5 rounds to 3, which is free";

    const std::vector<sf::Key> outside = keysAt({2.0f, 11.0f, 20.0f});
    EXPECT_EQ(dragTarget(layout, outside, 2, pixelOf(11.0f)), 20.0f)
        << "stepping back would leave the range: the key stays where it was";
}

TEST(DragTarget, RejectsBadInput) {
    const TrackLayout layout = elevenFrames();
    const std::vector<sf::Key> keys = keysAt({2.0f, 4.0f});
    EXPECT_EQ(dragTarget(layout, keys, 1, kNaN), 4.0f);
    EXPECT_FALSE(dragTarget(layout, keys, 2, pixelOf(3.0f)).has_value());
    EXPECT_FALSE(dragTarget(layout, {}, 0, pixelOf(3.0f)).has_value());
}

TEST(TickStep, IsTheSmallestNiceStepThatFitsTheLabels) {
    const TrackLayout layout = elevenFrames();  // 18 pixels per frame
    EXPECT_EQ(tickStep(layout, 10.0f), 1);
    EXPECT_EQ(tickStep(layout, 18.0f), 1);
    EXPECT_EQ(tickStep(layout, 30.0f), 2);
    EXPECT_EQ(tickStep(layout, 80.0f), 5);
    EXPECT_EQ(tickStep(layout, 100.0f), 10);
    EXPECT_EQ(tickStep(layout, 1000.0f), 100);

    TrackLayout long_ = elevenFrames();
    long_.width = 1000.0f;
    long_.lastFrame = 1.0e7f;  // 980 pixels over 9,999,999 frames
    EXPECT_EQ(tickStep(long_, 40.0f), 500000);
}

TEST(TickStep, BadSpacingGivesOneAndHugeSpacingIsCapped) {
    const TrackLayout layout = elevenFrames();
    EXPECT_EQ(tickStep(layout, 0.0f), 1);
    EXPECT_EQ(tickStep(layout, -5.0f), 1);
    EXPECT_EQ(tickStep(layout, kNaN), 1);
    EXPECT_EQ(tickStep(layout, kInf), 1);
    EXPECT_EQ(tickStep(layout, 1.0e30f), 2000000000);
}

TEST(TickFrames, AreTheMultiplesOfTheStepInTheRange) {
    const TrackLayout layout = elevenFrames();
    EXPECT_EQ(tickFrames(layout, 1), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
    EXPECT_EQ(tickFrames(layout, 2), (std::vector<int>{2, 4, 6, 8, 10}));
    EXPECT_EQ(tickFrames(layout, 5), (std::vector<int>{5, 10}));
    EXPECT_EQ(tickFrames(layout, 20), (std::vector<int>{}));

    TrackLayout negative = elevenFrames();
    negative.firstFrame = -7.0f;
    negative.lastFrame = 12.0f;
    EXPECT_EQ(tickFrames(negative, 5), (std::vector<int>{-5, 0, 5, 10}));
}

TEST(TickFrames, RejectsBadStepsAndStaysBounded) {
    const TrackLayout layout = elevenFrames();
    EXPECT_TRUE(tickFrames(layout, 0).empty());
    EXPECT_TRUE(tickFrames(layout, -2).empty());

    TrackLayout between = elevenFrames();
    between.firstFrame = 0.2f;
    between.lastFrame = 0.8f;
    EXPECT_TRUE(tickFrames(between, 1).empty()) << "no whole frame in the range";

    TrackLayout huge = elevenFrames();
    huge.firstFrame = -1.0e9f;
    huge.lastFrame = 1.0e9f;
    const std::vector<int> ticks = tickFrames(huge, 1);
    ASSERT_EQ(ticks.size(), kMaxTicks);
    EXPECT_EQ(ticks.front(), -1000000000);
    EXPECT_EQ(ticks.back(), -1000000000 + static_cast<int>(kMaxTicks) - 1);

    TrackLayout beyondInt = elevenFrames();
    beyondInt.firstFrame = 1.0e30f;
    beyondInt.lastFrame = 2.0e30f;
    EXPECT_LE(tickFrames(beyondInt, 1000).size(), 1u) << "clamped to what an int holds, no overflow";
}

// Whatever the width and range, labels spaced by tickStep are at least the asked spacing apart.
TEST(TickStep, KeepsLabelsApartAtAnyZoom) {
    constexpr float kSpacing = 40.0f;
    for (const float width : {30.0f, 200.0f, 1000.0f, 4000.0f}) {
        for (const float last : {1.0f, 10.0f, 48.0f, 1000.0f, 250000.0f, 1.0e7f}) {
            TrackLayout layout;
            layout.width = width;
            layout.margin = 12.0f;
            layout.firstFrame = 1.0f;
            layout.lastFrame = last;
            const int step = tickStep(layout, kSpacing);
            const std::vector<int> ticks = tickFrames(layout, step);
            EXPECT_LE(ticks.size(), static_cast<std::size_t>(std::max(width, 1.0f) / kSpacing) + 2)
                << "width " << width << ", last " << last;
            for (std::size_t i = 1; i < ticks.size(); ++i) {
                const float gap = layout.frameToPixel(static_cast<float>(ticks[i])) -
                                  layout.frameToPixel(static_cast<float>(ticks[i - 1]));
                ASSERT_GE(gap, kSpacing * 0.999f) << "width " << width << ", last " << last;
            }
            if (step > 1) {
                // The nice step before: 5 -> 2, 10 -> 5, 20 -> 10, 50 -> 20, ...
                int leading = step;
                while (leading % 10 == 0) leading /= 10;
                const int previous = leading == 5 ? step / 5 * 2 : step / 2;
                EXPECT_LT(static_cast<float>(previous) * layout.pixelsPerFrame(), kSpacing)
                    << "not needlessly sparse: the next smaller nice step would not fit";
            }
        }
    }
}

TEST(PlaybackStart, StartsInThePlayedRangeOrAtTheStart) {
    const Timeline looping = timeline(1, 48, true);
    EXPECT_FLOAT_EQ(playbackStart(looping, 10.0f), 10.0f);
    EXPECT_FLOAT_EQ(playbackStart(looping, 48.5f), 48.5f);
    EXPECT_FLOAT_EQ(playbackStart(looping, 49.0f), 1.0f);
    EXPECT_FLOAT_EQ(playbackStart(looping, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(playbackStart(looping, kNaN), 1.0f);

    const Timeline once = timeline(1, 48, false);
    EXPECT_FLOAT_EQ(playbackStart(once, 47.5f), 47.5f);
    EXPECT_FLOAT_EQ(playbackStart(once, 48.0f), 1.0f) << "play at the end plays again from the start";

    EXPECT_FLOAT_EQ(playbackStart(timeline(5, 9, true, 0.0f), 7.0f), 5.0f) << "an invalid timeline";
}

TEST(AdvancePlayback, AdvancesByTheFrameRate) {
    const Playback next = advancePlayback(timeline(1, 48, true), 1.0f, 0.5);
    EXPECT_FLOAT_EQ(next.frame, 13.0f);
    EXPECT_TRUE(next.playing);
    EXPECT_FLOAT_EQ(advancePlayback(timeline(1, 48, true, 10.0f), 3.0f, 0.25).frame, 5.5f);
}

TEST(AdvancePlayback, WrapsWhenLooping) {
    const Timeline looping = timeline(1, 48, true);
    Playback next = advancePlayback(looping, 48.5f, 1.0 / 24.0);
    EXPECT_FLOAT_EQ(next.frame, 1.5f);
    EXPECT_TRUE(next.playing);
    next = advancePlayback(looping, 1.0f, 10.0);  // a 10 s stall: 240 frames, five whole loops
    EXPECT_FLOAT_EQ(next.frame, 1.0f);
    next = advancePlayback(looping, 1.0f, 2.0 + 0.5 / 24.0);  // 48.5 frames
    EXPECT_FLOAT_EQ(next.frame, 1.5f);

    const Playback single = advancePlayback(timeline(1, 1, true), 1.0f, 0.05);  // 1.2 frames
    EXPECT_NEAR(single.frame, 1.2f, 1e-5f);
    EXPECT_TRUE(single.playing);
}

TEST(AdvancePlayback, StopsAtTheEndWhenNotLooping) {
    const Timeline once = timeline(1, 48, false);
    Playback next = advancePlayback(once, 40.0f, 0.25);
    EXPECT_FLOAT_EQ(next.frame, 46.0f);
    EXPECT_TRUE(next.playing);
    next = advancePlayback(once, 47.0f, 1.0);
    EXPECT_FLOAT_EQ(next.frame, 48.0f);
    EXPECT_FALSE(next.playing);
    next = advancePlayback(timeline(1, 1, false), 1.0f, 0.01);
    EXPECT_FLOAT_EQ(next.frame, 1.0f);
    EXPECT_FALSE(next.playing);
}

TEST(AdvancePlayback, FramesOutsideTheRangeStartOver) {
    const Playback next = advancePlayback(timeline(1, 48, true), 100.0f, 0.5);
    EXPECT_FLOAT_EQ(next.frame, 13.0f);
    EXPECT_TRUE(next.playing);
    EXPECT_FLOAT_EQ(advancePlayback(timeline(10, 20, false), -3.0f, 0.0).frame, 10.0f);
}

TEST(AdvancePlayback, BadInputNeverMovesBackwardsOrCrashes) {
    const Timeline looping = timeline(1, 48, true);
    EXPECT_FLOAT_EQ(advancePlayback(looping, 10.0f, -1.0).frame, 10.0f);
    EXPECT_FLOAT_EQ(advancePlayback(looping, 10.0f, std::nan("")).frame, 10.0f);
    EXPECT_FLOAT_EQ(advancePlayback(looping, 10.0f, std::numeric_limits<double>::infinity()).frame, 10.0f);
    EXPECT_FLOAT_EQ(advancePlayback(looping, kNaN, 0.5).frame, 13.0f);

    const Playback invalid = advancePlayback(timeline(1, 48, true, kNaN), 10.0f, 0.5);
    EXPECT_FLOAT_EQ(invalid.frame, 10.0f);
    EXPECT_FALSE(invalid.playing);
    const Playback reversed = advancePlayback(timeline(10, 5, true), kNaN, 0.5);
    EXPECT_FLOAT_EQ(reversed.frame, 10.0f);
    EXPECT_FALSE(reversed.playing);
}

}  // namespace
}  // namespace sf::editor
