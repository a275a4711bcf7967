// Instance, device, frames in flight and GPU memory (render/context.hpp, vk_context.hpp).
#include "vk_context.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace sf {
namespace render {

const char* toString(VkResult result) {
    switch (result) {
        case VK_SUCCESS:
            return "VK_SUCCESS";
        case VK_NOT_READY:
            return "VK_NOT_READY";
        case VK_TIMEOUT:
            return "VK_TIMEOUT";
        case VK_INCOMPLETE:
            return "VK_INCOMPLETE";
        case VK_ERROR_OUT_OF_HOST_MEMORY:
            return "VK_ERROR_OUT_OF_HOST_MEMORY";
        case VK_ERROR_OUT_OF_DEVICE_MEMORY:
            return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
        case VK_ERROR_INITIALIZATION_FAILED:
            return "VK_ERROR_INITIALIZATION_FAILED";
        case VK_ERROR_DEVICE_LOST:
            return "VK_ERROR_DEVICE_LOST";
        case VK_ERROR_MEMORY_MAP_FAILED:
            return "VK_ERROR_MEMORY_MAP_FAILED";
        case VK_ERROR_LAYER_NOT_PRESENT:
            return "VK_ERROR_LAYER_NOT_PRESENT";
        case VK_ERROR_EXTENSION_NOT_PRESENT:
            return "VK_ERROR_EXTENSION_NOT_PRESENT";
        case VK_ERROR_FEATURE_NOT_PRESENT:
            return "VK_ERROR_FEATURE_NOT_PRESENT";
        case VK_ERROR_INCOMPATIBLE_DRIVER:
            return "VK_ERROR_INCOMPATIBLE_DRIVER";
        case VK_ERROR_TOO_MANY_OBJECTS:
            return "VK_ERROR_TOO_MANY_OBJECTS";
        case VK_ERROR_FORMAT_NOT_SUPPORTED:
            return "VK_ERROR_FORMAT_NOT_SUPPORTED";
        case VK_ERROR_OUT_OF_POOL_MEMORY:
            return "VK_ERROR_OUT_OF_POOL_MEMORY";
        case VK_SUBOPTIMAL_KHR:
            return "VK_SUBOPTIMAL_KHR";
        case VK_ERROR_OUT_OF_DATE_KHR:
            return "VK_ERROR_OUT_OF_DATE_KHR";
        case VK_ERROR_SURFACE_LOST_KHR:
            return "VK_ERROR_SURFACE_LOST_KHR";
        case VK_ERROR_NATIVE_WINDOW_IN_USE_KHR:
            return "VK_ERROR_NATIVE_WINDOW_IN_USE_KHR";
        default:
            return "VkResult (other)";
    }
}

Error vkFail(const char* what, VkResult result) {
    return fail(what, " failed: ", toString(result), " (", static_cast<int>(result), ")");
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        reset();
        context_ = other.context_;
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        size_ = other.size_;
        memoryType_ = other.memoryType_;
        allocation_ = other.allocation_;
        mapped_ = std::exchange(other.mapped_, nullptr);
        coherent_ = other.coherent_;
    }
    return *this;
}

void Buffer::reset() {
    if (buffer_ == VK_NULL_HANDLE) return;
    MemoryPool* pool = context_->pools[memoryType_].get();
    context_->defer([device = context_->device, buffer = buffer_, pool, allocation = allocation_] {
        vkDestroyBuffer(device, buffer, nullptr);
        pool->allocator->free(allocation);
    });
    buffer_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        reset();
        context_ = other.context_;
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        alternateView_ = std::exchange(other.alternateView_, VK_NULL_HANDLE);
    }
    return *this;
}

void Image::reset() {
    if (image_ == VK_NULL_HANDLE) return;
    context_->defer([device = context_->device, image = image_, memory = memory_, view = view_,
                     alternate = alternateView_] {
        vkDestroyImageView(device, alternate, nullptr);
        vkDestroyImageView(device, view, nullptr);
        vkDestroyImage(device, image, nullptr);
        vkFreeMemory(device, memory, nullptr);
    });
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    view_ = VK_NULL_HANDLE;
    alternateView_ = VK_NULL_HANDLE;
}

}  // namespace render

