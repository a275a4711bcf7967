// app/reference.hpp: reference images under the canvas (issue 17) without a window: reading a picture,
// where it lies on the canvas, moving, scaling and rotating it, and the lines that describe it. The
// placement itself is the Document's (scene/reference.hpp); composeReferenceLayer makes what the canvas
// shows, which the window copies in under its grid and curves (window/reference_images.cpp).
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Pictures are read with stb_image (PNG and JPEG; also whatever else it reads: BMP, TGA, GIF's first
// frame). Refused, with a sentence naming the file: one that cannot be read, one over
// kMaxReferenceFileBytes, one that is not a picture stb_image reads, and one wider or taller than
// kMaxReferenceSide pixels (checked from its header, before any pixel is decoded). A picture larger
// than the canvas needs is kept downscaled to kReferenceDisplaySide on its longer side (16 MiB at most
// in memory, and finer than any canvas shows it).
#pragma once

#include "app/canvas_view.hpp"

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/polyline.hpp>
#include <sketchform/scene/document.hpp>
#include <sketchform/scene/reference.hpp>

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sf::editor {

inline constexpr int kMaxReferenceSide = 8192;  // pixels, either side: at most 256 MiB decoded
inline constexpr std::size_t kMaxReferenceFileBytes = std::size_t{256} << 20;  // 256 MiB
inline constexpr int kReferenceDisplaySide = 2048;                             // pixels kept, longer side

// The view the canvas shows for the component it shows (null: nothing selected, where a stroke makes
// a lathe): the sweep view for a sweep, the lathe view otherwise.
[[nodiscard]] ReferenceView referenceViewFor(const Component* shown);

// A decoded picture, 8-bit RGBA rows top to bottom, at most `maxSide` on its longer side.
struct ReferencePixels {
    int width = 0;
    int height = 0;
    int sourceWidth = 0;  // the file's own size, before downscaling
    int sourceHeight = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4
    [[nodiscard]] float aspect() const {
        return height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f;
    }
};
// Decodes the bytes of a picture file; `source` names it in messages. `maxSide` is clamped to 1..
// kMaxReferenceSide.
[[nodiscard]] Result<ReferencePixels> decodeReferencePixels(std::span<const std::uint8_t> bytes,
                                                            std::string_view source,
                                                            int maxSide = kReferenceDisplaySide);
// Reads and decodes a picture file (at most kMaxReferenceFileBytes).
[[nodiscard]] Result<ReferencePixels> loadReferencePixels(const std::filesystem::path& path,
                                                          int maxSide = kReferenceDisplaySide);
// The picture's size from its header alone (for `info`), or why it cannot be read.
struct ReferenceSize {
    int width = 0;
    int height = 0;
};
[[nodiscard]] Result<ReferenceSize> referenceSize(const std::filesystem::path& path);

// The canvas's picture layer: the canvas's background with the picture over it, as the window shows it
// under the grid and the curves, composed on the CPU for a canvas of width x height framebuffer pixels
// (`pixelScale` of them to a window pixel, the unit of `view`). Bilinear in linear light, blended at the
// picture's opacity (times its own alpha) over `background` (linear RGB, 0..1); 8-bit sRGB-encoded RGBA
// rows, top first, in the result's rgba (its sourceWidth and sourceHeight are left 0). The window
// uploads it and copies it in each frame: drawing the picture as a texture instead costs lavapipe about
// 2.5 ms every frame, this costs only when the view or the picture changes. An empty canvas size gives
// an empty layer; a hidden or empty picture, or one with no pixels, gives the background alone.
[[nodiscard]] ReferencePixels composeReferenceLayer(const ReferencePixels& picture,
                                                    const ReferenceImage& image, const CanvasView& view,
                                                    int width, int height, float pixelScale,
                                                    const std::array<float, 3>& background);

// The picture's corners on the canvas (canvas units, +y up), in the picture's own order: top left, top
// right, bottom right, bottom left. `aspect` is its width over its height (non-finite or <= 0: 1).
[[nodiscard]] std::array<glm::vec2, 4> referenceCorners(const ReferenceImage& image, float aspect);
// The outline through those corners, closed: what Home frames along with the curves.
[[nodiscard]] Polyline referenceOutline(const ReferenceImage& image, float aspect);
// Whether a canvas point lies on the picture (inside its rotated rectangle).
[[nodiscard]] bool referenceContains(const ReferenceImage& image, float aspect, glm::vec2 point);

// A newly chosen picture: centred at `canvasCentre`, kNewReferenceFraction of `visibleHeight` (the
// canvas height in canvas units) tall, upright, at kNewReferenceOpacity, shown. A non-finite or
// non-positive height gives the default height (2 units); the centre is clamped to the limits.
inline constexpr float kNewReferenceFraction = 0.8f;
inline constexpr float kNewReferenceOpacity = 0.5f;
[[nodiscard]] ReferenceImage placedReference(std::filesystem::path path, glm::vec2 canvasCentre,
                                             float visibleHeight);

// Adjustments, each returning the new placement held inside validateReference's limits (a move past
// the edge stops there, a scale below the minimum height stays at it); non-finite input returns the
// placement unchanged.
[[nodiscard]] ReferenceImage movedReference(ReferenceImage image, glm::vec2 deltaCanvas);
// Scales about a canvas point, which stays where it is on the picture.
[[nodiscard]] ReferenceImage scaledReference(ReferenceImage image, glm::vec2 about, float factor);
// Rotates counter-clockwise about a canvas point; the angle is kept in -180..180.
[[nodiscard]] ReferenceImage rotatedReference(ReferenceImage image, glm::vec2 about, float degrees);

// One line for `info` and the status line: "lathe view: ref/vase.png (1024 x 1536), centre (0, 1.5),
// height 3, rotation 0, opacity 0.5, shown". The path is shown relative to `folder` when given; `size`
// null for a picture that cannot be read, with `problem` (its reason) in its place.
[[nodiscard]] std::string describeReference(ReferenceView view, const ReferenceImage& image,
                                            const std::filesystem::path& folder, const ReferenceSize* size,
                                            std::string_view problem = {});

}  // namespace sf::editor
