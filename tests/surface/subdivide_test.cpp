// Catmull-Clark subdivision (issue 14): counts, closed surfaces, the limit surface, UV seams, the plan
// cache, and the bad cases. The match with Blender's own subdivision is io's test (blender_subdivision).
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/generate/topology.hpp>
#include <sketchform/surface/subdivide.hpp>

#include "generate/mesh_properties.hpp"
#include "generate/shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace sf {
namespace {

// A sphere of radius 1 about the origin: both profile ends on the axis, so two poles.
LatheParams sphere(int pointsPerRing = 16) {
    LatheParams p;
    for (int k = 0; k <= 32; ++k) {
        const float a = 3.14159265f * static_cast<float>(k) / 32.0f;
        p.profile.points.push_back({-std::cos(a), std::sin(a)});
    }
    p.sampleLength = 0.2f;
    p.pointsPerRing = pointsPerRing;
    return p;
}

// A capped cylinder of radius 1 from x = 0 to 4, and the same open.
LatheParams cylinder(bool capped) {
    LatheParams p;
    p.profile.points = {{0.0f, 1.0f}, {4.0f, 1.0f}};
    p.sampleLength = 0.5f;
    p.pointsPerRing = 12;
    p.capStart = p.capEnd = capped;
    return p;
}

LatheParams torus() {
    LatheParams p;
    for (int k = 0; k < 24; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 24.0f;
        p.profile.points.push_back({0.5f * std::cos(a), 2.0f + 0.5f * std::sin(a)});
    }
    p.profile.closed = true;
    p.sampleLength = 0.15f;
    p.pointsPerRing = 32;
    return p;
}

// A closed leaf outline, 4 x 1.4, swept with its automatic central curve.
SweepParams leafSweep() {
    SweepParams s;
    for (int k = 0; k < 40; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 40.0f;
        s.bounding.points.push_back({2.0f * std::cos(a), 0.7f * std::sin(a)});
    }
    s.bounding.closed = true;
    s.sampleLength = 0.2f;
    s.pointsPerRing = 16;
    return s;
}

Mesh lathe(const LatheParams& p) {
    Result<Mesh> mesh = generateLathe(p);
    EXPECT_TRUE(mesh) << mesh.error().message;
    return mesh ? std::move(*mesh) : Mesh{};
}

std::size_t sumOfFaceSizes(const MeshTopology& t) {
    return 4 * t.quadCount() + 3 * t.fanCount() + t.capStartLoop.size() + t.capEndLoop.size();
}

TEST(Subdivide, GivesAllQuadsClosedWhereTheBaseIsClosedWithThePredictedCounts) {
    const Mesh bases[] = {lathe(sphere()), lathe(cylinder(true)), lathe(cylinder(false)), lathe(torus()),
                          lathe([] {
                              LatheParams p = sphere();
                              p.profile.points.resize(20);  // one pole, one open end
                              return p;
                          }())};
    for (const Mesh& base : bases) {
        ASSERT_TRUE(base.topology);
        for (int level = 1; level <= 3; ++level) {
            SCOPED_TRACE(testing::Message() << "level " << level << ", base of " << base.faceCount()
                                            << " faces, closed " << base.topology->closed);
            Mesh out;
            Result<void> ok = subdivide(base, level, out);
            ASSERT_TRUE(ok) << ok.error().message;
            const MeshTopology& t = *out.topology;
            EXPECT_TRUE(t.fans.empty() && t.capStartLoop.empty() && t.capEndLoop.empty());
            EXPECT_TRUE(out.capTriangles.empty());
            // Level 1 turns every face of s sides into s quads; each level after into 4.
            std::size_t quads = sumOfFaceSizes(*base.topology);
            for (int l = 1; l < level; ++l) quads *= 4;
            EXPECT_EQ(t.quadCount(), quads);
            EXPECT_EQ(t.triangles.size(), quads * 6);
            EXPECT_EQ(t.weldedVertexCount(), subdividedVertexCount(*base.topology, level));
            EXPECT_EQ(t.closed, base.topology->closed);
            EXPECT_TRUE(test::checkSurface(out));
            for (std::size_t c = 0; c < out.positions.size(); ++c) {
                ASSERT_NEAR(glm::length(out.normals[c]), 1.0f, 1e-4f) << "corner " << c;
                ASSERT_TRUE(out.uvs[c].x >= -1e-6f && out.uvs[c].x <= 1.0f + 1e-6f) << "corner " << c;
                ASSERT_TRUE(out.uvs[c].y >= -1e-6f && out.uvs[c].y <= 1.0f + 1e-6f) << "corner " << c;
            }
            if (t.closed) {
                EXPECT_GT(test::signedVolume(out), 0.0) << "faces wound inwards";
            }
        }
    }
}

// The fast path (the regular grid as a B-spline, recorded stencils elsewhere) against OpenSubdiv's own
// PrimvarRefiner at every vertex: the same surface to float rounding, for every kind of end and both
// windings, at every level.
TEST(Subdivide, TheFastPathMatchesOpenSubdivsOwnRefinerEverywhere) {
    LatheParams wavy;
    wavy.profile = test::wavyProfile(7, 60);
    wavy.sampleLength = 0.1f;
    wavy.pointsPerRing = 24;
    LatheParams flipped = wavy;
    std::reverse(flipped.profile.points.begin(), flipped.profile.points.end());
    flipped.capStart = true;
    LatheParams halfPole = sphere();
    halfPole.profile.points.resize(20);
    const SweepParams leaf = leafSweep();
    // The smallest grids the fast path takes: 4 points a ring, 4 rings; a torus of exactly 4 bands.
    LatheParams smallest = cylinder(false);
    smallest.pointsPerRing = 4;
    smallest.sampleLength = 4.0f / 3.0f;
    LatheParams smallTorus = torus();
    smallTorus.pointsPerRing = 4;
    smallTorus.sampleLength = 6.2831853f * 0.5f / 4.0f;
    std::vector<Mesh> bases = {lathe(sphere()), lathe(cylinder(true)), lathe(cylinder(false)),
                               lathe(torus()),  lathe(halfPole),       lathe(wavy),
                               lathe(flipped),  lathe(smallest),       lathe(smallTorus)};
    ASSERT_EQ(bases[7].topology->rings, 4u);
    ASSERT_EQ(bases[8].topology->rings, 5u) << "4 bands and the repeated ring";
    Result<Mesh> sweep = generateSweep(leaf);
    ASSERT_TRUE(sweep) << sweep.error().message;
    bases.push_back(std::move(*sweep));
    for (std::size_t m = 0; m < bases.size(); ++m) {
        const Mesh& base = bases[m];
        const Bounds b = computeBounds(base);
        const float extent = glm::length(b.hi - b.lo);
        for (int level = 1; level <= 3; ++level) {
            SCOPED_TRACE(testing::Message() << "mesh " << m << ", level " << level);
            Result<std::shared_ptr<const SubdivisionPlan>> plan = subdivisionPlan(base.topology, level);
            ASSERT_TRUE(plan) << plan.error().message;
            Mesh fast, reference;
            ASSERT_TRUE(subdivide(**plan, base, fast));
            ASSERT_TRUE(subdivideReference(**plan, base, reference));
            ASSERT_EQ(fast.positions.size(), reference.positions.size());
            EXPECT_EQ(fast.uvs, reference.uvs);
            float worstPosition = 0.0f, worstNormal = 1.0f;
            for (std::size_t c = 0; c < fast.positions.size(); ++c) {
                worstPosition =
                    std::max(worstPosition, glm::distance(fast.positions[c], reference.positions[c]));
                worstNormal = std::min(worstNormal, glm::dot(fast.normals[c], reference.normals[c]));
            }
            // Both paths are exercised: the grid makes most corners of every mesh long enough to have
            // regular bands, the stencils the rest (a torus has no ends: all grid).
            const std::size_t grid = subdivisionGridCorners(**plan);
            if (base.topology->wrap) {
                EXPECT_EQ(grid, fast.positions.size());
            } else {
                EXPECT_LT(grid, fast.positions.size());
            }
            if (base.topology->rings >= 12 || base.topology->wrap) {
                EXPECT_GT(grid, fast.positions.size() / 2);
            }
            EXPECT_LT(worstPosition, 1e-5f * extent);
            EXPECT_GT(worstNormal, std::cos(1e-3f)) << "within a milliradian";
        }
    }
}

TEST(Subdivide, PointsLieOnTheLimitSurfaceWithItsNormals) {
    // An open cylinder's rings are regular 12-gons, its profile straight: across the middle the surface
    // is a cubic B-spline tube, whose limit at an original vertex has radius (2 + cos(2 pi / 12)) / 3,
    // the limit mask (1, 4, 1) / 6. Points left at the refined control positions (no limit) would be at
    // another radius (0.9665 at level 2), so this pins the limit evaluation.
    const Mesh tube = lathe(cylinder(false));
    Mesh out;
    ASSERT_TRUE(subdivide(tube, 2, out));
    const float limitRadius = (2.0f + std::cos(3.14159265f / 6.0f)) / 3.0f;
    std::size_t checked = 0;
    for (std::size_t c = 0; c < out.positions.size(); ++c) {
        const glm::vec3 p = out.positions[c];
        const float r = std::hypot(p.y, p.z);
        // Every point lies inside the 12-gon and near its vertices' limit circle, with radial normals.
        ASSERT_GT(r, limitRadius - 1e-3f) << "corner " << c;
        ASSERT_LT(r, 1.0f + 1e-4f) << "corner " << c;
        ASSERT_GT(glm::dot(out.normals[c], glm::normalize(glm::vec3(0.0f, p.y, p.z))), 0.99f)
            << "corner " << c;
        const float turns = std::atan2(p.z, p.y) / (3.14159265f / 6.0f);
        if (std::abs(p.x - 2.0f) < 1.0f && std::abs(turns - std::round(turns)) < 1e-4f) {
            ++checked;
            ASSERT_NEAR(r, limitRadius, 2e-5f) << "corner " << c << " at x " << p.x;
            ASSERT_GT(glm::dot(out.normals[c], glm::normalize(glm::vec3(0.0f, p.y, p.z))), 0.99999f);
        }
    }
    EXPECT_GT(checked, 12u * 4u) << "the test found the points at the original vertices' angles";

    // A fine sphere's limit stays close to the sphere, with radial normals; its poles stay on the axis,
    // one vertex each.
    const Mesh ball = lathe(sphere(32));
    ASSERT_TRUE(subdivide(ball, 2, out));
    for (std::size_t c = 0; c < out.positions.size(); ++c) {
        const glm::vec3 p = out.positions[c];
        ASSERT_NEAR(glm::length(p), 1.0f, 0.02f) << "corner " << c;
        ASSERT_GT(glm::dot(out.normals[c], glm::normalize(p)), 0.998f) << "corner " << c;
    }
    std::set<std::uint32_t> poleVertices;
    for (std::size_t c = 0; c < out.positions.size(); ++c) {
        const glm::vec3 p = out.positions[c];
        if (std::abs(p.y) < 1e-6f && std::abs(p.z) < 1e-6f) {
            poleVertices.insert(out.topology->weld(static_cast<std::uint32_t>(c)));
        }
    }
    EXPECT_EQ(poleVertices.size(), 2u);
}

TEST(Subdivide, KeepsTheUvSeamAndEveryPoleCornersOwnUv) {
    const Mesh base = lathe(sphere());
    Mesh out;
    ASSERT_TRUE(subdivide(base, 1, out));
    // At the seam (v = 0 on one side, 1 on the other) one position carries two UVs: corners split there,
    // so more corners than vertices, and some corner has v = 1 exactly (a UV boundary stays sharp).
    EXPECT_GT(out.positions.size(), out.topology->weldedVertexCount());
    bool seamOne = false, seamZero = false;
    for (const glm::vec2 uv : out.uvs) {
        seamOne = seamOne || uv.y == 1.0f;
        seamZero = seamZero || uv.y == 0.0f;
    }
    EXPECT_TRUE(seamOne && seamZero);
    // Across each quad, v spans less than half a turn: no face wraps its texture from 1 back to 0.
    const auto& q = out.topology->quads;
    for (std::size_t f = 0; f < q.size(); f += 4) {
        float lo = 2.0f, hi = -1.0f;
        for (int k = 0; k < 4; ++k) {
            lo = std::min(lo, out.uvs[q[f + k]].y);
            hi = std::max(hi, out.uvs[q[f + k]].y);
        }
        ASSERT_LT(hi - lo, 0.5f) << "quad " << f / 4;
    }
}

TEST(Subdivide, PlansAreSharedPerTopologyAndLevelAndFramesOnlyReEvaluate) {
    const Mesh base = lathe(cylinder(true));
    Result<std::shared_ptr<const SubdivisionPlan>> a = subdivisionPlan(base.topology, 2);
    Result<std::shared_ptr<const SubdivisionPlan>> b = subdivisionPlan(base.topology, 2);
    Result<std::shared_ptr<const SubdivisionPlan>> c = subdivisionPlan(base.topology, 1);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(a->get(), b->get());
    EXPECT_NE(a->get(), c->get());

    // Another frame of the same topology: the plan is reused, its topology shared, and subdivision is
    // affine (a moved base gives the moved surface).
    Mesh moved = base;
    for (glm::vec3& p : moved.positions) p = 2.0f * p + glm::vec3(1.0f, -3.0f, 0.5f);
    Mesh first, second;
    ASSERT_TRUE(subdivide(**a, base, first));
    ASSERT_TRUE(subdivide(**a, moved, second));
    EXPECT_EQ(first.topology.get(), second.topology.get());
    EXPECT_EQ(first.topology.get(), subdividedTopology(**a).get());
    ASSERT_EQ(first.positions.size(), second.positions.size());
    for (std::size_t k = 0; k < first.positions.size(); ++k) {
        const glm::vec3 expected = 2.0f * first.positions[k] + glm::vec3(1.0f, -3.0f, 0.5f);
        ASSERT_LT(glm::distance(second.positions[k], expected), 1e-5f) << "corner " << k;
        ASSERT_GT(glm::dot(second.normals[k], first.normals[k]), 0.9999f) << "corner " << k;
    }
    EXPECT_EQ(first.uvs, second.uvs);

    // The UV memo: unchanged base UVs keep the subdivided ones, changed ones are refined again.
    std::vector<glm::vec2> memo;
    Mesh memoised;
    ASSERT_TRUE(subdivide(**a, base, memoised, &memo));
    EXPECT_EQ(memo, base.uvs);
    ASSERT_TRUE(subdivide(**a, moved, memoised, &memo));
    EXPECT_EQ(memoised.uvs, first.uvs);
    EXPECT_EQ(memoised.positions, second.positions);
    Mesh stretched = base;
    for (glm::vec2& uv : stretched.uvs) uv.x *= 0.5f;
    ASSERT_TRUE(subdivide(**a, stretched, memoised, &memo));
    EXPECT_EQ(memo, stretched.uvs);
    for (std::size_t k = 0; k < first.uvs.size(); ++k) {
        ASSERT_NEAR(memoised.uvs[k].x, 0.5f * first.uvs[k].x, 1e-6f) << "corner " << k;
    }
}

TEST(Subdivide, SweepsSubdivideToo) {
    Result<Mesh> base = generateSweep(leafSweep());
    ASSERT_TRUE(base) << base.error().message;
    Mesh out;
    ASSERT_TRUE(subdivide(*base, 2, out));
    EXPECT_TRUE(test::checkSurface(out));
    if (base->topology->closed) {
        EXPECT_GT(test::signedVolume(out), 0.0);
    }
}

TEST(Subdivide, CarriesAColourGradientToEveryVertexOnBothPaths) {
    LatheParams p;
    p.profile = test::wavyProfile(11);
    p.sampleLength = 0.05f;
    p.pointsPerRing = 24;
    p.capStart = p.capEnd = true;
    p.along.colours = {{0.0f, glm::vec3(0.0f)}, {1.0f, glm::vec3(1.0f, 0.5f, 0.25f)}};
    Result<Mesh> base = generateLathe(p);
    ASSERT_TRUE(base);
    for (int level = 1; level <= 2; ++level) {
        Mesh out, reference;
        ASSERT_TRUE(subdivide(*base, level, out));
        ASSERT_TRUE(subdivideReference(**subdivisionPlan(base->topology, level), *base, reference));
        ASSERT_EQ(out.colours.size(), out.positions.size());
        EXPECT_EQ(reference.colours, out.colours) << "the reference path colours as the fast one";
        for (std::size_t v = 0; v < out.colours.size(); ++v) {
            // A linear gradient sampled at every ring and interpolated by u is the gradient itself.
            const float u = std::clamp(out.uvs[v].x, 0.0f, 1.0f);
            EXPECT_NEAR(glm::distance(out.colours[v], glm::vec3(1.0f, 0.5f, 0.25f) * u), 0.0f, 1e-5f)
                << "level " << level << " vertex " << v;
        }
    }
    Mesh plain;
    p.along.colours.clear();
    ASSERT_TRUE(subdivide(*generateLathe(p), 1, plain));
    EXPECT_TRUE(plain.colours.empty());
}

TEST(SubdivideBadInput, LevelsOutsideZeroToThreeAreErrorsNamingTheField) {
    EXPECT_TRUE(validateSubdivisionLevel(0, "subdivision"));
    EXPECT_TRUE(validateSubdivisionLevel(3, "subdivision"));
    for (const long long bad : {-1LL, 4LL, 1000000000000LL}) {
        Result<void> r = validateSubdivisionLevel(bad, "--subdivide");
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find("--subdivide"), std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find("0 to 3"), std::string::npos) << r.error().message;
    }
    const Mesh base = lathe(cylinder(true));
    Mesh out;
    EXPECT_FALSE(subdivide(base, 4, out));
    EXPECT_FALSE(subdivide(base, -1, out));
    EXPECT_TRUE(out.empty()) << "a refused level writes nothing";
}

TEST(SubdivideBadInput, AMeshPastTheVertexBudgetIsRefusedBeforeAnyWork) {
    // 300 rings of 256 points is 76,800 vertices, well inside the budget; level 3 multiplies that by
    // about 64, past kMaxVerticesPerComponent.
    const std::shared_ptr<const MeshTopology> big = buildTopology({300, 256, false, true, true});
    ASSERT_GT(subdividedVertexCount(*big, 3), kMaxVerticesPerComponent);
    Result<std::shared_ptr<const SubdivisionPlan>> plan = subdivisionPlan(big, 3);
    ASSERT_FALSE(plan);
    EXPECT_NE(plan.error().message.find("would make"), std::string::npos) << plan.error().message;
    EXPECT_TRUE(subdivisionPlan(big, 1)) << "level 1 fits";
}

TEST(SubdivideBadInput, OnlyARingMeshCanBeSubdividedAndOnlyItsOwnPlanApplies) {
    const Mesh base = lathe(cylinder(true));
    Mesh once;
    ASSERT_TRUE(subdivide(base, 1, once));
    Mesh twice;
    Result<void> again = subdivide(once, 1, twice);
    ASSERT_FALSE(again);
    EXPECT_NE(again.error().message.find("ring mesh"), std::string::npos) << again.error().message;
    EXPECT_FALSE(subdivide(Mesh{}, 1, twice));

    const Mesh other = lathe(sphere());
    Result<std::shared_ptr<const SubdivisionPlan>> plan = subdivisionPlan(base.topology, 1);
    ASSERT_TRUE(plan);
    Result<void> wrong = subdivide(**plan, other, twice);
    ASSERT_FALSE(wrong);
    EXPECT_NE(wrong.error().message.find("planned"), std::string::npos) << wrong.error().message;
}

}  // namespace
}  // namespace sf
