#include <sketchform/geometry/segment_bvh.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf {

namespace {

constexpr std::uint32_t kLeafSize = 4;

float cross(glm::vec2 a, glm::vec2 b) {
    return a.x * b.y - a.y * b.x;
}

// Ray (o + s d) against segment ab. Returns s in [0, maxS] or a negative value for no hit.
float intersect(glm::vec2 o, glm::vec2 d, glm::vec2 a, glm::vec2 b, float maxS) {
    const glm::vec2 e = b - a;
    const float denom = cross(d, e);
    // Parallel rays never hit: a ray sliding along a segment has no single crossing point.
    if (std::abs(denom) <= 1e-12f * glm::length(e)) return -1.0f;
    const glm::vec2 ao = a - o;
    const float s = cross(ao, e) / denom;
    const float u = cross(ao, d) / denom;
    // u has a tiny tolerance so a ray through a shared vertex hits one of the two segments.
    constexpr float kEps = 1e-6f;
    if (s < 0.0f || s > maxS || u < -kEps || u > 1.0f + kEps) return -1.0f;
    return s;
}

// Slab test of the ray against a box; returns the entry distance or a negative value for a miss.
inline float enterBox(glm::vec2 o, glm::vec2 invD, glm::vec2 lo, glm::vec2 hi, float maxS) {
    const glm::vec2 t0 = (lo - o) * invD;
    const glm::vec2 t1 = (hi - o) * invD;
    const glm::vec2 tmin = glm::min(t0, t1);
    const glm::vec2 tmax = glm::max(t0, t1);
    const float enter = std::max(std::max(tmin.x, tmin.y), 0.0f);
    const float exit = std::min(std::min(tmax.x, tmax.y), maxS);
    return enter <= exit ? enter : -1.0f;
}

// The line o + s d against segment ab: s of the crossing (any sign), or NaN for none.
inline float intersectLine(glm::vec2 o, glm::vec2 d, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 e = b - a;
    const float denom = cross(d, e);
    if (std::abs(denom) <= 1e-12f * glm::length(e)) return std::numeric_limits<float>::quiet_NaN();
    const glm::vec2 ao = a - o;
    const float u = cross(ao, d) / denom;
    constexpr float kEps = 1e-6f;
    if (u < -kEps || u > 1.0f + kEps) return std::numeric_limits<float>::quiet_NaN();
    return cross(ao, e) / denom;
}

// The parameter interval [enter, exit] over which the line o + s d is inside a box (any sign of s),
// clipped to [-maxBack, maxForward]; empty (enter > exit) for a miss.
inline bool lineOverlapsBox(glm::vec2 o, glm::vec2 invD, glm::vec2 lo, glm::vec2 hi, float maxBack,
                            float maxForward) {
    const glm::vec2 t0 = (lo - o) * invD;
    const glm::vec2 t1 = (hi - o) * invD;
    const glm::vec2 tmin = glm::min(t0, t1);
    const glm::vec2 tmax = glm::max(t0, t1);
    const float enter = std::max(std::max(tmin.x, tmin.y), -maxBack);
    const float exit = std::min(std::min(tmax.x, tmax.y), maxForward);
    return enter <= exit;
}

}  // namespace

SegmentBvh::SegmentBvh(const Polyline& line) {
    const std::size_t count = sf::segmentCount(line);
    segments_.reserve(count);
    const std::size_t n = line.size();
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec2 a = line.points[i];
        const glm::vec2 b = line.points[(i + 1) % n];
        if (a != b) segments_.push_back({a, b, static_cast<std::uint32_t>(i)});
    }
    if (segments_.empty()) return;
    nodes_.reserve(2 * segments_.size() / kLeafSize + 2);
    nodes_.emplace_back();
    build(0, 0, static_cast<std::uint32_t>(segments_.size()));
}

// Fills node `node` for segments [first, first + count). Children are allocated as an adjacent pair so
// an inner node needs only the left child's index. Indices, not references: nodes_ grows while building.
void SegmentBvh::build(std::uint32_t node, std::uint32_t first, std::uint32_t count) {
    glm::vec2 lo(3.0e38f), hi(-3.0e38f);
    for (std::uint32_t i = first; i < first + count; ++i) {
        lo = glm::min(lo, glm::min(segments_[i].a, segments_[i].b));
        hi = glm::max(hi, glm::max(segments_[i].a, segments_[i].b));
    }
    nodes_[node].lo = lo;
    nodes_[node].hi = hi;
    if (count <= kLeafSize) {
        nodes_[node].first = first;
        nodes_[node].count = count;
        return;
    }
    const int axis = (hi.x - lo.x) >= (hi.y - lo.y) ? 0 : 1;
    const std::uint32_t half = count / 2;
    auto begin = segments_.begin() + first;
    std::nth_element(begin, begin + half, begin + count, [axis](const Segment& s, const Segment& t) {
        return (s.a[axis] + s.b[axis]) < (t.a[axis] + t.b[axis]);
    });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_[node].first = left;
    nodes_[node].count = 0;
    nodes_.resize(nodes_.size() + 2);
    build(left, first, half);
    build(left + 1, first + half, count - half);
}

