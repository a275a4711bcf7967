#include <sketchform/generate/lathe.hpp>

#include "generate/mesh_properties.hpp"
#include "generate/shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace sf {
namespace {

LatheParams cylinderParams(int points = 16) {
    LatheParams p;
    p.profile.points = {{0.0f, 1.0f}, {2.0f, 1.0f}};
    p.sampleLength = 0.5f;
    p.pointsPerRing = points;
    return p;
}

TEST(Lathe, CylinderHasRingsAtEverySampleWithRadiusOfProfile) {
    Result<Mesh> mesh = generateLathe(cylinderParams());
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {5, 16, false, false}));
    for (std::size_t i = 0; i < 5; ++i) {
        for (std::size_t j = 0; j < 16; ++j) {
            const glm::vec3 p = mesh->positions[i * 16 + j];
            EXPECT_NEAR(p.x, 0.5f * static_cast<float>(i), 1e-5f);
            EXPECT_NEAR(std::hypot(p.y, p.z), 1.0f, 1e-5f);
            // Normals of a cylinder are radial and point out.
            const glm::vec3 n = mesh->normals[i * 16 + j];
            EXPECT_NEAR(n.x, 0.0f, 1e-4f);
            EXPECT_GT(n.y * p.y + n.z * p.z, 0.99f);
        }
    }
    EXPECT_FLOAT_EQ(mesh->uvs[0].x, 0.0f);
    EXPECT_FLOAT_EQ(mesh->uvs[4 * 16].x, 1.0f);
    EXPECT_FLOAT_EQ(mesh->uvs[4].y, 4.0f / 16.0f);
}

TEST(Lathe, NegativeProfileHeightUsesItsMagnitudeAsRadius) {
    LatheParams p = cylinderParams();
    p.profile.points = {{0.0f, -1.5f}, {2.0f, -1.5f}};
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    for (const glm::vec3& v : mesh->positions) EXPECT_NEAR(std::hypot(v.y, v.z), 1.5f, 1e-5f);
}

TEST(Lathe, ProfileDrawnRightToLeftStillFacesOutward) {
    LatheParams p = cylinderParams();
    p.profile.points = {{2.0f, 1.0f}, {0.0f, 1.0f}};
    p.capStart = p.capEnd = true;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {5, 16, true, true}));
    EXPECT_NEAR(test::signedVolume(*mesh), 2.0 * 16 * 0.5 * std::sin(2 * glm::pi<double>() / 16), 1e-3);
}

TEST(Lathe, CappedCylinderIsClosedWithTheVolumeOfItsPolygonalPrism) {
    LatheParams p = cylinderParams(32);
    p.capStart = p.capEnd = true;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {5, 32, true, true}));
    const double polygonArea = 32 * 0.5 * std::sin(2 * glm::pi<double>() / 32);
    EXPECT_NEAR(test::signedVolume(*mesh), 2.0 * polygonArea, 1e-4);
    EXPECT_EQ(mesh->faceCount(), 4u * 32u + 2u);
}

TEST(Lathe, ProfileThatDoublesBackInXMakesACup) {
    // Outer wall up, over the rim, inner wall back down: x goes 0 -> 2 -> 0.2.
    LatheParams p;
    p.profile.points = {{0.0f, 1.0f}, {2.0f, 1.0f}, {2.0f, 0.8f}, {0.2f, 0.8f}};
    p.sampleLength = 0.1f;
    p.pointsPerRing = 24;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    // The inner wall's normals point towards the axis: away from the material between the walls.
    const std::size_t last = mesh->topology->rings - 1;
    const glm::vec3 innerPoint = mesh->positions[last * 24];
    const glm::vec3 innerNormal = mesh->normals[last * 24];
    EXPECT_LT(innerPoint.y * innerNormal.y + innerPoint.z * innerNormal.z, 0.0f);
}

