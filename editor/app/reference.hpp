// app/reference.hpp: reference images under the canvas (issue 17) without a window: reading a picture,
// where it lies on the canvas, moving, scaling and rotating it, and the lines that describe it. The
// placement itself is the Document's (scene/reference.hpp); window/canvas.cpp draws the pixels.
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Pictures are read with stb_image (PNG and JPEG; also whatever else it reads: BMP, TGA, GIF's first
// frame). Refused, with a sentence naming the file: one that cannot be read, one over
// kMaxReferenceFileBytes, one that is not a picture stb_image reads, and one wider or taller than
// kMaxReferenceSide pixels (checked from its header, before any pixel is decoded). A picture larger
// than the canvas needs is kept downscaled to kReferenceDisplaySide on its longer side (what the canvas
// shows: the interface's texture is shared with the font and stays within every GPU's limits).
#pragma once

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

// The interface draws into sRGB targets, which encode what they are given as linear light: a picture's
// sRGB bytes go into the interface texture decoded (this, per colour byte; alpha stays), so they show
// as they are in the file and blend over the canvas in linear light.
[[nodiscard]] std::uint8_t srgbToLinearByte(std::uint8_t srgb);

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
