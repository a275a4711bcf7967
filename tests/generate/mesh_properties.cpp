#include "generate/mesh_properties.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace sf::test {

namespace {

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The faces as corner loops: quads, fans, then caps.
std::vector<std::vector<std::uint32_t>> faceLoops(const MeshTopology& t) {
    std::vector<std::vector<std::uint32_t>> faces;
    for (std::size_t q = 0; q + 3 < t.quads.size(); q += 4)
        faces.push_back({t.quads.begin() + q, t.quads.begin() + q + 4});
    for (std::size_t f = 0; f + 2 < t.fans.size(); f += 3)
        faces.push_back({t.fans.begin() + f, t.fans.begin() + f + 3});
    if (!t.capStartLoop.empty()) faces.push_back(t.capStartLoop);
    if (!t.capEndLoop.empty()) faces.push_back(t.capEndLoop);
    return faces;
}

double extentOf(const Mesh& mesh) {
    const Bounds b = computeBounds(mesh);
    return b.empty ? 0.0 : static_cast<double>(glm::length(b.hi - b.lo));
}

}  // namespace

bool closedSurface(const MeshTopology& t) {
    return t.wrap || ((t.capStart || t.poleStart) && (t.capEnd || t.poleEnd));
}

double signedVolume(const Mesh& mesh) {
    double volume = 0.0;
    auto addTriangles = [&](const std::vector<std::uint32_t>& tris) {
        for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
            const glm::dvec3 a = mesh.positions[tris[t]], b = mesh.positions[tris[t + 1]],
                             c = mesh.positions[tris[t + 2]];
            volume += glm::dot(a, glm::cross(b, c)) / 6.0;
        }
    };
    addTriangles(mesh.topology->triangles);
    addTriangles(mesh.capTriangles);
    return volume;
}

