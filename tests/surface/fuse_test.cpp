// Fuse (issue 15, part 1): components remeshed into one closed 2-manifold with OpenVDB. Checked as
// properties over analytic shapes and over every example in assets/: closed, manifold, consistently
// wound outward, at least 90% quads, one piece wherever inputs overlap, and within about a voxel of the
// union of the inputs both ways.
#include "surface/fused_checks.hpp"

#include <sketchform/generate/lathe.hpp>
#include <sketchform/geometry/mesh_bvh.hpp>
#include <sketchform/io/fused.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/surface/fuse.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec4.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace sf {
namespace {

using test::countEdges;
using test::EdgeCounts;

// A lathe sphere of `radius` about the origin along x (poles at both ends): closed.
Mesh sphere(float radius = 1.0f, int points = 48) {
    LatheParams p;
    for (int i = 0; i <= 64; ++i) {
        const float a = 3.14159265f * static_cast<float>(i) / 64.0f;
        p.profile.points.emplace_back(-radius * std::cos(a), radius * std::sin(a));
    }
    p.sampleLength = radius * 3.14159265f / 48.0f;
    p.pointsPerRing = points;
    Result<Mesh> mesh = generateLathe(p);
    EXPECT_TRUE(mesh.ok()) << (mesh ? "" : mesh.error().message);
    return mesh ? std::move(*mesh) : Mesh{};
}

// An open tube (no caps) of radius 0.5 from x = 0 to x = 3.
Mesh tube() {
    LatheParams p;
    p.profile.points = {{0.0f, 0.5f}, {3.0f, 0.5f}};
    p.sampleLength = 0.05f;
    p.pointsPerRing = 48;
    Result<Mesh> mesh = generateLathe(p);
    EXPECT_TRUE(mesh.ok());
    return mesh ? std::move(*mesh) : Mesh{};
}

::testing::AssertionResult closedManifold(const FusedMesh& m) {
    const EdgeCounts c = countEdges(m);
    if (m.positions.empty() || m.faceCount() == 0) return ::testing::AssertionFailure() << "empty";
    if (c.boundary != 0 || c.nonManifold != 0 || c.misoriented != 0) {
        return ::testing::AssertionFailure()
               << c.boundary << " boundary edges, " << c.nonManifold << " edges of 3+ faces, "
               << c.misoriented << " edges wound the same way by both faces, of " << c.edges;
    }
    for (std::size_t k = 0; k < m.positions.size(); ++k) {
        if (std::abs(glm::length(m.normals[k]) - 1.0f) > 1e-3f)
            return ::testing::AssertionFailure() << "normal " << k << " is not unit";
    }
    if (m.colours.size() != m.positions.size()) return ::testing::AssertionFailure() << "colours missing";
    if (test::signedVolume(m) <= 0.0) return ::testing::AssertionFailure() << "wound inward";
    return ::testing::AssertionSuccess();
}

TEST(Fuse, TwoOverlappingSpheresAreOneClosedManifoldOfQuads) {
    const Mesh a = sphere(), b = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 0, 0}},
                                  {&b, glm::translate(glm::mat4(1.0f), glm::vec3(1.2f, 0, 0)), {0, 0, 1}}};
    Result<FusedMesh> fused = fuse(sources);
    ASSERT_TRUE(fused.ok()) << fused.error().message;
    EXPECT_TRUE(closedManifold(*fused));
    std::size_t pieces = 0;
    test::pieceOfVertex(*fused, pieces);
    EXPECT_EQ(pieces, 1u);
    EXPECT_EQ(fused->pieces, 1u);
    EXPECT_GE(test::quadShare(*fused), 0.9);
    // The default voxel: the longest side (x from -1 to 2.2) / 256.
    EXPECT_NEAR(fused->voxelSize, 3.2f / kFuseDefaultResolution, 1e-3f);
    // On the union: every vertex is at distance 1 from one centre and at least 1 from the other.
    const float dx = fused->voxelSize;
    for (const glm::vec3& p : fused->positions) {
        const float da = glm::length(p), db = glm::length(p - glm::vec3(1.2f, 0, 0));
        ASSERT_LT(std::abs(std::min(da, db) - 1.0f), dx) << p.x << " " << p.y << " " << p.z;
    }
    // Normals point away from the nearer centre; the colour is the nearer sphere's.
    for (std::size_t k = 0; k < fused->positions.size(); ++k) {
        const glm::vec3 p = fused->positions[k];
        const bool nearA = glm::length(p) < glm::length(p - glm::vec3(1.2f, 0, 0));
        const glm::vec3 centre = nearA ? glm::vec3(0) : glm::vec3(1.2f, 0, 0);
        EXPECT_GT(glm::dot(fused->normals[k], glm::normalize(p - centre)), 0.5f);
        if (std::abs(p.x - 0.6f) > 2.0f * dx) {
            EXPECT_EQ(fused->colours[k], nearA ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1)) << p.x;
        }
    }
    // Their volume: two unit spheres less the lens they share (h = 0.4 caps on each side).
    const double h = 1.0 - 0.6, lens = 2.0 * 3.14159265 * h * h * (3.0 - h) / 3.0;
    // (0.05: the lathe's 48-sided rings lie inside the true sphere.)
    EXPECT_NEAR(test::signedVolume(*fused), 2.0 * 4.18879 - lens, 0.05);
}

