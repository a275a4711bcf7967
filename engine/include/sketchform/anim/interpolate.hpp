// sketchform/anim/interpolate.hpp: the inputs of a component between two keys (paper, Animation System).
//
// Given two keys' inputs a and b and the segment's eased progress t (easing.hpp; t may leave 0..1 when
// an easing overshoots), each input is interpolated by its type:
//
//   Numbers       (1 - t) a + t b: lean, transform (translation, scale, and rotation as Euler degrees,
//                 so 0 -> 360 is a full turn). Colour likewise, then clamped to 0..1.
//   Resolution    sampleLength lerps with t clamped to 0..1, and pointsPerRing is std::lround of that
//                 lerp (nearest, ties away from zero): an overshooting easing bounces the shape, not the
//                 mesh density, and so cannot push a count or spacing out of its valid range.
//   Flags         capStart, capEnd, visible: a's value while t < 0.5, b's from t >= 0.5.
//   Curves        profile, bounding curve, cross-section shapes: sf::interpolate (geometry/polyline.hpp):
//                 by proportion of arc length, point by point, count = max of the two sizes; closed
//                 curves are canonicalised first. A pair that cannot be matched point by point (one
//                 closed and one open, or one empty: an empty profile or bounding curve is invalid and
//                 fails validation) switches from a to b at t >= 0.5, like a flag.
//   Offsets       yOffset, zOffset are functions: each stroke is first reduced to the function it defines
//                 (PiecewiseFunction: reversed if drawn right to left, backtracking dropped), then the
//                 two are interpolated as curves. An empty offset means "no offset", f = 0: against a
//                 non-empty one it is the flat line y = 0 at the same x samples, so point i is
//                 (x_i, t y_i) and the offset grows in (or fades out) smoothly. Both empty stay empty.
//   Central curve (sweep) an empty central curve means the automatic one (sweep.hpp, autoCentralCurve of
//                 that key's bounding curve), and is interpolated as that curve against a drawn one. Both
//                 are read as open paths, as the sweep reads them.
//   Along         twist and scale (generate/params.hpp, AlongParams) are functions of t drawn as curves:
//                 interpolated as curves, by arc length. Against none, the partner is the identity
//                 (twist 0, scale 1) at the same t, so only the values move. An overshooting easing
//                 keeps t in 0..1 and in order, and the values in range (a scale pinches at 0). Colour
//                 gradients with as
//                 many stops lerp stop by stop (positions clamped to 0..1, colours clamped to 0..1);
//                 otherwise both gradients are sampled at the union of their positions and those colours
//                 lerp; against none, the other is white (the colour a gradient multiplies).
//                 Resampling by arc length never changes a vertex count: these only move and colour rings.
//   Cross sections with the same number of sections in both keys, matched by index: positions lerp
//                 (clamped to 0..1), shapes as curves. With different numbers, a's whole list is held
//                 while t < 0.5 and b's is used from t >= 0.5.
//
// t == 0 gives a and t == 1 gives b exactly (no resampling), so a hold segment (Stepped easing) gives
// its first key's inputs bit for bit at every frame and a dirty check sees nothing change. Likewise,
// when a's and b's generator structs are equal, the result's is that struct exactly at every t (under
// a topology lock: the same resampled struct at every t), so keys that only move or recolour a
// component never make it regenerate.
//
// Only the generator struct of `kind` is interpolated; the other one (unused by the component) is a's.
//
// Constant topology (Track::constantTopology): the mesh keeps the first key's vertex count and layout
// at every frame. After interpolation (and at keys, and before the first and after the last key):
//   - every curve (the twist and scale functions included) is resampled to the largest point count
//     that curve has in any key of the track;
//   - pointsPerRing, capStart, capEnd and the closedness of the profile (lathe) are the first key's;
//   - sampleLength is replaced by L / d, where L is the arc length of the generating curve at this frame
//     (lathe: the profile; sweep: the central curve, automatic when empty) and d the number of segments
//     the first key's curve was sampled into: n - 1 for open curves and n for closed ones, where
//     n = sampleCountForSpacing(first key's curve, first key's sampleLength). The ring count is then the
//     first key's at every frame.
// A lathe's vertex count is then fixed. A sweep's is fixed while every ring's rays hit the bounding
// curve (sweep.hpp drops the rings that miss, and that depends on the shapes, not on counts).
#pragma once

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/scene/document.hpp>

#include <cstddef>

namespace sf {

// What constant topology holds fixed, computed from a track's keys. Counts of 0 mean "not locked".
struct TopologyLock {
    std::size_t profilePoints = 0;
    std::size_t yOffsetPoints = 0;
    std::size_t zOffsetPoints = 0;
    std::size_t boundingPoints = 0;
    std::size_t centralPoints = 0;
    std::size_t sectionShapePoints = 0;
    std::size_t twistPoints = 0;  // the along functions (interpolated as curves)
    std::size_t scalePoints = 0;
    std::size_t samples = 0;  // n of interpolate.hpp: samples along the first key's generating curve
    int pointsPerRing = 32;
    bool capStart = false;
    bool capEnd = false;
    bool profileClosed = false;
    bool operator==(const TopologyLock&) const = default;
};

// The lock of a track (for the component kind), O(total key size). An empty track gives a lock that
// changes nothing. Keys that do not validate give a lock that keeps evaluation from crashing; the
// evaluated inputs then fail validation instead.
[[nodiscard]] TopologyLock topologyLock(ComponentKind kind, const Track& track);

// Applies a lock to one frame's inputs in place (the rule above). Sample length is left alone when the
// generating curve cannot be measured (fewer than 2 points) or the lock has no sample count.
void applyTopologyLock(ComponentKind kind, const TopologyLock& lock, ComponentInputs& inputs);

// The inputs between a and b at eased progress t (the rules above), then the lock when one is given.
// Pure and deterministic. Never fails: the result is checked by the caller (evaluateAt validates it).
// Precondition: t is finite.
[[nodiscard]] ComponentInputs interpolateInputs(ComponentKind kind, const ComponentInputs& a,
                                                const ComponentInputs& b, float t,
                                                const TopologyLock* lock = nullptr);

}  // namespace sf
