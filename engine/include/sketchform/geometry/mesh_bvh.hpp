// sketchform/geometry/mesh_bvh.hpp: ray queries against one triangle mesh (picking, issue 4).
//
// Who may include: geometry and every module above it. Depends on glm and the standard library only.
//
// A bounding volume hierarchy over a mesh's triangles (axis-aligned boxes, binned surface area
// heuristic). Building costs O(n log n): about 10 ms for a 200 x 64 lathe's 25k triangles on the 2-core
// development VM (tests/bench/pick_bench.cpp), so rebuild only what changed. A query costs about a
// microsecond (O(log n) nodes for rays that cross the surface a bounded number of times).
//
// Space and units: everything is in the mesh's own (local) frame and model units; the BVH knows nothing
// of transforms. A caller with a world ray transforms it into the local frame (origin as a point,
// direction as a vector, by the inverse world matrix). The ray parameter t of a hit is the same in both
// frames: the world point is worldOrigin + t * worldDirection.
//
// Triangle numbering: the triangles of a Mesh are numbered as a renderer draws them: first the quads'
// triangles, topology->triangles (quad q gives triangles 2q and 2q + 1), then Mesh::capTriangles. So
// triangle i has the vertex indices indices[3i .. 3i+2] of that concatenated list.
//
// Ownership and currency: the BVH copies the triangles' vertex positions; the Mesh need not outlive it,
// and editing the Mesh afterwards does not change the BVH (it is current for the positions it was built
// from; build another for the new ones).
//
// Robustness: building never fails. Triangles with an out-of-range index, a non-finite vertex, or two
// coincident vertices can never be hit and are left out (counted by skippedTriangleCount()). A query
// with a non-finite origin, a zero or non-finite direction, or a NaN range gives no hit. Rays that lie
// in a triangle's plane (parallel to it, touching or not) do not hit that triangle. The test is
// watertight: a ray through a shared edge or vertex hits at least one of the triangles that share it.
#pragma once

#include <sketchform/geometry/mesh.hpp>
#include <sketchform/geometry/ray.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace sf {

struct MeshHit {
    float t = 0.0f;              // the ray parameter: position = origin + t * direction
    std::uint32_t triangle = 0;  // the mesh's triangle number (see "Triangle numbering" above)
    // Barycentric weights of the triangle's second and third vertex: position = (1 - u - v) * a + u * b
    // + v * c, where a, b, c are the vertices in index order. Both in 0..1, u + v <= 1.
    glm::vec2 barycentric{0.0f};
    glm::vec3 position{0.0f};  // on the triangle, computed from the barycentrics
    // The triangle's geometric (face) normal, unit length, on its outward side: the side from which its
    // vertices are counter-clockwise, which for every generated Mesh is outside (see mesh.hpp). It is not
    // flipped towards the ray; `frontFace` says which side was hit. Use smoothNormal() below for the
    // interpolated vertex normal.
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    bool frontFace = true;  // true: the ray came from the outward side (dot(direction, normal) < 0)
};

class MeshBvh {
public:
    // An empty BVH that nothing hits.
    MeshBvh() = default;

    // Over all triangles of `mesh` (quads' triangles, then caps). An empty mesh (or one without
    // topology) gives an empty BVH.
    explicit MeshBvh(const Mesh& mesh);

    // Over triangles given directly: 3 indices into `positions` per triangle, numbered in that order.
    // A trailing partial triangle (indices.size() not a multiple of 3) is ignored.
    MeshBvh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices);

    // The nearest hit with t in [tMin, tMax], or none. Both sides of a triangle are hit (a ray starting
    // inside a closed mesh hits its inner side, frontFace false). Equal t on several triangles (a ray
    // through a shared edge) returns the lowest triangle number, so the answer does not depend on the
    // tree's shape.
    [[nodiscard]] std::optional<MeshHit> raycast(const Ray& ray, float tMin = 0.0f,
                                                 float tMax = std::numeric_limits<float>::infinity()) const;

    // The same answer by testing every stored triangle, O(n): for tests and benchmarks.
    [[nodiscard]] std::optional<MeshHit> raycastBruteForce(
        const Ray& ray, float tMin = 0.0f, float tMax = std::numeric_limits<float>::infinity()) const;

    // Box of every stored triangle, in the local frame; `empty` when there are none.
    [[nodiscard]] Bounds bounds() const;

    [[nodiscard]] std::size_t triangleCount() const { return triangles_.size(); }  // stored (hittable)
    [[nodiscard]] std::size_t skippedTriangleCount() const { return skipped_; }    // left out, see top
    [[nodiscard]] std::size_t nodeCount() const { return nodes_.size(); }
    [[nodiscard]] std::size_t depth() const { return depth_; }  // levels below the root; <= kMaxDepth
    [[nodiscard]] std::size_t memoryBytes() const;

    // Depth never exceeds this: past 32 levels the build splits at the median, which halves the count per
    // level, so even kMaxVerticesPerComponent's triangle count stays within it (and a leaf is forced here).
    static constexpr std::size_t kMaxDepth = 62;

private:
    struct Triangle {
        glm::vec3 a, b, c;
    };
    struct Node {
        glm::vec3 lo;
        std::uint32_t first;  // leaf: first triangle; inner: index of the left child (right = first + 1)
        glm::vec3 hi;
        std::uint32_t count;  // leaf: triangle count (> 0); inner: 0
    };
    static_assert(sizeof(Node) == 32);

    void build(std::span<const glm::vec3> positions, std::span<const std::uint32_t> first,
               std::span<const std::uint32_t> second);

    std::vector<Triangle> triangles_;   // in leaf order
    std::vector<std::uint32_t> index_;  // triangle number of triangles_[i]
    std::vector<Node> nodes_;
    std::size_t skipped_ = 0;
    std::size_t depth_ = 0;
};

// One ray against one triangle (a, b, c), the test the BVH runs: the same arithmetic, so a brute-force
// loop over a mesh's triangles with this function gives bit-identical t and barycentrics. `triangle`
// is copied into the hit. Degenerate triangles and rays in the triangle's plane give no hit.
[[nodiscard]] std::optional<MeshHit> intersectTriangle(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c,
                                                       std::uint32_t triangle = 0, float tMin = 0.0f,
                                                       float tMax = std::numeric_limits<float>::infinity());

// The mesh's vertex normals interpolated at a hit's barycentrics and renormalised: the smooth shading
// normal (outward, like MeshHit::normal). Falls back to hit.normal when the mesh has no normals, the
// triangle number is out of range for this mesh, or the interpolation is zero or non-finite.
// Precondition: `hit` came from a MeshBvh built from this same mesh (same positions and topology).
[[nodiscard]] glm::vec3 smoothNormal(const Mesh& mesh, const MeshHit& hit);

}  // namespace sf