namespace {

using render::vkFail;

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* impl = static_cast<Context::Impl*>(user);
    const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    std::lock_guard lock(impl->reportMutex);
    (error ? impl->report.errors : impl->report.warnings) += 1;
    // Bounded, so a message in a per-frame loop cannot grow memory without end; the counts stay exact.
    if (impl->report.messages.size() < 1000) {
        impl->report.messages.push_back(std::string(error ? "error: " : "warning: ") +
                                        (data && data->pMessage ? data->pMessage : "(no message)"));
    }
    if (impl->onMessage) impl->onMessage(error, data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;  // never abort the call that triggered it
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(Context::Impl* impl) {
    VkDebugUtilsMessengerCreateInfoEXT info{};
    info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = impl;
    return info;
}

std::string versionText(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

DeviceKind kindOf(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return DeviceKind::Discrete;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return DeviceKind::Integrated;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return DeviceKind::Virtual;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return DeviceKind::Cpu;
        default:
            return DeviceKind::Other;
    }
}

std::optional<std::uint32_t> graphicsQueueFamily(VkPhysicalDevice device) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (std::uint32_t i = 0; i < count; ++i) {
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return i;
    }
    return std::nullopt;
}

DeviceInfo describe(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    DeviceInfo info;
    info.name = props.deviceName;
    info.kind = kindOf(props.deviceType);
    info.apiVersion = props.apiVersion;
    info.apiVersionText = versionText(props.apiVersion);
    info.maxImageDimension2D = props.limits.maxImageDimension2D;

    VkPhysicalDeviceVulkan13Features features13{};
    features13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
    VkPhysicalDeviceFeatures2 features{};
    features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
    features.pNext = &features13;
    if (props.apiVersion >= VK_API_VERSION_1_3) vkGetPhysicalDeviceFeatures2(device, &features);

    if (props.apiVersion < VK_API_VERSION_1_3) {
        info.unusableReason = "supports Vulkan " + info.apiVersionText + ", Sketchform needs 1.3";
    } else if (!graphicsQueueFamily(device)) {
        info.unusableReason = "has no graphics queue";
    } else if (!features13.dynamicRendering || !features13.synchronization2) {
        info.unusableReason = "lacks dynamicRendering or synchronization2";
    } else {
        info.usable = true;
    }
    return info;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool layerAvailable(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [name](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

const char* kNoDriver =
    "no Vulkan driver found: install one (Mesa's lavapipe is in mesa-vulkan-drivers, see "
    "cmake/install-deps.sh), and check that VK_ICD_FILENAMES / VK_DRIVER_FILES, if set, name a driver";

// Creates the instance into impl (with validation and its messenger when asked).
// Sanitizer builds only: keep lavapipe mapped until exit. The Vulkan loader unloads the driver with the
// last instance, and Mesa 22.3's lavapipe keeps two small allocations (56 bytes each, made on the first
// pipeline compile) reachable only from its own static data, which LeakSanitizer then reports from
// "<unknown module>". A suppression cannot name an unmapped module, so the driver stays mapped
// (RTLD_NODELETE): its allocations stay reachable, and any leak of ours is still reported. Done here, the
// one door to an instance, so every program (tests, command line, editor) gets it. Release builds do
// nothing; a missing library changes nothing (instance creation reports the missing driver).
// The validation layer likewise, so that the leak of its synchronisation validation (Debian 12's 1.3.239
// loses the state of every command buffer) is reported under its own name, which
// tests/lsan-suppressions.txt names.
void keepLavapipeResidentUnderSanitizers() {
#if defined(__SANITIZE_ADDRESS__)
    static const bool resident = dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NODELETE) != nullptr;
    static const bool layer = dlopen("libVkLayer_khronos_validation.so", RTLD_NOW | RTLD_NODELETE) != nullptr;
    (void)resident;
    (void)layer;
#endif
}

Result<void> createInstance(Context::Impl& impl, const ContextInfo& info) {
    keepLavapipeResidentUnderSanitizers();
    std::uint32_t loaderVersion = VK_API_VERSION_1_0;
    vkEnumerateInstanceVersion(&loaderVersion);
    if (loaderVersion < VK_API_VERSION_1_3) {
        return fail("the Vulkan loader supports Vulkan ", versionText(loaderVersion),
                    "; Sketchform needs 1.3 (update libvulkan1)");
    }
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (info.validation) {
        if (!layerAvailable(kValidationLayer)) {
            return fail("validation was requested but ", kValidationLayer,
                        " is not installed (install vulkan-validationlayers)");
        }
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        if (info.synchronizationValidation) {
            std::uint32_t count = 0;
            vkEnumerateInstanceExtensionProperties(kValidationLayer, &count, nullptr);
            std::vector<VkExtensionProperties> offered(count);
            vkEnumerateInstanceExtensionProperties(kValidationLayer, &count, offered.data());
            if (std::none_of(offered.begin(), offered.end(), [](const VkExtensionProperties& e) {
                    return std::strcmp(e.extensionName, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME) == 0;
                })) {
                return fail("synchronisation validation was requested but ", kValidationLayer, " lacks ",
                            VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME, " (update vulkan-validationlayers)");
            }
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        }
    }
    if (!info.instanceExtensions.empty()) {
        std::uint32_t count = 0;
        vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
        std::vector<VkExtensionProperties> available(count);
        vkEnumerateInstanceExtensionProperties(nullptr, &count, available.data());
        for (const std::string& name : info.instanceExtensions) {
            const auto same = [&name](const char* other) { return name == other; };
            if (std::any_of(extensions.begin(), extensions.end(), same)) continue;
            if (std::none_of(available.begin(), available.end(),
                             [&](const VkExtensionProperties& e) { return same(e.extensionName); })) {
                return fail("the Vulkan instance extension ", name,
                            " is not available (the loader or no driver offers it; for a window's surface "
                            "extension, is the platform's Vulkan WSI installed?)");
            }
            extensions.push_back(name.c_str());
        }
    }
    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = info.applicationName.c_str();
    app.pEngineName = "Sketchform";
    app.apiVersion = VK_API_VERSION_1_3;

    VkDebugUtilsMessengerCreateInfoEXT debug = messengerInfo(&impl);
    const VkValidationFeatureEnableEXT syncValidation =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{};
    features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncValidation;
    if (info.validation && info.synchronizationValidation) debug.pNext = &features;
    VkInstanceCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    create.pNext = info.validation ? &debug : nullptr;  // reports instance creation itself
    create.pApplicationInfo = &app;
    create.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    create.ppEnabledLayerNames = layers.data();
    create.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    create.ppEnabledExtensionNames = extensions.data();
    const VkResult result = vkCreateInstance(&create, nullptr, &impl.instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER) return fail(kNoDriver);
    if (result != VK_SUCCESS) return vkFail("vkCreateInstance", result);
    impl.validation = info.validation;
    impl.synchronizationValidation = info.validation && info.synchronizationValidation;

    if (info.validation) {
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(impl.instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!createMessenger) return fail("the validation layer has no vkCreateDebugUtilsMessengerEXT");
        debug.pNext = nullptr;  // the validation features belong to the instance's chain only
        const VkResult r = createMessenger(impl.instance, &debug, nullptr, &impl.messenger);
        if (r != VK_SUCCESS) return vkFail("vkCreateDebugUtilsMessengerEXT", r);
    }
    return {};
}

Result<std::vector<VkPhysicalDevice>> physicalDevices(VkInstance instance) {
    std::uint32_t count = 0;
    VkResult result = vkEnumeratePhysicalDevices(instance, &count, nullptr);
    if (result == VK_ERROR_INITIALIZATION_FAILED || (result == VK_SUCCESS && count == 0)) {
        return fail(kNoDriver);
    }
    if (result != VK_SUCCESS) return vkFail("vkEnumeratePhysicalDevices", result);
    std::vector<VkPhysicalDevice> devices(count);
    result = vkEnumeratePhysicalDevices(instance, &count, devices.data());
    if (result != VK_SUCCESS && result != VK_INCOMPLETE) return vkFail("vkEnumeratePhysicalDevices", result);
    devices.resize(count);
    return devices;
}

std::string deviceList(const std::vector<DeviceInfo>& infos) {
    std::string list;
    for (const DeviceInfo& d : infos) {
        if (!list.empty()) list += ", ";
        list += "\"" + d.name + "\"";
        if (!d.usable) list += " (unusable: " + d.unusableReason + ")";
    }
    return list;
}

Result<std::size_t> pickDevice(const std::vector<DeviceInfo>& infos, const std::string& forced) {
    if (!forced.empty()) {
        const std::string wanted = lower(forced);
        for (std::size_t i = 0; i < infos.size(); ++i) {
            if (lower(infos[i].name).find(wanted) == std::string::npos) continue;
            if (!infos[i].usable) return fail("device \"", infos[i].name, "\" ", infos[i].unusableReason);
            return i;
        }
        return fail("no Vulkan device name contains \"", forced, "\"; the devices are: ", deviceList(infos));
    }
    for (DeviceKind kind : {DeviceKind::Discrete, DeviceKind::Integrated, DeviceKind::Virtual,
                            DeviceKind::Cpu, DeviceKind::Other}) {
        for (std::size_t i = 0; i < infos.size(); ++i) {
            if (infos[i].usable && infos[i].kind == kind) return i;
        }
    }
    return fail(
        "no Vulkan device supports what Sketchform needs (Vulkan 1.3 with a graphics queue); "
        "the devices are: ",
        deviceList(infos));
}

Result<void> createDevice(Context::Impl& impl, bool swapchain, bool maintenance4) {
    const std::optional<std::uint32_t> family = graphicsQueueFamily(impl.physical);
    assert(family);  // checked by describe()
    impl.queueFamily = *family;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{};
    queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue.queueFamilyIndex = impl.queueFamily;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features features13{};
    features13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // glslang's SPIR-V 1.6 gives compute shaders their workgroup size as LocalSizeId, which needs
    // maintenance4. Vulkan 1.3 requires every device to support it, but ask rather than assume.
    {
        VkPhysicalDeviceVulkan13Features supported{};
        supported.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
        VkPhysicalDeviceFeatures2 all{};
        all.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
        all.pNext = &supported;
        vkGetPhysicalDeviceFeatures2(impl.physical, &all);
        features13.maintenance4 = maintenance4 ? supported.maintenance4 : VK_FALSE;
        impl.maintenance4 = features13.maintenance4 == VK_TRUE;
    }
    VkPhysicalDeviceFeatures2 features{};
    features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
    features.pNext = &features13;

    std::vector<const char*> extensions;
    if (swapchain) {
        std::uint32_t count = 0;
        vkEnumerateDeviceExtensionProperties(impl.physical, nullptr, &count, nullptr);
        std::vector<VkExtensionProperties> available(count);
        vkEnumerateDeviceExtensionProperties(impl.physical, nullptr, &count, available.data());
        if (std::none_of(available.begin(), available.end(), [](const VkExtensionProperties& e) {
                return std::strcmp(e.extensionName, VK_KHR_SWAPCHAIN_EXTENSION_NAME) == 0;
            })) {
            return fail("device \"", impl.info.name, "\" does not support ", VK_KHR_SWAPCHAIN_EXTENSION_NAME,
                        ", which a window needs");
        }
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }

    VkDeviceCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    create.pNext = &features;
    create.queueCreateInfoCount = 1;
    create.pQueueCreateInfos = &queue;
    create.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    create.ppEnabledExtensionNames = extensions.data();
    const VkResult result = vkCreateDevice(impl.physical, &create, nullptr, &impl.device);
    if (result != VK_SUCCESS) return vkFail("vkCreateDevice", result);
    vkGetDeviceQueue(impl.device, impl.queueFamily, 0, &impl.queue);

    vkGetPhysicalDeviceProperties(impl.physical, &impl.properties);
    vkGetPhysicalDeviceMemoryProperties(impl.physical, &impl.memory);
    impl.pools.resize(impl.memory.memoryTypeCount);
    // D16 is the one depth format every device must support as an attachment; D32 is nicer when present.
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(impl.physical, format, &props);
        if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) {
            impl.depthFormat = format;
            impl.depthCopies = (props.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT) &&
                               (props.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_DST_BIT);
            break;
        }
    }

    for (render::FrameSlot& slot : impl.frames) {
        VkCommandPoolCreateInfo pool{};
        pool.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
        pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pool.queueFamilyIndex = impl.queueFamily;
        VkResult r = vkCreateCommandPool(impl.device, &pool, nullptr, &slot.pool);
        if (r != VK_SUCCESS) return vkFail("vkCreateCommandPool", r);
        VkCommandBufferAllocateInfo alloc{};
        alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
        alloc.commandPool = slot.pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        r = vkAllocateCommandBuffers(impl.device, &alloc, &slot.commands);
        if (r != VK_SUCCESS) return vkFail("vkAllocateCommandBuffers", r);
        VkFenceCreateInfo fence{};
        fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
        r = vkCreateFence(impl.device, &fence, nullptr, &slot.fence);
        if (r != VK_SUCCESS) return vkFail("vkCreateFence", r);
    }
    return {};
}

}  // namespace

