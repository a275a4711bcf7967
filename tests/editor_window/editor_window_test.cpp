// The editor end to end (issue 5, "Tests"): the real `sketchform` executable on its own Xvfb server, on
// lavapipe with the validation layer on (SKETCHFORM_VALIDATION=1 makes any message exit 1), driven by
// xdotool as a user would drive it: strokes with the mouse, shortcuts with the keyboard. The editor prints
// where its canvas and viewport are (--print-layout) and each file it saves, which is how the test finds
// its way; what it checks comes from the screen (an xcb screenshot of the viewport) and the saved file.
//
// Each test gets its own config and state folders (XDG_CONFIG_HOME, XDG_STATE_HOME), so nothing of the
// user's and nothing of another test leaks in.
#include "cli/run_process.hpp"
#include "xvfb.hpp"

#include <sketchform/io/project.hpp>
#include <sketchform/render/png.hpp>
#include <sketchform/scene/reference.hpp>

#include <gtest/gtest.h>
#include <xcb/xcb.h>
#include <glm/geometric.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace sf {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::ScratchDir;

struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
    [[nodiscard]] int cx() const { return x + w / 2; }
    [[nodiscard]] int cy() const { return y + h / 2; }
};

// The editor as a child process with its stdout on a pipe (read line by line) and stderr in a file.
class Editor {
public:
    Editor(const std::string& display, const fs::path& scratch, const std::vector<std::string>& args,
           const std::vector<std::string>& extraEnv = {}) {
        const fs::path config = scratch / "config", state = scratch / "state";
        fs::create_directories(config);
        fs::create_directories(state);
        errPath_ = scratch / ("editor-stderr-" + std::to_string(serial_++) + ".txt");
        std::vector<std::string> env = {"DISPLAY=" + display,
                                        "SKETCHFORM_VALIDATION=1",
                                        "XDG_CONFIG_HOME=" + config.string(),
                                        "XDG_STATE_HOME=" + state.string(),
                                        "HOME=" + scratch.string(),
                                        "PATH=/usr/bin:/bin"};
        env.insert(env.end(), extraEnv.begin(), extraEnv.end());
        std::vector<std::string> argv = {SKETCHFORM_EXE, "--size", "1280x720", "--print-layout"};
        argv.insert(argv.end(), args.begin(), args.end());
        int fds[2];
        if (::pipe(fds) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
        posix_spawn_file_actions_addopen(&actions, 2, errPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addchdir_np(&actions, scratch.c_str());
        std::vector<char*> cargv, cenv;
        for (std::string& a : argv) cargv.push_back(a.data());
        cargv.push_back(nullptr);
        for (std::string& e : env) cenv.push_back(e.data());
        cenv.push_back(nullptr);
        if (posix_spawn(&pid_, argv[0].c_str(), &actions, nullptr, cargv.data(), cenv.data()) != 0) pid_ = 0;
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[1]);
        out_ = fds[0];
    }
    ~Editor() {
        if (pid_ > 0 && !exited_) {
            ::kill(pid_, SIGKILL);
            int status = 0;
            ::waitpid(pid_, &status, 0);
        }
        if (out_ >= 0) ::close(out_);
    }
    Editor(const Editor&) = delete;
    Editor& operator=(const Editor&) = delete;

    [[nodiscard]] bool started() const { return pid_ > 0; }
    [[nodiscard]] pid_t pid() const { return pid_; }

    // The next stdout line that starts with `prefix`, waiting up to `timeout`.
    std::optional<std::string> waitForLine(const std::string& prefix, std::chrono::seconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (true) {
            std::size_t newline;
            while ((newline = buffer_.find('\n')) != std::string::npos) {
                std::string line = buffer_.substr(0, newline);
                buffer_.erase(0, newline + 1);
                lines_.push_back(line);
                if (line.rfind(prefix, 0) == 0) return line;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return std::nullopt;
            pollfd p{out_, POLLIN, 0};
            if (::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 200))) <= 0) continue;
            char chunk[512];
            const ssize_t n = ::read(out_, chunk, sizeof chunk);
            if (n <= 0) return std::nullopt;  // the editor closed its stdout: it exited
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }

    // Waits for the process to end; its exit code, or -1 for a signal or a timeout.
    int waitForExit(std::chrono::seconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            int status = 0;
            const pid_t done = ::waitpid(pid_, &status, WNOHANG);
            if (done == pid_) {
                exited_ = true;
                return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            }
            std::this_thread::sleep_for(50ms);
        }
        return -1;
    }

    [[nodiscard]] std::string stderrText() const { return test::readText(errPath_); }
    // Every stdout line read so far, one a line: what a failed wait shows.
    [[nodiscard]] std::string linesText() const {
        std::string text;
        for (const std::string& line : lines_) text += line + "\n";
        return text;
    }

private:
    pid_t pid_ = 0;
    int out_ = -1;
    bool exited_ = false;
    std::string buffer_;
    std::vector<std::string> lines_;
    fs::path errPath_;
    static inline int serial_ = 0;
};

// Runs xdotool with DISPLAY set; true when it succeeded.
bool xdotool(const std::string& display, const std::vector<std::string>& args) {
    std::vector<std::string> all = {"DISPLAY=" + display, test::findOnPath("xdotool")};
    all.insert(all.end(), args.begin(), args.end());
    const test::ProcessResult r = test::runProcess("/usr/bin/env", all);
    return r.exited && r.exitCode == 0;
}

// The editor's X window (found by its title), as xdotool sees it.
std::optional<std::string> editorWindow(const std::string& display) {
    std::vector<std::string> all = {
        "DISPLAY=" + display, test::findOnPath("xdotool"), "search", "--sync", "--limit", "1", "--name",
        "Sketchform"};
    const test::ProcessResult r = test::runProcess("/usr/bin/env", all);
    if (!r.exited || r.exitCode != 0 || r.out.empty()) return std::nullopt;
    return r.out.substr(0, r.out.find('\n'));
}

// A screenshot of a rectangle of a window, as 0xRRGGBB pixels (a 24-bit TrueColor visual).
std::vector<std::uint32_t> screenshot(const std::string& display, std::uint32_t window, Rect r) {
    std::vector<std::uint32_t> pixels;
    xcb_connection_t* c = xcb_connect(display.c_str(), nullptr);
    if (!xcb_connection_has_error(c)) {
        xcb_get_image_reply_t* reply = xcb_get_image_reply(
            c,
            xcb_get_image(c, XCB_IMAGE_FORMAT_Z_PIXMAP, window, static_cast<std::int16_t>(r.x),
                          static_cast<std::int16_t>(r.y), static_cast<std::uint16_t>(r.w),
                          static_cast<std::uint16_t>(r.h), ~0u),
            nullptr);
        if (reply && xcb_get_image_data_length(reply) >= 4 * r.w * r.h) {
            const std::uint8_t* p = xcb_get_image_data(reply);
            pixels.resize(static_cast<std::size_t>(r.w) * r.h);
            for (std::size_t i = 0; i < pixels.size(); ++i) {
                pixels[i] =
                    (std::uint32_t{p[4 * i + 2]} << 16) | (std::uint32_t{p[4 * i + 1]} << 8) | p[4 * i];
            }
        }
        free(reply);
    }
    xcb_disconnect(c);
    return pixels;
}

// The share of pixels that differ between two screenshots by more than `threshold` in some channel.
double changedFraction(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                       int threshold = 24) {
    if (a.size() != b.size() || a.empty()) return -1.0;
    std::size_t changed = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int shift : {0, 8, 16}) {
            const int ca = static_cast<int>((a[i] >> shift) & 0xFF),
                      cb = static_cast<int>((b[i] >> shift) & 0xFF);
            if (std::abs(ca - cb) > threshold) {
                ++changed;
                break;
            }
        }
    }
    return static_cast<double>(changed) / static_cast<double>(a.size());
}

