// sketchform/geometry/mesh.hpp: the quad mesh every generator makes.
//
// Layout: vertices are in rings. Vertex (ring i, point j) has index i * pointsPerRing + j. Each ring is
// a closed loop, so faces wrap from j = pointsPerRing - 1 back to j = 0. Space: model units, the
// component's local frame (x is the lathe axis; the sweep's side view is the xy plane, depth is z).
//
// Faces: `quads` holds 4 indices per quad, counter-clockwise seen from outside (the normal side).
// Caps, when present, are single n-gons over a whole end ring, also counter-clockwise from outside.
// For drawing, topology->triangles splits each quad in two (and holds the pole fans) and
// Mesh::capTriangles the caps.
//
// Corners and welded vertices: face indices name grid vertices ("corners"), which carry the UV of
// that corner of the face. Some grid vertices share one position on the surface: every point of a
// pole ring (an end ring of zero radius: a lathe profile ending on the axis, a sweep's tip), and the
// last ring of a closed (torus) profile, which repeats the first. MeshTopology::weld maps a corner to
// the one vertex that stands for its position; faces read through weld() form a closed 2-manifold
// wherever the surface is closed (both ends capped or poles, or a closed profile). Positions and
// normals are equal across a weld, UVs are not (that is the seam); exports that can give a face
// corner its own UV (OBJ) write welded vertices, those that cannot (glTF) write the corners.
//
// Poles: a pole ring's quads, which would have two corners at the pole, are triangles instead: the
// fan (pole, ring beside it) of Blender's UV sphere, in `fans`. Pole ring vertex j is the corner of
// fan triangle j, with UV (u, (j + 0.5) / n), the middle of the face's span of v.
//
// Subdivided meshes (surface/subdivide.hpp) are not in rings: rings = pointsPerRing = 0, every face is
// a quad, and `welds` names each corner's vertex (corners split only where UVs differ: seams, poles).
// Their cap, pole and wrap flags are their base mesh's, saying which ends are closed; fans and cap loops
// are empty.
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
    bool poleStart = false;            // ring 0 is a pole: one vertex, joined to ring 1 by a fan
    bool poleEnd = false;              // likewise the last ring
    bool wrap = false;                 // the last ring repeats the first (a closed profile): welded to it
    bool closed = false;               // a closed surface: both ends capped or poles, or wrapped
    std::vector<std::uint32_t> quads;  // 4 corner indices per quad
    std::vector<std::uint32_t> fans;   // 3 corner indices per pole triangle
    std::vector<std::uint32_t> capStartLoop;  // vertex indices of the start cap n-gon, or empty
    std::vector<std::uint32_t> capEndLoop;    // vertex indices of the end cap n-gon, or empty
    // The quads split into 2 triangles each, then the fans (caps: Mesh::capTriangles).
    std::vector<std::uint32_t> triangles;
    // Not in rings (a subdivided mesh): corner k's vertex, and how many distinct ones there are. Empty
    // for a ring mesh, whose welds follow from the rings.
    std::vector<std::uint32_t> welds;
    std::size_t weldedVertices = 0;

    [[nodiscard]] std::size_t quadCount() const { return quads.size() / 4; }
    [[nodiscard]] std::size_t fanCount() const { return fans.size() / 3; }
    [[nodiscard]] std::size_t capCount() const {
        return (capStartLoop.empty() ? 0 : 1) + (capEndLoop.empty() ? 0 : 1);
    }
    [[nodiscard]] std::size_t faceCount() const { return quadCount() + fanCount() + capCount(); }

    // The vertex that holds corner v's position (see the file comment): point 0 of a pole ring, the
    // first ring's point for the repeated last ring of a closed profile, v itself otherwise.
    [[nodiscard]] std::uint32_t weld(std::uint32_t v) const {
        if (!welds.empty()) return welds[v];
        const std::uint32_t n = pointsPerRing;
        const std::uint32_t ring = n == 0 ? 0 : v / n;
        if (wrap && ring + 1 == rings) return v - ring * n;
        if ((poleStart && ring == 0) || (poleEnd && ring + 1 == rings)) return ring * n;
        return v;
    }
    // How many distinct vertices weld() gives: the grid less the welded-away ones.
    [[nodiscard]] std::size_t weldedVertexCount() const {
        if (!welds.empty()) return weldedVertices;
        std::size_t count = static_cast<std::size_t>(rings) * pointsPerRing;
        if (wrap && rings > 0) count -= pointsPerRing;
        if (poleStart && pointsPerRing > 0) count -= pointsPerRing - 1;
        if (poleEnd && pointsPerRing > 0) count -= pointsPerRing - 1;
        return count;
    }
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // unit length, smooth (one per vertex)
    std::vector<glm::vec2> uvs;
    // Linear RGB (0..1), one per vertex, from a component's colour gradient along its arc length
    // (generate/params.hpp, ArcLengthParams::colour), or empty: the component is its own single colour.
    // Exports write it (OBJ `v x y z r g b`, glTF COLOR_0) and the renderer multiplies it in.
    std::vector<glm::vec3> colours;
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
