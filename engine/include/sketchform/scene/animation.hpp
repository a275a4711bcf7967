// sketchform/scene/animation.hpp: the animation data a Document stores: keys of component inputs, the
// easing of each key segment, and the timeline. Plain data with defaults and operator==, saved in the
// project file as it is; what it means (easing formulas, interpolation, evaluation at a frame) is the
// anim module's (anim/easing.hpp, anim/interpolate.hpp, anim/evaluate.hpp).
//
// Who may include: scene and every module above it.
#pragma once

#include <sketchform/generate/params.hpp>
#include <sketchform/geometry/polyline.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sf {

// Local transform, applied as scale, then rotation (X, then Y, then Z, degrees), then translation.
struct Transform {
    glm::vec3 translate{0.0f};
    glm::vec3 rotateDegrees{0.0f};
    glm::vec3 scale{1.0f};
    [[nodiscard]] glm::mat4 matrix() const;
    bool operator==(const Transform&) const = default;
};

// Each preset's formula, for t in 0..1 (ease() clamps t first):
//   Linear   e(t) = t
//   Sine     e(t) = (1 - cos(pi t)) / 2                  ease in and out; e(0.5) = 0.5, slope 0 at both ends
//   Elastic  e(t) = 2^(-10 t) sin((10 t - 0.75) 2pi/3) + 1, with e(1) = 1 exactly
//            ease-out elastic: overshoots to about 1.354 at t = 0.15 and rings down; e(0.5) = 1 + 1/64
//   Stepped  e(t) = 0 for t < 1, 1 at t = 1              hold the earlier key for the whole segment
//   Drawn    the user-drawn curve, see Easing::drawn
enum class EasingKind : std::uint8_t { Linear, Sine, Elastic, Stepped, Drawn };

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

// What a key stores: the fields of Component that can animate. Not keyed: id, name, kind, parent, track
// and revision (identity and structure, not inputs). Both generator structs are kept so a snapshot taken
// from a Component gives it back unchanged, but only the one for the component's kind is interpolated;
// the other is carried from the earlier key.
struct ComponentInputs {
    LatheParams lathe;
    SweepParams sweep;
    Transform transform;
    glm::vec3 colour{0.8f, 0.8f, 0.8f};  // linear RGB, 0..1
    bool visible = true;
    bool operator==(const ComponentInputs&) const = default;
};

// Frames are in timeline frames (see timeline.hpp) and may be fractional. Limits keep float frames exact
// for whole numbers (|frame| < 2^24) and a track from growing without bound.
inline constexpr float kMaxFrame = 1.0e7f;
inline constexpr std::size_t kMaxKeys = 100000;

struct Key {
    float frame = 0.0f;  // finite, |frame| <= kMaxFrame
    ComponentInputs inputs;
    Easing easing;  // of the segment from this key to the next; unused on the last key
    bool operator==(const Key&) const = default;
};

struct Track {
    std::vector<Key> keys;  // strictly increasing frames (validateKeyOrder); empty: the component is static
    // Constant topology (needed for morph-target export): the vertex count, quad layout and caps stay
    // those of the first key at every frame. See interpolate.hpp, "Constant topology", for the rule.
    bool constantTopology = false;
    bool operator==(const Track&) const = default;
};

struct Timeline {
    float framesPerSecond = 24.0f;  // > 0 and <= kMaxFramesPerSecond
    int startFrame = 1;             // |frame| <= kMaxTimelineFrame
    int endFrame = 48;              // >= startFrame (equal: a one-frame timeline)
    bool loop = true;               // after endFrame, playback wraps to startFrame
    bool operator==(const Timeline&) const = default;
};

inline constexpr float kMaxFramesPerSecond = 1000.0f;
inline constexpr int kMaxTimelineFrame = 10'000'000;  // the key frame limit, kMaxFrame

}  // namespace sf