// With SKETCHFORM_E2E_SCREENSHOTS=DIR, the whole window at each named step is written to DIR/NAME.png,
// to see what the test saw (a failing run in CI, or a change to the layout).
void keepScreenshot(const std::string& display, std::uint32_t window, const std::string& name) {
    const char* folder = std::getenv("SKETCHFORM_E2E_SCREENSHOTS");
    if (!folder || !*folder) return;
    const Rect all{0, 0, 1280, 720};
    const std::vector<std::uint32_t> pixels = screenshot(display, window, all);
    if (pixels.empty()) return;
    RgbaImage image;
    image.width = static_cast<std::uint32_t>(all.w);
    image.height = static_cast<std::uint32_t>(all.h);
    image.pixels.reserve(pixels.size() * 4);
    for (const std::uint32_t p : pixels) {
        image.pixels.insert(image.pixels.end(),
                            {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
                             static_cast<std::uint8_t>(p), 255});
    }
    std::error_code ec;
    fs::create_directories(folder, ec);
    (void)writePng(fs::path(folder) / (name + ".png"), image);
}

// "layout canvas X Y W H viewport X Y W H"
bool parseLayout(const std::string& line, Rect& canvas, Rect& viewport) {
    std::istringstream in(line);
    std::string word1, word2, word3;
    in >> word1 >> word2 >> canvas.x >> canvas.y >> canvas.w >> canvas.h >> word3 >> viewport.x >>
        viewport.y >> viewport.w >> viewport.h;
    return word1 == "layout" && word2 == "canvas" && word3 == "viewport" && !in.fail() && canvas.w > 0 &&
           viewport.w > 0;
}

class EditorWindowTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { server_ = new test::XServer("1280x720x24"); }
    static void TearDownTestSuite() {
        delete server_;
        server_ = nullptr;
    }
    void SetUp() override {
        if (!server_->error().empty()) GTEST_SKIP() << server_->error();
        ASSERT_FALSE(test::findOnPath("xdotool").empty())
            << "xdotool is not installed (cmake/install-deps.sh)";
    }
    const std::string& display() const { return server_->display(); }

    // Starts the editor and waits for its first frames; fills the layout and the window id.
    void start(Editor& editor) {
        ASSERT_TRUE(editor.started());
        const std::optional<std::string> layout = editor.waitForLine("layout ", 120s);
        ASSERT_TRUE(layout.has_value()) << "the editor never drew a frame:\n" << editor.stderrText();
        ASSERT_TRUE(parseLayout(*layout, canvas_, viewport_)) << *layout;
        const std::optional<std::string> id = editorWindow(display());
        ASSERT_TRUE(id.has_value()) << "no window titled Sketchform";
        windowName_ = *id;
        window_ = static_cast<std::uint32_t>(std::stoul(*id));
    }

    // Moves the pointer inside the editor's window (window coordinates).
    bool moveTo(int x, int y) {
        return xdotool(display(),
                       {"mousemove", "--window", windowName_, std::to_string(x), std::to_string(y)});
    }
    // A stroke through `points` (window coordinates) with the left button held, a few ms apart.
    // `step` apart: a longer one keeps the press and the release in different frames of an editor slowed
    // by a loaded machine (Dear ImGui 1.86 reads the button once a frame).
    void stroke(const std::vector<std::array<int, 2>>& points, std::chrono::milliseconds step = 30ms) {
        ASSERT_TRUE(moveTo(points.front()[0], points.front()[1]));
        std::this_thread::sleep_for(100ms);
        ASSERT_TRUE(xdotool(display(), {"mousedown", "1"}));
        for (const auto& p : points) {
            ASSERT_TRUE(moveTo(p[0], p[1]));
            std::this_thread::sleep_for(step);
        }
        ASSERT_TRUE(xdotool(display(), {"mouseup", "1"}));
        std::this_thread::sleep_for(300ms);
    }
    // A hump across the middle of the canvas: a lathe profile (x along the axis, y the radius).
    std::vector<std::array<int, 2>> humpStroke(float height = 0.25f) const {
        std::vector<std::array<int, 2>> points;
        for (int i = 0; i <= 24; ++i) {
            const float t = static_cast<float>(i) / 24.0f;
            const float x = static_cast<float>(canvas_.x) + static_cast<float>(canvas_.w) * (0.2f + 0.6f * t);
            const float lift = std::sin(t * 3.14159265f) * height * static_cast<float>(canvas_.h);
            const float y = static_cast<float>(canvas_.cy()) - 0.05f * static_cast<float>(canvas_.h) - lift;
            points.push_back({static_cast<int>(x), static_cast<int>(y)});
        }
        return points;
    }
    bool key(const std::string& chord) {
        const bool ok = xdotool(display(), {"key", chord});
        std::this_thread::sleep_for(200ms);
        return ok;
    }
    void keep(const std::string& name) { keepScreenshot(display(), window_, name); }
    // In the file dialog just opened: waits for it to give its name field the focus, replaces the name
    // with `path` and presses Enter. `shot` names a screenshot of the open dialog (empty: none).
    void chooseInDialog(const fs::path& path, const std::string& shot = {}) {
        std::this_thread::sleep_for(800ms);
        if (!shot.empty()) keep(shot);
        ASSERT_TRUE(xdotool(display(), {"key", "ctrl+a"}));
        ASSERT_TRUE(xdotool(display(), {"type", "--delay", "30", path.string()}));
        std::this_thread::sleep_for(300ms);
        ASSERT_TRUE(key("Return"));
    }
    void strokeShowsAndSaves(const std::vector<std::string>& env);
    void referenceShowsAndSaves(const std::vector<std::string>& env);
    std::vector<std::uint32_t> viewportShot() {
        // Inset a little: the overlay text runs along the viewport's top and bottom edges.
        const Rect inner{viewport_.x + 4, viewport_.y + 30, viewport_.w - 8, viewport_.h - 60};
        return screenshot(display(), window_, inner);
    }

    static test::XServer* server_;
    Rect canvas_, viewport_;
    std::string windowName_;
    std::uint32_t window_ = 0;
};

test::XServer* EditorWindowTest::server_ = nullptr;

// The body of the two tests below: one per way of presenting.
void EditorWindowTest::strokeShowsAndSaves(const std::vector<std::string>& env) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "first.sketchform";
    Editor editor(display(), scratch.path(), {file.string()}, env);
    const std::optional<std::string> present = editor.waitForLine("present ", 120s);
    ASSERT_TRUE(present.has_value()) << editor.stderrText();
    EXPECT_EQ(*present, env.empty() ? "present shm" : "present swapchain");
    ASSERT_NO_FATAL_FAILURE(start(editor));
    std::this_thread::sleep_for(500ms);
    const std::vector<std::uint32_t> before = viewportShot();
    ASSERT_FALSE(before.empty());
    keep("first-empty");

    ASSERT_NO_FATAL_FAILURE(stroke(humpStroke()));
    std::this_thread::sleep_for(1500ms);  // a few frames: regenerate, draw, present
    const std::vector<std::uint32_t> after = viewportShot();
    keep("first-stroke");
    const double changed = changedFraction(before, after);
    EXPECT_GT(changed, 0.03) << "the viewport should show the new lathe";

    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+s"));
    const std::optional<std::string> saved = editor.waitForLine("saved ", 30s);
    ASSERT_TRUE(saved.has_value()) << editor.stderrText();
    EXPECT_EQ(fs::path(saved->substr(6)), fs::absolute(file));

    Result<Document> doc = loadProject(file);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    ASSERT_EQ(doc->size(), 1u);
    const Component& lathe = doc->components().front();
    EXPECT_EQ(lathe.kind, ComponentKind::Lathe);
    ASSERT_GE(lathe.lathe.profile.points.size(), 3u);
    // The hump: ends low, middle high (the profile's y is the radius).
    float top = -1e9f;
    for (const glm::vec2& p : lathe.lathe.profile.points) top = std::max(top, p.y);
    EXPECT_GT(top, lathe.lathe.profile.points.front().y + 0.1f);
    EXPECT_GT(top, lathe.lathe.profile.points.back().y + 0.1f);

    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
}

