// window/editor_app.hpp: the editor's window as one object, App, whose members are defined by reason to
// change:
//   app.cpp           setup and teardown: GLFW, the Vulkan context and swapchain, Dear ImGui, settings
//   frame_loop.cpp    the frame loop and its timing, presenting, --benchmark and --print-layout output
//   layout.cpp        where the panels go, the menu bar, the status bar
//   actions.cpp       the action table: what each Action (app/keymap.hpp) does, and the shortcuts
//   file_actions.cpp  the File menu and its files: new, open, save, export, render, the file dialog's use
//   reference_images.cpp  the reference images: reading them, the canvas's picture layer, their window
//   dialogs.cpp       the dialogs of "Never lose work" (unsaved changes, a file that failed to open, crash
//                     recovery) and the Preferences window
//
// Who may include: those files only. runEditor (window/app.hpp) is the way in from outside.
#pragma once

#include "app/appearance.hpp"
#include "app/autosave.hpp"
#include "app/reference.hpp"
#include "view/scene_view.hpp"
#include "view/shedding.hpp"
#include "window/app.hpp"
#include "window/canvas.hpp"
#include "window/file_dialog.hpp"
#include "window/keymap_panel.hpp"
#include "window/platform.hpp"
#include "window/shm_present.hpp"
#include "window/state.hpp"
#include "window/viewport.hpp"

