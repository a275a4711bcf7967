// The parameter helpers of generate/params.hpp: the preview level of detail.
#include <sketchform/generate/params.hpp>

#include <gtest/gtest.h>

namespace sf {
namespace {

TEST(Coarsened, HalvesPointsAndDoublesSpacingPerLevelDownToAFloor) {
    LatheParams p;
    p.sampleLength = 0.1f;
    p.pointsPerRing = 64;
    EXPECT_EQ(coarsened(p, 0), p);
    EXPECT_EQ(coarsened(p, 1).pointsPerRing, 32);
    EXPECT_FLOAT_EQ(coarsened(p, 1).sampleLength, 0.2f);
    EXPECT_EQ(coarsened(p, 3).pointsPerRing, 8);
    EXPECT_EQ(coarsened(p, 9), coarsened(p, kMaxDetailLevel)) << "levels clamp";
    EXPECT_EQ(coarsened(p, -2), p);
    p.pointsPerRing = 12;
    EXPECT_EQ(coarsened(p, 3).pointsPerRing, 8) << "floor";
    p.pointsPerRing = 5;
    EXPECT_EQ(coarsened(p, 2).pointsPerRing, 5) << "never more than the input";
    p.pointsPerRing = 1;
    EXPECT_EQ(coarsened(p, 2).pointsPerRing, 1) << "invalid input stays invalid, to be reported";
    p.sampleLength = -1.0f;
    EXPECT_EQ(coarsened(p, 2).sampleLength, -1.0f);
    SweepParams s;
    s.pointsPerRing = 32;
    EXPECT_EQ(coarsened(s, 2).pointsPerRing, 8);
    EXPECT_FLOAT_EQ(coarsened(s, 2).sampleLength, 0.4f);
}

}  // namespace
}  // namespace sf
