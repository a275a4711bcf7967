#include <sketchform/geometry/mesh_bvh.hpp>

#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>

#include "generate/shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace sf {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The unit square in z = 0, two triangles counter-clockwise seen from +z (outward normal +z).
const std::vector<glm::vec3> kSquare{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<std::uint32_t> kSquareTriangles{0, 1, 2, 0, 2, 3};

// All triangle indices of a mesh in MeshBvh's numbering: quads' triangles, then caps.
std::vector<std::uint32_t> allTriangles(const Mesh& mesh) {
    std::vector<std::uint32_t> out;
    if (mesh.topology) out = mesh.topology->triangles;
    out.insert(out.end(), mesh.capTriangles.begin(), mesh.capTriangles.end());
    return out;
}

// The independent reference: every triangle of the mesh, in mesh order, with the public test.
std::optional<MeshHit> bruteForce(const Mesh& mesh, const std::vector<std::uint32_t>& tris, const Ray& ray) {
    std::optional<MeshHit> best;
    for (std::size_t i = 0; i + 2 < tris.size(); i += 3) {
        const auto number = static_cast<std::uint32_t>(i / 3);
        const auto hit = intersectTriangle(ray, mesh.positions[tris[i]], mesh.positions[tris[i + 1]],
                                           mesh.positions[tris[i + 2]], number);
        if (hit && (!best || hit->t < best->t)) best = hit;  // strict: equal t keeps the lower number
    }
    return best;
}

Mesh mustLathe(const LatheParams& p) {
    Result<Mesh> mesh = generateLathe(p);
    EXPECT_TRUE(mesh.ok()) << mesh.error().message;
    return mesh.ok() ? std::move(mesh).value() : Mesh{};
}

Mesh mustSweep(const SweepParams& p) {
    Result<Mesh> mesh = generateSweep(p);
    EXPECT_TRUE(mesh.ok()) << mesh.error().message;
    return mesh.ok() ? std::move(mesh).value() : Mesh{};
}

LatheParams cylinder(int points = 32, float radius = 1.0f) {
    LatheParams p;
    p.profile.points = {{0.0f, radius}, {2.0f, radius}};
    p.sampleLength = 0.25f;
    p.pointsPerRing = points;
    return p;
}

// A corpus of generated shapes: lathes with and without caps, offsets and cross sections, and sweeps.
std::vector<std::pair<std::string, Mesh>> corpus() {
    std::vector<std::pair<std::string, Mesh>> out;
    for (std::uint32_t seed = 0; seed < 3; ++seed) {
        LatheParams p;
        p.profile = test::wavyProfile(seed, 120);
        p.sampleLength = arcLength(p.profile) / 99.0f;
        p.pointsPerRing = 48;
        p.capStart = p.capEnd = seed != 1;
        if (seed == 2) {
            p.yOffset = test::gentleOffset(seed);
            p.lean = 1.0f;
            p.crossSections = {{0.3f, test::star(5)}};
        }
        out.emplace_back("lathe " + std::to_string(seed), mustLathe(p));
    }
    {
        SweepParams p;
        p.bounding = test::fishOutline(3);
        p.sampleLength = 0.05f;
        p.pointsPerRing = 40;
        p.capStart = p.capEnd = true;
        out.emplace_back("fish sweep", mustSweep(p));
    }
    {
        SweepParams p;
        p.bounding = test::blob(7, {1, 2}, 2.0f, 80, {2.0f, 0.7f});
        p.sampleLength = 0.08f;
        p.pointsPerRing = 33;
        p.crossSections = {{0.2f, test::blob(7)}, {0.7f, test::star(3)}};
        out.emplace_back("blob sweep", mustSweep(p));
    }
    return out;
}

void expectSameHit(const std::optional<MeshHit>& got, const std::optional<MeshHit>& want, const char* what) {
    ASSERT_EQ(got.has_value(), want.has_value()) << what;
    if (!got) return;
    EXPECT_EQ(got->triangle, want->triangle) << what;
    EXPECT_NEAR(got->t, want->t, 1e-5f * std::max(1.0f, want->t)) << what;
    EXPECT_NEAR(glm::length(got->position - want->position), 0.0f, 1e-4f) << what;
    EXPECT_EQ(got->frontFace, want->frontFace) << what;
}

TEST(MeshBvh, HitsASquareFromEitherSideWithItsOutwardNormal) {
    const MeshBvh bvh(kSquare, kSquareTriangles);
    EXPECT_EQ(bvh.triangleCount(), 2u);
    auto hit = bvh.raycast({{0.75f, 0.25f, 2.0f}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 2.0f);
    EXPECT_EQ(hit->triangle, 0u);
    EXPECT_NEAR(glm::length(hit->position - glm::vec3(0.75f, 0.25f, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(hit->normal - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
    EXPECT_TRUE(hit->frontFace);
    // position = (1 - u - v) a + u b + v c for triangle (0, 1, 2).
    const glm::vec2 uv = hit->barycentric;
    const glm::vec3 rebuilt = (1 - uv.x - uv.y) * kSquare[0] + uv.x * kSquare[1] + uv.y * kSquare[2];
    EXPECT_NEAR(glm::length(rebuilt - hit->position), 0.0f, 1e-6f);

    hit = bvh.raycast({{0.25f, 0.75f, -3.0f}, {0, 0, 0.5f}});  // from below, direction not unit
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 6.0f) << "t is in units of the direction's length";
    EXPECT_EQ(hit->triangle, 1u);
    EXPECT_NEAR(glm::length(hit->normal - glm::vec3(0, 0, 1)), 0.0f, 1e-6f) << "outward, not towards the ray";
    EXPECT_FALSE(hit->frontFace);
}

TEST(MeshBvh, RespectsTheRangeOfT) {
    const MeshBvh bvh(kSquare, kSquareTriangles);
    const Ray down{{0.5f, 0.2f, 2.0f}, {0, 0, -1}};
    EXPECT_FALSE(bvh.raycast(down, 0.0f, 1.5f)) << "beyond tMax";
    EXPECT_FALSE(bvh.raycast(down, 2.5f)) << "before tMin";
    EXPECT_TRUE(bvh.raycast(down, 2.0f, 2.0f)) << "the range is closed";
    EXPECT_FALSE(bvh.raycast({{0.5f, 0.2f, -1.0f}, {0, 0, -1}})) << "pointing away";
}

TEST(MeshBvh, EmptyMeshesHitNothing) {
    EXPECT_FALSE(MeshBvh().raycast({{0, 0, 1}, {0, 0, -1}}));
    EXPECT_FALSE(MeshBvh(Mesh{}).raycast({{0, 0, 1}, {0, 0, -1}}));
    EXPECT_TRUE(MeshBvh(Mesh{}).bounds().empty);
    Mesh noTopology;
    noTopology.positions = kSquare;
    EXPECT_EQ(MeshBvh(noTopology).triangleCount(), 0u);
    EXPECT_EQ(MeshBvh(kSquare, {}).nodeCount(), 0u);
    const std::vector<std::uint32_t> partial{0, 1};
    EXPECT_EQ(MeshBvh(kSquare, partial).triangleCount(), 0u) << "a partial triangle is ignored";
}

TEST(MeshBvh, BadTrianglesAreLeftOutAndNeverHit) {
    std::vector<glm::vec3> positions = kSquare;
    positions.push_back({kNaN, 0, 0});               // 4
    positions.push_back({0.5f, 0.5f, 0.0f});         // 5
    positions.push_back({kInf, 1, 0});               // 6
    const std::vector<std::uint32_t> tris{0, 1, 1,   // two equal indices
                                          5, 5, 2,   // again
                                          0, 2, 4,   // a NaN vertex
                                          6, 1, 2,   // an infinite vertex
                                          0, 1, 99,  // out of range
                                          0, 5, 2};  // collinear: kept, but never hit
    const MeshBvh bvh(positions, tris);
    EXPECT_EQ(bvh.skippedTriangleCount(), 5u);
    EXPECT_EQ(bvh.triangleCount(), 1u);
    EXPECT_FALSE(bvh.raycast({{0.5f, 0.5f, 1}, {0, 0, -1}})) << "a zero-area triangle";
    EXPECT_FALSE(bvh.raycast({{0.25f, 0.25f, 1}, {0, 0, -1}}));
    // Coincident positions under different indices are caught too.
    const std::vector<glm::vec3> same{{0, 0, 0}, {0, 0, 0}, {1, 1, 0}};
    const std::vector<std::uint32_t> one{0, 1, 2};
    EXPECT_EQ(MeshBvh(same, one).triangleCount(), 0u);
}

TEST(MeshBvh, RaysInOrParallelToAFaceDoNotHitIt) {
    const MeshBvh bvh(kSquare, kSquareTriangles);
    EXPECT_FALSE(bvh.raycast({{-1, 0.5f, 0}, {1, 0, 0}})) << "sliding along the face, in its plane";
    EXPECT_FALSE(bvh.raycast({{-1, -1, 0}, {1, 1, 0}})) << "along the shared diagonal";
    EXPECT_FALSE(bvh.raycast({{-1, 0.5f, 0.001f}, {1, 0, 0}})) << "parallel, just above";
    EXPECT_FALSE(intersectTriangle({{-1, 0.5f, 0}, {1, 0, 0}}, kSquare[0], kSquare[1], kSquare[2]));
}

TEST(MeshBvh, BadRaysHitNothing) {
    const MeshBvh bvh(mustLathe(cylinder()));
    ASSERT_GT(bvh.triangleCount(), 0u);
    const glm::vec3 o{1, 0, 5};
    EXPECT_TRUE(bvh.raycast({o, {0, 0, -1}})) << "the control ray hits";
    EXPECT_FALSE(bvh.raycast({o, {kNaN, 0, -1}}));
    EXPECT_FALSE(bvh.raycast({o, {kNaN, kNaN, kNaN}}));
    EXPECT_FALSE(bvh.raycast({o, {0, 0, 0}}));
    EXPECT_FALSE(bvh.raycast({o, {0, kInf, -1}}));
    EXPECT_FALSE(bvh.raycast({{kNaN, 0, 5}, {0, 0, -1}}));
    EXPECT_FALSE(bvh.raycast({{-kInf, 0, 5}, {0, 0, -1}}));
    EXPECT_FALSE(bvh.raycast({o, {0, 0, -1}}, kNaN));
    EXPECT_FALSE(bvh.raycast({o, {0, 0, -1}}, 0.0f, kNaN));
    EXPECT_FALSE(bvh.raycast({o, {0, 0, -1}}, 3.0f, 1.0f)) << "an empty range";
    EXPECT_FALSE(bvh.raycastBruteForce({o, {kNaN, 0, -1}}));
    EXPECT_FALSE(intersectTriangle({o, {0, 0, 0}}, kSquare[0], kSquare[1], kSquare[2]));
    // Tiny but valid directions still work (no 1/0 in the box test).
    EXPECT_TRUE(bvh.raycast({o, {0, 1e-35f, -1e-30f}}));
}

TEST(MeshBvh, ARayFromInsideATubeHitsItsInnerSide) {
    const Mesh mesh = mustLathe(cylinder(64));
    const MeshBvh bvh(mesh);
    const Ray out{{1.0f, 0.0f, 0.0f}, glm::normalize(glm::vec3(0.1f, 0.3f, 0.8f))};
    const auto hit = bvh.raycast(out);
    ASSERT_TRUE(hit);
    EXPECT_FALSE(hit->frontFace);
    EXPECT_GT(glm::dot(hit->normal, out.direction), 0.0f) << "the outward normal points away from the axis";
    const float radius = std::hypot(hit->position.y, hit->position.z);
    EXPECT_NEAR(radius, 1.0f, 2e-3f) << "on the 64-gon, within its sagitta";
    // The interpolated normal is radial, closer than the facet's.
    const glm::vec3 radial = glm::normalize(glm::vec3(0, hit->position.y, hit->position.z));
    const glm::vec3 smooth = smoothNormal(mesh, *hit);
    EXPECT_NEAR(glm::length(smooth), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(smooth, radial), 0.99999f);
    EXPECT_GE(glm::dot(smooth, radial), glm::dot(hit->normal, radial));
}

TEST(MeshBvh, SmoothNormalFallsBackToTheFaceNormalForAForeignHit) {
    const Mesh mesh = mustLathe(cylinder());
    MeshHit foreign;
    foreign.triangle = 1u << 30;
    foreign.normal = {0, 1, 0};
    EXPECT_EQ(smoothNormal(mesh, foreign), glm::vec3(0, 1, 0));
    EXPECT_EQ(smoothNormal(Mesh{}, foreign), glm::vec3(0, 1, 0));
}

TEST(MeshBvh, CapsAreHitWithTheirOutwardNormal) {
    LatheParams p = cylinder(32);
    p.capStart = p.capEnd = true;
    const Mesh mesh = mustLathe(p);
    const MeshBvh bvh(mesh);
    const std::size_t quadTriangles = mesh.topology->triangles.size() / 3;
    // Straight down the axis from beyond the end at x = 2.
    const auto end = bvh.raycast({{5.0f, 0.1f, 0.2f}, {-1, 0, 0}});
    ASSERT_TRUE(end);
    EXPECT_GE(end->triangle, quadTriangles) << "a cap triangle";
    EXPECT_NEAR(end->t, 3.0f, 1e-5f);
    EXPECT_NEAR(end->normal.x, 1.0f, 1e-5f);
    EXPECT_TRUE(end->frontFace);
    const auto start = bvh.raycast({{-5.0f, 0.1f, 0.2f}, {1, 0, 0}});
    ASSERT_TRUE(start);
    EXPECT_NEAR(start->normal.x, -1.0f, 1e-5f);
}

// Watertightness: rays that cross the surface exactly at a vertex (where 6 triangles meet) or at the
// midpoint of an edge (2 triangles) must never slip through. Each comes from outside along the vertex
// normal, tilted a little, so it crosses the surface rather than grazing a silhouette (a ray that only
// touches a convex corner may rightly miss once rounded an ulp off it).
TEST(MeshBvh, RaysThroughVerticesAndEdgesNeverSlipThrough) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> tilt(-0.3f, 0.3f);
    for (const auto& [name, mesh] : corpus()) {
        SCOPED_TRACE(name);
        const MeshBvh bvh(mesh);
        std::size_t misses = 0, rays = 0;
        auto shoot = [&](glm::vec3 target, glm::vec3 normal) {
            const glm::vec3 out = glm::normalize(normal + glm::vec3(tilt(rng), tilt(rng), tilt(rng)));
            const glm::vec3 from = target + 2.0f * out;
            const auto hit = bvh.raycast({from, target - from});  // t = 1 at the target
            misses += !hit || hit->t > 1.0f + 1e-4f;
            ++rays;
        };
        // The first and last rings are left out: on an uncapped end they are the surface's boundary.
        const std::size_t ring = mesh.topology->pointsPerRing;
        for (std::size_t i = ring; i + 2 * ring < mesh.positions.size(); i += 3) {
            shoot(mesh.positions[i], mesh.normals[i]);
            const std::size_t next = i + ring;  // the edge along the surface to the next ring
            shoot(0.5f * (mesh.positions[i] + mesh.positions[next]),
                  glm::normalize(mesh.normals[i] + mesh.normals[next]));
        }
        EXPECT_GT(rays, 1000u);
        EXPECT_EQ(misses, 0u);
    }
}

TEST(MeshBvh, AgreesWithBruteForceOnThousandsOfRandomRays) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), zeroOne(0.0f, 1.0f);
    for (const auto& [name, mesh] : corpus()) {
        SCOPED_TRACE(name);
        const MeshBvh bvh(mesh);
        const std::vector<std::uint32_t> tris = allTriangles(mesh);
        ASSERT_EQ(bvh.triangleCount() + bvh.skippedTriangleCount(), tris.size() / 3);
        EXPECT_LT(bvh.skippedTriangleCount(), tris.size() / 30) << "only slivers at tips are skipped";
        EXPECT_LE(bvh.depth(), MeshBvh::kMaxDepth);
        EXPECT_LT(bvh.nodeCount(), 2 * bvh.triangleCount());
        const Bounds b = bvh.bounds();
        const glm::vec3 centre = 0.5f * (b.lo + b.hi), half = 0.5f * (b.hi - b.lo);
        std::size_t hits = 0, inside = 0, rays = 0;
        auto check = [&](const Ray& ray) {
            const auto got = bvh.raycast(ray);
            expectSameHit(got, bruteForce(mesh, tris, ray), "against the mesh's triangles");
            expectSameHit(got, bvh.raycastBruteForce(ray), "against the stored triangles");
            hits += got.has_value();
            inside += got && !got->frontFace;
            ++rays;
        };
        for (int i = 0; i < 500; ++i) {
            // Anywhere in and around the box, any direction: hits, misses, rays from inside.
            const glm::vec3 o = centre + 1.5f * half * glm::vec3(unit(rng), unit(rng), unit(rng));
            check({o, glm::vec3(unit(rng), unit(rng), unit(rng))});
            // Aimed at a random point of a random triangle from outside.
            const std::size_t t = std::uniform_int_distribution<std::size_t>(0, tris.size() / 3 - 1)(rng);
            float u = zeroOne(rng), v = zeroOne(rng);
            if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
            const glm::vec3 target = (1 - u - v) * mesh.positions[tris[3 * t]] +
                                     u * mesh.positions[tris[3 * t + 1]] +
                                     v * mesh.positions[tris[3 * t + 2]];
            const glm::vec3 from =
                centre + 3.0f * glm::length(half) * glm::vec3(unit(rng), unit(rng), unit(rng));
            check({from, target - from});
            // Axis-parallel rays, which stress the box test's 1/0.
            glm::vec3 axis(0.0f);
            axis[i % 3] = i % 2 ? 1.0f : -1.0f;
            check({o, axis});
        }
        // The test must see every kind of case, or it proves little.
        EXPECT_EQ(rays, 1500u);
        EXPECT_GT(hits, rays / 3);
        EXPECT_LT(hits, rays);
        EXPECT_GT(inside, 20u);
    }
}

TEST(MeshBvh, ManyTrianglesWithOneCentroidStillBuildAndHit) {
    // 100 copies of the same triangle: no plane separates them, and ties go to the lowest number.
    std::vector<std::uint32_t> tris;
    for (int i = 0; i < 100; ++i) tris.insert(tris.end(), {0, 1, 2});
    const MeshBvh bvh(kSquare, tris);
    EXPECT_EQ(bvh.triangleCount(), 100u);
    const auto hit = bvh.raycast({{0.75f, 0.25f, 1}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->triangle, 0u);
    EXPECT_LE(bvh.depth(), MeshBvh::kMaxDepth);
}

TEST(MeshBvh, ALargeMeshStaysShallowAndCompact) {
    LatheParams p;
    p.profile = test::wavyProfile(9, 200);
    p.sampleLength = arcLength(p.profile) / 199.0f;
    p.pointsPerRing = 64;
    const Mesh mesh = mustLathe(p);
    const MeshBvh bvh(mesh);
    EXPECT_EQ(bvh.triangleCount(), 199u * 64u * 2u);
    EXPECT_LT(bvh.depth(), 30u);
    EXPECT_LT(bvh.memoryBytes(), 80u * bvh.triangleCount()) << "40 bytes a triangle, 32 a node";
}

}  // namespace
}  // namespace sf
