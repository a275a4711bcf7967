#include "app/stroke.hpp"

#include <glm/common.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace sf::editor {
namespace {

bool usable(glm::vec2 p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kMaxCoordinate &&
           std::abs(p.y) <= kMaxCoordinate;
}

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b, float* along = nullptr) {
    const glm::vec2 ab = b - a;
    const float lengthSquared = glm::dot(ab, ab);
    float t = lengthSquared > 0.0f ? glm::dot(p - a, ab) / lengthSquared : 0.0f;
    t = std::clamp(t, 0.0f, 1.0f);
    if (along) *along = t;
    return glm::length(p - (a + t * ab));
}

// Douglas-Peucker with an explicit stack: a stroke of a million samples must not recurse a million deep.
std::vector<glm::vec2> douglasPeucker(const std::vector<glm::vec2>& points, float tolerance) {
    const std::size_t n = points.size();
    if (n <= 2) return points;
    std::vector<char> keep(n, 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
    while (!stack.empty()) {
        const auto [first, last] = stack.back();
        stack.pop_back();
        float worst = -1.0f;
        std::size_t at = first;
        for (std::size_t i = first + 1; i < last; ++i) {
            const float d = distanceToSegment(points[i], points[first], points[last]);
            if (d > worst) {
                worst = d;
                at = i;
            }
        }
        if (worst > tolerance) {
            keep[at] = 1;
            if (at - first > 1) stack.emplace_back(first, at);
            if (last - at > 1) stack.emplace_back(at, last);
        }
    }
    std::vector<glm::vec2> out;
    for (std::size_t i = 0; i < n; ++i) {
        if (keep[i]) out.push_back(points[i]);
    }
    return out;
}

// Drops nearly straight points that Douglas-Peucker kept because they were far from a long chord, but
// which their immediate neighbours already describe. Both the angle and the distance must be small,
// so a gentle curve made of many small turns is not flattened.
std::vector<glm::vec2> dropStraightPoints(const std::vector<glm::vec2>& points, float tolerance,
                                          float angle) {
    if (points.size() <= 2 || angle <= 0.0f) return points;
    const float cosLimit = std::cos(angle * std::numbers::pi_v<float> / 180.0f);
    std::vector<glm::vec2> out{points.front()};
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        const glm::vec2 prev = out.back();
        const glm::vec2 here = points[i];
        const glm::vec2 next = points[i + 1];
        const glm::vec2 in = here - prev;
        const glm::vec2 outDir = next - here;
        const float lengths = glm::length(in) * glm::length(outDir);
        const bool straight = lengths > 0.0f && glm::dot(in, outDir) >= cosLimit * lengths;
        if (!(straight && distanceToSegment(here, prev, next) <= tolerance)) out.push_back(here);
    }
    out.push_back(points.back());
    return out;
}

void dropRepeats(std::vector<glm::vec2>& points) {
    points.erase(std::unique(points.begin(), points.end()), points.end());
}

std::vector<double> arcs(const Polyline& line) {
    return cumulativeLengths(line);
}

// The curve's vertices whose arc position lies strictly inside (from, to), walking forward; for a
// closed curve the walk wraps past the first point. Arc positions are those of cumulativeLengths.
std::vector<glm::vec2> verticesBetween(const Polyline& line, const std::vector<double>& arc, double from,
                                       double to) {
    std::vector<glm::vec2> out;
    const std::size_t n = line.points.size();
    if (!line.closed) {
        for (std::size_t i = 0; i < n; ++i) {
            if (arc[i] > from && arc[i] < to) out.push_back(line.points[i]);
        }
        return out;
    }
    const double total = arc[n];
    if (total <= 0.0) return out;
    auto forward = [total](double a, double b) {
        const double d = std::fmod(b - a, total);
        return d < 0.0 ? d + total : d;
    };
    const double span = forward(from, to);
    // Start at the first vertex after `from` and walk n vertices round the loop.
    std::size_t start = 0;
    while (start < n && arc[start] <= from) ++start;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (start + k) % n;
        const double d = forward(from, arc[i]);
        if (d > 0.0 && d < span) out.push_back(line.points[i]);
    }
    return out;
}

void append(std::vector<glm::vec2>& to, const std::vector<glm::vec2>& points) {
    to.insert(to.end(), points.begin(), points.end());
}

std::vector<glm::vec2> reversed(std::vector<glm::vec2> points) {
    std::reverse(points.begin(), points.end());
    return points;
}

}  // namespace