std::optional<RayHit> SegmentBvh::raycast(glm::vec2 origin, glm::vec2 direction, float maxDistance) const {
    if (nodes_.empty()) return std::nullopt;
    // An axis-parallel ray would give 1/0 = inf and, for an origin on a slab plane, 0 * inf = NaN,
    // which poisons the min/max of the slab test. A huge finite reciprocal gives the same answer
    // without the NaN.
    auto reciprocal = [](float d) { return std::abs(d) > 1e-30f ? 1.0f / d : std::copysign(1e30f, d); };
    const glm::vec2 invD(reciprocal(direction.x), reciprocal(direction.y));
    float best = maxDistance;
    std::uint32_t bestSegment = 0;
    bool found = false;
    // Each stack entry carries the distance at which the ray enters its box, so a node is tested once
    // (when its parent pushes it) and skipped on pop if a nearer hit was found since.
    struct Pending {
        std::uint32_t node;
        float enter;
    };
    Pending stack[64];
    std::uint32_t top = 0;
    const float rootEnter = enterBox(origin, invD, nodes_[0].lo, nodes_[0].hi, best);
    if (rootEnter < 0.0f) return std::nullopt;
    stack[top++] = {0, rootEnter};
    while (top > 0) {
        const Pending p = stack[--top];
        if (p.enter > best) continue;
        const Node& n = nodes_[p.node];
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                const float s = intersect(origin, direction, segments_[i].a, segments_[i].b, best);
                if (s >= 0.0f && (!found || s < best)) {
                    best = s;
                    bestSegment = segments_[i].index;
                    found = true;
                }
            }
            continue;
        }
        // Visit the nearer child first so `best` shrinks early and prunes the other. Depth is at most
        // log2(n / kLeafSize) + 1, far below 64 for any curve kMaxCurvePoints allows.
        const std::uint32_t left = n.first, right = n.first + 1;
        const float dl = enterBox(origin, invD, nodes_[left].lo, nodes_[left].hi, best);
        const float dr = enterBox(origin, invD, nodes_[right].lo, nodes_[right].hi, best);
        if (dl >= 0.0f && dr >= 0.0f) {
            const bool leftFirst = dl <= dr;
            stack[top++] = leftFirst ? Pending{right, dr} : Pending{left, dl};
            stack[top++] = leftFirst ? Pending{left, dl} : Pending{right, dr};
        } else if (dl >= 0.0f) {
            stack[top++] = {left, dl};
        } else if (dr >= 0.0f) {
            stack[top++] = {right, dr};
        }
    }
    if (!found) return std::nullopt;
    return RayHit{best, origin + direction * best, bestSegment};
}

SegmentBvh::LineHits SegmentBvh::linecast(glm::vec2 origin, glm::vec2 direction) const {
    LineHits hits;
    if (nodes_.empty()) return hits;
    auto reciprocal = [](float d) { return std::abs(d) > 1e-30f ? 1.0f / d : std::copysign(1e30f, d); };
    const glm::vec2 invD(reciprocal(direction.x), reciprocal(direction.y));
    float bestForward = 3.0e38f, bestBack = 3.0e38f;
    std::uint32_t forwardSegment = 0, backSegment = 0;
    bool foundForward = false, foundBack = false;
    std::uint32_t stack[64];
    std::uint32_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (!lineOverlapsBox(origin, invD, n.lo, n.hi, bestBack, bestForward)) continue;
        if (n.count == 0) {
            stack[top++] = n.first + 1;
            stack[top++] = n.first;
            continue;
        }
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
            const float s = intersectLine(origin, direction, segments_[i].a, segments_[i].b);
            if (s >= 0.0f && (!foundForward || s < bestForward)) {
                bestForward = s;
                forwardSegment = segments_[i].index;
                foundForward = true;
            }
            if (s <= 0.0f && (!foundBack || -s < bestBack)) {
                bestBack = -s;
                backSegment = segments_[i].index;
                foundBack = true;
            }
        }
    }
    if (foundForward) hits.forward = RayHit{bestForward, origin + direction * bestForward, forwardSegment};
    if (foundBack) hits.backward = RayHit{bestBack, origin - direction * bestBack, backSegment};
    return hits;
}

std::optional<RayHit> SegmentBvh::raycastBruteForce(glm::vec2 origin, glm::vec2 direction,
                                                    float maxDistance) const {
    float best = maxDistance;
    std::uint32_t bestSegment = 0;
    bool found = false;
    for (const Segment& seg : segments_) {
        const float s = intersect(origin, direction, seg.a, seg.b, best);
        if (s >= 0.0f && (!found || s < best || (s == best && seg.index < bestSegment))) {
            best = s;
            bestSegment = seg.index;
            found = true;
        }
    }
    if (!found) return std::nullopt;
    return RayHit{best, origin + direction * best, bestSegment};
}

}  // namespace sf
