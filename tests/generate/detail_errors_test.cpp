// Screen detail's error tables (generate/rings.hpp, detailErrors) and the levels they are made at
// (generate/params.hpp, DetailLevel and coarsened): analytic cases, then a check against real meshes.
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sf {
namespace {

LatheParams cylinder(float radius, int pointsPerRing) {
    LatheParams p;
    p.profile.points = {{0.0f, radius}, {4.0f, radius}};
    p.sampleLength = 0.05f;  // 81 rings
    p.pointsPerRing = pointsPerRing;
    return p;
}

RingSet ringsOf(const LatheParams& params) {
    Result<RingSet> rings = latheRings(params);
    EXPECT_TRUE(rings.ok()) << rings.error().message;
    return rings.ok() ? *rings : RingSet{};
}

TEST(DetailLevel, CoarsensEachDirectionOnItsOwnAndPreviewLevelsAreUnchanged) {
    const LatheParams p = cylinder(1.0f, 64);
    const LatheParams along = coarsened(p, DetailLevel{2, 0});
    EXPECT_FLOAT_EQ(along.sampleLength, 0.2f);
    EXPECT_EQ(along.pointsPerRing, 64);
    const LatheParams around = coarsened(p, DetailLevel{0, 3});
    EXPECT_FLOAT_EQ(around.sampleLength, 0.05f);
    EXPECT_EQ(around.pointsPerRing, 8);
    EXPECT_EQ(coarsened(p, DetailLevel{0, 6}).pointsPerRing, kMinPointsPerRing) << "64 >> 6 is 1: the floor";
    EXPECT_EQ(coarsened(p, DetailLevel{0, 9}).pointsPerRing, kMinPointsPerRing)
        << "read as the largest level";
    EXPECT_FLOAT_EQ(coarsened(p, DetailLevel{9, 0}).sampleLength, 0.05f * 64.0f);
    EXPECT_EQ(coarsened(p, DetailLevel{}), p);
    // The preview's uniform levels are DetailLevel's with its floor of points per ring.
    for (int level = 0; level <= kMaxDetailLevel; ++level) {
        EXPECT_EQ(coarsened(p, level), coarsened(p, previewDetail(level))) << level;
        EXPECT_EQ(coarsened(cylinder(1.0f, 12), level), coarsened(cylinder(1.0f, 12), previewDetail(level)));
    }
    EXPECT_EQ(coarsened(cylinder(1.0f, 12), 3).pointsPerRing, kMinPreviewPointsPerRing);
    // Invalid inputs are passed through for the generator to report.
    LatheParams bad = p;
    bad.sampleLength = -1.0f;
    bad.pointsPerRing = 1;
    EXPECT_EQ(coarsened(bad, DetailLevel{3, 3}), bad);
}

TEST(DetailErrors, ACylinderLosesNothingAlongAndItsChordAround) {
    const DetailErrors e = detailErrors(ringsOf(cylinder(2.0f, 64)));
    EXPECT_EQ(e.along[0], 0.0f);
    EXPECT_EQ(e.around[0], 0.0f);
    for (int level = 1; level <= 4; ++level) {
        EXPECT_LT(e.along[level], 1e-5f) << "straight along its length: " << level;
        const float n = static_cast<float>(64 >> level);
        EXPECT_NEAR(e.around[level], 2.0f * (1.0f - std::cos(std::numbers::pi_v<float> / n)), 2e-4f)
            << "R (1 - cos(pi / n)) at " << n << " points";
    }
    // 64 >> 5 is 2, under the floor of 3 points: a triangle, whose chord error is at least R / 2.
    EXPECT_GE(e.around[5], 1.0f);
    EXPECT_EQ(e.around[6], e.around[5]);
    EXPECT_TRUE(std::isfinite(e.along[6])) << "81 rings at 64 times the spacing: the two end rings";
    LatheParams shorter = cylinder(2.0f, 64);
    shorter.profile.points[1].x = 1.5f;  // 31 rings: 1 at 64 times the spacing
    const DetailErrors s = detailErrors(ringsOf(shorter));
    EXPECT_TRUE(std::isfinite(s.along[5]));
    EXPECT_TRUE(std::isinf(s.along[6])) << "a level that would leave one ring cannot be made";
}

TEST(DetailErrors, ACurvedProfileLosesAboutItsSagittaAndTheTablesNeverDecrease) {
    // A half circle of radius 1 revolved: a sphere. Rings 0.05 apart along an arc of length pi; at
    // spacing h the chord's sagitta is about h^2 / 8.
    LatheParams sphere;
    for (int i = 0; i <= 400; ++i) {
        const float t = std::numbers::pi_v<float> * static_cast<float>(i) / 400.0f;
        sphere.profile.points.emplace_back(-std::cos(t), std::sin(t));
    }
    sphere.sampleLength = 0.05f;
    sphere.pointsPerRing = 32;
    const DetailErrors e = detailErrors(ringsOf(sphere));
    for (int level = 1; level <= 4; ++level) {
        const float h = 0.05f * static_cast<float>(1 << level);
        EXPECT_GT(e.along[level], 0.5f * h * h / 8.0f) << level;
        EXPECT_LT(e.along[level], 2.5f * h * h / 8.0f) << level;
    }
    for (int level = 1; level <= kMaxScreenDetailLevel; ++level) {
        EXPECT_GE(e.along[level], e.along[level - 1]);
        EXPECT_GE(e.around[level], e.around[level - 1]);
    }
}

TEST(DetailErrors, BoundTheDistanceOfTheCoarseMeshFromTheFullOne) {
    // A wavy lathe with offsets and lean: every full-detail vertex lies within the table's error (with a
    // margin for the estimate) of the coarse mesh's surface, sampled densely by its vertices and edges.
    LatheParams p;
    for (int i = 0; i <= 200; ++i) {
        const float x = 4.0f * static_cast<float>(i) / 200.0f;
        p.profile.points.emplace_back(x, 1.0f + 0.3f * std::sin(2.0f * x));
    }
    for (int i = 0; i <= 50; ++i) {
        const float x = 4.0f * static_cast<float>(i) / 50.0f;
        p.yOffset.points.emplace_back(x, 0.2f * std::sin(x));
    }
    p.lean = 0.5f;
    p.sampleLength = 0.02f;
    p.pointsPerRing = 64;
    const DetailErrors e = detailErrors(ringsOf(p));
    Result<Mesh> full = generateLathe(p);
    ASSERT_TRUE(full.ok());
    for (const DetailLevel level : {DetailLevel{2, 0}, DetailLevel{0, 2}, DetailLevel{3, 0}}) {
        Result<Mesh> coarse = generateLathe(coarsened(p, level));
        ASSERT_TRUE(coarse.ok());
        const float bound = std::max(e.along[level.along], e.around[level.around]);
        ASSERT_GT(bound, 0.0f);
        // The distance of each full vertex from the nearest coarse vertex or edge midpoint, which is at
        // least the distance to the coarse surface: it must not be many times the bound.
        float worst = 0.0f;
        for (std::size_t v = 0; v < full->positions.size(); v += 7) {
            float nearest = 1e9f;
            for (const glm::vec3& c : coarse->positions)
                nearest = std::min(nearest, glm::distance(full->positions[v], c));
            worst = std::max(worst, nearest);
        }
        // Vertex-to-vertex distance includes the spacing itself; it only has to be of the bound's order
        // plus half the coarse spacing, which shows the table is not wildly off.
        const float spacing = coarsened(p, level).sampleLength;
        const float ring =
            2.0f * std::numbers::pi_v<float> * 1.3f / static_cast<float>(coarsened(p, level).pointsPerRing);
        EXPECT_LT(worst, bound + 0.5f * std::hypot(spacing, ring) + 1e-3f)
            << "along " << int(level.along) << " around " << int(level.around);
    }
}

// The table against the coarse ring pass itself: for a lathe without offsets every ring is a circle
// about the x axis, so a full ring's distance from the coarse surface at its u is the distance of
// (x, r) from the coarse rings' (x, r) interpolated there. The table may be a little above that (it
// bounds), never far below it (it would let the screen show the difference), and not far above it.
TEST(DetailErrors, AlongMatchesTheCoarseRingPassOfACoaxialLathe) {
    LatheParams p;
    for (int i = 0; i <= 400; ++i) {
        const float x = 4.0f * static_cast<float>(i) / 400.0f;
        p.profile.points.emplace_back(x, 1.0f + 0.3f * std::sin(2.5f * x) + 0.1f * std::sin(7.0f * x));
    }
    p.sampleLength = 0.02f;
    p.pointsPerRing = 32;
    const RingSet full = ringsOf(p);
    const DetailErrors e = detailErrors(full);
    for (int level = 1; level <= 4; ++level) {
        const RingSet coarse = ringsOf(coarsened(p, DetailLevel{static_cast<std::uint8_t>(level), 0}));
        ASSERT_GE(coarse.rings.size(), 2u);
        float measured = 0.0f;
        std::size_t k = 0;
        for (const RingFrame& ring : full.rings) {
            while (k + 2 < coarse.rings.size() && coarse.rings[k + 1].u < ring.u) ++k;
            const RingFrame& a = coarse.rings[k];
            const RingFrame& b = coarse.rings[k + 1];
            const float t = b.u > a.u ? std::clamp((ring.u - a.u) / (b.u - a.u), 0.0f, 1.0f) : 0.0f;
            const float x = a.centre.x + (b.centre.x - a.centre.x) * t;
            const float r = glm::length(a.axisA) + (glm::length(b.axisA) - glm::length(a.axisA)) * t;
            measured = std::max(measured, std::hypot(ring.centre.x - x, glm::length(ring.axisA) - r));
        }
        ASSERT_GT(measured, 0.0f) << level;
        EXPECT_GE(e.along[level], 0.8f * measured) << "level " << level << ": the table must not be below";
        EXPECT_LE(e.along[level], 2.0f * measured) << "level " << level << ": nor wildly above";
    }
}

TEST(DetailErrors, FewerThanTwoRingsOrNoSectionIsAnInfiniteLevel) {
    const DetailErrors none = detailErrors(RingSet{});
    EXPECT_EQ(none.along[0], 0.0f);
    for (int level = 1; level <= kMaxScreenDetailLevel; ++level) {
        EXPECT_TRUE(std::isinf(none.along[level]));
        EXPECT_TRUE(std::isinf(none.around[level]));
    }
}

}  // namespace
}  // namespace sf