StrokeOptions StrokeOptions::forPixelSize(float canvasUnitsPerPixel) {
    StrokeOptions options;
    options.minSpacing = 1.5f * canvasUnitsPerPixel;
    options.tolerance = 0.5f * canvasUnitsPerPixel;
    return options;
}

Result<Polyline> cleanStroke(std::span<const StrokeSample> samples, const StrokeOptions& options) {
    if (!(std::isfinite(options.minSpacing) && options.minSpacing > 0.0f)) {
        return fail("stroke spacing must be a positive number, not ", options.minSpacing);
    }
    if (options.smoothingPasses < 0 || options.smoothingPasses > 16) {
        return fail("stroke smoothing passes must be 0 to 16, not ", options.smoothingPasses);
    }
    if (!(options.smoothingWeight >= 0.0f && options.smoothingWeight <= 1.0f)) {
        return fail("stroke smoothing weight must be between 0 and 1, not ", options.smoothingWeight);
    }
    if (!(std::isfinite(options.tolerance) && options.tolerance >= 0.0f)) {
        return fail("stroke tolerance must be zero or a positive number, not ", options.tolerance);
    }
    if (!(options.angleToleranceDegrees >= 0.0f && options.angleToleranceDegrees <= 90.0f)) {
        return fail("stroke angle tolerance must be 0 to 90 degrees, not ", options.angleToleranceDegrees);
    }
    if (samples.empty()) return fail("the stroke has no points; draw by dragging on the canvas");
    if (samples.size() > kMaxStrokeSamples) {
        return fail("the stroke has ", samples.size(), " samples, more than the limit of ",
                    kMaxStrokeSamples);
    }

    std::vector<glm::vec2> points;
    points.reserve(samples.size());
    double lastTime = -INFINITY;
    glm::vec2 lastUsable{0.0f};
    bool any = false;
    for (const StrokeSample& s : samples) {
        if (!usable(s.position) || !(s.time >= lastTime)) continue;
        lastTime = s.time;
        lastUsable = s.position;
        if (!any || glm::length(s.position - points.back()) >= options.minSpacing)
            points.push_back(s.position);
        any = true;
    }
    if (!any) return fail("the stroke has no usable points (every sample was NaN, infinite or out of range)");
    // End where the pen lifted: the last sample replaces a kept point that is too close to it.
    if (points.back() != lastUsable) {
        if (points.size() > 1) {
            points.back() = lastUsable;
        } else {
            points.push_back(lastUsable);
        }
    }
    dropRepeats(points);
    if (points.size() < 2 || glm::length(points.back() - points.front()) < options.minSpacing) {
        // A stroke that came back to where it started is fine (a loop), a click is not.
        float length = 0.0f;
        for (std::size_t i = 1; i < points.size(); ++i) length += glm::length(points[i] - points[i - 1]);
        if (points.size() < 2 || length < 2.0f * options.minSpacing) {
            return fail("the stroke is too short to use (a click, or shorter than ",
                        2.0f * options.minSpacing, " canvas units)");
        }
    }

    std::vector<glm::vec2> next(points.size());
    for (int pass = 0; pass < options.smoothingPasses && points.size() > 2; ++pass) {
        next.front() = points.front();
        next.back() = points.back();
        for (std::size_t i = 1; i + 1 < points.size(); ++i) {
            const glm::vec2 mid = 0.5f * (points[i - 1] + points[i + 1]);
            next[i] = points[i] + options.smoothingWeight * (mid - points[i]);
        }
        std::swap(points, next);
    }

    points = douglasPeucker(points, options.tolerance);
    points = dropStraightPoints(points, options.tolerance, options.angleToleranceDegrees);
    dropRepeats(points);
    if (points.size() < 2) return fail("the stroke is too short to use");
    return Polyline{std::move(points), false};
}

AxisSnap snapEndsToAxis(Polyline& stroke, float tolerance) {
    AxisSnap snapped;
    if (stroke.points.empty() || !std::isfinite(tolerance) || tolerance < 0.0f) return snapped;
    auto snap = [tolerance](glm::vec2& p) {
        if (!(std::abs(p.y) <= tolerance)) return false;
        p.y = 0.0f;
        return true;
    };
    snapped.start = snap(stroke.points.front());
    if (stroke.points.size() > 1) snapped.end = snap(stroke.points.back());
    return snapped;
}

Polyline snapToGrid(const Polyline& stroke, float spacing) {
    if (!std::isfinite(spacing) || !(spacing > 0.0f)) return stroke;
    Polyline out;
    out.closed = stroke.closed;
    out.points.reserve(stroke.points.size());
    for (const glm::vec2 p : stroke.points) {
        const glm::vec2 q = glm::round(p / spacing) * spacing;
        if (out.points.empty() || out.points.back() != q) out.points.push_back(q);
    }
    if (out.closed && out.points.size() > 1 && out.points.back() == out.points.front()) out.points.pop_back();
    return out;
}

