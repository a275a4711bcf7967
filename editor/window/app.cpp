// The editor's window: GLFW, the Vulkan context and swapchain, Dear ImGui, the layout of the panels, the
// actions, the dialogs of "Never lose work", and the frame loop with its timing (issue 5).
//
// A frame: events -> UI (panels and the edits they make, then the requests they queued; the timeline panel
// advances playback by ImGui's frame time) -> regeneration
// (Evaluator::evaluate at the current frame, preview detail while something moves) -> drawing (the
// viewport's offscreen frame) -> presenting (the viewport copied into the window, ImGui drawn over it).
// Each part is timed; state.times holds the last frame's split and --benchmark prints medians.
//
// Waiting: when nothing moves (no playback, stroke, drag or tool), the loop sleeps in
// glfwWaitEventsTimeout(0.25) so an idle editor costs nothing, yet wakes often enough to notice a
// SIGTERM (app/autosave.hpp) and to autosave on time.
#include "window/app.hpp"

#include "app/autosave.hpp"
#include "app/edit.hpp"
#include "app/paths.hpp"
#include "app/timeline_view.hpp"
#include "view/scene_view.hpp"
#include "window/canvas.hpp"
#include "window/file_dialog.hpp"
#include "window/input.hpp"
#include "window/keymap_panel.hpp"
#include "window/panels.hpp"
#include "window/platform.hpp"
#include "window/shm_present.hpp"
#include "window/state.hpp"
#include "window/viewport.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/io/obj.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/png.hpp>
#include <sketchform/render/swapchain.hpp>
#include <sketchform/render/vulkan_interop.hpp>

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace sf::editor {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string glfwErrorText() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

// What a file dialog was opened for.
enum class DialogPurpose : std::uint8_t { Open, SaveAs, ExportObj, RenderPng };

// What to do once the unsaved-changes question is answered (and a save, if chosen, succeeded).
enum class Pending : std::uint8_t { None, Quit, NewFile, OpenFile };

struct Percentiles {
    double median = 0.0;
    double p95 = 0.0;
};
Percentiles percentiles(std::vector<double> values) {
    if (values.empty()) return {};
    std::sort(values.begin(), values.end());
    const auto at = [&](double q) {
        const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
        return values[std::min(i, values.size() - 1)];
    };
    return {at(0.5), at(0.95)};
}

// A hash of everything ImGui will draw: vertices, indices, and each command's clip rectangle, texture and
// range. Two frames with the same hash draw the same picture (the font atlas does not change).
std::uint64_t hashDrawData(const ImDrawData* data) {
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&h](const void* bytes, std::size_t size) {
        h ^= std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(bytes), size));
        h *= 1099511628211ull;
    };
    if (!data) return 0;
    for (int n = 0; n < data->CmdListsCount; ++n) {
        const ImDrawList* list = data->CmdLists[n];
        mix(list->VtxBuffer.Data, static_cast<std::size_t>(list->VtxBuffer.Size) * sizeof(ImDrawVert));
        mix(list->IdxBuffer.Data, static_cast<std::size_t>(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            mix(&cmd.ClipRect, sizeof cmd.ClipRect);
            mix(&cmd.TextureId, sizeof cmd.TextureId);
            mix(&cmd.VtxOffset, sizeof cmd.VtxOffset);
            mix(&cmd.IdxOffset, sizeof cmd.IdxOffset);
            mix(&cmd.ElemCount, sizeof cmd.ElemCount);
        }
    }
    return h;
}

class App {
public:
    App(const EditorOptions& options, std::ostream& out, std::ostream& err)
        : options_(options), out_(out), err_(err) {}
    ~App() { shutdown(); }
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    int run();

private:
    // Setup and teardown.
    Result<void> openWindow();
    Result<void> initImGui();
    void loadSettings();
    void startSession();
    void shutdown();

    // The frame.
    void frame();
    void buildUi();
    void layoutPanels();
    void menuBar();
    void statusBar();
    void dialogs();
    void shortcuts();
    void regenerate();
    void scriptStroke();
    Result<PresentResult> presentThroughShm(const std::function<void(VkCommandBuffer)>& record,
                                            std::array<float, 4> clear,
                                            std::span<const vulkan::Underlay> underlays, int width,
                                            int height);
    void publishTimes(const FrameTimes& frame);

    // Actions and files.
    void runAction(Action action);
    void requestQuit();
    void ask(Pending then);
    void continuePending();
    bool saveTo(const fs::path& path);
    void save();
    void openPath(const fs::path& path);
    void newFile();
    void exportObj(const fs::path& path);
    void renderPng(const fs::path& path);
    void openDialog(DialogPurpose purpose);
    [[nodiscard]] fs::path dialogFolder() const;
    void updateTitle();
    std::string shortcut(Action action) const;

