// The window's swapchain (render/swapchain.hpp) and the editor's Vulkan handles (render/vulkan_interop.hpp).
//
// Why rebuilds wait for the device: the old swapchain's images may still be read by a frame in flight
// and by presentation, which no fence tracks in core Vulkan (VK_EXT_swapchain_maintenance1 adds one;
// Mesa 22.3 does not have it). A rebuild happens on a resize, rarely enough that an idle wait costs
// nothing anyone sees, and it lets the old swapchain and its semaphores go at once instead of through
// the deferred deleter.
//
// Why the render-finished semaphores are per image, not per frame slot: a present's wait is not covered
// by the frame's fence, so a per-slot semaphore could be signalled again while the presentation engine
// still waits on it. Acquiring image i again means its last presentation has been consumed, so image
// i's semaphore is free then.
#include <sketchform/render/swapchain.hpp>
#include <sketchform/render/vulkan_interop.hpp>

#include "ui_pass.hpp"
#include "vk_target.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <optional>
#include <vector>

namespace sf {

using render::vkFail;

struct Swapchain::Impl {
    explicit Impl(Context::Impl& c) : context(&c) { ++context->liveChildren; }
    ~Impl() {
        if (context->device) {
            vkDeviceWaitIdle(context->device);
            destroySwapchain();
            for (VkSemaphore s : acquired) {
                if (s) vkDestroySemaphore(context->device, s, nullptr);
            }
            if (renderPass) vkDestroyRenderPass(context->device, renderPass, nullptr);
        }
        if (surface) vkDestroySurfaceKHR(context->instance, surface, nullptr);
        --context->liveChildren;
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    void destroySwapchain() {
        for (VkSemaphore s : rendered) vkDestroySemaphore(context->device, s, nullptr);
        rendered.clear();
        for (VkFramebuffer f : framebuffers) vkDestroyFramebuffer(context->device, f, nullptr);
        framebuffers.clear();
        for (VkImageView v : views) vkDestroyImageView(context->device, v, nullptr);
        views.clear();
        images.clear();
        if (swapchain) vkDestroySwapchainKHR(context->device, swapchain, nullptr);
        swapchain = VK_NULL_HANDLE;
        extent = {0, 0};
    }

    Result<void> build();
    Result<void> createRenderPass();
    // Acquires an image, records `record(cmd, image index)` into the frame's command buffer, submits it
    // (waiting for the acquire at `waitStage`) and presents. The shared body of both presents.
    using Recorder = std::function<void(VkCommandBuffer, std::uint32_t)>;
    Result<PresentResult> frame(VkPipelineStageFlags2 waitStage, const Recorder& record);

    Context::Impl* context;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format{};
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    std::vector<VkImage> images;
    std::vector<VkImageView> views;            // per image, for the framebuffers
    std::vector<VkFramebuffer> framebuffers;   // per image, of renderPass
    VkRenderPass renderPass = VK_NULL_HANDLE;  // the recorded (editor) path; kept across rebuilds
    std::vector<VkSemaphore> rendered;         // per image: the copy into it has finished (present waits)
    std::array<VkSemaphore, render::kFramesInFlight> acquired{};  // per frame slot: the image is ours
    std::uint32_t wantWidth = 0;
    std::uint32_t wantHeight = 0;
    bool stale = true;  // rebuild before the next acquire
    std::uint32_t builds = 0;
};

// (Re)builds the swapchain for the current surface size. Precondition: the device is idle (see above).
// A zero size leaves no swapchain (minimised).
Result<void> Swapchain::Impl::build() {
    VkSurfaceCapabilitiesKHR caps;
    VkResult r = vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context->physical, surface, &caps);
    if (r != VK_SUCCESS) return vkFail("vkGetPhysicalDeviceSurfaceCapabilitiesKHR", r);
    VkExtent2D size = caps.currentExtent;
    if (size.width == 0xFFFFFFFFu) {  // the surface takes the swapchain's size
        size.width = std::clamp(wantWidth, caps.minImageExtent.width, caps.maxImageExtent.width);
        size.height = std::clamp(wantHeight, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (size.width == 0 || size.height == 0 || wantWidth == 0 || wantHeight == 0) {
        destroySwapchain();
        stale = true;  // look again at the next present
        return {};
    }
    std::uint32_t count = std::max(caps.minImageCount + 1, 2u);
    if (caps.maxImageCount != 0) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR create{};
    create.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
    create.surface = surface;
    create.minImageCount = count;
    create.imageFormat = format.format;
    create.imageColorSpace = format.colorSpace;
    create.imageExtent = size;
    create.imageArrayLayers = 1;
    create.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    create.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    create.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                              ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                              : caps.currentTransform;
    create.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    for (VkCompositeAlphaFlagBitsKHR alpha :
         {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
          VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR}) {
        if (caps.supportedCompositeAlpha & alpha) {
            create.compositeAlpha = alpha;
            break;
        }
    }
    create.presentMode = presentMode;
    create.clipped = VK_TRUE;
    create.oldSwapchain = swapchain;
    VkSwapchainKHR next = VK_NULL_HANDLE;
    r = vkCreateSwapchainKHR(context->device, &create, nullptr, &next);
    destroySwapchain();  // the old one, retired by the create either way
    if (r != VK_SUCCESS) return vkFail("vkCreateSwapchainKHR", r);
    swapchain = next;
    extent = size;

    std::uint32_t imageCount = 0;
    vkGetSwapchainImagesKHR(context->device, swapchain, &imageCount, nullptr);
    images.resize(imageCount);
    r = vkGetSwapchainImagesKHR(context->device, swapchain, &imageCount, images.data());
    if (r != VK_SUCCESS) return vkFail("vkGetSwapchainImagesKHR", r);
    VkSemaphoreCreateInfo semaphore{};
    semaphore.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    for (std::uint32_t i = 0; i < imageCount; ++i) {
        VkSemaphore s = VK_NULL_HANDLE;
        r = vkCreateSemaphore(context->device, &semaphore, nullptr, &s);
        if (r != VK_SUCCESS) return vkFail("vkCreateSemaphore", r);
        rendered.push_back(s);
    }
    for (VkImage image : images) {
        VkImageViewCreateInfo view{};
        view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView v = VK_NULL_HANDLE;
        r = vkCreateImageView(context->device, &view, nullptr, &v);
        if (r != VK_SUCCESS) return vkFail("vkCreateImageView", r);
        views.push_back(v);
        VkFramebufferCreateInfo fb{};
        fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
        fb.renderPass = renderPass;
        fb.attachmentCount = 1;
        fb.pAttachments = &v;
        fb.width = size.width;
        fb.height = size.height;
        fb.layers = 1;
        VkFramebuffer f = VK_NULL_HANDLE;
        r = vkCreateFramebuffer(context->device, &fb, nullptr, &f);
        if (r != VK_SUCCESS) return vkFail("vkCreateFramebuffer", r);
        framebuffers.push_back(f);
    }
    stale = false;
    ++builds;
    return {};
}

Result<void> Swapchain::Impl::createRenderPass() {
    Result<VkRenderPass> pass =
        render::makeUiRenderPass(context->device, format.format, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    if (!pass) return pass.error();
    renderPass = *pass;
    return {};
}

const char* toString(PresentResult result) {
    switch (result) {
        case PresentResult::Presented:
            return "presented";
        case PresentResult::Minimised:
            return "minimised";
        case PresentResult::OutOfDate:
            return "out of date";
    }
    return "?";
}

Result<Swapchain> Swapchain::create(Context& context, std::uint64_t surfaceHandle,
                                    const SwapchainInfo& info) {
    Context::Impl& ctx = context.impl();
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    static_assert(sizeof surface <= sizeof surfaceHandle);
    std::memcpy(&surface, &surfaceHandle, sizeof surface);
    if (!surface) return fail("Swapchain::create was given a null surface");
    auto impl = std::make_unique<Impl>(ctx);
    impl->surface = surface;  // owned from here on, also on failure
    impl->wantWidth = info.width;
    impl->wantHeight = info.height;
    if (!ctx.swapchain) {
        return fail(
            "the Vulkan context was created without a swapchain: set ContextInfo::swapchain and the "
            "window system's instanceExtensions");
    }
    VkBool32 supported = VK_FALSE;
    VkResult r = vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical, ctx.queueFamily, surface, &supported);
    if (r != VK_SUCCESS) return vkFail("vkGetPhysicalDeviceSurfaceSupportKHR", r);
    if (!supported) return fail("device \"", ctx.info.name, "\" cannot present to this window's surface");

    std::uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    r = vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &count, formats.data());
    if (r != VK_SUCCESS && r != VK_INCOMPLETE) return vkFail("vkGetPhysicalDeviceSurfaceFormatsKHR", r);
    // The target holds sRGB-encoded bytes; an sRGB swapchain format keeps the blit colour-correct (it
    // decodes and re-encodes). Only formats a blit can write are candidates.
    const auto blittable = [&](VkFormat f) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(ctx.physical, f, &props);
        constexpr VkFormatFeatureFlags needed =
            VK_FORMAT_FEATURE_BLIT_DST_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
        return (props.optimalTilingFeatures & needed) == needed;
    };
    std::optional<VkSurfaceFormatKHR> chosen;
    for (const VkSurfaceFormatKHR& f : formats) {
        const bool srgb = f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB;
        if (srgb && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && blittable(f.format)) {
            chosen = f;
            break;
        }
    }
    for (const VkSurfaceFormatKHR& f : formats) {
        if (!chosen && blittable(f.format)) chosen = f;
    }
    if (!chosen) return fail("the window's surface offers no format that a blit can write");
    impl->format = *chosen;

