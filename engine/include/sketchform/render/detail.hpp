// sketchform/render/detail.hpp: the level of detail policies: the preview's (issue 4, "Preview level of
// detail"): how coarse each component is regenerated and drawn while the view moves on a machine that
// cannot keep up; and screen detail (issue 13, at the end of this file): as coarse as the screen cannot
// tell. Vulkan-free pure functions: the caller keeps the small state they return.
//
// Who may include: render, editor, cli and their tests. The eval module may include it to connect the
// factor to regeneration (it depends on geometry and glm only).
//
// The rule, once per frame:
//   1. Pressure (updatePressure), one per view: a level 0..kMaxPressure that rises by one on every
//      frame whose time exceeded the budget (DetailSettings::frameBudgetMs, default 16 ms) and falls by
//      one only after DetailSettings::relaxFrames consecutive frames under relaxFraction of the budget
//      (default 30 frames under 8 ms). Rising at once keeps a slow view responsive; falling slowly and
//      only with room to spare (one level finer is up to four times the triangles) is the hysteresis in
//      time that stops it alternating between two levels on successive frames.
//   2. Size (sizeLevel), one per component: its projected size s, the diameter in pixels of its world
//      bounds' sphere on screen (projectedSize), gives a size level against T =
//      DetailSettings::fullDetailPixels (default 360, half of a 720-pixel view): 0 for s >= T, 1 for
//      s >= T/2, 2 for s >= T/4, 3 below. Halving a component's size on screen halves the density it
//      needs along both directions; pixels rather than a fraction of the view, because a larger
//      viewport shows more of the detail. Hysteresis in size: the level changes only when s has moved
//      past a threshold by the factor DetailSettings::hysteresis (default 1.25), so a component slowly
//      zoomed across a threshold, or jittering on one, keeps its level.
//   3. Level (chooseDetail): 0 (full detail) when the pressure is 0, the view is still, or the frame
//      is rendered to a file (DetailFrame::finalQuality: `sketchform render`, exports, image sequences,
//      which are always at full detail); otherwise min(3, max(0, sizeLevel + pressure - 1)). At
//      pressure 1 a component covering half the view keeps full detail and small ones go coarse; each
//      further pressure level halves everyone's density once more, down to 1/8.
// A level L means the detail factor 1 / 2^L (detailFactor): 1, 1/2, 1/4, 1/8 of the rings and of the
// points per ring, so about factor^2 of the triangles.
//
// Generator side: generate/params.hpp's coarsened(params, level) (kMaxDetailLevel lives there too)
// makes the level's inputs, and the Evaluator takes one level per component (eval/evaluator.hpp,
// evaluate(doc, frame, threads, detail)); the level is part of its dirty check, so the preview mesh is
// cached under its own inputs and the full mesh is regenerated when the level returns to 0.
//
// Units: milliseconds, pixels (viewport), world model units (bounds, camera).
#pragma once

#include <sketchform/generate/params.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/render/camera.hpp>

#include <glm/vec2.hpp>

#include <cstdint>

