// The swapchain on a real X window: Xvfb (started here, on a display number it picks itself), an xcb
// window, lavapipe's X11 presentation, validation on. Skipped, saying why, only when Xvfb is not
// installed (cmake/install-deps.sh installs it).
#define VK_USE_PLATFORM_XCB_KHR
#include <sketchform/render/scene_renderer.hpp>
#include <sketchform/render/swapchain.hpp>
#include <sketchform/render/vulkan_interop.hpp>

#include "render/render_fixture.hpp"
#include "xvfb.hpp"

#include <gtest/gtest.h>
#include <xcb/xcb.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

namespace sf {
namespace {

using test::XServer;

// One X window of its own connection.
class Window {
public:
    Window(const std::string& display, std::uint16_t width, std::uint16_t height) {
        connection_ = xcb_connect(display.c_str(), nullptr);
        if (xcb_connection_has_error(connection_)) return;
        xcb_screen_t* screen = xcb_setup_roots_iterator(xcb_get_setup(connection_)).data;
        window_ = xcb_generate_id(connection_);
        const std::uint32_t values[] = {screen->black_pixel};
        xcb_create_window(connection_, XCB_COPY_FROM_PARENT, window_, screen->root, 0, 0, width, height, 0,
                          XCB_WINDOW_CLASS_INPUT_OUTPUT, screen->root_visual, XCB_CW_BACK_PIXEL, values);
        xcb_map_window(connection_, window_);
        sync();
    }
    ~Window() {
        if (window_) xcb_destroy_window(connection_, window_);
        xcb_disconnect(connection_);
    }
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    [[nodiscard]] bool ok() const { return window_ != 0 && !xcb_connection_has_error(connection_); }
    [[nodiscard]] xcb_connection_t* connection() const { return connection_; }
    [[nodiscard]] xcb_window_t id() const { return window_; }

    void resize(std::uint32_t width, std::uint32_t height) {
        const std::uint32_t values[] = {width, height};
        xcb_configure_window(connection_, window_, XCB_CONFIG_WINDOW_WIDTH | XCB_CONFIG_WINDOW_HEIGHT,
                             values);
        sync();
    }
    // A round trip, so the server has handled everything sent so far.
    void sync() { free(xcb_get_input_focus_reply(connection_, xcb_get_input_focus(connection_), nullptr)); }

    // The window's pixel (x, y) as R, G, B (a 24-bit TrueColor visual: 0x00RRGGBB).
    [[nodiscard]] std::array<int, 3> pixel(std::int16_t x, std::int16_t y) {
        xcb_get_image_reply_t* reply = xcb_get_image_reply(
            connection_, xcb_get_image(connection_, XCB_IMAGE_FORMAT_Z_PIXMAP, window_, x, y, 1, 1, ~0u),
            nullptr);
        std::array<int, 3> rgb{-1, -1, -1};
        if (reply && xcb_get_image_data_length(reply) >= 4) {
            const std::uint8_t* p = xcb_get_image_data(reply);
            rgb = {p[2], p[1], p[0]};
        }
        free(reply);
        return rgb;
    }

private:
    xcb_connection_t* connection_ = nullptr;
    xcb_window_t window_ = 0;
};

class SwapchainTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { server_ = new XServer(); }
    static void TearDownTestSuite() {
        delete server_;
        server_ = nullptr;
    }
    void SetUp() override {
        if (!server_->error().empty()) GTEST_SKIP() << server_->error();
        ContextInfo info = testing::validatedInfo(log_);
        info.instanceExtensions = {"VK_KHR_surface", "VK_KHR_xcb_surface"};
        info.swapchain = true;
        Result<Context> c = Context::create(info);
        ASSERT_TRUE(c.ok()) << c.error().message;
        context_.emplace(std::move(*c));
    }
    void TearDown() override {
        context_.reset();
        std::lock_guard lock(log_->mutex);
        std::string all;
        for (const std::string& m : log_->messages) all += m + "\n";
        EXPECT_TRUE(log_->messages.empty()) << all;
    }
    std::uint64_t surfaceFor(const Window& window) {
        VkXcbSurfaceCreateInfoKHR create{};
        create.sType = VK_STRUCTURE_TYPE_XCB_SURFACE_CREATE_INFO_KHR;
        create.connection = window.connection();
        create.window = window.id();
        VkSurfaceKHR surface = VK_NULL_HANDLE;
        EXPECT_EQ(vkCreateXcbSurfaceKHR(vulkan::instance(*context_), &create, nullptr, &surface), VK_SUCCESS);
        return vulkan::surfaceHandle(surface);
    }

