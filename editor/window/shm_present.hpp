// window/shm_present.hpp: putting a frame's pixels into the editor's X11 window through MIT-SHM, for CPU
// Vulkan devices (lavapipe).
//
// Who may include: editor/window only.
//
// Why: Mesa 22.3's X11 presentation for software devices sends every frame through the X socket as
// XPutImage. Under Xvfb on the project's machines a 1280x720 frame then presents in about 2 ms and a
// 1600x900 one in about 33 ms (a cliff past 4 MB a frame; measured with `sketchform --benchmark`),
// which alone breaks the 30 frames-per-second budget. With MIT-SHM the server copies the pixels straight
// from shared memory. The editor draws the frame offscreen (render/vulkan_interop.hpp's HostFrame) and
// hands its bytes here.
//
// create() fails, saying why, when the window is not an X11 window, the server has no MIT-SHM (a remote
// display), or the window is not 24 or 32 bits deep TrueColor: the editor then presents through the
// Vulkan swapchain as on a GPU.
#pragma once

#include <sketchform/core/result.hpp>

#include <cstdint>
#include <memory>

struct GLFWwindow;

namespace sf::editor {

class ShmPresenter {
public:
    [[nodiscard]] static Result<ShmPresenter> create(GLFWwindow* window);
    ShmPresenter(ShmPresenter&&) noexcept;
    ShmPresenter& operator=(ShmPresenter&&) noexcept;
    ~ShmPresenter();

    // Shows `bgra` (width * height pixels, 4 bytes each, B G R X, rows top first) at the window's top
    // left. Waits for the server to have taken the previous frame before reusing the shared memory, never
    // for this one. Fails for a zero size or a lost connection to the server.
    Result<void> present(const std::uint8_t* bgra, std::uint32_t width, std::uint32_t height);

    struct Impl;

private:
    explicit ShmPresenter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf::editor
