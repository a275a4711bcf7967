// sketchform/surface/fuse.hpp: overlapping component meshes remeshed into one closed 2-manifold mesh
// with OpenVDB (issue 15, part 1: the paper's "remesh intersecting regions to form a single,
// fully-connected model").
//
// Who may include: eval and the modules above it (io writes the result, the CLI and the editor call
// it). This module is the only one that includes OpenVDB; it takes Mesh and gives FusedMesh, plain data.
//
// What it computes, in world space (model units):
//   1. each source (a Mesh, its world matrix) to a narrow-band signed distance field on one grid of
//      cubic voxels of side `voxelSize`: its faces read through MeshTopology::weld (quads, pole fans,
//      caps as their capTriangles), so a closed component is watertight. A source whose welded faces
//      leave boundary edges (an open end) is not a solid: it becomes a shell, the set of points within
//      kFuseShellHalfThickness voxels of its surface (a thin solid sheet, as Blender's Solidify would
//      make it), rather than a leaking inside/outside guess;
//   2. the CSG union of all of them;
//   3. with smoothIterations > 0, mean-curvature flow (OpenVDB's LevelSetFilter) restricted to the
//      creases: voxels within kFuseCreaseRadius voxels of two sources' surfaces, so the union's seams
//      round off into fillets while each component's own shape stays where it was;
//   4. the zero level set meshed back (OpenVDB volumeToMesh, adaptivity 0 by default: quads, with a few
//      triangles only where adaptivity > 0 merges cells), unit vertex normals from the faces around each
//      vertex (area weighted), faces counter-clockwise seen from outside;
//   5. the meshed surface's inner pieces dropped: cavities (closed pieces wound inward, such as the
//      hollow of a shell whose open end is buried inside another component, or a void enclosed between
//      components: unseen from outside) and specks under kFuseMinPieceVoxels voxels of volume;
//   6. colours: each output vertex takes the colour of the source whose surface is nearest (the voxel's
//      closest polygon recorded while the fields are made); when that source's Mesh has per-vertex
//      colours (one per position), the colour of that polygon's corner nearest the vertex, else the
//      source's own colour.
// The result is a closed 2-manifold (every edge of exactly two faces) within about one voxel of the
// union of the sources (without smoothing); features thinner than about two voxels may vanish or break,
// and sources closer than a voxel merge. One connected piece per group of touching sources.
//
// Threads: OpenVDB's work runs on oneTBB, in an arena of `threads` workers (0: all cores). The output
// does not depend on the thread count.
// Errors (Result, never exceptions: OpenVDB's are caught): no sources, a bad parameter, a voxel size
// whose estimated memory exceeds the budget (checked from the sources' surface area before any grid is
// allocated), non-finite positions, running out of memory, or a result with no surface left (a voxel
// too large for the model).
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/mesh.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sf {

// The default voxel size is the longest side of the sources' world bounding box divided by this.
inline constexpr float kFuseDefaultResolution = 256.0f;
// Narrow band half width in voxels on each side of every surface (OpenVDB's own default).
inline constexpr float kFuseHalfWidth = 3.0f;
// An open source's shell: points within this many voxels of its surface.
inline constexpr float kFuseShellHalfThickness = 1.0f;
// Smoothing acts on voxels within this many voxels of two sources' surfaces.
inline constexpr float kFuseCreaseRadius = 2.5f;
inline constexpr int kMaxFuseSmoothIterations = 100;
// Pieces of the meshed surface enclosing less than this many voxels of volume are dropped as specks.
inline constexpr double kFuseMinPieceVoxels = 8.0;
// The memory a fuse may use, estimated before it starts (see fuseMemoryEstimate): 4 GB.
inline constexpr std::size_t kFuseMemoryBudget = 4'000'000'000;
// Peak bytes per narrow-band voxel (grids, the meshed output and its file text, which grow alike):
// measured on the crab at 1x, 2x and 4x the default resolution, 2x to 2.3x the 40 bytes the grids
// alone take (README, "Fuse").
inline constexpr double kFuseBytesPerBandVoxel = 96.0;
// The largest grid side in voxels (OpenVDB's coordinates are 32-bit; this keeps every index well inside).
inline constexpr double kFuseMaxVoxelsPerSide = 1 << 20;

struct FuseSource {
    const Mesh* mesh = nullptr;  // a generated or subdivided mesh in its local frame; must outlive fuse()
    glm::mat4 world{1.0f};       // local to world (any invertible affine; a mirror's negative scale too)
    glm::vec3 colour{0.8f};      // linear RGB 0..1: the colour of the output near this source
};

struct FuseParams {
    float voxelSize = 0.0f;    // model units; 0: the default (longest world side / kFuseDefaultResolution)
    int smoothIterations = 0;  // 0..kMaxFuseSmoothIterations: crease smoothing passes (see above)
    float adaptivity = 0.0f;   // 0..1, volumeToMesh's: 0 gives quads only, more merges flat regions
    unsigned threads = 0;      // oneTBB workers; 0: the machine's cores
};

struct FusedMesh {
    std::vector<glm::vec3> positions;      // world space
    std::vector<glm::vec3> normals;        // unit, outward, one per position
    std::vector<glm::vec3> colours;        // linear RGB 0..1, one per position
    std::vector<std::uint32_t> quads;      // 4 indices per quad, counter-clockwise from outside
    std::vector<std::uint32_t> triangles;  // 3 indices per triangle, likewise (adaptivity > 0 only)
    float voxelSize = 0.0f;                // the voxel size used
    std::size_t sources = 0;               // sources fused
    std::size_t shells = 0;                // of them, open ones fused as shells
    std::size_t pieces = 0;                // connected pieces kept: one per group of touching sources
    std::size_t cavities = 0;              // inner surfaces dropped (see below)
    std::size_t specks = 0;                // pieces under kFuseMinPieceVoxels dropped
    std::size_t activeVoxels = 0;          // of the union's grid, before meshing
    std::size_t estimatedBytes = 0;        // fuseMemoryEstimate for this voxel size
    // Where the time went, in seconds (wall clock): the sources' fields (meshToVolume), folding them
    // into the union (colour owners, creases, csgUnion), smoothing, meshing (volumeToMesh), and the rest
    // (dropping inner pieces, normals, colours).
    struct Seconds {
        double fields = 0.0, fold = 0.0, smooth = 0.0, mesh = 0.0, finish = 0.0;
    } seconds;

    [[nodiscard]] std::size_t quadCount() const { return quads.size() / 4; }
    [[nodiscard]] std::size_t triangleCount() const { return triangles.size() / 3; }
    [[nodiscard]] std::size_t faceCount() const { return quadCount() + triangleCount(); }
};

// Why a fuse failed, for callers that answer differently (the command line's exit codes): nothing to
// fuse; a parameter that does not suit the model (a voxel too fine for the memory budget, or so coarse
// that no surface is left; a parameter out of range); anything else (bad meshes, out of memory).
enum class FuseErrorKind : std::uint8_t { None, NothingToFuse, Parameters, Failed };

// The sources' world bounding box (their transformed vertices); empty when there are none.
[[nodiscard]] Bounds fuseBounds(std::span<const FuseSource> sources);

// The default voxel size for `bounds`: its longest side / kFuseDefaultResolution (0 for empty bounds).
[[nodiscard]] float defaultFuseVoxelSize(const Bounds& bounds);

// The estimated peak memory in bytes of fusing `sources` at `voxelSize`: the narrow band's voxels (each
// source's world surface area / voxelSize^2 times the band's 2 * kFuseHalfWidth voxels, an open one's
// 2 * (kFuseHalfWidth + kFuseShellHalfThickness)) times kFuseBytesPerBandVoxel. Saturates instead of
// overflowing.
[[nodiscard]] double fuseMemoryEstimate(std::span<const FuseSource> sources, float voxelSize);

// Checks the parameters alone (a voxel size finite and >= 0, smoothing 0..kMaxFuseSmoothIterations,
// adaptivity 0..1); the message names the field as the command line spells it (--voxel, --smooth).
[[nodiscard]] Result<void> validateFuseParams(const FuseParams& params);

// Fuses the sources (see the top of this file). Sources with a null or empty mesh are errors. `kind`,
// when given, is set to why it failed (None on success).
[[nodiscard]] Result<FusedMesh> fuse(std::span<const FuseSource> sources, const FuseParams& params = {},
                                     FuseErrorKind* kind = nullptr);

}  // namespace sf
