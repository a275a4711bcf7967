// sketchform/surface/subdivide.hpp: Catmull-Clark subdivision of a component's mesh with OpenSubdiv,
// as Blender 3.4's Subdivision Surface modifier does it by default.
//
// Who may include: eval and the modules above it. This module is the only one that includes OpenSubdiv;
// it takes and gives Mesh (geometry/mesh.hpp).
//
// What it computes: the welded faces of a ring mesh (quads, pole fans, cap n-gons; MeshTopology::weld)
// refined `level` times by Catmull-Clark, every output vertex on the limit surface (Blender's "Use
// Limit Surface"), its normal the limit surface's (the cross product of the limit tangents). Boundaries
// (an open end) are smooth, Blender's "All" (OpenSubdiv VTX_BOUNDARY_EDGE_ONLY). UVs are face-varying:
// the seam at v = 1 and each pole fan's own UV corner are kept, and UV boundaries stay sharp while the
// inside is smoothed, Blender's "Keep Boundaries" (FVAR_LINEAR_BOUNDARIES); corners of one vertex share
// a UV value only where their faces' UVs wind the same way, as in Blender's converter.
//
// The output is all quads, its corners split only where UVs differ (see geometry/mesh.hpp, "Subdivided
// meshes"). Its capTriangles are empty: a cap is quads too.
//
// Cost: the refinement (OpenSubdiv's TopologyRefiner over the welded faces) depends only on the
// topology and the level, so it is built once per MeshTopology and level and shared (a small cache,
// like generate/topology.hpp's; thread-safe). Each frame of an animation only interpolates the refined
// levels and evaluates the limit: subdivide() with a plan allocates nothing in steady state.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>  // kMaxSubdivisionLevel, kMaxVerticesPerComponent
#include <sketchform/geometry/mesh.hpp>

#include <cstddef>
#include <memory>
#include <vector>

namespace sf {

// The refinement of one topology at one level; immutable, shared between threads.
class SubdivisionPlan;

// Checks a level read from a file, a slider or the command line: an error naming `field` unless it is a
// whole number in 0..kMaxSubdivisionLevel.
[[nodiscard]] Result<void> validateSubdivisionLevel(long long level, const char* field);

// The number of vertices subdividing `topology` `level` times gives (welded, before UV splits), from
// counts alone (no refinement): the check against kMaxVerticesPerComponent before any work.
[[nodiscard]] std::size_t subdividedVertexCount(const MeshTopology& topology, int level);

// The plan for `topology` at `level` (1..kMaxSubdivisionLevel), from the cache or built. Fails on a
// level out of range, a mesh not in rings (already subdivided), or one whose subdivision would exceed
// kMaxVerticesPerComponent (the message says how many vertices it would have).
[[nodiscard]] Result<std::shared_ptr<const SubdivisionPlan>> subdivisionPlan(
    const std::shared_ptr<const MeshTopology>& topology, int level);

// The topology of the subdivided mesh a plan makes (shared by every mesh it makes); the topology and
// level the plan was made for.
[[nodiscard]] const std::shared_ptr<const MeshTopology>& subdividedTopology(const SubdivisionPlan& plan);
[[nodiscard]] const MeshTopology* subdivisionBase(const SubdivisionPlan& plan);
[[nodiscard]] int subdivisionLevel(const SubdivisionPlan& plan);
// How many of the output corners the plan evaluates on the regular grid (the B-spline path; the rest by
// recorded stencils): for tests and benchmarks.
[[nodiscard]] std::size_t subdivisionGridCorners(const SubdivisionPlan& plan);

// Subdivides `base` (whose topology must be the plan's) into `out`, reusing out's storage. `out` must
// not be `base`. UVs depend only on the base's UVs, which an animation rarely changes: with `uvMemo`
// (the base UVs out's UVs were made from, empty at first, kept by the caller with `out`), equal base
// UVs keep out's and skip their refinement; the memo is updated. A caller that writes out's UVs itself,
// or gives another plan, must clear the memo.
[[nodiscard]] Result<void> subdivide(const SubdivisionPlan& plan, const Mesh& base, Mesh& out,
                                     std::vector<glm::vec2>* uvMemo = nullptr);

// The same surface computed by OpenSubdiv's PrimvarRefiner alone, every mask again at every vertex:
// several times slower, kept as the reference subdivide() is tested against (they agree to float
// rounding).
[[nodiscard]] Result<void> subdivideReference(const SubdivisionPlan& plan, const Mesh& base, Mesh& out);

// subdivisionPlan(base.topology, level) then subdivide(); level 0 copies `base`.
[[nodiscard]] Result<void> subdivide(const Mesh& base, int level, Mesh& out);

}  // namespace sf