TEST(Lathe, ClosedProfileMakesATorusWhoseLastRingMeetsTheFirst) {
    LatheParams p;
    p.profile = test::blob(4, {0, 3}, 1.0f, 48);
    p.sampleLength = 0.2f;
    p.pointsPerRing = 20;
    p.capStart = p.capEnd = true;  // meaningless for a torus: ignored
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    const std::size_t rings = sampleCountForSpacing(p.profile, p.sampleLength) + 1;
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {rings, 20, false, false}));
    for (std::size_t j = 0; j < 20; ++j) {
        EXPECT_EQ(mesh->positions[j], mesh->positions[(rings - 1) * 20 + j]);
    }
    // Normals face away from the tube's core circle (radius 3 around the axis).
    for (std::size_t v = 0; v < mesh->vertexCount(); v += 7) {
        const glm::vec3 p3 = mesh->positions[v];
        const float r = std::hypot(p3.y, p3.z);
        const glm::vec3 core = glm::vec3(0.0f, p3.y / r * 3.0f, p3.z / r * 3.0f);
        EXPECT_GT(glm::dot(mesh->normals[v], p3 - core), 0.0f) << "vertex " << v;
    }
}

TEST(Lathe, SampleLengthSetsRingSpacingAlongTheArc) {
    LatheParams p;
    p.profile.points = {{0.0f, 1.0f}, {3.0f, 1.0f}, {3.0f, 2.0f}};  // arc length 4
    p.sampleLength = 0.25f;
    p.pointsPerRing = 8;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->topology->rings, 17u);
    p.sampleLength = 1.0f;
    EXPECT_EQ(generateLathe(p)->topology->rings, 5u);
}

TEST(Lathe, YOffsetTranslatesRingsAndLeanTiltsThemSquareToTheCurve) {
    LatheParams p = cylinderParams(16);
    p.sampleLength = 0.25f;
    p.yOffset.points = {{0.0f, 0.0f}, {2.0f, 2.0f}};  // slope 1 everywhere
    p.lean = 1.0f;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    const std::size_t rings = mesh->topology->rings;
    for (std::size_t i = 0; i < rings; ++i) {
        glm::vec3 centre(0.0f);
        for (std::size_t j = 0; j < 16; ++j) centre += mesh->positions[i * 16 + j] / 16.0f;
        EXPECT_NEAR(centre.y, centre.x, 1e-4f) << "ring " << i << " follows y = x";
        // Every ring point lies in the plane through the centre perpendicular to (1, 1, 0).
        for (std::size_t j = 0; j < 16; ++j) {
            const glm::vec3 d = mesh->positions[i * 16 + j] - centre;
            EXPECT_NEAR(glm::dot(d, glm::normalize(glm::vec3(1, 1, 0))), 0.0f, 1e-4f);
        }
    }
    // Without lean the rings translate but stay upright (perpendicular to x).
    p.lean = 0.0f;
    Result<Mesh> upright = generateLathe(p);
    ASSERT_TRUE(upright);
    for (std::size_t j = 0; j < 16; ++j) EXPECT_NEAR(upright->positions[16 + j].x, 0.25f, 1e-5f);
}

TEST(Lathe, ZOffsetTiltsRingsAboutTheYAxis) {
    LatheParams p = cylinderParams(16);
    p.zOffset.points = {{0.0f, 0.0f}, {2.0f, -2.0f}};  // slope -1
    p.lean = 1.0f;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    const glm::vec3 axis = glm::normalize(glm::vec3(1, 0, -1));
    for (std::size_t i = 0; i < mesh->topology->rings; ++i) {
        glm::vec3 centre(0.0f);
        for (std::size_t j = 0; j < 16; ++j) centre += mesh->positions[i * 16 + j] / 16.0f;
        EXPECT_NEAR(centre.z, -centre.x, 1e-4f);
        for (std::size_t j = 0; j < 16; ++j) {
            EXPECT_NEAR(glm::dot(mesh->positions[i * 16 + j] - centre, axis), 0.0f, 1e-4f);
        }
    }
}

