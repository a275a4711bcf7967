// sketchform/anim/keyframes.hpp: keyframes of a component's generation inputs (paper, Animation System:
// keys store the values that generate a model, not meshes, and every frame is generated afresh).
//
// A key is a snapshot of everything about a component that can animate (ComponentInputs) at a frame,
// plus the easing of the segment that starts at it. Keying a whole snapshot keeps the model simple: any
// input (numbers, counts, flags, curves, cross sections, transform, colour) is keyed by storing it, and
// an input that does not change between two keys interpolates to itself. A component whose track has no
// keys is static.
//
// Who may include: anim and the modules above it. Plain data with defaults and operator==, so a Track
// can be stored in the Document and the project file as it is.
#pragma once

#include <sketchform/anim/easing.hpp>
#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/scene/animation.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace sf {

// The snapshot of a component's inputs, and a copy of `base` with its inputs replaced (identity,
// structure and revision kept from base).
[[nodiscard]] ComponentInputs inputsOf(const Component& component);
[[nodiscard]] Component withInputs(const Component& base, const ComponentInputs& inputs);

// Checks the structure only, in O(keys): at most kMaxKeys keys, every frame finite and within kMaxFrame,
// frames strictly increasing (a duplicate or out-of-order frame is named in the message). Cheap enough
// for every evaluation.
[[nodiscard]] Result<void> validateKeyOrder(const Track& track);

// Checks everything a user or a file can get wrong: the structure (validateKeyOrder), every key's easing
// (validateEasing), and every key's inputs applied to `base` (validateComponent). Messages name the
// key's frame. O(total size of the keys): for loading and editing, not for every frame.
[[nodiscard]] Result<void> validateTrack(const Component& base, const Track& track);

// Inserts a key keeping frames sorted; a key already at exactly key.frame is replaced (that is what
// keying a frame again means to an artist). Fails, leaving the track unchanged, on a non-finite or
// out-of-range frame or when the track is full. Precondition: validateKeyOrder(track) succeeded.
[[nodiscard]] Result<void> setKey(Track& track, Key key);

}  // namespace sf