    static void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);

    EditorOptions options_;
    std::ostream& out_;
    std::ostream& err_;

    GLFWwindow* window_ = nullptr;
    bool glfwReady_ = false;
    std::optional<Context> context_;
    std::optional<Swapchain> swapchain_;          // GPUs, and anything without MIT-SHM
    std::optional<vulkan::HostFrame> hostFrame_;  // CPU devices under X11: drawn offscreen...
    std::optional<ShmPresenter> shm_;             // ...and put into the window through MIT-SHM
    std::optional<SceneRenderer> renderer_;
    VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
    bool imguiContext_ = false;
    bool imguiVulkan_ = false;
    std::atomic<int> validationMessages_{0};

    EditorState state_;
    Evaluator evaluator_;
    PreviewDetail preview_;
    Canvas canvas_;
    Viewport viewport_;
    FileDialog fileDialog_;
    DialogPurpose dialogPurpose_ = DialogPurpose::Open;
    ImGuiPlatform platform_;
    KeymapEditor keymapEditor_;
    bool showKeymap_ = false;
    bool showPreferences_ = false;
    std::optional<fs::path> configDir_;
    std::optional<Autosaver> autosaver_;
    std::optional<ShutdownSignals> signals_;
    std::optional<CrashedSession> offerRecovery_;
    bool recoveryAsked_ = false;

    Pending pending_ = Pending::None;
    fs::path pendingPath_;
    bool askOpen_ = false;
    std::string errorDialog_;  // a message shown in a modal (a file that failed to open)
    bool errorDialogOpen_ = false;

    std::vector<Chord> keyQueue_;                       // filled by keyCallback between frames
    int framebufferWidth_ = 0, framebufferHeight_ = 0;  // at creation, for the swapchain
    bool running_ = true;
    bool signalled_ = false;
    std::string title_;
    std::uint64_t lastChange_ = ~std::uint64_t{0};
    Clock::time_point lastFrame_ = Clock::now();
    bool printedLayout_ = false;
    FrameStats lastRegen_;
    FrameTimes timeSums_;  // of the frames since the figures on screen were last updated
    int timeFrames_ = 0;
    Clock::time_point timesShown_ = Clock::now();
    bool forcePresent_ = true;
    std::uint64_t presentedHash_ = 0;
    std::uint64_t framesPresented_ = 0;
    ComponentId printedSelection_ = kNoComponent;
    glm::vec2 canvasMin_{0.0f};
    glm::vec2 canvasSize_{0.0f};
    int framesDrawn_ = 0;
    std::vector<double> uiMs_, regenMs_, drawMs_, presentMs_, totalMs_;
};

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
    info.validation = validation && std::string(validation) == "1";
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

Result<void> App::initImGui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imguiContext_ = true;
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember in an imgui.ini
    ImGui::StyleColorsDark();
    const float scale = state_.preferences.uiScale;
    ImGui::GetStyle().ScaleAllSizes(scale);
    io.FontGlobalScale = scale;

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

int App::run() {
    if (Result<void> opened = openWindow(); !opened) {
        err_ << "sketchform: " << opened.error().message << '\n';
        return 1;
    }
    loadSettings();
    if (Result<void> ui = initImGui(); !ui) {
        err_ << "sketchform: " << ui.error().message << '\n';
        return 1;
    }
    startSession();
    lastFrame_ = Clock::now();
    while (running_) {
        frame();
        if (options_.benchmarkFrames && framesDrawn_ >= *options_.benchmarkFrames) running_ = false;
    }
    if (autosaver_) {
        if (signalled_ && state_.session.dirty()) {
            (void)autosaver_->saveNow(state_.session);
            (void)autosaver_->finish(true);
        } else {
            (void)autosaver_->finish(false);
        }
    }
    if (options_.benchmarkFrames) {
        const auto line = [&](const char* name, const std::vector<double>& v) {
            const Percentiles p = percentiles(v);
            char text[128];
            std::snprintf(text, sizeof text, "  %-12s median %7.2f ms   p95 %7.2f ms\n", name, p.median,
                          p.p95);
            out_ << text;
        };
        const Percentiles total = percentiles(totalMs_);
        out_ << "editor benchmark: " << framesDrawn_ << " frames, " << state_.session.document().size()
             << " components, " << (state_.playing ? "playing" : "idle") << " at frame " << state_.frame
             << ", device " << context_->device().name << '\n';
        out_ << "  " << lastRegen_.failed << " components failed to generate on the last frame; "
             << state_.session.undoSteps() << " edits made\n";
        line("ui", uiMs_);
        line("regenerate", regenMs_);
        line("draw", drawMs_);
        line("present", presentMs_);
        line("frame", totalMs_);
        char fps[64];
        std::snprintf(fps, sizeof fps, "  %.1f frames per second (median)\n",
                      total.median > 0.0 ? 1000.0 / total.median : 0.0);
        out_ << fps;
    }
    const int validation = validationMessages_.load();
    shutdown();
    if (validation > 0) {
        err_ << "sketchform: " << validation << " Vulkan validation message(s) (see above)\n";
        return 1;
    }
    return 0;
}

