#include "window/platform.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <unordered_map>

namespace sf::editor {

namespace {

std::unordered_map<GLFWwindow*, ImGuiPlatform*>& registry() {
    static std::unordered_map<GLFWwindow*, ImGuiPlatform*> windows;
    return windows;
}

const char* getClipboard(void* window) {
    return glfwGetClipboardString(static_cast<GLFWwindow*>(window));
}
void setClipboard(void* window, const char* text) {
    glfwSetClipboardString(static_cast<GLFWwindow*>(window), text);
}

}  // namespace

ImGuiPlatform::~ImGuiPlatform() {
    if (!window_) return;
    registry().erase(window_);
    for (GLFWcursor* cursor : cursors_) {
        if (cursor) glfwDestroyCursor(cursor);
    }
}

ImGuiPlatform* ImGuiPlatform::of(GLFWwindow* window) {
    const auto found = registry().find(window);
    return found == registry().end() ? nullptr : found->second;
}

void ImGuiPlatform::install(GLFWwindow* window) {
    window_ = window;
    registry()[window] = this;
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "sketchform_glfw";
    io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
    const int keys[][2] = {
        {ImGuiKey_Tab, GLFW_KEY_TAB},
        {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
        {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
        {ImGuiKey_UpArrow, GLFW_KEY_UP},
        {ImGuiKey_DownArrow, GLFW_KEY_DOWN},
        {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
        {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN},
        {ImGuiKey_Home, GLFW_KEY_HOME},
        {ImGuiKey_End, GLFW_KEY_END},
        {ImGuiKey_Insert, GLFW_KEY_INSERT},
        {ImGuiKey_Delete, GLFW_KEY_DELETE},
        {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
        {ImGuiKey_Space, GLFW_KEY_SPACE},
        {ImGuiKey_Enter, GLFW_KEY_ENTER},
        {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
        {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER},
        {ImGuiKey_A, GLFW_KEY_A},
        {ImGuiKey_C, GLFW_KEY_C},
        {ImGuiKey_V, GLFW_KEY_V},
        {ImGuiKey_X, GLFW_KEY_X},
        {ImGuiKey_Y, GLFW_KEY_Y},
        {ImGuiKey_Z, GLFW_KEY_Z},
    };
    for (const auto& [imgui, glfw] : keys) io.KeyMap[imgui] = glfw;
    io.GetClipboardTextFn = getClipboard;
    io.SetClipboardTextFn = setClipboard;
    io.ClipboardUserData = window;

    cursors_[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
    cursors_[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
    cursors_[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
    cursors_[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
    cursors_[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);

    glfwGetWindowSize(window, &windowWidth_, &windowHeight_);
    glfwGetFramebufferSize(window, &framebufferWidth_, &framebufferHeight_);
    glfwGetCursorPos(window, &mouseX_, &mouseY_);
    mouseInside_ = mouseX_ >= 0 && mouseY_ >= 0 && mouseX_ < windowWidth_ && mouseY_ < windowHeight_;
    previousKey_ = glfwSetKeyCallback(window, onKey);
    glfwSetCharCallback(window, onChar);
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetScrollCallback(window, onScroll);
    glfwSetCursorPosCallback(window, onCursor);
    glfwSetCursorEnterCallback(window, onCursorEnter);
    glfwSetWindowFocusCallback(window, onFocus);
    glfwSetWindowSizeCallback(window, onWindowSize);
    glfwSetFramebufferSizeCallback(window, onFramebufferSize);
    time_ = glfwGetTime();
}

void ImGuiPlatform::onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    ImGuiIO& io = ImGui::GetIO();
    ImGuiPlatform* self = of(window);
    if (self && key >= 0 && key < kKeys) {
        if (action == GLFW_PRESS) {
            self->keyDown_[key] = true;
            self->keyPressed_[key] = true;
        }
        if (action == GLFW_RELEASE) self->keyDown_[key] = false;
    }
    // Modifiers from the event itself (the keys' own press and release included), as X reports them.
    const bool press = action != GLFW_RELEASE;
    io.KeyCtrl = (mods & GLFW_MOD_CONTROL) != 0 ||
                 (press && (key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL));
    io.KeyShift = (mods & GLFW_MOD_SHIFT) != 0 ||
                  (press && (key == GLFW_KEY_LEFT_SHIFT || key == GLFW_KEY_RIGHT_SHIFT));
    io.KeyAlt =
        (mods & GLFW_MOD_ALT) != 0 || (press && (key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT));
    io.KeySuper = (mods & GLFW_MOD_SUPER) != 0 ||
                  (press && (key == GLFW_KEY_LEFT_SUPER || key == GLFW_KEY_RIGHT_SUPER));
    if (!press) {
        if (key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL) io.KeyCtrl = false;
        if (key == GLFW_KEY_LEFT_SHIFT || key == GLFW_KEY_RIGHT_SHIFT) io.KeyShift = false;
        if (key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT) io.KeyAlt = false;
        if (key == GLFW_KEY_LEFT_SUPER || key == GLFW_KEY_RIGHT_SUPER) io.KeySuper = false;
    }
    if (self && self->previousKey_) self->previousKey_(window, key, scancode, action, mods);
}

void ImGuiPlatform::onChar(GLFWwindow*, unsigned int c) {
    ImGui::GetIO().AddInputCharacter(c);
}

void ImGuiPlatform::onMouseButton(GLFWwindow* window, int button, int action, int) {
    ImGuiPlatform* self = of(window);
    if (!self || button < 0 || button >= 5) return;
    if (action == GLFW_PRESS) {
        self->buttonDown_[button] = true;
        self->buttonPressed_[button] = true;
    } else if (action == GLFW_RELEASE) {
        self->buttonDown_[button] = false;
    }
}

void ImGuiPlatform::onScroll(GLFWwindow*, double x, double y) {
    ImGuiIO& io = ImGui::GetIO();
    io.MouseWheelH += static_cast<float>(x);
    io.MouseWheel += static_cast<float>(y);
}

void ImGuiPlatform::onCursor(GLFWwindow* window, double x, double y) {
    if (ImGuiPlatform* self = of(window)) {
        self->mouseX_ = x;
        self->mouseY_ = y;
        self->mouseInside_ = true;
    }
}

void ImGuiPlatform::onCursorEnter(GLFWwindow* window, int entered) {
    if (ImGuiPlatform* self = of(window)) self->mouseInside_ = entered != 0;
}

void ImGuiPlatform::onFocus(GLFWwindow*, int focused) {
    ImGui::GetIO().AddFocusEvent(focused != 0);
}

void ImGuiPlatform::onWindowSize(GLFWwindow* window, int width, int height) {
    if (ImGuiPlatform* self = of(window)) {
        self->windowWidth_ = width;
        self->windowHeight_ = height;
    }
}

void ImGuiPlatform::onFramebufferSize(GLFWwindow* window, int width, int height) {
    if (ImGuiPlatform* self = of(window)) {
        self->framebufferWidth_ = width;
        self->framebufferHeight_ = height;
    }
}

void ImGuiPlatform::newFrame() {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {static_cast<float>(std::max(windowWidth_, 0)),
                      static_cast<float>(std::max(windowHeight_, 0))};
    if (windowWidth_ > 0 && windowHeight_ > 0) {
        io.DisplayFramebufferScale = {
            static_cast<float>(framebufferWidth_) / static_cast<float>(windowWidth_),
            static_cast<float>(framebufferHeight_) / static_cast<float>(windowHeight_)};
    }
    const double now = glfwGetTime();
    io.DeltaTime = now > time_ ? static_cast<float>(now - time_) : 1.0f / 60.0f;
    time_ = now;
    // A key pressed and released between two frames (a script, or a quick tap on a slow frame) is down
    // for one frame, so ImGui still sees the press.
    for (int k = 0; k < kKeys; ++k) {
        io.KeysDown[k] = keyDown_[k] || keyPressed_[k];
        keyPressed_[k] = false;
    }
    for (int b = 0; b < 5; ++b) {
        io.MouseDown[b] = buttonDown_[b] || buttonPressed_[b];
        buttonPressed_[b] = false;
    }
    const bool tracked = mouseInside_ || buttonDown_[0] || buttonDown_[1] || buttonDown_[2];
    io.MousePos = tracked ? ImVec2(static_cast<float>(mouseX_), static_cast<float>(mouseY_))
                          : ImVec2(-FLT_MAX, -FLT_MAX);

    const ImGuiMouseCursor shape = io.MouseDrawCursor ? ImGuiMouseCursor_None : ImGui::GetMouseCursor();
    if (shape != cursorShape_ && !(io.ConfigFlags & ImGuiConfigFlags_NoMouseCursorChange)) {
        cursorShape_ = shape;
        if (shape == ImGuiMouseCursor_None) {
            glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
        } else {
            glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
            GLFWcursor* cursor = shape >= 0 && shape < 9 ? cursors_[shape] : nullptr;
            glfwSetCursor(window_, cursor ? cursor : cursors_[ImGuiMouseCursor_Arrow]);
        }
    }
}

}  // namespace sf::editor
