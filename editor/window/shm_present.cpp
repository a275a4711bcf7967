#include "window/shm_present.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <xcb/shm.h>
#include <xcb/xcb.h>

#include <sys/ipc.h>
#include <sys/shm.h>

#include <cstdlib>
#include <cstring>

// GLFW's X11 access (glfw3native.h), declared here because that header pulls in Xlib and XRandR's headers
// for two functions whose types are plain: an X window id is an XID (unsigned long), and the display is
// only tested against null.
extern "C" {
struct _XDisplay;
_XDisplay* glfwGetX11Display(void);
unsigned long glfwGetX11Window(GLFWwindow* window);
}

namespace sf::editor {

struct ShmPresenter::Impl {
    ~Impl() {
        release();
        if (gc) xcb_free_gc(connection, gc);
        if (connection) xcb_disconnect(connection);
    }

    // Detaches and frees the shared segment (the server first, then us).
    void release() {
        if (segment) {
            xcb_shm_detach(connection, segment);
            xcb_flush(connection);
            segment = 0;
        }
        if (memory) shmdt(memory);
        memory = nullptr;
        capacity = 0;
    }

    Result<void> reserve(std::size_t bytes) {
        if (bytes <= capacity) return {};
        sync();
        release();
        const int id = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
        if (id < 0) return fail("shmget of ", bytes, " bytes failed");
        void* attached = shmat(id, nullptr, 0);
        if (attached == reinterpret_cast<void*>(-1)) {
            shmctl(id, IPC_RMID, nullptr);
            return fail("shmat failed");
        }
        segment = xcb_generate_id(connection);
        xcb_generic_error_t* error = xcb_request_check(
            connection, xcb_shm_attach_checked(connection, segment, static_cast<std::uint32_t>(id), 0));
        shmctl(id, IPC_RMID, nullptr);  // freed once both sides detach, even after a crash
        memory = static_cast<std::uint8_t*>(attached);
        if (error) {
            std::free(error);
            segment = 0;
            release();
            return fail("the X server could not attach the shared memory (MIT-SHM on a remote display?)");
        }
        capacity = bytes;
        return {};
    }

    // A round trip: the server has handled every request sent so far, the last image put included.
    void sync() {
        if (!pending) return;
        std::free(xcb_get_input_focus_reply(connection, xcb_get_input_focus(connection), nullptr));
        pending = false;
    }

    xcb_connection_t* connection = nullptr;
    xcb_window_t window = 0;
    xcb_gcontext_t gc = 0;
    std::uint8_t depth = 24;
    xcb_shm_seg_t segment = 0;
    std::uint8_t* memory = nullptr;
    std::size_t capacity = 0;
    bool pending = false;  // an image put was sent and may still be reading the memory
};

Result<ShmPresenter> ShmPresenter::create(GLFWwindow* window) {
    if (!glfwGetX11Display()) return fail("the window is not an X11 window");
    auto impl = std::make_unique<Impl>();
    impl->window = static_cast<xcb_window_t>(glfwGetX11Window(window));
    if (!impl->window) return fail("GLFW has no X11 window id");
    impl->connection = xcb_connect(nullptr, nullptr);
    if (xcb_connection_has_error(impl->connection))
        return fail("cannot open a second connection to the X server");
    xcb_shm_query_version_reply_t* version =
        xcb_shm_query_version_reply(impl->connection, xcb_shm_query_version(impl->connection), nullptr);
    if (!version) return fail("the X server has no MIT-SHM extension");
    std::free(version);
    xcb_get_geometry_reply_t* geometry =
        xcb_get_geometry_reply(impl->connection, xcb_get_geometry(impl->connection, impl->window), nullptr);
    if (!geometry) return fail("cannot read the window's geometry");
    impl->depth = geometry->depth;
    std::free(geometry);
    if (impl->depth != 24 && impl->depth != 32)
        return fail("the window is ", int{impl->depth}, " bits deep, not 24 or 32");
    impl->gc = xcb_generate_id(impl->connection);
    xcb_create_gc(impl->connection, impl->gc, impl->window, 0, nullptr);
    if (Result<void> reserved = impl->reserve(std::size_t{1280} * 720 * 4); !reserved)
        return reserved.error();
    return ShmPresenter(std::move(impl));
}

ShmPresenter::ShmPresenter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ShmPresenter::ShmPresenter(ShmPresenter&&) noexcept = default;
ShmPresenter& ShmPresenter::operator=(ShmPresenter&&) noexcept = default;
ShmPresenter::~ShmPresenter() = default;

Result<void> ShmPresenter::present(const std::uint8_t* bgra, std::uint32_t width, std::uint32_t height) {
    Impl& p = *impl_;
    if (!bgra || width == 0 || height == 0 || width > 32767 || height > 32767) {
        return fail("nothing to present (", width, "x", height, ")");
    }
    if (xcb_connection_has_error(p.connection)) return fail("the connection to the X server was lost");
    const std::size_t bytes = std::size_t{width} * height * 4;
    if (Result<void> reserved = p.reserve(bytes); !reserved) return reserved;
    p.sync();
    std::memcpy(p.memory, bgra, bytes);
    const auto w = static_cast<std::uint16_t>(width), h = static_cast<std::uint16_t>(height);
    xcb_shm_put_image(p.connection, p.window, p.gc, w, h, 0, 0, w, h, 0, 0, p.depth,
                      XCB_IMAGE_FORMAT_Z_PIXMAP, 0, p.segment, 0);
    xcb_flush(p.connection);
    p.pending = true;
    return {};
}

}  // namespace sf::editor