// The issue's test: a stroke on the canvas of a new project makes a lathe, the viewport shows it, Ctrl+S
// saves it to the file the editor was started on, and Ctrl+Q then quits at once (nothing unsaved), with
// no validation message on the way (the exit code would be 1). On lavapipe the window is presented
// through MIT-SHM (window/shm_present.hpp)...
TEST_F(EditorWindowTest, AStrokeMakesALatheTheViewportShowsItAndCtrlSSavesIt) {
    strokeShowsAndSaves({});
}

// ...and the same through the Vulkan swapchain, the path a GPU takes.
TEST_F(EditorWindowTest, TheSwapchainPathShowsAndSavesTheSame) {
    strokeShowsAndSaves({"SKETCHFORM_PRESENT=swapchain"});
}

// The issue's "done when", without a person: draw a lathe, add a second component, key two frames,
// undo and redo, play, save, quit, reopen and find everything as it was left.
TEST_F(EditorWindowTest, DrawAddKeyPlaySaveQuitAndReopen) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "walk.sketchform";
    {
        Editor editor(display(), scratch.path(), {file.string()});
        ASSERT_NO_FATAL_FAILURE(start(editor));
        ASSERT_NO_FATAL_FAILURE(stroke(humpStroke(0.25f)));  // Lathe 1, from nothing
        ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
        ASSERT_TRUE(key("n"));  // New lathe: Lathe 2, selected
        ASSERT_NO_FATAL_FAILURE(
            stroke(humpStroke(0.12f)));  // drawn away from its starter profile: replaces it
        ASSERT_TRUE(key("i"));           // a key at frame 1
        for (int i = 0; i < 10; ++i) ASSERT_TRUE(key("Right"));  // frame 11
        ASSERT_NO_FATAL_FAILURE(stroke(humpStroke(0.35f)));      // keyed at frame 11: Lathe 2 is animated
        keep("walk-keyed");

        // Undo the last stroke and save: the file has only the first key's shape at frame 11.
        ASSERT_TRUE(key("ctrl+z"));
        ASSERT_TRUE(key("ctrl+s"));
        ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
        Result<Document> undone = loadProject(file);
        ASSERT_TRUE(undone.ok()) << undone.error().message;
        ASSERT_EQ(undone->size(), 2u);
        EXPECT_EQ(undone->components()[1].track.keys.size(), 1u);

        ASSERT_TRUE(key("ctrl+shift+z"));  // redo: the frame-11 key is back
        ASSERT_TRUE(key("space"));         // play for a moment, then pause
        std::this_thread::sleep_for(1500ms);
        keep("walk-playing");
        ASSERT_TRUE(key("space"));
        ASSERT_TRUE(key("ctrl+s"));
        ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
        ASSERT_TRUE(key("ctrl+q"));
        ASSERT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    }

    Result<Document> doc = loadProject(file);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    ASSERT_EQ(doc->size(), 2u);
    const Component& first = doc->components()[0];
    const Component& second = doc->components()[1];
    EXPECT_TRUE(first.track.keys.empty());
    ASSERT_EQ(second.track.keys.size(), 2u);
    EXPECT_EQ(second.track.keys[0].frame, 1.0f);
    EXPECT_EQ(second.track.keys[1].frame, 11.0f);
    const auto height = [](const Polyline& profile) {
        float top = -1e9f;
        for (const glm::vec2& p : profile.points) top = std::max(top, p.y);
        return top;
    };
    // The frame-11 stroke was drawn higher than the frame-1 one.
    EXPECT_GT(height(second.track.keys[1].inputs.lathe.profile),
              height(second.track.keys[0].inputs.lathe.profile) + 0.1f);

    // Reopened, it loads as it was saved: nothing unsaved, so Ctrl+Q quits at once.
    Editor again(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(again));
    keep("walk-reopened");
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(again.waitForExit(30s), 0) << again.stderrText();
    Result<Document> unchanged = loadProject(file);
    ASSERT_TRUE(unchanged.ok());
    EXPECT_EQ(unchanged->components()[1].track.keys.size(), 2u);
}

// Undo in the middle of a stroke takes back the stroke, not the edit before it. Lathe 1 is drawn and
// saved; a second, higher stroke is begun over it, Ctrl+Z is pressed with the button held, and the drag
// goes on and is released. The file keeps the first stroke's profile (an undo of the edit before would
// have left no lathe; the second stroke, a higher one). A Ctrl+Z after the stroke undoes Lathe 1.
TEST_F(EditorWindowTest, UndoInTheMiddleOfAStrokeDropsTheStrokeAndNothingElse) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "undo.sketchform";
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_NO_FATAL_FAILURE(stroke(humpStroke(0.15f)));  // Lathe 1, from nothing
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    Result<Document> drawn = loadProject(file);
    ASSERT_TRUE(drawn.ok()) << drawn.error().message;
    ASSERT_EQ(drawn->size(), 1u);

    const std::vector<std::array<int, 2>> points = humpStroke(0.4f);
    ASSERT_TRUE(moveTo(points.front()[0], points.front()[1]));
    std::this_thread::sleep_for(100ms);
    ASSERT_TRUE(xdotool(display(), {"mousedown", "1"}));
    for (std::size_t i = 0; i < points.size(); ++i) {
        ASSERT_TRUE(moveTo(points[i][0], points[i][1]));
        std::this_thread::sleep_for(30ms);
        if (i == points.size() / 2) {
            ASSERT_TRUE(key("ctrl+z"));  // halfway, the button still held
        }
    }
    ASSERT_TRUE(xdotool(display(), {"mouseup", "1"}));
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    Result<Document> kept = loadProject(file);
    ASSERT_TRUE(kept.ok()) << kept.error().message;
    ASSERT_EQ(kept->size(), 1u) << "the undo took back the stroke, not Lathe 1";
    EXPECT_EQ(kept->components()[0].lathe.profile.points, drawn->components()[0].lathe.profile.points)
        << "the cancelled stroke changed nothing";

    ASSERT_TRUE(key("ctrl+z"));  // no stroke now: the edit before is undone
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    Result<Document> undone = loadProject(file);
    ASSERT_TRUE(undone.ok()) << undone.error().message;
    EXPECT_EQ(undone->size(), 0u);
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
}

// SIGTERM with unsaved work writes a recovery autosave and exits cleanly; the next start offers it.
TEST_F(EditorWindowTest, SigtermKeepsUnsavedWorkForTheNextStart) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "unsaved.sketchform";
    const fs::path recovery = scratch.path() / "state" / "sketchform" / "recovery";
    pid_t firstPid = 0;
    {
        Editor editor(display(), scratch.path(), {file.string()});
        ASSERT_NO_FATAL_FAILURE(start(editor));
        firstPid = editor.pid();
        ASSERT_NO_FATAL_FAILURE(stroke(humpStroke()));
        ASSERT_EQ(::kill(editor.pid(), SIGTERM), 0);
        EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    }
    EXPECT_FALSE(fs::exists(file)) << "a signal must not save over the user's file";
    const fs::path autosave = recovery / ("autosave-" + std::to_string(firstPid) + ".sketchform");
    ASSERT_TRUE(fs::exists(autosave));
    EXPECT_TRUE(fs::exists(recovery / ("session-" + std::to_string(firstPid) + ".running")));
    Result<Document> kept = loadProject(autosave);
    ASSERT_TRUE(kept.ok()) << kept.error().message;
    EXPECT_EQ(kept->size(), 1u);

    Editor next(display(), scratch.path(), {file.string()});
    const std::optional<std::string> offer = next.waitForLine("offer-recovery ", 120s);
    ASSERT_TRUE(offer.has_value()) << next.stderrText();
    EXPECT_EQ(fs::path(offer->substr(15)), autosave);
}

