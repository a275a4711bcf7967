// sketchform/render/swapchain.hpp: a window's swapchain, which shows a RenderTarget's picture on screen
// (the windowed path of DESIGN.md's last box; the editor's window uses it). Vulkan-free (see context.hpp):
// the window's surface comes in as an opaque 64-bit handle.
//
// Who may include: render, editor and their tests. The editor creates the surface (glfwCreateWindowSurface
// with render/vulkan_interop.hpp's instance) and passes it as vulkan::surfaceHandle(surface).
//
// Needs a Context created with ContextInfo::swapchain and the instance extensions of the window system
// in ContextInfo::instanceExtensions (VK_KHR_surface plus the platform's, e.g. VK_KHR_xcb_surface, or
// what glfwGetRequiredInstanceExtensions returns).
//
// The editor draws its window with Dear ImGui instead: render/vulkan_interop.hpp's presentRecorded.
//
// Frames: present(target) acquires the next swapchain image, copies the target's last frame into it
// (scaled with linear filtering when the sizes differ; both images are sRGB), and presents it. Like
// SceneRenderer::render it waits only for the frame two submissions back, never for the device.
//
// Size: resize(w, h) tells the window's new framebuffer size in pixels; the swapchain is rebuilt at the
// next present (after waiting for the device to go idle, so the old images are out of use). It is also
// rebuilt when Vulkan reports it out of date or suboptimal (a resize the window system saw first): an
// out-of-date acquire is retried once on a rebuilt swapchain within the same present. When the surface
// allows any size, the one given to create/resize is used, clamped to the surface's limits; otherwise
// the surface's own size wins. A zero width or height means minimised: present does nothing and
// returns Minimised (no frame is submitted), until a non-zero size comes back.
//
// Errors: a Context without ContextInfo::swapchain, a null surface, a queue that cannot present to the
// surface, a surface with no format a blit can write, and failed Vulkan calls are errors that say which.
// present fails for a target from another Context or one never rendered into.
//
// Ownership and lifetime: the Swapchain owns the surface from create() on (also when create fails, so
// the caller never destroys it) and destroys it after its swapchain, when it is destroyed. Destroy it
// before its Context and after the last present; it waits for the device to go idle.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/render_target.hpp>

#include <cstdint>
#include <memory>

namespace sf {

struct SwapchainInfo {
    std::uint32_t width = 1280;  // the window's framebuffer size, pixels; 0 means minimised
    std::uint32_t height = 720;
    bool vsync = true;  // FIFO (every device has it); false: mailbox, else immediate, else FIFO
};

enum class PresentResult : std::uint8_t {
    Presented,  // the picture was queued for display
    Minimised,  // zero size: nothing was done
    OutOfDate,  // the surface changed twice in a row; nothing shown; the next present rebuilds again
};
[[nodiscard]] const char* toString(PresentResult result);

class Swapchain {
public:
    [[nodiscard]] static Result<Swapchain> create(Context& context, std::uint64_t surface,
                                                  const SwapchainInfo& info = {});

    Swapchain(Swapchain&&) noexcept;
    Swapchain& operator=(Swapchain&&) noexcept;
    ~Swapchain();

    // The window's new framebuffer size in pixels (0 x 0 or any zero: minimised). Takes effect at the
    // next present.
    void resize(std::uint32_t width, std::uint32_t height);
    [[nodiscard]] Result<PresentResult> present(RenderTarget& source);

    // The current swapchain images' size (0 x 0 while minimised or before the first build), how many
    // images it has, and how many times it has been built (1 after create, unless created minimised).
    [[nodiscard]] std::uint32_t width() const;
    [[nodiscard]] std::uint32_t height() const;
    [[nodiscard]] std::uint32_t imageCount() const;
    [[nodiscard]] std::uint32_t builds() const;

    struct Impl;
    [[nodiscard]] Impl& impl() { return *impl_; }

private:
    explicit Swapchain(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf
