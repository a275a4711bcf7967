// sketchform/geometry/mesh.hpp: the quad mesh every generator makes.
//
// Layout: vertices are in rings. Vertex (ring i, point j) has index i * pointsPerRing + j. Each ring is
// a closed loop, so faces wrap from j = pointsPerRing - 1 back to j = 0. Space: model units, the
// component's local frame (x is the lathe axis; the sweep's side view is the xy plane, depth is z).
//
// Faces: `quads` holds 4 indices per quad, counter-clockwise seen from outside (the normal side).
// Caps, when present, are single n-gons over a whole end ring, also counter-clockwise from outside.
// For drawing, topology->triangles splits each quad in two and Mesh::capTriangles the caps.
//
// UVs: u is the ring's proportion of the generating curve's arc length (0..1), v = j / pointsPerRing.
// The mesh shares the seam vertices (v = 0 is also v = 1), so exporters that need a UV seam write an
// extra texture coordinate column for v = 1 (see io/obj.hpp).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace sf {

// Faces depend only on the counts and winding, not on the curves, so they are shared between meshes
// with the same shape (see generate/topology.hpp). Immutable once built.
struct MeshTopology {
    std::uint32_t rings = 0;
    std::uint32_t pointsPerRing = 0;
    bool capStart = false;
    bool capEnd = false;
    std::vector<std::uint32_t> quads;         // 4 indices per quad
    std::vector<std::uint32_t> capStartLoop;  // vertex indices of the start cap n-gon, or empty
    std::vector<std::uint32_t> capEndLoop;    // vertex indices of the end cap n-gon, or empty
    std::vector<std::uint32_t> triangles;  // the quads split into 2 triangles each (caps: Mesh::capTriangles)

    [[nodiscard]] std::size_t quadCount() const { return quads.size() / 4; }
    [[nodiscard]] std::size_t capCount() const {
        return (capStartLoop.empty() ? 0 : 1) + (capEndLoop.empty() ? 0 : 1);
    }
    [[nodiscard]] std::size_t faceCount() const { return quadCount() + capCount(); }
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // unit length, smooth (one per vertex)
    std::vector<glm::vec2> uvs;
    std::shared_ptr<const MeshTopology> topology;  // null for an empty mesh
    // The caps split into triangles for drawing. Not part of the shared topology because it depends on
    // the cap's shape: convex caps are fans, others are ear-clipped.
    std::vector<std::uint32_t> capTriangles;

    [[nodiscard]] std::size_t vertexCount() const { return positions.size(); }
    [[nodiscard]] std::size_t faceCount() const { return topology ? topology->faceCount() : 0; }
    [[nodiscard]] bool empty() const { return positions.empty(); }
};

struct Bounds {
    glm::vec3 lo{0};
    glm::vec3 hi{0};
    bool empty = true;
};
[[nodiscard]] Bounds computeBounds(const Mesh& mesh);

}  // namespace sf
