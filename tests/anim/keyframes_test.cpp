#include <sketchform/anim/keyframes.hpp>

#include "anim/anim_fixtures.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace sf {
namespace {

using testing::keyAt;
using testing::latheComponent;

TEST(Keyframes, SnapshotRoundTripsEveryInput) {
    Component c = latheComponent();
    c.id = 7;
    c.revision = 3;
    c.lathe.lean = 0.5f;
    c.transform.translate = {1, 2, 3};
    c.colour = {0.1f, 0.2f, 0.3f};
    c.visible = false;
    EXPECT_EQ(withInputs(Component{}, inputsOf(c)).lathe, c.lathe);
    const Component back = withInputs(c, inputsOf(c));
    EXPECT_EQ(back, c);
    Component other = latheComponent();
    other.name = "other";
    other.id = 9;
    const Component moved = withInputs(other, inputsOf(c));
    EXPECT_EQ(moved.id, 9u) << "identity comes from the base";
    EXPECT_EQ(moved.name, "other");
    EXPECT_EQ(moved.transform, c.transform);
    EXPECT_FALSE(moved.visible);
}

TEST(Keyframes, AnEmptyTrackIsValid) {
    EXPECT_TRUE(validateTrack(latheComponent(), Track{}));
}

TEST(Keyframes, RejectsDuplicateKeyFrames) {
    const Component c = latheComponent();
    const Track track{{keyAt(1, c), keyAt(1, c)}, false};
    const Result<void> r = validateKeyOrder(track);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "two keys are at frame 1; a frame can hold one key");
}

TEST(Keyframes, RejectsKeysOutOfOrder) {
    const Component c = latheComponent();
    const Result<void> r = validateKeyOrder(Track{{keyAt(5, c), keyAt(2, c)}, false});
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("increasing frame order"), std::string::npos) << r.error().message;
}

TEST(Keyframes, RejectsNanAndHugeFrames) {
    const Component c = latheComponent();
    const Result<void> nan =
        validateKeyOrder(Track{{keyAt(std::numeric_limits<float>::quiet_NaN(), c)}, false});
    ASSERT_FALSE(nan);
    EXPECT_NE(nan.error().message.find("not a finite number"), std::string::npos) << nan.error().message;
    EXPECT_FALSE(validateKeyOrder(Track{{keyAt(2e7f, c)}, false}));
}

TEST(Keyframes, ValidateTrackNamesTheFrameOfABadKey) {
    Component bad = latheComponent();
    bad.lathe.profile.points = {{0, 1}};
    const Track track{{keyAt(1, latheComponent()), keyAt(4, bad)}, false};
    const Result<void> r = validateTrack(latheComponent(), track);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message.rfind("key at frame 4: ", 0), 0u) << r.error().message;

    Track badEasing{{keyAt(1, latheComponent()), keyAt(4, latheComponent())}, false};
    badEasing.keys[0].easing = Easing{EasingKind::Drawn, {}};
    const Result<void> e = validateTrack(latheComponent(), badEasing);
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().message.find("key at frame 1: drawn easing"), std::string::npos) << e.error().message;
}

TEST(Keyframes, SetKeyKeepsFramesSortedAndReplacesTheSameFrame) {
    const Component c = latheComponent();
    Track track;
    ASSERT_TRUE(setKey(track, keyAt(10, c)));
    ASSERT_TRUE(setKey(track, keyAt(0, c)));
    ASSERT_TRUE(setKey(track, keyAt(5, c)));
    Key replacement = keyAt(5, c);
    replacement.inputs.lathe.lean = 2.0f;
    ASSERT_TRUE(setKey(track, replacement));
    ASSERT_EQ(track.keys.size(), 3u);
    EXPECT_EQ(track.keys[0].frame, 0.0f);
    EXPECT_EQ(track.keys[1].frame, 5.0f);
    EXPECT_EQ(track.keys[1].inputs.lathe.lean, 2.0f);
    EXPECT_EQ(track.keys[2].frame, 10.0f);
    EXPECT_TRUE(validateKeyOrder(track));

    const Track before = track;
    EXPECT_FALSE(setKey(track, keyAt(std::numeric_limits<float>::infinity(), c)));
    EXPECT_EQ(track, before) << "a failed setKey leaves the track alone";
}

}  // namespace
}  // namespace sf
