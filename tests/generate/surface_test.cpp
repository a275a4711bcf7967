// Clean surfaces (issue 14): poles welded, tori closed, and the shared surface checks themselves
// catching what they are for.
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/generate/topology.hpp>

#include "generate/mesh_properties.hpp"
#include "generate/shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace sf {
namespace {

// Half an ellipse revolved: a closed egg whose profile starts and ends on the axis. The ends are sin(pi)
// away from it, as a profile computed with trigonometry (or a stroke snapped there) is.
LatheParams egg(int points = 33) {
    LatheParams p;
    for (int k = 0; k < points; ++k) {
        const float a = 3.14159265f * static_cast<float>(k) / static_cast<float>(points - 1);
        p.profile.points.push_back({-1.5f * std::cos(a), std::sin(a)});
    }
    p.sampleLength = 0.1f;
    p.pointsPerRing = 24;
    return p;
}

TEST(Poles, AProfileEndingOnTheAxisIsWeldedIntoOneVertexAtEachEnd) {
    LatheParams p = egg();
    ASSERT_NE(p.profile.points.back().y, 0.0f) << "the test wants rounding noise at the end, not zero";
    p.capStart = p.capEnd = true;  // asked for, but a cap of no area is not a face
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh) << mesh.error().message;
    const MeshTopology& t = *mesh->topology;
    ASSERT_TRUE(t.poleStart && t.poleEnd);
    EXPECT_TRUE(t.capStartLoop.empty() && t.capEndLoop.empty());
    const std::size_t n = 24, rings = t.rings;
    EXPECT_EQ(t.fanCount(), 2 * n);
    EXPECT_EQ(t.quadCount(), (rings - 3) * n);
    EXPECT_EQ(t.weldedVertexCount(), (rings - 2) * n + 2);
    EXPECT_TRUE(test::closedSurface(t));
    EXPECT_TRUE(test::checkMeshProperties(*mesh, {rings, n, true, true}));
    for (std::size_t j = 0; j < n; ++j) {
        // On the axis exactly, with the axis as normal (outwards: -x at the start, +x at the end), and
        // each pole corner's UV in the middle of its fan triangle's span of v.
        EXPECT_EQ(mesh->positions[j], glm::vec3(-1.5f, 0.0f, 0.0f));
        EXPECT_EQ(mesh->positions[(rings - 1) * n + j], glm::vec3(1.5f, 0.0f, 0.0f));
        EXPECT_EQ(mesh->normals[j], glm::vec3(-1.0f, 0.0f, 0.0f));
        EXPECT_EQ(mesh->normals[(rings - 1) * n + j], glm::vec3(1.0f, 0.0f, 0.0f));
        EXPECT_FLOAT_EQ(mesh->uvs[j].y, (static_cast<float>(j) + 0.5f) / static_cast<float>(n));
        EXPECT_EQ(t.weld(static_cast<std::uint32_t>(j)), 0u);
        EXPECT_EQ(t.weld(static_cast<std::uint32_t>((rings - 1) * n + j)), (rings - 1) * n);
    }
    // Fan triangle j is (pole corner j, ring 1 point j, ring 1 point j + 1), wound like the quads.
    EXPECT_EQ(t.fans[0], 0u);
    EXPECT_TRUE((t.fans[1] == n && t.fans[2] == n + 1) || (t.fans[1] == n + 1 && t.fans[2] == n));
    EXPECT_GT(test::signedVolume(*mesh), 0.0);
    // The egg's volume, 4/3 pi a b^2, within what 24 points and 0.1 spacing leave.
    EXPECT_NEAR(test::signedVolume(*mesh), 4.0 / 3.0 * 3.14159265 * 1.5, 0.1);
}

TEST(Poles, OnlyTheEndOnTheAxisIsAPoleAndTheOtherKeepsItsCapOrItsHole) {
    LatheParams p = egg();
    p.profile.points.resize(p.profile.points.size() * 3 / 4);  // stops at radius ~0.7
    for (const bool capped : {false, true}) {
        p.capStart = p.capEnd = capped;
        Result<Mesh> mesh = generateLathe(p);
        ASSERT_TRUE(mesh) << mesh.error().message;
        const MeshTopology& t = *mesh->topology;
        EXPECT_TRUE(t.poleStart);
        EXPECT_FALSE(t.poleEnd);
        EXPECT_EQ(t.capEndLoop.empty(), !capped);
        EXPECT_EQ(test::closedSurface(t), capped);
        // Open: exactly one boundary loop, at the end off the axis (checkSurface counts them).
        EXPECT_TRUE(test::checkMeshProperties(*mesh, {t.rings, 24, capped, capped})) << capped;
    }
}