const char* toString(DeviceKind kind) {
    switch (kind) {
        case DeviceKind::Discrete:
            return "discrete GPU";
        case DeviceKind::Integrated:
            return "integrated GPU";
        case DeviceKind::Virtual:
            return "virtual GPU";
        case DeviceKind::Cpu:
            return "CPU";
        case DeviceKind::Other:
            return "other";
    }
    return "other";
}

Context::Impl::~Impl() {
    assert(liveChildren == 0 &&
           "destroy RenderTargets, SceneRenderers, Swapchains and RingExpanders before their Context");
    if (device) {
        vkDeviceWaitIdle(device);
        deleter.flushAll();
        for (const std::unique_ptr<render::MemoryPool>& pool : pools) {
            if (!pool) continue;
            for (VkDeviceMemory block : pool->blocks) vkFreeMemory(device, block, nullptr);
        }
        for (render::FrameSlot& slot : frames) {
            if (slot.fence) vkDestroyFence(device, slot.fence, nullptr);
            if (slot.pool) vkDestroyCommandPool(device, slot.pool, nullptr);
        }
        vkDestroyDevice(device, nullptr);
    }
    deleter.flushAll();  // nothing can be queued without a device, but keep the deleter's assert quiet
    if (messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
}

Result<std::uint32_t> Context::Impl::beginFrame() {
    assert(!recording);
    const auto index = static_cast<std::uint32_t>((submitted + 1) % render::kFramesInFlight);
    render::FrameSlot& slot = frames[index];
    if (slot.serial != 0) {
        const VkResult r = vkWaitForFences(device, 1, &slot.fence, VK_TRUE, UINT64_MAX);
        if (r != VK_SUCCESS) return vkFail("vkWaitForFences", r);
        // Slots are waited in submission order, so every frame up to this one has finished too.
        completed = std::max(completed, slot.serial);
        vkResetFences(device, 1, &slot.fence);
    }
    deleter.collect(completed);
    VkResult r = vkResetCommandPool(device, slot.pool, 0);
    if (r != VK_SUCCESS) return vkFail("vkResetCommandPool", r);
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    r = vkBeginCommandBuffer(slot.commands, &begin);
    if (r != VK_SUCCESS) return vkFail("vkBeginCommandBuffer", r);
    recording = true;
    return index;
}

Result<void> Context::Impl::submitFrame(std::uint32_t index, const render::FrameSync& sync) {
    assert(recording);
    render::FrameSlot& slot = frames[index];
    recording = false;
    VkResult r = vkEndCommandBuffer(slot.commands);
    if (r != VK_SUCCESS) return vkFail("vkEndCommandBuffer", r);
    VkCommandBufferSubmitInfo commands{};
    commands.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
    commands.commandBuffer = slot.commands;
    VkSemaphoreSubmitInfo wait{};
    wait.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    wait.semaphore = sync.wait;
    wait.stageMask = sync.waitStage;
    VkSemaphoreSubmitInfo signal{};
    signal.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    signal.semaphore = sync.signal;
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &commands;
    submit.waitSemaphoreInfoCount = sync.wait ? 1 : 0;
    submit.pWaitSemaphoreInfos = &wait;
    submit.signalSemaphoreInfoCount = sync.signal ? 1 : 0;
    submit.pSignalSemaphoreInfos = &signal;
    r = vkQueueSubmit2(queue, 1, &submit, slot.fence);
    // The serial advances even on failure, so what was queued for this frame is freed at the next wait.
    slot.serial = ++submitted;
    if (r != VK_SUCCESS) {
        vkQueueWaitIdle(queue);
        slot.serial = 0;
        completed = submitted;
        return vkFail("vkQueueSubmit2", r);
    }
    return {};
}

Result<void> Context::Impl::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    assert(!recording);
    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = queueFamily;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkResult r = vkCreateCommandPool(device, &poolInfo, nullptr, &pool);
    if (r != VK_SUCCESS) return vkFail("vkCreateCommandPool", r);
    struct PoolGuard {
        VkDevice device;
        VkCommandPool pool;
        ~PoolGuard() { vkDestroyCommandPool(device, pool, nullptr); }
    } guard{device, pool};

    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    r = vkAllocateCommandBuffers(device, &alloc, &commands);
    if (r != VK_SUCCESS) return vkFail("vkAllocateCommandBuffers", r);
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    r = vkBeginCommandBuffer(commands, &begin);
    if (r != VK_SUCCESS) return vkFail("vkBeginCommandBuffer", r);
    record(commands);
    r = vkEndCommandBuffer(commands);
    if (r != VK_SUCCESS) return vkFail("vkEndCommandBuffer", r);
    VkCommandBufferSubmitInfo commandInfo{};
    commandInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
    commandInfo.commandBuffer = commands;
    VkSubmitInfo2 submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &commandInfo;
    r = vkQueueSubmit2(queue, 1, &submit, VK_NULL_HANDLE);
    if (r != VK_SUCCESS) return vkFail("vkQueueSubmit2", r);
    r = vkQueueWaitIdle(queue);
    if (r != VK_SUCCESS) return vkFail("vkQueueWaitIdle", r);
    completed = submitted;
    deleter.collect(completed);
    return {};
}