    static XServer* server_;
    std::shared_ptr<testing::ValidationLog> log_ = std::make_shared<testing::ValidationLog>();
    std::optional<Context> context_;
};

XServer* SwapchainTest::server_ = nullptr;

// A lit ball in the middle of a plain background, rendered once into `target`.
void renderBall(Context& context, RenderTarget& target, glm::vec3 background) {
    Component c;
    c.kind = ComponentKind::Lathe;
    for (int i = 0; i <= 12; ++i) {
        const float a = std::numbers::pi_v<float> * (0.92f - 0.84f * static_cast<float>(i) / 12.0f);
        c.lathe.profile.points.push_back({std::cos(a), std::sin(a)});
    }
    c.lathe.sampleLength = 0.2f;
    c.lathe.pointsPerRing = 16;
    c.lathe.capStart = c.lathe.capEnd = true;
    Mesh mesh;
    ASSERT_TRUE(generateComponent(c, mesh).ok());
    Result<SceneRenderer> renderer = SceneRenderer::create(context);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Camera camera;
    camera.yawDegrees = 0.0f;
    camera.pitchDegrees = 0.0f;
    const DrawItem item{1, &mesh, 1, glm::mat4(1.0f), {0.9f, 0.2f, 0.1f}};
    ViewOptions view;
    view.grid = view.axes = false;
    view.background = background;
    ASSERT_TRUE(renderer->render(target, camera, {&item, 1}, view).ok());
}

TEST_F(SwapchainTest, PresentsFramesResizesAndSkipsWhileMinimised) {
    Window window(server_->display(), 160, 120);
    ASSERT_TRUE(window.ok()) << "cannot open a window on " << server_->display();
    Result<Swapchain> swapchain = Swapchain::create(*context_, surfaceFor(window), {160, 120});
    ASSERT_TRUE(swapchain.ok()) << swapchain.error().message;
    EXPECT_EQ(swapchain->width(), 160u);
    EXPECT_EQ(swapchain->height(), 120u);
    EXPECT_GE(swapchain->imageCount(), 2u);
    EXPECT_EQ(swapchain->builds(), 1u);

    Result<RenderTarget> target = RenderTarget::create(*context_, {160, 120, 4});
    ASSERT_TRUE(target.ok());
    renderBall(*context_, *target, {0.0f, 0.0f, 1.0f});  // pure blue background: sRGB 0 0 255
    for (int frame = 0; frame < 4; ++frame) {
        Result<PresentResult> presented = swapchain->present(*target);
        ASSERT_TRUE(presented.ok()) << presented.error().message;
        EXPECT_EQ(*presented, PresentResult::Presented) << toString(*presented);
    }
    context_->waitIdle();
    window.sync();
    // What the window shows: the background at a corner, the red ball in the middle.
    const std::array<int, 3> corner = window.pixel(2, 2);
    EXPECT_LE(corner[0], 8);
    EXPECT_GE(corner[2], 247);
    const std::array<int, 3> middle = window.pixel(80, 60);
    EXPECT_GT(middle[0], middle[2]) << middle[0] << " " << middle[1] << " " << middle[2];

    // The window grows; the swapchain follows at the next present, and the picture is scaled to fit.
    window.resize(240, 90);
    swapchain->resize(240, 90);
    for (int frame = 0; frame < 3; ++frame) {
        Result<PresentResult> presented = swapchain->present(*target);
        ASSERT_TRUE(presented.ok()) << presented.error().message;
        EXPECT_EQ(*presented, PresentResult::Presented);
    }
    EXPECT_EQ(swapchain->width(), 240u);
    EXPECT_EQ(swapchain->height(), 90u);
    EXPECT_EQ(swapchain->builds(), 2u);
    context_->waitIdle();
    window.sync();
    const std::array<int, 3> grownCorner = window.pixel(236, 86);
    EXPECT_GE(grownCorner[2], 247);
    const std::array<int, 3> grownMiddle = window.pixel(120, 45);
    EXPECT_GT(grownMiddle[0], grownMiddle[2]);

    // Minimised: nothing is submitted until the window has a size again.
    swapchain->resize(0, 0);
    const std::uint64_t before = context_->framesSubmitted();
    Result<PresentResult> minimised = swapchain->present(*target);
    ASSERT_TRUE(minimised.ok());
    EXPECT_EQ(*minimised, PresentResult::Minimised);
    EXPECT_EQ(context_->framesSubmitted(), before);
    swapchain->resize(240, 90);
    Result<PresentResult> back = swapchain->present(*target);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, PresentResult::Presented);
}

