// sketchform/render/render_target.hpp: an offscreen colour + depth target, the destination of every frame
// (the headless path, and the editor's viewport, which is copied into its window: render/vulkan_interop.hpp).
//
// Who may include: render, editor, cli and their tests. Vulkan-free (see context.hpp).
//
// Contents: a single-sample colour image, VK_FORMAT_R8G8B8A8_SRGB, so readback bytes are ready for a PNG
// (sRGB). A single-sample frame's shaders write linear colour and the hardware stores it encoded. With
// samples > 1, frames are drawn into a multisampled R8G8B8A8_UNORM image whose samples the shaders write
// already encoded, resolved into the colour image through a UNORM view of it: the average of a pixel's
// samples is taken of encoded values, and lavapipe converts nothing per sample (engine/src/render/
// vk_target.hpp, kMultisampleFormat, says what that costs and changes); depth (D32_SFLOAT, else D16_UNORM)
// has the same sample count. After a frame the colour image is in SHADER_READ_ONLY_OPTIMAL, ready to be
// sampled or copied.
//
// Size: 1..maxImageDimension2D pixels a side (16384 on lavapipe); anything else is an error that says
// the limit. Samples: a power of two, 1..64; it is lowered to the largest count the device supports for
// both colour and depth at or below the request (lavapipe: 1 or 4), and samples() says which. A new size
// is a new target: drop the old one (its images are freed once the frames using them finish).
//
// Lifetime: destroy before the Context it came from.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/image.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace sf {

// The byte order of the colour image. Bgra (B8G8R8A8_SRGB, samples B8G8R8A8_UNORM) is the order of the
// editor's window images: a target drawn as a window underlay (render/vulkan_interop.hpp) of the same
// size is then copied into the window as it is, where an RGBA one is converted pixel by pixel (on
// lavapipe a shader draw: 1.7-2.6 ms for the viewport at 1600 x 900). upload() and readback() speak RGBA
// either way: a Bgra target swaps the bytes on the CPU.
enum class PixelOrder : std::uint8_t { Rgba, Bgra };

struct RenderTargetInfo {
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::uint32_t samples = 4;  // requested MSAA samples; 1 turns multisampling off
    PixelOrder order = PixelOrder::Rgba;
};

class RenderTarget {
public:
    [[nodiscard]] static Result<RenderTarget> create(Context& context, const RenderTargetInfo& info = {});

    RenderTarget(RenderTarget&&) noexcept;
    RenderTarget& operator=(RenderTarget&&) noexcept;
    ~RenderTarget();

    [[nodiscard]] std::uint32_t width() const;
    [[nodiscard]] std::uint32_t height() const;
    [[nodiscard]] std::uint32_t samples() const;  // the count in use, after clamping
    [[nodiscard]] PixelOrder order() const;

    // Replaces the target's colour with `image` (8-bit RGBA, sRGB-encoded, rows top first, exactly the
    // target's size), as if it had been rendered: a picture made on the CPU, then drawn as a window
    // underlay (render/vulkan_interop.hpp) or read back. Waits for the GPU. Fails, changing nothing, for
    // an image of another size.
    [[nodiscard]] Result<void> upload(const RgbaImage& image);
    // Copies the last frame rendered into this target to the CPU. Waits for the GPU (every frame
    // submitted so far finishes). Fails if nothing has been rendered into the target yet.
    [[nodiscard]] Result<RgbaImage> readback();

    // Streaming readback, for image sequences and video: queueReadback() records the copy of the last
    // frame rendered into this target as a frame of its own and returns without waiting for it (like
    // SceneRenderer::render, it waits only for the frame two submissions back), so the next frame can
    // be generated and drawn while this one is copied. takeReadback() returns the oldest queued copy,
    // waiting for that copy's frame only, never for the whole device. Copies come back in queueing
    // order. At most kMaxQueuedReadbacks may wait to be taken (queueReadback fails beyond that);
    // takeReadback fails when none is queued. queueReadback fails, like readback(), if nothing has been
    // rendered into the target. A typical loop: render frame n, queueReadback(), and once two are
    // queued take the oldest (frame n - 1) and write it; take what is left at the end.
    static constexpr std::size_t kMaxQueuedReadbacks = 4;
    [[nodiscard]] Result<void> queueReadback();
    [[nodiscard]] Result<RgbaImage> takeReadback();
    [[nodiscard]] std::size_t queuedReadbacks() const;

    struct Impl;
    [[nodiscard]] Impl& impl() { return *impl_; }

private:
    explicit RenderTarget(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf
