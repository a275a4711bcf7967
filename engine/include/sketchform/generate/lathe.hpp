// sketchform/generate/lathe.hpp: the lathe, a drawn profile revolved around the x axis (paper, Model
// Generation).
//
// The profile is resampled every sampleLength of arc (evenly: see resampleBySpacing). Sample (x, y)
// becomes ring i, centred on (x, 0, 0) with radius |y|, so profiles that double back in x work. With
// offset functions, the ring centre moves by (0, fy(x), fz(x)) and the ring tilts about z by
// atan(lean * fy'(x)) and about y by atan(lean * fz'(x)). With lean = 1 the ring's plane is square to
// the offset curve's tangent (1, f'(x)): the tilt angle whose tangent is the slope. The paper scales the
// slope by the lean factor; we scale the slope, not the angle, so lean = 1 is exactly square and large
// leans saturate at 90 degrees instead of spinning rings over.
//
// Result: rings x pointsPerRing vertices (plus nothing for caps: a cap reuses its ring's vertices),
// (rings - 1) x pointsPerRing quads, plus one n-gon per requested cap.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/geometry/mesh.hpp>

namespace sf {

// Checks every input (curves, counts, sizes, the vertex budget) without generating.
[[nodiscard]] Result<void> validateLathe(const LatheParams& params);

// The per-ring pass alone.
[[nodiscard]] Result<RingSet> latheRings(const LatheParams& params);
// The same into `out`, reusing its storage (pass the previous frame's set: no allocation, no clearing).
// On error `out` may be partly written: keep a good set elsewhere (the Evaluator keeps two).
[[nodiscard]] Result<void> latheRings(const LatheParams& params, RingSet& out);

// The whole lathe. `out` is overwritten; its storage is reused (pass the previous frame's mesh to avoid
// reallocating). On error `out` is left unchanged.
[[nodiscard]] Result<void> generateLathe(const LatheParams& params, Mesh& out);
[[nodiscard]] Result<Mesh> generateLathe(const LatheParams& params);

}  // namespace sf
