// The preview level of detail policy (render/detail.hpp). Pure functions: the state is the caller's.
#include <sketchform/render/detail.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sf {
namespace {

// The size level without hysteresis: 0 at or above the full-detail size, one more per halving, at most 3.
std::uint8_t plainSizeLevel(float pixels, float full) {
    if (pixels >= full) return 0;
    if (pixels >= full / 2) return 1;
    if (pixels >= full / 4) return 2;
    return static_cast<std::uint8_t>(kMaxDetailLevel);  // also NaN
}

}  // namespace

DetailPressure updatePressure(DetailPressure previous, float lastFrameMs, const DetailSettings& settings) {
    DetailPressure next = previous;
    if (lastFrameMs > settings.frameBudgetMs) {
        next.level = static_cast<std::uint8_t>(std::min<int>(next.level + 1, kMaxPressure));
        next.calmFrames = 0;
    } else if (!(lastFrameMs >= settings.frameBudgetMs * settings.relaxFraction)) {  // NaN is calm
        if (next.level == 0) {
            next.calmFrames = 0;
        } else if (++next.calmFrames >= std::max<std::uint32_t>(settings.relaxFrames, 1)) {
            --next.level;
            next.calmFrames = 0;
        }
    } else {
        next.calmFrames = 0;  // within budget but without room to go finer: hold
    }
    return next;
}

float projectedSize(const Bounds& worldBounds, const Camera& camera, glm::vec2 viewport) {
    if (worldBounds.empty) return 0.0f;
    const glm::vec3 centre = (worldBounds.lo + worldBounds.hi) * 0.5f;
    const float radius = glm::length(worldBounds.hi - worldBounds.lo) * 0.5f;
    const float halfTan = std::tan(camera.fovYDegrees * std::numbers::pi_v<float> / 360.0f);
    if (camera.projection == ProjectionKind::Orthographic) {
        const float viewHeight = 2.0f * camera.distance * halfTan;
        return 2.0f * radius / viewHeight * viewport.y;
    }
    const float depth = glm::dot(centre - camera.eye(), camera.forward());
    if (depth <= radius) return kHugeProjection;
    // The sphere's angular radius seen from the eye is asin(r / d); at a centre depth z (not distance d)
    // its screen radius is close to r / z in units of the half-height tan(fov / 2), which is exact at
    // the view's centre and a slight underestimate off it: good enough for a threshold with hysteresis.
    return radius / (depth * halfTan) * viewport.y;
}

std::uint8_t sizeLevel(float projectedPixels, std::uint8_t previous, const DetailSettings& settings) {
    const float full = settings.fullDetailPixels;
    if (previous > kMaxDetailLevel) return plainSizeLevel(projectedPixels, full);
    const float h = std::max(settings.hysteresis, 1.0f);
    // Finer only once s is past a finer threshold by h; coarser only once it is below one by h.
    const std::uint8_t finer = plainSizeLevel(projectedPixels / h, full);
    const std::uint8_t coarser = plainSizeLevel(projectedPixels * h, full);
    if (finer < previous) return finer;
    if (coarser > previous) return coarser;
    return previous;
}

float DetailChoice::factor() const {
    return detailFactor(level);
}

DetailChoice chooseDetail(const Bounds& worldBounds, const Camera& camera, glm::vec2 viewport,
                          const DetailFrame& frame, std::uint8_t previousSizeLevel,
                          const DetailSettings& settings) {
    DetailChoice choice;
    choice.sizeLevel = sizeLevel(projectedSize(worldBounds, camera, viewport), previousSizeLevel, settings);
    if (frame.finalQuality || frame.viewStill || frame.pressure.level == 0) return choice;
    const int level = int{choice.sizeLevel} + int{frame.pressure.level} - 1;
    choice.level = static_cast<std::uint8_t>(std::clamp(level, 0, kMaxDetailLevel));
    return choice;
}

float detailFactor(std::uint8_t level) {
    return 1.0f / static_cast<float>(1u << std::min<int>(level, kMaxDetailLevel));
}

float pixelsPerUnit(const Bounds& worldBounds, float worldScale, const Camera& camera, glm::vec2 viewport) {
    if (worldBounds.empty) return 0.0f;
    if (!(worldScale > 0.0f) || !std::isfinite(worldScale)) return kHugeProjection;
    const float halfTan = std::tan(camera.fovYDegrees * std::numbers::pi_v<float> / 360.0f);
    if (camera.projection == ProjectionKind::Orthographic) {
        return viewport.y / (2.0f * camera.distance * halfTan) * worldScale;
    }
    const glm::vec3 centre = (worldBounds.lo + worldBounds.hi) * 0.5f;
    const float radius = glm::length(worldBounds.hi - worldBounds.lo) * 0.5f;
    const float nearest = glm::dot(centre - camera.eye(), camera.forward()) - radius;
    if (!(nearest > camera.nearPlane())) return kHugeProjection;
    const float pixels = viewport.y / (2.0f * nearest * halfTan) * worldScale;
    return std::min(pixels, kHugeProjection);
}

namespace {

// The coarsest pair (along, around) whose errors add up to at most `limit` model units (the two
// directions' errors add on one point), fewest vertices first (the largest along + around; on a tie,
// the more even pair). An infinite entry is a level the component cannot be made at. {0, 0} always fits.
DetailLevel coarsestWithin(const DetailErrors& errors, float limit, const DetailLevel& ceiling) {
    DetailLevel best;
    for (int along = 0; along <= ceiling.along && along <= kMaxScreenDetailLevel; ++along) {
        if (!std::isfinite(errors.along[along]) || errors.along[along] > limit) break;
        for (int around = 0; around <= ceiling.around && around <= kMaxScreenDetailLevel; ++around) {
            const float sum = errors.along[along] + errors.around[around];
            if (!std::isfinite(sum) || sum > limit) break;
            const int total = along + around, bestTotal = best.along + best.around;
            if (total > bestTotal ||
                (total == bestTotal && std::abs(along - around) < std::abs(best.along - best.around))) {
                best.along = static_cast<std::uint8_t>(along);
                best.around = static_cast<std::uint8_t>(around);
            }
        }
    }
    return best;
}

}  // namespace

DetailLevel chooseScreenDetail(const DetailErrors& errors, float pixelsPerModelUnit,
                               const DetailLevel& previous, const ScreenDetailSettings& settings,
                               const DetailLevel& ceiling) {
    // Nothing on screen (0 pixels a unit) may be as coarse as the tables go; NaN or negative is full.
    if (!(pixelsPerModelUnit >= 0.0f) || !(settings.maxErrorPixels > 0.0f)) return DetailLevel{};
    const float limit = settings.maxErrorPixels / pixelsPerModelUnit;
    const DetailLevel fits = coarsestWithin(errors, limit, ceiling);
    // The previous level, while it still holds the bound (and is allowed), unless a coarser one has room
    // to spare: finer at once, coarser only past the hysteresis.
    const bool previousHolds = previous.along <= ceiling.along && previous.around <= ceiling.around &&
                               previous.along <= kMaxScreenDetailLevel &&
                               previous.around <= kMaxScreenDetailLevel &&
                               errors.along[previous.along] + errors.around[previous.around] <= limit;
    if (!previousHolds) return fits;
    const DetailLevel spare = coarsestWithin(errors, limit / std::max(settings.hysteresis, 1.0f), ceiling);
    DetailLevel chosen = spare.along + spare.around > previous.along + previous.around ? spare : previous;
    chosen.minPointsPerRing = kMinPointsPerRing;
    return chosen;
}

}  // namespace sf
