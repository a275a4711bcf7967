#include <sketchform/render/render_target.hpp>

#include "barriers.hpp"
#include "vk_target.hpp"

#include <cstring>

namespace sf {

namespace {

// Records the copy of the target's colour image (SHADER_READ_ONLY_OPTIMAL, its resting layout after a
// frame) into `buffer`, returning the image to that layout, and makes the bytes available to the host.
void recordCopy(VkCommandBuffer cmd, const RenderTarget::Impl& t, VkBuffer buffer) {
    const VkImage image = t.colour.get();
    render::recordBarrier(cmd, render::imageBarrier(image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                    render::use::kRenderedColour, render::use::kCopyRead));

    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {t.width, t.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);

    // Back to the documented resting layout, and the copy's writes made available to the host: the
    // fence or queue wait that precedes the host's read then makes them visible (coherent memory).
    const VkImageMemoryBarrier2 back = render::imageBarrier(
        image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
        render::use::kCopyRead.stagesOnly(), render::use::kSampled);
    const VkBufferMemoryBarrier2 toHost =
        render::bufferBarrier(buffer, render::use::kCopyWrite, render::use::kHostRead);
    render::recordBarriers(cmd, {&back, 1}, {&toHost, 1});
}

}  // namespace

Result<RenderTarget> RenderTarget::create(Context& context, const RenderTargetInfo& info) {
    Context::Impl& ctx = context.impl();
    const std::uint32_t maxSide = ctx.properties.limits.maxImageDimension2D;
    if (info.width == 0 || info.height == 0) {
        return fail("render target of ", info.width, "x", info.height,
                    " pixels is empty: width and height must be at least 1");
    }
    if (info.width > maxSide || info.height > maxSide) {
        return fail("render target of ", info.width, "x", info.height, " pixels is larger than ",
                    ctx.info.name, " allows (", maxSide, " pixels a side)");
    }
    if (info.samples == 0 || info.samples > 64 || (info.samples & (info.samples - 1)) != 0) {
        return fail("render target samples must be a power of two from 1 to 64, not ", info.samples);
    }
    auto impl = std::make_unique<Impl>(ctx);
    impl->serial = ++ctx.targetsCreated;
    impl->width = info.width;
    impl->height = info.height;
    const VkSampleCountFlags supported = ctx.properties.limits.framebufferColorSampleCounts &
                                         ctx.properties.limits.framebufferDepthSampleCounts;
    std::uint32_t samples = info.samples;
    while (samples > 1 && !(supported & samples)) samples >>= 1;
    impl->samples = static_cast<VkSampleCountFlagBits>(samples);

    impl->order = info.order;
    if (info.order == PixelOrder::Bgra) {
        impl->colourFormat = render::kBgraColourFormat;
        impl->multisampleFormat = render::kBgraMultisampleFormat;
    }
    render::ImageInfo colour;
    colour.width = info.width;
    colour.height = info.height;
    colour.format = impl->colourFormat;
    colour.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                   VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    // Multisampled frames are drawn sRGB-encoded into UNORM samples and resolved through a UNORM view
    // of this sRGB image, so its bytes are sRGB either way (render::kMultisampleFormat).
    if (samples > 1) colour.alternateFormat = impl->multisampleFormat;
    Result<render::Image> image = ctx.createImage(colour);
    if (!image) return image.error();
    impl->colour = std::move(*image);

    if (samples > 1) {
        render::ImageInfo multisample = colour;
        multisample.format = impl->multisampleFormat;
        multisample.alternateFormat = VK_FORMAT_UNDEFINED;
        multisample.samples = impl->samples;
        // Copied to and from a renderer's static layer (render/scene_renderer.hpp), so not transient,
        // where a layer can be made (its depth too).
        multisample.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        multisample.usage |= ctx.depthCopies
                                 ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT
                                 : VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
        image = ctx.createImage(multisample);
        if (!image) return image.error();
        impl->multisample = std::move(*image);
    }

    render::ImageInfo depth = colour;
    depth.format = ctx.depthFormat;
    depth.alternateFormat = VK_FORMAT_UNDEFINED;
    depth.samples = impl->samples;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth.usage |= ctx.depthCopies ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT
                                   : VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    image = ctx.createImage(depth);
    if (!image) return image.error();
    impl->depth = std::move(*image);
    return RenderTarget(std::move(impl));
}

RenderTarget::RenderTarget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RenderTarget::RenderTarget(RenderTarget&&) noexcept = default;
RenderTarget& RenderTarget::operator=(RenderTarget&&) noexcept = default;
RenderTarget::~RenderTarget() = default;

std::uint32_t RenderTarget::width() const {
    return impl_->width;
}
std::uint32_t RenderTarget::height() const {
    return impl_->height;
}
std::uint32_t RenderTarget::samples() const {
    return static_cast<std::uint32_t>(impl_->samples);
}
PixelOrder RenderTarget::order() const {
    return impl_->order;
}

namespace {

// Copies `bytes` of 8-bit, four-channel pixels, swapping the first and third channel of each for a Bgra
// target (RGBA <-> BGRA: the same swap both ways).
void copyPixels(void* to, const void* from, std::size_t bytes, PixelOrder order) {
    if (order == PixelOrder::Rgba) {
        std::memcpy(to, from, bytes);
        return;
    }
    auto* dst = static_cast<std::uint8_t*>(to);
    const auto* src = static_cast<const std::uint8_t*>(from);
    for (std::size_t i = 0; i + 3 < bytes; i += 4) {
        dst[i] = src[i + 2];
        dst[i + 1] = src[i + 1];
        dst[i + 2] = src[i];
        dst[i + 3] = src[i + 3];
    }
}

}  // namespace

Result<void> RenderTarget::upload(const RgbaImage& image) {
    Impl& t = *impl_;
    if (image.width != t.width || image.height != t.height ||
        image.pixels.size() != std::size_t{t.width} * t.height * 4) {
        return fail("an upload of ", image.width, " x ", image.height, " pixels (", image.pixels.size(),
                    " bytes) into a ", t.width, " x ", t.height, " render target");
    }
    Context::Impl& ctx = *t.context;
    Result<render::Buffer> staging =
        ctx.createBuffer(image.pixels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, render::MemoryUse::Upload);
    if (!staging) return staging.error();
    if (!staging->writable()) return fail("no host-coherent memory to upload a picture through");
    copyPixels(staging->mapped(), image.pixels.data(), image.pixels.size(), t.order);
    const VkImage colour = t.colour.get();
    const VkBuffer buffer = staging->get();
    const bool rendered = t.rendered;
    Result<void> done = ctx.submitAndWait([&](VkCommandBuffer cmd) {
        // Whatever was there is replaced whole: its old contents (and layout) are discarded. The source
        // scope is every way a frame still in flight may use it (drawn into, sampled, blitted into a
        // window, copied out), so the copy waits for those (write after read).
        constexpr render::Use kAnyUse{
            render::use::kRenderedColour.stages | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
            render::use::kRenderedColour.access};
        render::recordBarrier(
            cmd, render::imageBarrier(
                     colour, rendered ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kAnyUse, render::use::kCopyWrite));
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {t.width, t.height, 1};
        vkCmdCopyBufferToImage(cmd, buffer, colour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        // The resting layout of a rendered target, for the next frame's copy or sampling.
        render::recordBarrier(cmd, render::imageBarrier(colour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                        render::use::kCopyWrite, render::use::kUnderlayRead));
    });
    if (!done) return done.error();
    t.rendered = true;
    return {};
}

Result<RgbaImage> RenderTarget::readback() {
    Impl& t = *impl_;
    if (!t.rendered) return fail("nothing has been rendered into this render target yet");
    Context::Impl& ctx = *t.context;
    const VkDeviceSize bytes = VkDeviceSize{t.width} * t.height * 4;
    if (!t.readback) {
        Result<render::Buffer> buffer =
            ctx.createBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, render::MemoryUse::Readback);
        if (!buffer) return buffer.error();
        t.readback = std::move(*buffer);
    }
    const VkBuffer buffer = t.readback.get();
    Result<void> done = ctx.submitAndWait([&](VkCommandBuffer cmd) { recordCopy(cmd, t, buffer); });
    if (!done) return done.error();
    RgbaImage out;
    out.width = t.width;
    out.height = t.height;
    out.pixels.resize(static_cast<std::size_t>(bytes));
    copyPixels(out.pixels.data(), t.readback.mapped(), out.pixels.size(), t.order);
    return out;
}

Result<void> RenderTarget::queueReadback() {
    Impl& t = *impl_;
    if (!t.rendered) return fail("nothing has been rendered into this render target yet");
    if (t.queued.size() >= kMaxQueuedReadbacks) {
        return fail("already ", kMaxQueuedReadbacks,
                    " readbacks wait to be taken: call takeReadback() first");
    }
    Context::Impl& ctx = *t.context;
    Impl::Queued q;
    if (!t.spareReadbacks.empty()) {
        q.buffer = std::move(t.spareReadbacks.back());
        t.spareReadbacks.pop_back();
    } else {
        Result<render::Buffer> buffer =
            ctx.createBuffer(VkDeviceSize{t.width} * t.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             render::MemoryUse::Readback);
        if (!buffer) return buffer.error();
        q.buffer = std::move(*buffer);
    }
    Result<std::uint32_t> slot = ctx.beginFrame();
    if (!slot) {
        t.spareReadbacks.push_back(std::move(q.buffer));
        return slot.error();
    }
    recordCopy(ctx.frames[*slot].commands, t, q.buffer.get());
    q.serial = ctx.useSerial();
    if (Result<void> submitted = ctx.submitFrame(*slot); !submitted) {
        t.spareReadbacks.push_back(std::move(q.buffer));
        return submitted.error();
    }
    t.queued.push_back(std::move(q));
    return {};
}

Result<RgbaImage> RenderTarget::takeReadback() {
    Impl& t = *impl_;
    if (t.queued.empty()) return fail("no readback is queued on this render target");
    Impl::Queued q = std::move(t.queued.front());
    t.queued.pop_front();
    if (Result<void> waited = t.context->waitFor(q.serial); !waited) return waited.error();
    RgbaImage out;
    out.width = t.width;
    out.height = t.height;
    out.pixels.resize(std::size_t{t.width} * t.height * 4);
    copyPixels(out.pixels.data(), q.buffer.mapped(), out.pixels.size(), t.order);
    t.spareReadbacks.push_back(std::move(q.buffer));
    return out;
}

std::size_t RenderTarget::queuedReadbacks() const {
    return impl_->queued.size();
}

}  // namespace sf
