// Picking (issue 4, "Picking": well under a millisecond on a 21-component scene). The scene is
// eval_bench's 21 lathes of 200 x 64 (535k triangles), without keys. Also times building one
// component's BVH, and Picker::update when nothing changed (the exact mesh comparison) or everything did.
// The same scene, rays and mesh go through Intel Embree (Debian's libembree-dev, the library the issue
// names as the alternative), one thread, so the two can be compared in one run.
// Run: build/release/tests/bench/pick_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/pick/picker.hpp>

#include "generate/shapes.hpp"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include <glm/vec4.hpp>

#if SKETCHFORM_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace {

using namespace sf;

Component lathe200x64(int k) {
    Component c;
    c.name = "lathe " + std::to_string(k);
    c.lathe.profile = test::wavyProfile(static_cast<std::uint32_t>(k), 200);
    c.lathe.sampleLength = arcLength(c.lathe.profile) / 199.0f;
    c.lathe.pointsPerRing = 64;
    c.transform.translate = {static_cast<float>(k % 10) * 3.0f, 0.0f, static_cast<float>(k / 10) * 3.0f};
    return c;
}

Document staticScene(int count) {
    Document doc;
    for (int k = 0; k < count; ++k) {
        if (!doc.add(lathe200x64(k))) return {};
    }
    return doc;
}

// Rays from a camera above and in front of the scene through a grid of screen points that covers it,
// jittered: most hit (some after passing several boxes), some miss.
std::vector<Ray> cameraRays(std::size_t count) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> sx(-1.0f, 31.0f), sz(-2.0f, 9.0f);
    const glm::vec3 eye{15.0f, 12.0f, 25.0f};
    std::vector<Ray> rays;
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 target{sx(rng), 0.0f, sz(rng)};
        rays.push_back({eye, glm::normalize(target - eye)});
    }
    return rays;
}

void BM_PickStaticScene(benchmark::State& state) {
    const Document doc = staticScene(static_cast<int>(state.range(0)));
    Evaluator evaluator;
    evaluator.evaluate(doc, 0.0f);
    Picker picker;
    picker.update(doc, evaluator);
    const std::vector<Ray> rays = cameraRays(4096);
    std::size_t i = 0, hits = 0, picks = 0;
    for (auto _ : state) {
        const auto hit = picker.pick(rays[i]);
        benchmark::DoNotOptimize(hit);
        hits += hit.has_value();
        ++picks;
        i = (i + 1) % rays.size();
    }
    state.counters["hit fraction"] = static_cast<double>(hits) / static_cast<double>(picks);
    state.counters["picks/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PickStaticScene)->Arg(21)->Unit(benchmark::kMicrosecond);

void BM_BuildMeshBvh(benchmark::State& state) {
    Result<Mesh> mesh = generateLathe(lathe200x64(0).lathe);
    if (!mesh) {
        state.SkipWithError(mesh.error().message.c_str());
        return;
    }
    std::size_t triangles = 0;
    for (auto _ : state) {
        const MeshBvh bvh(*mesh);
        triangles = bvh.triangleCount();
        benchmark::DoNotOptimize(bvh.nodeCount());
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_BuildMeshBvh)->Unit(benchmark::kMillisecond);

// Per-frame cost of keeping the picker current when no mesh changed: one exact comparison per component.
void BM_PickerUpdateUnchanged(benchmark::State& state) {
    const Document doc = staticScene(static_cast<int>(state.range(0)));
    Evaluator evaluator;
    evaluator.evaluate(doc, 0.0f);
    Picker picker;
    picker.update(doc, evaluator);
    std::size_t rebuilt = 0;
    for (auto _ : state) rebuilt = picker.update(doc, evaluator).rebuilt;
    state.counters["rebuilt"] = static_cast<double>(rebuilt);
}
BENCHMARK(BM_PickerUpdateUnchanged)->Arg(21)->Unit(benchmark::kMicrosecond);

// Every component's BVH rebuilt (a first update, or every mesh regenerated).
void BM_PickerUpdateAllChanged(benchmark::State& state) {
    const Document doc = staticScene(static_cast<int>(state.range(0)));
    Evaluator evaluator;
    evaluator.evaluate(doc, 0.0f);
    Picker picker;
    std::size_t rebuilt = 0;
    for (auto _ : state) {
        picker.clear();
        rebuilt = picker.update(doc, evaluator).rebuilt;
    }
    state.counters["rebuilt"] = static_cast<double>(rebuilt);
}
BENCHMARK(BM_PickerUpdateAllChanged)->Arg(21)->Unit(benchmark::kMillisecond);

#if SKETCHFORM_HAVE_EMBREE
// Embree: every component's triangles in world space in one scene (Embree's own two-level structure
// would need instancing; a flat scene is its fastest case for a static query), on one thread.
struct EmbreeScene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    EmbreeScene() : device(rtcNewDevice("threads=1")), scene(rtcNewScene(device)) {}
    ~EmbreeScene() {
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    void add(const Mesh& mesh, const glm::mat4& world) {
        std::vector<std::uint32_t> triangles = mesh.topology->triangles;
        triangles.insert(triangles.end(), mesh.capTriangles.begin(), mesh.capTriangles.end());
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertexCount()));
        for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
            const glm::vec3 p(world * glm::vec4(mesh.positions[i], 1.0f));
            v[3 * i] = p.x, v[3 * i + 1] = p.y, v[3 * i + 2] = p.z;
        }
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                                   RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                                   triangles.size() / 3));
        std::copy(triangles.begin(), triangles.end(), idx);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
    }

    [[nodiscard]] bool hit(const Ray& ray) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
        rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y, rh.ray.dir_z = ray.direction.z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
};

void BM_EmbreePickStaticScene(benchmark::State& state) {
    const Document doc = staticScene(static_cast<int>(state.range(0)));
    Evaluator evaluator;
    evaluator.evaluate(doc, 0.0f);
    EmbreeScene embree;
    for (const Component& c : doc.components()) embree.add(*evaluator.mesh(c.id), doc.worldMatrix(c.id));
    rtcCommitScene(embree.scene);
    const std::vector<Ray> rays = cameraRays(4096);
    std::size_t i = 0, hits = 0, picks = 0;
    for (auto _ : state) {
        const bool hit = embree.hit(rays[i]);
        benchmark::DoNotOptimize(hit);
        hits += hit;
        ++picks;
        i = (i + 1) % rays.size();
    }
    state.counters["hit fraction"] = static_cast<double>(hits) / static_cast<double>(picks);
}
BENCHMARK(BM_EmbreePickStaticScene)->Arg(21)->Unit(benchmark::kMicrosecond);

void BM_EmbreeBuildOneMesh(benchmark::State& state) {
    Result<Mesh> mesh = generateLathe(lathe200x64(0).lathe);
    if (!mesh) {
        state.SkipWithError(mesh.error().message.c_str());
        return;
    }
    for (auto _ : state) {
        EmbreeScene embree;
        embree.add(*mesh, glm::mat4(1.0f));
        rtcCommitScene(embree.scene);
        benchmark::DoNotOptimize(embree.scene);
    }
}
BENCHMARK(BM_EmbreeBuildOneMesh)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
