// The editor's window, set up and torn down: GLFW, the Vulkan context and the swapchain (or the MIT-SHM
// path), Dear ImGui, the settings, and the session the editor starts with (issue 5). The rest of App is in
// the files window/editor_app.hpp lists.
#include "window/app.hpp"

#include "app/paths.hpp"
#include "window/editor_app.hpp"
#include "window/input.hpp"

#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <string_view>

namespace sf::editor {

namespace fs = std::filesystem;

namespace {

std::string glfwErrorText() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

}  // namespace

void App::keyCallback(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (isModifierKey(key)) return;
    auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
    const Key k = keyFromGlfw(key);
    if (!app || k == Key::None) return;
    app->keyQueue_.push_back({k, modifiersFromGlfw(mods)});
}

Result<void> App::openWindow() {
    if (!glfwInit()) {
        return fail("cannot open the editor's window: ", glfwErrorText(),
                    ". The editor needs a display (set DISPLAY, or run it under Xvfb); the subcommands "
                    "(sketchform --help) work without one.");
    }
    glfwReady_ = true;
    if (!glfwVulkanSupported()) {
        return fail(
            "GLFW finds no Vulkan loader or driver; install mesa-vulkan-drivers (cmake/install-deps.sh)");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(static_cast<int>(options_.width), static_cast<int>(options_.height),
                               "Sketchform", nullptr, nullptr);
    if (!window_) return fail("cannot create the editor's window: ", glfwErrorText());
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, keyCallback);  // before ImGui's, which calls it after its own
    glfwGetFramebufferSize(window_, &framebufferWidth_, &framebufferHeight_);  // once; then platform_
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) {
        if (auto* app = static_cast<App*>(glfwGetWindowUserPointer(w))) app->forcePresent_ = true;
    });

    ContextInfo info;
    const char* validation = std::getenv("SKETCHFORM_VALIDATION");
    // SKETCHFORM_VALIDATION=1: the validation layer; =sync: with its synchronisation validation.
    info.validation = validation && (std::string(validation) == "1" || std::string(validation) == "sync");
    info.synchronizationValidation = validation && std::string(validation) == "sync";
    info.deviceName = options_.device;
    info.swapchain = true;
    std::uint32_t count = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&count);
    if (!extensions) return fail("GLFW cannot present with Vulkan here: ", glfwErrorText());
    for (std::uint32_t i = 0; i < count; ++i) info.instanceExtensions.emplace_back(extensions[i]);
    info.onValidationMessage = [this](bool error, std::string_view message) {
        ++validationMessages_;
        err_ << "sketchform: validation " << (error ? "error" : "warning") << ": " << message << '\n';
    };
    Result<Context> context = Context::create(info);
    if (!context) return context.error();
    context_.emplace(std::move(*context));

    // A CPU device under X11 presents through MIT-SHM (window/shm_present.hpp says why);
    // SKETCHFORM_PRESENT=swapchain keeps Vulkan's presentation.
    const char* presentChoice = std::getenv("SKETCHFORM_PRESENT");
    const bool wantShm = context_->device().kind == DeviceKind::Cpu &&
                         !(presentChoice && std::string(presentChoice) == "swapchain");
    if (wantShm && framebufferWidth_ > 0 && framebufferHeight_ > 0) {
        Result<ShmPresenter> shm = ShmPresenter::create(window_);
        Result<vulkan::HostFrame> frame =
            shm ? vulkan::HostFrame::create(*context_, static_cast<std::uint32_t>(framebufferWidth_),
                                            static_cast<std::uint32_t>(framebufferHeight_))
                : Result<vulkan::HostFrame>(shm.error());
        if (shm && frame) {
            shm_.emplace(std::move(*shm));
            hostFrame_.emplace(std::move(*frame));
        } else {
            err_ << "sketchform: presenting through the Vulkan swapchain ("
                 << (shm ? frame.error().message : shm.error().message) << ")\n";
        }
    }
    Result<SceneRenderer> renderer = SceneRenderer::create(*context_);
    if (!renderer) return renderer.error();
    renderer_.emplace(std::move(*renderer));
    if (hostFrame_) return {};

    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult made = glfwCreateWindowSurface(vulkan::instance(*context_), window_, nullptr, &surface);
    if (made != VK_SUCCESS) return fail("cannot make a Vulkan surface for the window: ", glfwErrorText());
    const int fbWidth = framebufferWidth_, fbHeight = framebufferHeight_;
    SwapchainInfo chain;
    chain.width = static_cast<std::uint32_t>(std::max(fbWidth, 0));
    chain.height = static_cast<std::uint32_t>(std::max(fbHeight, 0));
    chain.vsync = state_.preferences.vsync && !options_.benchmarkFrames;
    Result<Swapchain> swapchain = Swapchain::create(*context_, vulkan::surfaceHandle(surface), chain);
    if (!swapchain) return swapchain.error();
    swapchain_.emplace(std::move(*swapchain));
    return {};
}

