// sketchform/generate/rings.hpp: the two passes every generator is split into (DESIGN.md).
//
//   1. The per-ring pass (sequential, cheap, per generator): walks the curves and produces RingFrames:
//      one centre and two axis vectors per ring, plus which cross-section shapes it blends.
//   2. The per-vertex pass (shared, parallel): expands every ring into pointsPerRing points,
//      P(i, j) = centre_i + axisA_i * s_ij.x + axisB_i * s_ij.y, where s_ij is point j of ring i's
//      (blended) section shape, then computes smooth normals from the grid of positions. Every vertex is
//      independent given the rings, which is what a compute shader needs; the structs below are plain
//      data that map to std430 buffers.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/geometry/polyline.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace sf {

// One ring. Axis vectors carry the ring's size: a circle of radius r has |axisA| = |axisB| = r.
// The GPU vertex pass reads it as (shaders/expand_rings.comp, std430):
//   struct RingFrame { vec3 centre; float u; vec3 axisA; float sectionBlend;
//                      vec3 axisB; uint sectionA; vec3 tangent; uint sectionB; };
struct RingFrame {
    glm::vec3 centre{0};
    float u = 0;  // proportion of the generating curve's arc length (becomes the UV u)
    glm::vec3 axisA{0};
    float sectionBlend = 0;  // 0: section sectionA, 1: section sectionB
    glm::vec3 axisB{0};
    std::uint32_t sectionA = 0;
    glm::vec3 tangent{1, 0, 0};  // unit direction the rings advance in (used where a ring collapses)
    std::uint32_t sectionB = 0;
};
static_assert(sizeof(RingFrame) == 64, "RingFrame mirrors a std430 struct of four vec4s");

// The shapes rings are made of: `count` shapes of pointsPerRing points each, in one array
// (shape k, point j at k * pointsPerRing + j). Shape points are in the ring's (A, B) plane,
// counter-clockwise, at distance <= 1 from the ring centre.
struct SectionTable {
    std::uint32_t pointsPerRing = 0;
    std::vector<glm::vec2> points;
    [[nodiscard]] std::uint32_t count() const {
        return pointsPerRing == 0 ? 0 : static_cast<std::uint32_t>(points.size() / pointsPerRing);
    }
};

// Everything the per-vertex pass needs.
struct RingSet {
    std::vector<RingFrame> rings;
    SectionTable sections;
    // Winding: true when quads must be (i,j),(i,j+1),(i+1,j+1),(i+1,j) to face outward, false for
    // (i,j),(i+1,j),(i+1,j+1),(i,j+1). Decided by the per-ring pass from the curves (see lathe.cpp,
    // sweep.cpp); the per-vertex pass uses it for the sign of the normals.
    bool flipWinding = false;
    bool capStart = false;
    bool capEnd = false;
    // Set by markPoles: ring 0 (or the last ring) has zero radius, its axes exactly zero, and no cap. The
    // faces join it to its neighbour by a fan and weld its points into one (geometry/mesh.hpp).
    bool poleStart = false;
    bool poleEnd = false;
    // Set by the lathe for a closed profile: the last ring repeats the first and is welded to it, and
    // the normals' differences across rings wrap round (so the two agree). No caps, no poles.
    bool wrap = false;
    // Set by the per-ring pass when every ring is a circle (the single circle section) whose axes are
    // A = (0, r, 0) and B = (0, 0, r) with r = axisA.y >= 0 and whose centre lies on the x axis: a lathe
    // with no offsets. The central-difference normal of such a ring has the same length at every point,
    // so the per-vertex pass writes it as (a, b cos, b sin) with a and b per ring, without a square root
    // per vertex. The result equals the general formula up to rounding (tests compare the two).
    bool coaxialCircles = false;
    // One linear RGB colour per ring (the colour gradient at its u: generate/along.hpp), or empty for
    // none. expandRings writes it to every point of the ring (Mesh::colours).
    std::vector<glm::vec3> ringColours;
};

// The unit circle as a section table entry: point j at angle 2*pi*j/n, counter-clockwise from +A.
// The table for each pointsPerRing is computed once and shared (thread-safe); appending copies it.
void appendCircleSection(SectionTable& table);

// Appends a drawn cross section, resampled to the table's pointsPerRing in canonical form, centred on
// its centroid and scaled to unit outer radius. Fails for a shape that is not closed, has < 3 points,
// non-finite points, or no area.
[[nodiscard]] Result<void> appendDrawnSection(SectionTable& table, const Polyline& shape);

// Below this fraction of the largest ring's radius, or kPoleExtentFraction of the component's extent,
// an end ring is a pole (float rounding of a profile drawn onto the axis, or a sweep's tip, leaves radii
// around 1e-16 of the model's size). The second keeps a long thin component's end, whose points would
// be closer than a millionth of its size, from staying an unwelded ring.
inline constexpr float kPoleRadiusFraction = 1e-5f;
inline constexpr float kPoleExtentFraction = 1e-6f;

// The per-ring pass's last step at the ends (lathe and sweep): an end ring whose axes are both at most
// that long becomes a pole (RingSet::poleStart/poleEnd): its
// axes are set to exactly zero and its cap is dropped (a cap of no area is not a face). A ring next to
// another pole stays as it is: a pole needs a ring with extent beside it. Nothing for a wrapped set.
void markPoles(RingSet& set);

// The measures markPoles takes of the rings, for a caller whose own pass over them has them already:
// the largest squared axis length, and the box around the centres.
struct RingExtent {
    float largest2 = 0.0f;
    glm::vec3 lo{0.0f}, hi{0.0f};
};
[[nodiscard]] RingExtent ringExtent(const RingSet& set);
void markPoles(RingSet& set, const RingExtent& extent);

// Fills ring.sectionA/B/blend for a ring at proportion u from sorted keys: `positions` are the keys'
// positions in increasing order, key k is section k (+ `firstKey`) of the table.
void assignSections(RingFrame& ring, const std::vector<float>& positions, std::uint32_t firstKey);

// The per-vertex pass. Writes positions, normals and UVs into `out` (reusing its storage) and attaches
// the shared topology for (rings, pointsPerRing, winding, caps). Preconditions: >= 2 rings, sections
// valid for every ring's indices.
void expandRings(const RingSet& set, Mesh& out);

// The faces part of expandRings alone: attaches the shared topology and writes out.capTriangles (the caps
// are triangulated in their sections' own plane, so no vertex is needed); the vertex streams are left as
// they are. What a GPU vertex pass (render/ring_expander.hpp) needs from the CPU besides the rings.
void attachFaces(const RingSet& set, Mesh& out);

// How far the surface of `set` (a full-detail ring pass) moves at each screen detail level
// (generate/params.hpp, DetailErrors), measured on the rings themselves, so offsets, lean, poles, drawn
// cross sections and sweeps are all included:
//   along[L]: the coarse rings sit at 2^L times the spacing (round((rings - 1) / 2^L) + 1 of them, evenly
//     in u); each full ring's frame (centre and axes) against the coarse surface's frame at its u,
//     linearly interpolated between its two neighbouring coarse rings. A frame off by (e_c, e_A, e_B)
//     moves every point of the ring by at most |e_c| + sigma, sigma the larger singular value of
//     [e_A e_B] (section points lie in the unit disc; exact for a circle whose radius changes). The
//     coarse rings are themselves interpolated between full rings, which is where it is approximate.
//   around[L]: each section's polygon of pointsPerRing >> L points (at least kMinPointsPerRing), a
//     subsample of its full polygon, against the full one (the largest distance of a full point from its
//     coarse chord), times the largest ring radius. For a circle of radius R that is R (1 - cos(pi / n)).
// Cost O((rings + sections * pointsPerRing) * kMaxScreenDetailLevel): about 25 us for 200 x 64 (the ring pass
// included).
[[nodiscard]] DetailErrors detailErrors(const RingSet& set);

// A box holding every vertex expandRings makes of `set` (section points lie within the unit disc): per
// ring, its centre +- sqrt(axisA^2 + axisB^2) along each axis, padded for rounding. Exact for circles, a
// little loose for drawn sections. Cost O(rings), where computeBounds of the mesh is O(vertices).
[[nodiscard]] Bounds ringBounds(const RingSet& set);

}  // namespace sf