Result<void> Context::Impl::waitFor(std::uint64_t serial) {
    assert(!recording && serial <= submitted);
    if (serial <= completed) return {};
    for (render::FrameSlot& slot : frames) {
        if (slot.serial != serial) continue;
        // Not reset here: beginFrame waits on the slot's fence again (at once) and resets it.
        const VkResult r = vkWaitForFences(device, 1, &slot.fence, VK_TRUE, UINT64_MAX);
        if (r != VK_SUCCESS) return vkFail("vkWaitForFences", r);
        completed = std::max(completed, serial);
        deleter.collect(completed);
        return {};
    }
    // A frame whose slot holds a later one was waited by that slot's beginFrame, so this cannot happen;
    // if it did, idling is still correct.
    waitIdle();
    return {};
}

void Context::Impl::waitIdle() {
    assert(!recording);
    if (!device) return;
    vkDeviceWaitIdle(device);
    completed = submitted;
    deleter.flushAll();
}

Result<std::uint32_t> Context::Impl::findMemoryType(std::uint32_t allowed, VkMemoryPropertyFlags required,
                                                    VkMemoryPropertyFlags preferred) const {
    std::optional<std::uint32_t> fallback;
    for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        if (!(allowed & (1u << i))) continue;
        const VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (!fallback) fallback = i;
    }
    if (fallback) return *fallback;
    return fail("the device has no memory type with the properties a buffer needs (flags ", required, ")");
}

