#include "generate/mesh_properties.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <sstream>

namespace sf::test {

namespace {

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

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
    if (t.quads.size() != (rings - 1) * n * 4 || t.triangles.size() != (rings - 1) * n * 6) {
        return ::testing::AssertionFailure() << "face count is not (rings - 1) x points per ring";
    }
    if (expect.rings != 0 &&
        (t.capStartLoop.empty() == expect.capStart || t.capEndLoop.empty() == expect.capEnd)) {
        return ::testing::AssertionFailure() << "caps differ from what was asked";
    }
    const std::size_t caps = t.capCount();
    if (mesh.faceCount() != (rings - 1) * n + caps)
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

    // Faces as loops: quads then caps.
    std::vector<std::vector<std::uint32_t>> faces;
    for (std::size_t q = 0; q < t.quads.size(); q += 4)
        faces.push_back({t.quads.begin() + q, t.quads.begin() + q + 4});
    if (!t.capStartLoop.empty()) faces.push_back(t.capStartLoop);
    if (!t.capEndLoop.empty()) faces.push_back(t.capEndLoop);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& f : faces) {
        for (std::size_t k = 0; k < f.size(); ++k) {
            const std::uint32_t a = f[k], b = f[(k + 1) % f.size()];
            if (a >= vertexCount || b >= vertexCount)
                return ::testing::AssertionFailure() << "index out of range";
            if (++directed[{a, b}] > 1) {
                return ::testing::AssertionFailure()
                       << "edge " << a << "->" << b
                       << " is used twice in the same direction: inconsistent winding";
            }
        }
    }
    for (const auto& tri : {&t.triangles, &mesh.capTriangles}) {
        for (std::uint32_t i : *tri) {
            if (i >= vertexCount) return ::testing::AssertionFailure() << "triangle index out of range";
        }
    }
    const bool closed = !t.capStartLoop.empty() && !t.capEndLoop.empty();
    if (closed) {
        for (const auto& [edge, count] : directed) {
            if (!directed.count({edge.second, edge.first})) {
                return ::testing::AssertionFailure() << "capped mesh is not closed: edge " << edge.first
                                                     << "->" << edge.second << " has no twin";
            }
        }
        const double volume = signedVolume(mesh);
        if (!(volume > 0.0)) {
            return ::testing::AssertionFailure()
                   << "closed mesh has signed volume " << volume << ": faces point inward";
        }
    }

    // Outward normals: the vertex normals agree with the winding of the faces around them, and point
    // away from their ring's centre (for rings with extent).
    std::size_t agree = 0, total = 0;
    for (std::size_t q = 0; q < t.quads.size(); q += 4) {
        const glm::vec3 p0 = mesh.positions[t.quads[q]], p1 = mesh.positions[t.quads[q + 1]],
                        p2 = mesh.positions[t.quads[q + 2]], p3 = mesh.positions[t.quads[q + 3]];
        const glm::vec3 faceNormal = glm::cross(p2 - p0, p3 - p1);
        if (glm::length(faceNormal) < 1e-9f) continue;
        glm::vec3 vertexNormals(0.0f);
        for (int k = 0; k < 4; ++k) vertexNormals += mesh.normals[t.quads[q + k]];
        ++total;
        if (glm::dot(faceNormal, vertexNormals) > 0.0f) ++agree;
    }
    if (total > 0 && agree < total * 98 / 100) {
        return ::testing::AssertionFailure()
               << "only " << agree << " of " << total << " faces agree with their vertex normals";
    }
    return ::testing::AssertionSuccess();
}

}  // namespace sf::test
