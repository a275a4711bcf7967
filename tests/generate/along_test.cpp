// Twist, scale and colour along the arc length (generate/along.hpp): analytic cases, the
// constant-topology rule, welds and poles, the sweep, subdivision and the bad functions.
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>

#include "mesh_properties.hpp"
#include "shapes.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <limits>

namespace sf {
namespace {

LatheParams cylinder() {
    LatheParams p;
    p.profile.points = {{0.0f, 1.0f}, {4.0f, 1.0f}};
    p.sampleLength = 0.1f;
    p.pointsPerRing = 16;
    return p;
}

LatheParams wavy(std::uint32_t seed) {
    LatheParams p;
    p.profile = test::wavyProfile(seed);
    p.sampleLength = 0.05f;
    p.pointsPerRing = 24;
    return p;
}

TEST(Along, ALinearTwistTurnsEachRingByItsAngle) {
    for (const bool offset : {false, true}) {
        SCOPED_TRACE(offset ? "with a flat offset (the general pass)" : "coaxial");
        LatheParams p = cylinder();
        if (offset) p.yOffset.points = {{-1.0f, 0.0f}, {5.0f, 0.0f}};
        p.along.twist.points = {{0.0f, 0.0f}, {1.0f, 90.0f}};
        Result<Mesh> mesh = generateLathe(p);
        ASSERT_TRUE(mesh) << mesh.error().message;
        const std::size_t n = 16, rings = mesh->topology->rings;
        ASSERT_EQ(rings, 41u);
        for (std::size_t i = 0; i < rings; ++i) {
            const float u = mesh->uvs[i * n].x;
            // Point j of an untwisted ring is at angle 2 pi j / n from +y towards +z; the twist adds its
            // angle, from A (+y) towards B (+z).
            for (std::size_t j = 0; j < n; j += 5) {
                const glm::vec3 q = mesh->positions[i * n + j];
                const float expected = glm::radians(90.0f * u) + 2.0f * glm::pi<float>() *
                                                                     static_cast<float>(j) /
                                                                     static_cast<float>(n);
                const glm::vec3 want(q.x, std::cos(expected), std::sin(expected));
                EXPECT_NEAR(glm::distance(q, want), 0.0f, 1e-5f) << "ring " << i << " point " << j;
            }
        }
        EXPECT_TRUE(test::checkMeshProperties(*mesh));
    }
}

TEST(Along, AScaleOfOneHalfHalvesEveryRadiusAndKeepsTheCounts) {
    LatheParams p = wavy(7);
    Result<Mesh> plain = generateLathe(p);
    p.along.scale.points = {{0.0f, 0.5f}, {1.0f, 0.5f}};
    Result<Mesh> half = generateLathe(p);
    ASSERT_TRUE(plain && half);
    ASSERT_EQ(plain->vertexCount(), half->vertexCount()) << "the along functions never change counts";
    ASSERT_EQ(plain->faceCount(), half->faceCount());
    for (std::size_t v = 0; v < plain->vertexCount(); ++v) {
        const glm::vec3 a = plain->positions[v], b = half->positions[v];
        EXPECT_FLOAT_EQ(b.x, a.x);
        EXPECT_NEAR(std::hypot(b.y, b.z), 0.5f * std::hypot(a.y, a.z), 1e-5f) << "vertex " << v;
    }
}

TEST(Along, AScaleThatEndsAtZeroClosesTheEndAsAPole) {
    LatheParams p = cylinder();
    p.capEnd = true;
    p.along.scale.points = {{0.0f, 1.0f}, {1.0f, 0.0f}};  // a cone by length
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(mesh->topology->poleEnd);
    EXPECT_FALSE(mesh->topology->capEnd) << "a cap of no area is not a face";
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    // Half way along, half the radius.
    const std::size_t n = 16, mid = 20;
    EXPECT_NEAR(std::hypot(mesh->positions[mid * n].y, mesh->positions[mid * n].z), 0.5f, 1e-5f);
}

TEST(Along, ATwoStopGradientInterpolatesAlongTheLength) {
    LatheParams p = cylinder();
    const glm::vec3 red(1.0f, 0.0f, 0.0f), blue(0.0f, 0.2f, 1.0f);
    p.along.colours = {{0.25f, red}, {0.75f, blue}};
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    ASSERT_EQ(mesh->colours.size(), mesh->vertexCount());
    for (std::size_t v = 0; v < mesh->vertexCount(); ++v) {
        const float u = mesh->uvs[v].x;
        const float w = std::clamp((u - 0.25f) / 0.5f, 0.0f, 1.0f);  // flat outside the stops
        const glm::vec3 want = red + (blue - red) * w;
        EXPECT_NEAR(glm::distance(mesh->colours[v], want), 0.0f, 1e-6f) << "vertex " << v << " at u " << u;
    }
    // Without a gradient the stream is empty again (a reused mesh does not keep stale colours).
    Mesh reused = *mesh;
    p.along.colours.clear();
    ASSERT_TRUE(generateLathe(p, reused));
    EXPECT_TRUE(reused.colours.empty());
}

TEST(Along, AStepInAFunctionTakesTheLaterValueFromItsPositionOn) {
    Polyline f;
    f.points = {{0.0f, 1.0f}, {0.5f, 1.0f}, {0.5f, 3.0f}, {1.0f, 3.0f}};
    EXPECT_FLOAT_EQ(alongValue(f, 0.25f), 1.0f);
    EXPECT_FLOAT_EQ(alongValue(f, 0.5f), 3.0f);
    EXPECT_FLOAT_EQ(alongValue(f, 0.75f), 3.0f);
    Polyline ramp;
    ramp.points = {{0.2f, 10.0f}, {0.6f, 30.0f}};
    EXPECT_FLOAT_EQ(alongValue(ramp, 0.0f), 10.0f) << "flat before the first point";
    EXPECT_FLOAT_EQ(alongValue(ramp, 0.4f), 20.0f);
    EXPECT_FLOAT_EQ(alongValue(ramp, 1.0f), 30.0f) << "flat after the last";
}

TEST(Along, ATwistedTorusStaysWeldedAtItsSeam) {
    LatheParams p;
    p.profile.closed = true;
    for (int k = 0; k < 40; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 40.0f;
        p.profile.points.push_back({0.5f * std::cos(a), 2.0f + 0.5f * std::sin(a)});
    }
    p.sampleLength = 0.12f;
    p.pointsPerRing = 24;
    p.along.twist.points = {{0.0f, 0.0f}, {1.0f, 45.0f}};  // does not end where it starts
    p.along.colours = {{0.0f, glm::vec3(1.0f)}, {1.0f, glm::vec3(0.0f)}};
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    const MeshTopology& t = *mesh->topology;
    ASSERT_TRUE(t.wrap);
    const std::size_t n = 24, last = (t.rings - 1) * n;
    for (std::size_t j = 0; j < n; ++j) {
        EXPECT_EQ(mesh->positions[j], mesh->positions[last + j]);
        EXPECT_EQ(mesh->normals[j], mesh->normals[last + j]);
        EXPECT_EQ(mesh->colours[j], mesh->colours[last + j]);
    }
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    EXPECT_TRUE(test::closedSurface(t));
}

TEST(Along, TheSweepTwistsScalesAndColoursAlongItsCentralCurve) {
    SweepParams p;
    p.bounding = test::blob(3, glm::vec2(0.0f), 1.0f, 64, glm::vec2(3.0f, 1.0f));
    p.sampleLength = 0.1f;
    p.pointsPerRing = 12;
    Result<RingSet> plain = sweepRings(p);
    p.along.twist.points = {{0.0f, 0.0f}, {1.0f, 180.0f}};
    p.along.scale.points = {{0.0f, 1.0f}, {1.0f, 2.0f}};
    p.along.colours = {{0.0f, glm::vec3(0.0f, 1.0f, 0.0f)}, {1.0f, glm::vec3(1.0f, 0.0f, 1.0f)}};
    Result<RingSet> along = sweepRings(p);
    ASSERT_TRUE(plain && along);
    ASSERT_EQ(plain->rings.size(), along->rings.size());
    ASSERT_EQ(along->ringColours.size(), along->rings.size());
    for (std::size_t i = 1; i + 1 < plain->rings.size(); ++i) {
        const RingFrame& a = plain->rings[i];
        const RingFrame& b = along->rings[i];
        const float s = 1.0f + a.u, angle = glm::radians(180.0f * a.u);
        EXPECT_EQ(a.centre, b.centre);
        const glm::vec3 wantA = s * (std::cos(angle) * a.axisA + std::sin(angle) * a.axisB);
        EXPECT_NEAR(glm::distance(b.axisA, wantA), 0.0f, 1e-5f * s) << "ring " << i;
        EXPECT_NEAR(glm::length(b.axisB), s * glm::length(a.axisB), 1e-5f);
        EXPECT_NEAR(along->ringColours[i].g, 1.0f - a.u, 1e-6f);
    }
    Result<Mesh> mesh = generateSweep(p);
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->colours.size(), mesh->vertexCount());
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
}

TEST(Along, ThePreviewLevelKeepsTheFunctionsAtEachRingsLength) {
    LatheParams p = cylinder();
    p.along.twist.points = {{0.0f, 0.0f}, {1.0f, 120.0f}};
    p.along.colours = {{0.0f, glm::vec3(1.0f, 0.5f, 0.0f)}, {1.0f, glm::vec3(0.0f, 0.5f, 1.0f)}};
    Result<Mesh> coarse = generateLathe(coarsened(p, 2));
    ASSERT_TRUE(coarse);
    ASSERT_EQ(coarse->colours.size(), coarse->vertexCount());
    const std::size_t n = coarse->topology->pointsPerRing;
    for (std::size_t i = 0; i < coarse->topology->rings; ++i) {
        const float u = coarse->uvs[i * n].x;
        const glm::vec3 q = coarse->positions[i * n];
        EXPECT_NEAR(std::atan2(q.z, q.y), glm::radians(120.0f * u), 1e-5f);
        EXPECT_NEAR(coarse->colours[i * n].r, 1.0f - u, 1e-6f);
    }
}

TEST(Along, BadFunctionsAreErrorsThatSayWhatIsWrong) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    struct Case {
        const char* name;
        AlongParams along;
        const char* message;
    };
    auto function = [](std::vector<glm::vec2> points) { return Polyline{std::move(points), false}; };
    const Case cases[] = {
        {"one point", {function({{0.5f, 10.0f}}), {}, {}}, "twist: a function needs at least 2 points"},
        {"NaN", {function({{0.0f, 0.0f}, {1.0f, nan}}), {}, {}}, "twist: point 1 is not a finite number"},
        {"unsorted",
         {{}, function({{0.0f, 1.0f}, {0.6f, 1.0f}, {0.4f, 2.0f}}), {}},
         "scale: the points are unsorted"},
        {"t past 1", {{}, function({{0.0f, 1.0f}, {1.5f, 1.0f}}), {}}, "scale: point 1 is at t = 1.5"},
        {"negative scale", {{}, function({{0.0f, 1.0f}, {1.0f, -0.5f}}), {}}, "scale: point 1 is -0.5"},
        {"huge twist", {function({{0.0f, 0.0f}, {1.0f, 1e6f}}), {}, {}}, "twist: point 1 is 1e+06 degrees"},
        {"one stop", {{}, {}, {{0.5f, glm::vec3(1.0f)}}}, "colour gradient: it needs at least 2 stops"},
        {"unsorted stops",
         {{}, {}, {{0.8f, glm::vec3(1.0f)}, {0.2f, glm::vec3(0.0f)}}},
         "colour gradient: the stops are unsorted"},
        {"NaN stop",
         {{}, {}, {{nan, glm::vec3(1.0f)}, {1.0f, glm::vec3(0.0f)}}},
         "colour gradient: stop 0 is at"},
        {"colour past 1",
         {{}, {}, {{0.0f, glm::vec3(2.0f, 0.0f, 0.0f)}, {1.0f, glm::vec3(0.0f)}}},
         "colour gradient: stop 0's colour"},
        {"NaN colour",
         {{}, {}, {{0.0f, glm::vec3(nan)}, {1.0f, glm::vec3(0.0f)}}},
         "colour gradient: stop 0's colour"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        LatheParams lathe = cylinder();
        lathe.along = c.along;
        Result<void> ok = validateLathe(lathe);
        ASSERT_FALSE(ok);
        EXPECT_NE(ok.error().message.find(c.message), std::string::npos) << ok.error().message;
        Mesh kept = *generateLathe(cylinder());
        const Mesh before = kept;
        EXPECT_FALSE(generateLathe(lathe, kept));
        EXPECT_EQ(kept.positions, before.positions) << "a failed generation leaves the mesh as it was";
        SweepParams sweep;
        sweep.bounding = test::blob(1, glm::vec2(0.0f), 1.0f, 64, glm::vec2(3.0f, 1.0f));
        sweep.along = c.along;
        EXPECT_FALSE(validateSweep(sweep));
    }
}

}  // namespace
}  // namespace sf
