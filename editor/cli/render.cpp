#include "cli/render.hpp"

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/sequence.hpp"
#include "view/scene_view.hpp"

#include <sketchform/anim/timeline.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/png.hpp>
#include <sketchform/render/render_target.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <thread>

namespace sf::cli {
namespace fs = std::filesystem;
namespace {

// SKETCHFORM_VALIDATION=1: the validation layer; =sync: with its synchronisation validation too.
bool validationRequested() {
    const char* value = std::getenv("SKETCHFORM_VALIDATION");
    return value && (std::string_view(value) == "1" || std::string_view(value) == "sync");
}

bool synchronizationValidationRequested() {
    const char* value = std::getenv("SKETCHFORM_VALIDATION");
    return value && std::string_view(value) == "sync";
}

// Prints the validation messages; true when there were none.
bool reportValidation(const Context& context, std::ostream& err) {
    const ValidationReport report = context.validation();
    for (const std::string& message : report.messages) err << "sketchform: validation " << message << '\n';
    return report.clean();
}

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

// The camera looking from `choice`, framing `bounds` in an image of `aspect`.
Camera makeCamera(const CameraChoice& choice, const Bounds& bounds, float aspect) {
    Camera camera;
    switch (choice.view) {
        case CameraView::Orbit:
            camera.yawDegrees = 0.0f;
            camera.orbit(choice.yawDegrees, 0.0f);
            break;
        case CameraView::Front:
            camera.setView(ViewPreset::Front);
            break;
        case CameraView::Side:
            camera.setView(ViewPreset::Side);
            break;
        case CameraView::Top:
            camera.setView(ViewPreset::Top);
            break;
    }
    camera.frameAll(bounds, aspect);
    if (bounds.empty) return camera;
    // frameAll fits the bounds' sphere, which leaves a flat or long scene small in the picture. Move in
    // until the box's corners span 90% of the view: their projected extent shrinks about as 1 / distance,
    // so a few steps of distance *= extent / 0.9 settle it (stopping short of the box itself).
    const glm::vec2 viewport(aspect * 1000.0f, 1000.0f);
    for (int step = 0; step < 6; ++step) {
        float extent = 0.0f;
        bool behind = false;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p(corner & 1 ? bounds.hi.x : bounds.lo.x, corner & 2 ? bounds.hi.y : bounds.lo.y,
                              corner & 4 ? bounds.hi.z : bounds.lo.z);
            if (glm::dot(p - camera.eye(), camera.forward()) <= camera.nearPlane()) behind = true;
            const glm::vec3 s = camera.project(p, viewport);
            extent = std::max(
                {extent, std::abs(s.x / viewport.x * 2.0f - 1.0f), std::abs(s.y / viewport.y * 2.0f - 1.0f)});
        }
        if (behind || !(extent > 0.0f)) break;
        const float factor = std::clamp(extent / 0.9f, 0.5f, 2.0f);
        if (std::abs(factor - 1.0f) < 0.01f) break;
        Camera moved = camera;
        moved.distance = std::clamp(camera.distance * factor, Camera::kMinDistance, Camera::kMaxDistance);
        camera = moved;
    }
    return camera;
}

void extend(Bounds& into, const Bounds& other) {
    if (other.empty) return;
    if (into.empty) {
        into = other;
        return;
    }
    into.lo = glm::min(into.lo, other.lo);
    into.hi = glm::max(into.hi, other.hi);
}

// ffmpeg reading raw RGBA frames on its standard input and writing a video to `path`.
class VideoPipe {
public:
    static Result<VideoPipe> open(const fs::path& path, const fs::path& partial, std::uint32_t width,
                                  std::uint32_t height, double fps) {
        const std::string ext = lower(path.extension().string());
        const std::string size = std::to_string(width) + "x" + std::to_string(height);
        char rate[32];
        std::snprintf(rate, sizeof rate, "%.6g", fps);
        std::vector<std::string> args = {"ffmpeg",     "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                         "-f",         "rawvideo",     "-pix_fmt",  "rgba",  "-s",       size,
                                         "-framerate", rate,           "-i",        "-"};
        if (ext == ".gif") {
            // One palette for the whole clip, made from its own frames: far better than the fixed one.
            args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"});
        } else {
            // H.264 in yuv420p needs even sizes: pad by one pixel where needed.
            args.insert(args.end(),
                        {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-f", "mp4"});
        }
        args.push_back(partial.string());

        int fds[2];
        if (pipe(fds) != 0) return fail("cannot start ffmpeg: ", std::strerror(errno));
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        const pid_t pid = fork();
        if (pid < 0) {
            close(fds[0]);
            close(fds[1]);
            return fail("cannot start ffmpeg: ", std::strerror(errno));
        }
        if (pid == 0) {
            dup2(fds[0], STDIN_FILENO);
            close(fds[0]);
            close(fds[1]);
            execvp("ffmpeg", argv.data());
            _exit(127);
        }
        close(fds[0]);
        fcntl(fds[1], F_SETFD, FD_CLOEXEC);
        return VideoPipe(pid, fds[1]);
    }

    VideoPipe(VideoPipe&& other) noexcept : pid_(other.pid_), fd_(other.fd_) {
        other.pid_ = -1, other.fd_ = -1;
    }
    VideoPipe& operator=(VideoPipe&&) = delete;
    ~VideoPipe() { (void)finish(); }

    // False when ffmpeg stopped reading (it failed; finish() says how).
    bool write(const RgbaImage& image) {
        const std::uint8_t* data = image.pixels.data();
        std::size_t left = image.pixels.size();
        while (left > 0) {
            const ssize_t n = ::write(fd_, data, left);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            data += n;
            left -= static_cast<std::size_t>(n);
        }
        return true;
    }

    // Closes the pipe and waits: ffmpeg's exit status (127: not installed), or -1 if already finished.
    int finish() {
        if (fd_ >= 0) close(fd_);
        fd_ = -1;
        if (pid_ < 0) return -1;
        int status = 0;
        while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    }

private:
    VideoPipe(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
    pid_t pid_;
    int fd_;
};

bool ffmpegInstalled() {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string_view dirs(path);
    while (!dirs.empty()) {
        const std::size_t colon = dirs.find(':');
        const std::string_view dir = dirs.substr(0, colon);
        if (!dir.empty() && access((std::string(dir) + "/ffmpeg").c_str(), X_OK) == 0) return true;
        if (colon == std::string_view::npos) break;
        dirs.remove_prefix(colon + 1);
    }
    return false;
}

// "5, 17-18, 30": whole frames, ascending, with runs shortened; at most `shown` items, then "...".
std::string frameList(const std::vector<int>& frames, std::size_t shown = 12) {
    std::string text;
    std::size_t items = 0;
    for (std::size_t k = 0; k < frames.size(); ++items) {
        std::size_t end = k;
        while (end + 1 < frames.size() && frames[end + 1] == frames[end] + 1) ++end;
        if (items == shown) {
            text += ", ...";
            break;
        }
        if (!text.empty()) text += ", ";
        text += std::to_string(frames[k]);
        if (end > k) {
            text += '-';  // appended apart: "-" + std::string trips GCC 12's false -Wrestrict (bug 105651)
            text += std::to_string(frames[end]);
        }
        k = end + 1;
    }
    return text;
}

// render --join: the range's PNG frames, already written under options.output, encoded into one video.
int joinFrames(const RenderOptions& options, bool videoOutput, std::ostream& out, std::ostream& err) {
    const std::string ext = lower(options.join.extension().string());
    const std::string name = options.join.string();
    if (ext != ".mp4" && ext != ".gif") {
        err << "sketchform: --join writes a video, .mp4 or .gif; '" << name << "' is neither\n";
        return kExitUsage;
    }
    if (videoOutput) {
        err << "sketchform: --join reads the PNG frames under -o: give the folder (DIR/) or the NAME.png "
               "they were rendered to, not a video\n";
        return kExitUsage;
    }
    std::error_code ec;
    if (fs::equivalent(options.file, options.join, ec)) {
        err << "sketchform: refusing to write '" << name << "': it is the input project\n";
        return kExitUsage;
    }
    if (!ffmpegInstalled()) {
        err << "sketchform: --join needs ffmpeg, which is not installed (apt install ffmpeg)\n";
        return kExitFailure;
    }
    Result<Document> loaded = loadProject(options.file);
    if (!loaded) {
        err << "sketchform: " << loaded.error().message << '\n';
        return kExitFailure;
    }
    const FrameRange range = *options.frames;
    const int widest = std::max(std::abs(range.first), std::abs(range.last));
    auto framePath = [&](int frame) {
        return sequenceFramePath(options.output, options.file, frame, widest, ".png");
    };
    std::vector<int> missing;
    for (long long f = range.first; f <= range.last; ++f) {
        if (!fs::is_regular_file(framePath(static_cast<int>(f)), ec)) missing.push_back(static_cast<int>(f));
    }
    if (!missing.empty()) {
        err << "sketchform: cannot join " << name << ": " << missing.size() << " of the " << range.count()
            << " frames " << range.first << "-" << range.last << " are missing (frames " << frameList(missing)
            << "; the first would be " << framePath(missing.front()).string()
            << "); render them first, --skip-existing makes only the missing ones\n";
        return kExitFailure;
    }
    Result<RgbaImage> first = readPng(framePath(range.first));
    if (!first) {
        err << "sketchform: " << first.error().message << '\n';
        return kExitFailure;
    }
    fs::path partial = options.join;
    partial += ".partial";
    std::signal(SIGPIPE, SIG_IGN);
    Result<VideoPipe> opened = VideoPipe::open(options.join, partial, first->width, first->height,
                                               loaded->timeline().framesPerSecond);
    if (!opened) {
        err << "sketchform: " << opened.error().message << '\n';
        return kExitFailure;
    }
    VideoPipe pipe = std::move(*opened);
    auto abandon = [&](const std::string& message) {
        (void)pipe.finish();
        fs::remove(partial, ec);
        err << "sketchform: cannot join " << name << ": " << message << "; nothing was written\n";
        return kExitFailure;
    };
    bool fed = pipe.write(*first);  // false once ffmpeg stops reading: finish() below says why
    for (long long f = static_cast<long long>(range.first) + 1; fed && f <= range.last; ++f) {
        const int frame = static_cast<int>(f);
        Result<RgbaImage> image = readPng(framePath(frame));
        if (!image) return abandon(image.error().message);
        if (image->width != first->width || image->height != first->height) {
            std::ostringstream message;
            message << "frame " << frame << " is " << image->width << "x" << image->height << ", frame "
                    << range.first << " is " << first->width << "x" << first->height;
            return abandon(message.str());
        }
        fed = pipe.write(*image);
    }
    const int status = pipe.finish();
    if (status != 0 || !fed) {
        std::ostringstream message;
        message << "ffmpeg failed (exit status " << status << ")";
        return abandon(message.str());
    }
    fs::rename(partial, options.join, ec);
    if (ec) {
        fs::remove(partial, ec);
        err << "sketchform: cannot write '" << name << "': " << ec.message() << '\n';
        return kExitFailure;
    }
    out << "joined " << range.count() << " frames (" << range.first << "-" << range.last << ") into " << name
        << " at " << loaded->timeline().framesPerSecond << " frames/s\n";
    return kExitOk;
}

}  // namespace

ContextInfo contextInfo(const std::string& device) {
    ContextInfo info;
    info.validation = validationRequested();
    info.synchronizationValidation = synchronizationValidationRequested();
    info.deviceName = device;
    return info;
}

Result<ChosenRenderer> makeRenderer(Context& context, RegenMode regen, std::ostream& err) {
    const VertexPassChoice choice = regen == RegenMode::Gpu   ? VertexPassChoice::Gpu
                                    : regen == RegenMode::Cpu ? VertexPassChoice::Cpu
                                                              : VertexPassChoice::Auto;
    Result<VertexPassDecision> decision = chooseVertexPass(context, choice);
    if (!decision) return decision.error();
    if (decision->fellBack) err << "sketchform: using " << decision->reason << '\n';
    SceneRendererInfo info;
    info.gpuVertexPass = decision->gpu;
    Result<SceneRenderer> renderer = SceneRenderer::create(context, info);
    if (!renderer) return renderer.error();
    return ChosenRenderer{std::move(*renderer), std::move(*decision)};
}

VertexPass vertexPassOf(const ChosenRenderer& chosen) {
    return chosen.decision.gpu ? VertexPass::Gpu : VertexPass::Cpu;
}

int runListDevices(std::ostream& out, std::ostream& err) {
    Result<std::vector<DeviceInfo>> devices = listDevices();
    if (!devices) {
        err << "sketchform: " << devices.error().message << '\n';
        return kExitFailure;
    }
    Result<Context> chosen = Context::create(contextInfo({}));
    const std::string chosenName = chosen ? chosen->device().name : std::string();
    for (const DeviceInfo& d : *devices) {
        out << (d.name == chosenName ? "* " : "  ") << d.name << " (" << toString(d.kind) << ", Vulkan "
            << d.apiVersionText << ")";
        if (!d.usable) out << ": unusable: " << d.unusableReason;
        out << '\n';
    }
    if (!chosen) {
        err << "sketchform: " << chosen.error().message << '\n';
        return kExitFailure;
    }
    out << "* marks the device sketchform render uses (force another with --device NAME or "
           "SKETCHFORM_DEVICE)\n";
    return kExitOk;
}

int runRender(const RenderOptions& options, std::ostream& out, std::ostream& err) {
    // The output first: a wrong name is a usage error, found before any work.
    const std::string ext = lower(options.output.extension().string());
    const std::string text = options.output.string();
    std::error_code ec;
    // A folder or a video is a sequence: --frames A-B, or without it the whole timeline (known once the
    // project is loaded). A still is .png, and --frame N is always a still.
    const bool folderName = text.ends_with('/') || fs::is_directory(options.output, ec);
    const bool videoName = !folderName && (ext == ".mp4" || ext == ".gif");
    if (options.frame && !options.frames && (folderName || videoName)) {
        err << "sketchform: --frame N draws one picture, written as .png; for "
            << (videoName ? "a video" : "a folder")
            << " give --frames A-B, or neither for the whole timeline: sketchform render FILE -o " << text
            << '\n';
        return kExitUsage;
    }
    const bool wholeTimeline = !options.frames && !options.frame && (folderName || videoName);
    const bool sequence = options.frames || wholeTimeline;
    const bool toFolder = sequence && folderName;
    const bool video = sequence && videoName;
    if (!toFolder && !video && ext != ".png") {
        err << "sketchform: render writes .png files, a folder (ending in '/'), .mp4 or .gif; '" << text
            << "' is none of these\n";
        return kExitUsage;
    }
    if (video && (options.chunk || options.skipExisting)) {
        err << "sketchform: a video is one file, so it cannot be made in parts: render the frames to a "
               "folder (-o DIR/ --frames A-B --chunk I/N), then join them: sketchform render FILE --frames "
               "A-B -o DIR/ --join "
            << text << '\n';
        return kExitUsage;
    }
    if (!options.join.empty()) return joinFrames(options, videoName, out, err);
    if (video && !ffmpegInstalled()) {
        err << "sketchform: writing " << ext.substr(1)
            << " needs ffmpeg, which is not installed (apt install "
            << "ffmpeg); or write PNG frames with -o FOLDER/\n";
        return kExitFailure;
    }

    Result<Document> loaded = loadProject(options.file);
    if (!loaded) {
        err << "sketchform: " << loaded.error().message << '\n';
        return kExitFailure;
    }
    const Document& doc = *loaded;
    // The frames of a sequence: --frames A-B, or the timeline's.
    std::optional<FrameRange> range = options.frames;
    if (wholeTimeline) range = FrameRange{doc.timeline().startFrame, doc.timeline().endFrame};
    const int widest = range ? std::max(std::abs(range->first), std::abs(range->last)) : 0;
    // A sequence's frames to draw now: its --chunk, less the frames whose file exists (--skip-existing;
    // a PNG is complete once it has its name, writePng renames it into place whole).
    std::vector<int> todo;
    std::size_t skipped = 0;
    if (range) {
        SequencePlan plan = planSequence(options.output, options.file, *range, options.chunk,
                                         options.skipExisting && !video, ".png");
        skipped = plan.skipped;
        if (plan.todo.empty()) {
            out << "wrote no frames: all " << plan.skipped << (plan.skipped == 1 ? " frame" : " frames")
                << " of " << plan.part.first << "-" << plan.part.last << " already exist\n";
            return kExitOk;
        }
        todo = std::move(plan.todo);
    }

    Result<Context> context = Context::create(contextInfo(options.device));
    if (!context) {
        err << "sketchform: " << context.error().message << '\n';
        return kExitFailure;
    }
    Result<RenderTarget> target =
        RenderTarget::create(*context, {options.width, options.height, options.samples});
    if (!target) {
        err << "sketchform: " << target.error().message << '\n';
        return kExitFailure;
    }
    Result<ChosenRenderer> chosen = makeRenderer(*context, options.regen, err);
    if (!chosen) {
        err << "sketchform: " << chosen.error().message << '\n';
        return kExitFailure;
    }
    SceneRenderer* renderer = &chosen->renderer;

    // The frames the camera frames (the saved scene, one frame, or the whole range, chunk or not) and
    // the frames drawn (the same, or the chunk's frames still to make).
    std::vector<std::optional<float>> frames;
    std::vector<std::optional<float>> drawn;
    if (range) {
        for (long long f = range->first; f <= range->last; ++f) frames.emplace_back(static_cast<float>(f));
        for (const int f : todo) drawn.emplace_back(static_cast<float>(f));
    } else {
        frames.push_back(options.frame);
        drawn = frames;
    }

    int code = kExitOk;
    std::set<std::string> reported;  // each failure once, not once per frame
    auto note = [&](const std::string& message, ProgressBar* bar) {
        if (!reported.insert(message).second) return;
        if (bar) bar->finish();
        err << "sketchform: skipped " << message << '\n';
        code = kExitFailure;
    };
    const unsigned threads = options.threads ? static_cast<unsigned>(*options.threads)
                                             : std::max(1u, std::thread::hardware_concurrency());
    // The saved scene, as export writes it without --frame: the components' own inputs, animation
    // ignored. With frames, the Evaluator poses the document itself (inputs, transforms, colours).
    Document still;
    if (!range && !options.frame) {
        std::vector<Component> components = doc.components();
        for (Component& c : components) c.track = {};
        Result<Document> copy = Document::fromComponents(std::move(components), doc.timeline());
        if (!copy) {
            err << "sketchform: " << copy.error().message << '\n';
            return kExitFailure;
        }
        still = std::move(*copy);
    }
    const Document& scene = range || options.frame ? doc : still;
    const glm::vec2 viewport(static_cast<float>(options.width), static_cast<float>(options.height));
    // A frame at full detail, then (for drawing, with --detail screen or preview) at the level chosen from
    // that evaluation's sizes and errors. The chooser is made afresh for every frame, without the
    // hysteresis of the frames before, so a frame's picture depends on that frame alone (as --chunk
    // needs).
    auto evaluateFrame = [&](const std::optional<float>& frame, Evaluator& eval, ProgressBar* bar,
                             const Camera* camera) {
        eval.evaluate(scene, frame.value_or(0.0f), threads);
        if (camera && options.detail == DetailMode::Screen) {
            ScreenDetail screen;
            eval.evaluate(scene, frame.value_or(0.0f), threads,
                          screen.choose(scene, eval, *camera, viewport, DetailFrame{}));
        } else if (camera && options.detail == DetailMode::Preview) {
            PreviewDetail preview;
            preview.frameFinished(preview.settings().frameBudgetMs * 2.0f);  // the first pressure level
            eval.evaluate(scene, frame.value_or(0.0f), threads,
                          preview.choose(scene, eval, *camera, viewport, DetailFrame{}));
        }
        for (const Component& c : scene.components()) {
            if (const std::string* e = eval.error(c.id)) note(c.name + ": " + *e, bar);
        }
    };

    // Framing: the union of the bounds at up to nine frames spread over the range.
    Bounds bounds;
    {
        Evaluator probe;
        const std::size_t n = frames.size();
        const std::size_t samples = std::min<std::size_t>(n, 9);
        for (std::size_t k = 0; k < samples; ++k) {
            const std::size_t index = samples == 1 ? 0 : k * (n - 1) / (samples - 1);
            evaluateFrame(frames[index], probe, nullptr, nullptr);
            extend(bounds, worldBounds(drawItems(scene, probe)));
        }
    }
    const Camera camera = makeCamera(options.camera, bounds,
                                     static_cast<float>(options.width) / static_cast<float>(options.height));

    if (toFolder && text.ends_with('/')) {
        fs::create_directories(options.output, ec);
        if (ec) {
            err << "sketchform: cannot create the folder '" << text << "': " << ec.message() << '\n';
            return kExitFailure;
        }
    }
    fs::path partial = options.output;
    partial += ".partial";
    std::optional<VideoPipe> pipe;
    if (video) {
        // ffmpeg writes beside the target and the file is renamed when it succeeds, so a failed or
        // interrupted encode never leaves a truncated video under the real name.
        Result<VideoPipe> opened = VideoPipe::open(options.output, partial, options.width, options.height,
                                                   doc.timeline().framesPerSecond);
        if (!opened) {
            err << "sketchform: " << opened.error().message << '\n';
            return kExitFailure;
        }
        pipe.emplace(std::move(*opened));
    }
    // ffmpeg may stop reading (a bad path, a full disk): see the write's result, not a SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);

    Evaluator eval;
    eval.setVertexPass(vertexPassOf(*chosen));
    std::size_t written = 0;
    std::size_t components = 0;
    std::uint64_t triangles = 0;  // of the last frame drawn
    {
        ProgressBar bar(err, options.progress, "render", drawn.size());
        for (std::size_t k = 0; k < drawn.size(); ++k) {
            evaluateFrame(drawn[k], eval, &bar, &camera);
            // A component in error at this frame is left out ("skipped"), not drawn with the last good
            // mesh of an earlier frame: a frame's picture must not depend on the frames drawn before it
            // (--chunk, --skip-existing).
            std::vector<DrawItem> items = drawItems(scene, eval);
            std::erase_if(items, [&](const DrawItem& item) { return eval.error(item.id) != nullptr; });
            // Nor through the static layer: it draws its components before the others, so where two
            // surfaces meet at exactly equal depth the winner would depend on the frames before.
            ViewOptions view;
            view.staticLayer = StaticLayer::Off;
            Result<RenderStats> stats = renderer->render(*target, camera, items, view);
            if (!stats) {
                bar.finish();
                err << "sketchform: " << stats.error().message << '\n';
                return kExitFailure;
            }
            components = stats->draws;
            triangles = stats->triangles;
            Result<RgbaImage> image = target->readback();
            if (!image) {
                bar.finish();
                err << "sketchform: " << image.error().message << '\n';
                return kExitFailure;
            }
            if (pipe) {
                if (!pipe->write(*image)) break;  // ffmpeg failed: finish() below says so
            } else {
                const fs::path path = range ? sequenceFramePath(options.output, options.file,
                                                                static_cast<int>(*drawn[k]), widest, ".png")
                                            : options.output;
                if (fs::equivalent(options.file, path, ec)) {
                    err << "sketchform: refusing to write '" << path.string()
                        << "': it is the input project\n";
                    return kExitUsage;
                }
                if (Result<void> ok = writePng(path, *image); !ok) {
                    bar.finish();
                    err << "sketchform: " << ok.error().message << " (" << written
                        << " earlier frames were written)\n";
                    return kExitFailure;
                }
            }
            ++written;
            bar.update(written);
        }
    }
    if (pipe) {
        const int status = pipe->finish();
        if (status != 0 || written != drawn.size()) {
            fs::remove(partial, ec);
            err << "sketchform: ffmpeg failed to write '" << text << "' (exit status " << status
                << "); nothing was written\n";
            return kExitFailure;
        }
        fs::rename(partial, options.output, ec);
        if (ec) {
            fs::remove(partial, ec);
            err << "sketchform: cannot write '" << text << "': " << ec.message() << '\n';
            return kExitFailure;
        }
    }
    if (!reportValidation(*context, err)) code = kExitFailure;

    out << "wrote ";
    if (range && !video) {
        out << written << (written == 1 ? " frame: " : " frames: ")
            << sequenceFramePath(options.output, options.file, todo.front(), widest, ".png").string();
        if (written > 1)
            out << " to "
                << sequenceFramePath(options.output, options.file, todo.back(), widest, ".png").string();
        if (options.chunk) out << " (part " << options.chunk->index << " of " << options.chunk->count << ")";
        if (skipped > 0) out << " (" << skipped << " already there)";
    } else {
        out << text;
        if (video) out << " (" << written << " frames at " << doc.timeline().framesPerSecond << " frames/s)";
    }
    out << ": " << options.width << "x" << options.height << ", " << components
        << (components == 1 ? " component" : " components") << " (" << triangles << " triangles"
        << (options.detail == DetailMode::Screen    ? " at screen detail"
            : options.detail == DetailMode::Preview ? " at preview detail"
                                                    : "")
        << ") drawn on " << context->device().name
        << (chosen->decision.gpu ? ", vertices by the GPU vertex pass" : "") << '\n';
    return code;
}

}  // namespace sf::cli
