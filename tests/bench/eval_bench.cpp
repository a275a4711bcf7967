// Per-frame evaluation of an animated scene (issue 3's targets: 21 components of 200 x 64, every one
// animated, full regeneration at most 0.5 ms a frame on one thread; 1000 of them at 30 frames/s on two;
// one of 21 animated at most 1/10 of the full case).
// Run: build/release/tests/bench/eval_bench
#include <sketchform/anim/keyframes.hpp>
#include <sketchform/eval/evaluator.hpp>

#include "generate/shapes.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace sf;

enum class Offsets { None, Drawn };

// `count` lathes of 200 rings x 64 points, the first `animated` of them with two keys (frames 0 and
// 100) whose profiles differ, so every frame between them regenerates those components. With drawn
// offsets every ring is tilted and shifted, which takes the general normals path (generate/rings.hpp).
Document animatedScene(int count, int animated, Offsets offsets = Offsets::None) {
    Document doc;
    for (int k = 0; k < count; ++k) {
        Component c;
        c.name = "lathe " + std::to_string(k);
        c.lathe.profile = test::wavyProfile(static_cast<std::uint32_t>(k), 200);
        c.lathe.sampleLength = arcLength(c.lathe.profile) / 199.0f;
        c.lathe.pointsPerRing = 64;
        if (offsets == Offsets::Drawn) {
            c.lathe.yOffset = test::gentleOffset(static_cast<std::uint32_t>(k));
            c.lathe.lean = 0.5f;
        }
        c.transform.translate = {static_cast<float>(k % 10) * 3.0f, 0.0f, static_cast<float>(k / 10) * 3.0f};
        Key first{0.0f, inputsOf(c), {}};
        Key second = first;
        second.frame = 100.0f;
        second.inputs.lathe.profile = test::wavyProfile(static_cast<std::uint32_t>(k + 1000), 200);
        second.inputs.lathe.sampleLength = arcLength(second.inputs.lathe.profile) / 199.0f;
        if (k < animated) c.track.keys = {first, second};
        c.track.constantTopology = true;
        if (!doc.add(c)) return {};
    }
    return doc;
}

// Arguments: components, threads, components animated (default: all), drawn offsets (0 or 1).
void BM_EvaluateAnimatedScene(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    const int animated = state.range(2) < 0 ? count : static_cast<int>(state.range(2));
    const Document doc = animatedScene(count, animated, state.range(3) ? Offsets::Drawn : Offsets::None);
    const auto threads = static_cast<unsigned>(state.range(1));
    Evaluator evaluator;
    evaluator.evaluate(doc, 0.0f, threads);  // the first frame allocates every mesh: not steady state
    float frame = 1.0f;
    std::size_t vertices = 0, regenerated = 0;
    for (auto _ : state) {
        const FrameStats stats = evaluator.evaluate(doc, frame, threads);
        vertices = stats.verticesGenerated;
        regenerated = stats.regenerated;
        frame = frame >= 99.0f ? 1.0f : frame + 1.0f;  // every frame differs from the last
    }
    state.counters["components regenerated"] = static_cast<double>(regenerated);
    state.counters["vertices/frame"] = static_cast<double>(vertices);
    state.counters["frames/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EvaluateAnimatedScene)
    ->ArgNames({"components", "threads", "animated", "offsets"})
    ->Args({21, 1, -1, 0})
    ->Args({21, 1, 1, 0})  // one of 21 animated: the target is at most 1/10 of the full case
    ->Args({21, 1, -1, 1})
    ->Args({21, 2, -1, 0})
    ->Args({1000, 2, -1, 0})
    ->Args({1000, 2, -1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