TEST(Poles, AnEndNearTheAxisButVisiblyOffItIsNotWelded) {
    LatheParams p = egg();
    p.profile.points.back().y = 0.01f;  // 1 % of the egg's radius: a small hole the artist drew
    Result<RingSet> set = latheRings(p);
    ASSERT_TRUE(set);
    EXPECT_TRUE(set->poleStart);
    EXPECT_FALSE(set->poleEnd);
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
}

TEST(Poles, AProfileLyingOnTheAxisHasNoPole) {
    // Every ring is a point: there is no surface for a pole to close, and the generator must not
    // invent one (markPoles leaves such a set alone).
    RingSet set;
    set.rings.resize(4);
    for (std::size_t i = 0; i < 4; ++i) set.rings[i].centre = glm::vec3(static_cast<float>(i), 0, 0);
    set.capStart = set.capEnd = true;
    markPoles(set);
    EXPECT_FALSE(set.poleStart || set.poleEnd);
    EXPECT_TRUE(set.capStart && set.capEnd);
}

TEST(Poles, TwoRingsMakeAtMostOnePole) {
    RingSet set;
    set.rings.resize(2);
    set.rings[1].axisA = glm::vec3(0, 1, 0);
    set.rings[1].axisB = glm::vec3(0, 0, 1);
    set.rings[0].axisA = glm::vec3(0, 1e-9f, 0);
    markPoles(set);
    EXPECT_TRUE(set.poleStart);
    EXPECT_FALSE(set.poleEnd);
    EXPECT_EQ(set.rings[0].axisA, glm::vec3(0.0f)) << "a pole's axes are exactly zero";
    // A pole next to a pole is refused by the faces too: one fan band needs a ring with extent.
    auto t = buildTopology({2, 5, false, false, false, true, true, false});
    EXPECT_TRUE(t->poleStart);
    EXPECT_FALSE(t->poleEnd);
}

TEST(Poles, SweepTipsAreWelded) {
    SweepParams p;
    p.bounding = test::fishOutline(2, 300);
    p.sampleLength = 0.05f;
    p.pointsPerRing = 20;
    p.capStart = p.capEnd = true;
    Result<RingSet> set = sweepRings(p);
    ASSERT_TRUE(set) << set.error().message;
    Result<Mesh> mesh = generateSweep(p);
    ASSERT_TRUE(mesh);
    const MeshTopology& t = *mesh->topology;
    EXPECT_TRUE(t.poleStart || t.poleEnd) << "the automatic central curve runs from tip to tip";
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    EXPECT_TRUE(test::closedSurface(t));
}

TEST(Torus, TheLastRingIsWeldedToTheFirstAndTheSeamIsSmooth) {
    LatheParams p;
    p.profile.closed = true;
    const int points = 40;
    for (int k = 0; k < points; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / static_cast<float>(points);
        p.profile.points.push_back({0.5f * std::cos(a), 2.0f + 0.5f * std::sin(a)});
    }
    p.sampleLength = 0.12f;
    p.pointsPerRing = 32;
    for (const bool offsets : {false, true}) {
        SCOPED_TRACE(offsets ? "with an offset (the general pass)" : "coaxial");
        if (offsets) {
            p.yOffset.points = {{-1.0f, 0.0f}, {1.0f, 0.0f}};  // flat: the same torus, the general pass
        }
        Result<Mesh> mesh = generateLathe(p);
        ASSERT_TRUE(mesh) << mesh.error().message;
        const MeshTopology& t = *mesh->topology;
        ASSERT_TRUE(t.wrap);
        const std::size_t n = 32, rings = t.rings, last = (rings - 1) * n;
        EXPECT_EQ(t.weldedVertexCount(), (rings - 1) * n);
        EXPECT_TRUE(test::checkMeshProperties(*mesh));
        EXPECT_TRUE(test::closedSurface(t));
        // The seam: equal positions and normals, and the normal as accurate as anywhere else (the
        // torus's true normal points away from the tube's core circle of radius 2).
        double seamError = 0.0, elsewhere = 0.0;
        for (std::size_t v = 0; v < mesh->vertexCount(); ++v) {
            const glm::vec3 p3 = mesh->positions[v];
            const float r = std::hypot(p3.y, p3.z);
            const glm::vec3 core(0.0f, 2.0f * p3.y / r, 2.0f * p3.z / r);
            const glm::vec3 truth = glm::normalize(p3 - core);
            const double angle = std::acos(std::clamp(glm::dot(truth, mesh->normals[v]), -1.0f, 1.0f));
            const std::size_t ring = v / n;
            (ring == 0 || ring == rings - 1 ? seamError : elsewhere) =
                std::max(ring == 0 || ring == rings - 1 ? seamError : elsewhere, angle);
        }
        for (std::size_t j = 0; j < n; ++j) {
            EXPECT_EQ(mesh->positions[j], mesh->positions[last + j]);
            EXPECT_EQ(mesh->normals[j], mesh->normals[last + j]);
            EXPECT_EQ(t.weld(static_cast<std::uint32_t>(last + j)), j);
            EXPECT_EQ(mesh->uvs[last + j].x, 1.0f) << "the seam keeps u = 1 on the repeated ring";
        }
        EXPECT_LE(seamError, 1.5 * elsewhere + 1e-4)
            << "seam " << seamError << " rad, elsewhere " << elsewhere;
    }
}