// A project that fails to load says why in the window and changes nothing on disk.
TEST_F(EditorWindowTest, AFileThatFailsToLoadSaysWhyAndIsLeftAlone) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "broken.sketchform";
    {
        std::ofstream out(file, std::ios::binary);
        out << "{\"format\": \"sketchform\", \"version\": 1, \"components\": [";  // cut off
    }
    const std::string bytes = test::readText(file);
    Editor editor(display(), scratch.path(), {file.string()});
    const std::optional<std::string> error = editor.waitForLine("error ", 120s);
    ASSERT_TRUE(error.has_value()) << editor.stderrText();
    EXPECT_NE(error->find("broken.sketchform"), std::string::npos) << *error;
    ASSERT_NO_FATAL_FAILURE(start(editor));
    keep("broken-dialog");
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("Return"));  // closes the message
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    EXPECT_EQ(test::readText(file), bytes);
}

// Issue 6: every example project opens in the editor and plays, validation clean, nothing failing.
TEST_F(EditorWindowTest, EveryExampleOpensAndPlays) {
    const ScratchDir scratch;
    const fs::path assets = fs::path(SKETCHFORM_SOURCE_DIR) / "assets";
    std::vector<fs::path> projects;
    for (const auto& entry : fs::directory_iterator(assets)) {
        if (entry.path().extension() == ".sketchform") projects.push_back(entry.path());
    }
    std::sort(projects.begin(), projects.end());
    ASSERT_GE(projects.size(), 10u);
    for (const fs::path& project : projects) {
        SCOPED_TRACE(project.filename().string());
        Editor editor(display(), scratch.path(), {project.string(), "--play", "--benchmark", "24"});
        ASSERT_TRUE(editor.started());
        const std::optional<std::string> report = editor.waitForLine("editor benchmark: ", 120s);
        ASSERT_TRUE(report.has_value()) << editor.stderrText();
        // It played: the frame moved on from the start (a timeline that does not loop may have
        // reached its end and stopped there).
        Result<Document> doc = loadProject(project);
        ASSERT_TRUE(doc.ok()) << doc.error().message;
        const std::size_t at = report->find(" at frame ");
        ASSERT_NE(at, std::string::npos) << *report;
        EXPECT_GT(std::stof(report->substr(at + 10)), static_cast<float>(doc->timeline().startFrame))
            << *report;
        const std::optional<std::string> failed = editor.waitForLine("  ", 10s);
        ASSERT_TRUE(failed.has_value());
        EXPECT_EQ(failed->rfind("  0 components failed", 0), 0u) << *failed;
        EXPECT_EQ(editor.waitForExit(60s), 0) << editor.stderrText();
        // Played, not saved: the shipped file is untouched (the editor writes nothing on its own).
    }
}

// Issue 12: the GPU vertex pass in the editor, from --regen and from the preference, plays the crab
// with synchronisation validation on; a click then picks on the CPU mesh expanded for it.
TEST_F(EditorWindowTest, TheGpuVertexPassPlaysFromTheFlagOrThePreference) {
    const ScratchDir scratch;
    const fs::path crab = fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "crab.sketchform";
    {
        Editor editor(display(), scratch.path(),
                      {crab.string(), "--play", "--benchmark", "12", "--regen", "gpu"},
                      {"SKETCHFORM_VALIDATION=sync"});
        ASSERT_TRUE(editor.started());
        ASSERT_TRUE(editor.waitForLine("editor benchmark: ", 120s).has_value()) << editor.stderrText();
        const std::optional<std::string> failed = editor.waitForLine("  0 components failed", 10s);
        EXPECT_TRUE(failed.has_value()) << editor.stderrText();
        const std::optional<std::string> pass = editor.waitForLine("  vertex pass: ", 10s);
        ASSERT_TRUE(pass.has_value());
        EXPECT_NE(pass->find("the GPU vertex pass, as asked"), std::string::npos) << *pass;
        EXPECT_EQ(editor.waitForExit(60s), 0) << editor.stderrText();
    }
    {
        // The preference, as the Preferences window saves it; auto would take the CPU on lavapipe.
        const fs::path config = scratch.path() / "config" / "sketchform";
        fs::create_directories(config);
        std::ofstream(config / "preferences.txt") << "sketchform-preferences 1\nvertex-pass = gpu\n";
        Editor editor(display(), scratch.path(), {crab.string(), "--play", "--benchmark", "12"});
        ASSERT_TRUE(editor.started());
        ASSERT_TRUE(editor.waitForLine("editor benchmark: ", 120s).has_value()) << editor.stderrText();
        const std::optional<std::string> pass = editor.waitForLine("  vertex pass: ", 10s);
        ASSERT_TRUE(pass.has_value()) << editor.stderrText();
        // Not "auto" (which on lavapipe reads "... CPU rasteriser, where the GPU vertex pass ...").
        EXPECT_NE(pass->find("the GPU vertex pass, as asked"), std::string::npos) << *pass;
        EXPECT_EQ(editor.waitForExit(60s), 0) << editor.stderrText();
    }
    {
        Editor editor(display(), scratch.path(), {crab.string(), "--benchmark", "3", "--regen", "cpu"});
        ASSERT_TRUE(editor.started());
        const std::optional<std::string> pass = editor.waitForLine("  vertex pass: ", 120s);
        ASSERT_TRUE(pass.has_value()) << editor.stderrText();
        EXPECT_NE(pass->find("the CPU vertex pass, as asked"), std::string::npos)
            << "the flag wins: " << *pass;
        EXPECT_EQ(editor.waitForExit(60s), 0) << editor.stderrText();
    }
}

// Issue 13, multisampling that adapts: playing over budget (4 ms, which no lavapipe frame meets), the
// viewport draws at one sample a pixel from the first slow frames to the end, and at half resolution
// once the pressure has risen to 3; with the preview preference off it keeps its 4 samples throughout.
TEST_F(EditorWindowTest, PlayingOverBudgetShedsSamplesUnlessThePreferenceIsOff) {
    const ScratchDir scratch;
    const fs::path crab = fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "crab.sketchform";
    const fs::path config = scratch.path() / "config" / "sketchform";
    fs::create_directories(config);
    // "viewport: S of N frames at one sample a pixel ..., H at half resolution (...)"
    const auto counts = [](const std::string& line) {
        std::size_t shed = 0, frames = 0, half = 0;
        EXPECT_EQ(std::sscanf(line.c_str(),
                              "  viewport: %zu of %zu frames at one sample a pixel under "
                              "frame-time pressure, %zu at half resolution",
                              &shed, &frames, &half),
                  3)
            << line;
        return std::array<std::size_t, 3>{shed, frames, half};
    };
    for (const bool preview : {true, false}) {
        SCOPED_TRACE(preview ? "preview detail on" : "preview detail off");
        std::ofstream(config / "preferences.txt")
            << "sketchform-preferences 1\nframe-budget-ms = 4\nmsaa-samples = 4\npreview-detail = "
            << (preview ? "on" : "off") << "\n";
        Editor editor(display(), scratch.path(), {crab.string(), "--play", "--benchmark", "80"});
        ASSERT_TRUE(editor.started());
        ASSERT_TRUE(editor.waitForLine("editor benchmark: ", 120s).has_value()) << editor.stderrText();
        const std::optional<std::string> line = editor.waitForLine("  viewport: ", 10s);
        ASSERT_TRUE(line.has_value()) << editor.stderrText();
        const auto [shed, frames, half] = counts(*line);
        EXPECT_EQ(frames, 79u) << *line;  // the first frame is left out, as from the times
        if (preview) {
            // The pressure rises a level once most of the frames since the last rise are slow
            // (view/shedding.hpp, PressureInput): within 12 frames (the first three are not told, then
            // nine slow ones) one sample a pixel, and half resolution two levels later.
            EXPECT_GE(shed, frames - 12) << *line;
            EXPECT_GT(half, 0u) << *line;
            EXPECT_LT(half, shed) << *line;
        } else {
            EXPECT_EQ(shed, 0u) << *line;
            EXPECT_EQ(half, 0u) << *line;
        }
        EXPECT_NE(line->find("(budget 4 ms, 4 samples chosen)"), std::string::npos) << *line;
        EXPECT_EQ(editor.waitForExit(60s), 0) << editor.stderrText();
    }
}

