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

#include <glm/vec2.hpp>

#include <cstdint>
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
    [[nodiscard]] std::span<const std::uint8_t> choose(const Document& doc, const Evaluator& eval,
                                                       const Camera& camera, glm::vec2 viewport,
                                                       const DetailFrame& frame);
    void frameFinished(float frameMs) { pressure_ = updatePressure(pressure_, frameMs, settings_); }
    [[nodiscard]] const DetailPressure& pressure() const { return pressure_; }
    void setSettings(const DetailSettings& settings) { settings_ = settings; }
    [[nodiscard]] const DetailSettings& settings() const { return settings_; }

private:
    DetailSettings settings_;
    DetailPressure pressure_;
    std::vector<std::uint8_t> levels_;
    std::unordered_map<ComponentId, std::uint8_t> sizeLevels_;  // the size hysteresis, per component
};

}  // namespace sf
