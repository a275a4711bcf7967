// app/clipboard.hpp: copying the active layer's curve and pasting it into another layer, component or key
// (issue 17, Ctrl+C / Ctrl+V). Window-free; the window keeps one CurveClipboard and records a paste as one
// undo step (applyEdit at the current frame, so pasting on an animated component keys it there).
//
// A curve keeps its canvas units. Pasting converts it to what the target layer holds:
//   - Profile: as it is (a closed curve stays closed: a torus);
//   - Bounding, CrossSection: closed (an open curve is closed by a segment from its end to its start),
//     and it must enclose an area; a new cross section goes at the target's position;
//   - Central: open;
//   - YOffset, ZOffset, Easing: the function the curve draws (geometry/function.hpp's rule); an easing's
//     ends must be at different heights;
//   - Twist, Scale: the function the curve draws along the target component's generating curve
//     (layers.hpp, alongFromCanvas). Copying from them copies what the canvas shows (alongCurve).
// It replaces the target's curve entirely (no oversketch).
#pragma once

#include "app/layers.hpp"

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>
#include <sketchform/scene/document.hpp>

namespace sf::editor {

struct CurveClipboard {
    Polyline curve;  // canvas units
    Layer from = Layer::Profile;
};

// The curve of `target`'s layer of `component` (its pose: call with shownAt), or an error when the layer
// has none (an empty offset, a missing cross section, a segment that is not drawn).
[[nodiscard]] Result<CurveClipboard> copyCurve(const Component& component, const LayerTarget& target);

// `component` with the clipboard's curve in `target`'s layer (see the file comment), or an error that
// says why it cannot go there; the result passes validateComponent when `component` did.
[[nodiscard]] Result<Component> pasteCurve(const Component& component, const LayerTarget& target,
                                           const CurveClipboard& clipboard);

}  // namespace sf::editor
