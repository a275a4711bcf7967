#include "cli/bench.hpp"

#include "cli/args.hpp"
#include "cli/plot.hpp"
#include "cli/progress.hpp"
#include "cli/render.hpp"
#include "view/scene_view.hpp"

#include <sketchform/anim/timeline.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/detail.hpp>
#include <sketchform/render/render_target.hpp>

// rapidjson in a namespace of its own: sf_io compiles rapidjson with RAPIDJSON_ASSERT defined to throw
// (io/project.cpp), and the same inline templates compiled here with the default assert() would be an
// ODR violation that the linker resolves by picking one copy for both.
#define RAPIDJSON_NAMESPACE sketchform_cli_rapidjson
#define RAPIDJSON_NAMESPACE_BEGIN namespace sketchform_cli_rapidjson {
#define RAPIDJSON_NAMESPACE_END }
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace sf::cli {
namespace {

struct Summary {
    double min = 0, median = 0, max = 0, mean = 0;
};

// The median of an even count is the mean of the middle two, as benchmark tools report it.
template <class T>
Summary summarize(std::vector<T> values) {
    Summary s;
    if (values.empty()) return s;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    s.min = static_cast<double>(values.front());
    s.max = static_cast<double>(values.back());
    s.median = n % 2 ? static_cast<double>(values[n / 2])
                     : (static_cast<double>(values[n / 2 - 1]) + static_cast<double>(values[n / 2])) / 2.0;
    s.mean = std::accumulate(values.begin(), values.end(), 0.0,
                             [](double a, T v) { return a + static_cast<double>(v); }) /
             static_cast<double>(n);
    return s;
}

double peakMemoryMiB() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

}  // namespace

int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err) {
    // --plot, --csv and --save each need a file of their own.
    {
        const std::filesystem::path* outputs[] = {&options.plot, &options.csv, &options.save};
        for (std::size_t a = 0; a < 3; ++a) {
            for (std::size_t b = a + 1; b < 3; ++b) {
                if (!outputs[a]->empty() && *outputs[a] == *outputs[b]) {
                    err << "sketchform: '" << outputs[a]->string()
                        << "' is given to two of --plot, --csv and --save: each writes a file of its own\n";
                    return kExitUsage;
                }
            }
        }
    }
    // --plot and --csv are written after the run: a path that cannot be written is said before it.
    for (const std::filesystem::path* path : {&options.plot, &options.csv}) {
        if (path->empty()) continue;
        std::error_code ec;
        if (!options.synthetic && std::filesystem::equivalent(options.file, *path, ec)) {
            err << "sketchform: refusing to write '" << path->string()
                << "': it is the project benchmarked\n";
            return kExitUsage;
        }
        const std::filesystem::path folder = path->parent_path().empty() ? "." : path->parent_path();
        if (!std::filesystem::is_directory(folder, ec) || std::filesystem::is_directory(*path, ec)) {
            err << "sketchform: cannot write '" << path->string() << "': "
                << (std::filesystem::is_directory(*path, ec) ? "it is a folder" : "its folder does not exist")
                << '\n';
            return kExitFailure;
        }
    }
    Document doc;
    std::string scene;
    if (options.synthetic) {
        SyntheticSceneInfo info;
        info.components = *options.synthetic;
        info.profilePoints = options.rings.value_or(info.profilePoints);
        info.pointsPerRing = options.points.value_or(info.pointsPerRing);
        info.animated = options.animated.value_or(-1);
        doc = syntheticScene(info);
        scene = "synthetic: " + std::to_string(info.components) + " lathes of " +
                std::to_string(info.profilePoints) + " x " + std::to_string(info.pointsPerRing) + ", ";
        scene +=
            options.animated ? std::to_string(*options.animated) + " animated" : std::string("all animated");
    } else {
        Result<Document> loaded = loadProject(options.file);
        if (!loaded) {
            err << "sketchform: " << loaded.error().message << '\n';
            return kExitFailure;
        }
        doc = std::move(*loaded);
        scene = options.file.string();
    }
    if (options.subdivide) {
        setSubdivisionEverywhere(doc, *options.subdivide);
        scene += ", subdivision level " + std::to_string(*options.subdivide);
    }
    if (!options.save.empty()) {
        std::error_code ec;
        if (!options.synthetic && std::filesystem::equivalent(options.file, options.save, ec)) {
            err << "sketchform: refusing to write '" << options.save.string()
                << "': it is the project benchmarked\n";
            return kExitUsage;
        }
        if (Result<void> saved = saveProject(doc, options.save); !saved) {
            err << "sketchform: " << saved.error().message << '\n';
            return kExitFailure;
        }
    }
    const Timeline timeline = doc.timeline();
    const auto span = static_cast<std::size_t>(frameCount(timeline));
    const auto frames = static_cast<std::size_t>(
        options.frames.value_or(static_cast<int>(std::min<std::size_t>(span, kMaxBenchFrames))));
    const unsigned threads = options.threads ? static_cast<unsigned>(*options.threads)
                                             : std::max(1u, std::thread::hardware_concurrency());

    // The renderer, when asked for: created and warmed up (first frame drawn) outside the measurement.
    // It comes first: its vertex pass decides what the Evaluator makes.
    Evaluator evaluator;
    std::optional<Context> context;
    std::optional<RenderTarget> target;
    std::optional<SceneRenderer> renderer;
    VertexPassDecision vertexPass;
    Camera camera;
    if (options.render) {
        Result<Context> c = Context::create(contextInfo(options.device));
        if (!c) {
            err << "sketchform: " << c.error().message << '\n';
            return kExitFailure;
        }
        context.emplace(std::move(*c));
        Result<RenderTarget> t =
            RenderTarget::create(*context, {options.width, options.height, options.samples});
        if (!t) {
            err << "sketchform: " << t.error().message << '\n';
            return kExitFailure;
        }
        target.emplace(std::move(*t));
        Result<ChosenRenderer> r = makeRenderer(*context, options.regen, err);
        if (!r) {
            err << "sketchform: " << r.error().message << '\n';
            return kExitFailure;
        }
        evaluator.setVertexPass(vertexPassOf(*r));
        vertexPass = std::move(r->decision);
        renderer.emplace(std::move(r->renderer));
    }
    const DetailMode mode = options.render ? options.detail : DetailMode::Full;
    const glm::vec2 viewport(static_cast<float>(options.width), static_cast<float>(options.height));
    // --detail preview: the editor's playback rule (render/detail.hpp). Before each frame, every
    // component gets a level from its size on screen and the pressure of the frames before. --detail
    // screen: the coarsest level within half a pixel of full detail (ScreenDetail), with no pressure.
    // Both defer a component outside the view (not regenerated until it comes into view), and take
    // sizes and errors from the last frame's meshes.
    PreviewDetail preview;
    ScreenDetail screen;
    std::span<const DetailLevel> detail;
    auto chooseDetailLevels = [&] {
        if (mode == DetailMode::Preview)
            detail = preview.choose(doc, evaluator, camera, viewport, DetailFrame{});
        if (mode == DetailMode::Screen)
            detail = screen.choose(doc, evaluator, camera, viewport, DetailFrame{});
    };
    FrameStats first = evaluator.evaluate(doc, static_cast<float>(timeline.startFrame), threads);
    ViewOptions view;
    view.staticLayer = options.staticLayer ? StaticLayer::Auto : StaticLayer::Off;
    if (renderer) {
        camera.frameAll(worldBounds(drawItems(doc, evaluator)),
                        static_cast<float>(options.width) / static_cast<float>(options.height));
        // The warm-up frame at the level the frames will be drawn at (its full-detail evaluation gave
        // the sizes and errors to choose from), so its upload is not the full scene's.
        if (mode != DetailMode::Full) {
            chooseDetailLevels();
            const FrameStats again =
                evaluator.evaluate(doc, static_cast<float>(timeline.startFrame), threads, detail);
            first.seconds += again.seconds;
            first.failed = again.failed;
        }
        const std::vector<DrawItem> items = drawItems(doc, evaluator);
        if (Result<RenderStats> warm = renderer->render(*target, camera, items, view); !warm) {
            err << "sketchform: " << warm.error().message << '\n';
            return kExitFailure;
        }
        context->waitIdle();
        (void)renderer->takeDispatchTimes();  // the warm-up frame's
    }
    std::vector<double> totalMs, dispatchMs, detailMs;
    std::vector<std::uint64_t> uploaded, ringBytes, triangles, fromLayer;

    BenchRows rows;  // --plot, --csv: the per-frame figures (evaluate and generate ms, counts)
    std::vector<double>& milliseconds = rows.evaluateMs;
    std::vector<double>& generateMs = rows.generateMs;
    std::vector<double>& renderMs = rows.renderMs;
    std::vector<std::size_t>& regenerated = rows.regenerated;
    std::vector<std::size_t>& vertices = rows.vertices;
    milliseconds.reserve(frames);
    regenerated.reserve(frames);
    vertices.reserve(frames);
    std::size_t failedFrames = 0, maxFailed = first.failed;
    double totalSeconds = 0.0;
    std::size_t totalVertices = 0;
    {
        ProgressBar bar(err, options.progress, "bench", frames);
        for (std::size_t k = 1; k <= frames; ++k) {
            const auto frame = static_cast<float>(timeline.startFrame + static_cast<long long>(k % span));
            // Choosing the levels (screen detail measures each changed component's errors) is part of
            // the frame's evaluation time.
            camera.yawDegrees += options.orbitDegrees;
            const auto chooseStart = std::chrono::steady_clock::now();
            chooseDetailLevels();
            const double chooseSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - chooseStart).count();
            FrameStats stats = evaluator.evaluate(doc, frame, threads, detail);
            stats.seconds += chooseSeconds;
            detailMs.push_back(chooseSeconds * 1e3);
            if (renderer) {
                const auto start = std::chrono::steady_clock::now();
                Result<RenderStats> drawn =
                    renderer->render(*target, camera, drawItems(doc, evaluator), view);
                if (drawn && options.readback) {
                    if (Result<RgbaImage> image = target->readback(); !image) drawn = image.error();
                }
                if (!drawn) {
                    bar.finish();
                    err << "sketchform: frame " << frame << ": " << drawn.error().message << '\n';
                    return kExitFailure;
                }
                const double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                        .count();
                renderMs.push_back(ms);
                totalMs.push_back(ms + stats.seconds * 1e3);
                uploaded.push_back(drawn->bytesUploaded);
                ringBytes.push_back(drawn->ringBytesUploaded);
                triangles.push_back(drawn->triangles);
                fromLayer.push_back(drawn->fromLayer);
                for (const double t : renderer->takeDispatchTimes()) dispatchMs.push_back(t);
                if (mode == DetailMode::Preview) preview.frameFinished(static_cast<float>(totalMs.back()));
            }
            rows.frames.push_back(frame);
            milliseconds.push_back(stats.seconds * 1e3);
            generateMs.push_back(stats.generateSeconds * 1e3);
            regenerated.push_back(stats.regenerated);
            vertices.push_back(stats.verticesGenerated);
            totalSeconds += stats.seconds;
            totalVertices += stats.verticesGenerated;
            if (stats.failed > 0) ++failedFrames;
            maxFailed = std::max(maxFailed, stats.failed);
            bar.update(k);
        }
    }
    bool validationClean = true;
    if (context) {
        context->waitIdle();
        for (const double t : renderer->takeDispatchTimes()) dispatchMs.push_back(t);
        validationClean = context->validation().clean();
        for (const std::string& message : context->validation().messages) {
            err << "sketchform: validation " << message << '\n';
        }
    }
    const Summary drawTime = summarize(renderMs);
    const Summary frameTime = summarize(totalMs);
    const Summary upload = summarize(uploaded);
    const Summary dispatch = summarize(dispatchMs);
    const Summary time = summarize(milliseconds);
    const Summary generateTime = summarize(generateMs);
    const Summary regen = summarize(regenerated);
    const Summary verts = summarize(vertices);
    const double verticesPerSecond =
        totalSeconds > 0.0 ? static_cast<double>(totalVertices) / totalSeconds : 0.0;
    const double memory = peakMemoryMiB();
    const MemoryUse caches = evaluator.memoryUse();
    const auto perVertex = [&](std::size_t bytes) {
        return caches.vertices > 0 ? static_cast<double>(bytes) / static_cast<double>(caches.vertices) : 0.0;
    };

    if (options.json) {
        sketchform_cli_rapidjson::StringBuffer buffer;
        sketchform_cli_rapidjson::Writer<sketchform_cli_rapidjson::StringBuffer> json(buffer);
        json.StartObject();
        json.Key("scene");
        json.String(scene.c_str(), static_cast<sketchform_cli_rapidjson::SizeType>(scene.size()));
        json.Key("components");
        json.Uint64(doc.size());
        json.Key("frames");
        json.Uint64(frames);
        json.Key("threads");
        json.Uint(threads);
        json.Key("first_frame_ms");
        json.Double(first.seconds * 1e3);
        json.Key("min_ms");
        json.Double(time.min);
        json.Key("median_ms");
        json.Double(time.median);
        json.Key("max_ms");
        json.Double(time.max);
        json.Key("mean_ms");
        json.Double(time.mean);
        // Of the frame time, the generators' (with --regen gpu, the ring pass and faces only).
        json.Key("generate_median_ms");
        json.Double(generateTime.median);
        json.Key("regenerated_min");
        json.Double(regen.min);
        json.Key("regenerated_median");
        json.Double(regen.median);
        json.Key("regenerated_max");
        json.Double(regen.max);
        json.Key("vertices_per_frame_median");
        json.Double(verts.median);
        json.Key("vertices_per_second");
        json.Double(verticesPerSecond);
        json.Key("failed_max");
        json.Uint64(maxFailed);
        if (renderer) {
            const std::string device = context->device().name;
            json.Key("device");
            json.String(device.c_str(), static_cast<sketchform_cli_rapidjson::SizeType>(device.size()));
            json.Key("width");
            json.Uint(options.width);
            json.Key("height");
            json.Uint(options.height);
            json.Key("readback");
            json.Bool(options.readback);
            json.Key("render_min_ms");
            json.Double(drawTime.min);
            json.Key("render_median_ms");
            json.Double(drawTime.median);
            json.Key("render_max_ms");
            json.Double(drawTime.max);
            json.Key("frame_median_ms");
            json.Double(frameTime.median);
            json.Key("uploaded_bytes_median");
            json.Double(upload.median);
            json.Key("triangles_median");
            json.Double(summarize(triangles).median);
            json.Key("from_layer_median");  // components not drawn: the static layer held them
            json.Double(summarize(fromLayer).median);
            json.Key("static_layer");
            json.String(options.staticLayer ? "auto" : "off");
            json.Key("orbit_degrees");
            json.Double(options.orbitDegrees);
            json.Key("detail_median_ms");  // of the frame time: choosing the levels
            json.Double(summarize(detailMs).median);
            json.Key("detail");
            json.String(mode == DetailMode::Screen    ? "screen"
                        : mode == DetailMode::Preview ? "preview"
                                                      : "full");
            json.Key("samples");
            json.Uint(options.samples);
            json.Key("vertex_pass");
            json.String(vertexPass.gpu ? "gpu" : "cpu");
            json.Key("vertex_pass_reason");
            json.String(vertexPass.reason.c_str(),
                        static_cast<sketchform_cli_rapidjson::SizeType>(vertexPass.reason.size()));
            json.Key("ring_bytes_median");
            json.Double(summarize(ringBytes).median);
            // GPU time of the vertex pass's dispatches (timestamps), per frame that dispatched; null
            // on the CPU path or a queue without timestamps.
            json.Key("dispatch_frames");
            json.Uint64(dispatchMs.size());
            json.Key("dispatch_median_ms");
            if (dispatchMs.empty()) {
                json.Null();
            } else {
                json.Double(dispatch.median);
            }
        }
        json.Key("peak_memory_mib");
        json.Double(memory);
        // The Evaluator's caches after the run (MemoryUse), in bytes and per cached vertex.
        json.Key("cache_vertices");
        json.Uint64(caches.vertices);
        json.Key("cache_bytes");
        json.Uint64(caches.total());
        json.Key("cache_bytes_per_vertex");
        json.Double(perVertex(caches.total()));
        json.Key("cache_bytes_per_vertex_parts");
        json.StartObject();
        for (const auto& [name, bytes] :
             {std::pair{"vertex_streams", caches.vertexStreams}, std::pair{"topology", caches.topology},
              std::pair{"rings", caches.rings}, std::pair{"subdivision", caches.subdivision},
              std::pair{"inputs", caches.inputs}, std::pair{"entries", caches.entries}}) {
            json.Key(name);
            json.Double(perVertex(bytes));
        }
        json.EndObject();
        json.EndObject();
        out << buffer.GetString() << '\n';
    } else {
        out << "bench: " << scene << "; " << doc.size() << " components, " << frames << " frames from frame "
            << timeline.startFrame + (span > 1 ? 1 : 0) << ", " << threads
            << (threads == 1 ? " thread" : " threads") << '\n';
        out << "first frame: " << first.regenerated << " generated in " << fixed(first.seconds * 1e3, 3)
            << " ms (" << first.verticesGenerated << " vertices)\n";
        out << "frame time: min " << fixed(time.min, 3) << " ms, median " << fixed(time.median, 3)
            << " ms, max " << fixed(time.max, 3) << " ms, mean " << fixed(time.mean, 3) << " ms";
        if (time.median > 0.0) out << " (" << fixed(1e3 / time.median, 1) << " frames/s at the median)";
        out << '\n';
        out << "of which generating: median " << fixed(generateTime.median, 3) << " ms"
            << (vertexPass.gpu ? " (the ring pass and faces; the vertices are the GPU's)" : "") << '\n';
        out << "regenerated per frame: min " << regen.min << ", median " << regen.median << ", max "
            << regen.max << " of " << doc.size() << '\n';
        out << "vertices: " << fixed(verts.median, 0) << " per frame (median), "
            << fixed(verticesPerSecond / 1e6, 1) << " M per second\n";
        if (renderer) {
            out << "render (" << options.width << "x" << options.height
                << (options.readback ? ", with readback" : "") << ", " << context->device().name << "): min "
                << fixed(drawTime.min, 3) << " ms, median " << fixed(drawTime.median, 3) << " ms, max "
                << fixed(drawTime.max, 3) << " ms; uploaded " << fixed(upload.median / 1024.0, 1)
                << " KiB per frame (median)\n";
            out << "vertex pass: " << vertexPass.reason;
            if (!dispatchMs.empty()) {
                out << "; dispatches: median " << fixed(dispatch.median, 3) << " ms of GPU time per frame, "
                    << fixed(summarize(ringBytes).median / 1024.0, 1) << " KiB of rings uploaded";
            }
            out << '\n';
            out << "triangles drawn per frame: " << fixed(summarize(triangles).median, 0) << " (median)"
                << (mode == DetailMode::Screen    ? ", screen detail (within half a pixel of full)"
                    : mode == DetailMode::Preview ? ", preview level of detail (16 ms budget)"
                                                  : ", full detail")
                << ", " << options.samples << (options.samples == 1 ? " sample" : " samples") << " a pixel\n";
            if (const double layered = summarize(fromLayer).median; layered > 0.0) {
                out << "components from the static layer per frame: " << fixed(layered, 0)
                    << " (median; drawn once while the camera rests, see --static-layer)\n";
            }
            out << "frame (evaluate + render): median " << fixed(frameTime.median, 3) << " ms";
            if (frameTime.median > 0.0) out << " (" << fixed(1e3 / frameTime.median, 1) << " frames/s)";
            out << '\n';
        }
        out << "peak memory: " << fixed(memory, 1) << " MiB; caches "
            << fixed(static_cast<double>(caches.total()) / 1048576.0, 1) << " MiB for " << caches.vertices
            << " vertices: " << fixed(perVertex(caches.total()), 1) << " bytes per vertex (vertex streams "
            << fixed(perVertex(caches.vertexStreams), 1) << ", topology "
            << fixed(perVertex(caches.topology), 2) << ", rings " << fixed(perVertex(caches.rings), 2)
            << ", subdivision " << fixed(perVertex(caches.subdivision), 2) << ", inputs "
            << fixed(perVertex(caches.inputs), 2) << ", records " << fixed(perVertex(caches.entries), 2)
            << ")\n";
    }
    // --csv and --plot, written whole (atomically) once the run is over.
    int written = kExitOk;
    auto writeOut = [&](const std::filesystem::path& path, const Result<std::string>& text) {
        if (path.empty()) return;
        Result<void> ok = text ? writeFileAtomically(path, *text) : Result<void>(text.error());
        if (!ok) {
            err << "sketchform: cannot write " << path.string() << ": " << ok.error().message << '\n';
            written = kExitFailure;
        }
    };
    writeOut(options.csv, benchCsv(rows));
    if (!options.plot.empty()) {
        std::string title = "sketchform bench: " + scene + "; " + std::to_string(threads) +
                            (threads == 1 ? " thread" : " threads");
        if (renderer)
            title += "; render " + std::to_string(options.width) + "x" + std::to_string(options.height);
        writeOut(options.plot, benchPlotSvg(rows, title));
    }
    if (!validationClean || written != kExitOk) return kExitFailure;
    if (maxFailed > 0) {
        err << "sketchform: components failed to generate (" << maxFailed << " at worst, in "
            << failedFrames + (first.failed > 0 ? 1 : 0)
            << " frames); run 'sketchform info' on the file for their errors\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace sf::cli