TEST_F(SwapchainTest, AResizeOnlyTheWindowSystemSawIsFollowedToo) {
    Window window(server_->display(), 128, 96);
    ASSERT_TRUE(window.ok());
    Result<Swapchain> swapchain = Swapchain::create(*context_, surfaceFor(window), {128, 96});
    ASSERT_TRUE(swapchain.ok()) << swapchain.error().message;
    Result<RenderTarget> target = RenderTarget::create(*context_, {64, 48, 1});
    ASSERT_TRUE(target.ok());
    renderBall(*context_, *target, {0.0f, 0.0f, 1.0f});
    ASSERT_TRUE(swapchain->present(*target).ok());
    window.resize(200, 60);  // the swapchain is not told
    // Vulkan reports the change (suboptimal or out of date) within a few presents, and the swapchain is
    // rebuilt at the window's new size; every present succeeds meanwhile.
    for (int frame = 0; frame < 4; ++frame) {
        Result<PresentResult> presented = swapchain->present(*target);
        ASSERT_TRUE(presented.ok()) << presented.error().message;
        EXPECT_NE(*presented, PresentResult::Minimised);
    }
    EXPECT_EQ(swapchain->width(), 200u);
    EXPECT_EQ(swapchain->height(), 60u);
}

TEST_F(SwapchainTest, RefusesANullSurfaceAndATargetNeverRenderedInto) {
    Result<Swapchain> none = Swapchain::create(*context_, 0);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("null surface"), std::string::npos);

    Window window(server_->display(), 64, 64);
    ASSERT_TRUE(window.ok());
    Result<Swapchain> swapchain = Swapchain::create(*context_, surfaceFor(window), {64, 64});
    ASSERT_TRUE(swapchain.ok());
    Result<RenderTarget> blank = RenderTarget::create(*context_, {64, 64, 1});
    ASSERT_TRUE(blank.ok());
    Result<PresentResult> r = swapchain->present(*blank);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("nothing has been rendered"), std::string::npos);
}

TEST_F(SwapchainTest, AContextWithoutTheSwapchainOptionIsRefusedAndTheSurfaceStillFreed) {
    ContextInfo info = testing::validatedInfo(log_);
    info.instanceExtensions = {"VK_KHR_surface", "VK_KHR_xcb_surface"};
    Result<Context> plain = Context::create(info);
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    EXPECT_FALSE(plain->swapchainEnabled());
    EXPECT_TRUE(context_->swapchainEnabled());
    Window window(server_->display(), 32, 32);
    ASSERT_TRUE(window.ok());
    VkXcbSurfaceCreateInfoKHR create{};
    create.sType = VK_STRUCTURE_TYPE_XCB_SURFACE_CREATE_INFO_KHR;
    create.connection = window.connection();
    create.window = window.id();
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateXcbSurfaceKHR(vulkan::instance(*plain), &create, nullptr, &surface), VK_SUCCESS);
    // The swapchain owns the surface even when it refuses: validation would report it leaked at the
    // instance's destruction otherwise.
    Result<Swapchain> refused = Swapchain::create(*plain, vulkan::surfaceHandle(surface));
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("ContextInfo::swapchain"), std::string::npos)
        << refused.error().message;
}

TEST(SwapchainContext, AnUnknownInstanceExtensionFailsNamingIt) {
    ContextInfo info;
    info.instanceExtensions = {"VK_KHR_surface", "VK_SKETCHFORM_no_such_extension"};
    Result<Context> context = Context::create(info);
    ASSERT_FALSE(context.ok());
    EXPECT_NE(context.error().message.find("VK_SKETCHFORM_no_such_extension"), std::string::npos)
        << context.error().message;
}

// The editor's path: the image is cleared to the clear colour, the underlays are copied in, and the caller
// draws inside the swapchain's render pass on top (here a clear of the left half).
TEST_F(SwapchainTest, PresentRecordedDrawsWhatTheCallerRecordsOverTheClearColour) {
    Window window(server_->display(), 120, 80);
    ASSERT_TRUE(window.ok());
    Result<Swapchain> swapchain = Swapchain::create(*context_, surfaceFor(window), {120, 80});
    ASSERT_TRUE(swapchain.ok()) << swapchain.error().message;
    ASSERT_NE(vulkan::renderPass(*swapchain), VK_NULL_HANDLE);
    int calls = 0;
    const auto record = [&](VkCommandBuffer cmd) {
        ++calls;
        ASSERT_NE(cmd, VK_NULL_HANDLE);
        VkClearAttachment attachment{};
        attachment.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
        attachment.colorAttachment = 0;
        attachment.clearValue.color = {{0.0f, 1.0f, 0.0f, 1.0f}};
        VkClearRect rect{};
        rect.rect.extent = {swapchain->width() / 2, swapchain->height()};
        rect.layerCount = 1;
        vkCmdClearAttachments(cmd, 1, &attachment, 1, &rect);  // valid only inside a render pass
    };
    for (int frame = 0; frame < 3; ++frame) {
        Result<PresentResult> presented =
            vulkan::presentRecorded(*swapchain, record, {1.0f, 0.0f, 0.0f, 1.0f});
        ASSERT_TRUE(presented.ok()) << presented.error().message;
        EXPECT_EQ(*presented, PresentResult::Presented);
    }
    EXPECT_EQ(calls, 3);
    context_->waitIdle();
    window.sync();
    const std::array<int, 3> left = window.pixel(10, 40);
    const std::array<int, 3> right = window.pixel(110, 40);
    EXPECT_LE(left[0], 8);
    EXPECT_GE(left[1], 247);
    EXPECT_GE(right[0], 247);
    EXPECT_LE(right[1], 8);

    // A resize rebuilds the framebuffers with the swapchain; the render pass stays the same object.
    const VkRenderPass pass = vulkan::renderPass(*swapchain);
    window.resize(160, 60);
    swapchain->resize(160, 60);
    Result<PresentResult> grown = vulkan::presentRecorded(*swapchain, record, {1.0f, 0.0f, 0.0f, 1.0f});
    ASSERT_TRUE(grown.ok()) << grown.error().message;
    EXPECT_EQ(swapchain->width(), 160u);
    EXPECT_EQ(vulkan::renderPass(*swapchain), pass);
    context_->waitIdle();
    window.sync();
    EXPECT_GE(window.pixel(150, 30)[0], 247);
    EXPECT_GE(window.pixel(70, 30)[1], 247);

    // An underlay: a rendered target copied into a rectangle, under what the recorder draws (the left
    // half, green). The ball's picture (blue background) shows in the rectangle's right part only.
    Result<RenderTarget> target = RenderTarget::create(*context_, {40, 40, 1});
    ASSERT_TRUE(target.ok());
    renderBall(*context_, *target, {0.0f, 0.0f, 1.0f});
    const vulkan::Underlay underlay{&*target, 60, 10, 80, 40};  // scaled 2x along x
    Result<PresentResult> under =
        vulkan::presentRecorded(*swapchain, record, {1.0f, 0.0f, 0.0f, 1.0f}, {&underlay, 1});
    ASSERT_TRUE(under.ok()) << under.error().message;
    context_->waitIdle();
    window.sync();
    EXPECT_GE(window.pixel(137, 12)[2], 247);  // the target's corner: blue
    EXPECT_LE(window.pixel(137, 12)[0], 8);
    EXPECT_GE(window.pixel(150, 30)[0], 247);  // right of the rectangle: the clear colour
    EXPECT_GE(window.pixel(100, 55)[0], 247);  // below it
    EXPECT_GE(window.pixel(65, 30)[1], 247);   // the recorder's green is on top of the underlay
    const std::array<int, 3> ball = window.pixel(100, 30);
    EXPECT_GT(ball[0], ball[2]) << "the ball's middle is red";
    // A target never rendered into is refused before anything is drawn.
    Result<RenderTarget> blank = RenderTarget::create(*context_, {8, 8, 1});
    ASSERT_TRUE(blank.ok());
    const vulkan::Underlay bad{&*blank, 0, 0, 8, 8};
    const int callsBefore = calls;
    EXPECT_FALSE(vulkan::presentRecorded(*swapchain, record, {0.0f, 0.0f, 0.0f, 1.0f}, {&bad, 1}).ok());
    EXPECT_EQ(calls, callsBefore);

    // Minimised: the recorder is not called and nothing is submitted.
    swapchain->resize(0, 0);
    const std::uint64_t before = context_->framesSubmitted();
    Result<PresentResult> minimised = vulkan::presentRecorded(*swapchain, record, {0.0f, 0.0f, 0.0f, 1.0f});
    ASSERT_TRUE(minimised.ok());
    EXPECT_EQ(*minimised, PresentResult::Minimised);
    EXPECT_EQ(calls, 5);
    EXPECT_EQ(context_->framesSubmitted(), before);
}

