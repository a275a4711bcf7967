// The editor's UI pass (render/vulkan_interop.hpp's presentRecorded and HostFrame): clear, underlays copied
// in, the caller's drawing on top, in one render pass. Shared by the swapchain and the offscreen frame.
#include "ui_pass.hpp"

#include "barriers.hpp"
#include "vk_target.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace sf::render {

// One colour attachment: loaded (recordUiPass has cleared it and copied the underlays in, and left it in
// COLOR_ATTACHMENT_OPTIMAL), drawn by the caller (Dear ImGui), left in `finalLayout`. The barrier before the
// pass orders it after the copies; the exit dependency makes the writes available to what follows
// (presentation or a copy).
Result<VkRenderPass> makeUiRenderPass(VkDevice device, VkFormat format, VkImageLayout finalLayout) {
    VkAttachmentDescription colour{};
    colour.format = format;
    colour.samples = VK_SAMPLE_COUNT_1_BIT;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    colour.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.finalLayout = finalLayout;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    VkSubpassDependency dependencies[2]{};
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstAccessMask = 0;
    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = 1;
    info.pAttachments = &colour;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass = VK_NULL_HANDLE;
    const VkResult r = vkCreateRenderPass(device, &info, nullptr, &pass);
    if (r != VK_SUCCESS) return vkFail("vkCreateRenderPass", r);
    return pass;
}

Result<void> checkUnderlays(const Context::Impl& context, std::span<const vulkan::Underlay> underlays) {
    for (const vulkan::Underlay& u : underlays) {
        if (!u.target) return fail("an underlay has no render target");
        const RenderTarget::Impl& t = u.target->impl();
        if (t.context != &context)
            return fail("an underlay's render target belongs to another Vulkan context");
        if (!t.rendered) return fail("an underlay's render target has never been rendered into");
    }
    return {};
}

void recordUiPass(VkCommandBuffer cmd, const UiPassTarget& target, VkImageLayout oldLayout,
                  std::array<float, 4> clear, std::span<const vulkan::Underlay> underlays,
                  const std::function<void(VkCommandBuffer)>& record) {
    // Everything copied this frame: the swapchain image (discarding its old contents) and the targets.
    std::vector<VkImageMemoryBarrier2> before;
    before.push_back(imageBarrier(target.image, oldLayout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                  use::kTransferWrite.stagesOnly(),  // the acquire's wait stage
                                  use::kTransferWrite));
    for (const vulkan::Underlay& u : underlays) {
        before.push_back(imageBarrier(u.target->impl().colour.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, use::kRenderedColour,
                                      use::kUnderlayRead));
    }
    recordBarriers(cmd, before);

    VkClearColorValue clearValue{};
    std::memcpy(clearValue.float32, clear.data(), sizeof clearValue.float32);
    const VkImageSubresourceRange range = wholeImage();
    vkCmdClearColorImage(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clearValue, 1, &range);
    // The clear and the blits write the same image: order them (a write-after-write hazard).
    recordMemoryBarrier(cmd, use::kTransferWrite, use::kTransferWrite);

    const auto extentW = static_cast<std::int64_t>(target.extent.width);
    const auto extentH = static_cast<std::int64_t>(target.extent.height);
    for (const vulkan::Underlay& u : underlays) {
        const RenderTarget::Impl& t = u.target->impl();
        // The destination rectangle clipped to the image; the source part that maps onto it.
        const std::int64_t x0 = std::clamp<std::int64_t>(u.x, 0, extentW);
        const std::int64_t y0 = std::clamp<std::int64_t>(u.y, 0, extentH);
        const std::int64_t x1 = std::clamp<std::int64_t>(std::int64_t{u.x} + u.width, 0, extentW);
        const std::int64_t y1 = std::clamp<std::int64_t>(std::int64_t{u.y} + u.height, 0, extentH);
        if (x1 <= x0 || y1 <= y0 || u.width == 0 || u.height == 0) continue;
        const double sx = static_cast<double>(t.width) / u.width;
        const double sy = static_cast<double>(t.height) / u.height;
        VkImageBlit region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.dstSubresource = region.srcSubresource;
        region.srcOffsets[0] = {static_cast<std::int32_t>(static_cast<double>(x0 - u.x) * sx),
                                static_cast<std::int32_t>(static_cast<double>(y0 - u.y) * sy), 0};
        region.srcOffsets[1] = {static_cast<std::int32_t>(static_cast<double>(x1 - u.x) * sx),
                                static_cast<std::int32_t>(static_cast<double>(y1 - u.y) * sy), 1};
        region.dstOffsets[0] = {static_cast<std::int32_t>(x0), static_cast<std::int32_t>(y0), 0};
        region.dstOffsets[1] = {static_cast<std::int32_t>(x1), static_cast<std::int32_t>(y1), 1};
        const bool sameSize = t.width == u.width && t.height == u.height;
        if (sameSize && t.colourFormat == target.format) {
            // A plain copy: no scaling, no conversion (a PixelOrder::Bgra target into a BGRA window).
            VkImageCopy copy{};
            copy.srcSubresource = region.srcSubresource;
            copy.dstSubresource = region.dstSubresource;
            copy.srcOffset = region.srcOffsets[0];
            copy.dstOffset = region.dstOffsets[0];
            copy.extent = {static_cast<std::uint32_t>(x1 - x0), static_cast<std::uint32_t>(y1 - y0), 1};
            vkCmdCopyImage(cmd, t.colour.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
            continue;
        }
        vkCmdBlitImage(cmd, t.colour.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                       sameSize ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
    }

    std::vector<VkImageMemoryBarrier2> after;
    after.push_back(imageBarrier(target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, use::kTransferWrite,
                                 use::kColourAttachment));
    for (const vulkan::Underlay& u : underlays) {
        after.push_back(imageBarrier(u.target->impl().colour.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                     use::kUnderlayRead.stagesOnly(), use::kSampled));
    }
    recordBarriers(cmd, after);

    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = target.renderPass;
    begin.framebuffer = target.framebuffer;
    begin.renderArea.extent = target.extent;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    record(cmd);
    vkCmdEndRenderPass(cmd);
}

}  // namespace sf::render