Polyline closeIfEndsMeet(Polyline stroke, float gap) {
    if (stroke.closed || stroke.points.size() < 4) return stroke;
    if (glm::length(stroke.points.back() - stroke.points.front()) <= gap) {
        stroke.points.pop_back();
        stroke.closed = true;
    }
    return stroke;
}

CurvePoint nearestPoint(const Polyline& line, glm::vec2 point) {
    const std::vector<double> arc = arcs(line);
    const std::size_t n = line.points.size();
    const std::size_t segments = segmentCount(line);
    CurvePoint best;
    best.distance = INFINITY;
    for (std::size_t s = 0; s < segments; ++s) {
        const glm::vec2 a = line.points[s];
        const glm::vec2 b = line.points[(s + 1) % n];
        float t = 0.0f;
        const float d = distanceToSegment(point, a, b, &t);
        if (d < best.distance) {
            best.distance = d;
            best.segment = s;
            best.point = a + t * (b - a);
            best.arc = arc[s] + static_cast<double>(t) * (arc[s + 1] - arc[s]);
        }
    }
    return best;
}

Result<OversketchResult> oversketch(const Polyline& existing, const Polyline& stroke, float snap) {
    if (stroke.points.size() < 2) {
        return fail("an oversketch stroke needs at least 2 points, this one has ", stroke.points.size());
    }
    if (!std::isfinite(snap) || snap < 0.0f)
        return fail("the oversketch distance must be a finite number >= 0");
    OversketchResult result{Polyline{stroke.points, false}, OversketchKind::NewCurve};
    if (existing.points.size() < 2 || arcLength(existing) <= 0.0f) return result;

    const std::vector<double> arc = arcs(existing);
    const double total = arc.back();
    CurvePoint a = nearestPoint(existing, stroke.points.front());
    CurvePoint b = nearestPoint(existing, stroke.points.back());
    std::vector<glm::vec2> drawn = stroke.points;
    const bool nearA = a.distance <= snap;
    const bool nearB = b.distance <= snap;
    // Snap the near ends onto the curve: the join is then on the old curve itself, and an old vertex
    // just before the cut lies on the same straight segment as the join instead of making a zigzag.
    if (nearA) drawn.front() = a.point;
    if (nearB) drawn.back() = b.point;
    std::vector<glm::vec2> out;

    if (nearA && nearB && existing.closed) {
        // A stroke whose own ends meet is a new loop drawn over the old one, not an edit of a tiny arc.
        if (glm::length(stroke.points.back() - stroke.points.front()) <= snap) return result;
        double forward = std::fmod(b.arc - a.arc, total);
        if (forward < 0.0) forward += total;
        if (forward <= total - forward) {
            out = drawn;                                                // A -> B along the curve's direction
            append(out, verticesBetween(existing, arc, b.arc, a.arc));  // then B -> A, kept
        } else {
            out = reversed(drawn);                                      // B -> A along the curve's direction
            append(out, verticesBetween(existing, arc, a.arc, b.arc));  // then A -> B, kept
        }
        dropRepeats(out);
        if (out.size() > 1 && out.back() == out.front()) out.pop_back();
        result = {Polyline{std::move(out), true}, OversketchKind::ReplacedPart};
        return result;
    }
    if (nearA && nearB) {
        if (a.arc > b.arc) {
            std::swap(a, b);
            drawn = reversed(std::move(drawn));
        }
        out = verticesBetween(existing, arc, -1.0, a.arc);
        append(out, drawn);
        append(out, verticesBetween(existing, arc, b.arc, total + 1.0));
        dropRepeats(out);
        result = {Polyline{std::move(out), false}, OversketchKind::ReplacedPart};
        return result;
    }
    if ((nearA || nearB) && !existing.closed) {
        if (!nearA) {
            a = b;
            drawn = reversed(std::move(drawn));
        }
        if (a.arc >= 0.5 * total) {
            out = verticesBetween(existing, arc, -1.0, a.arc);
            append(out, drawn);
        } else {
            out = reversed(std::move(drawn));
            append(out, verticesBetween(existing, arc, a.arc, total + 1.0));
        }
        dropRepeats(out);
        result = {Polyline{std::move(out), false}, OversketchKind::Extended};
        return result;
    }
    return result;
}

}  // namespace sf::editor
