// app/canvas_view.hpp: the 2D canvas without a window (issue 5, "Canvas"): the view transform with pan
// and zoom, framing, the grid, the stroke recorder, onion skins, the legend, and what a finished stroke
// does to the Document. window/canvas.cpp draws and feeds these; everything it decides is decided here.
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Spaces: canvas units are model units (geometry/polyline.hpp), +x right, +y UP. Screen positions are
// pixels relative to the top-left corner of the canvas region, +x right, +y DOWN (the window adds the
// region's origin). Zoom is in pixels per canvas unit.
//
// Rules: bad input (a NaN mouse position from a driver, a zero-sized region while the window is
// minimised, a wheel delta of infinity) is ignored and leaves the state as it was; no function here
// asserts on data or throws.
#pragma once

#include "app/history.hpp"
#include "app/layers.hpp"
#include "app/stroke.hpp"

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sf::editor {

// Zoom range, pixels per canvas unit. Below the minimum a 1000 px canvas would show more than 10,000
// units (beyond any model the limits allow to be useful); above the maximum a pixel is 1e-5 units,
// where float canvas coordinates of a few units start to lose the precision a stroke needs.
inline constexpr float kMinCanvasZoom = 0.1f;
inline constexpr float kMaxCanvasZoom = 1.0e5f;
// The view a new canvas (and framing nothing) shows: the origin in the middle, 100 px per unit, so the
// starter components (about 2 units wide) fill a few hundred pixels.
inline constexpr float kDefaultCanvasZoom = 100.0f;
// How much one wheel notch zooms.
inline constexpr float kWheelZoomStep = 1.2f;

class CanvasView {
public:
    // The canvas region's size in pixels. Non-finite or non-positive sizes are ignored (a minimised
    // window reports 0): the last good size stays. Resizing keeps the canvas point at the centre.
    void setViewport(glm::vec2 sizePixels);
    [[nodiscard]] glm::vec2 viewport() const { return viewport_; }

    // The transform. Exact inverses of each other up to float rounding. Non-finite input gives
    // non-finite output (the callers check their input; see the Stroke recorder).
    [[nodiscard]] glm::vec2 toScreen(glm::vec2 canvas) const;
    [[nodiscard]] glm::vec2 toCanvas(glm::vec2 screen) const;

    [[nodiscard]] float zoom() const { return zoom_; }                  // pixels per canvas unit
    [[nodiscard]] float unitsPerPixel() const { return 1.0f / zoom_; }  // canvas units per pixel
    [[nodiscard]] glm::vec2 centre() const { return centre_; }          // canvas point at the middle

    // Moves the view so the canvas follows the mouse by `deltaPixels` (a drag right moves the content
    // right). The centre stays within kMaxCoordinate. Returns false (and does nothing) for non-finite
    // input.
    bool pan(glm::vec2 deltaPixels);
    // Multiplies the zoom by `factor`, clamped to kMinCanvasZoom..kMaxCanvasZoom, keeping the canvas
    // point under `screen` where it is. Returns false (and does nothing) for a non-finite point, a
    // factor that is not finite and > 0, or when the zoom is already at the limit it would pass.
    bool zoomAbout(glm::vec2 screen, float factor);
    // zoomAbout(screen, kWheelZoomStep ^ notches): positive notches (wheel up) zoom in.
    bool zoomWheel(glm::vec2 screen, float notches);
    // Centres `canvas` and sets the zoom (clamped), for restoring a view. Returns false for non-finite
    // input or a centre beyond kMaxCoordinate, changing nothing.
    bool setView(glm::vec2 canvas, float zoom);

    // Fits the bounding box of every finite point of `curves` (null entries and points beyond
    // kMaxCoordinate are skipped) into the region with `marginPixels` on each side (the margin shrinks
    // to at most a quarter of a side on a small region), centred, at the largest zoom that fits
    // (clamped). A box with no extent on one axis (a horizontal line) is fitted by the other; a single
    // point keeps the current zoom and is centred. Returns false when there is no usable point: the
    // view is then the default one (the origin at kDefaultCanvasZoom), which is what Home on an empty
    // canvas should show.
    bool frame(std::span<const Polyline* const> curves, float marginPixels = 40.0f);

private:
    void clampCentre();

    glm::vec2 viewport_{800.0f, 600.0f};
    glm::vec2 centre_{0.0f};
    float zoom_ = kDefaultCanvasZoom;
};

// The scene's scale (issue 17): where the viewport looks and how much of the world it shows, so a new
// component starts there at the size of what is on screen, and an empty canvas draws at that scale.
// `viewHeight` is the world height the viewport shows at its target (2 distance tan(fov / 2), the same
// for the orthographic view); 0 when unknown.
struct SceneScale {
    glm::vec3 target{0.0f};
    float viewHeight = 0.0f;
};
[[nodiscard]] SceneScale sceneScale(const glm::vec3& target, float distance, float fovYDegrees);
// The canvas zoom (pixels per unit) at which a canvas `canvasHeightPixels` tall shows the viewport's
// height: a stroke across a third of the canvas makes something a third of the viewport's height.
// kDefaultCanvasZoom for an unknown scale; clamped to the zoom range.
[[nodiscard]] float canvasZoomForScene(const SceneScale& scene, float canvasHeightPixels);
// A starter component (starterLathe, starterSweep: about 2 units across) at the scene's scale: its curves
// and sample length scaled so it is kStarterViewFraction of the view's height across (so it keeps its
// ring count), and placed at the viewport's target. An unknown scale leaves it as it is, at the origin.
inline constexpr float kStarterViewFraction = 0.35f;
[[nodiscard]] Component placedStarter(Component starter, const SceneScale& scene);

// The grid for a zoom: lines every `spacing` canvas units, 1, 2 or 5 times a power of ten, the smallest
// such step at least kMinGridPixels apart on screen. Consecutive steps differ by at most 2.5 times, so
// the lines are always 40..100 px apart (inside the 20..100 px the issue asks for, and never so dense
// that the grid hides the drawing). Every `majorEvery`-th line (the multiples of the next power of ten)
// is drawn stronger. For a zoom that is not finite and > 0, the grid of kDefaultCanvasZoom.
inline constexpr float kMinGridPixels = 40.0f;
struct GridSpacing {
    float spacing = 1.0f;  // canvas units between lines
    int majorEvery = 10;   // 10, 5 or 2: spacing * majorEvery is a power of ten
};
[[nodiscard]] GridSpacing gridSpacing(float zoom);

// The grid lines visible in a view, in canvas units: x positions of vertical lines and y positions of
// horizontal ones, each the exact multiple k * spacing (no accumulated error), with `major` flags.
// Lines through 0 are included when visible (the axes are drawn over them).
struct GridLine {
    float at = 0.0f;
    bool major = false;
};
struct GridLines {
    GridSpacing spacing;
    std::vector<GridLine> vertical;    // x = at
    std::vector<GridLine> horizontal;  // y = at
};
[[nodiscard]] GridLines gridLines(const CanvasView& view);

// Tolerances for strokes on a canvas at `unitsPerPixel`: StrokeEditOptions's snap and close gap are
// kSnapPixels on screen, whatever the zoom. A non-finite or non-positive size gives the defaults.
inline constexpr float kSnapPixels = 12.0f;
[[nodiscard]] StrokeEditOptions strokeEditOptionsForPixelSize(float unitsPerPixel);

// --- Recording a stroke from pointer events.
//
// press() starts; move() adds samples; release() ends it. A release within kClickSlopPixels (on screen)
// of the press, with no movement beyond it in between, is a click, not a stroke. cancel() (a second
// button, focus loss, Escape) drops it. Positions are screen pixels, converted to canvas units with the
// view at the time of each event, so a zoom in the middle of a stroke keeps the samples where they were
// drawn. Pen pressure is not an input: a pen reported as a mouse draws like one.
inline constexpr float kClickSlopPixels = 3.0f;

enum class StrokeEvent : std::uint8_t {
    Ignored,    // not a transition (idle, non-finite input, a second press while one is held)
    Started,    // press: a stroke may follow
    Extended,   // move: samples were added
    Finished,   // release after movement: the samples are the stroke
    Clicked,    // release without movement: a click, no samples
    Cancelled,  // cancel() while a stroke was held: nothing is kept
};

struct StrokeEnd {
    StrokeEvent event = StrokeEvent::Ignored;
    std::vector<StrokeSample> samples;  // Finished only: at least 2, in canvas units
};

class StrokeRecorder {
public:
    // Starts a stroke at `screen` (time in seconds, any steady clock). Ignored when a stroke is
    // already held or the position or time is not finite.
    StrokeEvent press(const CanvasView& view, glm::vec2 screen, double time);
    // Adds a sample. Ignored when idle, for non-finite input, for a position equal to the last sample's
    // (a frame without movement), and beyond kMaxStrokeSamples samples (the stroke keeps its start).
    StrokeEvent move(const CanvasView& view, glm::vec2 screen, double time);
    // Ends the stroke: a finite release position is the last sample. Finished with the samples, or
    // Clicked, or Ignored when idle. The recorder is idle afterwards.
    StrokeEnd release(const CanvasView& view, glm::vec2 screen, double time);
    // Drops the held stroke: Cancelled, or Ignored when idle.
    StrokeEvent cancel();

    [[nodiscard]] bool active() const { return active_; }
    // True once the pointer has left the click slop: what the canvas draws as a stroke in progress.
    [[nodiscard]] bool moved() const { return moved_; }
    // The samples so far (canvas units), for drawing the stroke in progress.
    [[nodiscard]] const std::vector<StrokeSample>& samples() const { return samples_; }

private:
    bool add(const CanvasView& view, glm::vec2 screen, double time);

    bool active_ = false;
    bool moved_ = false;
    glm::vec2 pressScreen_{0.0f};
    std::vector<StrokeSample> samples_;
};

// --- Onion skins: the active layer's curve at the keys around `frame`.
struct OnionSkins {
    std::optional<Polyline> previous;  // at the last key before frame
    std::optional<Polyline> next;      // at the first key after frame
    float previousFrame = 0.0f;        // valid when previous is set
    float nextFrame = 0.0f;            // valid when next is set
};
// For a component with keys: the curve of `target` (layerCurve) in the inputs of the last key before
// `frame` and of the first key after it (Component::track.keys[i].inputs). Each is absent when there is
// no such key or that key has no curve for the layer (an empty offset, a cross section it lacks); both
// are absent when `frame` is exactly on a key (the shown pose is that key), when the component has no
// keys, for a non-finite frame, and for the Easing layer (easing is not a keyed input).
[[nodiscard]] OnionSkins onionSkins(const Component& component, const LayerTarget& target, float frame);
// The onion skins of every layer of the component (issue 17): each layer of its kind but Easing, and each
// of its cross sections, that has a skin at `frame`, in layersFor order; `active` (the layer being drawn)
// is marked so the canvas can draw it over the others.
struct LayerSkins {
    LayerTarget target;
    OnionSkins skins;
    bool active = false;
};
[[nodiscard]] std::vector<LayerSkins> allOnionSkins(const Component& component, const LayerTarget& active,
                                                    float frame);

// --- The legend and the hint line.
// "Drawing: profile of Lathe 2", "Drawing: cross section 2 of Vase", "Drawing: new cross section at 50%
// of Vase", "Drawing: easing from key 1 of Fish" (sections and keys counted from 1). With no component
// (null): "Drawing: profile of a new lathe" on the Profile layer, else "Nothing selected".
[[nodiscard]] std::string canvasLegend(const Component* component, const LayerTarget& target);
// The hint under the legend: with no component, "Draw a profile to make a lathe" on the Profile layer,
// or "Select a component, or choose the profile layer to draw a new lathe"; for a layer the selected
// component's kind lacks, "A <kind> has no <layer>: choose another layer"; otherwise empty.
[[nodiscard]] std::string canvasHint(const Component* component, const LayerTarget& target);

// "Lathe 1", "Lathe 2"...: `base` and the smallest number >= 1 that no component of `document` has.
[[nodiscard]] std::string uniqueComponentName(const Document& document, const std::string& base);

// --- What a finished stroke does (one undo step, or nothing and a reason).
struct StrokeCommit {
    ComponentId component = kNoComponent;  // the component drawn into, or the lathe it made
    bool created = false;                  // a new lathe was added (select it)
    AxisSnap axis;                         // which ends of a profile stroke landed on the axis
    bool grid = false;                     // the stroke was snapped to the grid
};
// How a stroke snaps (issue 17): a profile's ends within kAxisSnapPixels of the axis land on it
// (always); with `grid` (the modifier held while drawing), every point goes to the grid of `gridSpacing`.
inline constexpr float kAxisSnapPixels = 8.0f;
struct StrokeSnap {
    bool grid = false;
    float gridSpacing = 0.0f;
};
// The status line while drawing: what the stroke will snap to where the pointer is now ("on the axis:
// this end closes the lathe at a pole" on the profile layer within kAxisSnapPixels of the axis; "Ctrl:
// snapping to the grid (0.5)" with the modifier held), or empty.
[[nodiscard]] std::string strokeSnapHint(const LayerTarget& target, glm::vec2 pointer, float unitsPerPixel,
                                         const StrokeSnap& snap);
// Cleans `samples` (cleanStroke with StrokeOptions::forPixelSize(unitsPerPixel)), then:
//   - `selected` names a component of the session: applyStroke to its pose at `frame` (shownAt) with
//     strokeEditOptionsForPixelSize, recorded with applyEdit(..., frame, "Draw <layer>");
//   - otherwise (kNoComponent, or an id an undo removed) and the layer is Profile: a new lathe,
//     starterLathe(uniqueComponentName(doc, "Lathe")) whose profile is the stroke (through applyStroke,
//     so a loop drawn closed is closed, never oversketching the starter's hidden profile), checked with
//     validateComponent and added with addComponent(..., "Draw lathe").
// Fails, changing nothing, with a sentence for: a stroke cleanStroke refuses (a click, too short), an
// invalid unitsPerPixel, no component and a layer other than Profile, and whatever applyStroke,
// validateComponent or the session refuses.
// Before either, the stroke is snapped: to the grid (snap.grid; refused when it then stays within one
// grid cell), and on the profile layer its ends to the axis (snapEndsToAxis, kAxisSnapPixels on screen).
// A new lathe is placed at `newAt` (the viewport's target: SceneScale::target), the canvas origin.
[[nodiscard]] Result<StrokeCommit> commitStroke(EditorSession& session, ComponentId selected,
                                                const LayerTarget& target, float frame,
                                                std::span<const StrokeSample> samples, float unitsPerPixel,
                                                const StrokeSnap& snap = {}, const glm::vec3& newAt = {});

// Where each cross section of `component` is keyed on its generating curve (the lathe's profile, the
// sweep's central curve or, without one, autoCentralCurve of its outline), in canvas units, in the
// order of the cross sections; empty when the curve is missing or invalid. For marking them on the
// canvas beside their shapes.
[[nodiscard]] std::vector<glm::vec2> crossSectionAnchors(const Component& component);

}  // namespace sf::editor
