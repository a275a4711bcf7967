// The editor's frame loop and its timing (issue 5).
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
#include "app/timeline_view.hpp"
#include "view/scene_view.hpp"
#include "window/editor_app.hpp"
#include "window/panels.hpp"

#include <sketchform/render/image.hpp>

#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <thread>

namespace sf::editor {

namespace fs = std::filesystem;

namespace {

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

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

// The sRGB encoding (IEC 61966-2-1) of an 8-bit value read as linear, for every value.
const std::array<std::uint8_t, 256>& encodeTable() {
    static const std::array<std::uint8_t, 256> table = [] {
        std::array<std::uint8_t, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const float c = encodeSrgb(static_cast<float>(i) / 255.0f);
            t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(c * 255.0f));
        }
        return t;
    }();
    return table;
}

// Dear ImGui's colours are drawn as linear values into an sRGB frame, which encodes them. The MIT-SHM
// frame's pass stores what it is given (render/vulkan_interop.hpp, HostFrame), so its vertex colours
// are encoded here instead: the same bytes for every opaque colour. Alpha stays linear coverage.
void encodeVertexColours(ImDrawData* data) {
    const std::array<std::uint8_t, 256>& table = encodeTable();
    for (int l = 0; l < data->CmdListsCount; ++l) {
        for (ImDrawVert& v : data->CmdLists[l]->VtxBuffer) {
            const ImU32 c = v.col;
            v.col = (c & IM_COL32_A_MASK) | ImU32{table[(c >> IM_COL32_R_SHIFT) & 0xFF]} << IM_COL32_R_SHIFT |
                    ImU32{table[(c >> IM_COL32_G_SHIFT) & 0xFF]} << IM_COL32_G_SHIFT |
                    ImU32{table[(c >> IM_COL32_B_SHIFT) & 0xFF]} << IM_COL32_B_SHIFT;
        }
    }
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

}  // namespace

int App::run() {
    if (Result<void> opened = openWindow(); !opened) {
        err_ << "sketchform: " << opened.error().message << '\n';
        return 1;
    }
    loadSettings();
    if (Result<void> pass = applyVertexPass(); !pass) {
        err_ << "sketchform: " << pass.error().message << '\n';
        return 1;
    }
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
    if (options_.benchmarkFrames) printBenchmark();
    const int validation = validationMessages_.load();
    shutdown();
    if (validation > 0) {
        err_ << "sketchform: " << validation << " Vulkan validation message(s) (see above)\n";
        return 1;
    }
    return 0;
}