#include <sketchform/render/context.hpp>
#include <sketchform/render/swapchain.hpp>
#include <sketchform/render/vulkan_interop.hpp>

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace sf::editor {

using Clock = std::chrono::steady_clock;

// What a file dialog was opened for.
enum class DialogPurpose : std::uint8_t {
    Open,
    SaveAs,
    ExportObj,
    ExportGltf,
    RenderPng,
    ExportFused,
    ReferenceImage
};

// What to do once the unsaved-changes question is answered (and a save, if chosen, succeeded).
enum class Pending : std::uint8_t { None, Quit, NewFile, OpenFile };

// Dear ImGui's colours for a theme name of the preferences (app/appearance.hpp): at start, and when
// Preferences changes it.
void applyTheme(const std::string& name);

class App {
public:
    App(const EditorOptions& options, std::ostream& out, std::ostream& err)
        : options_(options), out_(out), err_(err) {}
    ~App() { shutdown(); }
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    int run();

private:
    // Setup and teardown (app.cpp).
    Result<void> openWindow();
    Result<void> initImGui();
    void addInterfaceFonts(float scale);
    Result<void> startImGuiVulkan();
    void loadSettings();
    void startSession();
    void shutdown();
    static void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);

    // The frame (frame_loop.cpp).
    void frame();
    void buildUi();
    void regenerate();
    // Playing, drawing, orbiting, a tool or an edit under way: what the preview detail and shedding are for.
    [[nodiscard]] bool viewMoving() const;
    [[nodiscard]] std::uint32_t chosenSamples() const;  // the multisampling preference, at least 1
    void scriptStroke();
    Result<PresentResult> presentThroughShm(const std::function<void(VkCommandBuffer)>& record,
                                            std::array<float, 4> clear,
                                            std::span<const vulkan::Underlay> underlays, int width,
                                            int height);
    void publishTimes(const FrameTimes& frame);
    void printBenchmark();
    void printLayout();
    void updateTitle();

    // The window's layout (layout.cpp).
    void layoutPanels();
    void menuBar();
    // One menu item that requests `action`, with its shortcut; `label` null: actionLabel(action).
    void menuItem(Action action, bool enabled = true, const char* label = nullptr);
    void statusBar();
    std::string shortcut(Action action) const;

    // The action table (actions.cpp).
    void runAction(Action action);
    void shortcuts();

    // The File menu and files (file_actions.cpp).
    void fileMenu();
    void fileAction(Action action);
    void openDialog(DialogPurpose purpose);
    void fileChosen(const std::filesystem::path& path);
    [[nodiscard]] std::filesystem::path dialogFolder() const;
    bool saveTo(const std::filesystem::path& path);
    void save();
    void openPath(const std::filesystem::path& path);
    void newFile();
    void exportObj(const std::filesystem::path& path);
    void exportGltf(const std::filesystem::path& path);
    void renderPng(const std::filesystem::path& path);
    // Fuse (fuse_action.cpp): startFuse notes what to fuse (the selection's subtree, or every visible
    // component) and opens the save dialog; exportFused fuses that at the current frame and writes it.
    void startFuse();
    // reference_images.cpp: the pictures under the canvas (issue 17).
    void syncReferences();
    RenderTarget* referenceLayer(float pixelScale);
    void referenceWindow();
    void chooseReference(const std::filesystem::path& path);
    void toggleReference();
    void exportFused(const std::filesystem::path& path);

    // The dialogs of "Never lose work" and the Preferences window (dialogs.cpp).
    void dialogs();
    void unsavedChangesDialog();
    void openFailedDialog();
    void recoveryDialog();
    void preferencesWindow();
    // Makes the scene renderer (and sets the Evaluator's vertex pass) for --regen or the preference;
    // a renderer that already runs the chosen pass is kept. Fails only for --regen gpu on a device
    // that cannot run it.
    Result<void> applyVertexPass();
    void requestQuit();
    void ask(Pending then);
    void continuePending();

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
    std::string vertexPassReason_;  // why the renderer runs the vertex pass it runs (applyVertexPass)
    VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
    bool imguiContext_ = false;
    bool imguiVulkan_ = false;
    std::atomic<int> validationMessages_{0};

    EditorState state_;
    Evaluator evaluator_;
    PreviewDetail preview_;        // the frame-time pressure, and the preview rule without screen detail
    ViewportShedding shedding_;    // the viewport's samples and resolution under that pressure
    PressureInput pressureInput_;  // what the pressure is told of each moving frame
    ScreenDetail screen_;          // the viewport's level of detail (Preferences::screenDetail)
    Canvas canvas_;
    Viewport viewport_;
    ComponentId fuseRoot_ = kNoComponent;  // startFuse's selection (none: every visible component)
    FileDialog fileDialog_;
    DialogPurpose dialogPurpose_ = DialogPurpose::Open;
    ImGuiPlatform platform_;
    KeymapEditor keymapEditor_;
    bool showKeymap_ = false;
    bool showPreferences_ = false;
    std::optional<std::filesystem::path> configDir_;
    std::optional<Autosaver> autosaver_;
    std::optional<ShutdownSignals> signals_;
    std::optional<CrashedSession> offerRecovery_;
    bool recoveryAsked_ = false;

    Pending pending_ = Pending::None;
    std::filesystem::path pendingPath_;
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
    // The decoded reference pictures per view.
    std::array<std::optional<ReferencePixels>, kReferenceViewCount> referencePixels_;
    // The canvas's picture layer on the GPU and what it was composed from (referenceLayer).
    struct LayerKey {
        ReferenceView view = ReferenceView::Lathe;
        ReferenceImage image;
        glm::vec2 centre{0.0f};
        float zoom = 0.0f;
        int width = 0, height = 0;
        float pixelScale = 1.0f;
        bool operator==(const LayerKey&) const = default;
    };
    std::optional<RenderTarget> referenceTarget_;
    std::optional<LayerKey> layerKey_;
    std::optional<LayerKey> failedKey_;  // the layer that could not be made (reported once)
    bool layerShown_ = false;            // the last frame had the layer under its canvas
    UiFont uiFont_;                      // the interface font initImGui loaded (app/appearance.hpp)
    ComponentId printedSelection_ = kNoComponent;
    Layer printedLayer_ = Layer::Profile;
    SceneScale printedScene_;
    std::string printedStatus_;
    glm::vec2 canvasMin_{0.0f};
    glm::vec2 canvasSize_{0.0f};
    int framesDrawn_ = 0;
    std::vector<double> uiMs_, regenMs_, drawMs_, presentMs_, totalMs_;
    std::size_t shedFrames_ = 0, halfResolutionFrames_ = 0;  // of those: one sample, half resolution
    ViewportPixels lastPixels_;                              // the frame's, for those counts
};

}  // namespace sf::editor