Result<void> App::applyVertexPass() {
    const bool fromCommandLine = !options_.regen.empty();
    const std::optional<VertexPassChoice> asked =
        parseVertexPassChoice(fromCommandLine ? options_.regen : state_.preferences.vertexPass);
    const VertexPassChoice choice = asked.value_or(VertexPassChoice::Auto);
    Result<VertexPassDecision> decision = chooseVertexPass(*context_, choice);
    if (!decision) {
        if (fromCommandLine) return decision.error();
        state_.report(decision.error().message + "; drawing with the CPU vertex pass", true);
        decision = VertexPassDecision{false, "the CPU vertex pass (" + decision.error().message + ")"};
    } else if (decision->fellBack) {
        err_ << "sketchform: using " << decision->reason << '\n';  // a GPU that cannot: say why, once
    }
    vertexPassReason_ = decision->reason;
    if (renderer_ && renderer_->gpuVertexPass() == decision->gpu) return {};
    context_->waitIdle();
    SceneRendererInfo info;
    info.gpuVertexPass = decision->gpu;
    Result<SceneRenderer> renderer = SceneRenderer::create(*context_, info);
    if (!renderer) return renderer.error();
    renderer_.emplace(std::move(*renderer));
    // A change of pass drops the cached meshes: the next frame regenerates everything the new way.
    evaluator_.setVertexPass(decision->gpu ? VertexPass::Gpu : VertexPass::Cpu);
    return {};
}

void applyTheme(const std::string& name) {
    Theme theme = Theme::Dark;
    (void)parseTheme(name, theme);  // the preferences hold only valid names; anything else is dark
    ImGuiStyle& style = ImGui::GetStyle();
    if (theme == Theme::Light) {
        ImGui::StyleColorsLight(&style);
    } else {
        ImGui::StyleColorsDark(&style);
    }
    // Pop-ups and modal dialogs (PopupBg) opaque, the rest dimmed behind a modal: a dialog's text never
    // shows what is behind it.
    style.Colors[ImGuiCol_PopupBg].w = 1.0f;
    style.Colors[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
}

Result<void> App::initImGui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imguiContext_ = true;
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember in an imgui.ini
    applyTheme(state_.preferences.theme);
    const float scale = state_.preferences.uiScale;
    ImGui::GetStyle().ScaleAllSizes(scale);
    addInterfaceFonts(scale);
    if (!uiFont_.note.empty()) state_.report(uiFont_.note, true);

    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8}};
    VkDescriptorPoolCreateInfo pool{};
    pool.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pool.maxSets = 8;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = sizes;
    const VkResult r = vkCreateDescriptorPool(vulkan::device(*context_), &pool, nullptr, &imguiPool_);
    if (r != VK_SUCCESS) return fail("vkCreateDescriptorPool for Dear ImGui failed");

    platform_.install(window_);  // after keyCallback, which it chains to
    return startImGuiVulkan();
}

// The fonts of the interface texture (ImGui's font atlas): DejaVu Sans at the scale's own pixel size
// (app/appearance.hpp), or the built-in font scaled.
void App::addInterfaceFonts(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    uiFont_ = chooseUiFont(scale, defaultFontCandidates());
    if (!uiFont_.path.empty()) {
        ImFontConfig config;
        config.OversampleH = 2;  // sharper horizontal positioning of small text
        config.OversampleV = 1;
        config.PixelSnapH = true;
        if (!io.Fonts->AddFontFromFileTTF(uiFont_.path.c_str(), uiFont_.pixels, &config)) {
            uiFont_ = chooseUiFont(scale, {});
            uiFont_.note = "the UI font could not be read; using the built-in font";
        }
    }
    if (uiFont_.path.empty()) io.Fonts->AddFontDefault();
    io.FontGlobalScale = uiFont_.globalScale;
}

