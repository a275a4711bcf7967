#include <sketchform/generate/sweep.hpp>

#include "generate/mesh_properties.hpp"
#include "generate/shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace sf {
namespace {

// A 6 x 2 rectangle from x = 0 to 6, y = -1 to 1, and a straight centre line through it.
SweepParams boxSweep() {
    SweepParams p;
    p.bounding = Polyline{{{0, -1}, {6, -1}, {6, 1}, {0, 1}}, true};
    p.central.points = {{1, 0}, {5, 0}};
    p.sampleLength = 0.5f;
    p.pointsPerRing = 16;
    return p;
}

TEST(Sweep, RingsSpanTheOutlineAcrossTheCentralCurve) {
    Result<Mesh> mesh = generateSweep(boxSweep());
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {9, 16, false, false}));
    for (std::size_t i = 0; i < 9; ++i) {
        for (std::size_t j = 0; j < 16; ++j) {
            const glm::vec3 v = mesh->positions[i * 16 + j];
            EXPECT_NEAR(v.x, 1.0f + 0.5f * static_cast<float>(i), 1e-5f);
            EXPECT_NEAR(std::hypot(v.y, v.z), 1.0f, 1e-5f) << "ring diameter is the outline's height";
        }
    }
}

TEST(Sweep, RingSizeAndRotationFollowTheMeasuredSegment) {
    // A wedge: the outline's height grows along x, so do the rings.
    SweepParams p;
    p.bounding = Polyline{{{0, -0.5f}, {4, -2.5f}, {4, 2.5f}, {0, 0.5f}}, true};
    p.central.points = {{0.5f, 0}, {3.5f, 0}};
    p.sampleLength = 0.5f;
    p.pointsPerRing = 12;
    Result<Mesh> mesh = generateSweep(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    for (std::size_t i = 0; i < mesh->topology->rings; ++i) {
        const float x = mesh->positions[i * 12].x;
        const float expectedRadius = 0.5f + 0.5f * x;
        EXPECT_NEAR(glm::length(glm::vec2(mesh->positions[i * 12]) - glm::vec2(x, 0.0f)), expectedRadius,
                    1e-4f);
    }
    // A diagonal centre line through a tilted band: rings are perpendicular to it.
    SweepParams tilted;
    tilted.bounding = Polyline{{{0, -1}, {5, 4}, {4, 5}, {-1, 0}}, true};  // band around y = x
    tilted.central.points = {{0.5f, 0.5f}, {4, 4}};
    tilted.sampleLength = 0.5f;
    tilted.pointsPerRing = 8;
    Result<Mesh> diagonal = generateSweep(tilted);
    ASSERT_TRUE(diagonal);
    const glm::vec3 d = diagonal->positions[4] - diagonal->positions[0];  // across ring 0, j = 0 to 4
    EXPECT_NEAR(glm::dot(glm::normalize(d), glm::normalize(glm::vec3(1, 1, 0))), 0.0f, 1e-4f);
}

TEST(Sweep, AutomaticCentralCurveRunsBetweenTheFoldedHalves) {
    // A symmetric lens drawn from its left tip: the fold is at the right tip and the centre line is y = 0.
    Polyline lens;
    lens.closed = true;
    for (int i = 0; i < 100; ++i) {
        const float t = 2.0f * glm::pi<float>() * static_cast<float>(i) / 100.0f;
        lens.points.emplace_back(-2.0f * std::cos(t), std::sin(t));
    }
    Result<Polyline> centre = autoCentralCurve(lens);
    ASSERT_TRUE(centre) << centre.error().message;
    EXPECT_NEAR(centre->points.front().x, -2.0f, 1e-4f);
    EXPECT_NEAR(centre->points.back().x, 2.0f, 1e-3f);
    for (const glm::vec2& p : centre->points) EXPECT_NEAR(p.y, 0.0f, 1e-4f);
}

TEST(Sweep, FishWithAutomaticCentralCurveMakesAClosedLookingBody) {
    SweepParams p;
    p.bounding = test::fishOutline(3);
    p.sampleLength = 0.1f;
    p.pointsPerRing = 24;
    p.capStart = p.capEnd = true;
    Result<Mesh> mesh = generateSweep(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    EXPECT_GT(test::signedVolume(*mesh), 0.0);
    const Bounds b = computeBounds(*mesh);
    EXPECT_LT(b.lo.x, 0.3f);
    EXPECT_GT(b.hi.x, 5.7f);
    EXPECT_NEAR(b.hi.z, -b.lo.z, 1e-4f) << "rings are round in depth";
}

TEST(Sweep, SamplesWhoseRaysMissAreSkipped) {
    SweepParams p = boxSweep();
    p.central.points = {{-2, 0}, {5, 0}};  // starts outside the outline
    Result<Mesh> mesh = generateSweep(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    for (const glm::vec3& v : mesh->positions) EXPECT_GE(v.x, 0.0f);
    EXPECT_LT(mesh->topology->rings, sampleCountForSpacing(p.central, p.sampleLength));
}

TEST(Sweep, CrossSectionAppliesAlongTheCentralCurve) {
    SweepParams p = boxSweep();
    p.pointsPerRing = 40;
    p.crossSections.push_back({0.0f, Polyline{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, true}});
    Result<Mesh> mesh = generateSweep(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    for (std::size_t j = 0; j < 40; ++j) {
        const glm::vec3 v = mesh->positions[j];
        EXPECT_NEAR(std::max(std::abs(v.y), std::abs(v.z)), std::sqrt(0.5f), 1e-3f);
    }
}

TEST(Sweep, PassesPropertyChecksOverManyRandomInputs) {
    for (std::uint32_t seed = 0; seed < 40; ++seed) {
        SCOPED_TRACE(testing::Message() << "seed " << seed);
        std::mt19937 rng(seed);
        SweepParams p;
        p.bounding = seed % 2 ? test::fishOutline(seed, 60 + seed * 5)
                              : test::blob(seed, {1, 2}, 2.0f, 80, {2.0f, 0.7f}, seed % 4 == 0);
        if (seed % 3 == 0) p.central.points = {{-1.5f, 0.1f}, {7, 0.3f}};
        p.sampleLength = std::uniform_real_distribution<float>(0.05f, 0.4f)(rng);
        p.pointsPerRing = std::uniform_int_distribution<int>(3, 64)(rng);
        p.capStart = seed % 3 != 2;
        p.capEnd = seed % 4 != 3;
        if (seed % 5 == 1) p.crossSections = {{0.2f, test::blob(seed)}, {0.7f, test::star(3)}};
        Result<Mesh> mesh = generateSweep(p);
        if (seed % 3 == 0 && !mesh) continue;  // a fixed line may miss a small outline entirely
        ASSERT_TRUE(mesh) << mesh.error().message;
        EXPECT_TRUE(test::checkMeshProperties(*mesh));
    }
}

TEST(Sweep, RejectsBadInputWithAMessage) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    struct Case {
        const char* name;
        SweepParams params;
        const char* message;
    };
    std::vector<Case> cases;
    SweepParams p = boxSweep();
    p.bounding.points.resize(2);
    cases.push_back({"two-point outline", p, "bounding curve has 2 points"});
    p = boxSweep();
    p.bounding.points[1].y = nan;
    cases.push_back({"NaN outline", p, "bounding curve point 1 is not a finite number"});
    p = boxSweep();
    p.central.points = {{1, 0}};
    cases.push_back({"one-point central curve", p, "central curve has 1 point"});
    p = boxSweep();
    p.central.points = {{20, 20}, {30, 20}};
    cases.push_back({"outline never hit", p, "the bounding curve is not around the central curve"});
    p = boxSweep();
    p.sampleLength = 0.0f;
    cases.push_back({"zero sample length", p, "sample length must be a positive number"});
    p = boxSweep();
    p.sampleLength = 1e-6f;
    cases.push_back({"vertex budget", p, "a component may have"});
    p = boxSweep();
    p.central.points.clear();
    p.sampleLength = 1e-6f;
    cases.push_back({"vertex budget, automatic curve", p, "a component may have"});
    p = boxSweep();
    p.pointsPerRing = 1;
    cases.push_back({"points per ring", p, "points per ring must be between"});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Result<Mesh> r = generateSweep(c.params);
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().message;
    }
}

}  // namespace
}  // namespace sf