namespace sf {

inline constexpr std::uint8_t kMaxPressure = 4;  // everything at 1/8

struct DetailSettings {
    float frameBudgetMs = 16.0f;      // > 0; a frame slower than this raises the pressure
    float relaxFraction = 0.5f;       // 0..1; frames faster than this part of the budget count as calm
    std::uint32_t relaxFrames = 30;   // >= 1; calm frames in a row before the pressure falls a level
    float hysteresis = 1.25f;         // >= 1; how far past a size threshold a component must move
    float fullDetailPixels = 360.0f;  // > 0; projected size at and above which size level 0 holds
    bool operator==(const DetailSettings&) const = default;
};

// The per-view state, kept by the caller from frame to frame. Default: no pressure.
struct DetailPressure {
    std::uint8_t level = 0;        // 0..kMaxPressure
    std::uint32_t calmFrames = 0;  // consecutive calm frames at this level
};

// Step 1: the pressure after a frame that took lastFrameMs (>= 0; NaN or negative count as calm, so a
// broken clock never makes the view coarse). Call it once per moving frame; while the view is still
// keep the state as it is (chooseDetail gives full detail then anyway), so the next moving frame starts
// at the level that was fast enough.
[[nodiscard]] DetailPressure updatePressure(DetailPressure previous, float lastFrameMs,
                                            const DetailSettings& settings = {});

// The diameter in pixels of the sphere around `worldBounds` on screen, in a viewport of viewport.y
// pixels high (> 0): perspective at the sphere centre's depth along the view direction, orthographic at
// the view's height. A sphere that reaches the eye's plane is kHugeProjection (as large as can be);
// empty bounds 0.
inline constexpr float kHugeProjection = 1e9f;
[[nodiscard]] float projectedSize(const Bounds& worldBounds, const Camera& camera, glm::vec2 viewport);

// Step 2: the size level for projected size s (pixels) given the component's previous size level
// (0..3; for a component seen the first time pass kNoSizeLevel, which takes the plain thresholds).
// NaN gives the coarsest level.
inline constexpr std::uint8_t kNoSizeLevel = 0xFF;
[[nodiscard]] std::uint8_t sizeLevel(float projectedPixels, std::uint8_t previous,
                                     const DetailSettings& settings = {});

struct DetailFrame {
    DetailPressure pressure;    // from updatePressure
    bool viewStill = false;     // no camera move, drag or playback this frame: full detail
    bool finalQuality = false;  // rendered to a file (or exported): always full detail
};

struct DetailChoice {
    std::uint8_t level = 0;      // 0..kMaxDetailLevel: what to generate and draw
    std::uint8_t sizeLevel = 0;  // keep it for the component's next call (the size hysteresis)
    [[nodiscard]] float factor() const;
};

// Steps 2 and 3 for one component. previousSizeLevel: the sizeLevel of its last DetailChoice, or
// kNoSizeLevel. The size level is tracked even at full detail, so hysteresis holds across a pause.
[[nodiscard]] DetailChoice chooseDetail(const Bounds& worldBounds, const Camera& camera, glm::vec2 viewport,
                                        const DetailFrame& frame, std::uint8_t previousSizeLevel,
                                        const DetailSettings& settings = {});

// 1 / 2^level for level 0..kMaxDetailLevel (larger levels are clamped).
[[nodiscard]] float detailFactor(std::uint8_t level);

// --- Screen detail (issue 13): as coarse as the screen cannot tell -------------------------------------
// Each component is drawn at the coarsest level (generate/params.hpp, DetailLevel) whose surface stays
// within maxErrorPixels (half a pixel) of its full-detail surface on screen, the errors of both
// directions added: along
// the curve (fewer rings: the error the profile's or outline's curvature makes between them) and around
// each ring (fewer points: the chord error at the ring's radius), each measured on the component's own
// rings (DetailErrors, generate/rings.hpp) and carried to pixels at the component's nearest depth
// (pixelsPerUnit). Never finer than the component's own settings (level 0 is them), never coarser than
// the screen shows.
//
// Hysteresis: the level goes finer as soon as its error would pass the threshold (so the bound always
// holds), and coarser only once the coarser level's error is under threshold / hysteresis, so a camera
// orbiting at one distance, or a component whose error sits on the threshold, keeps its level.
struct ScreenDetailSettings {
    float maxErrorPixels = 0.5f;  // > 0
    float hysteresis = 1.5f;      // >= 1
};

// Pixels per model unit of a component at its nearest point: the sphere around its world bounds, seen
// from `camera` in a viewport of viewport.y pixels high, at the depth of the sphere's near side
// (perspective), or the view's height (orthographic); times `worldScale`, the largest scale of its world
// matrix, to take its own model units (which the errors are in) to world units. kHugeProjection when the
// sphere reaches the eye's plane (full detail); 0 for empty bounds.
[[nodiscard]] float pixelsPerUnit(const Bounds& worldBounds, float worldScale, const Camera& camera,
                                  glm::vec2 viewport);

// The level for `errors` at `pixelsPerModelUnit`, given the component's previous level (kept by the
// caller; DetailLevel{} for one seen the first time). NaN or negative scales give full detail; 0 (not on
// screen at all) the coarsest level the component can be made at.
// `ceiling`: levels above it are not to be chosen (ScreenDetail lowers it for a component whose coarser
// level failed to generate). The two directions' errors add on one point, so the pair chosen keeps their
// sum under the threshold: the one with the fewest vertices.
[[nodiscard]] DetailLevel chooseScreenDetail(const DetailErrors& errors, float pixelsPerModelUnit,
                                             const DetailLevel& previous,
                                             const ScreenDetailSettings& settings = {},
                                             const DetailLevel& ceiling = {kMaxScreenDetailLevel,
                                                                           kMaxScreenDetailLevel});

}  // namespace sf
