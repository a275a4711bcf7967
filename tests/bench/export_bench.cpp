// glTF export of the animated examples (issue 11: the crab's whole timeline in under 1 s; file size and
// time for each; memory that does not grow with frames x vertices). Each iteration is a whole
// `sketchform export FILE -o OUT.glb`: load excluded, evaluation of every frame, fitting, writing the file.
// Run: build/release/tests/bench/export_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/io/gltf.hpp>
#include <sketchform/io/project.hpp>

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>

#ifndef SKETCHFORM_SOURCE_DIR
#error "SKETCHFORM_SOURCE_DIR must name the source tree"
#endif

namespace {

using namespace sf;

double peakMemoryMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void exportOnce(benchmark::State& state, const Document& doc, const std::string& name,
                const GltfOptions& options) {
    const std::filesystem::path out =
        std::filesystem::temp_directory_path() /
        ("sketchform-export-bench-" + std::to_string(::getpid()) + "-" + name + ".glb");
    GltfExportReport report;
    for (auto _ : state) {
        Result<GltfExportReport> written = exportGltf(doc, out, options);
        if (!written) {
            state.SkipWithError(written.error().message.c_str());
            return;
        }
        report = *written;
    }
    std::error_code ec;
    std::filesystem::remove(out, ec);
    state.counters["MB"] = static_cast<double>(report.bytes) / 1e6;
    state.counters["frames"] = static_cast<double>(report.frames);
    state.counters["targets"] = static_cast<double>(report.morphTargets);
    state.counters["held MiB"] = static_cast<double>(report.peakPendingBytes) / (1024.0 * 1024.0);
    state.counters["peak RSS MiB"] = peakMemoryMiB();
}

// Argument: the example (0 crab, 1 porpoise, 2 run_cycle), threads.
void BM_ExportGltfExample(benchmark::State& state) {
    static const char* kNames[] = {"crab", "porpoise", "run_cycle"};
    const std::string name = kNames[state.range(0)];
    Result<Document> doc =
        loadProject(std::string(SKETCHFORM_SOURCE_DIR) + "/assets/" + name + ".sketchform");
    if (!doc) {
        state.SkipWithError(doc.error().message.c_str());
        return;
    }
    GltfOptions options;
    options.threads = static_cast<unsigned>(state.range(1));
    state.SetLabel(name);
    exportOnce(state, *doc, name, options);
}
BENCHMARK(BM_ExportGltfExample)
    ->ArgNames({"example", "threads"})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Args({2, 2})
    ->Unit(benchmark::kMillisecond);

// The synthetic scene (lathes of 200 x 64, all animated, 48 frames): what a large animated scene costs,
// and that the frames held for fitting stay bounded.
void BM_ExportGltfSynthetic(benchmark::State& state) {
    SyntheticSceneInfo info;
    info.components = static_cast<int>(state.range(0));
    GltfOptions options;
    options.threads = 2;
    exportOnce(state, syntheticScene(info), "synthetic", options);
}
BENCHMARK(BM_ExportGltfSynthetic)->ArgNames({"components"})->Arg(21)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
