#include <sketchform/generate/rings.hpp>
#include <sketchform/generate/topology.hpp>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace sf {

void appendCircleSection(SectionTable& table) {
    // Every regeneration of a plain component needs this table, and n double-precision sincos calls cost
    // as much as a small ring pass, so each n is computed once. The cache is bounded: after kMaxCached
    // distinct counts (a user dragging the points-per-ring slider through them) it starts over.
    constexpr std::size_t kMaxCached = 64;
    static std::mutex mutex;
    static std::unordered_map<std::uint32_t, std::shared_ptr<const std::vector<glm::vec2>>> cache;
    const std::uint32_t n = table.pointsPerRing;
    std::shared_ptr<const std::vector<glm::vec2>> circle;
    {
        std::lock_guard lock(mutex);
        if (auto it = cache.find(n); it != cache.end()) circle = it->second;
    }
    if (!circle) {
        auto points = std::make_shared<std::vector<glm::vec2>>(n);
        for (std::uint32_t j = 0; j < n; ++j) {
            const double angle = 2.0 * glm::pi<double>() * j / n;
            (*points)[j] =
                glm::vec2(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
        }
        circle = points;
        std::lock_guard lock(mutex);
        if (cache.size() >= kMaxCached) cache.clear();
        cache.emplace(n, circle);
    }
    table.points.insert(table.points.end(), circle->begin(), circle->end());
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

float radius2(const RingFrame& r) {
    return std::max(glm::dot(r.axisA, r.axisA), glm::dot(r.axisB, r.axisB));
}

}  // namespace

RingExtent ringExtent(const RingSet& set) {
    RingExtent e;
    if (set.rings.empty()) return e;
    e.lo = e.hi = set.rings.front().centre;
    for (const RingFrame& r : set.rings) {
        e.largest2 = std::max(e.largest2, radius2(r));
        e.lo = glm::min(e.lo, r.centre);
        e.hi = glm::max(e.hi, r.centre);
    }
    return e;
}

void markPoles(RingSet& set) {
    markPoles(set, ringExtent(set));
}

void markPoles(RingSet& set, const RingExtent& e) {
    set.poleStart = set.poleEnd = false;
    const std::size_t count = set.rings.size();
    if (set.wrap || count < 2) return;
    const float largest2 = e.largest2;
    const glm::vec3 lo = e.lo, hi = e.hi;
    // About the mesh's extent: the centres' box widened by the largest ring on both sides.
    const float extent = glm::length(hi - lo) + 2.0f * std::sqrt(largest2);
    const float limit = std::max(kPoleRadiusFraction * std::sqrt(largest2), kPoleExtentFraction * extent);
    const float limit2 = limit * limit;
    auto small = [&](std::size_t i) { return radius2(set.rings[i]) <= limit2; };
    // Every ring small: no surface to close with a pole (a profile lying on the axis).
    if (!(largest2 > 0.0f)) return;
    auto makePole = [&](std::size_t i) {
        set.rings[i].axisA = glm::vec3(0.0f);
        set.rings[i].axisB = glm::vec3(0.0f);
    };
    if (small(0) && !small(1)) {
        set.poleStart = true;
        set.capStart = false;
        makePole(0);
    }
    const std::size_t last = count - 1;
    if (small(last) && !small(last - 1) && (!set.poleStart || count >= 3)) {
        set.poleEnd = true;
        set.capEnd = false;
        makePole(last);
    }
}

namespace {

// The rings whose difference gives ring i's normal across rings: its neighbours, the ends clamped to
// themselves, except that a wrapped set (a closed profile, whose last ring repeats the first) wraps
// round past the repeated ring, so the first and last rings get the same normals.
std::size_t previousRing(const RingSet& set, std::size_t i) {
    const std::size_t count = set.rings.size();
    if (i == 0) return set.wrap && count >= 3 ? count - 2 : 0;
    return i - 1;
}

std::size_t nextRing(const RingSet& set, std::size_t i) {
    const std::size_t count = set.rings.size();
    if (i + 1 >= count) return set.wrap && count >= 3 ? 1 : count - 1;
    return i + 1;
}

// Unit normal where the grid gives none: a ring collapsed to a point (a lathe profile touching the axis,
// a sweep's tip) has no extent around, so its vertices take the direction away from the body: back along
// the advance direction at the first ring, forward at the last. A collapse in the middle (a profile
// crossing the axis) has no outward direction at all; it gets the advance direction, and shading there
// is a pinch either way.
// A wrapped set (a closed profile) has no first ring in this sense: its ring 0 and its repeated last
// ring are one ring, and both take the advance direction (the lathe gives them one tangent).
glm::vec3 collapsedNormal(const RingSet& set, std::size_t ring) {
    const glm::vec3 t = set.rings[ring].tangent;
    return ring == 0 && !(set.wrap && set.rings.size() >= 3) ? -t : t;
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
    // Every corner turns the same way: a fan. (The wrap-around corners apart, so the common loop has
    // no modulo: this runs for both caps of every capped component on every regeneration.)
    bool convex = n < 3 || (turn(order[n - 2], order[n - 1], order[0]) >= 0.0f &&
                            turn(order[n - 1], order[0], order[1]) >= 0.0f);
    for (std::size_t k = 0; k + 2 < n && convex; ++k)
        convex = turn(order[k], order[k + 1], order[k + 2]) >= 0.0f;
    if (convex) {
        const std::size_t at = out.size();
        out.resize(at + 3 * (n >= 2 ? n - 2 : 0));
        std::uint32_t* fan = out.data() + at;
        for (std::size_t k = 1; k + 1 < n; ++k, fan += 3) {
            fan[0] = base + order[0];
            fan[1] = base + order[k];
            fan[2] = base + order[k + 1];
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

// Built for AVX2 as well as the baseline where the compiler supports picking at load time: the loops
// below are the hot path of every regeneration, and 8-wide lanes nearly double them without asking
// users for -march=native builds. (Not under sanitizers, whose runtime dislikes ifunc resolvers.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SF_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SF_VECTOR_CLONES
#endif

// Below this squared length a cross product is rounding noise, not a direction: the ring has collapsed
// (its points coincide) or two rings coincide. Absolute, in model units to the fourth power; a ring of
// radius 1e-3 with 4096 points still gives ~1e-18.
constexpr float kCollapsedNormal2 = 1e-24f;

// One ring's positions as separate x, y, z arrays. The per-vertex loops read structure-of-arrays
// copies because the compiler cannot vectorize the stride-3 gathers of xyz triples, and these loops are
// the whole cost of a regeneration; the Mesh itself keeps xyz triples for upload and export.
struct RingSoa {
    float* x;
    float* y;
    float* z;
};

// Normals of points 1 .. n-2 of one ring from central differences over the grid: the tangent across
// rings (next - prev) crossed with the tangent around the ring (point j+1 - point j-1). This equals
// the average of the four adjacent faces' normals up to scale, and every vertex is independent of the
// others' results: it is the loop a compute shader runs. `out` is xyz triples. Returns how many
// vertices had a collapsed (near-zero) cross product, so the caller fixes those up outside this loop;
// an integer count, unlike a float minimum, vectorizes without -ffast-math.
SF_VECTOR_CLONES
int ringNormalsInterior(RingSoa prev, RingSoa here, RingSoa next, float* __restrict out, std::size_t n,
                        float sign) {
    int collapsed = 0;
    const float* __restrict px = prev.x;
    const float* __restrict py = prev.y;
    const float* __restrict pz = prev.z;
    const float* __restrict hx = here.x;
    const float* __restrict hy = here.y;
    const float* __restrict hz = here.z;
    const float* __restrict nx = next.x;
    const float* __restrict ny = next.y;
    const float* __restrict nz = next.z;
    for (std::size_t j = 1; j + 1 < n; ++j) {
        const float dix = nx[j] - px[j], diy = ny[j] - py[j], diz = nz[j] - pz[j];
        const float djx = hx[j + 1] - hx[j - 1], djy = hy[j + 1] - hy[j - 1], djz = hz[j + 1] - hz[j - 1];
        const float cx = (diy * djz - diz * djy) * sign;
        const float cy = (diz * djx - dix * djz) * sign;
        const float cz = (dix * djy - diy * djx) * sign;
        const float len2 = cx * cx + cy * cy + cz * cz;
        collapsed += len2 <= kCollapsedNormal2 ? 1 : 0;
        const float inv = 1.0f / std::sqrt(len2 + 1e-36f);
        out[3 * j] = cx * inv;
        out[3 * j + 1] = cy * inv;
        out[3 * j + 2] = cz * inv;
    }
    return collapsed;
}

void ringNormals(const RingSet& set, std::size_t i, RingSoa prev, RingSoa here, RingSoa next,
                 const glm::vec3* positions, glm::vec3* normals) {
    const std::size_t n = set.sections.pointsPerRing;
    glm::vec3* out = normals + i * n;
    const float sign = set.flipWinding ? -1.0f : 1.0f;
    int collapsed = ringNormalsInterior(prev, here, next, &out[0].x, n, sign);
    auto at = [](RingSoa r, std::size_t j) { return glm::vec3(r.x[j], r.y[j], r.z[j]); };
    auto normalAt = [&](std::size_t j, std::size_t jPrev, std::size_t jNext) {
        const glm::vec3 c = glm::cross(at(next, j) - at(prev, j), at(here, jNext) - at(here, jPrev)) * sign;
        const float len2 = glm::dot(c, c);
        collapsed += len2 <= kCollapsedNormal2 ? 1 : 0;
        out[j] = c * (1.0f / std::sqrt(len2 + 1e-36f));
    };
    normalAt(0, n - 1, 1);
    normalAt(n - 1, n - 2, 0);
    if (collapsed == 0) return;
    const glm::vec3* ring = positions + i * n;
    for (std::size_t j = 0; j < n; ++j) {
        const glm::vec3 c = glm::cross(at(next, j) - at(prev, j), ring[(j + 1) % n] - ring[(j + n - 1) % n]);
        if (glm::dot(c, c) <= kCollapsedNormal2) out[j] = collapsedNormal(set, i);
    }
}

// Normals of one coaxial circle ring (RingSet::coaxialCircles): with positions (x, r cos, r sin), the
// central differences are (dx, dr cos, dr sin) across rings and 2 r sin(2 pi / n) (0, -sin, cos) around,
// and their cross product is 2 r sin(2 pi / n) (dr, -dx cos, -dx sin): one length for the whole ring.
// So out = (a, b cos, b sin) with a = dr / L, b = -dx / L, L = |(dx, dr)|, signed for the winding.
SF_VECTOR_CLONES
void ringNormalsCoaxial(float a, float b, const float* __restrict cosines, const float* __restrict sines,
                        float* __restrict out, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) {
        out[3 * j] = a;
        out[3 * j + 1] = b * cosines[j];
        out[3 * j + 2] = b * sines[j];
    }
}

// `sinStep` is sin(2 pi / n), the same for every ring.
void ringNormalsCoaxialRing(const RingSet& set, std::size_t i, float sinStep, const float* cosines,
                            const float* sines, glm::vec3* normals) {
    const std::size_t n = set.sections.pointsPerRing;
    const RingFrame& prev = set.rings[previousRing(set, i)];
    const RingFrame& next = set.rings[nextRing(set, i)];
    const float dx = next.centre.x - prev.centre.x;
    const float dr = next.axisA.y - prev.axisA.y;
    const float length2 = dx * dx + dr * dr;
    // The general pass's collapse test on the same cross product, whose length is 2 r sin(2 pi / n) L.
    const float around = 2.0f * set.rings[i].axisA.y * sinStep;
    glm::vec3* out = normals + i * n;
    if (around * around * length2 <= kCollapsedNormal2) {
        std::fill(out, out + n, collapsedNormal(set, i));
        return;
    }
    const float inv = (set.flipWinding ? -1.0f : 1.0f) / std::sqrt(length2);
    ringNormalsCoaxial(dr * inv, -dx * inv, cosines, sines, &out[0].x, n);
}

// Points of one ring: centre + axisA * s.x + axisB * s.y, blending section shapes a and b (given as
// separate x and y arrays) by the ring's sectionBlend. Written both as xyz triples (the mesh) and
// into `soa` for the normals pass.
SF_VECTOR_CLONES
void ringPositions(const RingFrame& r, const float* __restrict sax, const float* __restrict say,
                   const float* __restrict sbx, const float* __restrict sby, float* __restrict out,
                   RingSoa soa, std::size_t n) {
    const float cx = r.centre.x, cy = r.centre.y, cz = r.centre.z;
    const float ax = r.axisA.x, ay = r.axisA.y, az = r.axisA.z;
    const float bx = r.axisB.x, by = r.axisB.y, bz = r.axisB.z;
    const float t = r.sectionBlend;
    float* __restrict xs = soa.x;
    float* __restrict ys = soa.y;
    float* __restrict zs = soa.z;
    for (std::size_t j = 0; j < n; ++j) {
        const float sx = sax[j] + (sbx[j] - sax[j]) * t;
        const float sy = say[j] + (sby[j] - say[j]) * t;
        const float px = cx + ax * sx + bx * sy;
        const float py = cy + ay * sx + by * sy;
        const float pz = cz + az * sx + bz * sy;
        xs[j] = px;
        ys[j] = py;
        zs[j] = pz;
        out[3 * j] = px;
        out[3 * j + 1] = py;
        out[3 * j + 2] = pz;
    }
}

// Points of one coaxial circle ring (RingSet::coaxialCircles): one section, no blend, and no
// structure-of-arrays copy, which only the general normals pass reads. Every byte this loop skips
// matters: regeneration of plain lathes is bound by the stores.
SF_VECTOR_CLONES
void ringPositionsCoaxial(const RingFrame& r, const float* __restrict sx, const float* __restrict sy,
                          float* __restrict out, std::size_t n) {
    const float cx = r.centre.x, cy = r.centre.y, cz = r.centre.z;
    const float ax = r.axisA.x, ay = r.axisA.y, az = r.axisA.z;
    const float bx = r.axisB.x, by = r.axisB.y, bz = r.axisB.z;
    for (std::size_t j = 0; j < n; ++j) {
        out[3 * j] = cx + ax * sx[j] + bx * sy[j];
        out[3 * j + 1] = cy + ay * sx[j] + by * sy[j];
        out[3 * j + 2] = cz + az * sx[j] + bz * sy[j];
    }
}

// UVs of one ring, (u, j / n) pairs, as out[k] = row[k] + uMask[k] * u over the 2n floats: one
// contiguous loop with no interleaving, which vectorizes where the (u, v) pair loop does not.
SF_VECTOR_CLONES
void ringUvs(float u, const float* __restrict row, const float* __restrict uMask, float* __restrict out,
             std::size_t twoN) {
    for (std::size_t k = 0; k < twoN; ++k) out[k] = row[k] + uMask[k] * u;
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

    // Scratch, per thread so parallel regeneration never shares it: the sections as x and y arrays,
    // and the last three rings' positions as x, y, z arrays (ring i lives in slot i % 3).
    thread_local std::vector<float> scratch;
    const std::size_t sectionFloats = set.sections.points.size();
    // Sections, three ring slots, a copy of ring 1 (a wrapped set's last ring needs it), two UV rows and
    // the UV mask.
    scratch.resize(2 * sectionFloats + 12 * static_cast<std::size_t>(n) + 6 * static_cast<std::size_t>(n));
    float* sectionX = scratch.data();
    float* sectionY = sectionX + sectionFloats;
    for (std::size_t k = 0; k < sectionFloats; ++k) {
        sectionX[k] = sections[k].x;
        sectionY[k] = sections[k].y;
    }
    float* slots = sectionY + sectionFloats;
    float* ringOne = slots + 9 * static_cast<std::size_t>(n);
    float* uvRow = ringOne + 3 * static_cast<std::size_t>(n);
    float* uvPoleRow = uvRow + 2 * static_cast<std::size_t>(n);
    float* uvMask = uvPoleRow + 2 * static_cast<std::size_t>(n);
    for (std::uint32_t j = 0; j < n; ++j) {
        uvRow[2 * j] = 0.0f;
        uvRow[2 * j + 1] = static_cast<float>(j) / static_cast<float>(n);
        // A pole's point j is the corner of fan triangle j only (mesh.hpp): the middle of its v span.
        uvPoleRow[2 * j] = 0.0f;
        uvPoleRow[2 * j + 1] = (static_cast<float>(j) + 0.5f) / static_cast<float>(n);
        uvMask[2 * j] = 1.0f;
        uvMask[2 * j + 1] = 0.0f;
    }
    auto slot = [&](std::size_t ring) {
        float* base = slots + (ring % 3) * 3 * n;
        return RingSoa{base, base + n, base + 2 * n};
    };

    const float sinStep = std::sin(2.0f * glm::pi<float>() / static_cast<float>(n));
    const bool wrap = set.wrap && ringCount >= 3;
    for (std::size_t i = 0; i < ringCount; ++i) {
        const RingFrame& r = set.rings[i];
        const std::size_t a = static_cast<std::size_t>(r.sectionA) * n;
        const std::size_t b = static_cast<std::size_t>(r.sectionB) * n;
        const bool pole = (set.poleStart && i == 0) || (set.poleEnd && i + 1 == ringCount);
        ringUvs(r.u, pole ? uvPoleRow : uvRow, uvMask, &uvs[i * n].x, 2 * static_cast<std::size_t>(n));
        if (set.coaxialCircles) {
            ringPositionsCoaxial(r, sectionX, sectionY, &positions[i * n].x, n);
            ringNormalsCoaxialRing(set, i, sinStep, sectionX, sectionY, normals);
            continue;
        }
        ringPositions(r, sectionX + a, sectionY + a, sectionX + b, sectionY + b, &positions[i * n].x, slot(i),
                      n);
        if (i == 1 && wrap) std::copy(slot(1).x, slot(1).x + 3 * static_cast<std::size_t>(n), ringOne);
        // Normals lag one ring behind positions: ring i-1 needs rings i-2 (or itself, at the start) and i.
        // A wrapped set's ring 0 waits for the end, where its previous ring (count - 2) is at hand.
        if (i >= 1 && !(wrap && i == 1)) {
            ringNormals(set, i - 1, slot(i == 1 ? 0 : i - 2), slot(i - 1), slot(i), positions, normals);
        }
    }
    if (!set.coaxialCircles) {
        const std::size_t last = ringCount - 1;
        if (wrap) {
            // The last ring repeats ring 0: both get (ring 1 - ring count-2) across.
            const RingSoa one{ringOne, ringOne + n, ringOne + 2 * n};
            ringNormals(set, last, slot(last - 1), slot(last), one, positions, normals);
            std::copy(normals + last * n, normals + ringCount * n, normals);
        } else {
            ringNormals(set, last, slot(last - 1), slot(last), slot(last), positions, normals);
        }
    }

    if (set.ringColours.size() == ringCount) {
        out.colours.resize(total);
        for (std::size_t i = 0; i < ringCount; ++i) {
            std::fill_n(out.colours.begin() + static_cast<std::ptrdiff_t>(i * n), n, set.ringColours[i]);
        }
    } else {
        out.colours.clear();
    }
    attachFaces(set, out);
}

void attachFaces(const RingSet& set, Mesh& out) {
    const std::size_t ringCount = set.rings.size();
    const std::uint32_t n = set.sections.pointsPerRing;
    const glm::vec2* sections = set.sections.points.data();
    out.topology = sharedTopology({static_cast<std::uint32_t>(ringCount), n, set.flipWinding, set.capStart,
                                   set.capEnd, set.poleStart, set.poleEnd, set.wrap && ringCount >= 3});
    out.capTriangles.clear();
    auto triangulateCap = [&](const std::vector<std::uint32_t>& loop, std::size_t ring) {
        if (loop.empty()) return;
        if (set.coaxialCircles) {
            // The cap is the circle section, a convex polygon: the fan triangulatePolygon would find,
            // without measuring the shape (what the GPU path's ring pass pays every frame).
            const std::size_t at = out.capTriangles.size();
            out.capTriangles.resize(at + 3 * (loop.size() - 2));
            std::uint32_t* fan = out.capTriangles.data() + at;
            for (std::size_t k = 1; k + 1 < loop.size(); ++k, fan += 3) {
                fan[0] = loop[0];
                fan[1] = loop[k];
                fan[2] = loop[k + 1];
            }
            return;
        }
        const RingFrame& r = set.rings[ring];
        // Triangulate in the section's own 2D coordinates: the ring is an affine image of them, so a
        // valid triangulation there is valid on the ring. Scratch per thread, as expandRings' is.
        thread_local std::vector<glm::vec2> shape;
        thread_local std::vector<std::uint32_t> order;
        shape.resize(n);
        order.resize(n);
        const glm::vec2* a = sections + static_cast<std::size_t>(r.sectionA) * n;
        const glm::vec2* b = sections + static_cast<std::size_t>(r.sectionB) * n;
        for (std::uint32_t j = 0; j < n; ++j) shape[j] = a[j] + (b[j] - a[j]) * r.sectionBlend;
        // `order`: shape indices in loop order.
        for (std::uint32_t k = 0; k < n; ++k) order[k] = loop[k] - static_cast<std::uint32_t>(ring) * n;
        triangulatePolygon(shape, order, static_cast<std::uint32_t>(ring) * n, out.capTriangles);
    };
    triangulateCap(out.topology->capStartLoop, 0);
    triangulateCap(out.topology->capEndLoop, ringCount - 1);
}

Bounds ringBounds(const RingSet& set) {
    // Point j of ring i is centre + axisA * s.x + axisB * s.y with |s| <= 1, so along each world axis k
    // it lies within sqrt(axisA[k]^2 + axisB[k]^2) of the centre (Cauchy-Schwarz): the ring's ellipse's
    // own extent, exact for a circle.
    Bounds b;
    for (const RingFrame& r : set.rings) {
        // Padded by a few float roundings of the points' own arithmetic, so the box holds every vertex.
        const glm::vec3 exact = glm::sqrt(r.axisA * r.axisA + r.axisB * r.axisB);
        const glm::vec3 reach = exact + 1e-5f * (exact + glm::abs(r.centre)) + glm::vec3(1e-30f);
        const glm::vec3 lo = r.centre - reach;
        const glm::vec3 hi = r.centre + reach;
        b.lo = b.empty ? lo : glm::min(b.lo, lo);
        b.hi = b.empty ? hi : glm::max(b.hi, hi);
        b.empty = false;
    }
    return b;
}

}  // namespace sf
