// engine/src/render/ui_pass.hpp: the editor's UI pass, recorded into the swapchain's images or into a
// HostFrame's (render/vulkan_interop.hpp). Private to engine/src/render.
#pragma once

#include <sketchform/render/vulkan_interop.hpp>

#include "vk_context.hpp"

#include <array>
#include <functional>
#include <span>

namespace sf::render {

// The render pass of the UI pass: one colour attachment in `format`, loaded, ending in `finalLayout`.
// Passes of one format made for different final layouts are compatible (Vulkan ignores layouts there).
// The swapchain's (sRGB) and the HostFrame's (UNORM) are not: Dear ImGui's pipeline is made for the one
// the editor presents with.
[[nodiscard]] Result<VkRenderPass> makeUiRenderPass(VkDevice device, VkFormat format,
                                                    VkImageLayout finalLayout);

struct UiPassTarget {
    VkImage image = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    VkFormat format = VK_FORMAT_UNDEFINED;  // of `image`: an underlay of this format and size is copied
};

// Fails, with the sentence the caller returns, for an underlay without a target, with one of another
// Context, or never rendered into.
[[nodiscard]] Result<void> checkUnderlays(const Context::Impl& context,
                                          std::span<const vulkan::Underlay> underlays);

// Records: `target.image` from `oldLayout` (its contents discarded) cleared to `clear`, each underlay
// copied (same size and format) or else blitted into its rectangle (clipped; the targets go TRANSFER_SRC and
// back to SHADER_READ_ONLY), then the render pass begun with `record` inside. The image ends in the render
// pass's final layout. Preconditions: every underlay has a target of this Context that has been rendered
// into.
void recordUiPass(VkCommandBuffer cmd, const UiPassTarget& target, VkImageLayout oldLayout,
                  std::array<float, 4> clear, std::span<const vulkan::Underlay> underlays,
                  const std::function<void(VkCommandBuffer)>& record);

}  // namespace sf::render
