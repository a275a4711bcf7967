// engine/src/render/vk_context.hpp: the Vulkan side of Context, and the move-only RAII handles every
// renderer object is made of. Private to engine/src/render (the one place that includes Vulkan besides
// the editor).
//
// Handles never destroy at once: their destructor queues the destruction on the Context's DeferredDeleter
// with the serial of the most recent frame that may use them (the frame being recorded, else the last
// submitted one), and it runs once that frame's fence has been waited (beginFrame) or the device is idle.
// Buffers also give their sub-allocation back at that moment, not before, since the GPU may still read it.
#pragma once

#include <sketchform/render/context.hpp>
#include <sketchform/render/deferred.hpp>
#include <sketchform/render/sub_allocator.hpp>

#include <vulkan/vulkan.h>

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <utility>

namespace sf::render {

inline constexpr std::uint32_t kFramesInFlight = 2;

[[nodiscard]] const char* toString(VkResult result);
// "<what> failed: VK_ERROR_..."
[[nodiscard]] Error vkFail(const char* what, VkResult result);

// A move-only owner of one Vulkan object destroyed by `Destroy(device, handle, nullptr)`, deferred.
template <class T>
using DestroyFn = void (*)(VkDevice, T, const VkAllocationCallbacks*);

template <class T, DestroyFn<T> Destroy>
class Unique {
public:
    Unique() = default;
    Unique(Context::Impl& context, T handle) : context_(&context), handle_(handle) {}
    Unique(Unique&& other) noexcept
        : context_(other.context_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
    Unique& operator=(Unique&& other) noexcept {
        if (this != &other) {
            reset();
            context_ = other.context_;
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    Unique(const Unique&) = delete;
    Unique& operator=(const Unique&) = delete;
    ~Unique() { reset(); }

    void reset();
    [[nodiscard]] T get() const { return handle_; }
    explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

private:
    Context::Impl* context_ = nullptr;
    T handle_ = VK_NULL_HANDLE;
};

using UniquePipeline = Unique<VkPipeline, vkDestroyPipeline>;
using UniquePipelineLayout = Unique<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniqueDescriptorSetLayout = Unique<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueDescriptorPool = Unique<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniqueShaderModule = Unique<VkShaderModule, vkDestroyShaderModule>;
using UniqueImageView = Unique<VkImageView, vkDestroyImageView>;

// DeviceLocal: what the GPU reads fastest. DeviceLocalHostWritable: the same, except that on a device whose
// memory is unified with the host (integrated GPUs, CPU devices such as lavapipe) a memory type that is
// also host-visible and coherent is preferred, so the buffer can be written in place (Buffer::writable()).
// Upload: host-visible and coherent, for staging and uniforms. Readback: host-visible, coherent, cached
// where possible.
enum class MemoryUse { DeviceLocal, DeviceLocalHostWritable, Upload, Readback };

// A VkBuffer bound to a sub-allocation of a large block (render/sub_allocator.hpp). Host-visible
// memory (Upload, Readback, and DeviceLocal on devices whose only memory is both, like lavapipe) stays
// mapped for the buffer's life: mapped() is non-null then. writable() says the mapping is also
// coherent, so a host write before vkQueueSubmit is visible to the GPU without a flush (the submit's
// implicit host-write ordering).
class Buffer {
public:
    Buffer() = default;
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer() { reset(); }
    void reset();

    [[nodiscard]] VkBuffer get() const { return buffer_; }
    [[nodiscard]] VkDeviceSize size() const { return size_; }
    [[nodiscard]] std::byte* mapped() const { return mapped_; }
    [[nodiscard]] bool writable() const { return mapped_ != nullptr && coherent_; }
    explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

private:
    friend struct sf::Context::Impl;
    Context::Impl* context_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    std::uint32_t memoryType_ = 0;
    SubAllocation allocation_;
    std::byte* mapped_ = nullptr;
    bool coherent_ = false;
};

// A 2D image with its own memory (images are few and large, so they skip the sub-allocator, which also
// keeps bufferImageGranularity out of it) and one view of the whole image.
class Image {
public:
    Image() = default;
    Image(Image&& other) noexcept { *this = std::move(other); }
    Image& operator=(Image&& other) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;
    ~Image() { reset(); }
    void reset();

    [[nodiscard]] VkImage get() const { return image_; }
    [[nodiscard]] VkImageView view() const { return view_; }
    // The view in ImageInfo::alternateFormat; null when none was asked for.
    [[nodiscard]] VkImageView alternateView() const { return alternateView_; }
    explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

private:
    friend struct sf::Context::Impl;
    Context::Impl* context_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkImageView alternateView_ = VK_NULL_HANDLE;
};

struct ImageInfo {
    std::uint32_t width = 1;
    std::uint32_t height = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkImageUsageFlags usage = 0;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    // A second view in another format of the same size class (the image is made mutable-format): the
    // sRGB colour image's UNORM view, which a multisampled frame resolves into (render_target.cpp).
    VkFormat alternateFormat = VK_FORMAT_UNDEFINED;
};

// Semaphores a frame's submission waits for and signals (a swapchain frame: the acquired image, and the
// rendering finished before presenting). Null handles are left out.
struct FrameSync {
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags2 waitStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSemaphore signal = VK_NULL_HANDLE;
};

// One frame in flight: its command buffer and the fence its submission signals.
struct FrameSlot {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    std::uint64_t serial = 0;  // of the frame last submitted from this slot; 0: never used
};

// The blocks of one memory type.
struct MemoryPool {
    std::unique_ptr<SubAllocator> allocator;
    std::vector<VkDeviceMemory> blocks;
    std::vector<std::byte*> mapped;  // per block; null when not host-visible
};

}  // namespace sf::render

namespace sf {

struct Context::Impl {
    ~Impl();

    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    std::uint32_t queueFamily = 0;
    DeviceInfo info;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    bool depthCopies = false;  // depthFormat can be copied (optimal tiling): a static layer is possible
    bool validation = false;
    bool synchronizationValidation = false;  // the layer's synchronisation validation is on
    bool swapchain = false;                  // VK_KHR_swapchain enabled on the device
    bool maintenance4 = false;               // enabled (compute shaders compiled for SPIR-V 1.6 need it)

    mutable std::mutex reportMutex;
    ValidationReport report;
    std::function<void(bool error, std::string_view message)> onMessage;

    DeferredDeleter deleter;
    std::array<render::FrameSlot, render::kFramesInFlight> frames{};
    std::uint64_t submitted = 0;       // serial of the last submitted frame
    std::uint64_t completed = 0;       // every frame up to this serial has finished
    bool recording = false;            // between beginFrame and submitFrame
    std::uint32_t liveChildren = 0;    // RenderTargets, SceneRenderers, Swapchains alive (0 at destruction)
    std::uint64_t targetsCreated = 0;  // RenderTarget::Impl::serial of the last one made
    std::vector<std::unique_ptr<render::MemoryPool>> pools;  // by memory type index, created on first use

    [[nodiscard]] std::uint64_t useSerial() const { return recording ? submitted + 1 : submitted; }
    void defer(std::function<void()> destroy) { deleter.defer(useSerial(), std::move(destroy)); }

    // Waits for the next slot's previous frame, frees what waited for it, and begins its command buffer.
    // Returns the slot's index (0..kFramesInFlight-1). Precondition: not recording.
    [[nodiscard]] Result<std::uint32_t> beginFrame();
    // Ends and submits the slot's command buffer, with the semaphores of `sync` if any. Precondition:
    // recording.
    [[nodiscard]] Result<void> submitFrame(std::uint32_t slot, const render::FrameSync& sync = {});
    // Records `record` into a one-time command buffer, submits it after every frame so far and waits for
    // the queue to go idle (so everything submitted has completed). Precondition: not recording.
    [[nodiscard]] Result<void> submitAndWait(const std::function<void(VkCommandBuffer)>& record);
    void waitIdle();
    // Waits until frame `serial` (and so every earlier one) has finished, then frees what waited for it.
    // Serials up to `completed` return at once. Precondition: not recording, serial <= submitted.
    [[nodiscard]] Result<void> waitFor(std::uint64_t serial);

    [[nodiscard]] Result<render::Buffer> createBuffer(VkDeviceSize size, VkBufferUsageFlags usage,
                                                      render::MemoryUse use);
    [[nodiscard]] Result<render::Image> createImage(const render::ImageInfo& spec);
    [[nodiscard]] Result<std::uint32_t> findMemoryType(std::uint32_t allowed, VkMemoryPropertyFlags required,
                                                       VkMemoryPropertyFlags preferred) const;
};

template <class T, render::DestroyFn<T> Destroy>
void render::Unique<T, Destroy>::reset() {
    if (handle_ == VK_NULL_HANDLE) return;
    context_->defer([device = context_->device, handle = handle_] { Destroy(device, handle, nullptr); });
    handle_ = VK_NULL_HANDLE;
}

namespace render {

// A shader module from embedded SPIR-V (shaders/, embedded.hpp), owned like every handle here.
[[nodiscard]] Result<UniqueShaderModule> createShaderModule(Context::Impl& context,
                                                            std::span<const std::uint32_t> spirv);

}  // namespace render

}  // namespace sf