TEST(Fuse, ApartSourcesStayApartPieces) {
    const Mesh a = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 1, 1}},
                                  {&a, glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, 0, 0)), {1, 1, 1}}};
    Result<FusedMesh> fused = fuse(sources);
    ASSERT_TRUE(fused.ok());
    EXPECT_TRUE(closedManifold(*fused));
    EXPECT_EQ(fused->pieces, 2u);
}

TEST(Fuse, AnOpenComponentBecomesAClosedShellAndItsBuriedHollowIsDropped) {
    const Mesh open = tube();
    const Mesh ball = sphere(1.0f);
    {
        const FuseSource alone[] = {{&open, glm::mat4(1.0f), {1, 1, 1}}};
        Result<FusedMesh> fused = fuse(alone);
        ASSERT_TRUE(fused.ok()) << fused.error().message;
        EXPECT_TRUE(closedManifold(*fused));
        EXPECT_EQ(fused->shells, 1u);
        EXPECT_EQ(fused->pieces, 1u);
        // A tube's wall: the outside at 0.5 + a voxel, the inside at 0.5 - a voxel.
        const float dx = fused->voxelSize;
        for (const glm::vec3& p : fused->positions) {
            const float r = std::hypot(p.y, p.z);
            if (p.x < 4 * dx || p.x > 3.0f - 4 * dx) continue;  // the rounded rims
            ASSERT_LT(std::abs(std::abs(r - 0.5f) - kFuseShellHalfThickness * dx), 0.5f * dx) << r;
        }
    }
    // One end inside a ball: the tube's hollow is closed off by the ball, a cavity, and dropped.
    const FuseSource buried[] = {{&open, glm::mat4(1.0f), {1, 1, 1}}, {&ball, glm::mat4(1.0f), {1, 1, 1}}};
    Result<FusedMesh> fused = fuse(buried);
    ASSERT_TRUE(fused.ok());
    EXPECT_TRUE(closedManifold(*fused));
    EXPECT_EQ(fused->pieces, 1u);
    std::size_t pieces = 0;
    test::pieceOfVertex(*fused, pieces);
    EXPECT_EQ(pieces, 1u);
}

TEST(Fuse, MirroredAndSubdividedSourcesFuseLikeTheirOwnSurface) {
    const Mesh a = sphere(1.0f, 16);
    Mesh smooth;
    ASSERT_TRUE(subdivide(a, 2, smooth).ok());
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
    const FuseSource sources[] = {{&smooth, mirror, {1, 1, 1}}};
    Result<FusedMesh> fused = fuse(sources);
    ASSERT_TRUE(fused.ok()) << fused.error().message;
    EXPECT_TRUE(closedManifold(*fused));
    EXPECT_EQ(fused->shells, 0u);
}

TEST(Fuse, PerVertexColoursComeFromTheNearestSourceVertex) {
    Mesh a = sphere();
    a.colours.resize(a.positions.size());
    for (std::size_t k = 0; k < a.positions.size(); ++k)
        a.colours[k] = glm::vec3(a.positions[k].x > 0 ? 1 : 0, 0.5f, 0);
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {0, 0, 1}}};
    Result<FusedMesh> fused = fuse(sources);
    ASSERT_TRUE(fused.ok());
    for (std::size_t k = 0; k < fused->positions.size(); ++k) {
        const float x = fused->positions[k].x;
        if (std::abs(x) < 0.1f) continue;
        EXPECT_EQ(fused->colours[k], glm::vec3(x > 0 ? 1 : 0, 0.5f, 0)) << x;
    }
}

