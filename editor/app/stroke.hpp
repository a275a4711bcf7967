// app/stroke.hpp: from raw pointer samples to a clean polyline, and oversketching (redrawing part of a
// curve) on the canvas (issue 5, "Canvas").
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Units and space: canvas units (= model units, geometry/polyline.hpp), +x right, +y up. The window turns
// mouse pixels into canvas units before calling these; the distance tolerances below are in canvas
// units too, so a window that zooms should scale them by its canvas-units-per-pixel (for example
// StrokeOptions::forPixelSize).
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>

#include <glm/vec2.hpp>

#include <cstddef>
#include <cstdint>
#include <span>

namespace sf::editor {

// One pointer sample: where the mouse or pen was and when (seconds on any steady clock; only the
// order matters).
struct StrokeSample {
    glm::vec2 position{0.0f};
    double time = 0.0;
};

// A stroke longer than this many samples is refused: at 1000 samples a second it is over 17 minutes
// of drawing without lifting the pen, so it is a stuck button or a broken driver.
inline constexpr std::size_t kMaxStrokeSamples = std::size_t{1} << 20;

struct StrokeOptions {
    float minSpacing = 0.01f;      // samples closer than this to the last kept one are dropped; > 0
    int smoothingPasses = 2;       // Laplacian passes, 0..16; ends never move
    float smoothingWeight = 0.5f;  // 0..1: how far a point moves towards its neighbours' midpoint
    float tolerance = 0.005f;      // thinning: the kept polyline stays within this of the smoothed one
    float angleToleranceDegrees =
        1;  // thinning: a point turning less than this is dropped (within tolerance)
    // Tolerances for a canvas showing `canvasUnitsPerPixel`: spacing 1.5 px, tolerance 0.5 px.
    [[nodiscard]] static StrokeOptions forPixelSize(float canvasUnitsPerPixel);
};

// Cleans a stroke, in this order:
//   1. drops samples whose position is not finite or beyond kMaxCoordinate, and samples whose time is
//      earlier than the sample before (a driver glitch): a stroke keeps what the artist drew around
//      one bad sample rather than losing all of it;
//   2. drops samples closer than minSpacing to the last kept one; the last sample is always kept (it
//      replaces a kept one that is too close), so the stroke ends where the pen lifted;
//   3. smooths with `smoothingPasses` Laplacian passes, keeping both ends;
//   4. thins with Douglas-Peucker at `tolerance`, then drops points that turn by less than the angle
//      tolerance when that moves the line by at most `tolerance`.
// The result is open and has >= 2 points, all distinct. Fails with a sentence for: no samples, more than
// kMaxStrokeSamples, options out of range, or fewer than 2 usable points (a click, or a stroke shorter
// than minSpacing). O(n) plus Douglas-Peucker's O(n log n) typical.
[[nodiscard]] Result<Polyline> cleanStroke(std::span<const StrokeSample> samples,
                                           const StrokeOptions& options = {});

// Closes a stroke drawn as a loop: when its ends are within `gap` canvas units (and it has >= 3 points),
// returns it closed without the duplicate end point; otherwise returns it unchanged.
[[nodiscard]] Polyline closeIfEndsMeet(Polyline stroke, float gap);

// Snapping (issue 17). snapEndsToAxis puts an end of `stroke` that lies within `tolerance` canvas units
// of the line y = 0 (a lathe's axis of revolution) exactly on it, so a profile drawn down to the axis
// closes at a pole instead of leaving a pinhole; it says which ends moved. A non-finite or negative
// tolerance snaps nothing.
struct AxisSnap {
    bool start = false;
    bool end = false;
};
AxisSnap snapEndsToAxis(Polyline& stroke, float tolerance);
// Every point moved to the nearest grid point (multiples of `spacing` in x and y), consecutive
// duplicates dropped, so a stroke drawn with the grid modifier held runs along grid points (a cylinder's
// straight profile, an exact radius). A spacing that is not a positive finite number leaves the stroke
// as it is. The result may have a single point (a stroke within one cell): the caller refuses it.
[[nodiscard]] Polyline snapToGrid(const Polyline& stroke, float spacing);

// The nearest point of a polyline (closed ones include their closing segment) to `point`.
struct CurvePoint {
    glm::vec2 point{0.0f};  // the nearest point itself
    double arc = 0.0;       // arc length from points[0] to it, canvas units
    float distance = 0.0f;
    std::size_t segment = 0;  // the segment it lies on (from points[segment] to the next point)
};
// Precondition: line has >= 2 points.
[[nodiscard]] CurvePoint nearestPoint(const Polyline& line, glm::vec2 point);

// What oversketch() did.
enum class OversketchKind : std::uint8_t {
    NewCurve,      // the stroke replaced the whole curve (no curve yet, or neither end near it)
    ReplacedPart,  // both ends near: the part between them was replaced
    Extended,      // one end near an open curve: that end of the curve was replaced or extended
};

struct OversketchResult {
    Polyline curve;
    OversketchKind kind = OversketchKind::NewCurve;
};

// Redraws part of `existing` with `stroke` (both in canvas units; stroke open with >= 2 points, as
// cleanStroke makes). An end of the stroke is "near" when it is within `snap` canvas units of the curve.
//   - existing has < 2 points, or neither end is near: the stroke is the new curve (NewCurve), open.
//   - a near end of the stroke is moved onto the curve (to its nearest point), so the new part joins
//     the old without a step or a zigzag;
//   - both ends near, open curve: the part of the curve between the two nearest points is replaced by
//     the stroke; it does not matter which way the stroke was drawn. The result keeps the curve's start
//     and end, and its direction.
//   - both ends near, closed curve: of the two arcs between the nearest points, the shorter is replaced
//     (an oversketch fixes a part, not most of the loop). The result is closed and runs the same way
//     round as the curve did.
//   - one end near, open curve (the extend/replace-tail rule): the curve is cut at the nearest point
//     and the stroke continues it from there; what is cut off is the shorter side of the cut (the
//     curve's nearer end). Starting at a curve's end extends it, starting near the end replaces its
//     tail, and a stroke that ends near the curve but starts away is read backwards.
//   - one end near, closed curve: a loop has no tail to replace, so the stroke is the new curve.
// Fails only for a stroke with < 2 points or non-finite snap.
[[nodiscard]] Result<OversketchResult> oversketch(const Polyline& existing, const Polyline& stroke,
                                                  float snap);

}  // namespace sf::editor
