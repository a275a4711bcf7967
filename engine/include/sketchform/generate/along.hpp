// sketchform/generate/along.hpp: the functions of arc length a component may carry (generate/params.hpp,
// AlongParams: twist, scale, colour gradient), checked and evaluated. The lathe and the sweep apply them
// in their per-ring pass (applyAlong), so the per-vertex pass, the GPU's included, sees only rings.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace sf {

// An error naming the function and the first bad point: fewer than 2 points (or more than
// kMaxAlongPoints), a coordinate that is not finite, t outside 0..1, t decreasing ("unsorted"), a value out
// of range; for the gradient, fewer than 2 stops (or more than kMaxColourStops), a position out of 0..1 or
// decreasing, a colour channel outside 0..1.
[[nodiscard]] Result<void> validateAlong(const AlongParams& along);

// f(t) of a checked function: linear between its points, flat outside; at a step (two points at one t),
// the later point's value from t on. O(log n).
[[nodiscard]] float alongValue(const Polyline& function, float t);
// The gradient's colour at t, likewise.
[[nodiscard]] glm::vec3 gradientColour(std::span<const ColourStop> stops, float t);

// The per-ring pass's last step before markPoles, for checked `along`: scales and twists each ring's axes
// by the functions at its u and fills set.ringColours (cleared when there is no gradient). A wrapped set's
// last ring, which is welded to the first, takes the first ring's axes and colour, so the weld holds
// however the functions end (draw them to end where they start for a seamless torus).
void applyAlong(RingSet& set, const AlongParams& along);

// Mesh::colours for a mesh whose UVs' u is the arc-length proportion (every mesh the project makes, a
// subdivided one included): colours[i] = gradientColour(stops, uvs[i].x); cleared for no stops.
void colourByGradient(std::span<const ColourStop> stops, const std::vector<glm::vec2>& uvs,
                      std::vector<glm::vec3>& colours);

}  // namespace sf
