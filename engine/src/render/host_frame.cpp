// The editor's frame drawn offscreen and read back (render/vulkan_interop.hpp's HostFrame).
#include <sketchform/render/vulkan_interop.hpp>

#include "barriers.hpp"
#include "ui_pass.hpp"
#include "vk_target.hpp"

namespace sf::vulkan {

using render::vkFail;

struct HostFrame::Impl {
    explicit Impl(Context::Impl& c) : context(&c) { ++context->liveChildren; }
    ~Impl() {
        if (context->device) {
            vkDeviceWaitIdle(context->device);  // the last frame may still be copying
            if (framebuffer) vkDestroyFramebuffer(context->device, framebuffer, nullptr);
            if (renderPass) vkDestroyRenderPass(context->device, renderPass, nullptr);
        }
        image.reset();
        readback.reset();
        --context->liveChildren;
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    Context::Impl* context;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    render::Image image;
    render::Buffer readback;
};

Result<HostFrame> HostFrame::create(Context& context, std::uint32_t width, std::uint32_t height) {
    Context::Impl& ctx = context.impl();
    const std::uint32_t limit = ctx.properties.limits.maxImageDimension2D;
    if (width < 1 || height < 1 || width > limit || height > limit) {
        return fail("a window frame of ", width, "x", height, " is outside 1..", limit, " pixels a side");
    }
    constexpr VkFormat kFormat = render::kHostFrameFormat;
    constexpr VkFormat kPassFormat = VK_FORMAT_B8G8R8A8_UNORM;  // the pass's view (see the header)
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physical, kFormat, &props);
    constexpr VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                            VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                            VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
    VkFormatProperties passProps;
    vkGetPhysicalDeviceFormatProperties(ctx.physical, kPassFormat, &passProps);
    constexpr VkFormatFeatureFlags passNeeded =
        VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
    if ((props.optimalTilingFeatures & needed) != needed ||
        (passProps.optimalTilingFeatures & passNeeded) != passNeeded) {
        return fail("device \"", ctx.info.name, "\" cannot draw B8G8R8A8_SRGB frames and copy them out");
    }
    auto impl = std::make_unique<Impl>(ctx);
    impl->width = width;
    impl->height = height;
    Result<VkRenderPass> pass =
        render::makeUiRenderPass(ctx.device, kPassFormat, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    if (!pass) return pass.error();
    impl->renderPass = *pass;
    render::ImageInfo info;
    info.width = width;
    info.height = height;
    info.format = kFormat;
    info.alternateFormat = kPassFormat;
    info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Result<render::Image> image = ctx.createImage(info);
    if (!image) return image.error();
    impl->image = std::move(*image);
    const VkImageView view = impl->image.alternateView();
    VkFramebufferCreateInfo fb{};
    fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb.renderPass = impl->renderPass;
    fb.attachmentCount = 1;
    fb.pAttachments = &view;
    fb.width = width;
    fb.height = height;
    fb.layers = 1;
    const VkResult r = vkCreateFramebuffer(ctx.device, &fb, nullptr, &impl->framebuffer);
    if (r != VK_SUCCESS) return vkFail("vkCreateFramebuffer", r);
    Result<render::Buffer> buffer = ctx.createBuffer(
        VkDeviceSize{width} * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, render::MemoryUse::Readback);
    if (!buffer) return buffer.error();
    impl->readback = std::move(*buffer);
    return HostFrame(std::move(impl));
}

HostFrame::HostFrame(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HostFrame::HostFrame(HostFrame&&) noexcept = default;
HostFrame& HostFrame::operator=(HostFrame&&) noexcept = default;
HostFrame::~HostFrame() = default;

VkRenderPass HostFrame::renderPass() const {
    return impl_->renderPass;
}
std::uint32_t HostFrame::width() const {
    return impl_->width;
}
std::uint32_t HostFrame::height() const {
    return impl_->height;
}

Result<const std::uint8_t*> HostFrame::draw(const std::function<void(VkCommandBuffer)>& record,
                                            std::array<float, 4> clear, std::span<const Underlay> underlays) {
    Impl& f = *impl_;
    Context::Impl& ctx = *f.context;
    if (Result<void> ok = render::checkUnderlays(ctx, underlays); !ok) return ok.error();
    Result<std::uint32_t> slot = ctx.beginFrame();
    if (!slot) return slot.error();
    VkCommandBuffer cmd = ctx.frames[*slot].commands;
    const VkExtent2D extent{f.width, f.height};
    render::recordUiPass(cmd, {f.image.get(), f.framebuffer, f.renderPass, extent, render::kHostFrameFormat},
                         VK_IMAGE_LAYOUT_UNDEFINED, clear, underlays, record);
    // The pass left the image in TRANSFER_SRC_OPTIMAL; its exit dependency made the colour writes
    // available to what follows, and this barrier orders the copy after them.
    render::recordBarrier(cmd, render::imageBarrier(f.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                    render::use::kColourWrite, render::use::kCopyRead));
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {f.width, f.height, 1};
    vkCmdCopyImageToBuffer(cmd, f.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, f.readback.get(), 1,
                           &region);
    render::recordBarrier(
        cmd, render::bufferBarrier(f.readback.get(), render::use::kCopyWrite, render::use::kHostRead));
    const std::uint64_t serial = ctx.useSerial();
    if (Result<void> submitted = ctx.submitFrame(*slot); !submitted) return submitted.error();
    if (Result<void> waited = ctx.waitFor(serial); !waited) return waited.error();
    return static_cast<const std::uint8_t*>(static_cast<const void*>(f.readback.mapped()));
}

}  // namespace sf::vulkan
