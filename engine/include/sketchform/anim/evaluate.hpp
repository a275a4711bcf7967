// sketchform/anim/evaluate.hpp: a component at a frame, from its base and its track of keys.
//
// Who may include: anim and the modules above it (eval, io, editor).
#pragma once

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <string>
#include <vector>

namespace sf {

// The component at `frame` (timeline frames, may be fractional): `base` with its inputs replaced by the
// track's (withInputs; id, name, kind, parent and revision stay base's).
//   - No keys: base, unchanged (a static component).
//   - At or before the first key: the first key's inputs; at or after the last: the last key's.
//   - At a key's frame: that key's inputs, exactly.
//   - Between keys i and i+1: interpolateInputs (interpolate.hpp) at t = ease(keys[i].easing, u), with
//     u = (frame - frame_i) / (frame_i+1 - frame_i).
// With track.constantTopology, every result goes through the track's TopologyLock (interpolate.hpp),
// at keys and outside them too, so the vertex count is the same at every frame.
// Fails, never crashes, on a non-finite frame, a track that fails validateKeyOrder, a segment easing
// that fails validateEasing, or a result that fails validateComponent (a NaN, a profile interpolated to
// zero length...); the message starts with "frame <frame>: ". Cost: O(keys) for the checks plus the
// interpolation of one segment (and, with constant topology, a pass over every key's curve sizes).
[[nodiscard]] Result<Component> evaluateAt(const Component& base, const Track& track, float frame);

// The whole document posed at `frame`: every component replaced by evaluateAt(c, c.track, frame) with
// its track cleared, so the result is a static scene that exporters and `info` treat like any other
// (world transforms, colours and visibility are the animated ones). The timeline is kept. A component
// whose evaluation fails keeps its saved inputs, is hidden (so it is not exported, while its children
// still are), and its message, prefixed with its name, is added to `errors`.
// Mirrors (scene/document.hpp) stay mirrors: each takes its posed source's shape (Document::
// fromComponents copies it), and its world matrix is the reflection of the posed source's. A mirror
// whose source failed is hidden too, with the message "<mirror>: its source '<source>' could not be
// evaluated at this frame". evaluateAt itself knows nothing of mirrors (it sees one component).
struct PosedDocument {
    Document document;
    std::vector<std::string> errors;
};
[[nodiscard]] Result<PosedDocument> poseAt(const Document& doc, float frame);

}  // namespace sf
