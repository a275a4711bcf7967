// view/scene_view.hpp: what the headless commands and the editor's viewport both need between the
// Evaluator and the renderer: the draw items of a frame, their bounds, and the preview level of detail
// (render/detail.hpp) chosen per component each frame.
//
// Who may include: editor/ (cli and window). No GLFW, ImGui or Vulkan.
#pragma once

#include <sketchform/eval/evaluator.hpp>
#include <sketchform/render/camera.hpp>
#include <sketchform/render/detail.hpp>
#include <sketchform/render/scene_renderer.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace sf {

// The components of `doc` that have a mesh in `eval` and are visible at its last frame, as draw items
// (placement and meshRevision from the Evaluator). Pointers into `eval` stay valid until its next
// evaluate().
[[nodiscard]] std::vector<DrawItem> drawItems(const Document& doc, const Evaluator& eval);

// World bounds of the draw items' meshes (each mesh's local box carried by its world matrix).
[[nodiscard]] Bounds worldBounds(const std::vector<DrawItem>& items);

// The preview level of detail, frame by frame (the editor's playback rule; bench --preview measures it).
// Before each evaluate(), choose() gives every component a level from its size on screen (its last mesh,
// placed where the Evaluator last put it) and the pressure of the frames before; one wholly outside the
// view is deferred (kDeferDetail: not regenerated until it comes into view); one never generated gets
// full detail, to have something to show. A still view (viewStill) or final-quality output gets level
// 0 everywhere. After the frame, frameFinished() feeds its time into the pressure.
class PreviewDetail {
public:
    explicit PreviewDetail(DetailSettings settings = {}) : settings_(settings) {}

    // One level per component of `doc`, in document order: pass it to Evaluator::evaluate.
    [[nodiscard]] std::span<const DetailLevel> choose(const Document& doc, const Evaluator& eval,
                                                      const Camera& camera, glm::vec2 viewport,
                                                      const DetailFrame& frame);
    void frameFinished(float frameMs) { pressure_ = updatePressure(pressure_, frameMs, settings_); }
    // One pressure level down at once (the editor's PressureInput::relax predicted the level below fits
    // the budget again); nothing at level 0.
    void relax() {
        if (pressure_.level == 0) return;
        --pressure_.level;
        pressure_.calmFrames = 0;
    }
    [[nodiscard]] const DetailPressure& pressure() const { return pressure_; }
    void setSettings(const DetailSettings& settings) { settings_ = settings; }
    [[nodiscard]] const DetailSettings& settings() const { return settings_; }

private:
    DetailSettings settings_;
    DetailPressure pressure_;
    std::vector<DetailLevel> levels_;
    std::unordered_map<ComponentId, std::uint8_t> sizeLevels_;  // the size hysteresis, per component
};

// Screen detail, frame by frame (issue 13; render/detail.hpp, chooseScreenDetail): the default of the
// editor's viewport and of bench --render. Before each evaluate(), choose() gives every component the
// coarsest level whose error on screen stays under half a pixel, from the errors of its last inputs
// (Evaluator::detailErrors) at its size and place on screen; one wholly outside the view is deferred
// (kDeferDetail); one never generated gets full detail, to measure it, and so does a subdivided one
// (its tables measure the curves, not what dropping a subdivision level costs). A coarse level that
// fails to generate is not chosen again for that component. Final-quality output
// (DetailFrame::finalQuality) gets full detail everywhere. A still view keeps screen detail: it looks
// like full detail (a test holds every example to that).
//
// Under frame-time pressure (DetailFrame::pressure, which the caller keeps, as the editor's
// PreviewDetail does) and while the view moves, the preview rule is added on top: a component is drawn at
// the coarser of its screen level and its preview level (render/detail.hpp, chooseDetail), with the
// preview's floor of points per ring for the extra levels. bench --detail screen passes no pressure.
//
// Cost: a component whose mesh revision and placement are those of the last frame, in the same view
// (camera, viewport, document revision, pressure), keeps its last choice for three lookups and a compare
// (10,000 static lathes: from 23 ms a frame to under 2), as long as that choice was a fixed point of the
// hysteresis; anything else is measured again.
class ScreenDetail {
public:
    explicit ScreenDetail(ScreenDetailSettings settings = {}, DetailSettings preview = {})
        : settings_(settings), preview_(preview) {}

    [[nodiscard]] std::span<const DetailLevel> choose(const Document& doc, const Evaluator& eval,
                                                      const Camera& camera, glm::vec2 viewport,
                                                      const DetailFrame& frame);
    [[nodiscard]] const ScreenDetailSettings& settings() const { return settings_; }
    // How many components the last choose() measured (the others kept their last choice).
    [[nodiscard]] std::size_t measured() const { return measured_; }
    // The editor sets them before every frame: only a change forgets the kept choices.
    void setPreviewSettings(const DetailSettings& preview) {
        if (preview == preview_) return;
        preview_ = preview;
        ++settingsStamp_;
    }

private:
    ScreenDetailSettings settings_;
    DetailSettings preview_;
    std::vector<DetailLevel> levels_;
    struct Seen {
        DetailLevel screen;                     // the hysteresis of chooseScreenDetail
        std::uint8_t sizeLevel = kNoSizeLevel;  // and of the preview's size levels
        DetailLevel ceiling{kMaxScreenDetailLevel, kMaxScreenDetailLevel};  // below a level that failed
        std::uint64_t frame = 0;                                            // the last choose() that saw it
        // The last choice, kept while it is a fixed point (the hysteresis state it left is the state it
        // started from): for the same view, mesh revision and placement, choose() returns it again
        // without measuring anything. chosenRevision 0: nothing kept.
        std::uint64_t chosenRevision = 0;
        glm::mat4 chosenWorld{1.0f};
        DetailLevel chosen;
    };
    // What every component's choice depends on besides its own mesh and placement.
    struct ViewKey {
        Camera camera;
        glm::vec2 viewport{0.0f};
        std::uint64_t document = 0;  // Document::revision(): any edit
        std::uint8_t pressure = 0;   // DetailFrame::pressure.level
        bool still = false;          // DetailFrame::viewStill
        std::uint64_t settings = 0;  // setPreviewSettings calls
    };
    [[nodiscard]] static bool same(const ViewKey& a, const ViewKey& b);
    std::unordered_map<ComponentId, Seen> seen_;
    std::uint64_t frame_ = 0;
    std::optional<ViewKey> lastView_;
    std::size_t measured_ = 0;
    std::uint64_t settingsStamp_ = 0;
};

// The largest scale of a world matrix's axes (model units to world units, for pixelsPerUnit).
[[nodiscard]] float largestScale(const glm::mat4& world);

}  // namespace sf
