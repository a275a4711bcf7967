#include <sketchform/geometry/function.hpp>

#include <algorithm>
#include <cmath>

namespace sf {

Result<PiecewiseFunction> PiecewiseFunction::create(const Polyline& stroke) {
    if (Result<void> valid = validateCurve(stroke, "function stroke"); !valid) return valid.error();

    std::vector<glm::vec2> input = stroke.points;
    if (input.back().x < input.front().x) std::reverse(input.begin(), input.end());

    // Keep only points that advance past the furthest x so far: see the rule in function.hpp.
    constexpr float kMinAdvance = 1e-6f;
    PiecewiseFunction f;
    f.points_.reserve(input.size());
    f.points_.push_back(input.front());
    for (std::size_t i = 1; i < input.size(); ++i) {
        if (input[i].x > f.points_.back().x + kMinAdvance) f.points_.push_back(input[i]);
    }
    if (f.points_.size() < 2) {
        return fail("function stroke has no extent in x: draw it from left to right");
    }

    const std::size_t n = f.points_.size();
    std::vector<float> segmentSlopes(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const glm::vec2 d = f.points_[i + 1] - f.points_[i];
        segmentSlopes[i] = d.y / d.x;
    }
    f.vertexSlopes_.resize(n);
    f.vertexSlopes_[0] = segmentSlopes[0];
    f.vertexSlopes_[n - 1] = segmentSlopes[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) {
        f.vertexSlopes_[i] = 0.5f * (segmentSlopes[i - 1] + segmentSlopes[i]);
    }
    return f;
}

std::size_t PiecewiseFunction::segmentAt(float x) const {
    auto it = std::upper_bound(points_.begin(), points_.end(), x,
                               [](float value, const glm::vec2& p) { return value < p.x; });
    const std::size_t hi = static_cast<std::size_t>(it - points_.begin());
    return std::clamp<std::size_t>(hi, 1, points_.size() - 1) - 1;
}

float PiecewiseFunction::evaluate(float x) const {
    if (!(x > points_.front().x)) return points_.front().y;  // also catches NaN
    if (x >= points_.back().x) return points_.back().y;
    const std::size_t i = segmentAt(x);
    const glm::vec2 a = points_[i];
    const glm::vec2 b = points_[i + 1];
    return a.y + (b.y - a.y) * ((x - a.x) / (b.x - a.x));
}

float PiecewiseFunction::slope(float x) const {
    if (!(x >= points_.front().x) || x > points_.back().x) return 0.0f;
    const std::size_t i = segmentAt(x);
    const float f = std::clamp((x - points_[i].x) / (points_[i + 1].x - points_[i].x), 0.0f, 1.0f);
    return vertexSlopes_[i] + (vertexSlopes_[i + 1] - vertexSlopes_[i]) * f;
}

}  // namespace sf