void App::frame() {
    const bool busy = state_.playing || canvas_.busy() || viewport_.moving() || viewport_.toolRunning() ||
                      options_.benchmarkFrames.has_value() || ImGui::IsAnyMouseDown();
    if (busy) {
        glfwPollEvents();
    } else {
        glfwWaitEventsTimeout(0.25);
    }
    const Clock::time_point start = Clock::now();
    const double sinceLast = std::chrono::duration<double>(start - lastFrame_).count();
    lastFrame_ = start;

    if (ShutdownSignals::requested() != 0) {
        signalled_ = true;
        running_ = false;
        return;
    }
    if (glfwWindowShouldClose(window_)) {
        glfwSetWindowShouldClose(window_, GLFW_FALSE);
        requestQuit();
    }
    const int fbWidth = platform_.framebufferWidth(), fbHeight = platform_.framebufferHeight();
    if (swapchain_) {
        swapchain_->resize(static_cast<std::uint32_t>(std::max(fbWidth, 0)),
                           static_cast<std::uint32_t>(std::max(fbHeight, 0)));
    }

    buildUi();
    const double uiMs = msSince(start);

    const Clock::time_point regenStart = Clock::now();
    regenerate();
    const double regenMs = msSince(regenStart);

    const Clock::time_point drawStart = Clock::now();
    const float pixelScale = platform_.windowWidth() > 0
                                 ? static_cast<float>(fbWidth) / static_cast<float>(platform_.windowWidth())
                                 : 1.0f;
    // Under frame-time pressure the viewport sheds pixels too (on a CPU device pixels cost more than
    // geometry): no multisampling from the first level, half resolution at the top two.
    const std::uint8_t pressure = preview_.pressure().level;
    const bool shedding = state_.preferences.previewDetail && pressure >= 1;
    const std::uint32_t samples = shedding ? 1u : static_cast<std::uint32_t>(state_.preferences.msaaSamples);
    const float resolution = state_.preferences.previewDetail && pressure >= 3 ? 0.5f : 1.0f;

    if (Result<RenderStats> drawn =
            viewport_.render(*context_, *renderer_, state_, pixelScale, samples, resolution);
        !drawn) {
        state_.report("Viewport: " + drawn.error().message, true);
    }
    const double drawMs = msSince(drawStart);

    const Clock::time_point presentStart = Clock::now();
    ImGui::Render();
    ImDrawData* drawData = ImGui::GetDrawData();
    std::vector<vulkan::Underlay> underlays;
    if (RenderTarget* target = viewport_.target()) {
        underlays.push_back({target, viewport_.pixelOrigin().x, viewport_.pixelOrigin().y,
                             viewport_.pixelSize().x, viewport_.pixelSize().y});
    }
    const ImVec4 background = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    // A frame identical to the one on screen (the same ImGui geometry, the viewport not redrawn, the
    // same window size) is not presented again: an idle editor then costs its UI pass and nothing else.
    // The window system asking for a redraw (an expose) forces one.
    const std::uint64_t uiHash = hashDrawData(drawData) ^ (static_cast<std::uint64_t>(fbWidth) << 32) ^
                                 static_cast<std::uint64_t>(fbHeight);
    // --benchmark presents every frame: its figures are the cost of a frame that shows something (a
    // hover, a blinking cursor), not of one skipped.
    const bool same =
        !forcePresent_ && !options_.benchmarkFrames && uiHash == presentedHash_ && !viewport_.drewLastFrame();
    Result<PresentResult> presented = PresentResult::Presented;
    if (!same) {
        const auto recordUi = [&](VkCommandBuffer cmd) { ImGui_ImplVulkan_RenderDrawData(drawData, cmd); };
        const std::array<float, 4> clear{background.x, background.y, background.z, 1.0f};
        if (swapchain_) {
            presented = vulkan::presentRecorded(*swapchain_, recordUi, clear, underlays);
        } else {
            presented = presentThroughShm(recordUi, clear, underlays, fbWidth, fbHeight);
        }
        presentedHash_ = presented && *presented == PresentResult::Presented ? uiHash : 0;
        forcePresent_ = false;
        ++framesPresented_;
    }
    if (!presented) {
        err_ << "sketchform: " << presented.error().message << '\n';
        running_ = false;
    }
    const double presentMs = msSince(presentStart);

    if (!presented || *presented == PresentResult::Minimised) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // nothing shows; do not spin
    }
    if (autosaver_) {
        Result<bool> autosaved = autosaver_->poll(state_.session, AutosaveClock::now());
        if (!autosaved) state_.report("Autosave failed: " + autosaved.error().message, true);
    }
    updateTitle();

    // The frame's own work, without the wait for events before it: what the preview detail budgets.
    // --benchmark measures frame to frame instead (it never waits).
    const double frameMs = msSince(start);
    publishTimes(
        FrameTimes{uiMs, regenMs, drawMs, presentMs, frameMs, lastRegen_, preview_.pressure().level});
    DetailSettings settings = preview_.settings();
    settings.frameBudgetMs = std::clamp(state_.preferences.frameBudgetMs, 4.0f, 1000.0f);
    preview_.setSettings(settings);
    // The first frames compile pipelines and build every mesh: they say nothing about the steady state.
    if (framesDrawn_ >= 3) preview_.frameFinished(static_cast<float>(frameMs));
    ++framesDrawn_;
    if (options_.benchmarkFrames && framesDrawn_ > 1) {  // the first frame builds everything: left out
        uiMs_.push_back(uiMs);
        regenMs_.push_back(regenMs);
        drawMs_.push_back(drawMs);
        presentMs_.push_back(presentMs);
        totalMs_.push_back(sinceLast * 1e3);
    }
    if (options_.printLayout && printedLayout_ && state_.selected != printedSelection_) {
        printedSelection_ = state_.selected;
        const Component* c = state_.selectedComponent();
        out_ << "selected " << state_.selected << ' ' << (c ? c->name : std::string("(none)")) << std::endl;
    }
    if (options_.printLayout && !printedLayout_ && framesDrawn_ >= 2) {
        printedLayout_ = true;
        out_ << "present " << (hostFrame_ ? "shm" : "swapchain") << std::endl;
        const glm::vec2 c0 = canvasMin_, cs = canvasSize_;
        const glm::vec2 v0 = viewport_.regionMin(), vs = viewport_.regionSize();
        out_ << "layout canvas " << std::lround(c0.x) << ' ' << std::lround(c0.y) << ' ' << std::lround(cs.x)
             << ' ' << std::lround(cs.y) << " viewport " << std::lround(v0.x) << ' ' << std::lround(v0.y)
             << ' ' << std::lround(vs.x) << ' ' << std::lround(vs.y) << std::endl;
    }
}

// The MIT-SHM path: the frame drawn offscreen at the window's size (a new HostFrame when it changed),
// then its pixels put into the window.
Result<PresentResult> App::presentThroughShm(const std::function<void(VkCommandBuffer)>& record,
                                             std::array<float, 4> clear,
                                             std::span<const vulkan::Underlay> underlays, int width,
                                             int height) {
    if (width <= 0 || height <= 0) return PresentResult::Minimised;
    const auto w = static_cast<std::uint32_t>(width), h = static_cast<std::uint32_t>(height);
    if (hostFrame_->width() != w || hostFrame_->height() != h) {
        Result<vulkan::HostFrame> resized = vulkan::HostFrame::create(*context_, w, h);
        if (!resized) return resized.error();
        hostFrame_ = std::move(*resized);
    }
    Result<const std::uint8_t*> pixels = hostFrame_->draw(record, clear, underlays);
    if (!pixels) return pixels.error();
    if (Result<void> shown = shm_->present(*pixels, w, h); !shown) return shown.error();
    return PresentResult::Presented;
}

