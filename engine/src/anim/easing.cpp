// Easing presets and drawn easing curves. See easing.hpp for the formulas and the contract.
#include <sketchform/anim/easing.hpp>
#include <sketchform/geometry/function.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sf {

namespace {

// The normalisation of easing.hpp, for a function that exists. Returns the rise f(x1) - f(x0) and the
// size the rise is compared with.
struct DrawnShape {
    float y0 = 0.0f;
    float rise = 0.0f;
    float size = 0.0f;
};

DrawnShape shapeOf(const PiecewiseFunction& f) {
    const auto& points = f.points();
    float lo = points.front().y, hi = points.front().y;
    for (const glm::vec2& p : points) {
        lo = std::min(lo, p.y);
        hi = std::max(hi, p.y);
    }
    return {points.front().y, points.back().y - points.front().y, std::max(f.maxX() - f.minX(), hi - lo)};
}

}  // namespace

const char* toString(EasingKind kind) {
    switch (kind) {
        case EasingKind::Linear:
            return "linear";
        case EasingKind::Sine:
            return "sine";
        case EasingKind::Elastic:
            return "elastic";
        case EasingKind::Stepped:
            return "stepped";
        case EasingKind::Drawn:
            return "drawn";
    }
    return "unknown";
}

Result<void> validateEasing(const Easing& easing) {
    switch (easing.kind) {
        case EasingKind::Linear:
        case EasingKind::Sine:
        case EasingKind::Elastic:
        case EasingKind::Stepped:
            return {};
        case EasingKind::Drawn:
            break;
        default:
            // Only a corrupt file or a bad cast gets here; say so rather than guess a kind.
            return fail("easing kind ", static_cast<int>(easing.kind),
                        " is unknown; use linear, sine, elastic, stepped or drawn");
    }
    if (easing.drawn.empty()) return fail("drawn easing has no curve: draw one from t = 0 to t = 1");
    Result<PiecewiseFunction> f = PiecewiseFunction::create(easing.drawn);
    if (!f) return fail("drawn easing: ", f.error().message);
    const DrawnShape shape = shapeOf(*f);
    if (!(std::abs(shape.rise) >= kMinDrawnEasingRise * shape.size)) {
        return fail(
            "drawn easing ends at the height it starts at, so it cannot be scaled to run from the "
            "first key to the second: end the curve higher (or lower) than its start");
    }
    return {};
}

float ease(const Easing& easing, float t) {
    // NaN fails both comparisons of a clamp; read it as the segment's start so a NaN never spreads.
    t = std::isnan(t) ? 0.0f : std::clamp(t, 0.0f, 1.0f);
    switch (easing.kind) {
        case EasingKind::Linear:
            return t;
        case EasingKind::Sine:
            return 0.5f - 0.5f * std::cos(std::numbers::pi_v<float> * t);
        case EasingKind::Elastic: {
            // The formula lands within 2^-10 of 1 at t = 1, not on it; the key must be reached exactly.
            if (t >= 1.0f) return 1.0f;
            constexpr float kPeriod = 2.0f * std::numbers::pi_v<float> / 3.0f;
            return std::exp2(-10.0f * t) * std::sin((10.0f * t - 0.75f) * kPeriod) + 1.0f;
        }
        case EasingKind::Stepped:
            return t >= 1.0f ? 1.0f : 0.0f;
        case EasingKind::Drawn: {
            Result<PiecewiseFunction> f = PiecewiseFunction::create(easing.drawn);
            if (!f) return t;
            const DrawnShape shape = shapeOf(*f);
            if (shape.rise == 0.0f) return t;
            // The ends are returned as they are: rounding in x0 + t * width must not move a key.
            if (t <= 0.0f) return 0.0f;
            if (t >= 1.0f) return 1.0f;
            const float x = f->minX() + t * (f->maxX() - f->minX());
            return (f->evaluate(x) - shape.y0) / shape.rise;
        }
    }
    return t;
}

}  // namespace sf