Result<render::Buffer> Context::Impl::createBuffer(VkDeviceSize size, VkBufferUsageFlags usage,
                                                   render::MemoryUse use) {
    assert(size > 0);
    VkBufferCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    create.size = size;
    create.usage = usage;
    create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkResult r = vkCreateBuffer(device, &create, nullptr, &buffer);
    if (r != VK_SUCCESS) return vkFail("vkCreateBuffer", r);
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device, buffer, &requirements);

    VkMemoryPropertyFlags required = 0;
    VkMemoryPropertyFlags preferred = 0;
    // Unified memory: the GPU reads host-visible memory as fast as any, so skipping the staging copy is
    // pure gain. On a discrete GPU host-visible device memory (resizable BAR) is small and slow to write
    // across the bus, so meshes stay in plain device-local memory there and go through staging.
    const bool unified = info.kind == DeviceKind::Integrated || info.kind == DeviceKind::Cpu;
    switch (use) {
        case render::MemoryUse::DeviceLocal:
            preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            break;
        case render::MemoryUse::DeviceLocalHostWritable:
            preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            if (unified) {
                const VkMemoryPropertyFlags direct = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT |
                                                     VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                     VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
                for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
                    if ((requirements.memoryTypeBits & (1u << i)) &&
                        (memory.memoryTypes[i].propertyFlags & direct) == direct) {
                        preferred = direct;
                        break;
                    }
                }
            }
            break;
        case render::MemoryUse::Upload:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case render::MemoryUse::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    Result<std::uint32_t> type = findMemoryType(requirements.memoryTypeBits, required, preferred);
    if (!type) {
        vkDestroyBuffer(device, buffer, nullptr);
        return type.error();
    }
    std::unique_ptr<render::MemoryPool>& pool = pools[*type];
    if (!pool) {
        pool = std::make_unique<render::MemoryPool>();
        const std::uint32_t typeIndex = *type;
        const bool hostVisible =
            (memory.memoryTypes[typeIndex].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
        render::MemoryPool* p = pool.get();
        pool->allocator = std::make_unique<SubAllocator>(
            [this, p, typeIndex, hostVisible](std::uint32_t /*block*/, std::uint64_t blockSize) {
                VkMemoryAllocateInfo alloc{};
                alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
                alloc.allocationSize = blockSize;
                alloc.memoryTypeIndex = typeIndex;
                VkDeviceMemory block = VK_NULL_HANDLE;
                if (vkAllocateMemory(device, &alloc, nullptr, &block) != VK_SUCCESS) return false;
                void* mapped = nullptr;
                if (hostVisible && vkMapMemory(device, block, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS) {
                    vkFreeMemory(device, block, nullptr);
                    return false;
                }
                p->blocks.push_back(block);
                p->mapped.push_back(static_cast<std::byte*>(mapped));
                return true;
            });
    }
    const SubAllocation allocation = pool->allocator->allocate(requirements.size, requirements.alignment);
    if (!allocation.valid()) {
        vkDestroyBuffer(device, buffer, nullptr);
        return fail("out of GPU memory: could not allocate a block for a buffer of ", requirements.size,
                    " bytes");
    }
    r = vkBindBufferMemory(device, buffer, pool->blocks[allocation.block], allocation.offset);
    if (r != VK_SUCCESS) {
        vkDestroyBuffer(device, buffer, nullptr);
        pool->allocator->free(allocation);
        return vkFail("vkBindBufferMemory", r);
    }
    render::Buffer out;
    out.context_ = this;
    out.buffer_ = buffer;
    out.size_ = size;
    out.memoryType_ = *type;
    out.allocation_ = allocation;
    std::byte* base = pool->mapped[allocation.block];
    out.mapped_ = base ? base + allocation.offset : nullptr;
    out.coherent_ = (memory.memoryTypes[*type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    return out;
}

Result<render::Image> Context::Impl::createImage(const render::ImageInfo& spec) {
    VkImageCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    create.imageType = VK_IMAGE_TYPE_2D;
    create.format = spec.format;
    create.extent = {spec.width, spec.height, 1};
    create.mipLevels = 1;
    create.arrayLayers = 1;
    create.samples = spec.samples;
    create.tiling = VK_IMAGE_TILING_OPTIMAL;
    create.usage = spec.usage;
    create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    // A mutable image names its two formats, so a GPU may keep its compression for them.
    const VkFormat formats[2] = {spec.format, spec.alternateFormat};
    VkImageFormatListCreateInfo formatList{};
    formatList.sType = VK_STRUCTURE_TYPE_IMAGE_FORMAT_LIST_CREATE_INFO;
    formatList.viewFormatCount = 2;
    formatList.pViewFormats = formats;
    if (spec.alternateFormat != VK_FORMAT_UNDEFINED) {
        create.flags = VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
        create.pNext = &formatList;
    }
    render::Image out;
    VkResult r = vkCreateImage(device, &create, nullptr, &out.image_);
    if (r != VK_SUCCESS) return vkFail("vkCreateImage", r);
    out.context_ = this;  // from here on, reset() (on any return) frees what exists

    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device, out.image_, &requirements);
    Result<std::uint32_t> type =
        findMemoryType(requirements.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!type) return type.error();
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = *type;
    r = vkAllocateMemory(device, &alloc, nullptr, &out.memory_);
    if (r != VK_SUCCESS) return vkFail("vkAllocateMemory (render target image)", r);
    r = vkBindImageMemory(device, out.image_, out.memory_, 0);
    if (r != VK_SUCCESS) return vkFail("vkBindImageMemory", r);

    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = out.image_;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = spec.format;
    view.subresourceRange = {spec.aspect, 0, 1, 0, 1};
    r = vkCreateImageView(device, &view, nullptr, &out.view_);
    if (r != VK_SUCCESS) return vkFail("vkCreateImageView", r);
    if (spec.alternateFormat != VK_FORMAT_UNDEFINED) {
        view.format = spec.alternateFormat;
        r = vkCreateImageView(device, &view, nullptr, &out.alternateView_);
        if (r != VK_SUCCESS) return vkFail("vkCreateImageView", r);
    }
    return out;
}

Result<std::vector<DeviceInfo>> listDevices() {
    Context::Impl impl;
    if (Result<void> r = createInstance(impl, ContextInfo{}); !r) return r.error();
    Result<std::vector<VkPhysicalDevice>> devices = physicalDevices(impl.instance);
    if (!devices) return devices.error();
    std::vector<DeviceInfo> infos;
    for (VkPhysicalDevice d : *devices) infos.push_back(describe(d));
    return infos;
}

Result<Context> Context::create(const ContextInfo& info) {
    auto impl = std::make_unique<Impl>();
    impl->onMessage = info.onValidationMessage;
    if (Result<void> r = createInstance(*impl, info); !r) return r.error();
    Result<std::vector<VkPhysicalDevice>> devices = physicalDevices(impl->instance);
    if (!devices) return devices.error();
    std::vector<DeviceInfo> infos;
    for (VkPhysicalDevice d : *devices) infos.push_back(describe(d));
    std::string forced = info.deviceName;
    if (forced.empty()) {
        if (const char* env = std::getenv("SKETCHFORM_DEVICE")) forced = env;
    }
    Result<std::size_t> pick = pickDevice(infos, forced);
    if (!pick) {
        if (info.deviceName.empty() && !forced.empty()) {
            return fail("SKETCHFORM_DEVICE: ", pick.error().message);
        }
        return pick.error();
    }
    impl->physical = (*devices)[*pick];
    impl->info = infos[*pick];
    if (Result<void> r = createDevice(*impl, info.swapchain, info.maintenance4); !r) return r.error();
    impl->swapchain = info.swapchain;
    if (impl->depthFormat == VK_FORMAT_UNDEFINED) return fail("the device supports no depth format");
    return Context(std::move(impl));
}

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;
Context::~Context() = default;

const DeviceInfo& Context::device() const {
    return impl_->info;
}
bool Context::validationEnabled() const {
    return impl_->validation;
}
bool Context::synchronizationValidationEnabled() const {
    return impl_->synchronizationValidation;
}
bool Context::swapchainEnabled() const {
    return impl_->swapchain;
}
ValidationReport Context::validation() const {
    std::lock_guard lock(impl_->reportMutex);
    return impl_->report;
}
void Context::clearValidation() {
    std::lock_guard lock(impl_->reportMutex);
    impl_->report = {};
}
std::uint64_t Context::framesSubmitted() const {
    return impl_->submitted;
}
std::size_t Context::pendingDestructions() const {
    return impl_->deleter.pending();
}
void Context::waitIdle() {
    impl_->waitIdle();
}

namespace render {

Result<UniqueShaderModule> createShaderModule(Context::Impl& context, std::span<const std::uint32_t> spirv) {
    VkShaderModuleCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    create.codeSize = spirv.size_bytes();
    create.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    const VkResult r = vkCreateShaderModule(context.device, &create, nullptr, &module);
    if (r != VK_SUCCESS) return vkFail("vkCreateShaderModule", r);
    return UniqueShaderModule(context, module);
}

}  // namespace render

}  // namespace sf