// --benchmark: the frame time split, median and 95th percentile of each part.
void App::printBenchmark() {
    const auto line = [&](const char* name, const std::vector<double>& v) {
        const Percentiles p = percentiles(v);
        char text[128];
        std::snprintf(text, sizeof text, "  %-12s median %7.2f ms   p95 %7.2f ms\n", name, p.median, p.p95);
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
    out_ << "  viewport: " << shedFrames_ << " of " << totalMs_.size()
         << " frames at one sample a pixel under frame-time pressure, " << halfResolutionFrames_
         << " at half resolution (budget " << preview_.settings().frameBudgetMs << " ms, " << chosenSamples()
         << " samples chosen)\n";
    out_ << "  vertex pass: " << vertexPassReason_ << '\n';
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
    // Under frame-time pressure and while the view moves, the viewport sheds pixels before geometry (on a
    // CPU device pixels cost more): one sample from the first level until the view is still, half
    // resolution at the top two (app/settings.hpp, ViewportShedding). Once the view is still, the next
    // frame is drawn at the chosen samples and full resolution again (a new target, so it is redrawn).
    const bool moving = viewMoving();
    const ViewportPixels pixels =
        shedding_.next(chosenSamples(), state_.preferences.previewDetail, preview_.pressure().level, moving);
    lastPixels_ = pixels;
    const std::uint32_t samples = pixels.samples;
    const float resolution = pixels.resolution;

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
    // The canvas's picture layer (with the canvas's background in it), under the grid and the curves.
    RenderTarget* layer = referenceLayer(pixelScale);
    if ((layer != nullptr) != layerShown_) forcePresent_ = true;  // shown or hidden: the canvas changed
    layerShown_ = layer != nullptr;
    if (layer) {
        underlays.push_back({layer, static_cast<std::int32_t>(std::lround(canvasMin_.x * pixelScale)),
                             static_cast<std::int32_t>(std::lround(canvasMin_.y * pixelScale)),
                             layer->width(), layer->height()});
    }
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
        // The canvas's background is cleared, not drawn: on lavapipe a full-canvas quad costs as much as
        // the picture traced over it (measured: 1.5-2 ms a frame at 1600x900), a rectangle clear next
        // to nothing. Its colour is written as ImGui's are (as linear values), so it looks the same.
        VkClearRect canvasRect{};  // none where the picture layer (which has the background) lies
        const float x0 = std::max(canvasMin_.x * pixelScale, 0.0f),
                    y0 = std::max(canvasMin_.y * pixelScale, 0.0f);
        const float x1 = std::min((canvasMin_.x + canvasSize_.x) * pixelScale, static_cast<float>(fbWidth));
        const float y1 = std::min((canvasMin_.y + canvasSize_.y) * pixelScale, static_cast<float>(fbHeight));
        if (!layer && x1 - x0 >= 1.0f && y1 - y0 >= 1.0f) {
            canvasRect.rect.offset = {static_cast<std::int32_t>(x0), static_cast<std::int32_t>(y0)};
            canvasRect.rect.extent = {static_cast<std::uint32_t>(x1) - static_cast<std::uint32_t>(x0),
                                      static_cast<std::uint32_t>(y1) - static_cast<std::uint32_t>(y0)};
            canvasRect.layerCount = 1;
        }
        const auto recordUi = [&](VkCommandBuffer cmd) {
            // Inside the pass's own area: a swapchain rebuilt while presenting (the window shrank since
            // its size was read) may be smaller than the frame's size, and a clear may not pass its edge.
            VkClearRect inside = canvasRect;
            if (swapchain_) {
                const auto clip = [](std::int32_t at, std::uint32_t& length, std::uint32_t limit) {
                    const std::uint32_t from = std::min(static_cast<std::uint32_t>(at), limit);
                    length = std::min(length, limit - from);
                };
                clip(inside.rect.offset.x, inside.rect.extent.width, swapchain_->width());
                clip(inside.rect.offset.y, inside.rect.extent.height, swapchain_->height());
            }
            if (inside.layerCount == 1 && inside.rect.extent.width > 0 && inside.rect.extent.height > 0) {
                VkClearAttachment attachment{};
                attachment.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
                for (int c = 0; c < 4; ++c) attachment.clearValue.color.float32[c] = kCanvasBackground[c];
                if (!swapchain_) {  // the MIT-SHM frame's pass takes encoded colour, as its vertices
                    for (int c = 0; c < 3; ++c) {
                        attachment.clearValue.color.float32[c] = encodeSrgb(kCanvasBackground[c]);
                    }
                }
                vkCmdClearAttachments(cmd, 1, &attachment, 1, &inside);
            }
            ImGui_ImplVulkan_RenderDrawData(drawData, cmd);
        };
        const std::array<float, 4> clear{background.x, background.y, background.z, 1.0f};
        if (swapchain_) {
            presented = vulkan::presentRecorded(*swapchain_, recordUi, clear, underlays);
        } else {
            encodeVertexColours(drawData);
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
    // Told only of moving frames (render/detail.hpp: a still view keeps its pressure), from the fourth
    // on: the first frames compile pipelines and build every mesh, and say nothing of the steady state;
    // nor does a frame with a new viewport target, nor a lone slow one (view/shedding.hpp).
    // And a level is given back as soon as the one below is predicted to fit again (after a stretch of
    // slow frames on a busy machine), not only after 30 frames at half the budget.
    if (moving) {
        const bool ignored = framesDrawn_ < 3 || viewport_.madeTarget();
        if (const std::optional<float> told = pressureInput_.told(
                static_cast<float>(frameMs), settings.frameBudgetMs, ignored, preview_.pressure().level)) {
            preview_.frameFinished(*told);
        }
        if (pressureInput_.relax(settings.frameBudgetMs, preview_.pressure().level)) preview_.relax();
    }
    ++framesDrawn_;
    if (options_.benchmarkFrames && framesDrawn_ > 1) {  // the first frame builds everything: left out
        uiMs_.push_back(uiMs);
        regenMs_.push_back(regenMs);
        drawMs_.push_back(drawMs);
        presentMs_.push_back(presentMs);
        totalMs_.push_back(sinceLast * 1e3);
        if (lastPixels_.samples < chosenSamples()) ++shedFrames_;
        if (lastPixels_.resolution < 1.0f) ++halfResolutionFrames_;
    }
    if (options_.printLayout) printLayout();
}

// --print-layout: how frames reach the window and where the canvas and viewport are, once the first
// frames are drawn; then the selection, the canvas layer, the scene's scale and the status line whenever
// they change.
void App::printLayout() {
    if (printedLayout_ && state_.selected != printedSelection_) {
        printedSelection_ = state_.selected;
        const Component* c = state_.selectedComponent();
        out_ << "selected " << state_.selected << ' ' << (c ? c->name : std::string("(none)")) << std::endl;
    }
    if (printedLayout_ && (state_.scene.target != printedScene_.target ||
                           state_.scene.viewHeight != printedScene_.viewHeight)) {
        printedScene_ = state_.scene;
        out_ << "scene " << printedScene_.target.x << ' ' << printedScene_.target.y << ' '
             << printedScene_.target.z << " height " << printedScene_.viewHeight << std::endl;
    }
    if (printedLayout_ && state_.status != printedStatus_) {
        printedStatus_ = state_.status;
        out_ << "status " << printedStatus_ << std::endl;
    }
    if (printedLayout_ && state_.layer.layer != printedLayer_) {
        printedLayer_ = state_.layer.layer;
        out_ << "layer " << toString(printedLayer_) << std::endl;
    }
    if (!printedLayout_ && framesDrawn_ >= 2) {
        printedLayout_ = true;
        out_ << "present " << (hostFrame_ ? "shm" : "swapchain") << std::endl;
        out_ << "font " << (uiFont_.path.empty() ? std::string("built-in") : uiFont_.path.filename().string())
             << ' ' << uiFont_.pixels << std::endl;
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

std::uint32_t App::chosenSamples() const {
    return static_cast<std::uint32_t>(std::max(state_.preferences.msaaSamples, 1));
}

bool App::viewMoving() const {
    return state_.playing || canvas_.busy() || viewport_.moving() || viewport_.toolRunning() ||
           state_.session.editing();
}

void App::regenerate() {
    const Document& doc = state_.session.document();
    const unsigned threads = state_.preferences.threads > 0
                                 ? static_cast<unsigned>(state_.preferences.threads)
                                 : std::max(1u, std::thread::hardware_concurrency());
    const bool moving = viewMoving();
    // Screen detail (the default): every component as coarse as the screen cannot tell, still or
    // moving; with the preview preference, the preview's coarser levels on top while the view moves
    // under frame-time pressure, from one level above where the viewport starts shedding samples
    // (geometryPressure). Without screen detail, the preview rule alone while moving.
    std::span<const DetailLevel> detail;
    if (state_.preferences.screenDetail) {
        DetailFrame frame;
        frame.viewStill = !moving || !state_.preferences.previewDetail;
        frame.pressure = preview_.pressure();
        frame.pressure.level =
            geometryPressure(chosenSamples(), state_.preferences.previewDetail, frame.pressure.level);
        screen_.setPreviewSettings(preview_.settings());
        // In device pixels (a 2x display has twice the pixels of the region's logical size); the size
        // of the last frame drawn, the region's before the first.
        const glm::vec2 pixels =
            viewport_.pixelSize().x > 0 ? glm::vec2(viewport_.pixelSize()) : viewport_.regionSize();
        detail = screen_.choose(doc, evaluator_, viewport_.camera, pixels, frame);
    } else if (state_.preferences.previewDetail && moving) {
        DetailFrame frame;
        detail = preview_.choose(doc, evaluator_, viewport_.camera, viewport_.regionSize(), frame);
    }
    lastRegen_ = evaluator_.evaluate(doc, state_.frame, threads, detail);
    state_.evaluator = &evaluator_;
}

void App::buildUi() {
    syncReferences();  // pictures read before the canvas frames and draws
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
    if (state_.fuseRequested) {
        state_.fuseRequested = false;
        startFuse();
    }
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

void App::updateTitle() {
    const std::string title = windowTitle(state_.path, state_.session.dirty());
    if (title != title_) {
        title_ = title;
        glfwSetWindowTitle(window_, title_.c_str());
    }
}

}  // namespace sf::editor
