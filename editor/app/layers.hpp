// app/layers.hpp: which input of a component the canvas draws (its layer), and turning a finished
// stroke into the edited component (issue 5, "Canvas": profile, y-offset, z-offset, bounding curve,
// central curve, cross sections with their positions, drawn easing).
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Units: strokes in canvas units (= model units), as app/stroke.hpp's cleanStroke makes them. These
// functions are pure: they take a component and return the edited copy (or an error that says why the
// stroke makes no sense for the layer); the caller records it with EditorSession::updateComponent.
// Strokes edit the component's own inputs; keying them at a frame is a separate step (setKey with
// anim/keyframes.hpp's inputsOf).
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>
#include <sketchform/scene/document.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace sf::editor {

enum class Layer : std::uint8_t {
    Profile,       // lathe: LatheParams::profile; open or closed
    YOffset,       // lathe: LatheParams::yOffset, a function y = f(x) (geometry/function.hpp)
    ZOffset,       // lathe: LatheParams::zOffset, likewise
    Bounding,      // sweep: SweepParams::bounding, the side-view outline; always closed
    Central,       // sweep: SweepParams::central, the centre line; open
    Twist,         // lathe or sweep: AlongParams::twist, drawn along the generating curve (see alongSpan)
    Scale,         // lathe or sweep: AlongParams::scale, likewise
    CrossSection,  // lathe or sweep: a CrossSectionKey's shape (always closed) at a position along the arc
    Easing,        // the drawn easing of the key segment that starts at LayerTarget::key
};

[[nodiscard]] const char* toString(Layer layer);
// The layers a component of this kind has, in the order a layer list shows them.
[[nodiscard]] std::span<const Layer> layersFor(ComponentKind kind);
[[nodiscard]] bool hasLayer(ComponentKind kind, Layer layer);

inline constexpr std::size_t kNewCrossSection = static_cast<std::size_t>(-1);

struct LayerTarget {
    Layer layer = Layer::Profile;
    // CrossSection: the index into the component's cross sections (LatheParams or SweepParams by kind)
    // to redraw, or kNewCrossSection (or any index >= their count) to add one at `position`.
    std::size_t crossSection = kNewCrossSection;
    float position = 0.5f;  // CrossSection: where a new one is keyed, proportion of arc length 0..1
    std::size_t key = 0;    // Easing: the segment from track.keys[key] to track.keys[key + 1]
};

struct StrokeEditOptions {
    float snap = 0.2f;      // canvas units: how near an end must be to oversketch (app/stroke.hpp)
    float closeGap = 0.2f;  // canvas units: a new profile (or outline) whose ends are this close is a loop
};

// Applies a finished stroke to the active layer and returns the edited component. Rules per layer:
//   - every layer oversketches its current curve (app/stroke.hpp's oversketch): a stroke that starts and
//     ends near it replaces that part, one that starts near an open curve extends it or replaces its
//     tail, and one drawn away from it replaces it entirely;
//   - Profile: a new profile whose ends meet (closeGap) is closed; an oversketched one keeps whether
//     it was closed;
//   - Bounding and CrossSection shapes are always closed: a stroke whose ends meet (closeGap) loses its
//     duplicate end, and any other open stroke is closed automatically by a straight segment from its
//     end back to its start (that is what a drawn outline means). A shape that encloses no area (a
//     straight stroke) is refused;
//   - YOffset, ZOffset and Easing are functions y = f(x): the result must have some x extent
//     (geometry/function.hpp's rule); Easing also needs its ends at different heights
//     (anim/easing.hpp) and sets the segment's kind to Drawn;
//   - Twist and Scale oversketch the function as alongToCanvas draws it and store alongFromCanvas of the
//     result (so the stroke needs some x extent);
//   - CrossSection adds a new key at `position` (0..1) or redraws the shape of an existing one, keeping
//     its position.
// Fails, with a sentence, for: a layer the component's kind does not have (a lathe has no bounding
// curve), a stroke of < 2 points, a closed shape of < 3 points, a position outside 0..1, a key
// without a following key, more than kMaxCrossSections cross sections, a curve that fails
// validateCurve, and, when `component` passed validateComponent, a result that fails it (a profile so
// long that the mesh would exceed the vertex limit, say).
[[nodiscard]] Result<Component> applyStroke(const Component& component, const LayerTarget& target,
                                            const Polyline& stroke, const StrokeEditOptions& options = {});

