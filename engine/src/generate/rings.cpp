#include <sketchform/generate/rings.hpp>
#include <sketchform/generate/topology.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace sf {

void appendCircleSection(SectionTable& table) {
    const std::uint32_t n = table.pointsPerRing;
    for (std::uint32_t j = 0; j < n; ++j) {
        const double angle = 2.0 * glm::pi<double>() * j / n;
        table.points.emplace_back(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
    }
}

Result<void> appendDrawnSection(SectionTable& table, const Polyline& shape) {
    if (!shape.closed) return fail("cross section is not a closed curve");
    if (Result<void> valid = validateCurve(shape, "cross section", 3); !valid) return valid;
    const double area = std::abs(signedArea(shape));
    const double length = arcLength(shape);
    // A section with (almost) no area is a scribble, not a shape: rings would collapse to a line.
    if (!(area > 1e-6 * length * length)) return fail("cross section encloses no area");

    const Polyline canonical = canonicalizeClosed(shape);
    const Polyline sampled = resampleToCount(canonical, table.pointsPerRing);
    const glm::vec2 c = centroid(canonical);
    float radius = 0.0f;
    for (const glm::vec2& p : sampled.points) radius = std::max(radius, glm::distance(p, c));
    for (const glm::vec2& p : sampled.points) table.points.push_back((p - c) / radius);
    return {};
}

void assignSections(RingFrame& ring, const std::vector<float>& positions, std::uint32_t firstKey) {
    const auto count = static_cast<std::uint32_t>(positions.size());
    if (count == 0) return;
    const float u = ring.u;
    if (count == 1 || !(u > positions.front())) {
        ring.sectionA = ring.sectionB = firstKey;
        ring.sectionBlend = 0.0f;
        return;
    }
    if (u >= positions.back()) {
        ring.sectionA = ring.sectionB = firstKey + count - 1;
        ring.sectionBlend = 0.0f;
        return;
    }
    const auto hi = static_cast<std::uint32_t>(std::upper_bound(positions.begin(), positions.end(), u) -
                                               positions.begin());
    const std::uint32_t lo = hi - 1;
    const float span = positions[hi] - positions[lo];
    ring.sectionA = firstKey + lo;
    ring.sectionB = firstKey + hi;
    ring.sectionBlend = span > 0.0f ? (u - positions[lo]) / span : 1.0f;
}

namespace {

// Unit normal where the grid gives none: a ring collapsed to a point (a lathe profile touching the axis,
// a sweep's tip) has no extent around, so its vertices take the direction away from the body: back along
// the advance direction at the first ring, forward at the last. A collapse in the middle (a profile
// crossing the axis) has no outward direction at all; it gets the advance direction, and shading there
// is a pinch either way.
glm::vec3 collapsedNormal(const RingSet& set, std::size_t ring) {
    const glm::vec3 t = set.rings[ring].tangent;
    return ring == 0 ? -t : t;
}

float cross2(glm::vec2 a, glm::vec2 b) {
    return a.x * b.y - a.y * b.x;
}

// Appends triangles covering the polygon shape[order[0]], shape[order[1]], ... with the loop's own
// orientation, as vertex indices base + order[k]. Convex loops (every circle, most drawn sections) are
// fans; others are ear-clipped, O(n^2), which for one cap of at most kMaxPointsPerRing points is cheap
// next to the rings.
void triangulatePolygon(const std::vector<glm::vec2>& shape, const std::vector<std::uint32_t>& order,
                        std::uint32_t base, std::vector<std::uint32_t>& out) {
    const std::size_t n = order.size();
    double area = 0.0;
    for (std::size_t k = 0; k < n; ++k) area += cross2(shape[order[k]], shape[order[(k + 1) % n]]);
    const float orient = area >= 0.0 ? 1.0f : -1.0f;
    auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return orient * cross2(shape[b] - shape[a], shape[c] - shape[b]);
    };
    bool convex = true;
    for (std::size_t k = 0; k < n && convex; ++k) {
        convex = turn(order[k], order[(k + 1) % n], order[(k + 2) % n]) >= 0.0f;
    }
    if (convex) {
        for (std::size_t k = 1; k + 1 < n; ++k) {
            out.insert(out.end(), {base + order[0], base + order[k], base + order[k + 1]});
        }
        return;
    }
    std::vector<std::uint32_t> remaining = order;
    auto inside = [&](glm::vec2 p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const glm::vec2 pa = shape[a], pb = shape[b], pc = shape[c];
        return orient * cross2(pb - pa, p - pa) > 0.0f && orient * cross2(pc - pb, p - pb) > 0.0f &&
               orient * cross2(pa - pc, p - pc) > 0.0f;
    };
    while (remaining.size() > 3) {
        const std::size_t m = remaining.size();
        bool clipped = false;
        for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t a = remaining[(k + m - 1) % m], b = remaining[k], c = remaining[(k + 1) % m];
            if (turn(a, b, c) <= 0.0f) continue;
            bool ear = true;
            for (std::uint32_t v : remaining) {
                if (v != a && v != b && v != c && inside(shape[v], a, b, c)) {
                    ear = false;
                    break;
                }
            }
            if (!ear) continue;
            out.insert(out.end(), {base + a, base + b, base + c});
            remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
            break;
        }
        // A self-intersecting drawn section has no ears left at some point: finish with a fan so the cap
        // is still drawn (and still closed) rather than dropped.
        if (!clipped) break;
    }
    for (std::size_t k = 1; k + 1 < remaining.size(); ++k) {
        out.insert(out.end(), {base + remaining[0], base + remaining[k], base + remaining[k + 1]});
    }
}