// The editor's frame for MIT-SHM: the same UI pass into an offscreen B8G8R8A8_SRGB image, read back. The
// pixels come back as B, G, R, A bytes, rows top first: the clear colour, the underlay in its rectangle,
// and the recorder's drawing on top. No window needed. The clear colour is linear (encoded by the sRGB
// image); what the recorder draws is stored as given, through the pass's UNORM view (already encoded).
using HostFrameTest = testing::RenderTest;

TEST_F(HostFrameTest, DrawsTheUiPassIntoHostMemoryAsBgra) {
    Result<vulkan::HostFrame> frame = vulkan::HostFrame::create(context(), 120, 80);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->width(), 120u);
    EXPECT_NE(frame->renderPass(), VK_NULL_HANDLE);
    Result<RenderTarget> target = RenderTarget::create(context(), {40, 40, 1});
    ASSERT_TRUE(target.ok());
    renderBall(context(), *target, {0.0f, 0.0f, 1.0f});
    int calls = 0;
    const auto record = [&](VkCommandBuffer cmd) {
        ++calls;
        VkClearAttachment attachment{};
        attachment.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
        attachment.clearValue.color = {{0.0f, 1.0f, 0.0f, 1.0f}};
        VkClearRect rect{};
        rect.rect.extent = {30, 80};  // the left quarter, green
        rect.layerCount = 1;
        vkCmdClearAttachments(cmd, 1, &attachment, 1, &rect);
        attachment.clearValue.color = {{0.5f, 0.5f, 0.5f, 1.0f}};
        rect.rect.offset = {30, 60};
        rect.rect.extent = {20, 20};  // a grey square, bottom left of the middle
        vkCmdClearAttachments(cmd, 1, &attachment, 1, &rect);
    };
    const vulkan::Underlay underlay{&*target, 60, 10, 40, 40};
    Result<const std::uint8_t*> pixels = frame->draw(record, {0.2f, 0.0f, 0.0f, 1.0f}, {&underlay, 1});
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    EXPECT_EQ(calls, 1);
    const auto at = [&](int x, int y) {
        const std::uint8_t* p =
            *pixels + (static_cast<std::size_t>(y) * 120 + static_cast<std::size_t>(x)) * 4;
        return std::array<int, 3>{p[2], p[1], p[0]};  // as R, G, B
    };
    EXPECT_EQ(at(10, 40), (std::array<int, 3>{0, 255, 0})) << "the recorder's green";
    EXPECT_EQ(at(110, 5), (std::array<int, 3>{124, 0, 0})) << "the clear colour, linear 0.2 encoded";
    EXPECT_EQ(at(40, 70), (std::array<int, 3>{128, 128, 128})) << "the recorder's 0.5, stored unencoded";
    EXPECT_EQ(at(62, 12), (std::array<int, 3>{0, 0, 255})) << "the underlay's background";
    const std::array<int, 3> ball = at(80, 30);
    EXPECT_GT(ball[0], ball[2]) << "the underlay's red ball";

    // A new size is a new frame; a bad size or a target never rendered into is refused.
    EXPECT_FALSE(vulkan::HostFrame::create(context(), 0, 10).ok());
    Result<RenderTarget> blank = RenderTarget::create(context(), {8, 8, 1});
    ASSERT_TRUE(blank.ok());
    const vulkan::Underlay bad{&*blank, 0, 0, 8, 8};
    EXPECT_FALSE(frame->draw(record, {0.0f, 0.0f, 0.0f, 1.0f}, {&bad, 1}).ok());
    EXPECT_EQ(calls, 1);
}