TEST(Lathe, CrossSectionReplacesTheCircleScaledByTheRadius) {
    LatheParams p = cylinderParams(40);
    p.profile.points = {{0.0f, 2.0f}, {1.0f, 2.0f}};
    // A square drawn clockwise, off-centre, at another size: it is normalised, so only the shape counts.
    p.crossSections.push_back({0.5f, Polyline{{{10, 10}, {10, 14}, {14, 14}, {14, 10}}, true}});
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    float maxRadius = 0.0f, minRadius = 10.0f;
    for (std::size_t j = 0; j < 40; ++j) {
        const glm::vec3 v = mesh->positions[j];
        const float r = std::hypot(v.y, v.z);
        maxRadius = std::max(maxRadius, r);
        minRadius = std::min(minRadius, r);
        // A square of half-diagonal 2 has its sides at max(|y|, |z|) = sqrt(2).
        EXPECT_NEAR(std::max(std::abs(v.y), std::abs(v.z)), std::sqrt(2.0f), 1e-3f);
    }
    EXPECT_NEAR(maxRadius, 2.0f, 1e-3f);
    EXPECT_NEAR(minRadius, std::sqrt(2.0f), 0.02f);
}

TEST(Lathe, MultipleCrossSectionsBlendBetweenNeighbouringKeys) {
    LatheParams p = cylinderParams(64);
    p.profile.points = {{0.0f, 1.0f}, {4.0f, 1.0f}};
    p.sampleLength = 0.5f;  // 9 rings at u = 0, 1/8, ..., 1
    Polyline circle = test::blob(0);
    for (auto& pt : circle.points) pt = glm::normalize(pt);
    const Polyline squashed{{{-1, -0.25f}, {1, -0.25f}, {1, 0.25f}, {-1, 0.25f}}, true};
    p.crossSections = {{0.75f, squashed}, {0.25f, circle}};  // out of order on purpose
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    auto ringExtentZ = [&](std::size_t ring) {
        float z = 0.0f;
        for (std::size_t j = 0; j < 64; ++j) z = std::max(z, std::abs(mesh->positions[ring * 64 + j].z));
        return z;
    };
    EXPECT_NEAR(ringExtentZ(0), 1.0f, 0.01f);                 // before the first key: the circle
    EXPECT_NEAR(ringExtentZ(2), 1.0f, 0.01f);                 // at the circle key
    const float squashedZ = 0.25f / std::hypot(1.0f, 0.25f);  // normalised to unit outer radius
    EXPECT_NEAR(ringExtentZ(6), squashedZ, 0.01f);
    EXPECT_NEAR(ringExtentZ(8), squashedZ, 0.01f);
    const float middle = ringExtentZ(4);  // halfway between the keys
    EXPECT_GT(middle, squashedZ + 0.1f);
    EXPECT_LT(middle, 0.95f);
}

TEST(Lathe, NonConvexCapIsTriangulatedInsideItsOutline) {
    LatheParams p = cylinderParams(60);
    p.crossSections.push_back({0.0f, test::star(5, 0.4f)});
    p.capStart = p.capEnd = true;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {5, 60, true, true}));
    // A fan over a star would overlap itself; the ear-clipped cap's triangles all face the same way.
    for (std::size_t t = 0; t < mesh->capTriangles.size(); t += 3) {
        const glm::vec3 a = mesh->positions[mesh->capTriangles[t]],
                        b = mesh->positions[mesh->capTriangles[t + 1]],
                        c = mesh->positions[mesh->capTriangles[t + 2]];
        const float facing = glm::cross(b - a, c - a).x;
        const bool startCap = a.x < 1.0f;
        EXPECT_TRUE(startCap ? facing < 1e-6f : facing > -1e-6f)
            << "cap triangle " << t / 3 << " faces inward";
    }
}

TEST(Lathe, ProfileTouchingTheAxisGetsTipNormalsAlongTheAxis) {
    LatheParams p;
    for (int i = 0; i <= 40; ++i) {
        const float a = glm::pi<float>() * static_cast<float>(i) / 40.0f;
        p.profile.points.emplace_back(-std::cos(a), std::sin(a));  // a half circle: a sphere
    }
    p.profile.points.front().y = 0.0f;
    p.profile.points.back().y = 0.0f;
    p.sampleLength = 0.05f;
    p.pointsPerRing = 32;
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    EXPECT_NEAR(mesh->normals.front().x, -1.0f, 1e-3f);
    EXPECT_NEAR(mesh->normals.back().x, 1.0f, 1e-3f);
    // Away from the tips the sphere's normals are its radial directions.
    const std::size_t middle = (mesh->topology->rings / 2) * 32 + 5;
    EXPECT_GT(glm::dot(mesh->normals[middle], glm::normalize(mesh->positions[middle])), 0.999f);
}

