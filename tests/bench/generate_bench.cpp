// Generator throughput, in vertices per second (the figures: lathe >= 300 M/s on one core for
// 2000 x 256 with normals; sweep >= 100 M/s for a 400-segment outline at 200 x 64). Run:
//   build/release/tests/bench/generate_bench
// Each iteration regenerates into the same Mesh, as per-frame regeneration does, so the figure is the
// steady state (no allocation); the *Cold variants start from an empty mesh every time.
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/generate/topology.hpp>

#include "generate/shapes.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace sf;

LatheParams latheOf(int profilePoints, int pointsPerRing) {
    LatheParams p;
    // A profile sampled so that it yields exactly `profilePoints` rings: 4 units long, spacing 4/(n-1).
    p.profile = test::wavyProfile(3, 400);
    const float length = arcLength(p.profile);
    p.sampleLength = length / static_cast<float>(profilePoints - 1);
    p.pointsPerRing = pointsPerRing;
    p.capStart = p.capEnd = true;
    return p;
}

void setCounters(benchmark::State& state, std::size_t vertices) {
    state.counters["vertices"] = static_cast<double>(vertices);
    state.counters["vertices/s"] =
        benchmark::Counter(static_cast<double>(vertices), benchmark::Counter::kIsIterationInvariantRate);
}