// A PixelOrder::Bgra target of the underlay's size is copied into the window as it is (the editor's
// viewport); an RGBA one is blitted, converting every pixel. Both must give the same window, at 1 and 4
// samples, and a picture uploaded into a BGRA target keeps its colours.
TEST_F(HostFrameTest, ABgraUnderlayIsCopiedInAndLooksLikeTheRgbaOneBlitted) {
    Result<vulkan::HostFrame> frame = vulkan::HostFrame::create(context(), 120, 80);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    const auto nothing = [](VkCommandBuffer) {};
    auto window = [&](RenderTarget& target) {
        const vulkan::Underlay underlay{&target, 60, 10, 40, 40};
        Result<const std::uint8_t*> pixels = frame->draw(nothing, {0.2f, 0.0f, 0.0f, 1.0f}, {&underlay, 1});
        EXPECT_TRUE(pixels.ok()) << (pixels.ok() ? "" : pixels.error().message);
        return pixels.ok() ? std::vector<std::uint8_t>(*pixels, *pixels + 120 * 80 * 4)
                           : std::vector<std::uint8_t>{};
    };
    for (const std::uint32_t samples : {1u, 4u}) {
        SCOPED_TRACE(samples);
        Result<RenderTarget> rgba = RenderTarget::create(context(), {40, 40, samples});
        Result<RenderTarget> bgra = RenderTarget::create(context(), {40, 40, samples, PixelOrder::Bgra});
        ASSERT_TRUE(rgba.ok() && bgra.ok());
        renderBall(context(), *rgba, {0.0f, 0.0f, 1.0f});
        renderBall(context(), *bgra, {0.0f, 0.0f, 1.0f});
        const std::vector<std::uint8_t> a = window(*rgba);
        const std::vector<std::uint8_t> b = window(*bgra);
        ASSERT_EQ(a.size(), std::size_t{120 * 80 * 4});
        EXPECT_TRUE(a == b) << "the copied BGRA viewport differs from the blitted RGBA one";
        const std::uint8_t* background = b.data() + (12 * 120 + 62) * 4;
        EXPECT_EQ((std::array<int, 3>{background[2], background[1], background[0]}),
                  (std::array<int, 3>{0, 0, 255}));
        Result<RgbaImage> back = bgra->readback();
        ASSERT_TRUE(back.ok());
        EXPECT_EQ((std::array<int, 3>{back->at(1, 1)[0], back->at(1, 1)[1], back->at(1, 1)[2]}),
                  (std::array<int, 3>{0, 0, 255}))
            << "readback is RGBA whatever the order";
    }
    Result<RenderTarget> picture = RenderTarget::create(context(), {40, 40, 1, PixelOrder::Bgra});
    ASSERT_TRUE(picture.ok());
    RgbaImage red;
    red.width = red.height = 40;
    for (int i = 0; i < 40 * 40; ++i) red.pixels.insert(red.pixels.end(), {230, 20, 10, 255});
    ASSERT_TRUE(picture->upload(red).ok());
    const std::vector<std::uint8_t> shown = window(*picture);
    ASSERT_FALSE(shown.empty());
    const std::uint8_t* p = shown.data() + (30 * 120 + 80) * 4;
    EXPECT_EQ((std::array<int, 3>{p[2], p[1], p[0]}), (std::array<int, 3>{230, 20, 10}))
        << "an uploaded RGBA picture keeps its colours in a BGRA target";
}

}  // namespace
}  // namespace sf
