// engine/src/render/vk_target.hpp: the Vulkan side of RenderTarget. Private to engine/src/render.
#pragma once

#include <sketchform/render/render_target.hpp>

#include "vk_context.hpp"

#include <deque>
#include <vector>

namespace sf {

namespace render {
// A target's colour: sRGB, read back and sampled as such. Single-sample frames draw into it directly
// (linear shader output, encoded by the attachment).
inline constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_SRGB;
// A multisampled frame's samples: UNORM holding sRGB-encoded values (the shaders encode once per pixel,
// shaders/common.glsl encodeSrgb), resolved through a UNORM view of the sRGB colour image. The average
// is then taken of encoded values, not of linear light. Why: lavapipe converts every sample to and from
// sRGB when drawing into and resolving an sRGB multisampled image, which cost about a quarter of a 4x
// frame (README, "Rendering on lavapipe").
inline constexpr VkFormat kMultisampleFormat = VK_FORMAT_R8G8B8A8_UNORM;
// The same two for PixelOrder::Bgra: a window's own format, so a viewport is copied into its window
// instead of converted pixel by pixel (render/ui_pass.cpp).
inline constexpr VkFormat kBgraColourFormat = VK_FORMAT_B8G8R8A8_SRGB;
inline constexpr VkFormat kBgraMultisampleFormat = VK_FORMAT_B8G8R8A8_UNORM;
// The editor's MIT-SHM frame (render/host_frame.cpp): X's byte order, sRGB.
inline constexpr VkFormat kHostFrameFormat = kBgraColourFormat;
}  // namespace render

struct RenderTarget::Impl {
    explicit Impl(Context::Impl& c) : context(&c) { ++context->liveChildren; }
    ~Impl() { --context->liveChildren; }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    Context::Impl* context;
    // Unique among the context's targets (never reused, unlike an address): what a renderer's static layer
    // was drawn for.
    std::uint64_t serial = 0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    PixelOrder order = PixelOrder::Rgba;
    VkFormat colourFormat = render::kColourFormat;            // of `colour`
    VkFormat multisampleFormat = render::kMultisampleFormat;  // of `multisample`, and `colour`'s UNORM view
    render::Image colour;                                     // single-sample, what is read back and sampled
    render::Image multisample;  // samples > 1 only: drawn into, resolved into `colour`
    render::Image depth;
    // The image a frame's colour is drawn into: `multisample`, else `colour`.
    [[nodiscard]] const render::Image& drawnColour() const { return multisample ? multisample : colour; }
    [[nodiscard]] VkFormat drawnFormat() const { return multisample ? multisampleFormat : colourFormat; }
    render::Buffer readback;  // created on the first readback
    // Streaming readbacks (queueReadback): copies in flight, oldest first, and buffers free for reuse.
    struct Queued {
        render::Buffer buffer;
        std::uint64_t serial = 0;  // the frame that copies into it
    };
    std::deque<Queued> queued;
    std::vector<render::Buffer> spareReadbacks;
    bool rendered = false;  // a frame has been submitted into it (colour is SHADER_READ_ONLY_OPTIMAL)
};

}  // namespace sf
