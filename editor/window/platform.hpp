// window/platform.hpp: Dear ImGui's platform side on GLFW, fed only by GLFW's callbacks.
//
// Who may include: editor/window only.
//
// Why not Debian's imgui_impl_glfw: its NewFrame asks GLFW for the window size, the framebuffer size,
// the focus and the cursor position every frame, and on X11 each of those is a round trip to the server.
// Under Xvfb the server is busy taking the previous frame's image, so the four round trips cost about
// 10 ms a frame, a third of the 30 frames-per-second budget (measured with `sketchform --benchmark`). This
// layer keeps what the callbacks report and hands it to ImGui at NewFrame without asking the server.
// It fills ImGui 1.86's input the way the stock backend does (io.KeysDown indexed by GLFW key codes,
// io.KeyMap to match), so code that reads GLFW_KEY_* through ImGui works unchanged.
//
// One instance per window; install() before the first frame, and it must outlive its last frame. Key
// callbacks already on the window are called after ImGui's (the editor's shortcut queue).
#pragma once

struct GLFWwindow;
struct GLFWcursor;

namespace sf::editor {

class ImGuiPlatform {
public:
    ImGuiPlatform() = default;
    ~ImGuiPlatform();
    ImGuiPlatform(const ImGuiPlatform&) = delete;
    ImGuiPlatform& operator=(const ImGuiPlatform&) = delete;

    // Installs the callbacks on `window` (chaining to its existing key, char, mouse, scroll, cursor, focus
    // and size callbacks) and sets up ImGui's io (key map, clipboard, cursor shapes). Needs the ImGui
    // context and glfwSetWindowUserPointer left to the caller: this uses its own registry.
    void install(GLFWwindow* window);
    // Fills io for the coming ImGui::NewFrame: sizes, time step, mouse, modifiers; sets the cursor shape.
    void newFrame();

    [[nodiscard]] int windowWidth() const { return windowWidth_; }
    [[nodiscard]] int windowHeight() const { return windowHeight_; }
    [[nodiscard]] int framebufferWidth() const { return framebufferWidth_; }
    [[nodiscard]] int framebufferHeight() const { return framebufferHeight_; }

private:
    static ImGuiPlatform* of(GLFWwindow* window);
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onChar(GLFWwindow* window, unsigned int c);
    static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
    static void onScroll(GLFWwindow* window, double x, double y);
    static void onCursor(GLFWwindow* window, double x, double y);
    static void onCursorEnter(GLFWwindow* window, int entered);
    static void onFocus(GLFWwindow* window, int focused);
    static void onWindowSize(GLFWwindow* window, int width, int height);
    static void onFramebufferSize(GLFWwindow* window, int width, int height);

    using KeyFn = void (*)(GLFWwindow*, int, int, int, int);
    GLFWwindow* window_ = nullptr;
    KeyFn previousKey_ = nullptr;
    double time_ = 0.0;
    int windowWidth_ = 0, windowHeight_ = 0, framebufferWidth_ = 0, framebufferHeight_ = 0;
    double mouseX_ = -1e9, mouseY_ = -1e9;
    bool mouseInside_ = false;
    static constexpr int kKeys = 512;  // ImGuiIO::KeysDown's size in 1.86
    bool keyDown_[kKeys] = {};
    bool keyPressed_[kKeys] = {};  // pressed since the last frame, as for the buttons below
    bool buttonDown_[5] = {};
    bool buttonPressed_[5] = {};  // pressed since the last frame: a click shorter than a frame still counts
    int cursorShape_ = -2;
    GLFWcursor* cursors_[9] = {};
};

}  // namespace sf::editor
