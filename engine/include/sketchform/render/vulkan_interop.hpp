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

#include <sketchform/core/result.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/render_target.hpp>
#include <sketchform/render/swapchain.hpp>

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <span>

namespace sf::vulkan {

[[nodiscard]] VkInstance instance(Context& context);
[[nodiscard]] VkPhysicalDevice physicalDevice(Context& context);
[[nodiscard]] VkDevice device(Context& context);
[[nodiscard]] VkQueue queue(Context& context);  // the one graphics queue (it also presents)
[[nodiscard]] std::uint32_t queueFamily(Context& context);

// Records `record` into a one-time command buffer, submits it after every frame so far and waits for the
// queue to go idle (the font upload of Dear ImGui's backend). Fails for a failed Vulkan call.
[[nodiscard]] Result<void> submitAndWait(Context& context,
                                         const std::function<void(VkCommandBuffer)>& record);

// --- The editor's window frame: a picture the caller draws (Dear ImGui) over render targets copied in.
//
// Why the viewport is copied under the UI rather than sampled as an ImGui image: Debian's Dear ImGui 1.86
// binds textures as VkDescriptorSets of its own set layout, which has an immutable sampler that the
// backend does not expose, so a set made from any other layout is not compatible with its pipeline
// layout (and has no AddTexture to make one). A blit of the target into the window's image, with the
// viewport's ImGui window left transparent over it, shows the same picture, costs one copy instead of
// a textured draw, and needs no descriptor sets at all.
//
// renderPass(): one colour attachment in the swapchain's format, loaded, ending in PRESENT_SRC_KHR, one
// subpass. ImGui_ImplVulkan_Init takes it. It lives as long as the Swapchain and stays the same across
// rebuilds (the format never changes), so pipelines made for it stay valid.
//
// An Underlay is a target copied into a rectangle of the window (swapchain pixels, +y down, clipped to
// the image; scaled with linear filtering when the sizes differ).
[[nodiscard]] VkRenderPass renderPass(Swapchain& swapchain);

struct Underlay {
    RenderTarget* target = nullptr;
    std::int32_t x = 0;
    std::int32_t y = 0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};
// Like Swapchain::present (acquire, rebuild on resize or out of date, Minimised at zero size, frames in
// flight): clears the acquired image to `clear` (RGBA in the image's encoding: linear for an sRGB
// format), copies each underlay in (later ones on top), then calls `record` once inside renderPass()
// to draw on top, and presents. `record` must not submit or begin another render pass. Fails, drawing
// nothing, for an underlay without a target, from another Context, or never rendered into.
[[nodiscard]] Result<PresentResult> presentRecorded(Swapchain& swapchain,
                                                    const std::function<void(VkCommandBuffer)>& record,
                                                    std::array<float, 4> clear,
                                                    std::span<const Underlay> underlays = {});

// VkSurfaceKHR as the opaque handle Swapchain::create takes (a pointer on 64-bit builds, a 64-bit
// integer on 32-bit ones: both fit).
[[nodiscard]] inline std::uint64_t surfaceHandle(VkSurfaceKHR surface) {
    static_assert(sizeof(VkSurfaceKHR) <= sizeof(std::uint64_t));
    std::uint64_t handle = 0;
    std::memcpy(&handle, &surface, sizeof surface);
    return handle;
}

// --- The same frame drawn offscreen and read back to the host, for a window that presents it without
// Vulkan's window system integration (the editor on a CPU device under X11: lavapipe's X11 presentation
// in Mesa 22.3 sends each frame through the X socket, and past about 4 MB a frame that costs 20 ms and
// more; the editor puts the pixels through MIT-SHM itself).
//
// The image is VK_FORMAT_B8G8R8A8_SRGB: in memory each pixel is B, G, R, A, the byte order of a 24- or
// 32-bit X TrueColor ZPixmap on a little-endian machine, sRGB-encoded as the screen expects. Rows are
// width * 4 bytes, top row first.
//
// The pass draws through a B8G8R8A8_UNORM view of that image: what `record` writes is stored as it is,
// not encoded, so its colours must be sRGB-encoded already (the editor encodes Dear ImGui's vertex
// colours before drawing them, editor/window/frame_loop.cpp), and blending happens on encoded values.
// The clear and the underlays still go through the sRGB image, as for presentRecorded. Why: lavapipe
// converts every blended pixel from sRGB and back, which cost 3 ms of a 1600 x 900 editor frame.
class HostFrame {
public:
    // Fails for a size outside 1..maxImageDimension2D, a device that cannot render to or copy from the
    // format, or failed Vulkan calls.
    [[nodiscard]] static Result<HostFrame> create(Context& context, std::uint32_t width,
                                                  std::uint32_t height);
    HostFrame(HostFrame&&) noexcept;
    HostFrame& operator=(HostFrame&&) noexcept;
    ~HostFrame();

    // The pass ImGui_ImplVulkan_Init takes (compatible with every HostFrame's, whatever its size).
    [[nodiscard]] VkRenderPass renderPass() const;
    [[nodiscard]] std::uint32_t width() const;
    [[nodiscard]] std::uint32_t height() const;

    // Draws a frame as presentRecorded does (clear, underlays, `record` inside renderPass()), copies it
    // to host memory and waits for that frame only. Returns the pixels, valid until the next draw or the
    // HostFrame's destruction. Same failures as presentRecorded for the underlays.
    [[nodiscard]] Result<const std::uint8_t*> draw(const std::function<void(VkCommandBuffer)>& record,
                                                   std::array<float, 4> clear,
                                                   std::span<const Underlay> underlays = {});

    struct Impl;

private:
    explicit HostFrame(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf::vulkan
