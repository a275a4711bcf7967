// sketchform/render/context.hpp: the Vulkan instance, the chosen device and its queue, the frames in
// flight and the validation report. The entry point of the renderer.
//
// Who may include: render, editor, cli and their tests. Vulkan-free (DESIGN.md: only render and editor
// include Vulkan); the renderer's sources reach the Vulkan objects through engine/src/render/vk_context.hpp.
//
// Device choice (DESIGN.md): among the devices that support Vulkan 1.3 and have a graphics queue, the
// first discrete GPU, else integrated, else virtual, else CPU (Mesa lavapipe), else any other. A name
// forces one: ContextInfo::deviceName if set, else the SKETCHFORM_DEVICE environment variable; the first
// device (in listDevices order) whose name contains it, ignoring case, is taken, and no match is an error
// that lists the devices.
//
// Errors: no Vulkan driver (no ICD, or one that finds no device), no device that supports Vulkan 1.3,
// validation requested but VK_LAYER_KHRONOS_validation not installed, and any failed Vulkan call during
// creation return an Error whose message says which and what to install or set. Nothing here aborts.
//
// Validation: with ContextInfo::validation, the Khronos validation layer is enabled and every message of
// warning or error severity (any type, instance creation and destruction included) is recorded; lower
// severities are ignored. The report is thread-safe to read.
//
// Lifetime: every RenderTarget, SceneRenderer, Swapchain and RingExpander made from a Context must be
// destroyed before it (asserted). Destroying the Context waits for the device to go idle and then frees
// everything queued for deferred destruction. A Context is movable, not copyable; moving it does not move
// the objects behind it.
#pragma once

#include <sketchform/core/result.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

enum class DeviceKind : std::uint8_t { Discrete, Integrated, Virtual, Cpu, Other };
[[nodiscard]] const char* toString(DeviceKind kind);

struct DeviceInfo {
    std::string name;  // as the driver reports it, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    DeviceKind kind = DeviceKind::Other;
    std::uint32_t apiVersion = 0;  // VK_MAKE_API_VERSION packing
    std::string apiVersionText;    // "1.3.230"
    bool usable = false;           // supports Vulkan 1.3 and has a graphics queue
    std::string unusableReason;    // why not, when !usable
    std::uint32_t maxImageDimension2D = 0;
};

struct ContextInfo {
    bool validation = false;  // enable VK_LAYER_KHRONOS_validation and record its messages
    // With validation: also enable the layer's synchronisation validation (hazards between commands,
    // VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT), reported like any other message.
    // Slower; off unless asked. Ignored without validation. A layer without VK_EXT_validation_features
    // makes create() fail, saying so.
    bool synchronizationValidation = false;
    std::string deviceName;  // case-insensitive substring; empty: SKETCHFORM_DEVICE, else by kind
    std::string applicationName = "Sketchform";
    // Also called for every recorded message (on whichever thread the layer reports from), including
    // those of the Context's own destruction, which the report can no longer be read for. Optional.
    std::function<void(bool error, std::string_view message)> onValidationMessage;
    // Extra instance extensions, by name: for a window, "VK_KHR_surface" and the platform's surface
    // extension ("VK_KHR_xcb_surface", "VK_KHR_xlib_surface", ...), or whatever
    // glfwGetRequiredInstanceExtensions returns. Duplicates are fine. One that the loader does not offer
    // makes create() fail, naming it.
    std::vector<std::string> instanceExtensions;
    // Enable VK_KHR_swapchain on the device, which render/swapchain.hpp needs. The chosen device must
    // support it (every device with a display does; lavapipe does), else create() fails, naming it.
    bool swapchain = false;
    // Enable maintenance4 where the device has it (the GPU vertex pass needs it). false leaves it off:
    // how the tests see a device that cannot run that pass refused, and the renderer fall back.
    bool maintenance4 = true;
};

struct ValidationReport {
    std::uint32_t warnings = 0;
    std::uint32_t errors = 0;
    std::vector<std::string> messages;  // "warning: <message>" / "error: <message>", in arrival order
    [[nodiscard]] bool clean() const { return warnings == 0 && errors == 0; }
};

// Every physical device the loader reports, in its order, usable or not. Same errors as Context::create
// for a missing driver.
[[nodiscard]] Result<std::vector<DeviceInfo>> listDevices();

class Context {
public:
    [[nodiscard]] static Result<Context> create(const ContextInfo& info = {});

    Context(Context&&) noexcept;
    Context& operator=(Context&&) noexcept;
    ~Context();

    [[nodiscard]] const DeviceInfo& device() const;
    [[nodiscard]] bool validationEnabled() const;
    // ContextInfo::synchronizationValidation was asked for with validation (and granted).
    [[nodiscard]] bool synchronizationValidationEnabled() const;
    [[nodiscard]] bool swapchainEnabled() const;  // ContextInfo::swapchain was asked for (and granted)
    // A copy of the messages so far.
    [[nodiscard]] ValidationReport validation() const;
    void clearValidation();

    // Frames submitted so far, and how many objects wait for their frame to finish before being freed.
    [[nodiscard]] std::uint64_t framesSubmitted() const;
    [[nodiscard]] std::size_t pendingDestructions() const;
    // Waits for the device to go idle and frees everything queued for deferred destruction.
    void waitIdle();

    struct Impl;
    [[nodiscard]] Impl& impl() { return *impl_; }

private:
    explicit Context(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf
