// sketchform/geometry/function.hpp: user-drawn piecewise-linear functions y = f(x), such as the lathe's
// y- and z-offset functions and drawn easing curves.
//
// A stroke drawn by hand wanders: it can move backwards in x. The rule, applied by create():
//   1. If the stroke ends to the left of where it starts, it was drawn right-to-left: it is reversed.
//   2. Walking from the start, a point is kept only if its x is greater than the largest x kept so far
//      (by at least 1e-6 units). Backtracking is ignored until the pen passes the furthest x reached,
//      so a loop or hook in the stroke never makes f multi-valued.
// Outside the drawn range f is extended flat: f(x) = f(x_first) for x < x_first, f(x_last) beyond.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>

#include <glm/vec2.hpp>

#include <vector>

namespace sf {

class PiecewiseFunction {
public:
    // Builds f from a stroke (canvas units). Fails on fewer than 2 points, non-finite or absurd
    // coordinates, or when fewer than 2 points survive the monotonic rule (a stroke with no x extent).
    [[nodiscard]] static Result<PiecewiseFunction> create(const Polyline& stroke);

    // f(x): linear between kept points, flat outside. O(log n).
    [[nodiscard]] float evaluate(float x) const;

    // f'(x), continuous: each kept point gets the mean of its neighbouring segments' slopes and slopes
    // are interpolated linearly between points. A raw piecewise-linear slope jumps at every vertex,
    // which would make the lean rotation of successive lathe rings jerk. 0 outside the drawn range.
    [[nodiscard]] float slope(float x) const;

    [[nodiscard]] const std::vector<glm::vec2>& points() const { return points_; }
    [[nodiscard]] float minX() const { return points_.front().x; }
    [[nodiscard]] float maxX() const { return points_.back().x; }

private:
    std::size_t segmentAt(float x) const;  // index i with points_[i].x <= x < points_[i+1].x, clamped

    std::vector<glm::vec2> points_;  // strictly increasing x, >= 2 points
    std::vector<float> vertexSlopes_;
};

}  // namespace sf