    VkSurfaceCapabilitiesKHR caps;
    r = vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physical, surface, &caps);
    if (r != VK_SUCCESS) return vkFail("vkGetPhysicalDeviceSurfaceCapabilitiesKHR", r);
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) ||
        !(caps.supportedUsageFlags & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT)) {
        return fail("the window's surface does not allow drawing or copying into its images");
    }

    if (!info.vsync) {
        vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical, surface, &count, nullptr);
        std::vector<VkPresentModeKHR> modes(count);
        vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical, surface, &count, modes.data());
        for (VkPresentModeKHR mode : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
            if (std::find(modes.begin(), modes.end(), mode) != modes.end()) {
                impl->presentMode = mode;
                break;
            }
        }
    }

    VkSemaphoreCreateInfo semaphore{};
    semaphore.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    for (VkSemaphore& s : impl->acquired) {
        r = vkCreateSemaphore(ctx.device, &semaphore, nullptr, &s);
        if (r != VK_SUCCESS) return vkFail("vkCreateSemaphore", r);
    }
    if (Result<void> pass = impl->createRenderPass(); !pass) return pass.error();
    ctx.waitIdle();
    if (Result<void> built = impl->build(); !built) return built.error();
    return Swapchain(std::move(impl));
}

Swapchain::Swapchain(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Swapchain::Swapchain(Swapchain&&) noexcept = default;
Swapchain& Swapchain::operator=(Swapchain&&) noexcept = default;
Swapchain::~Swapchain() = default;

void Swapchain::resize(std::uint32_t width, std::uint32_t height) {
    Impl& s = *impl_;
    if (width == s.wantWidth && height == s.wantHeight && !s.stale) return;
    s.wantWidth = width;
    s.wantHeight = height;
    s.stale = true;
}

std::uint32_t Swapchain::width() const {
    return impl_->extent.width;
}
std::uint32_t Swapchain::height() const {
    return impl_->extent.height;
}
std::uint32_t Swapchain::imageCount() const {
    return static_cast<std::uint32_t>(impl_->images.size());
}
std::uint32_t Swapchain::builds() const {
    return impl_->builds;
}

Result<PresentResult> Swapchain::Impl::frame(VkPipelineStageFlags2 waitStage, const Recorder& record) {
    Context::Impl& ctx = *context;
    if (wantWidth == 0 || wantHeight == 0) return PresentResult::Minimised;
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (stale || !swapchain) {
            ctx.waitIdle();
            if (Result<void> built = build(); !built) return built.error();
            if (!swapchain) return PresentResult::Minimised;  // the surface itself is 0 x 0
        }
        Result<std::uint32_t> slot = ctx.beginFrame();
        if (!slot) return slot.error();
        const VkSemaphore acquiredNow = acquired[*slot];
        std::uint32_t index = 0;
        VkResult r =
            vkAcquireNextImageKHR(ctx.device, swapchain, UINT64_MAX, acquiredNow, VK_NULL_HANDLE, &index);
        if (r == VK_ERROR_OUT_OF_DATE_KHR) {
            // Nothing was acquired (the semaphore stays unsignalled); close the empty frame and rebuild.
            stale = true;
            if (Result<void> submitted = ctx.submitFrame(*slot); !submitted) return submitted.error();
            continue;
        }
        if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
            (void)ctx.submitFrame(*slot);
            return vkFail("vkAcquireNextImageKHR", r);
        }
        if (r == VK_SUBOPTIMAL_KHR) stale = true;  // show this one, rebuild for the next

        record(ctx.frames[*slot].commands, index);

        render::FrameSync sync;
        sync.wait = acquiredNow;
        sync.waitStage = waitStage;
        sync.signal = rendered[index];
        if (Result<void> submitted = ctx.submitFrame(*slot, sync); !submitted) return submitted.error();

        VkPresentInfoKHR presentInfo{};
        presentInfo.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
        presentInfo.waitSemaphoreCount = 1;
        presentInfo.pWaitSemaphores = &rendered[index];
        presentInfo.swapchainCount = 1;
        presentInfo.pSwapchains = &swapchain;
        presentInfo.pImageIndices = &index;
        r = vkQueuePresentKHR(ctx.queue, &presentInfo);
        if (r == VK_ERROR_OUT_OF_DATE_KHR) {
            stale = true;
            return PresentResult::OutOfDate;
        }
        if (r == VK_SUBOPTIMAL_KHR) {
            stale = true;
        } else if (r != VK_SUCCESS) {
            return vkFail("vkQueuePresentKHR", r);
        }
        return PresentResult::Presented;
    }
    return PresentResult::OutOfDate;
}

