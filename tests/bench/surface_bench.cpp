// Subdivision cost for one 200 x 64 lathe, the synthetic scene's component (issue 14: level 2 of the
// 21-lathe scene at >= 30 frames/s on 2 threads is `sketchform bench --synthetic 21 --subdivide 2`). Run:
//   build/release/tests/bench/surface_bench
// BM_Subdivide is the per-frame cost (the plan cached, only re-evaluated); BM_SubdivisionPlan the first
// frame's (the refinement, built once per topology and level).
#include <sketchform/generate/lathe.hpp>
#include <sketchform/surface/subdivide.hpp>

#include "generate/shapes.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace sf;

Mesh syntheticLathe() {
    LatheParams p;
    p.profile = test::wavyProfile(3, 200);
    p.sampleLength = arcLength(p.profile) / 199.0f;
    p.pointsPerRing = 64;
    Result<Mesh> mesh = generateLathe(p);
    return mesh ? std::move(*mesh) : Mesh{};
}

void BM_Subdivide(benchmark::State& state) {
    const Mesh base = syntheticLathe();
    const int level = static_cast<int>(state.range(0));
    Result<std::shared_ptr<const SubdivisionPlan>> plan = subdivisionPlan(base.topology, level);
    if (!plan) {
        state.SkipWithError(plan.error().message.c_str());
        return;
    }
    Mesh out;
    // The UV memo, as the Evaluator keeps it: an animation's UVs stay, only positions and normals move.
    std::vector<glm::vec2> memo;
    for (auto _ : state) {
        Result<void> ok = subdivide(**plan, base, out, &memo);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(out.positions.data());
    }
    state.counters["vertices"] = static_cast<double>(out.vertexCount());
    state.counters["vertices/s"] = benchmark::Counter(static_cast<double>(out.vertexCount()),
                                                      benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Subdivide)->ArgName("level")->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_SubdivisionPlan(benchmark::State& state) {
    const Mesh base = syntheticLathe();
    const int level = static_cast<int>(state.range(0));
    for (auto _ : state) {
        // A fresh topology each time, so the cache cannot answer: the first frame of a new shape.
        auto topology = std::make_shared<const MeshTopology>(*base.topology);
        Result<std::shared_ptr<const SubdivisionPlan>> plan = subdivisionPlan(topology, level);
        benchmark::DoNotOptimize(plan);
    }
}
BENCHMARK(BM_SubdivisionPlan)->ArgName("level")->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
