// sketchform/anim/easing.hpp: easing, the remapping of a key segment's progress t (0..1) before the
// inputs of its two keys are interpolated (paper, Animation System: presets linear, sinusoidal, elastic,
// or user-drawn; Stepped is a hold).
//
// Who may include: anim and the modules above it (eval, io, editor). Plain data: an Easing is stored
// in the Document and the project file as it is.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>

#include <cstdint>

namespace sf {

// Each preset's formula, for t in 0..1 (ease() clamps t first):
//   Linear   e(t) = t
//   Sine     e(t) = (1 - cos(pi t)) / 2                  ease in and out; e(0.5) = 0.5, slope 0 at both ends
//   Elastic  e(t) = 2^(-10 t) sin((10 t - 0.75) 2pi/3) + 1, with e(1) = 1 exactly
//            ease-out elastic: overshoots to about 1.354 at t = 0.15 and rings down; e(0.5) = 1 + 1/64
//   Stepped  e(t) = 0 for t < 1, 1 at t = 1              hold the earlier key for the whole segment
//   Drawn    the user-drawn curve, see Easing::drawn
enum class EasingKind : std::uint8_t { Linear, Sine, Elastic, Stepped, Drawn };
[[nodiscard]] const char* toString(EasingKind kind);

struct Easing {
    EasingKind kind = EasingKind::Linear;
    // Used when kind == Drawn (kept, but ignored, for other kinds so switching back restores it). A
    // stroke in canvas units, read as a function y = f(x) by the rule of geometry/function.hpp: reversed
    // if drawn right to left, backtracking ignored. It may be drawn anywhere, at any size:
    //   - its x range [x0, x1] (of the kept points) is mapped onto t = 0..1;
    //   - its y is normalised by its end points: e(t) = (f(x) - f(x0)) / (f(x1) - f(x0)), so e(0) = 0 and
    //     e(1) = 1 exactly and a segment always runs from its first key to its second. Values between
    //     may leave 0..1 (overshoot and bounce, as in the paper's Figure 5). A curve drawn downwards is
    //     read relative to its ends like any other, so it eases from the first key to the second too.
    Polyline drawn;
    bool operator==(const Easing&) const = default;
};

// How flat a drawn easing may end: |f(x1) - f(x0)| must be at least this fraction of the larger of the
// curve's width and height, or normalising would blow a hand tremor up into a huge overshoot. This also
// bounds a drawn easing's values to about -1000..1001.
inline constexpr float kMinDrawnEasingRise = 1.0e-3f;

// Checks an easing read from a user or a file: a known kind; for Drawn, a valid function stroke (see
// PiecewiseFunction::create) whose end points differ in height (kMinDrawnEasingRise). The message starts
// with "drawn easing" for drawn curves.
[[nodiscard]] Result<void> validateEasing(const Easing& easing);

// e(t) for t clamped to 0..1 (NaN is read as 0). Precondition: validateEasing(easing) succeeded; an
// easing that does not validate gives t (linear) rather than crashing. Presets are O(1); Drawn is O(n)
// in the stroke's points (it builds the function on each call).
[[nodiscard]] float ease(const Easing& easing, float t);

}  // namespace sf
