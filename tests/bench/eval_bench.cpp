// Per-frame evaluation of an animated scene (issue 3's targets: 21 components of 200 x 64, every one
// animated, full regeneration at most 0.5 ms a frame on one thread; 1000 of them at 30 frames/s on two).
// Run: build/release/tests/bench/eval_bench
#include <sketchform/anim/keyframes.hpp>
#include <sketchform/eval/evaluator.hpp>

#include "generate/shapes.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace sf;

// `count` lathes of 200 rings x 64 points, each with two keys (frames 0 and 100) whose profiles differ,
// so every frame between them regenerates every component.
Document animatedScene(int count) {
    Document doc;
    for (int k = 0; k < count; ++k) {
        Component c;
        c.name = "lathe " + std::to_string(k);
        c.lathe.profile = test::wavyProfile(static_cast<std::uint32_t>(k), 200);
        c.lathe.sampleLength = arcLength(c.lathe.profile) / 199.0f;
        c.lathe.pointsPerRing = 64;
        c.transform.translate = {static_cast<float>(k % 10) * 3.0f, 0.0f, static_cast<float>(k / 10) * 3.0f};
        Key first{0.0f, inputsOf(c), {}};
        Key second = first;
        second.frame = 100.0f;
        second.inputs.lathe.profile = test::wavyProfile(static_cast<std::uint32_t>(k + 1000), 200);
        second.inputs.lathe.sampleLength = arcLength(second.inputs.lathe.profile) / 199.0f;
        c.track.keys = {first, second};
        c.track.constantTopology = true;
        if (!doc.add(c)) return {};
    }
    return doc;
}

void BM_EvaluateAnimatedScene(benchmark::State& state) {
    const Document doc = animatedScene(static_cast<int>(state.range(0)));
    const auto threads = static_cast<unsigned>(state.range(1));
    Evaluator evaluator;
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
    ->Args({21, 1})
    ->Args({21, 2})
    ->Args({1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