void ringNormals(const RingSet& set, std::size_t i, const glm::vec3* positions, glm::vec3* normals) {
    const std::size_t n = set.sections.pointsPerRing;
    const std::size_t last = set.rings.size() - 1;
    const glm::vec3* prev = positions + (i == 0 ? 0 : i - 1) * n;
    const glm::vec3* next = positions + (i == last ? last : i + 1) * n;
    const glm::vec3* here = positions + i * n;
    glm::vec3* out = normals + i * n;
    const float sign = set.flipWinding ? -1.0f : 1.0f;
    // Central differences over the grid: the tangent across rings times the tangent around the ring.
    // Equivalent to averaging the four adjacent faces' normals, and every vertex is independent of the
    // others' results, so this loop is what the compute shader runs.
    auto normalAt = [&](std::size_t j, std::size_t jPrev, std::size_t jNext) {
        const glm::vec3 di = next[j] - prev[j];
        const glm::vec3 dj = here[jNext] - here[jPrev];
        const glm::vec3 c = glm::cross(di, dj) * sign;
        const float len2 = glm::dot(c, c);
        const float scale = glm::dot(di, di) * glm::dot(dj, dj);
        if (len2 > 1e-12f * scale && len2 > 1e-36f) {
            out[j] = c * (1.0f / std::sqrt(len2));
        } else {
            out[j] = collapsedNormal(set, i);
        }
    };
    normalAt(0, n - 1, 1);
    for (std::size_t j = 1; j + 1 < n; ++j) normalAt(j, j - 1, j + 1);
    normalAt(n - 1, n - 2, 0);
}

}  // namespace

void expandRings(const RingSet& set, Mesh& out) {
    const std::size_t ringCount = set.rings.size();
    const std::uint32_t n = set.sections.pointsPerRing;
    const std::size_t total = ringCount * n;
    // resize() keeps the capacity of a reused mesh, so steady-state regeneration does not allocate.
    out.positions.resize(total);
    out.normals.resize(total);
    out.uvs.resize(total);
    glm::vec3* positions = out.positions.data();
    glm::vec3* normals = out.normals.data();
    glm::vec2* uvs = out.uvs.data();
    const glm::vec2* sections = set.sections.points.data();
    const float invN = 1.0f / static_cast<float>(n);

    for (std::size_t i = 0; i < ringCount; ++i) {
        const RingFrame& r = set.rings[i];
        const glm::vec2* a = sections + static_cast<std::size_t>(r.sectionA) * n;
        const glm::vec2* b = sections + static_cast<std::size_t>(r.sectionB) * n;
        glm::vec3* p = positions + i * n;
        glm::vec2* uv = uvs + i * n;
        if (r.sectionA == r.sectionB || r.sectionBlend == 0.0f) {
            for (std::uint32_t j = 0; j < n; ++j) p[j] = r.centre + r.axisA * a[j].x + r.axisB * a[j].y;
        } else {
            const float t = r.sectionBlend;
            for (std::uint32_t j = 0; j < n; ++j) {
                const glm::vec2 s = a[j] + (b[j] - a[j]) * t;
                p[j] = r.centre + r.axisA * s.x + r.axisB * s.y;
            }
        }
        for (std::uint32_t j = 0; j < n; ++j) uv[j] = glm::vec2(r.u, static_cast<float>(j) * invN);
        // Normals lag one ring behind positions so the three rings they read are still in cache.
        if (i >= 1) ringNormals(set, i - 1, positions, normals);
    }
    ringNormals(set, ringCount - 1, positions, normals);

    out.topology =
        sharedTopology({static_cast<std::uint32_t>(ringCount), n, set.flipWinding, set.capStart, set.capEnd});
    out.capTriangles.clear();
    auto triangulateCap = [&](const std::vector<std::uint32_t>& loop, std::size_t ring) {
        if (loop.empty()) return;
        const RingFrame& r = set.rings[ring];
        // Triangulate in the section's own 2D coordinates: the ring is an affine image of them, so a
        // valid triangulation there is valid on the ring.
        std::vector<glm::vec2> shape(n);
        const glm::vec2* a = sections + static_cast<std::size_t>(r.sectionA) * n;
        const glm::vec2* b = sections + static_cast<std::size_t>(r.sectionB) * n;
        for (std::uint32_t j = 0; j < n; ++j) shape[j] = a[j] + (b[j] - a[j]) * r.sectionBlend;
        std::vector<std::uint32_t> order(n);  // shape indices in loop order
        for (std::uint32_t k = 0; k < n; ++k) order[k] = loop[k] - static_cast<std::uint32_t>(ring) * n;
        triangulatePolygon(shape, order, static_cast<std::uint32_t>(ring) * n, out.capTriangles);
    };
    triangulateCap(out.topology->capStartLoop, 0);
    triangulateCap(out.topology->capEndLoop, ringCount - 1);
}

}  // namespace sf