// Steady-state regeneration of one lathe into the same mesh, as per-frame regeneration does.
void regenerateLathe(benchmark::State& state, const LatheParams& p) {
    Mesh mesh;
    if (!generateLathe(p, mesh)) state.SkipWithError("lathe failed");
    for (auto _ : state) {
        Result<void> ok = generateLathe(p, mesh);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    setCounters(state, mesh.vertexCount());
}

void BM_Lathe(benchmark::State& state) {
    const LatheParams p = latheOf(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    regenerateLathe(state, p);
}
BENCHMARK(BM_Lathe)->Args({200, 64})->Args({2000, 256})->Unit(benchmark::kMicrosecond);

void BM_LatheOffsetsLeanSections(benchmark::State& state) {
    LatheParams p = latheOf(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    p.yOffset = test::gentleOffset(1);
    p.zOffset = test::gentleOffset(2);
    p.lean = 0.8f;
    p.crossSections = {{0.0f, test::blob(1)}, {0.5f, test::star(5)}, {1.0f, test::blob(2)}};
    regenerateLathe(state, p);
}
BENCHMARK(BM_LatheOffsetsLeanSections)->Args({200, 64})->Args({2000, 256})->Unit(benchmark::kMicrosecond);

// Issue 15: twist, scale and a colour gradient along the length (generate/along.hpp), against BM_Lathe at
// the same counts. The twist takes the lathe off its coaxial fast path; the gradient adds a colour stream.
void BM_LatheAlong(benchmark::State& state) {
    LatheParams p = latheOf(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    p.along.twist = Polyline{{{0.0f, 0.0f}, {0.5f, 90.0f}, {1.0f, 720.0f}}, false};
    p.along.scale = Polyline{{{0.0f, 1.0f}, {0.8f, 0.7f}, {1.0f, 0.2f}}, false};
    p.along.colours = {{0.0f, {1.0f, 0.5f, 0.0f}}, {0.5f, {1.0f, 1.0f, 1.0f}}, {1.0f, {0.0f, 0.3f, 1.0f}}};
    regenerateLathe(state, p);
}
BENCHMARK(BM_LatheAlong)->Args({200, 64})->Args({2000, 256})->Unit(benchmark::kMicrosecond);

void BM_LatheCold(benchmark::State& state) {
    const LatheParams p = latheOf(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    std::size_t vertices = 0;
    for (auto _ : state) {
        Result<Mesh> mesh = generateLathe(p);
        vertices = mesh ? mesh->vertexCount() : 0;
        benchmark::DoNotOptimize(mesh);
    }
    setCounters(state, vertices);
}
BENCHMARK(BM_LatheCold)->Args({200, 64})->Args({2000, 256})->Unit(benchmark::kMicrosecond);

// The lathe plus building its faces from scratch every time, as if no mesh of that shape had been made
// before: what the first frame of a new shape costs (the quads and triangles are 40 bytes a vertex).
void BM_LatheAndFreshFaces(benchmark::State& state) {
    const LatheParams p = latheOf(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    Mesh mesh;
    if (!generateLathe(p, mesh)) state.SkipWithError("lathe failed");
    const MeshTopology& t = *mesh.topology;
    const TopologyKey key{t.rings, t.pointsPerRing, false, t.capStart, t.capEnd};
    for (auto _ : state) {
        Result<void> ok = generateLathe(p, mesh);
        std::shared_ptr<const MeshTopology> faces = buildTopology(key);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(faces->quads.data());
    }
    setCounters(state, mesh.vertexCount());
}
BENCHMARK(BM_LatheAndFreshFaces)->Args({200, 64})->Args({2000, 256})->Unit(benchmark::kMicrosecond);

// The GPU path's CPU share for one lathe (issue 12): the ring pass into a reused set and the faces,
// no vertices. The synthetic scene's lathe: a 200-point profile into 200 rings of 64 points.
void BM_LatheRingPass(benchmark::State& state) {
    LatheParams p;
    p.profile = test::wavyProfile(3, static_cast<int>(state.range(0)));
    p.sampleLength = arcLength(p.profile) / static_cast<float>(state.range(0) - 1);
    p.pointsPerRing = static_cast<int>(state.range(1));
    p.capStart = p.capEnd = true;
    RingSet set;
    Mesh faces;
    if (!latheRings(p, set)) state.SkipWithError("lathe failed");
    for (auto _ : state) {
        Result<void> ok = latheRings(p, set);
        attachFaces(set, faces);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(set.rings.data());
        benchmark::DoNotOptimize(faces.capTriangles.data());
    }
    state.counters["rings"] = static_cast<double>(set.rings.size());
}
BENCHMARK(BM_LatheRingPass)->Args({200, 64})->Unit(benchmark::kMicrosecond);

// Screen detail's price per changed component (issue 13): a full-detail ring pass and the error tables
// measured on it (generate/rings.hpp, detailErrors), as Evaluator::detailErrors makes them.
void BM_DetailErrors(benchmark::State& state) {
    LatheParams p;
    p.profile = test::wavyProfile(3, static_cast<int>(state.range(0)));
    p.sampleLength = arcLength(p.profile) / static_cast<float>(state.range(0) - 1);
    p.pointsPerRing = static_cast<int>(state.range(1));
    p.capStart = p.capEnd = true;
    RingSet rings;
    for (auto _ : state) {
        if (!latheRings(p, rings)) state.SkipWithError("ring pass failed");
        DetailErrors errors = detailErrors(rings);
        benchmark::DoNotOptimize(errors);
    }
}
BENCHMARK(BM_DetailErrors)->Args({200, 64})->Unit(benchmark::kMicrosecond);

void BM_Sweep(benchmark::State& state) {
    // A 400-segment fish outline with an automatic central curve, sampled into `rings` rings.
    SweepParams p;
    p.bounding = test::fishOutline(2, 400);
    p.pointsPerRing = static_cast<int>(state.range(1));
    Result<Polyline> centre = autoCentralCurve(p.bounding);
    const float length = centre ? arcLength(*centre) : 1.0f;
    p.sampleLength = length / static_cast<float>(state.range(0) - 1);
    Mesh mesh;
    if (!generateSweep(p, mesh)) state.SkipWithError("sweep failed");
    for (auto _ : state) {
        Result<void> ok = generateSweep(p, mesh);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    setCounters(state, mesh.vertexCount());
    state.counters["rings"] = static_cast<double>(mesh.topology ? mesh.topology->rings : 0);
}
BENCHMARK(BM_Sweep)->Args({200, 64})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