// A lathe without offsets is shaded by the coaxial fast path (rings.hpp); a flat y offset of 0 gives the
// same rings through the general central-difference path. The two must agree.
TEST(Lathe, PlainLatheNormalsMatchTheGeneralPath) {
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
        SCOPED_TRACE(testing::Message() << "seed " << seed);
        LatheParams plain;
        plain.profile = test::wavyProfile(seed, 120);
        if (seed % 3 == 0) {  // touching the axis at both ends: the collapsed-ring rule
            plain.profile.points.front().y = 0.0f;
            plain.profile.points.back().y = 0.0f;
        }
        if (seed % 2) std::reverse(plain.profile.points.begin(), plain.profile.points.end());
        plain.sampleLength = 0.05f;
        plain.pointsPerRing = static_cast<int>(3 + seed * 7);
        plain.capStart = plain.capEnd = seed % 4 == 1;
        LatheParams general = plain;
        general.yOffset.points = {{-10.0f, 0.0f}, {10.0f, 0.0f}};
        Result<Mesh> fast = generateLathe(plain);
        Result<Mesh> reference = generateLathe(general);
        ASSERT_TRUE(fast && reference);
        ASSERT_EQ(fast->vertexCount(), reference->vertexCount());
        EXPECT_EQ(std::memcmp(fast->positions.data(), reference->positions.data(), fast->vertexCount() * 12),
                  0);
        float worst = 0.0f;
        for (std::size_t v = 0; v < fast->vertexCount(); ++v) {
            worst = std::max(worst, glm::length(fast->normals[v] - reference->normals[v]));
        }
        EXPECT_LT(worst, 2e-5f);
        EXPECT_TRUE(test::checkMeshProperties(*fast));
    }
}

TEST(Lathe, IsDeterministicAndReusesTheOutputMesh) {
    LatheParams p;
    p.profile = test::wavyProfile(7);
    p.yOffset = test::wavyProfile(8);
    p.lean = 0.7f;
    p.crossSections = {{0.2f, test::blob(3)}, {0.9f, test::star(4)}};
    Result<Mesh> first = generateLathe(p);
    ASSERT_TRUE(first);
    Mesh reused = *first;
    const glm::vec3* storage = reused.positions.data();
    ASSERT_TRUE(generateLathe(p, reused));
    EXPECT_EQ(reused.positions.data(), storage) << "regeneration reallocated";
    EXPECT_EQ(std::memcmp(reused.positions.data(), first->positions.data(), first->positions.size() * 12), 0);
    EXPECT_EQ(std::memcmp(reused.normals.data(), first->normals.data(), first->normals.size() * 12), 0);
    EXPECT_EQ(reused.topology, first->topology) << "same shape shares one topology";
}

TEST(Lathe, PassesPropertyChecksOverManyRandomInputs) {
    for (std::uint32_t seed = 0; seed < 60; ++seed) {
        SCOPED_TRACE(testing::Message() << "seed " << seed);
        std::mt19937 rng(seed);
        LatheParams p;
        p.profile = test::wavyProfile(seed, 20 + seed * 3);
        p.sampleLength = std::uniform_real_distribution<float>(0.03f, 0.5f)(rng);
        p.pointsPerRing = std::uniform_int_distribution<int>(3, 96)(rng);
        if (seed % 2) p.yOffset = test::gentleOffset(seed + 100);
        if (seed % 3 == 0) p.zOffset = test::gentleOffset(seed + 200);
        p.lean = std::uniform_real_distribution<float>(-1.0f, 1.0f)(rng);
        p.capStart = seed % 4 != 1;
        p.capEnd = seed % 5 != 2;
        if (seed % 3 == 1) p.crossSections.push_back({0.3f, test::blob(seed)});
        if (seed % 6 == 1)
            p.crossSections.push_back({0.8f, test::blob(seed + 1, {3, 4}, 5.0f, 90, {1, 0.5f}, true)});
        Result<Mesh> mesh = generateLathe(p);
        ASSERT_TRUE(mesh) << mesh.error().message;
        const std::size_t rings = sampleCountForSpacing(p.profile, p.sampleLength);
        EXPECT_TRUE(test::checkMeshProperties(
            *mesh, {rings, static_cast<std::size_t>(p.pointsPerRing), p.capStart, p.capEnd}));
    }
}

