// Checks of a fused mesh (surface/fuse.hpp) shared by the surface, io and cli tests: edges and pieces
// counted the way a 3D-printing check counts them, and distances to a triangle soup by a uniform grid.
#pragma once

#include <sketchform/surface/fuse.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace sf::test {

struct EdgeCounts {
    std::size_t edges = 0;
    std::size_t boundary = 0;     // edges of one face
    std::size_t nonManifold = 0;  // edges of three or more faces
    std::size_t misoriented = 0;  // edges whose two faces run them the same way (inconsistent winding)
};

inline void forEachFace(const FusedMesh& m, auto&& visit) {
    for (std::size_t q = 0; q + 4 <= m.quads.size(); q += 4) visit(&m.quads[q], std::size_t{4});
    for (std::size_t t = 0; t + 3 <= m.triangles.size(); t += 3) visit(&m.triangles[t], std::size_t{3});
}

inline EdgeCounts countEdges(const FusedMesh& m) {
    std::vector<std::uint64_t> directed;
    forEachFace(m, [&](const std::uint32_t* f, std::size_t n) {
        for (std::size_t k = 0; k < n; ++k) directed.push_back(std::uint64_t{f[k]} << 32 | f[(k + 1) % n]);
    });
    std::vector<std::uint64_t> undirected(directed.size());
    for (std::size_t k = 0; k < directed.size(); ++k) {
        const std::uint64_t a = directed[k] >> 32, b = directed[k] & 0xffffffffu;
        undirected[k] = a < b ? a << 32 | b : b << 32 | a;
    }
    std::sort(undirected.begin(), undirected.end());
    std::sort(directed.begin(), directed.end());
    EdgeCounts c;
    for (std::size_t k = 0; k < undirected.size();) {
        std::size_t end = k + 1;
        while (end < undirected.size() && undirected[end] == undirected[k]) ++end;
        ++c.edges;
        if (end - k == 1) ++c.boundary;
        if (end - k > 2) ++c.nonManifold;
        k = end;
    }
    for (std::size_t k = 1; k < directed.size(); ++k) c.misoriented += directed[k] == directed[k - 1] ? 1 : 0;
    return c;
}

// The connected piece of each vertex (0..count-1) and the number of pieces.
inline std::vector<std::uint32_t> pieceOfVertex(const FusedMesh& m, std::size_t& count) {
    std::vector<std::uint32_t> parent(m.positions.size());
    for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<std::uint32_t>(k);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    forEachFace(m, [&](const std::uint32_t* f, std::size_t n) {
        for (std::size_t k = 1; k < n; ++k) parent[find(f[k])] = find(f[0]);
    });
    std::unordered_map<std::uint32_t, std::uint32_t> number;
    std::vector<std::uint32_t> piece(parent.size());
    for (std::size_t k = 0; k < parent.size(); ++k) {
        piece[k] =
            number.emplace(find(static_cast<std::uint32_t>(k)), static_cast<std::uint32_t>(number.size()))
                .first->second;
    }
    count = number.size();
    return piece;
}

inline double signedVolume(const FusedMesh& m) {
    double v = 0.0;
    auto tri = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) { v += glm::dot(a, glm::cross(b, c)) / 6.0; };
    forEachFace(m, [&](const std::uint32_t* f, std::size_t n) {
        for (std::size_t k = 1; k + 1 < n; ++k)
            tri(glm::dvec3(m.positions[f[0]]), glm::dvec3(m.positions[f[k]]),
                glm::dvec3(m.positions[f[k + 1]]));
    });
    return v;
}

inline double quadShare(const FusedMesh& m) {
    return m.faceCount() == 0 ? 0.0 : static_cast<double>(m.quadCount()) / static_cast<double>(m.faceCount());
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
inline glm::vec3 closestOnTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = 1.0f / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// Triangles binned in a uniform grid of cubes of side `cell`, for "the nearest triangle within r".
class TriangleGrid {
public:
    TriangleGrid(std::vector<glm::vec3> points, std::vector<std::uint32_t> triangles, float cell)
        : points_(std::move(points)), triangles_(std::move(triangles)), cell_(cell) {
        for (std::uint32_t t = 0; t * 3 + 2 < triangles_.size(); ++t) {
            glm::vec3 lo = points_[triangles_[3 * t]], hi = lo;
            for (int k = 1; k < 3; ++k) {
                lo = glm::min(lo, points_[triangles_[3 * t + k]]);
                hi = glm::max(hi, points_[triangles_[3 * t + k]]);
            }
            const glm::ivec3 a = cellOf(lo), b = cellOf(hi);
            for (int z = a.z; z <= b.z; ++z)
                for (int y = a.y; y <= b.y; ++y)
                    for (int x = a.x; x <= b.x; ++x) cells_[key({x, y, z})].push_back(t);
        }
    }
    // The distance to the nearest triangle within `radius` (infinity when none), and which it is.
    [[nodiscard]] float distance(glm::vec3 p, float radius, std::uint32_t* which = nullptr) const {
        float best = std::numeric_limits<float>::infinity();
        const glm::ivec3 a = cellOf(p - radius), b = cellOf(p + radius);
        for (int z = a.z; z <= b.z; ++z)
            for (int y = a.y; y <= b.y; ++y)
                for (int x = a.x; x <= b.x; ++x) {
                    auto it = cells_.find(key({x, y, z}));
                    if (it == cells_.end()) continue;
                    for (const std::uint32_t t : it->second) {
                        const glm::vec3 q =
                            closestOnTriangle(p, points_[triangles_[3 * t]], points_[triangles_[3 * t + 1]],
                                              points_[triangles_[3 * t + 2]]);
                        const float d = glm::length(q - p);
                        if (d < best) {
                            best = d;
                            if (which) *which = t;
                        }
                    }
                }
        return best;
    }
    [[nodiscard]] std::uint32_t corner(std::uint32_t triangle) const { return triangles_[3 * triangle]; }

private:
    [[nodiscard]] glm::ivec3 cellOf(glm::vec3 p) const { return glm::ivec3(glm::floor(p / cell_)); }
    static std::uint64_t key(glm::ivec3 c) {
        return (std::uint64_t(std::uint32_t(c.x + (1 << 20))) << 42) |
               (std::uint64_t(std::uint32_t(c.y + (1 << 20))) << 21) |
               std::uint64_t(std::uint32_t(c.z + (1 << 20)));
    }
    std::vector<glm::vec3> points_;
    std::vector<std::uint32_t> triangles_;
    float cell_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

// The fused mesh's triangles (quads split) for a TriangleGrid.
inline std::vector<std::uint32_t> fusedTriangles(const FusedMesh& m) {
    std::vector<std::uint32_t> out;
    forEachFace(m, [&](const std::uint32_t* f, std::size_t n) {
        for (std::size_t k = 1; k + 1 < n; ++k) out.insert(out.end(), {f[0], f[k], f[k + 1]});
    });
    return out;
}

}  // namespace sf::test