// Picking and G through the window: a click on the crab in the viewport selects the component under
// the cursor, G and a mouse move and a click move it, and the saved file has it moved by that much.
TEST_F(EditorWindowTest, ClickSelectsInTheViewportAndGMovesTheSelection) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "crab.sketchform";
    fs::copy_file(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "crab.sketchform", file);
    Result<Document> before = loadProject(file);
    ASSERT_TRUE(before.ok());
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_TRUE(editor.waitForLine("selected ", 30s).has_value());  // the first component, at start
    std::this_thread::sleep_for(500ms);

    // A click on the background clears the selection (the first component is selected at start).
    ASSERT_TRUE(moveTo(viewport_.x + 20, viewport_.y + 60));
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    const std::optional<std::string> none = editor.waitForLine("selected ", 30s);
    ASSERT_TRUE(none.has_value()) << editor.stderrText();
    EXPECT_EQ(none->rfind("selected 0 ", 0), 0u) << *none;

    // Click the middle of the viewport: the crab's body is framed there.
    ASSERT_TRUE(moveTo(viewport_.cx(), viewport_.cy()));
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    const std::optional<std::string> selected = editor.waitForLine("selected ", 30s);
    ASSERT_TRUE(selected.has_value()) << editor.stderrText();
    std::istringstream words(selected->substr(9));
    ComponentId id = kNoComponent;
    words >> id;
    const Component* picked = before->find(id);
    ASSERT_NE(picked, nullptr) << *selected;
    std::this_thread::sleep_for(700ms);  // the panels show the selection from the next frame on
    keep("crab-selected");

    // G, then 60 pixels to the right, then a click to confirm; Ctrl+S.
    ASSERT_TRUE(key("g"));
    ASSERT_TRUE(moveTo(viewport_.cx() + 60, viewport_.cy()));
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    Result<Document> after = loadProject(file);
    ASSERT_TRUE(after.ok());
    const Component* moved = after->find(id);
    ASSERT_NE(moved, nullptr);
    // The crab's body is animated (it bounces), so the move is keyed at frame 1; either way the pose at
    // frame 1 moved, and only that component moved.
    const auto at1 = [](const Component& c) {
        return c.track.keys.empty() ? c.transform : c.track.keys.front().inputs.transform;
    };
    const glm::vec3 shift = at1(*moved).translate - at1(*picked).translate;
    EXPECT_GT(glm::length(shift), 0.05f) << "G moved it";
    for (const Component& c : after->components()) {
        if (c.id == id) continue;
        const Component* old = before->find(c.id);
        ASSERT_NE(old, nullptr);
        EXPECT_EQ(at1(c).translate, at1(*old).translate) << c.name << " did not move";
    }
}

// Issue 15, arc-length parameters in the editor: Tab steps the canvas to the twist layer (profile,
// y-offset, z-offset, twist), a stroke across the canvas redraws the drill's twist, Ctrl+S saves it. The
// twist is stored in arc length (0..1) and degrees, valid, and changed; nothing else moved.
TEST_F(EditorWindowTest, TabToTheTwistLayerAndAStrokeRedrawsTheTwist) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "drill_and_horn.sketchform";
    fs::copy_file(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "drill_and_horn.sketchform", file);
    Result<Document> before = loadProject(file);
    ASSERT_TRUE(before.ok());
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    const std::optional<std::string> selected = editor.waitForLine("selected ", 30s);
    ASSERT_TRUE(selected.has_value());  // the drill, the first component
    std::this_thread::sleep_for(500ms);
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    for (const char* layer : {"y-offset", "z-offset", "twist"}) {
        ASSERT_TRUE(key("Tab"));
        const std::optional<std::string> now = editor.waitForLine("layer ", 30s);
        ASSERT_TRUE(now.has_value()) << editor.stderrText();
        ASSERT_EQ(*now, std::string("layer ") + layer);
    }
    std::this_thread::sleep_for(300ms);
    // A falling line across the whole canvas: it starts before the profile and ends after it, so the
    // twist runs over the whole length, from high to low.
    std::vector<std::array<int, 2>> line;
    for (int i = 0; i <= 20; ++i) {
        const int x = canvas_.x + 10 + (canvas_.w - 20) * i / 20;
        const int y = canvas_.cy() - canvas_.h / 4 + (canvas_.h / 2) * i / 20;
        line.push_back({x, y});
    }
    ASSERT_NO_FATAL_FAILURE(stroke(line, 100ms));
    const std::optional<std::string> drew = editor.waitForLine("status Drew", 30s);
    ASSERT_TRUE(drew.has_value()) << editor.linesText() << editor.stderrText();
    EXPECT_EQ(*drew, "status Drew the twist of Drill bit");
    keep("drill-twist-drawn");
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    Result<Document> after = loadProject(file);
    ASSERT_TRUE(after.ok()) << after.error().message;
    const Component& drill = after->components().front();
    const Component& old = before->components().front();
    ASSERT_EQ(drill.name, "Drill bit");
    const Polyline& twist = drill.lathe.along.twist;
    EXPECT_NE(twist, old.lathe.along.twist) << "the stroke redrew the twist";
    ASSERT_GE(twist.size(), 2u);
    EXPECT_EQ(twist.points.front().x, 0.0f);
    EXPECT_EQ(twist.points.back().x, 1.0f);
    EXPECT_GT(twist.points.front().y, twist.points.back().y) << "drawn falling: it untwists along the length";
    EXPECT_EQ(drill.lathe.profile, old.lathe.profile);
    EXPECT_EQ(drill.lathe.along.scale, old.lathe.along.scale);
    EXPECT_EQ(drill.lathe.along.colours, old.lathe.along.colours);
    EXPECT_EQ(after->components()[1].track, before->components()[1].track) << "the horn is untouched";
}

// Issue 17, copy and paste of curves: Ctrl+C on the vase's profile, Tab to its cross-section layer,
// Ctrl+V adds the profile there as a closed cross section, one undo step; Ctrl+S saves it.
TEST_F(EditorWindowTest, CtrlCAProfileAndCtrlVItIntoACrossSection) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "vase.sketchform";
    fs::copy_file(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "vase.sketchform", file);
    Result<Document> before = loadProject(file);
    ASSERT_TRUE(before.ok());
    ASSERT_TRUE(before->components().front().lathe.crossSections.empty());
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_TRUE(editor.waitForLine("selected ", 30s).has_value());
    std::this_thread::sleep_for(500ms);
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+c"));
    for (const char* layer : {"y-offset", "z-offset", "twist", "scale", "cross section"}) {
        ASSERT_TRUE(key("Tab"));
        const std::optional<std::string> now = editor.waitForLine("layer ", 30s);
        ASSERT_TRUE(now.has_value()) << editor.stderrText();
        ASSERT_EQ(*now, std::string("layer ") + layer);
    }
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(key("ctrl+v"));
    std::this_thread::sleep_for(300ms);
    keep("vase-profile-pasted");
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    Result<Document> after = loadProject(file);
    ASSERT_TRUE(after.ok()) << after.error().message;
    const LatheParams& vase = after->components().front().lathe;
    ASSERT_EQ(vase.crossSections.size(), 1u);
    EXPECT_TRUE(vase.crossSections[0].shape.closed);
    EXPECT_EQ(vase.crossSections[0].shape.points, before->components().front().lathe.profile.points);
    EXPECT_EQ(vase.profile, before->components().front().lathe.profile);
}

