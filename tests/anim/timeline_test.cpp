#include <sketchform/anim/timeline.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace sf {
namespace {

TEST(Timeline, DefaultsAreValid) {
    EXPECT_TRUE(validateTimeline(Timeline{}));
}

TEST(Timeline, RejectsAZeroNegativeNanOrHugeFrameRate) {
    for (float fps : {0.0f, -24.0f, std::numeric_limits<float>::quiet_NaN(),
                      std::numeric_limits<float>::infinity(), 1000.5f}) {
        Timeline t;
        t.framesPerSecond = fps;
        const Result<void> r = validateTimeline(t);
        ASSERT_FALSE(r) << fps;
        EXPECT_NE(r.error().message.find("frame rate"), std::string::npos) << r.error().message;
    }
    Timeline fast;
    fast.framesPerSecond = 1000.0f;
    EXPECT_TRUE(validateTimeline(fast));
}

TEST(Timeline, RejectsAnEndBeforeTheStart) {
    Timeline t;
    t.startFrame = 10;
    t.endFrame = 9;
    const Result<void> r = validateTimeline(t);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "end frame 9 is before start frame 10; the timeline must end at or after its start");
    t.endFrame = 10;
    EXPECT_TRUE(validateTimeline(t)) << "a one-frame timeline";
    EXPECT_EQ(frameCount(t), 1);
}

TEST(Timeline, RejectsFramesOutOfRange) {
    Timeline t;
    t.startFrame = -kMaxTimelineFrame - 1;
    EXPECT_FALSE(validateTimeline(t));
    t.startFrame = 0;
    t.endFrame = std::numeric_limits<int>::max();
    EXPECT_FALSE(validateTimeline(t));
}

TEST(Timeline, MapsTimeToWholeFrames) {
    Timeline t;  // 24 fps, frames 1..48
    t.loop = false;
    EXPECT_EQ(frameAtTime(t, 0.0), 1);
    EXPECT_EQ(frameAtTime(t, 0.99 / 24.0), 1);
    EXPECT_EQ(frameAtTime(t, 1.0 / 24.0 + 1e-9), 2);
    EXPECT_EQ(frameAtTime(t, 1.0), 25);
    EXPECT_EQ(timeOfFrame(t, 25), 1.0);
}

TEST(Timeline, HoldsTheEndWithoutLooping) {
    Timeline t;
    t.loop = false;
    EXPECT_EQ(frameAtTime(t, 2.0), 48);
    EXPECT_EQ(frameAtTime(t, 1e12), 48);
    EXPECT_EQ(frameAtTime(t, std::numeric_limits<double>::infinity()), 1) << "non-finite shows the start";
    EXPECT_EQ(frameAtTime(t, -5.0), 1);
}

TEST(Timeline, LoopingWrapsToTheStart) {
    Timeline t;  // 48 frames: 2 seconds
    EXPECT_EQ(frameAtTime(t, 47.0 / 24.0), 48);
    EXPECT_EQ(frameAtTime(t, 2.0), 1);
    EXPECT_EQ(frameAtTime(t, 2.5), 13);
    EXPECT_EQ(frameAtTime(t, 2.0 * 1000.0 + 0.5), 13) << "a thousand loops later";
    EXPECT_EQ(frameAtTime(t, 1e15), frameAtTime(t, 1e15)) << "huge times stay in range";
    EXPECT_GE(frameAtTime(t, 1e15), 1);
    EXPECT_LE(frameAtTime(t, 1e15), 48);
}

TEST(Timeline, NegativeStartFramesWork) {
    Timeline t;
    t.startFrame = -10;
    t.endFrame = -1;
    t.framesPerSecond = 10.0f;
    ASSERT_TRUE(validateTimeline(t));
    EXPECT_EQ(frameAtTime(t, 0.55), -5);
    EXPECT_EQ(frameAtTime(t, 1.05), -10);
}

}  // namespace
}  // namespace sf