// The target, scaled to the window, is the frame's one underlay; nothing is drawn over it.
Result<PresentResult> Swapchain::present(RenderTarget& source) {
    Impl& s = *impl_;
    RenderTarget::Impl& t = source.impl();
    if (t.context != s.context) return fail("render target belongs to another Vulkan context");
    if (!t.rendered) return fail("nothing has been rendered into this render target yet");
    return s.frame(VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, [&](VkCommandBuffer cmd, std::uint32_t index) {
        const vulkan::Underlay whole{&source, 0, 0, s.extent.width, s.extent.height};  // the size as built
        render::recordUiPass(
            cmd, {s.images[index], s.framebuffers[index], s.renderPass, s.extent, s.format.format},
            VK_IMAGE_LAYOUT_UNDEFINED, {0.0f, 0.0f, 0.0f, 1.0f}, {&whole, 1}, [](VkCommandBuffer) {});
    });
}

namespace vulkan {

VkInstance instance(Context& context) {
    return context.impl().instance;
}
VkPhysicalDevice physicalDevice(Context& context) {
    return context.impl().physical;
}
VkDevice device(Context& context) {
    return context.impl().device;
}
VkQueue queue(Context& context) {
    return context.impl().queue;
}
std::uint32_t queueFamily(Context& context) {
    return context.impl().queueFamily;
}
VkRenderPass renderPass(Swapchain& swapchain) {
    return swapchain.impl().renderPass;
}
Result<PresentResult> presentRecorded(Swapchain& swapchain,
                                      const std::function<void(VkCommandBuffer)>& record,
                                      std::array<float, 4> clear, std::span<const Underlay> underlays) {
    Swapchain::Impl& s = swapchain.impl();
    if (Result<void> ok = render::checkUnderlays(*s.context, underlays); !ok) return ok.error();
    return s.frame(VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, [&](VkCommandBuffer cmd, std::uint32_t index) {
        render::recordUiPass(
            cmd, {s.images[index], s.framebuffers[index], s.renderPass, s.extent, s.format.format},
            VK_IMAGE_LAYOUT_UNDEFINED, clear, underlays, record);
    });
}
Result<void> submitAndWait(Context& context, const std::function<void(VkCommandBuffer)>& record) {
    return context.impl().submitAndWait(record);
}

}  // namespace vulkan
}  // namespace sf