// Bad input: every case returns an error that says what is wrong, and nothing aborts.
struct BadLathe {
    const char* name;
    LatheParams params;
    const char* message;  // a fragment the error must contain
};

LatheParams withProfile(std::vector<glm::vec2> points) {
    LatheParams p;
    p.profile.points = std::move(points);
    return p;
}

TEST(Lathe, RejectsBadInputWithAMessage) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<BadLathe> cases;
    cases.push_back({"empty profile", withProfile({}), "profile has 0 points"});
    cases.push_back({"single point", withProfile({{1, 1}}), "profile has 1 point"});
    cases.push_back({"zero length", withProfile({{1, 1}, {1, 1}, {1, 1}}), "zero length"});
    cases.push_back({"NaN", withProfile({{0, 1}, {nan, 1}}), "profile point 1 is not a finite number"});
    cases.push_back({"infinity", withProfile({{0, 1}, {1, inf}}), "not a finite number"});
    cases.push_back({"absurd coordinate", withProfile({{0, 1}, {1e9f, 1}}), "farther than"});
    LatheParams p = cylinderParams();
    p.sampleLength = 0.0f;
    cases.push_back({"zero sample length", p, "sample length must be a positive number"});
    p.sampleLength = -1.0f;
    cases.push_back({"negative sample length", p, "sample length must be a positive number"});
    p.sampleLength = nan;
    cases.push_back({"NaN sample length", p, "sample length must be a positive number"});
    p.sampleLength = 1e-7f;
    cases.push_back({"vertex budget", p, "more than the 4194304 a component may have"});
    p = cylinderParams(2);
    cases.push_back({"too few points per ring", p, "points per ring must be between 3 and 4096"});
    p = cylinderParams(5000);
    cases.push_back({"too many points per ring", p, "points per ring must be between 3 and 4096"});
    p = cylinderParams();
    p.lean = nan;
    cases.push_back({"NaN lean", p, "lean must be a finite number"});
    p = cylinderParams();
    p.yOffset.points = {{1, 0}};
    cases.push_back({"one-point offset", p, "y offset: function stroke has 1 point"});
    p = cylinderParams();
    p.zOffset.points = {{1, 0}, {1, 5}};
    cases.push_back({"vertical offset stroke", p, "z offset: function stroke has no extent in x"});
    p = cylinderParams();
    p.crossSections.push_back({0.5f, Polyline{{{0, 0}, {1, 0}, {1, 1}}, false}});
    cases.push_back({"open cross section", p, "cross section 0: cross section is not a closed curve"});
    p = cylinderParams();
    p.crossSections.push_back({0.5f, Polyline{{{0, 0}, {1, 0}, {2, 0}}, true}});
    cases.push_back({"flat cross section", p, "encloses no area"});
    p = cylinderParams();
    p.crossSections.push_back({1.5f, test::blob(1)});
    cases.push_back({"key beyond the end", p, "keyed at 1.5"});
    p = cylinderParams();
    p.crossSections.push_back({0.5f, Polyline{{{0, 0}, {1, 0}}, true}});
    cases.push_back({"two-point cross section", p, "cross section has 2 points"});

    p = cylinderParams();
    p.crossSections.assign(kMaxCrossSections + 1, {0.5f, test::blob(1)});
    cases.push_back(
        {"too many cross sections", p, "257 cross sections are keyed; a component may have at most 256"});

    for (const BadLathe& c : cases) {
        SCOPED_TRACE(c.name);
        Mesh untouched;
        untouched.positions.push_back(glm::vec3(7.0f));
        Result<void> r = generateLathe(c.params, untouched);
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().message;
        EXPECT_EQ(untouched.positions.size(), 1u) << "a failed generation must leave the mesh alone";
        EXPECT_FALSE(validateLathe(c.params));
    }
}

}  // namespace
}  // namespace sf
