// sketchform/generate/params.hpp: the inputs of the generators. These structs are what the project
// file stores, the editor edits and the animation system interpolates; every field has a default so a
// caller names only what differs (STYLE.md, "Parameter structs with defaults").
//
// Units: curves in canvas units = model units. Lathe: the profile's x runs along the axis of revolution
// (the model's x axis) and |y| is the ring radius. Sweep: the side view is the model's xy plane and rings
// get their depth along z.
#pragma once

#include <sketchform/geometry/polyline.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace sf {

// Limits that keep one slider drag or a typo from allocating gigabytes. Generators reject inputs beyond
// them with a message naming the limit.
inline constexpr int kMinPointsPerRing = 3;
inline constexpr int kMaxPointsPerRing = 4096;
inline constexpr std::size_t kMaxVerticesPerComponent = std::size_t{1} << 22;  // 4,194,304
inline constexpr std::size_t kMaxCrossSections = 256;                          // keyed along one component

// A secondary cross section keyed at `position` (proportion of the generating curve's arc length,
// 0..1). `shape` is a closed curve drawn around any centre at any size: it is centred on its centroid
// and scaled so its farthest point is at distance 1, then scaled by the ring's radius. Between keys, a
// ring uses the point-by-point interpolation of its two neighbours; before the first key and after the
// last, the nearest key's shape. On a closed lathe profile (a torus), which has no ends, the shapes
// blend on from the last key round to the first, so the tube closes on itself.
struct CrossSectionKey {
    float position = 0.0f;
    Polyline shape;  // closed, >= 3 points
    bool operator==(const CrossSectionKey&) const = default;
};

// Functions along the generating curve (the lathe's profile, the sweep's central curve) of its
// normalised arc length t: 0 at the start, 1 at the end, the proportion each ring's RingFrame::u and UV
// u already carry. The paper's proposed extension (Discussion: "parameterizing other variables along arc
// length ... colour gradients, offsets/rotations"). generate/along.hpp evaluates and checks them.
//
// twist and scale are drawn functions: points (t, value) in order of t (0 <= t <= 1, non-decreasing; two
// points at one t make a step), >= 2 points, linear between points and flat outside them; empty for none.
//   twist: degrees each ring turns about the curve's tangent, from its A axis towards its B axis (the
//          section's shape and the UV seam turn with it), |value| <= kMaxTwistDegrees.
//   scale: a multiplier of each ring's size (its radius, or a drawn cross section's extent), 0..kMaxScale.
//          It tapers by length, not by x, so it works on a profile that doubles back.
// colours: the colour gradient, stops in order of position (0..1, non-decreasing), >= 2 of them, linear
//          RGB in 0..1; linear between stops, flat outside; empty for none (the component's own colour).
//          Written into Mesh::colours (one per vertex, the colour at its ring's u).
// None of them changes a vertex count (the constant-topology rule): they only move and colour rings.
inline constexpr float kMaxTwistDegrees = 36000.0f;  // a hundred turns
inline constexpr float kMaxScale = 1000.0f;
inline constexpr std::size_t kMaxColourStops = 256;
inline constexpr std::size_t kMaxAlongPoints = 4096;  // points of one drawn twist or scale function
struct ColourStop {
    float position = 0.0f;
    glm::vec3 colour{1.0f};
    bool operator==(const ColourStop&) const = default;
};
struct AlongParams {
    Polyline twist;
    Polyline scale;
    std::vector<ColourStop> colours;
    [[nodiscard]] bool empty() const { return twist.empty() && scale.empty() && colours.empty(); }
    bool operator==(const AlongParams&) const = default;
};

struct LatheParams {
    Polyline profile;           // open or closed, >= 2 points; may double back in x
    float sampleLength = 0.1f;  // arc length between rings, > 0
    int pointsPerRing = 32;     // kMinPointsPerRing..kMaxPointsPerRing
    Polyline yOffset;           // drawn function f(x), empty for none: translates rings along y
    Polyline zOffset;           // drawn function f(x), empty for none: translates rings along z
    float lean = 0.0f;          // rings tilt by atan(lean * f'(x)); 1 keeps them square to the offset curve
    bool capStart = false;      // close the first ring with one n-gon
    bool capEnd = false;        // close the last ring with one n-gon
    std::vector<CrossSectionKey> crossSections;  // empty: circles
    AlongParams along;                           // twist, scale and colour along the profile
    bool operator==(const LatheParams&) const = default;
};

struct SweepParams {
    Polyline bounding;          // the side-view outline, usually closed, >= 3 points
    Polyline central;           // the centre line; empty: generated by folding the outline (see sweep.hpp)
    float sampleLength = 0.1f;  // arc length along the central curve between rings, > 0
    int pointsPerRing = 32;
    bool capStart = false;
    bool capEnd = false;
    std::vector<CrossSectionKey> crossSections;
    AlongParams along;  // twist, scale and colour along the central curve
    bool operator==(const SweepParams&) const = default;
};

// Preview level of detail (issue 4): the same curves at a coarser density. Level 0 is the input
// unchanged; each level doubles the sample length (half the rings) and halves the points per ring, never
// below kMinPreviewPointsPerRing (nor below the input's own count) and never below kMinPointsPerRing.
// Levels above kMaxDetailLevel are read as kMaxDetailLevel. Exports and renders to file always use level
// 0; only interactive drawing under a frame budget asks for more (render/detail.hpp chooses the level).
inline constexpr int kMaxDetailLevel = 3;

// Catmull-Clark subdivision levels a component may ask for (surface/subdivide.hpp); 0 is none. Not a
// generator input of the curves: a component's level is topology, saved with it and never keyed.
inline constexpr int kMaxSubdivisionLevel = 3;
inline constexpr int kMinPreviewPointsPerRing = 8;
[[nodiscard]] LatheParams coarsened(const LatheParams& params, int level);
[[nodiscard]] SweepParams coarsened(const SweepParams& params, int level);

// A level of detail in each direction (issue 13, screen detail; render/detail.hpp chooses it): `along`
// multiplies the spacing of the rings along the curve by 2^along, `around` divides the points per ring
// by 2^around, never below minPointsPerRing (nor the input's own count) and never below
// kMinPointsPerRing. Each is at most kMaxScreenDetailLevel (larger values are read as it). The preview
// level L is previewDetail(L): L both ways with the preview's floor, so coarsened(p, L) is
// coarsened(p, previewDetail(L)). {0, 0} is the input unchanged.
inline constexpr int kMaxScreenDetailLevel = 6;
struct DetailLevel {
    std::uint8_t along = 0;
    std::uint8_t around = 0;
    std::uint8_t minPointsPerRing = kMinPointsPerRing;
    [[nodiscard]] bool full() const { return along == 0 && around == 0; }
    bool operator==(const DetailLevel&) const = default;
};
[[nodiscard]] DetailLevel previewDetail(int level);
[[nodiscard]] LatheParams coarsened(const LatheParams& params, const DetailLevel& level);
[[nodiscard]] SweepParams coarsened(const SweepParams& params, const DetailLevel& level);

// How far a component's surface moves from its full-detail surface at each level, in its own model
// units, in each direction (generate/rings.hpp, detailErrors): along[L] for the rings spaced 2^L times
// wider, around[L] for 2^L times fewer points per ring. Non-decreasing in L; +infinity where the level
// would leave fewer than two rings. along[0] == around[0] == 0.
struct DetailErrors {
    float along[kMaxScreenDetailLevel + 1] = {};
    float around[kMaxScreenDetailLevel + 1] = {};
};

}  // namespace sf