// The frame time figures on screen (state.times) are means over half a second, not the last frame's:
// they can be read, and an idle editor's picture stays the same from frame to frame, so it is not
// presented again (see frame()).
void App::publishTimes(const FrameTimes& frame) {
    timeSums_.uiMs += frame.uiMs;
    timeSums_.regenMs += frame.regenMs;
    timeSums_.drawMs += frame.drawMs;
    timeSums_.presentMs += frame.presentMs;
    timeSums_.totalMs += frame.totalMs;
    ++timeFrames_;
    if (Clock::now() - timesShown_ < std::chrono::milliseconds(500)) return;
    const double n = timeFrames_;
    state_.times = FrameTimes{timeSums_.uiMs / n,      timeSums_.regenMs / n, timeSums_.drawMs / n,
                              timeSums_.presentMs / n, timeSums_.totalMs / n, frame.regen,
                              frame.detailPressure};
    timeSums_ = FrameTimes{};
    timeFrames_ = 0;
    timesShown_ = Clock::now();
}

// --benchmark N --draw: the mouse draws a stroke across the canvas again and again, as an artist
// oversketching a profile would: 30 frames with the button held along a hump, then a release (which
// commits the stroke: one undo step, and the selected component regenerates), then 4 frames up.
void App::scriptStroke() {
    constexpr int kHeld = 30, kPeriod = 34;
    if (canvasSize_.x < 8.0f || canvasSize_.y < 8.0f || framesDrawn_ < 2) return;
    const int phase = framesDrawn_ % kPeriod;
    const float t = std::min(static_cast<float>(phase) / static_cast<float>(kHeld - 1), 1.0f);
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = {canvasMin_.x + canvasSize_.x * (0.2f + 0.6f * t),
                   canvasMin_.y + canvasSize_.y * (0.55f - 0.3f * std::sin(t * 3.14159265f))};
    for (bool& down : io.MouseDown) down = false;
    io.MouseDown[0] = phase < kHeld;
}

void App::regenerate() {
    const Document& doc = state_.session.document();
    const unsigned threads = state_.preferences.threads > 0
                                 ? static_cast<unsigned>(state_.preferences.threads)
                                 : std::max(1u, std::thread::hardware_concurrency());
    const bool moving = state_.playing || canvas_.busy() || viewport_.moving() || viewport_.toolRunning() ||
                        state_.session.editing();
    std::span<const std::uint8_t> detail;
    if (state_.preferences.previewDetail && moving) {
        DetailFrame frame;
        detail = preview_.choose(doc, evaluator_, viewport_.camera, viewport_.regionSize(), frame);
    }
    lastRegen_ = evaluator_.evaluate(doc, state_.frame, threads, detail);
    state_.evaluator = &evaluator_;
}

void App::buildUi() {
    ImGui_ImplVulkan_NewFrame();
    platform_.newFrame();
    if (options_.benchmarkFrames && options_.benchmarkDraws) scriptStroke();
    ImGui::NewFrame();
    state_.evaluator = &evaluator_;
    state_.keysPressed.clear();
    state_.keysCaptured = false;
    if (!ImGui::GetIO().WantTextInput) state_.keysPressed = keyQueue_;
    keyQueue_.clear();

    menuBar();
    layoutPanels();
    statusBar();
    if (showKeymap_ && keymapEditor_.draw(state_, &showKeymap_) && configDir_) {
        if (Result<void> saved = saveKeymap(state_.keymap, keymapFile(*configDir_)); !saved) {
            state_.report("Could not save the key bindings: " + saved.error().message, true);
        }
    }
    dialogs();
    shortcuts();
    // Requests from the panels and the shortcuts, in order; an action may queue another.
    for (std::size_t i = 0; i < state_.requests.size() && i < 64; ++i) runAction(state_.requests[i]);
    state_.requests.clear();
    if (state_.openRequest) {
        const fs::path path = *state_.openRequest;
        state_.openRequest.reset();
        pendingPath_ = path;
        if (state_.session.dirty()) {
            ask(Pending::OpenFile);
        } else {
            openPath(path);
        }
    }
}