::testing::AssertionResult checkSurface(const Mesh& mesh) {
    if (!mesh.topology) return ::testing::AssertionFailure() << "mesh has no topology";
    const MeshTopology& t = *mesh.topology;
    const std::size_t vertexCount = mesh.positions.size();
    const std::vector<std::vector<std::uint32_t>> faces = faceLoops(t);
    const double extent = extentOf(mesh);

    // Welded faces; every index in range first.
    std::vector<std::vector<std::uint32_t>> welded;
    welded.reserve(faces.size());
    std::set<std::uint32_t> used;
    for (const auto& f : faces) {
        std::vector<std::uint32_t> w;
        for (std::uint32_t c : f) {
            if (c >= vertexCount)
                return ::testing::AssertionFailure() << "face index " << c << " out of range";
            const std::uint32_t v = t.weld(c);
            if (v >= vertexCount || t.weld(v) != v) {
                return ::testing::AssertionFailure() << "weld(" << c << ") = " << v << " is not a vertex";
            }
            if (mesh.positions[v] != mesh.positions[c]) {
                return ::testing::AssertionFailure()
                       << "corner " << c << " is welded to vertex " << v << " at another position";
            }
            w.push_back(v);
            used.insert(v);
        }
        welded.push_back(std::move(w));
    }
    if (used.size() != t.weldedVertexCount()) {
        return ::testing::AssertionFailure() << "the faces use " << used.size() << " welded vertices, "
                                             << "weldedVertexCount() says " << t.weldedVertexCount();
    }

    // Zero-area faces (Newell's area vector, exact for planar faces, a fair measure of the rest).
    const double minArea = 1e-12 * extent * extent;
    for (std::size_t k = 0; k < welded.size(); ++k) {
        glm::dvec3 area(0.0);
        const auto& f = welded[k];
        for (std::size_t c = 0; c < f.size(); ++c) {
            area += glm::cross(glm::dvec3(mesh.positions[f[c]]),
                               glm::dvec3(mesh.positions[f[(c + 1) % f.size()]]));
        }
        if (!(0.5 * glm::length(area) > minArea)) {
            return ::testing::AssertionFailure()
                   << "face " << k << " (of " << f.size() << " corners) has zero area";
        }
    }

    // Edges: each directed edge once, each undirected edge in at most two faces.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& f : welded) {
        for (std::size_t k = 0; k < f.size(); ++k) {
            const std::uint32_t a = f[k], b = f[(k + 1) % f.size()];
            if (a == b) return ::testing::AssertionFailure() << "a face has the edge " << a << "->" << a;
            if (++directed[{a, b}] > 1) {
                return ::testing::AssertionFailure()
                       << "edge " << a << "->" << b << " is used twice in the same direction: "
                       << "inconsistent winding or an edge of three or more faces";
            }
        }
    }
    // Boundary edges: those without a twin. Each open end must give one loop.
    std::map<std::uint32_t, std::uint32_t> boundaryNext;
    for (const auto& [edge, count] : directed) {
        if (directed.count({edge.second, edge.first})) continue;
        if (!boundaryNext.emplace(edge.first, edge.second).second) {
            return ::testing::AssertionFailure() << "vertex " << edge.first << " starts two boundary edges";
        }
    }
    const std::size_t openEnds =
        t.wrap ? 0 : (t.capStart || t.poleStart ? 0 : 1) + (t.capEnd || t.poleEnd ? 0 : 1);
    std::size_t loops = 0;
    std::set<std::uint32_t> seen;
    for (const auto& [start, next] : boundaryNext) {
        if (seen.count(start)) continue;
        ++loops;
        std::uint32_t v = start;
        for (std::size_t steps = 0; !seen.count(v); ++steps) {
            seen.insert(v);
            auto it = boundaryNext.find(v);
            if (it == boundaryNext.end() || steps > boundaryNext.size()) {
                return ::testing::AssertionFailure()
                       << "the boundary through vertex " << start << " is not a loop";
            }
            v = it->second;
        }
        if (v != start) {
            return ::testing::AssertionFailure()
                   << "the boundary through vertex " << start << " is not a loop";
        }
    }
    if (loops != openEnds) {
        return ::testing::AssertionFailure()
               << loops << " boundary loop(s) (" << boundaryNext.size() << " edges) where " << openEnds
               << " open end(s) should give " << openEnds << (openEnds == 0 ? ": not closed" : "");
    }

    // No two vertices of the surface at one position (within 1e-6 of the extent): sorted by x, each
    // compared with those within the tolerance along x.
    const double tolerance = 1e-6 * extent;
    std::vector<std::uint32_t> order(used.begin(), used.end());
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return mesh.positions[a].x < mesh.positions[b].x; });
    for (std::size_t a = 0; a < order.size(); ++a) {
        const glm::dvec3 pa = mesh.positions[order[a]];
        for (std::size_t b = a + 1; b < order.size(); ++b) {
            const glm::dvec3 pb = mesh.positions[order[b]];
            if (pb.x - pa.x > tolerance) break;
            if (glm::length(pb - pa) <= tolerance) {
                return ::testing::AssertionFailure()
                       << "vertices " << order[a] << " and " << order[b] << " are at one position (" << pa.x
                       << ", " << pa.y << ", " << pa.z << ")";
            }
        }
    }
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult checkMeshProperties(const Mesh& mesh, const MeshExpectations& expect) {
    if (!mesh.topology) return ::testing::AssertionFailure() << "mesh has no topology";
    const MeshTopology& t = *mesh.topology;
    const std::size_t vertexCount = mesh.positions.size();
    const std::size_t n = t.pointsPerRing;
    const std::size_t rings = t.rings;
    if (expect.rings != 0 && (rings != expect.rings || n != expect.pointsPerRing)) {
        return ::testing::AssertionFailure() << "expected " << expect.rings << " x " << expect.pointsPerRing
                                             << " rings, got " << rings << " x " << n;
    }
    if (vertexCount != rings * n || mesh.normals.size() != vertexCount || mesh.uvs.size() != vertexCount) {
        return ::testing::AssertionFailure()
               << "vertex arrays disagree: " << vertexCount << " positions, " << mesh.normals.size()
               << " normals, " << mesh.uvs.size() << " uvs for " << rings << " x " << n;
    }
    if (t.wrap && (t.poleStart || t.poleEnd || t.capStart || t.capEnd)) {
        return ::testing::AssertionFailure() << "a closed profile has a pole or a cap";
    }
    if ((t.poleStart && t.capStart) || (t.poleEnd && t.capEnd)) {
        return ::testing::AssertionFailure() << "an end is both a pole and capped";
    }
    const std::size_t fanBands = (t.poleStart ? 1 : 0) + (t.poleEnd ? 1 : 0);
    if (rings < 2 + (fanBands == 2 ? 1 : 0) || t.quads.size() != (rings - 1 - fanBands) * n * 4 ||
        t.fans.size() != fanBands * n * 3 ||
        t.triangles.size() != (rings - 1 - fanBands) * n * 6 + fanBands * n * 3) {
        return ::testing::AssertionFailure() << "face counts are not those of " << rings << " rings of " << n
                                             << " with " << fanBands << " pole(s)";
    }
    if (expect.rings != 0 && (t.capStartLoop.empty() == (expect.capStart && !t.poleStart && !t.wrap) ||
                              t.capEndLoop.empty() == (expect.capEnd && !t.poleEnd && !t.wrap))) {
        return ::testing::AssertionFailure() << "caps differ from what was asked";
    }
    const std::size_t caps = t.capCount();
    if (mesh.faceCount() != (rings - 1 - fanBands) * n + fanBands * n + caps)
        return ::testing::AssertionFailure() << "faceCount() is wrong";
    if (mesh.capTriangles.size() != caps * (n - 2) * 3) {
        return ::testing::AssertionFailure() << "cap triangles: " << mesh.capTriangles.size()
                                             << " indices for " << caps << " caps of " << n;
    }
    for (std::size_t v = 0; v < vertexCount; ++v) {
        if (!finite(mesh.positions[v]) || !finite(mesh.normals[v]) || !std::isfinite(mesh.uvs[v].x) ||
            !std::isfinite(mesh.uvs[v].y)) {
            return ::testing::AssertionFailure() << "vertex " << v << " has a non-finite value";
        }
        if (std::abs(glm::length(mesh.normals[v]) - 1.0f) > 1e-3f) {
            return ::testing::AssertionFailure() << "normal " << v << " is not unit length";
        }
        if (mesh.uvs[v].x < 0.0f || mesh.uvs[v].x > 1.0f || mesh.uvs[v].y < 0.0f || mesh.uvs[v].y >= 1.0f) {
            return ::testing::AssertionFailure() << "uv " << v << " is outside 0..1";
        }
    }
    for (const auto* tri : {&t.triangles, &mesh.capTriangles}) {
        for (std::uint32_t i : *tri) {
            if (i >= vertexCount) return ::testing::AssertionFailure() << "triangle index out of range";
        }
    }

    // Ends: a pole's points coincide and share one normal along the axis of the rings beside it; any
    // other end ring has extent (one that collapsed but was not made a pole is an unwelded pole).
    const double extent = extentOf(mesh);
    for (const bool start : {true, false}) {
        const std::size_t ring = start ? 0 : rings - 1;
        const glm::vec3 first = mesh.positions[ring * n];
        double spread = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            spread =
                std::max(spread, static_cast<double>(glm::distance(mesh.positions[ring * n + j], first)));
        }
        const bool pole = start ? t.poleStart : t.poleEnd;
        if (pole) {
            if (spread != 0.0)
                return ::testing::AssertionFailure() << "a pole's points are not at one position";
            for (std::size_t j = 1; j < n; ++j) {
                if (mesh.normals[ring * n + j] != mesh.normals[ring * n]) {
                    return ::testing::AssertionFailure() << "a pole's points have different normals";
                }
            }
        } else if (!t.wrap && !(spread > 1e-6 * extent)) {
            return ::testing::AssertionFailure()
                   << "the " << (start ? "first" : "last") << " ring collapsed to a point but is not a pole";
        }
    }

    const bool closed = closedSurface(t);
    if (closed) {
        const double volume = signedVolume(mesh);
        if (!(volume > 0.0)) {
            return ::testing::AssertionFailure()
                   << "closed mesh has signed volume " << volume << ": faces point inward";
        }
    }

    // Outward normals: the vertex normals agree with the winding of the faces around them.
    std::size_t agree = 0, total = 0;
    std::vector<std::vector<std::uint32_t>> sides = faceLoops(t);
    sides.resize(t.quadCount() + t.fanCount());  // not the caps: exports give them flat normals
    for (const auto& f : sides) {
        glm::vec3 faceNormal(0.0f), vertexNormals(0.0f);
        for (std::size_t k = 0; k < f.size(); ++k) {
            faceNormal += glm::cross(mesh.positions[f[k]], mesh.positions[f[(k + 1) % f.size()]]);
            vertexNormals += mesh.normals[f[k]];
        }
        if (glm::length(faceNormal) < 1e-9f) continue;
        ++total;
        if (glm::dot(faceNormal, vertexNormals) > 0.0f) ++agree;
    }
    if (total > 0 && agree < total * 98 / 100) {
        return ::testing::AssertionFailure()
               << "only " << agree << " of " << total << " faces agree with their vertex normals";
    }
    return checkSurface(mesh);
}

}  // namespace sf::test