// Issue 17, a readable interface: the editor draws its text in DejaVu Sans rasterised at the interface
// scale (15 pixels at 1, 30 at 2), in the theme the preferences name; the light theme's panels are light.
TEST_F(EditorWindowTest, TheInterfaceIsDejaVuSansAtItsScaleInTheChosenTheme) {
    const ScratchDir scratch;
    fs::create_directories(scratch.path() / "config" / "sketchform");
    {
        std::ofstream preferences(scratch.path() / "config" / "sketchform" / "preferences.txt");
        preferences << "sketchform-preferences 1\nui-scale = 2\ntheme = light\n";
    }
    Editor editor(display(), scratch.path(), {(scratch.path() / "new.sketchform").string()});
    ASSERT_TRUE(editor.started());
    const std::optional<std::string> font = editor.waitForLine("font ", 120s);
    ASSERT_TRUE(font.has_value()) << editor.stderrText();
    EXPECT_EQ(*font, "font DejaVuSans.ttf 30");
    ASSERT_NO_FATAL_FAILURE(start(editor));
    std::this_thread::sleep_for(500ms);
    keep("light-theme-2x");
    // The components panel (top left, left of the canvas) is light: most of its pixels are bright.
    const Rect panel{8, 40, std::max(canvas_.x - 16, 8), 120};
    const std::vector<std::uint32_t> pixels = screenshot(display(), window_, panel);
    ASSERT_FALSE(pixels.empty());
    std::size_t bright = 0;
    for (const std::uint32_t p : pixels) {
        const int r = (p >> 16) & 0xFF, g = (p >> 8) & 0xFF, b = p & 0xFF;
        if (r + g + b > 3 * 180) ++bright;
    }
    EXPECT_GT(bright, pixels.size() / 2) << bright << " of " << pixels.size() << " bright";
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
}

// Issue 17, a canvas at the scene's scale: N makes a lathe where the viewport looks, at the size of what
// it shows (a third of its height across), not a 2-unit starter at the origin. The editor prints the
// viewport's target and height (--print-layout), which is what the saved lathe is checked against.
TEST_F(EditorWindowTest, ANewLatheStartsWhereTheViewportLooksAtTheScenesSize) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "crab.sketchform";
    fs::copy_file(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "crab.sketchform", file);
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    std::optional<std::string> scene = editor.waitForLine("scene ", 30s);
    ASSERT_TRUE(scene.has_value()) << editor.stderrText();
    std::this_thread::sleep_for(500ms);
    // Zoom the viewport out (the wheel over it) so the scene's scale differs from the starter's.
    ASSERT_TRUE(moveTo(viewport_.cx(), viewport_.cy()));
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(xdotool(display(), {"click", "5"}));
    std::optional<std::string> latest;
    while (std::optional<std::string> line = editor.waitForLine("scene ", 2s)) latest = line;
    if (latest) scene = latest;
    glm::vec3 target{0.0f};
    float height = 0.0f;
    ASSERT_EQ(
        std::sscanf(scene->c_str(), "scene %f %f %f height %f", &target.x, &target.y, &target.z, &height), 4)
        << *scene;
    ASSERT_GT(height, 0.0f);
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("n"));
    ASSERT_TRUE(editor.waitForLine("selected ", 30s).has_value());
    std::this_thread::sleep_for(300ms);
    keep("new-lathe-at-scene-scale");
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    Result<Document> after = loadProject(file);
    ASSERT_TRUE(after.ok()) << after.error().message;
    const Component& made = after->components().back();
    EXPECT_EQ(made.kind, ComponentKind::Lathe);
    EXPECT_LT(glm::distance(made.transform.translate, target), 1e-3f * std::max(1.0f, height));
    const float width = made.lathe.profile.points.back().x - made.lathe.profile.points.front().x;
    EXPECT_NEAR(width, 0.35f * height, 0.01f * height) << "a third of the view across";
}

// Issue 17, many at once: two balls side by side (and a third behind); the front view (1), a click on the
// left one and a Shift+click on the right one select both, G moves both by the same amount as one undo
// step, and the third stays.
TEST_F(EditorWindowTest, ShiftClickTwoComponentsAndGMovesBoth) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "balls.sketchform";
    {
        Document doc;
        for (const glm::vec3 at : {glm::vec3(-1.2f, 0, 0), glm::vec3(1.2f, 0, 0), glm::vec3(0, 0, -6)}) {
            Component ball;
            ball.name = "Ball";
            ball.kind = ComponentKind::Lathe;
            for (int i = 0; i <= 16; ++i) {
                const float a = 3.14159265f * static_cast<float>(i) / 16.0f;
                ball.lathe.profile.points.push_back({-0.6f * std::cos(a), 0.6f * std::sin(a)});
            }
            ball.lathe.sampleLength = 0.08f;
            ball.transform.translate = at;
            ASSERT_TRUE(doc.add(ball).ok());
        }
        ASSERT_TRUE(saveProject(doc, file).ok());
    }
    Result<Document> before = loadProject(file);
    ASSERT_TRUE(before.ok());
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_TRUE(editor.waitForLine("selected ", 30s).has_value());
    ASSERT_TRUE(moveTo(viewport_.cx(), viewport_.cy()));
    ASSERT_TRUE(key("1"));  // the front view: x runs across the screen
    std::this_thread::sleep_for(700ms);
    // A click on the background first: the first ball is selected at start, and a click that does not
    // change the selection prints nothing.
    ASSERT_TRUE(moveTo(viewport_.x + 20, viewport_.y + 60));
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    ASSERT_TRUE(editor.waitForLine("selected 0 ", 30s).has_value()) << editor.stderrText();
    const int left = viewport_.cx() - viewport_.w / 5, right = viewport_.cx() + viewport_.w / 5;
    ASSERT_TRUE(moveTo(left, viewport_.cy()));
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    const std::optional<std::string> first = editor.waitForLine("selected ", 30s);
    ASSERT_TRUE(first.has_value()) << editor.stderrText();
    ASSERT_TRUE(moveTo(right, viewport_.cy()));
    ASSERT_TRUE(xdotool(display(), {"keydown", "shift"}));
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    ASSERT_TRUE(xdotool(display(), {"keyup", "shift"}));
    const std::optional<std::string> second = editor.waitForLine("selected ", 30s);
    ASSERT_TRUE(second.has_value()) << editor.stderrText();
    ComponentId a = kNoComponent, b = kNoComponent;
    std::istringstream(first->substr(9)) >> a;
    std::istringstream(second->substr(9)) >> b;
    ASSERT_NE(a, kNoComponent);
    ASSERT_NE(b, kNoComponent);
    ASSERT_NE(a, b) << "the two clicks landed on the two balls";
    std::this_thread::sleep_for(500ms);
    keep("two-selected");
    ASSERT_TRUE(key("g"));
    ASSERT_TRUE(moveTo(right + 60, viewport_.cy() - 40));
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(xdotool(display(), {"click", "1"}));
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    Result<Document> after = loadProject(file);
    ASSERT_TRUE(after.ok());
    const glm::vec3 da = after->find(a)->transform.translate - before->find(a)->transform.translate;
    const glm::vec3 db = after->find(b)->transform.translate - before->find(b)->transform.translate;
    EXPECT_GT(glm::length(da), 0.05f) << "G moved the first";
    EXPECT_LT(glm::distance(da, db), 1e-4f) << "and the second by the same";
    for (const Component& c : after->components()) {
        if (c.id == a || c.id == b) continue;
        EXPECT_EQ(c.transform.translate, before->find(c.id)->transform.translate) << "the third stays";
    }
}

