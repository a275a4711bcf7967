// sketchform/generate/sweep.hpp: the side-view cross-section sweep (paper, Model Generation).
//
// The central curve is resampled every sampleLength of arc. At each sample, two rays leave the curve
// perpendicular to its tangent, one each way, and are tested against the bounding curve. Where both
// hit, the hits P (left of the tangent) and Q (right) make a ring: centred on their midpoint, its
// in-plane axis is (P - Q) / 2 and its depth axis is |P - Q| / 2 along z, so its size and rotation come
// from the segment's length and angle.
//
// Where rays miss (a sample outside the outline, or a ray escaping through a gap), that sample makes no
// ring and its neighbours are joined directly: a miss near a tip shortens the component, a miss in the
// middle bridges the gap with one band of quads. A mesh needs two rings: when fewer samples hit, the
// sweep fails with an error saying the bounding curve is not around the central curve.
//
// With no central curve, one is made as the paper does: the outline is folded at half its arc length
// and its two halves (start -> fold, and end -> fold walked backwards) are interpolated at t = 0.5 by
// proportion of arc length. For a closed outline drawn starting at one tip, the fold is near the other.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/geometry/mesh.hpp>

namespace sf {

// The automatically generated central curve (the fold). Fails on an invalid outline.
[[nodiscard]] Result<Polyline> autoCentralCurve(const Polyline& bounding);

[[nodiscard]] Result<void> validateSweep(const SweepParams& params);
[[nodiscard]] Result<RingSet> sweepRings(const SweepParams& params);
// The same into `out`, reusing its storage; on error `out` may be partly written (see latheRings).
[[nodiscard]] Result<void> sweepRings(const SweepParams& params, RingSet& out);
[[nodiscard]] Result<void> generateSweep(const SweepParams& params, Mesh& out);
[[nodiscard]] Result<Mesh> generateSweep(const SweepParams& params);

}  // namespace sf