void App::layoutPanels() {
    const ImGuiViewport* screen = ImGui::GetMainViewport();
    const float scale = state_.preferences.uiScale;
    const float top = screen->WorkPos.y;
    const float statusHeight = ImGui::GetFrameHeight();
    const float width = screen->WorkSize.x;
    const float height = screen->WorkSize.y - statusHeight;
    const float leftWidth = std::min(320.0f * scale, width * 0.3f);
    const float timelineHeight = std::min(170.0f * scale, height * 0.35f);
    const float centreWidth = width - leftWidth;
    const float centreHeight = height - timelineHeight;
    // No window backgrounds: the frame is cleared to the window colour before ImGui draws (presentRecorded),
    // so the panels sit on it as if they had one. On lavapipe, a blended background quad per panel is
    // a second full-window pass of fragments, the largest single cost of a frame.
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;
    const auto place = [&](float x, float y, float w, float h) {
        ImGui::SetNextWindowPos({screen->WorkPos.x + x, top + y});
        ImGui::SetNextWindowSize({std::max(w, 1.0f), std::max(h, 1.0f)});
    };
    const float listHeight = std::floor(centreHeight * 0.42f);
    place(0.0f, 0.0f, leftWidth, listHeight);
    if (ImGui::Begin("Components", nullptr, fixed)) drawComponentsPanel(state_);
    ImGui::End();
    place(0.0f, listHeight, leftWidth, centreHeight - listHeight);
    if (ImGui::Begin("Properties", nullptr, fixed)) drawPropertiesPanel(state_);
    ImGui::End();

    const float half = std::floor(centreWidth * 0.5f);
    place(leftWidth, 0.0f, half, centreHeight);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0.0f, 0.0f});
    if (ImGui::Begin("Canvas", nullptr,
                     fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        canvasMin_ = {at.x, at.y};
        canvasSize_ = {avail.x, avail.y};
        canvas_.draw(state_);
    }
    ImGui::End();
    place(leftWidth + half, 0.0f, centreWidth - half, centreHeight);
    if (ImGui::Begin("Viewport", nullptr,
                     fixed | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoScrollbar |
                         ImGuiWindowFlags_NoScrollWithMouse)) {
        viewport_.draw(state_);
    }
    ImGui::End();
    ImGui::PopStyleVar();

    place(leftWidth, centreHeight, centreWidth, timelineHeight);
    if (ImGui::Begin("Timeline", nullptr, fixed)) drawTimelinePanel(state_);
    ImGui::End();
    // The timeline's row under the lists: a key legend for beginners.
    place(0.0f, centreHeight, leftWidth, timelineHeight);
    if (ImGui::Begin("Keys", nullptr, fixed)) {
        const Action tips[] = {Action::NewLathe,  Action::Undo,   Action::Redo, Action::Save,
                               Action::PlayPause, Action::AddKey, Action::Grab, Action::FrameSelected};
        for (Action a : tips) {
            ImGui::TextDisabled("%-10s", shortcut(a).c_str());
            ImGui::SameLine(110.0f * scale);
            ImGui::TextUnformatted(actionLabel(a));
        }
    }
    ImGui::End();
}

std::string App::shortcut(Action action) const {
    const std::optional<Chord> chord = state_.keymap.chordFor(action);
    return chord ? toString(*chord) : std::string();
}

void App::menuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    const auto item = [&](Action action, bool enabled = true, const char* label = nullptr) {
        const std::string keys = shortcut(action);
        if (ImGui::MenuItem(label ? label : actionLabel(action), keys.empty() ? nullptr : keys.c_str(), false,
                            enabled)) {
            state_.request(action);
        }
    };
    if (ImGui::BeginMenu("File")) {
        item(Action::NewFile);
        item(Action::Open, true, "Open...");
        if (ImGui::BeginMenu("Open recent", !state_.recent.items().empty())) {
            for (const fs::path& path : state_.recent.items()) {
                if (ImGui::MenuItem(path.filename().string().c_str(), path.parent_path().string().c_str())) {
                    state_.openRequest = path;
                }
            }
            ImGui::Separator();
            if (ImGui::MenuItem("Clear the list")) {
                state_.recent.clear();
                if (configDir_) (void)saveRecentFiles(state_.recent, recentFilesFile(*configDir_));
            }
            ImGui::EndMenu();
        }
        item(Action::Save);
        item(Action::SaveAs, true, "Save as...");
        ImGui::Separator();
        item(Action::ExportObj, true, "Export OBJ...");
        item(Action::RenderPng, true, "Render PNG...");
        ImGui::Separator();
        if (ImGui::MenuItem("Preferences...")) showPreferences_ = true;
        if (ImGui::MenuItem("Key bindings...")) showKeymap_ = true;
        ImGui::Separator();
        item(Action::Quit);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        const std::string undo = state_.session.undoLabel(), redo = state_.session.redoLabel();
        const std::string undoText = undo.empty() ? "Undo" : "Undo " + undo;
        const std::string redoText = redo.empty() ? "Redo" : "Redo " + redo;
        item(Action::Undo, state_.session.canUndo(), undoText.c_str());
        item(Action::Redo, state_.session.canRedo(), redoText.c_str());
        ImGui::Separator();
        const bool selected = state_.selectedComponent() != nullptr;
        item(Action::Duplicate, selected);
        item(Action::Mirror, selected && state_.selectedComponent()->mirrorOf == kNoComponent);
        item(Action::Delete, selected);
        item(Action::Hide, selected);
        item(Action::ClearLayer, selected);
        ImGui::Separator();
        item(Action::Grab, selected);
        item(Action::Scale, selected);
        item(Action::Rotate, selected);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Add")) {
        item(Action::NewLathe);
        item(Action::NewSweep);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        item(Action::FrameSelected);
        item(Action::ViewFront);
        item(Action::ViewSide);
        item(Action::ViewTop);
        bool perspective = viewport_.camera.projection == ProjectionKind::Perspective;
        if (ImGui::MenuItem("Perspective", nullptr, &perspective)) {
            viewport_.camera.projection =
                perspective ? ProjectionKind::Perspective : ProjectionKind::Orthographic;
        }
        ImGui::MenuItem("Grid and axes", nullptr, &state_.preferences.showGrid);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Timeline")) {
        item(Action::PlayPause, true, state_.playing ? "Pause" : "Play");
        item(Action::NextFrame);
        item(Action::PreviousFrame);
        item(Action::AddKey, state_.selectedComponent() != nullptr);
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void App::statusBar() {
    const ImGuiViewport* screen = ImGui::GetMainViewport();
    const float h = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos({screen->WorkPos.x, screen->WorkPos.y + screen->WorkSize.y - h});
    ImGui::SetNextWindowSize({screen->WorkSize.x, h});
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f, 2.0f});
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("##status", nullptr, flags)) {
        if (state_.statusIsError) {
            ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "%s", state_.status.c_str());
        } else {
            ImGui::TextUnformatted(state_.status.c_str());
        }
        char right[160];
        std::snprintf(right, sizeof right, "frame %.1f   %zu components   %zu regenerated   %.1f ms",
                      static_cast<double>(state_.frame), state_.session.document().size(),
                      state_.times.regen.regenerated, state_.times.totalMs);
        ImGui::SameLine(std::max(ImGui::GetWindowWidth() - ImGui::CalcTextSize(right).x - 12.0f, 0.0f));
        ImGui::TextDisabled("%s", right);
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void App::shortcuts() {
    if (state_.keysCaptured || fileDialog_.isOpen() || askOpen_ || errorDialogOpen_) return;
    for (const Chord& chord : state_.keysPressed) {
        if (viewport_.toolRunning()) {
            viewport_.toolKey(state_, chord.key);
            continue;
        }
        if (const std::optional<Action> action = state_.keymap.actionFor(chord)) runAction(*action);
    }
}