TEST(Fuse, SmoothingRoundsTheCreaseAndLeavesTheRestInPlace) {
    const Mesh a = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 1, 1}},
                                  {&a, glm::translate(glm::mat4(1.0f), glm::vec3(1.2f, 0, 0)), {1, 1, 1}}};
    // A coarse grid (80 voxels across) and few passes: the filter is OpenVDB's header code, which the
    // debug build's sanitisers make a hundred times slower.
    FuseParams params;
    params.voxelSize = 0.04f;
    Result<FusedMesh> sharp = fuse(sources, params);
    params.smoothIterations = 8;
    Result<FusedMesh> smooth = fuse(sources, params);
    ASSERT_TRUE(sharp.ok() && smooth.ok());
    EXPECT_TRUE(closedManifold(*smooth));
    const float dx = smooth->voxelSize;
    // The crease is the circle x = 0.6, r = 0.8: smoothing fills it in (moves it out from the axis).
    auto creaseRadius = [dx](const FusedMesh& m) {
        float r = 1e9f;
        for (const glm::vec3& p : m.positions) {
            if (std::abs(p.x - 0.6f) < 0.5f * dx) r = std::min(r, std::hypot(p.y, p.z));
        }
        return r;
    };
    std::printf("[ smooth   ] crease radius %.4f sharp, %.4f smoothed (voxel %.3f)\n", creaseRadius(*sharp),
                creaseRadius(*smooth), dx);
    EXPECT_GT(creaseRadius(*smooth), creaseRadius(*sharp) + 0.5f * dx);
    // Away from it (more than the crease radius from both surfaces' meeting), nothing moved.
    for (const glm::vec3& p : smooth->positions) {
        if (std::abs(p.x - 0.6f) < 0.3f) continue;
        const float d = std::min(glm::length(p), glm::length(p - glm::vec3(1.2f, 0, 0)));
        ASSERT_LT(std::abs(d - 1.0f), dx) << p.x;
    }
}

TEST(Fuse, AdaptivityMergesFlatCellsAndStaysClosed) {
    const Mesh a = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 0, 0}},
                                  {&a, glm::translate(glm::mat4(1.0f), glm::vec3(1.2f, 0, 0)), {0, 0, 1}}};
    FuseParams plain, adaptive;
    adaptive.adaptivity = 0.5f;
    Result<FusedMesh> p = fuse(sources, plain), q = fuse(sources, adaptive);
    ASSERT_TRUE(p.ok() && q.ok());
    EXPECT_TRUE(closedManifold(*q));
    EXPECT_LT(q->faceCount(), p->faceCount());
    // And a model with thin parts and shells.
    Result<Document> crab = loadProject(std::string(SKETCHFORM_SOURCE_DIR) + "/assets/crab.sketchform");
    ASSERT_TRUE(crab.ok());
    adaptive.adaptivity = 0.3f;
    Result<FuseReport> r = fuseDocument(*crab, adaptive);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(closedManifold(r->mesh));
    std::printf("[ adaptive ] spheres %zu faces from %zu; crab %zu faces, %zu triangles\n", q->faceCount(),
                p->faceCount(), r->mesh.faceCount(), r->mesh.triangleCount());
}

TEST(Fuse, ThreadCountDoesNotChangeTheResult) {
    const Mesh a = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 0, 0}},
                                  {&a, glm::translate(glm::mat4(1.0f), glm::vec3(0.7f, 0.4f, 0)), {0, 1, 0}}};
    FuseParams one, two;
    one.threads = 1;
    two.threads = 2;
    Result<FusedMesh> a1 = fuse(sources, one), a2 = fuse(sources, two);
    ASSERT_TRUE(a1.ok() && a2.ok());
    EXPECT_EQ(a1->positions, a2->positions);
    EXPECT_EQ(a1->quads, a2->quads);
    EXPECT_EQ(a1->colours, a2->colours);
}

