// Screen detail's error tables (generate/rings.hpp, detailErrors), measured on a full-detail ring pass.
#include <sketchform/generate/rings.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sf {
namespace {

// The distance from p to the segment ab.
float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + ab * t));
}

// A ring's frame: its points are centre + axisA s.x + axisB s.y for section points s in the unit disc.
struct Frame {
    glm::vec3 centre, a, b;
};

Frame lerp(const Frame& p, const Frame& q, float t) {
    return {p.centre + (q.centre - p.centre) * t, p.a + (q.a - p.a) * t, p.b + (q.b - p.b) * t};
}

// The frame of the ring at proportion u, interpolated between the full rings around it.
Frame frameAt(const std::vector<RingFrame>& rings, const std::vector<Frame>& frames, float u) {
    const auto it = std::lower_bound(rings.begin(), rings.end(), u,
                                     [](const RingFrame& r, float value) { return r.u < value; });
    const std::size_t b =
        std::min<std::size_t>(static_cast<std::size_t>(it - rings.begin()), rings.size() - 1);
    const std::size_t a = b == 0 ? 0 : b - 1;
    const float span = rings[b].u - rings[a].u;
    return lerp(frames[a], frames[b], span > 0.0f ? std::clamp((u - rings[a].u) / span, 0.0f, 1.0f) : 0.0f);
}

}  // namespace

DetailErrors detailErrors(const RingSet& set) {
    DetailErrors errors;
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    const std::size_t rings = set.rings.size();
    const std::uint32_t n = set.sections.pointsPerRing;
    if (rings < 2 || n < kMinPointsPerRing || set.sections.count() == 0) {
        for (int level = 1; level <= kMaxScreenDetailLevel; ++level)
            errors.along[level] = errors.around[level] = kInfinity;
        return errors;
    }

    // Along. Every point of a ring moves by e_c + e_A s.x + e_B s.y when its frame moves by (e_c, e_A,
    // e_B), and |s| <= 1, so |e_c| + sigma bounds it, sigma the larger singular value of [e_A e_B]: the
    // square root of the larger eigenvalue of their 2x2 Gram matrix. Exact for a circle whose radius
    // changes (sigma is the change), measured on the frames with no point expanded.
    std::vector<Frame> frames(rings);
    float radius = 0.0f;
    for (std::size_t i = 0; i < rings; ++i) {
        const RingFrame& ring = set.rings[i];
        frames[i] = {ring.centre, ring.axisA, ring.axisB};
        radius = std::max({radius, glm::length(ring.axisA), glm::length(ring.axisB)});
    }
    const float u0 = set.rings.front().u, u1 = set.rings.back().u;
    for (int level = 1; level <= kMaxScreenDetailLevel; ++level) {
        const double spans = std::round(static_cast<double>(rings - 1) / static_cast<double>(1 << level));
        const auto coarse = static_cast<std::size_t>(spans) + 1;
        if (coarse < (set.wrap ? 4u : 2u) || !(u1 > u0)) {
            errors.along[level] = kInfinity;
            continue;
        }
        // Coarse segment k spans u in [uk, uk1]; the full rings inside it, in order.
        float worst = 0.0f;
        std::size_t i = 0;
        for (std::size_t k = 0; k + 1 < coarse; ++k) {
            const float uk = u0 + (u1 - u0) * static_cast<float>(k) / static_cast<float>(coarse - 1);
            const float uk1 =
                k + 2 == coarse ? u1
                                : u0 + (u1 - u0) * static_cast<float>(k + 1) / static_cast<float>(coarse - 1);
            const Frame lo = frameAt(set.rings, frames, uk), hi = frameAt(set.rings, frames, uk1);
            const float inverse = uk1 > uk ? 1.0f / (uk1 - uk) : 0.0f;
            for (; i < rings && (set.rings[i].u <= uk1 || k + 2 == coarse); ++i) {
                const Frame at = lerp(lo, hi, std::clamp((set.rings[i].u - uk) * inverse, 0.0f, 1.0f));
                const glm::vec3 c = frames[i].centre - at.centre, a = frames[i].a - at.a,
                                b = frames[i].b - at.b;
                const float p = glm::dot(a, a), q = glm::dot(b, b), r = glm::dot(a, b);
                const float half = 0.5f * (p - q);
                const float largest = 0.5f * (p + q) + std::sqrt(half * half + r * r);
                worst = std::max(worst, std::sqrt(glm::dot(c, c)) + std::sqrt(std::max(largest, 0.0f)));
            }
        }
        errors.along[level] = std::max(worst, errors.along[level - 1]);
    }

    // Around: each section's subsampled polygon against its full one, at the largest radius.
    for (int level = 1; level <= kMaxScreenDetailLevel; ++level) {
        const std::uint32_t kept = std::max<std::uint32_t>(n >> level, kMinPointsPerRing);
        float worst = 0.0f;
        for (std::uint32_t s = 0; s < set.sections.count(); ++s) {
            const glm::vec2* shape = set.sections.points.data() + static_cast<std::size_t>(s) * n;
            for (std::uint32_t k = 0; k < kept; ++k) {
                const std::uint32_t a = static_cast<std::uint32_t>(std::uint64_t{k} * n / kept);
                const std::uint32_t b =
                    static_cast<std::uint32_t>(std::uint64_t{k + 1} * n / kept);  // n: wraps to 0
                for (std::uint32_t j = a + 1; j < b; ++j) {
                    worst = std::max(worst, segmentDistance(shape[j], shape[a], shape[b % n]));
                }
            }
        }
        errors.around[level] = std::max(worst * radius, errors.around[level - 1]);
    }
    return errors;
}

}  // namespace sf