// Key bindings live in the config directory and the window obeys them: with save moved to Ctrl+W,
// Ctrl+W saves and Ctrl+S (now unbound) does not.
TEST_F(EditorWindowTest, KeyBindingsFromTheConfigDirectoryAreTheOnesThatWork) {
    const ScratchDir scratch;
    fs::create_directories(scratch.path() / "config" / "sketchform");
    {
        std::ofstream keymap(scratch.path() / "config" / "sketchform" / "keymap.txt");
        keymap << "sketchform-keymap 1\nsave = Ctrl+W\n";
    }
    const fs::path file = scratch.path() / "rebound.sketchform";
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_NO_FATAL_FAILURE(stroke(humpStroke()));
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+s"));
    EXPECT_FALSE(editor.waitForLine("saved ", 3s).has_value()) << "Ctrl+S is no longer Save";
    EXPECT_FALSE(fs::exists(file));
    ASSERT_TRUE(key("ctrl+w"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    EXPECT_TRUE(fs::exists(file));
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
}

// The drawing benchmark's scripted strokes go through the canvas like the mouse's: on a new project, 70
// frames hold two strokes, and each is one edit (the first makes a lathe, the second redraws it).
TEST_F(EditorWindowTest, TheDrawingBenchmarksStrokesAreRealEdits) {
    const ScratchDir scratch;
    Editor editor(display(), scratch.path(),
                  {(scratch.path() / "drawn.sketchform").string(), "--benchmark", "70", "--draw"});
    ASSERT_TRUE(editor.started());
    const std::optional<std::string> report = editor.waitForLine("editor benchmark: ", 120s);
    ASSERT_TRUE(report.has_value()) << editor.stderrText();
    EXPECT_NE(report->find(" 1 components"), std::string::npos) << *report;
    const std::optional<std::string> edits = editor.waitForLine("  0 components failed", 10s);
    ASSERT_TRUE(edits.has_value());
    EXPECT_NE(edits->find("; 2 edits made"), std::string::npos) << *edits;
    EXPECT_EQ(editor.waitForExit(60s), 0) << editor.stderrText();
}

// A new user's first save, from the README: `sketchform` opens an untitled copy of the default scene;
// Ctrl+S asks where to save (the file dialog), a typed path and Enter save there, and the shipped
// default scene is untouched.
TEST_F(EditorWindowTest, TheFirstSaveOfTheDefaultSceneAsksWhereThroughTheFileDialog) {
    const ScratchDir scratch;
    const fs::path shipped = fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "default.sketchform";
    const std::string before = test::readText(shipped);
    const fs::path file = scratch.path() / "mine.sketchform";
    Editor editor(display(), scratch.path(), {});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("n"));  // a new lathe joins the default scene's components
    ASSERT_NO_FATAL_FAILURE(stroke(humpStroke()));
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_NO_FATAL_FAILURE(chooseInDialog(file, "first-save-dialog"));
    const std::optional<std::string> saved = editor.waitForLine("saved ", 30s);
    ASSERT_TRUE(saved.has_value()) << editor.stderrText();
    EXPECT_EQ(fs::path(saved->substr(6)), file);
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    Result<Document> mine = loadProject(file);
    ASSERT_TRUE(mine.ok()) << mine.error().message;
    Result<Document> shippedDoc = loadProject(shipped);
    ASSERT_TRUE(shippedDoc.ok());
    EXPECT_EQ(mine->size(), shippedDoc->size() + 1) << "the default scene plus the new lathe";
    EXPECT_EQ(test::readText(shipped), before) << "the shipped default scene is never written";
}

// File > Export glTF (Ctrl+Shift+E) asks where through the file dialog and writes the animated project's
// whole timeline as one binary glTF, as `sketchform export -o OUT.glb` does.
TEST_F(EditorWindowTest, CtrlShiftEExportsTheTimelineAsGltf) {
    const ScratchDir scratch;
    const fs::path project = scratch.path() / "porpoise.sketchform";
    fs::copy_file(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "porpoise.sketchform", project);
    const fs::path out = scratch.path() / "played.glb";
    Editor editor(display(), scratch.path(), {project.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_TRUE(moveTo(viewport_.cx(), viewport_.cy()));
    ASSERT_TRUE(key("ctrl+shift+e"));
    ASSERT_NO_FATAL_FAILURE(chooseInDialog(out));
    const std::optional<std::string> exported = editor.waitForLine("exported ", 60s);
    ASSERT_TRUE(exported.has_value()) << editor.stderrText();
    EXPECT_EQ(fs::path(exported->substr(9)), out);
    // The dialog closes on the frame after the export, and until then its name field has the keyboard:
    // a Ctrl+Q sent at once (under the sanitizers, while that frame is still drawing) goes to it.
    std::this_thread::sleep_for(500ms);
    keep("gltf-exported");
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();

    const std::string bytes = test::readText(out);
    ASSERT_GE(bytes.size(), 20u);
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_NE(bytes.find("\"animations\":[{\"name\":\"porpoise\""), std::string::npos)
        << "the timeline, animated";
    EXPECT_NE(bytes.find("\"name\":\"Mouth\""), std::string::npos);
}

// Shift+M mirrors the selection: the saved file has a mirror of the drawn lathe, and a stroke on the
// mirror is refused (its curves are its source's), so the file keeps one profile for both.
TEST_F(EditorWindowTest, ShiftMMirrorsTheSelection) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "mirrored.sketchform";
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_NO_FATAL_FAILURE(stroke(humpStroke()));
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("shift+m"));
    ASSERT_NO_FATAL_FAILURE(stroke(humpStroke(0.1f)));  // on the mirror: refused
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    Result<Document> doc = loadProject(file);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    ASSERT_EQ(doc->size(), 2u);
    const Component& source = doc->components()[0];
    const Component& mirror = doc->components()[1];
    EXPECT_EQ(mirror.mirrorOf, source.id);
    EXPECT_EQ(mirror.mirrorAxis, 0);
    EXPECT_EQ(mirror.lathe.profile, source.lathe.profile) << "the refused stroke changed nothing";
}

// The share of magenta pixels (red and blue well above green): the test picture's colour, which nothing
// else on the canvas has.
double magentaFraction(const std::vector<std::uint32_t>& pixels) {
    if (pixels.empty()) return -1.0;
    std::size_t magenta = 0;
    for (std::uint32_t p : pixels) {
        const int r = static_cast<int>((p >> 16) & 0xFF), g = static_cast<int>((p >> 8) & 0xFF),
                  b = static_cast<int>(p & 0xFF);
        magenta += r > g + 70 && b > g + 50 ? 1 : 0;
    }
    return static_cast<double>(magenta) / static_cast<double>(pixels.size());
}

// A w x h picture of one colour.
void writeSolidPng(const fs::path& path, std::uint32_t w, std::uint32_t h, std::array<std::uint8_t, 3> rgb) {
    RgbaImage image;
    image.width = w;
    image.height = h;
    image.pixels.resize(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        image.pixels[i] = rgb[0], image.pixels[i + 1] = rgb[1], image.pixels[i + 2] = rgb[2];
        image.pixels[i + 3] = 255;
    }
    ASSERT_TRUE(writePng(path, image).ok());
}

// Issue 17, reference images: Ctrl+R (File > Reference image) opens the file dialog, the typed picture
// shows under the canvas at half opacity (magenta over the canvas's dark grey), Shift+R hides it, and the
// project saves it relative to itself, hidden.
TEST_F(EditorWindowTest, AReferenceImageChosenInTheFileDialogShowsUnderTheCanvas) {
    referenceShowsAndSaves({});
}

// The same through Vulkan's own presentation (as on a GPU): the picture layer is a window underlay there
// too.
TEST_F(EditorWindowTest, TheSwapchainPathShowsTheReferenceImageToo) {
    referenceShowsAndSaves({"SKETCHFORM_PRESENT=swapchain"});
}

void EditorWindowTest::referenceShowsAndSaves(const std::vector<std::string>& env) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "traced.sketchform";
    const fs::path picture = scratch.path() / "pictures" / "magenta.png";
    fs::create_directories(picture.parent_path());
    ASSERT_NO_FATAL_FAILURE(writeSolidPng(picture, 300, 200, {250, 20, 200}));
    Editor editor(display(), scratch.path(), {file.string()}, env);
    ASSERT_NO_FATAL_FAILURE(start(editor));
    const Rect inner{canvas_.x + 4, canvas_.y + 40, canvas_.w - 8, canvas_.h - 80};
    EXPECT_LT(magentaFraction(screenshot(display(), window_, inner)), 0.001);

    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+r"));
    ASSERT_NO_FATAL_FAILURE(chooseInDialog(picture, "reference-dialog"));
    const std::optional<std::string> loaded = editor.waitForLine("reference lathe ", 30s);
    ASSERT_TRUE(loaded.has_value()) << editor.stderrText();
    EXPECT_EQ(fs::path(loaded->substr(16)), picture);
    std::this_thread::sleep_for(800ms);
    keep("reference-shown");
    // 80% of the canvas's height, 1.5 times as wide: a large part of the canvas shows the picture.
    const double shown = magentaFraction(screenshot(display(), window_, inner));
    EXPECT_GT(shown, 0.15) << "the picture should cover much of the canvas";

    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("shift+r"));
    ASSERT_TRUE(editor.waitForLine("status Hide reference image", 30s).has_value()) << editor.stderrText();
    std::this_thread::sleep_for(500ms);
    EXPECT_LT(magentaFraction(screenshot(display(), window_, inner)), 0.001) << "hidden";

    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    EXPECT_NE(test::readText(file).find(R"("path": "pictures/magenta.png")"), std::string::npos);
    Result<Document> doc = loadProject(file);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    const ReferenceImage& image = doc->references()[ReferenceView::Lathe];
    EXPECT_EQ(image.path, picture);
    EXPECT_FALSE(image.visible);
    EXPECT_FLOAT_EQ(image.opacity, 0.5f);
    EXPECT_GT(image.height, 0.0f);
}

