#include <sketchform/geometry/segment_bvh.hpp>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <random>

namespace sf {
namespace {

Polyline circle(std::size_t n, float r = 1.0f) {
    Polyline line;
    line.closed = true;
    for (std::size_t i = 0; i < n; ++i) {
        const float t = 2.0f * glm::pi<float>() * static_cast<float>(i) / static_cast<float>(n);
        line.points.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    return line;
}

TEST(SegmentBvh, HitsTheNearestSegment) {
    const Polyline square{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, true};
    const SegmentBvh bvh(square);
    auto hit = bvh.raycast({1, 2}, {1, 0});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->distance, 3.0f);
    EXPECT_EQ(hit->segment, 1u);
    hit = bvh.raycast({1, 2}, {-1, 0});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->distance, 1.0f);
    EXPECT_EQ(hit->segment, 3u) << "the closing segment counts for a closed line";
    EXPECT_FALSE(bvh.raycast({1, 2}, {1, 0}, 2.0f)) << "beyond maxDistance";
    EXPECT_FALSE(bvh.raycast({10, 2}, {1, 0})) << "pointing away";
    EXPECT_FALSE(SegmentBvh(Polyline{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, false}).raycast({1, 2}, {-1, 0}));
}

TEST(SegmentBvh, ParallelRaysAndDegenerateLinesDoNotHit) {
    const SegmentBvh bvh(Polyline{{{0, 0}, {4, 0}}, false});
    EXPECT_FALSE(bvh.raycast({-1, 0}, {1, 0})) << "sliding along the segment";
    EXPECT_FALSE(SegmentBvh(Polyline{}).raycast({0, 0}, {1, 0}));
    EXPECT_FALSE(SegmentBvh(Polyline{{{1, 1}, {1, 1}}, false}).raycast({0, 1}, {1, 0}));
    EXPECT_EQ(SegmentBvh(Polyline{{{1, 1}, {1, 1}}, false}).segmentCount(), 0u);
}

TEST(SegmentBvh, AxisParallelRayFromABoxEdgeStillHits) {
    const SegmentBvh bvh(circle(200, 2.0f));
    const auto hit = bvh.raycast({0, -2}, {0, 1});  // from the lowest point straight up
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 0.0f, 1e-3f);
    const auto up = bvh.raycast({0, 0}, {0, 1});
    ASSERT_TRUE(up);
    EXPECT_NEAR(up->distance, 2.0f, 1e-3f);
}

TEST(SegmentBvh, AgreesWithBruteForceOnRandomRays) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f), angle(0.0f, 6.2831853f);
    Polyline wiggly;
    for (int i = 0; i < 1000; ++i) {
        const float t = static_cast<float>(i) / 100.0f;
        wiggly.points.emplace_back(std::cos(t) * (1.0f + 0.5f * std::sin(7 * t)),
                                   std::sin(t) * 2.0f + 0.1f * t);
    }
    const SegmentBvh bvh(wiggly);
    EXPECT_GT(bvh.nodeCount(), 100u);
    int hits = 0;
    for (int k = 0; k < 5000; ++k) {
        const glm::vec2 o(coord(rng), coord(rng));
        const float a = angle(rng);
        const glm::vec2 d(std::cos(a), std::sin(a));
        const auto fast = bvh.raycast(o, d);
        const auto slow = bvh.raycastBruteForce(o, d);
        ASSERT_EQ(fast.has_value(), slow.has_value()) << "ray " << k;
        if (fast) {
            ++hits;
            EXPECT_FLOAT_EQ(fast->distance, slow->distance) << "ray " << k;
        }
        // The line query gives both directions' answers in one traversal.
        const SegmentBvh::LineHits line = bvh.linecast(o, d);
        const auto back = bvh.raycastBruteForce(o, -d);
        ASSERT_EQ(line.forward.has_value(), slow.has_value()) << "ray " << k;
        ASSERT_EQ(line.backward.has_value(), back.has_value()) << "ray " << k;
        if (slow) {
            EXPECT_NEAR(line.forward->distance, slow->distance, 1e-5f) << "ray " << k;
        }
        if (back) {
            EXPECT_NEAR(line.backward->distance, back->distance, 1e-5f) << "ray " << k;
            EXPECT_NEAR(glm::distance(line.backward->point, back->point), 0.0f, 1e-4f);
        }
    }
    EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace sf