TEST(Fuse, RejectsBadParametersAndEmptyInput) {
    const Mesh a = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 1, 1}}};
    FuseErrorKind kind = FuseErrorKind::None;
    for (const float voxel : {-1.0f, std::nanf(""), INFINITY}) {
        FuseParams p;
        p.voxelSize = voxel;
        Result<FusedMesh> r = fuse(sources, p, &kind);
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("--voxel"), std::string::npos) << r.error().message;
        EXPECT_EQ(kind, FuseErrorKind::Parameters);
    }
    for (const int smooth : {-1, kMaxFuseSmoothIterations + 1}) {
        FuseParams p;
        p.smoothIterations = smooth;
        Result<FusedMesh> r = fuse(sources, p, &kind);
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("--smooth"), std::string::npos) << r.error().message;
    }
    Result<FusedMesh> none = fuse({}, {}, &kind);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("nothing to fuse"), std::string::npos);
    EXPECT_EQ(kind, FuseErrorKind::NothingToFuse);
    const FuseSource null[] = {{nullptr, glm::mat4(1.0f), {1, 1, 1}}};
    EXPECT_FALSE(fuse(null).ok());
    Mesh broken = a;
    broken.positions[broken.positions.size() / 2].x = std::nanf("");  // not a welded-away pole corner
    const FuseSource nan[] = {{&broken, glm::mat4(1.0f), {1, 1, 1}}};
    Result<FusedMesh> r = fuse(nan, {}, &kind);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("finite"), std::string::npos) << r.error().message;
}

TEST(Fuse, RefusesAVoxelOverTheMemoryBudgetBeforeAllocating) {
    const Mesh a = sphere();
    const FuseSource sources[] = {{&a, glm::mat4(1.0f), {1, 1, 1}}};
    FuseParams p;
    p.voxelSize = 1e-4f;  // 4 pi / 1e-8 * 6 voxels: ~7.5e9 voxels
    EXPECT_GT(fuseMemoryEstimate(sources, p.voxelSize), static_cast<double>(kFuseMemoryBudget));
    FuseErrorKind kind = FuseErrorKind::None;
    Result<FusedMesh> r = fuse(sources, p, &kind);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(kind, FuseErrorKind::Parameters);
    EXPECT_NE(r.error().message.find("GB budget"), std::string::npos) << r.error().message;
    // So coarse that nothing is left.
    p.voxelSize = 50.0f;
    r = fuse(sources, p, &kind);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(kind, FuseErrorKind::Parameters);
    EXPECT_NE(r.error().message.find("too coarse"), std::string::npos) << r.error().message;
}

// The examples: the visible components at their own subdivision level, as fuseDocument takes them.
struct WorldSource {
    std::vector<glm::vec3> points;  // world positions of the mesh's corners
    std::vector<std::uint32_t> triangles;
    // Per point: how thick the surface is there, the world radius of its ring (the farthest point of the
    // ring from the ring's centroid); infinity for a mesh not in rings (subdivided).
    std::vector<float> thickness;
    bool closed = false;
};

WorldSource worldSource(const Mesh& mesh, const glm::mat4& world) {
    WorldSource s;
    for (const glm::vec3& p : mesh.positions) s.points.emplace_back(world * glm::vec4(p, 1.0f));
    s.triangles = mesh.topology->triangles;
    s.triangles.insert(s.triangles.end(), mesh.capTriangles.begin(), mesh.capTriangles.end());
    s.closed = mesh.topology->closed;
    s.thickness.assign(s.points.size(), std::numeric_limits<float>::infinity());
    const std::size_t n = mesh.topology->pointsPerRing;
    if (n > 0 && mesh.topology->rings * n == s.points.size()) {
        for (std::size_t ring = 0; ring < mesh.topology->rings; ++ring) {
            glm::vec3 centre(0.0f);
            for (std::size_t j = 0; j < n; ++j) centre += s.points[ring * n + j];
            centre /= static_cast<float>(n);
            float radius = 0.0f;
            for (std::size_t j = 0; j < n; ++j)
                radius = std::max(radius, glm::distance(centre, s.points[ring * n + j]));
            for (std::size_t j = 0; j < n; ++j) s.thickness[ring * n + j] = radius;
        }
    }
    return s;
}

// Whether p is inside a closed source: the parity of a ray's crossings (an odd direction, so that it
// does not run along the rings' grid lines).
bool inside(const MeshBvh& bvh, glm::vec3 p) {
    const glm::vec3 dir = glm::normalize(glm::vec3(0.5771f, 0.6172f, 0.5349f));
    int crossings = 0;
    float t = 0.0f;
    while (auto hit = bvh.raycast(Ray{p, dir}, t)) {
        ++crossings;
        t = hit->t + 1e-5f;
        if (crossings > 1000) break;
    }
    return crossings % 2 == 1;
}

