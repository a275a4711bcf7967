// Per-frame evaluation of an animated scene (issue 3's targets: 21 components of 200 x 64, every one
// animated, full regeneration at most 0.5 ms a frame on one thread; 1000 of them at 30 frames/s on two;
// one of 21 animated at most 1/10 of the full case).
// Run: build/release/tests/bench/eval_bench
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/eval/synthetic_scene.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using namespace sf;

// Arguments: components, threads, components animated (default: all), drawn offsets (0 or 1), vertex
// pass (0: CPU, every vertex; 1: GPU, the CPU's share only: ring pass and faces, issue 12's target of at
// most 0.1 ms a frame for 21 components on one thread).
void BM_EvaluateAnimatedScene(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    const int animated = state.range(2) < 0 ? count : static_cast<int>(state.range(2));
    SyntheticSceneInfo info;
    info.components = count;
    info.animated = animated;
    info.offsets = state.range(3) != 0;
    const Document doc = syntheticScene(info);
    const auto threads = static_cast<unsigned>(state.range(1));
    Evaluator evaluator;
    evaluator.setVertexPass(state.range(4) != 0 ? VertexPass::Gpu : VertexPass::Cpu);
    evaluator.evaluate(doc, 1.0f, threads);  // the first frame allocates every mesh: not steady state
    float frame = 2.0f;
    std::size_t vertices = 0, regenerated = 0;
    double generateSeconds = 0.0;
    for (auto _ : state) {
        const FrameStats stats = evaluator.evaluate(doc, frame, threads);
        vertices = stats.verticesGenerated;
        regenerated = stats.regenerated;
        generateSeconds += stats.generateSeconds;
        frame = frame >= 47.0f ? 2.0f : frame + 1.0f;  // between the keys (1 and 48): every frame differs
    }
    state.counters["components regenerated"] = static_cast<double>(regenerated);
    state.counters["vertices/frame"] = static_cast<double>(vertices);
    state.counters["frames/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
    // The generators' share of a frame (the ring pass alone with gpu:1), in milliseconds.
    state.counters["generate ms"] =
        benchmark::Counter(generateSeconds * 1e3, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_EvaluateAnimatedScene)
    ->ArgNames({"components", "threads", "animated", "offsets", "gpu"})
    ->Args({21, 1, -1, 0, 0})
    ->Args({21, 1, 1, 0, 0})  // one of 21 animated: the target is at most 1/10 of the full case
    ->Args({21, 1, -1, 1, 0})
    ->Args({21, 2, -1, 0, 0})
    ->Args({1000, 2, -1, 0, 0})
    ->Args({1000, 2, -1, 1, 0})
    ->Args({21, 1, -1, 0, 1})  // the GPU path's CPU share
    ->Args({21, 1, -1, 1, 1})
    ->Args({1000, 2, -1, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The machine's memory-write limit, the ceiling of regenerating everything every frame: each thread
// fills its share of a 1 GiB buffer (far past every cache) with floats, as the per-vertex pass writes
// its streams. bench --synthetic 10000 writes 32 bytes per vertex; compare its vertices/s * 32 with
// this figure measured in the same run (README, "Speed").
void BM_MemoryWriteLimit(benchmark::State& state) {
    constexpr std::size_t kBytes = std::size_t{1} << 30;
    static std::vector<float> buffer(kBytes / sizeof(float));  // shared: each thread writes its own part
    const std::size_t part = buffer.size() / static_cast<std::size_t>(state.threads());
    float* begin = buffer.data() + part * static_cast<std::size_t>(state.thread_index());
    float value = 1.0f;
    for (auto _ : state) {
        std::fill(begin, begin + part, value);
        benchmark::DoNotOptimize(begin[part / 2]);
        value += 1.0f;
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(part * sizeof(float)));
}
BENCHMARK(BM_MemoryWriteLimit)->Threads(1)->Threads(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with memset, which glibc writes with non-temporal stores at this size (no read for
// ownership): the ceiling for streams written without reading them first.
void BM_MemoryWriteLimitMemset(benchmark::State& state) {
    constexpr std::size_t kBytes = std::size_t{1} << 30;
    static std::vector<unsigned char> buffer(kBytes);
    const std::size_t part = buffer.size() / static_cast<std::size_t>(state.threads());
    unsigned char* begin = buffer.data() + part * static_cast<std::size_t>(state.thread_index());
    int value = 1;
    for (auto _ : state) {
        std::memset(begin, value++ & 0xff, part);
        benchmark::DoNotOptimize(begin[part / 2]);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(part));
}
BENCHMARK(BM_MemoryWriteLimitMemset)->Threads(1)->Threads(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