// The closed shape a curve makes for a cross section or an outline, as applyStroke and the clipboard
// (app/clipboard.hpp) make it: closed (a duplicate end point on the start dropped), at least 3 points
// (validateCurve), enclosing an area (more than 1e-4 of its length squared, so float noise on a straight
// line is no area). `what` names the layer and `source` the curve in the message ("a cross section must
// enclose an area; this stroke is a straight line").
[[nodiscard]] Result<Polyline> enclosedShape(Polyline curve, const char* what, const char* source);

// The curve a layer currently holds (to draw it, faintly when inactive), or null when it has none
// (an empty offset, no such cross section or key, or a kind without that layer). Twist and Scale hold
// functions of arc length, not canvas curves: for them it is null, and alongCurve gives what to draw.
[[nodiscard]] const Polyline* layerCurve(const Component& component, const LayerTarget& target);

// The twist and scale layers (generate/params.hpp, AlongParams) are functions of the normalised arc
// length t of the generating curve (the lathe's profile, the sweep's central curve: drawn, or the
// automatic one). On the canvas they are drawn along that curve's x extent, so an artist draws them
// against the shape they change: canvas x0 is t = 0 and x1 is t = 1 (the curve's start and end x, in
// the order the curve runs; a curve with no x extent spans 0..1). Canvas y is the value: for twist,
// turns (one canvas unit is kTwistDegreesPerUnit degrees; 0 is untwisted), for scale the multiplier
// itself (1 is unchanged, 0 a point).
inline constexpr float kTwistDegreesPerUnit = 360.0f;
struct AlongSpan {
    float x0 = 0.0f;
    float x1 = 1.0f;
};
[[nodiscard]] AlongSpan alongSpan(const Component& component);
// A stored function in canvas units, and a stroke (canvas units) as the function it draws: reduced to
// a function of x (geometry/function.hpp's rule: reversed if drawn right to left, backtracking
// dropped), t = (x - x0) / (x1 - x0) clamped to 0..1 (the parts drawn beyond an end collapse onto it),
// values below 0 on the scale layer clamped to 0. Twist and Scale only.
[[nodiscard]] Polyline alongToCanvas(const Polyline& function, const AlongSpan& span, Layer layer);
[[nodiscard]] Result<Polyline> alongFromCanvas(const Polyline& stroke, const AlongSpan& span, Layer layer);
// What the twist or scale layer shows on the canvas, or nullopt when the component has none.
[[nodiscard]] std::optional<Polyline> alongCurve(const Component& component, Layer layer);

// The layer `step` places after (or, negative, before) the target's in layersFor(kind), wrapping round
// (Tab and Shift+Tab on the canvas). A target on a layer the kind does not have goes to its first.
// The cross section and key indices are kept.
[[nodiscard]] LayerTarget stepLayer(ComponentKind kind, LayerTarget target, int step);

// "Clear layer": empties an optional curve (offsets, central curve), removes a cross section, or
// sets a segment's easing back to Linear (keeping the drawn curve, as Easing::drawn documents). The
// profile and the bounding curve cannot be cleared: a component without them has no shape, and the
// Document could then not be saved; drawing a new one away from the old replaces it. Fails for those,
// for a layer the kind does not have, and for a missing cross section or key.
[[nodiscard]] Result<Component> clearLayer(const Component& component, const LayerTarget& target);

// Valid starting components for "new lathe" and "new sweep": a small vase-like profile and an oval
// outline, about 2 canvas units wide around the origin, so the Document always saves and a first stroke
// drawn away from them replaces them.
[[nodiscard]] Component starterLathe(std::string name = "Lathe");
[[nodiscard]] Component starterSweep(std::string name = "Sweep");

}  // namespace sf::editor