void App::dialogs() {
    // Unsaved changes.
    if (askOpen_) ImGui::OpenPopup("Unsaved changes");
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string name = state_.path.empty() ? "untitled" : state_.path.filename().string();
        ImGui::Text("Save the changes to %s first?", name.c_str());
        std::optional<QuitAnswer> answer;
        if (ImGui::Button("Save")) answer = QuitAnswer::Save;
        ImGui::SameLine();
        if (ImGui::Button("Discard")) answer = QuitAnswer::Discard;
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            answer = QuitAnswer::Cancel;
        }
        if (answer) {
            askOpen_ = false;
            ImGui::CloseCurrentPopup();
            switch (answerQuit(*answer)) {
                case QuitStep::Save:
                    if (state_.path.empty()) {
                        openDialog(DialogPurpose::SaveAs);  // continues after the dialog
                    } else if (afterSave(saveTo(state_.path)) == QuitStep::Exit) {
                        continuePending();
                    } else {
                        pending_ = Pending::None;
                    }
                    break;
                case QuitStep::Exit:
                    continuePending();
                    break;
                default:
                    pending_ = Pending::None;
                    break;
            }
        }
        ImGui::EndPopup();
    }

    // A file that failed to open.
    if (errorDialogOpen_) ImGui::OpenPopup("Could not open");
    if (ImGui::BeginPopupModal("Could not open", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(560.0f);
        ImGui::TextUnformatted(errorDialog_.c_str());
        ImGui::PopTextWrapPos();
        ImGui::TextDisabled("Your current work is unchanged.");
        if (ImGui::Button("OK") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            errorDialogOpen_ = false;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    // Crash recovery, asked once at start.
    if (offerRecovery_ && !recoveryAsked_) {
        ImGui::OpenPopup("Restore work?");
        recoveryAsked_ = true;
    }
    if (ImGui::BeginPopupModal("Restore work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const CrashedSession& crashed = *offerRecovery_;
        const std::string from = crashed.document.empty() ? "an untitled project" : crashed.document.string();
        ImGui::Text("Sketchform did not close cleanly last time.");
        ImGui::Text("Restore the autosaved work on %s?", from.c_str());
        if (ImGui::Button("Restore")) {
            Result<EditorSession> restored =
                EditorSession::open(crashed.autosave, EditorSession::OpenAs::Recovered);
            if (restored) {
                state_.session = std::move(*restored);
                state_.path = crashed.document;
                state_.selected = kNoComponent;
                evaluator_.clear();
                viewport_.reframe();
                if (autosaver_) (void)autosaver_->setDocumentPath(state_.path);
                (void)forgetCrashedSession(crashed);
                state_.report("Restored the autosaved work: save it to keep it");
            } else {
                state_.report("Could not restore: " + restored.error().message, true);
            }
            offerRecovery_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard it")) {
            (void)forgetCrashedSession(crashed);
            offerRecovery_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Ask next time")) {
            offerRecovery_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    // The file dialog.
    if (std::optional<fs::path> chosen = fileDialog_.draw()) {
        switch (dialogPurpose_) {
            case DialogPurpose::Open:
                state_.openRequest = *chosen;
                break;
            case DialogPurpose::SaveAs:
                if (saveTo(*chosen)) {
                    continuePending();
                } else {
                    pending_ = Pending::None;
                }
                break;
            case DialogPurpose::ExportObj:
                exportObj(*chosen);
                break;
            case DialogPurpose::RenderPng:
                renderPng(*chosen);
                break;
        }
    } else if (!fileDialog_.isOpen() && dialogPurpose_ == DialogPurpose::SaveAs &&
               pending_ != Pending::None && !askOpen_) {
        pending_ = Pending::None;  // Save As was cancelled: stay (afterSave(false))
    }

    // Preferences.
    if (showPreferences_) {
        ImGui::SetNextWindowSize({420.0f, 0.0f}, ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Preferences", &showPreferences_)) {
            Preferences& p = state_.preferences;
            const Preferences before = p;
            ImGui::SliderInt("Autosave every (minutes; at next start)", &p.autosaveMinutes, 1, 60);
            ImGui::Checkbox("Grid and axes", &p.showGrid);
            ImGui::Checkbox("Coarser preview while moving", &p.previewDetail);
            ImGui::SliderFloat("Frame budget (ms)", &p.frameBudgetMs, 4.0f, 100.0f, "%.0f");
            int msaa = p.msaaSamples == 1 ? 0 : p.msaaSamples == 2 ? 1 : p.msaaSamples == 4 ? 2 : 3;
            if (ImGui::Combo("Multisampling", &msaa,
                             "off\0"
                             "2x\0"
                             "4x\0"
                             "8x\0"))
                p.msaaSamples = 1 << msaa;
            ImGui::Checkbox("Onion skins", &p.onionSkins);
            ImGui::SliderInt("Threads (0: all cores)", &p.threads, 0, 64);
            ImGui::SliderFloat("Interface scale (at next start)", &p.uiScale, 0.5f, 3.0f, "%.2f");
            ImGui::Checkbox("Vsync (at next start)", &p.vsync);
            if (!(p == before) && configDir_) {
                if (Result<void> saved = savePreferences(p, preferencesFile(*configDir_)); !saved) {
                    state_.report("Could not save the preferences: " + saved.error().message, true);
                }
            }
        }
        ImGui::End();
    }
}

void App::requestQuit() {
    if (options_.benchmarkFrames) {
        running_ = false;
        return;
    }
    switch (decideQuit(QuitReason::UserRequest, state_.session.dirty())) {
        case QuitStep::Exit:
            running_ = false;
            break;
        case QuitStep::Ask:
            ask(Pending::Quit);
            break;
        default:
            break;
    }
}

void App::ask(Pending then) {
    pending_ = then;
    askOpen_ = true;
}

void App::continuePending() {
    const Pending pending = pending_;
    pending_ = Pending::None;
    switch (pending) {
        case Pending::Quit:
            running_ = false;
            break;
        case Pending::NewFile:
            newFile();
            break;
        case Pending::OpenFile:
            openPath(pendingPath_);
            break;
        case Pending::None:
            break;
    }
}

bool App::saveTo(const fs::path& path) {
    if (viewport_.toolRunning()) viewport_.toolKey(state_, Key::Escape);
    state_.session.commit();  // a slider still held: keep what it shows
    Result<void> saved = state_.session.save(path);
    if (!saved) {
        state_.report("Could not save: " + saved.error().message, true);
        return false;
    }
    std::error_code ec;
    state_.path = fs::absolute(path, ec);
    state_.recent.add(state_.path);
    if (configDir_) (void)saveRecentFiles(state_.recent, recentFilesFile(*configDir_));
    if (autosaver_) (void)autosaver_->setDocumentPath(state_.path);
    state_.report("Saved " + state_.path.string());
    if (options_.printLayout) out_ << "saved " << state_.path.string() << std::endl;
    return true;
}

void App::save() {
    if (state_.path.empty()) {
        openDialog(DialogPurpose::SaveAs);
    } else {
        (void)saveTo(state_.path);
    }
}

void App::openPath(const fs::path& path) {
    Result<EditorSession> opened = EditorSession::open(path);
    if (!opened) {
        errorDialog_ = opened.error().message;
        errorDialogOpen_ = true;
        if (options_.printLayout) out_ << "error " << errorDialog_ << std::endl;
        state_.recent.remove(path);
        return;
    }
    state_.session = std::move(*opened);
    std::error_code ec;
    state_.path = fs::absolute(path, ec);
    const Document& doc = state_.session.document();
    state_.selected = doc.components().empty() ? kNoComponent : doc.components().front().id;
    state_.layer = LayerTarget{};
    state_.frame = static_cast<float>(doc.timeline().startFrame);
    state_.playing = false;
    evaluator_.clear();
    viewport_.reframe();
    state_.recent.add(state_.path);
    if (configDir_) (void)saveRecentFiles(state_.recent, recentFilesFile(*configDir_));
    if (autosaver_) (void)autosaver_->setDocumentPath(state_.path);
    state_.report("Opened " + state_.path.string());
}

void App::newFile() {
    state_.session = EditorSession();
    state_.path.clear();
    state_.selected = kNoComponent;
    state_.layer = LayerTarget{};
    state_.frame = static_cast<float>(state_.session.document().timeline().startFrame);
    state_.playing = false;
    evaluator_.clear();
    viewport_.reframe();
    if (autosaver_) (void)autosaver_->setDocumentPath({});
    state_.report("New project: draw a profile on the canvas to make a lathe");
}

void App::exportObj(const fs::path& path) {
    Result<PosedDocument> posed = poseAt(state_.session.document(), state_.keyFrame());
    if (!posed) {
        state_.report("Export failed: " + posed.error().message, true);
        return;
    }
    Result<ObjExportReport> written = sf::exportObj(posed->document, path);
    if (!written) {
        state_.report("Export failed: " + written.error().message, true);
        return;
    }
    state_.report("Exported " + std::to_string(written->objects) + " objects, " +
                  std::to_string(written->faces) + " faces to " + path.string());
}

void App::renderPng(const fs::path& path) {
    // Full detail at the current frame, from a fresh Evaluator and renderer so the viewport's caches
    // (which may hold preview meshes) are untouched.
    Evaluator full;
    (void)full.evaluate(state_.session.document(), state_.frame,
                        std::max(1u, std::thread::hardware_concurrency()));
    const glm::uvec2 size = viewport_.pixelSize();
    const float aspect = size.y > 0 ? static_cast<float>(size.x) / static_cast<float>(size.y) : 16.0f / 9.0f;
    const std::uint32_t height = 1080;
    const auto width = static_cast<std::uint32_t>(std::clamp(std::lround(1080.0f * aspect), 1L, 16384L));
    Result<RenderTarget> target = RenderTarget::create(*context_, {width, height, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(*context_);
    if (!target || !renderer) {
        state_.report("Render failed: " + (target ? renderer.error().message : target.error().message), true);
        return;
    }
    std::vector<DrawItem> items = drawItems(state_.session.document(), full);
    ViewOptions view;
    view.grid = view.axes = state_.preferences.showGrid;
    Result<RenderStats> drawn = renderer->render(*target, viewport_.camera, items, view);
    Result<RgbaImage> image = drawn ? target->readback() : Result<RgbaImage>(drawn.error());
    Result<void> written = image ? writePng(path, *image) : Result<void>(image.error());
    if (!written) {
        state_.report("Render failed: " + written.error().message, true);
        return;
    }
    state_.report("Rendered " + std::to_string(width) + "x" + std::to_string(height) + " to " +
                  path.string());
}

fs::path App::dialogFolder() const {
    if (!state_.path.empty()) return state_.path.parent_path();
    std::error_code ec;
    return fs::current_path(ec);
}

void App::openDialog(DialogPurpose purpose) {
    dialogPurpose_ = purpose;
    const std::string stem = state_.path.empty() ? "untitled" : state_.path.stem().string();
    switch (purpose) {
        case DialogPurpose::Open:
            fileDialog_.open(FileDialogMode::Open, "Open project", dialogFolder(), ".sketchform");
            break;
        case DialogPurpose::SaveAs:
            fileDialog_.open(FileDialogMode::Save, "Save project as", dialogFolder(), ".sketchform",
                             stem + ".sketchform");
            break;
        case DialogPurpose::ExportObj:
            fileDialog_.open(FileDialogMode::Save, "Export OBJ", dialogFolder(), ".obj", stem + ".obj");
            break;
        case DialogPurpose::RenderPng:
            fileDialog_.open(FileDialogMode::Save, "Render PNG", dialogFolder(), ".png", stem + ".png");
            break;
    }
}

void App::updateTitle() {
    const std::string title = windowTitle(state_.path, state_.session.dirty());
    if (title != title_) {
        title_ = title;
        glfwSetWindowTitle(window_, title_.c_str());
    }
}

void App::runAction(Action action) {
    EditorSession& session = state_.session;
    const Component* selected = state_.selectedComponent();
    const float frame = state_.keyFrame();
    const auto report = [&](const Result<void>& r) {
        if (!r) state_.report(r.error().message, true);
    };
    switch (action) {
        case Action::NewLathe:
        case Action::NewSweep: {
            const bool lathe = action == Action::NewLathe;
            const std::string name =
                std::string(lathe ? "Lathe " : "Sweep ") + std::to_string(session.document().size() + 1);
            Result<ComponentId> added = session.addComponent(lathe ? starterLathe(name) : starterSweep(name),
                                                             lathe ? "New lathe" : "New sweep");
            if (!added) {
                state_.report(added.error().message, true);
                break;
            }
            state_.selected = *added;
            state_.layer = LayerTarget{};
            state_.layer.layer = lathe ? Layer::Profile : Layer::Bounding;
            state_.report("Added " + name + ": draw its " + (lathe ? "profile" : "outline") +
                          " on the canvas");
            break;
        }
        case Action::ClearLayer:
            if (selected && selected->mirrorOf != kNoComponent) {
                state_.report(selected->name + " is a mirror: its curves are its source's", true);
            } else if (selected) {
                Result<Component> cleared = clearLayer(shownAt(*selected, frame), state_.layer);
                if (!cleared) {
                    state_.report(cleared.error().message, true);
                } else {
                    report(applyEdit(session, selected->id, *cleared, frame, "Clear layer"));
                }
            }
            break;
        case Action::Grab:
            viewport_.startTool(state_, TransformMode::Grab);
            break;
        case Action::Scale:
            viewport_.startTool(state_, TransformMode::Scale);
            break;
        case Action::Rotate:
            viewport_.startTool(state_, TransformMode::Rotate);
            break;
        case Action::Undo:
            if (viewport_.toolRunning()) {
                viewport_.toolKey(state_, Key::Escape);
            } else if (session.undo()) {
                state_.report("Undone");
            }
            break;
        case Action::Redo:
            if (session.redo()) state_.report("Redone");
            break;
        case Action::NewFile:
            if (session.dirty()) {
                ask(Pending::NewFile);
            } else {
                newFile();
            }
            break;
        case Action::Open:
            openDialog(DialogPurpose::Open);
            break;
        case Action::Save:
            save();
            break;
        case Action::SaveAs:
            openDialog(DialogPurpose::SaveAs);
            break;
        case Action::ExportObj:
            openDialog(DialogPurpose::ExportObj);
            break;
        case Action::RenderPng:
            openDialog(DialogPurpose::RenderPng);
            break;
        case Action::Quit:
            requestQuit();
            break;
        case Action::PlayPause:
            state_.playing = !state_.playing;
            break;
        case Action::NextFrame:
        case Action::PreviousFrame: {
            const Timeline& timeline = session.document().timeline();
            state_.playing = false;
            const float step = action == Action::NextFrame ? 1.0f : -1.0f;
            state_.frame =
                std::clamp(std::round(state_.frame) + step, static_cast<float>(timeline.startFrame),
                           static_cast<float>(timeline.endFrame));
            break;
        }
        case Action::AddKey:
            if (selected) {
                report(addKeyAt(session, selected->id, frame));
            } else {
                state_.report("Add key: select a component first", true);
            }
            break;
        case Action::FrameSelected:
            viewport_.frameSelected(state_);
            break;
        case Action::ViewFront:
            viewport_.setView(ViewPreset::Front);
            break;
        case Action::ViewSide:
            viewport_.setView(ViewPreset::Side);
            break;
        case Action::ViewTop:
            viewport_.setView(ViewPreset::Top);
            break;
        case Action::Delete:
            if (selected) {
                const std::string name = selected->name;
                report(session.removeComponent(selected->id, "Delete " + name));
                state_.selected = kNoComponent;
            }
            break;
        case Action::Duplicate:
            if (selected) {
                Result<ComponentId> copy = session.duplicateComponent(selected->id);
                if (copy) {
                    state_.selected = *copy;
                } else {
                    state_.report(copy.error().message, true);
                }
            }
            break;
        case Action::Hide:
            if (selected) {
                Component edited = shownAt(*selected, frame);
                edited.visible = !edited.visible;
                report(applyEdit(session, selected->id, edited, frame, edited.visible ? "Show" : "Hide"));
            }
            break;
        case Action::Mirror:
            if (selected) {
                Result<ComponentId> mirror = mirrorComponent(session, selected->id, 0);
                if (mirror) {
                    state_.selected = *mirror;
                } else {
                    state_.report(mirror.error().message, true);
                }
            }
            break;
        case Action::Count_:
            break;
    }
}

}  // namespace

int runEditor(const EditorOptions& options, std::ostream& out, std::ostream& err) {
    App app(options, out, err);
    return app.run();
}

}  // namespace sf::editor