// Under the sanitisers (the debug preset) OpenVDB's header code and these checks run tens of times
// slower (all examples: over 20 minutes), so that build checks three that cover the cases (many
// components and open shells, an open end with a cap, a single shell); the release build checks all.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(Fuse, EveryExampleIsOneClosedManifoldOfQuadsWithinAVoxelOfItsComponents) {
    const std::filesystem::path assets = std::filesystem::path(SKETCHFORM_SOURCE_DIR) / "assets";
    const std::set<std::string> sanitizedExamples = {"crab", "gourd", "vase"};
    std::size_t examples = 0;
    for (const auto& entry : std::filesystem::directory_iterator(assets)) {
        if (entry.path().extension() != ".sketchform") continue;
        if (kSanitized && !sanitizedExamples.contains(entry.path().stem().string())) continue;
        SCOPED_TRACE(entry.path().filename().string());
        ++examples;
        Result<Document> doc = loadProject(entry.path());
        ASSERT_TRUE(doc.ok()) << doc.error().message;
        Result<FuseReport> report = fuseDocument(*doc);
        ASSERT_TRUE(report.ok()) << report.error().message;
        EXPECT_TRUE(report->errors.empty());
        const FusedMesh& m = report->mesh;
        EXPECT_TRUE(closedManifold(m));
        EXPECT_GE(test::quadShare(m), 0.9);
        std::size_t pieces = 0;
        const std::vector<std::uint32_t> pieceOf = test::pieceOfVertex(m, pieces);
        EXPECT_EQ(pieces, m.pieces);
        const float dx = m.voxelSize;

        // The inputs, in world space.
        std::vector<WorldSource> sources;
        std::vector<MeshBvh> solids;  // per source; empty for open ones
        for (const Component& c : doc->components()) {
            if (!c.visible) continue;
            Mesh mesh, smooth;
            ASSERT_TRUE(generateComponent(c, mesh).ok());
            if (c.subdivision > 0) {
                ASSERT_TRUE(subdivide(mesh, c.subdivision, smooth).ok());
                mesh = smooth;
            }
            sources.push_back(worldSource(mesh, doc->worldMatrix(c.id)));
            solids.emplace_back();
            if (sources.back().closed)
                solids.back() = MeshBvh(sources.back().points, sources.back().triangles);
        }
        std::vector<glm::vec3> allPoints;
        std::vector<std::uint32_t> allTriangles;
        for (const WorldSource& s : sources) {
            const auto base = static_cast<std::uint32_t>(allPoints.size());
            allPoints.insert(allPoints.end(), s.points.begin(), s.points.end());
            for (const std::uint32_t i : s.triangles) allTriangles.push_back(base + i);
        }
        // Output to input: every vertex within a voxel (a shell's surface is one more voxel out) plus a
        // tolerance of 0.75 voxel (the meshing chamfers a cap's sharp rim and a crease by up to that).
        const float shell = m.shells > 0 ? kFuseShellHalfThickness * dx : 0.0f;
        const float reach = dx + shell + 0.75f * dx;
        const test::TriangleGrid input(allPoints, allTriangles, 2.0f * dx);
        float worstOut = 0.0f;
        for (const glm::vec3& p : m.positions) worstOut = std::max(worstOut, input.distance(p, 4.0f * dx));
        EXPECT_LE(worstOut, reach) << "output vertex far from every input surface, in voxels: "
                                   << worstOut / dx;

        // Input to output: every input vertex is near the output's surface or inside its solid (in
        // another component, or in a hollow that only a buried open end reaches, which fuse drops as a
        // cavity), so no part of the model is lost; the nearest output triangle of those near it names
        // the piece the source went to. Inputs inside a closed other source overlap it.
        const test::TriangleGrid output(m.positions, test::fusedTriangles(m), 2.0f * dx);
        const std::vector<std::uint32_t> outputTriangles = test::fusedTriangles(m);
        std::optional<MeshBvh> solidOutput;  // built when first needed: most examples never need it
        float worstIn = 0.0f;
        std::size_t checked = 0, lost = 0, lostThin = 0;
        std::vector<std::map<std::uint32_t, std::size_t>> votes(sources.size());
        std::set<std::pair<std::size_t, std::size_t>> overlapping;
        for (std::size_t i = 0; i < sources.size(); ++i) {
            for (std::size_t k = 0; k < sources[i].points.size(); k += 3) {
                const glm::vec3 p = sources[i].points[k];
                for (std::size_t j = 0; j < sources.size(); ++j) {
                    if (j != i && sources[j].closed && inside(solids[j], p))
                        overlapping.emplace(std::min(i, j), std::max(i, j));
                }
                std::uint32_t triangle = 0;
                const float d = output.distance(p, 4.0f * dx, &triangle);
                ++checked;
                if (d <= reach) {
                    ++votes[i][pieceOf[output.corner(triangle)]];
                    worstIn = std::max(worstIn, d);
                } else if (!inside(
                               solidOutput ? *solidOutput : solidOutput.emplace(m.positions, outputTriangles),
                               p)) {
                    // A ring thinner than two voxels (a tapered tip) is below what the grid holds.
                    ++(sources[i].thickness[k] < 2.0f * dx ? lostThin : lost);
                    worstIn = std::max(worstIn, std::isfinite(d) ? d : 4.0f * dx);
                }
            }
        }
        // Tips thinner than two voxels (a fin's point, a stem's end) cannot be held by the grid. Where the
        // rings themselves are that thin (a horn or a drill tapered to a point) any may be lost; elsewhere
        // at most 0.1% (the thin edge of a fin whose rings are wide), none more than 6 voxels from the
        // output.
        EXPECT_LE(lost, std::max<std::size_t>(4, checked / 1000))
            << "input vertices outside the fused solid and far from it, of " << checked << " (and "
            << lostThin << " on rings thinner than two voxels)";
        EXPECT_LE(worstIn, 6.0f * dx) << "in voxels: " << worstIn / dx;
        EXPECT_GT(checked, 0u);
        // Overlapping inputs end up in one piece.
        auto pieceOfSource = [&](std::size_t i) {
            std::uint32_t best = 0;
            std::size_t most = 0;
            for (const auto& [piece, n] : votes[i]) {
                if (n > most) most = n, best = piece;
            }
            return best;
        };
        for (const auto& [i, j] : overlapping) {
            if (votes[i].empty() || votes[j].empty()) continue;  // one wholly inside the other
            EXPECT_EQ(pieceOfSource(i), pieceOfSource(j)) << "sources " << i << " and " << j << " overlap";
        }
        std::printf(
            "[ fuse     ] %s: %zu vertices, %.1f%% quads, %zu pieces, %zu shells; worst %.2f voxels out, "
            "%.2f in (%zu of %zu lost, and %zu on rings thinner than two voxels)\n",
            entry.path().filename().string().c_str(), m.positions.size(), 100.0 * test::quadShare(m), pieces,
            m.shells, worstOut / dx, worstIn / dx, lost, checked, lostThin);
    }
    EXPECT_GE(examples, kSanitized ? sanitizedExamples.size() : 10u);
}