TEST(Torus, CrossSectionsBlendRoundTheSeamSoTheTubeCloses) {
    LatheParams p;
    p.profile.closed = true;
    for (int k = 0; k < 40; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 40.0f;
        p.profile.points.push_back({0.5f * std::cos(a), 2.0f + 0.5f * std::sin(a)});
    }
    p.sampleLength = 0.12f;
    p.pointsPerRing = 24;
    // Different shapes keyed at 0.2 and 0.7: from 0.7 on round through the seam (u = 1 = 0) to 0.2 the
    // rings blend star -> blob, half way at u = 0.95.
    p.crossSections = {{0.2f, test::blob(3)}, {0.7f, test::star(5)}};
    Result<RingSet> set = latheRings(p);
    ASSERT_TRUE(set) << set.error().message;
    const RingFrame& first = set->rings.front();
    const RingFrame& last = set->rings.back();
    EXPECT_EQ(first.sectionA, last.sectionA);
    EXPECT_EQ(first.sectionB, last.sectionB);
    EXPECT_EQ(first.sectionBlend, last.sectionBlend);
    EXPECT_EQ(first.sectionA, 1u) << "the seam lies between the last key (the star, section 1) and the first";
    EXPECT_EQ(first.sectionB, 0u);
    EXPECT_NEAR(first.sectionBlend, 0.3f / 0.5f, 1e-5f);
    Result<Mesh> mesh = generateLathe(p);
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(test::checkMeshProperties(*mesh));
    EXPECT_TRUE(test::closedSurface(*mesh->topology));
}

TEST(Torus, AClosedProfileStartingOnTheAxisGivesItsWeldedRingsOneNormal) {
    // Not a clean surface (the ring on the axis is not welded: a closed profile has no ends), but the
    // first and repeated last ring, which weld() joins, must still agree in everything but u.
    LatheParams p;
    p.profile.closed = true;
    for (int k = 0; k < 32; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 32.0f - 1.5707963f;
        p.profile.points.push_back({0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a)});
    }
    p.profile.points.front() = {0.0f, 0.0f};
    p.sampleLength = 0.1f;
    p.pointsPerRing = 16;
    for (const bool offsets : {false, true}) {
        if (offsets) p.yOffset.points = {{-1.0f, 0.0f}, {1.0f, 0.0f}};
        Result<Mesh> mesh = generateLathe(p);
        ASSERT_TRUE(mesh) << mesh.error().message;
        const std::size_t last = (mesh->topology->rings - 1) * 16;
        for (std::size_t j = 0; j < 16; ++j) {
            EXPECT_EQ(mesh->positions[j], mesh->positions[last + j]) << offsets;
            EXPECT_EQ(mesh->normals[j], mesh->normals[last + j]) << offsets;
        }
    }
}

// The checks themselves: each kind of unclean surface is caught.
TEST(SurfaceChecks, CatchAnUnweldedPoleAHoleAndAFlippedFace) {
    Result<Mesh> good = generateLathe(egg());
    ASSERT_TRUE(good);
    ASSERT_TRUE(test::checkSurface(*good));

    // The same vertices with the faces of a mesh that does not weld its poles: quads with two corners
    // at one point (zero area), coincident vertices.
    Mesh unwelded = *good;
    const MeshTopology& t = *good->topology;
    unwelded.topology = buildTopology({t.rings, t.pointsPerRing, false, false, false, false, false, false});
    unwelded.capTriangles.clear();
    EXPECT_FALSE(test::checkSurface(unwelded));
    EXPECT_FALSE(test::checkMeshProperties(unwelded));

    // A hole: one quad left out.
    Mesh holed = *good;
    auto faces = std::make_shared<MeshTopology>(t);
    faces->quads.erase(faces->quads.begin() + 40, faces->quads.begin() + 44);
    holed.topology = faces;
    const ::testing::AssertionResult hole = test::checkSurface(holed);
    EXPECT_FALSE(hole);
    EXPECT_NE(std::string(hole.message()).find("boundary loop"), std::string::npos) << hole.message();

    // A face wound the wrong way.
    Mesh flipped = *good;
    auto turned = std::make_shared<MeshTopology>(t);
    std::swap(turned->quads[41], turned->quads[43]);
    flipped.topology = turned;
    EXPECT_FALSE(test::checkSurface(flipped));

    // Two vertices of the surface at one position.
    Mesh doubled = *good;
    doubled.positions[5 * t.pointsPerRing] = doubled.positions[6 * t.pointsPerRing];
    EXPECT_FALSE(test::checkSurface(doubled));
}

}  // namespace
}  // namespace sf