// Dear ImGui's Vulkan backend and its one texture (the font atlas).
Result<void> App::startImGuiVulkan() {
    ImGui_ImplVulkan_InitInfo init{};
    init.Instance = vulkan::instance(*context_);
    init.PhysicalDevice = vulkan::physicalDevice(*context_);
    init.Device = vulkan::device(*context_);
    init.QueueFamily = vulkan::queueFamily(*context_);
    init.Queue = vulkan::queue(*context_);
    init.DescriptorPool = imguiPool_;
    // ImGui keeps one vertex/index buffer pair per "image" and reuses them round robin; the Context has
    // two frames in flight and each editor frame is two submissions, so two is already safe.
    init.MinImageCount = 2;
    init.ImageCount = swapchain_ ? std::max(swapchain_->imageCount(), 2u) : 2u;
    init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    // Every HostFrame's pass is compatible with the first one's (same format), so the pipeline made
    // here survives resizes in both modes.
    if (!ImGui_ImplVulkan_Init(&init,
                               hostFrame_ ? hostFrame_->renderPass() : vulkan::renderPass(*swapchain_))) {
        return fail("Dear ImGui's Vulkan backend failed to start");
    }
    imguiVulkan_ = true;
    Result<void> fonts = vulkan::submitAndWait(
        *context_, [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    if (!fonts) return fonts.error();
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    return {};
}

void App::loadSettings() {
    Result<fs::path> config = configDirectory();
    if (!config) {
        state_.report("Settings will not be kept: " + config.error().message, true);
        return;
    }
    configDir_ = *config;
    KeymapLoad keys = loadKeymap(keymapFile(*configDir_));
    state_.keymap = keys.keymap;
    PreferencesLoad prefs = loadPreferences(preferencesFile(*configDir_));
    state_.preferences = prefs.preferences;
    RecentFilesLoad recent = loadRecentFiles(recentFilesFile(*configDir_));
    state_.recent = recent.recent;
    for (const std::string* problem : {&keys.problem, &prefs.problem, &recent.problem}) {
        if (!problem->empty()) state_.report(*problem, true);
    }
}

void App::startSession() {
    if (!options_.file.empty()) {
        std::error_code ec;
        if (fs::exists(options_.file, ec)) {
            openPath(options_.file);
        } else {
            state_.path = fs::absolute(options_.file, ec);
            state_.report("New project: Save writes " + state_.path.string());
        }
    } else {
        Result<EditorSession> opened = EditorSession::open(options_.defaultScene);
        if (opened) {
            state_.session = std::move(*opened);
            state_.report("The default scene, as an untitled copy: Save asks where to keep it");
        } else {
            state_.report("Could not open the default scene: " + opened.error().message, true);
        }
        state_.frame = static_cast<float>(state_.session.document().timeline().startFrame);
    }
    if (!state_.session.document().components().empty()) {
        state_.selected = state_.session.document().components().front().id;
    }
    if (options_.frame) state_.frame = *options_.frame;
    state_.playing = options_.play;

    if (options_.benchmarkFrames) return;  // a measurement leaves no traces and asks nothing
    Result<ShutdownSignals> signals = ShutdownSignals::install();
    if (signals) signals_.emplace(std::move(*signals));
    Result<fs::path> recovery = recoveryDirectory();
    if (!recovery) {
        state_.report("No autosave: " + recovery.error().message, true);
        return;
    }
    Result<RecoveryScan> scan = scanRecovery(*recovery, ::getpid());
    if (scan && scan->newest()) {
        offerRecovery_ = *scan->newest();
        if (options_.printLayout) out_ << "offer-recovery " << offerRecovery_->autosave.string() << std::endl;
    }
    AutosaveOptions autosave;
    autosave.interval = std::chrono::minutes(std::clamp(state_.preferences.autosaveMinutes, 1, 60));
    Result<Autosaver> saver = Autosaver::create(*recovery, autosave, AutosaveClock::now(), ::getpid());
    if (!saver) {
        state_.report("No autosave: " + saver.error().message, true);
        return;
    }
    autosaver_.emplace(std::move(*saver));
    if (!state_.path.empty()) (void)autosaver_->setDocumentPath(state_.path);
}

void App::shutdown() {
    if (context_) context_->waitIdle();
    if (imguiVulkan_) ImGui_ImplVulkan_Shutdown();
    if (imguiContext_) ImGui::DestroyContext();
    imguiVulkan_ = imguiContext_ = false;
    if (imguiPool_) vkDestroyDescriptorPool(vulkan::device(*context_), imguiPool_, nullptr);
    imguiPool_ = VK_NULL_HANDLE;
    viewport_.release();
    referenceTarget_.reset();
    renderer_.reset();
    swapchain_.reset();
    hostFrame_.reset();
    shm_.reset();
    context_.reset();
    if (window_) glfwDestroyWindow(window_);
    window_ = nullptr;
    if (glfwReady_) glfwTerminate();
    glfwReady_ = false;
}

int runEditor(const EditorOptions& options, std::ostream& out, std::ostream& err) {
    App app(options, out, err);
    return app.run();
}

}  // namespace sf::editor
