// Fuse (issue 15): the crab, biped and snail at the default voxel size, through io's fuseDocument (each
// visible component generated, fused, meshed and coloured; the file is not written). The target
// is at most 5 s each on the 2-core development VM. Run:
//   build/release/tests/bench/fuse_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// and the peak memory with /usr/bin/time -v build/release/editor/sketchform export FILE --fuse -o OUT.obj
#include <sketchform/io/fused.hpp>
#include <sketchform/io/project.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace sf;

void BM_Fuse(benchmark::State& state, const char* example) {
    Result<Document> doc =
        loadProject(std::string(SKETCHFORM_SOURCE_DIR) + "/assets/" + example + ".sketchform");
    if (!doc) {
        state.SkipWithError(doc.error().message.c_str());
        return;
    }
    std::size_t vertices = 0, quads = 0, faces = 0;
    float voxel = 0.0f;
    FusedMesh::Seconds seconds;
    for (auto _ : state) {
        Result<FuseReport> report = fuseDocument(*doc);
        if (!report) {
            state.SkipWithError(report.error().message.c_str());
            return;
        }
        vertices = report->mesh.positions.size();
        quads = report->mesh.quadCount();
        faces = report->mesh.faceCount();
        voxel = report->mesh.voxelSize;
        seconds = report->mesh.seconds;
        benchmark::DoNotOptimize(report->mesh.positions.data());
    }
    state.counters["vertices"] = static_cast<double>(vertices);
    state.counters["quads%"] =
        faces > 0 ? 100.0 * static_cast<double>(quads) / static_cast<double>(faces) : 0.0;
    state.counters["voxel"] = voxel;
    // The last run's phases (fuse.hpp, FusedMesh::seconds), in ms.
    state.counters["fields_ms"] = 1e3 * seconds.fields;
    state.counters["fold_ms"] = 1e3 * seconds.fold;
    state.counters["mesh_ms"] = 1e3 * seconds.mesh;
    state.counters["finish_ms"] = 1e3 * seconds.finish;
}
BENCHMARK_CAPTURE(BM_Fuse, crab, "crab")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Fuse, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Fuse, snail, "snail")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
