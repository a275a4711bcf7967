// sketchform/anim/easing.hpp: easing, the remapping of a key segment's progress t (0..1) before the
// inputs of its two keys are interpolated (paper, Animation System: presets linear, sinusoidal, elastic,
// or user-drawn; Stepped is a hold).
//
// Who may include: anim and the modules above it (eval, io, editor). Plain data: an Easing is stored
// in the Document and the project file as it is.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>
#include <sketchform/scene/animation.hpp>

#include <cstdint>

namespace sf {

// EasingKind and Easing (the data, with each preset's formula) are in scene/animation.hpp.
[[nodiscard]] const char* toString(EasingKind kind);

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
