// sketchform/render/vulkan_interop.hpp: the Vulkan handles behind a Context, for the editor only.
//
// Who may include: editor/ (which needs them for glfwCreateWindowSurface and Dear ImGui's Vulkan backend)
// and tests/render. Nothing else: it includes <vulkan/vulkan.h>, and DESIGN.md keeps Vulkan inside render
// and editor. A target that includes it links Vulkan::Vulkan itself.
//
// The handles stay owned by the Context: do not destroy them, and do not use them after the Context is
// destroyed. Work submitted to the queue by the caller must be finished (vkQueueWaitIdle, or a fence the
// caller waits) before the Context or any render object is destroyed, and must not be submitted while
// another thread calls into render: the Context uses the queue from the caller's thread only.
#pragma once

#include <sketchform/render/context.hpp>

#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstring>

namespace sf::vulkan {

[[nodiscard]] VkInstance instance(Context& context);
[[nodiscard]] VkPhysicalDevice physicalDevice(Context& context);
[[nodiscard]] VkDevice device(Context& context);
[[nodiscard]] VkQueue queue(Context& context);  // the one graphics queue (it also presents)
[[nodiscard]] std::uint32_t queueFamily(Context& context);

// VkSurfaceKHR as the opaque handle Swapchain::create takes (a pointer on 64-bit builds, a 64-bit
// integer on 32-bit ones: both fit).
[[nodiscard]] inline std::uint64_t surfaceHandle(VkSurfaceKHR surface) {
    static_assert(sizeof(VkSurfaceKHR) <= sizeof(std::uint64_t));
    std::uint64_t handle = 0;
    std::memcpy(&handle, &surface, sizeof surface);
    return handle;
}

}  // namespace sf::vulkan
