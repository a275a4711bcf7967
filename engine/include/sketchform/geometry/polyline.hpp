// sketchform/geometry/polyline.hpp: 2D polylines as drawn on the canvas, and the arc-length tools that
// every generator and the animation system are built on.
//
// Units and space: points are in canvas units, which are also model units (1 canvas unit = 1 unit in
// the 3D scene). +x is right, +y is up. For a lathe the x axis is the axis of revolution.
//
// Parameterisation: "proportion" is the fraction of total arc length from the first point, 0..1. For a
// closed polyline the arc includes the closing segment back to the first point, and proportion 1 is the
// first point again.
#pragma once

#include <sketchform/core/result.hpp>

#include <glm/vec2.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace sf {

struct Polyline {
    std::vector<glm::vec2> points;
    bool closed = false;  // true: an implicit segment joins the last point back to the first

    [[nodiscard]] std::size_t size() const { return points.size(); }
    [[nodiscard]] bool empty() const { return points.empty(); }
    bool operator==(const Polyline&) const = default;
};

// Number of segments: size()-1 for open polylines, size() for closed ones (0 when fewer than 2 points).
[[nodiscard]] std::size_t segmentCount(const Polyline& line);

// Total arc length in canvas units (includes the closing segment of a closed polyline). 0 for < 2 points.
[[nodiscard]] float arcLength(const Polyline& line);

// Cumulative arc length at each vertex: out[0] = 0, out[i] = length up to points[i]. For a closed
// polyline one more entry is appended: the full length, at the return to points[0].
// Accumulated in double so long strokes keep precision. Returns an empty vector for no points.
[[nodiscard]] std::vector<double> cumulativeLengths(const Polyline& line);
// The same into `out`, reusing its storage.
void cumulativeLengths(const Polyline& line, std::vector<double>& out);

// Checks that a curve can be used as generator input: at least `minPoints` and at most kMaxCurvePoints
// points, all finite, with |coordinate| <= kMaxCoordinate, and non-zero total length. `what` names the curve
// in the message
// ("profile", "bounding curve"...).
inline constexpr float kMaxCoordinate = 1.0e6f;
inline constexpr std::size_t kMaxCurvePoints = std::size_t{1} << 20;
[[nodiscard]] Result<void> validateCurve(const Polyline& line, const char* what, std::size_t minPoints = 2);

// The point at `proportion` (clamped to 0..1) of the arc length. Precondition: at least one point.
// O(log n) given the cumulative lengths from cumulativeLengths(line).
[[nodiscard]] glm::vec2 pointAtProportion(const Polyline& line, std::span<const double> cumulative,
                                          double proportion);

// Resamples to exactly `count` points evenly spaced in arc length.
// Open: the first and last points are kept (samples at proportions i/(count-1)); count >= 2.
// Closed: samples at proportions i/count starting at points[0], result is closed; count >= 3.
// A zero-length line gives `count` copies of its first point. Precondition: line has >= 1 point.
[[nodiscard]] Polyline resampleToCount(const Polyline& line, std::size_t count);

// How many samples resampleBySpacing() makes: open lines get round(L / spacing) + 1 (at least 2), closed
// ones round(L / spacing) (at least 3). Lets callers check a vertex budget before allocating.
// Precondition: spacing > 0 and finite.
[[nodiscard]] std::size_t sampleCountForSpacing(const Polyline& line, float spacing);

// Resamples at (about) `spacing` canvas units of arc length. The spacing is adjusted so the samples
// divide the arc evenly and, for an open line, both end points are kept: a stroke's ends are where the
// artist put them, and an even spacing avoids a sliver quad at the end. The count only changes when
// L / spacing crosses a half-integer, so small edits do not flicker the topology.
[[nodiscard]] Polyline resampleBySpacing(const Polyline& line, float spacing);

// The same two, from the line's cumulativeLengths() (computed once by a caller that needs both the count
// and the samples, as the lathe's ring pass does); the same results to the bit.
[[nodiscard]] std::size_t sampleCountForSpacing(const Polyline& line, std::span<const double> cumulative,
                                                float spacing);
[[nodiscard]] Polyline resampleBySpacing(const Polyline& line, std::span<const double> cumulative,
                                         float spacing);
// The same into `out`, reusing its storage (per-frame callers keep one).
void resampleBySpacing(const Polyline& line, std::span<const double> cumulative, float spacing,
                       Polyline& out);

// The paper's curve interpolation: both curves are reparameterised by proportion of arc length and
// resampled to `count` points, then interpolated point by point: (1-t)*a + t*b. t is not clamped (easing
// may overshoot). count = 0 means max(a.size(), b.size()). For closed curves, both are first put in
// canonical form (canonicalizeClosed) so their points line up; the result is closed if both are.
// Preconditions: both non-empty; a.closed == b.closed (if they differ the result is open, and the
// closed input is sampled around its loop as an open line would be).
[[nodiscard]] Polyline interpolate(const Polyline& a, const Polyline& b, float t, std::size_t count = 0);

// Signed area (shoelace), positive for counter-clockwise. Treats the line as closed.
[[nodiscard]] double signedArea(const Polyline& line);

// Area centroid of a closed polygon (vertex mean when the area is ~0).
[[nodiscard]] glm::vec2 centroid(const Polyline& line);

// Canonical form of a closed curve, so two drawn cross sections line up point by point whatever the
// direction and start of the strokes: counter-clockwise, starting where the ray from the centroid
// towards +x leaves the curve (the outermost crossing), or at the vertex of largest x when no crossing
// exists. The shape is unchanged (the start point may be a new vertex on an existing segment).
// Precondition: line.closed and >= 3 points.
[[nodiscard]] Polyline canonicalizeClosed(const Polyline& line);

}  // namespace sf
