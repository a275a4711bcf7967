// window/viewport.hpp: the 3D viewport (issue 5, "Viewport"): camera navigation, click to select,
// G/S/R with the mouse (app/transform_tool.hpp), dropping a component onto another's surface, and the
// offscreen frame that the app copies into the window under the UI (render/vulkan_interop.hpp).
//
// Who may include: editor/window only.
//
// Mouse: middle drag (or Alt + left drag) orbits, Shift + middle drag pans, the wheel zooms, a left click
// selects what is under the cursor (nothing: clears the selection). While G/S/R runs the mouse moves
// the selection, a left click confirms and a right click cancels; its keys come through toolKey().
// Picking updates the Picker only when a click needs it, so playback never rebuilds BVHs.
#pragma once

#include "app/transform_tool.hpp"
#include "window/state.hpp"

#include <sketchform/core/result.hpp>
#include <sketchform/pick/picker.hpp>
#include <sketchform/render/camera.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/render_target.hpp>
#include <sketchform/render/scene_renderer.hpp>

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>

namespace sf::editor {

class Viewport {
public:
    // UI phase, inside the viewport's window (which the app begins without a background, so the frame
    // copied under it shows): takes the content region, handles the mouse, draws the overlay text.
    void draw(EditorState& state);
    // A key while G/S/R runs (X/Y/Z lock, Enter confirms, Escape cancels). False when no tool runs.
    bool toolKey(EditorState& state, Key key);
    // Starts G/S/R on the selection at the mouse. False (and a status message) when nothing is selected.
    bool startTool(EditorState& state, TransformMode mode);
    [[nodiscard]] bool toolRunning() const { return tool_.running(); }
    void frameSelected(const EditorState& state);  // the selection, or everything when none
    void setView(ViewPreset preset);
    // Frame everything again on the next render (a new document was opened).
    void reframe() { framed_ = false; }
    // Drops the offscreen target (before the Context goes).
    void release() { target_.reset(); }
    // True while the view moves (a navigation drag, the tool, a wheel turn this frame): the preview
    // level of detail applies then, and full detail returns when it stops.
    [[nodiscard]] bool moving() const { return moving_; }

    // Draw phase: renders the evaluated frame into a target the size of the region (in framebuffer
    // pixels: `pixelScale` per ImGui unit) times `resolution` (0.25..1: under frame-time pressure the
    // picture is drawn smaller and the copy into the window scales it up), made anew when that size or
    // the sample count changes. Frames everything on the first frame that has something to show. When
    // nothing that the picture depends on changed since the last render (camera, meshes, placements,
    // colours, selection, grid), nothing is drawn: the target still holds it (framesReused() counts these).
    Result<RenderStats> render(Context& context, SceneRenderer& renderer, const EditorState& state,
                               float pixelScale, std::uint32_t samples, float resolution = 1.0f);
    [[nodiscard]] std::uint64_t framesReused() const { return framesReused_; }
    // Whether the last render() changed the picture (drew it, or dropped the target).
    [[nodiscard]] bool drewLastFrame() const { return drew_; }
    // Whether the last render() made a new target (the first, or a new size or sample count).
    [[nodiscard]] bool madeTarget() const { return madeTarget_; }
    // The last rendered target and where it goes in the window (framebuffer pixels); null target when
    // nothing was rendered (a zero-size region).
    [[nodiscard]] RenderTarget* target() { return target_ ? &*target_ : nullptr; }
    [[nodiscard]] glm::ivec2 pixelOrigin() const { return pixelOrigin_; }
    [[nodiscard]] glm::uvec2 pixelSize() const { return pixelSize_; }
    [[nodiscard]] glm::vec2 regionMin() const { return regionMin_; }  // ImGui units, for tests and logs
    [[nodiscard]] glm::vec2 regionSize() const { return regionSize_; }

    Camera camera;

private:
    void pick(EditorState& state, glm::vec2 local);
    void drop(EditorState& state, ComponentId dragged, glm::vec2 local);
    [[nodiscard]] ViewBasis basisFor(const EditorState& state, ComponentId id) const;
    void applyTool(EditorState& state);

    Picker picker_;
    TransformTool tool_;
    std::optional<RenderTarget> target_;
    glm::vec2 regionMin_{0.0f};
    glm::vec2 regionSize_{0.0f};
    glm::ivec2 pixelOrigin_{0};
    glm::uvec2 pixelSize_{0u};
    bool moving_ = false;
    bool framed_ = false;
    std::uint32_t requestedSamples_ = 0;
    std::uint64_t lastSignature_ = 0;
    std::uint64_t framesReused_ = 0;
    bool drew_ = true;
    bool madeTarget_ = false;
};

}  // namespace sf::editor