TEST(Fuse, EmptyOrFullyHiddenScenesAreErrorsThatSaySo) {
    Document empty;
    FuseErrorKind kind = FuseErrorKind::None;
    Result<FuseReport> r = fuseDocument(empty, {}, nullptr, &kind);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("no components"), std::string::npos) << r.error().message;
    EXPECT_EQ(kind, FuseErrorKind::NothingToFuse);

    Result<Document> crab = loadProject(std::string(SKETCHFORM_SOURCE_DIR) + "/assets/crab.sketchform");
    ASSERT_TRUE(crab.ok());
    for (const Component& c : crab->components()) {
        Component hidden = c;
        hidden.visible = false;
        ASSERT_TRUE(crab->update(c.id, hidden).ok());
    }
    r = fuseDocument(*crab, {}, nullptr, &kind);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("all 21 components are hidden"), std::string::npos) << r.error().message;
    EXPECT_EQ(kind, FuseErrorKind::NothingToFuse);

    // A selection fuses only it, hidden or not; an empty one is an error.
    const std::vector<ComponentId> some = {crab->components()[0].id, crab->components()[1].id};
    r = fuseDocument(*crab, {}, &some);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->components, 2u);
    const std::vector<ComponentId> none;
    EXPECT_FALSE(fuseDocument(*crab, {}, &none).ok());
}

}  // namespace
}  // namespace sf
