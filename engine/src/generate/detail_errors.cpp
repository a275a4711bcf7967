// Screen detail's error tables (generate/rings.hpp, detailErrors), measured on a full-detail ring pass.
#include <sketchform/generate/rings.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace sf {
namespace {

constexpr int kSamplesAround = 8;  // points of each ring the along error is measured at

// Point j (of the set's pointsPerRing) of ring i, as expandRings places it.
glm::vec3 ringPoint(const RingSet& set, const RingFrame& ring, std::uint32_t j) {
    const std::uint32_t n = set.sections.pointsPerRing;
    const glm::vec2 a = set.sections.points[ring.sectionA * n + j];
    const glm::vec2 b = set.sections.points[ring.sectionB * n + j];
    const glm::vec2 s = a + (b - a) * ring.sectionBlend;
    return ring.centre + ring.axisA * s.x + ring.axisB * s.y;
}

// The distance from p to the segment ab.
float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + ab * t));
}

// The points of every sample direction of the ring at proportion u, interpolated between full rings.
void pointsAt(const RingSet& set, const std::vector<std::array<glm::vec3, kSamplesAround>>& points, float u,
              std::array<glm::vec3, kSamplesAround>& out) {
    const std::vector<RingFrame>& rings = set.rings;
    // The first full ring at or after u (u is non-decreasing along the set).
    const auto it = std::lower_bound(rings.begin(), rings.end(), u,
                                     [](const RingFrame& r, float value) { return r.u < value; });
    const std::size_t b =
        std::min<std::size_t>(static_cast<std::size_t>(it - rings.begin()), rings.size() - 1);
    const std::size_t a = b == 0 ? 0 : b - 1;
    const float span = rings[b].u - rings[a].u;
    const float t = span > 0.0f ? std::clamp((u - rings[a].u) / span, 0.0f, 1.0f) : 0.0f;
    for (int m = 0; m < kSamplesAround; ++m) out[m] = points[a][m] + (points[b][m] - points[a][m]) * t;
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

    // Along: the sample points of every full ring, then each level's coarse rings against them.
    std::vector<std::array<glm::vec3, kSamplesAround>> points(rings);
    float radius = 0.0f;
    for (std::size_t i = 0; i < rings; ++i) {
        const RingFrame& ring = set.rings[i];
        for (int m = 0; m < kSamplesAround; ++m) {
            points[i][m] = ringPoint(set, ring, static_cast<std::uint32_t>(m) * n / kSamplesAround);
        }
        radius = std::max({radius, glm::length(ring.axisA), glm::length(ring.axisB)});
    }
    const float u0 = set.rings.front().u, u1 = set.rings.back().u;
    std::array<glm::vec3, kSamplesAround> lo{}, hi{};
    for (int level = 1; level <= kMaxScreenDetailLevel; ++level) {
        const double spans = std::round(static_cast<double>(rings - 1) / static_cast<double>(1 << level));
        const auto coarse = static_cast<std::size_t>(spans) + 1;
        if (coarse < (set.wrap ? 4u : 2u) || !(u1 > u0)) {
            errors.along[level] = kInfinity;
            continue;
        }
        float worst = 0.0f;
        std::size_t segment = static_cast<std::size_t>(-1);
        for (std::size_t i = 0; i < rings; ++i) {
            const float u = set.rings[i].u;
            const double position = (u - u0) / (u1 - u0) * static_cast<double>(coarse - 1);
            const std::size_t k = std::min(static_cast<std::size_t>(std::max(position, 0.0)), coarse - 2);
            const float uk = u0 + (u1 - u0) * static_cast<float>(k) / static_cast<float>(coarse - 1);
            const float uk1 = u0 + (u1 - u0) * static_cast<float>(k + 1) / static_cast<float>(coarse - 1);
            if (k != segment) {
                pointsAt(set, points, uk, lo);
                pointsAt(set, points, uk1, hi);
                segment = k;
            }
            const float t = std::clamp((u - uk) / (uk1 - uk), 0.0f, 1.0f);
            for (int m = 0; m < kSamplesAround; ++m) {
                worst = std::max(worst, glm::length(points[i][m] - (lo[m] + (hi[m] - lo[m]) * t)));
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