// A project whose picture has gone: the editor says so and opens the project all the same; saving keeps
// the reference (nothing is lost when the picture comes back). A file that is not a picture, chosen in
// the dialog, is refused with a message and changes nothing.
TEST_F(EditorWindowTest, AMissingOrBrokenReferenceImageIsReportedAndLosesNothing) {
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "vase.sketchform";
    fs::copy_file(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "traced_vase.sketchform", file);
    const fs::path notPicture = scratch.path() / "notes.png";
    {
        std::ofstream out(notPicture);
        out << "not a picture";
    }
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    const std::optional<std::string> missing =
        editor.waitForLine("status Reference image (lathe view) not shown", 30s);
    ASSERT_TRUE(missing.has_value()) << editor.stderrText();
    EXPECT_NE(missing->find("traced_vase.png"), std::string::npos) << *missing;

    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+r"));  // the view has one (missing): the window opens, no dialog
    std::this_thread::sleep_for(500ms);
    keep("reference-missing");
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    Result<Document> doc = loadProject(file);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    EXPECT_EQ(doc->references()[ReferenceView::Lathe].path,
              scratch.path() / "references" / "traced_vase.png");

    // A new project: the dialog's choice is not a picture.
    const fs::path fresh = scratch.path() / "fresh.sketchform";
    Editor second(display(), scratch.path(), {fresh.string()});
    ASSERT_NO_FATAL_FAILURE(start(second));
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+r"));
    ASSERT_NO_FATAL_FAILURE(chooseInDialog(notPicture));
    const std::optional<std::string> refused = second.waitForLine("status Could not use the picture", 30s);
    ASSERT_TRUE(refused.has_value()) << second.stderrText();
    EXPECT_NE(refused->find("is not a picture"), std::string::npos) << *refused;
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(second.waitForExit(30s), 0) << "nothing changed, so nothing to ask: " << second.stderrText();
}

// The traced vase example with its picture beside it (references/traced_vase.png), in `folder`.
fs::path copyTracedVase(const fs::path& folder) {
    const fs::path assets = fs::path(SKETCHFORM_SOURCE_DIR) / "assets";
    fs::copy_file(assets / "traced_vase.sketchform", folder / "traced_vase.sketchform");
    fs::create_directories(folder / "references");
    fs::copy_file(assets / "references" / "traced_vase.png", folder / "references" / "traced_vase.png");
    return folder / "traced_vase.sketchform";
}

// The example that traces a picture (assets/traced_vase.sketchform): its pencil drawing shows under the
// canvas (Shift+R takes it away and brings it back), framed with the vase's profile, which lies on the
// drawing's outline, with the onion skins of its keys between them.
TEST_F(EditorWindowTest, TheTracedVaseExampleShowsItsDrawingUnderTheProfile) {
    const ScratchDir scratch;
    const fs::path file = copyTracedVase(scratch.path());
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));  // the picture is read before the first frame
    std::this_thread::sleep_for(500ms);
    const Rect inner{canvas_.x + 4, canvas_.y + 40, canvas_.w - 8, canvas_.h - 80};
    const std::vector<std::uint32_t> shown = screenshot(display(), window_, inner);
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("shift+r"));
    ASSERT_TRUE(editor.waitForLine("status Hide reference image", 30s).has_value()) << editor.stderrText();
    std::this_thread::sleep_for(500ms);
    const std::vector<std::uint32_t> hidden = screenshot(display(), window_, inner);
    // Framed with the picture: much of the canvas is the drawing's paper.
    EXPECT_GT(changedFraction(shown, hidden), 0.25);
    ASSERT_TRUE(key("shift+r"));
    ASSERT_TRUE(editor.waitForLine("status Show reference image", 30s).has_value()) << editor.stderrText();

    // The one component is selected on opening: its profile lies on the drawing's outline.
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("Right"));  // frame 2: between keys, so the onion skins of frames 1 and 12 show
    std::this_thread::sleep_for(800ms);
    keep("traced-vase");
    ASSERT_TRUE(key("ctrl+s"));  // hidden and shown again: two steps to save
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
}

// Adjusting the picture with the mouse (Ctrl+Shift+R): a drag on the canvas moves the traced vase's
// drawing instead of drawing a stroke, as one undo step; Ctrl+Z puts it back.
TEST_F(EditorWindowTest, CtrlShiftRAndADragMoveTheReferenceImage) {
    const ScratchDir scratch;
    const fs::path file = copyTracedVase(scratch.path());
    Result<Document> before = loadProject(file);
    ASSERT_TRUE(before.ok());
    Editor editor(display(), scratch.path(), {file.string()});
    ASSERT_NO_FATAL_FAILURE(start(editor));
    ASSERT_TRUE(moveTo(canvas_.cx(), canvas_.cy()));
    ASSERT_TRUE(key("ctrl+shift+r"));
    ASSERT_TRUE(editor.waitForLine("status Adjusting the reference image", 30s).has_value())
        << editor.stderrText();
    // Right by a fifth of the canvas, in steps (a drag, not a jump).
    std::vector<std::array<int, 2>> drag;
    for (int i = 0; i <= 10; ++i) drag.push_back({canvas_.cx() + i * canvas_.w / 50, canvas_.cy()});
    ASSERT_NO_FATAL_FAILURE(stroke(drag));
    keep("reference-dragged");
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    Result<Document> moved = loadProject(file);
    ASSERT_TRUE(moved.ok()) << moved.error().message;
    const ReferenceImage& was = before->references()[ReferenceView::Lathe];
    const ReferenceImage& now = moved->references()[ReferenceView::Lathe];
    EXPECT_GT(now.centre.x, was.centre.x + 0.2f) << "moved right";
    EXPECT_NEAR(now.centre.y, was.centre.y, 0.05f);
    EXPECT_EQ(now.height, was.height);
    EXPECT_EQ(moved->components().front().lathe.profile, before->components().front().lathe.profile)
        << "the drag drew nothing";

    ASSERT_TRUE(key("ctrl+z"));
    ASSERT_TRUE(key("ctrl+s"));
    ASSERT_TRUE(editor.waitForLine("saved ", 30s).has_value()) << editor.stderrText();
    ASSERT_TRUE(key("ctrl+q"));
    EXPECT_EQ(editor.waitForExit(30s), 0) << editor.stderrText();
    Result<Document> undone = loadProject(file);
    ASSERT_TRUE(undone.ok());
    EXPECT_EQ(undone->references()[ReferenceView::Lathe].centre, was.centre) << "one undo step";
}

}  // namespace
}  // namespace sf
