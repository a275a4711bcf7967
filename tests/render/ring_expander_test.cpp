// The GPU vertex pass against the CPU reference (expandRings), on lavapipe with validation and
// synchronisation validation on: every example project at several frames, the synthetic scenes, and
// hand-made ring sets for the cases the shader branches on; then the ring sets it must refuse.
#include <sketchform/anim/evaluate.hpp>
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/ring_expander.hpp>

#include "render/render_fixture.hpp"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace sf {
namespace {

// The bounds the issue states: positions within 1e-5 of the component's extent, normals within 1e-4
// radians, UVs within 1e-6.
constexpr double kPositionBound = 1e-5;
constexpr double kNormalBound = 1e-4;
constexpr double kUvBound = 1e-6;

struct Errors {
    double position = 0;  // relative to the extent
    double normal = 0;    // radians
    double uv = 0;
    void merge(const Errors& o) {
        position = std::max(position, o.position);
        normal = std::max(normal, o.normal);
        uv = std::max(uv, o.uv);
    }
};

// What the corpus exercised, so a test that passes because it never reached a branch fails instead.
struct Coverage {
    int sets = 0;
    int coaxial = 0;
    int flipped = 0;
    int blended = 0;    // rings between two different sections
    int collapsed = 0;  // vertices with the collapsed-ring normal
    int capped = 0;
    std::size_t vertices = 0;
};

double angleBetween(glm::vec3 a, glm::vec3 b) {
    const glm::dvec3 da(a), db(b);
    return std::atan2(glm::length(glm::cross(da, db)), glm::dot(da, db));
}

Errors compare(const Mesh& cpu, const Mesh& gpu, const std::string& what) {
    Errors e;
    EXPECT_EQ(gpu.positions.size(), cpu.positions.size()) << what;
    EXPECT_EQ(gpu.normals.size(), cpu.normals.size()) << what;
    EXPECT_EQ(gpu.uvs.size(), cpu.uvs.size()) << what;
    if (gpu.positions.size() != cpu.positions.size() || gpu.uvs.size() != cpu.uvs.size()) return e;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : cpu.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::vec3 size = hi - lo;
    const double extent = std::max({size.x, size.y, size.z, 1e-30f});
    for (std::size_t k = 0; k < cpu.positions.size(); ++k) {
        const glm::vec3 d = glm::abs(gpu.positions[k] - cpu.positions[k]);
        e.position = std::max(e.position, std::max({d.x, d.y, d.z}) / extent);
        const double angle = angleBetween(gpu.normals[k], cpu.normals[k]);
        // A NaN anywhere must fail, so NaN is turned into an error larger than any bound.
        e.normal = std::max(e.normal, std::isfinite(angle) ? angle : 1e9);
        const glm::vec2 du = glm::abs(gpu.uvs[k] - cpu.uvs[k]);
        e.uv = std::max(e.uv, static_cast<double>(std::max(du.x, du.y)));
        if (!std::isfinite(gpu.positions[k].x + gpu.positions[k].y + gpu.positions[k].z)) e.position = 1e9;
    }
    EXPECT_LE(e.position, kPositionBound) << what;
    EXPECT_LE(e.normal, kNormalBound) << what;
    EXPECT_LE(e.uv, kUvBound) << what;
    return e;
}

void count(const RingSet& set, const Mesh& cpu, Coverage& c) {
    ++c.sets;
    c.coaxial += set.coaxialCircles;
    c.flipped += set.flipWinding;
    c.capped += set.capStart || set.capEnd;
    c.vertices += cpu.positions.size();
    for (const RingFrame& r : set.rings) c.blended += r.sectionA != r.sectionB && r.sectionBlend > 0.0f;
    const std::uint32_t n = set.sections.pointsPerRing;
    for (std::size_t i = 0; i < set.rings.size(); ++i) {
        const bool first = i == 0 && !(set.wrap && set.rings.size() >= 3);  // rings.cpp collapsedNormal
        const glm::vec3 t = first ? -set.rings[i].tangent : set.rings[i].tangent;
        for (std::uint32_t j = 0; j < n; ++j) c.collapsed += cpu.normals[i * n + j] == t;
    }
}

class RingExpanderTest : public testing::SyncValidatedRenderTest {
protected:
    // Expands `set` both ways and compares; the CPU mesh comes from expandRings, the reference.
    Errors expandBoth(RingExpander& gpu, const RingSet& set, const std::string& what) {
        Mesh cpu;
        expandRings(set, cpu);
        Mesh fromGpu;
        Result<RingExpansionStats> stats = gpu.expandAndRead(set, fromGpu);
        EXPECT_TRUE(stats.ok()) << what << ": " << (stats ? "" : stats.error().message);
        if (!stats) return {};
        EXPECT_EQ(stats->vertices, cpu.positions.size()) << what;
        EXPECT_EQ(stats->bytesUploaded,
                  set.rings.size() * sizeof(RingFrame) + set.sections.points.size() * sizeof(glm::vec2));
        if (stats->gpuMilliseconds) {
            EXPECT_GE(*stats->gpuMilliseconds, 0.0) << what;
            gpuMilliseconds_ += *stats->gpuMilliseconds;
        }
        count(set, cpu, coverage_);
        return compare(cpu, fromGpu, what);
    }

    // Every component of `doc` posed at `frame`.
    Errors expandDocument(RingExpander& gpu, const Document& doc, float frame, const std::string& name) {
        Errors worst;
        Result<PosedDocument> posed = poseAt(doc, frame);
        EXPECT_TRUE(posed.ok()) << name << (posed ? "" : posed.error().message);
        if (!posed) return worst;
        for (const Component& c : posed->document.components()) {
            Result<RingSet> set = componentRings(c);
            if (!set) continue;  // a component that does not generate at this frame has no rings either
            worst.merge(
                expandBoth(gpu, *set, name + " frame " + std::to_string(frame) + " '" + c.name + "'"));
        }
        return worst;
    }

    RingExpander expander(const RingExpanderInfo& info = {}) {
        Result<RingExpander> e = RingExpander::create(context(), info);
        EXPECT_TRUE(e.ok()) << (e ? "" : e.error().message);
        return std::move(*e);
    }

    Coverage coverage_;
    double gpuMilliseconds_ = 0;  // summed over the dispatches, where timed
};

void report(const char* what, const Errors& e, const Coverage& c) {
    std::cout << what << ": " << c.sets << " ring sets, " << c.vertices << " vertices; worst position "
              << e.position << " of extent, normal " << e.normal << " rad, uv " << e.uv << " (coaxial "
              << c.coaxial << ", flipped " << c.flipped << ", blended rings " << c.blended
              << ", collapsed vertices " << c.collapsed << ", capped " << c.capped << ")\n";
}

TEST_F(RingExpanderTest, MatchesCpuOnEveryExampleAtSeveralFrames) {
    RingExpander gpu = expander();
    Errors worst;
    int projects = 0;
    const std::filesystem::path assets = std::filesystem::path(SKETCHFORM_SOURCE_DIR) / "assets";
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(assets)) {
        if (entry.path().extension() == ".sketchform") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files) {
        Result<Document> doc = loadProject(file);
        ASSERT_TRUE(doc.ok()) << file << ": " << (doc ? "" : doc.error().message);
        const Timeline& t = doc->timeline();
        const float start = static_cast<float>(t.startFrame), end = static_cast<float>(t.endFrame);
        for (float frame : {start, start + (end - start) * 0.37f, (start + end) * 0.5f, end}) {
            worst.merge(expandDocument(gpu, *doc, frame, file.filename().string()));
        }
        ++projects;
    }
    report("examples", worst, coverage_);
    EXPECT_GE(projects, 10);
    // The corpus reaches every branch of the shader.
    EXPECT_GT(coverage_.coaxial, 0);
    EXPECT_GT(coverage_.sets - coverage_.coaxial, 0);
    EXPECT_GT(coverage_.flipped, 0);
    EXPECT_GT(coverage_.blended, 0);
    EXPECT_GT(coverage_.capped, 0);
}

TEST_F(RingExpanderTest, MatchesCpuOnTheSyntheticScenes) {
    RingExpander gpu = expander();
    Errors worst;
    for (bool offsets : {false, true}) {
        SyntheticSceneInfo info;
        info.offsets = offsets;
        const Document doc = syntheticScene(info);
        for (float frame : {1.0f, 17.5f, 48.0f}) {
            worst.merge(expandDocument(gpu, doc, frame, offsets ? "synthetic+offsets" : "synthetic"));
        }
    }
    report("synthetic", worst, coverage_);
    std::cout << "synthetic: " << gpuMilliseconds_ << " ms of dispatches in all (timestamps)\n";
    EXPECT_GT(coverage_.coaxial, 0);
    EXPECT_GT(coverage_.sets - coverage_.coaxial, 0);
}

// The cases the shader branches on, made directly: a lathe with drawn cross sections blended along it,
// y and z offsets and lean; the same profile plain (the coaxial fast case); a profile touching the axis
// at both ends (collapsed rings); a profile running the other way (flipped winding); a sweep.
TEST_F(RingExpanderTest, MatchesCpuOnLatheSweepAndCoaxialCases) {
    RingExpander gpu = expander();
    Errors worst;

    LatheParams plain;
    plain.profile.points = {{-1.0f, 0.4f}, {-0.5f, 0.9f}, {0.2f, 0.6f}, {0.8f, 1.1f}, {1.3f, 0.5f}};
    plain.sampleLength = 0.05f;
    plain.pointsPerRing = 48;
    Result<RingSet> coaxial = latheRings(plain);
    ASSERT_TRUE(coaxial.ok());
    ASSERT_TRUE(coaxial->coaxialCircles);
    worst.merge(expandBoth(gpu, *coaxial, "coaxial lathe"));

    LatheParams reversed = plain;
    std::reverse(reversed.profile.points.begin(), reversed.profile.points.end());
    Result<RingSet> flipped = latheRings(reversed);
    ASSERT_TRUE(flipped.ok());
    EXPECT_NE(flipped->flipWinding, coaxial->flipWinding);
    worst.merge(expandBoth(gpu, *flipped, "reversed coaxial lathe"));

    LatheParams closedEnds = plain;
    closedEnds.profile.points = {{-1.0f, 0.0f}, {-0.6f, 0.7f}, {0.4f, 0.8f}, {1.0f, 0.0f}};
    Result<RingSet> pointed = latheRings(closedEnds);
    ASSERT_TRUE(pointed.ok());
    EXPECT_TRUE(pointed->poleStart && pointed->poleEnd) << "both ends are poles (their UVs differ)";
    worst.merge(expandBoth(gpu, *pointed, "lathe touching the axis (coaxial)"));

    // A closed profile: the repeated last ring's normals wrap round to the first ring's.
    LatheParams torus = plain;
    torus.profile.points.clear();
    torus.profile.closed = true;
    for (int k = 0; k < 24; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 24.0f;
        torus.profile.points.push_back({0.6f * std::cos(a), 2.0f + 0.6f * std::sin(a)});
    }
    Result<RingSet> ring = latheRings(torus);
    ASSERT_TRUE(ring.ok());
    ASSERT_TRUE(ring->wrap && ring->coaxialCircles);
    worst.merge(expandBoth(gpu, *ring, "torus (coaxial)"));
    LatheParams touching = torus;
    touching.profile.points.front() = {touching.profile.points.front().x, 0.0f};
    for (glm::vec2& q : touching.profile.points) q.y -= 1.4f;  // the circle now grazes the axis
    touching.profile.points.front().y = 0.0f;
    Result<RingSet> grazing = latheRings(touching);
    ASSERT_TRUE(grazing.ok());
    ASSERT_TRUE(grazing->wrap);
    EXPECT_EQ(grazing->rings.front().axisA, glm::vec3(0.0f)) << "the first ring lies on the axis";
    worst.merge(expandBoth(gpu, *grazing, "torus with a ring on the axis"));

    LatheParams shaped = plain;
    shaped.yOffset.points = {{-1.0f, 0.0f}, {0.0f, 0.3f}, {1.3f, -0.2f}};
    shaped.zOffset.points = {{-1.0f, 0.1f}, {1.3f, 0.4f}};
    shaped.lean = 0.8f;
    Polyline square;
    square.closed = true;
    square.points = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    Polyline star;
    star.closed = true;
    for (int k = 0; k < 10; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 10.0f;
        const float r = k % 2 == 0 ? 1.0f : 0.5f;
        star.points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    shaped.crossSections = {{0.2f, square}, {0.7f, star}};
    shaped.capStart = shaped.capEnd = true;
    Result<RingSet> general = latheRings(shaped);
    ASSERT_TRUE(general.ok()) << general.error().message;
    ASSERT_FALSE(general->coaxialCircles);
    worst.merge(expandBoth(gpu, *general, "lathe with cross sections, offsets and lean"));

    LatheParams pointedShaped = shaped;
    pointedShaped.profile = closedEnds.profile;
    Result<RingSet> pointedGeneral = latheRings(pointedShaped);
    ASSERT_TRUE(pointedGeneral.ok());
    EXPECT_TRUE(pointedGeneral->poleStart && pointedGeneral->poleEnd);
    worst.merge(expandBoth(gpu, *pointedGeneral, "lathe touching the axis (general)"));

    LatheParams shapedTorus = shaped;
    shapedTorus.profile = torus.profile;
    Result<RingSet> generalRing = latheRings(shapedTorus);
    ASSERT_TRUE(generalRing.ok());
    ASSERT_TRUE(generalRing->wrap && !generalRing->coaxialCircles);
    worst.merge(expandBoth(gpu, *generalRing, "torus with cross sections, offsets and lean"));

    SweepParams sweep;
    sweep.bounding.closed = true;
    sweep.bounding.points = {{-2.0f, 0.0f}, {-1.0f, 0.8f}, {0.5f, 1.0f},  {2.0f, 0.2f},
                             {2.1f, -0.1f}, {0.5f, -0.9f}, {-1.0f, -0.7f}};
    sweep.sampleLength = 0.05f;
    sweep.pointsPerRing = 40;
    Result<RingSet> swept = sweepRings(sweep);
    ASSERT_TRUE(swept.ok()) << swept.error().message;
    worst.merge(expandBoth(gpu, *swept, "sweep"));

    report("hand-made", worst, coverage_);
    EXPECT_GT(coverage_.collapsed, 0);
    EXPECT_GT(coverage_.blended, 0);
}

TEST_F(RingExpanderTest, TimesTheDispatchWhereTheQueueHasTimestamps) {
    RingExpander gpu = expander();
    LatheParams cylinder;
    cylinder.profile.points = {{0.0f, 1.0f}, {1.0f, 1.0f}};
    Result<RingSet> set = latheRings(cylinder);
    ASSERT_TRUE(set.ok());
    Mesh out;
    Result<RingExpansionStats> stats = gpu.expandAndRead(*set, out);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    ASSERT_TRUE(stats->gpuMilliseconds.has_value()) << "lavapipe's queue has timestamps";
    EXPECT_GE(*stats->gpuMilliseconds, 0.0);
    EXPECT_LT(*stats->gpuMilliseconds, 10'000.0);

    RingExpander untimed = expander({.timestamps = false});
    Result<RingExpansionStats> quiet = untimed.expandAndRead(*set, out);
    ASSERT_TRUE(quiet.ok());
    EXPECT_FALSE(quiet->gpuMilliseconds.has_value());
}

// A ring set of n-point rings with `rings` rings, circles, without expanding it on the CPU.
RingSet circles(std::size_t rings, std::uint32_t n) {
    RingSet set;
    set.sections.pointsPerRing = n;
    appendCircleSection(set.sections);
    set.rings.resize(rings);
    for (std::size_t i = 0; i < rings; ++i) {
        set.rings[i].centre = glm::vec3(static_cast<float>(i), 0, 0);
        set.rings[i].axisA = glm::vec3(0, 1, 0);
        set.rings[i].axisB = glm::vec3(0, 0, 1);
        set.rings[i].u = static_cast<float>(i) / static_cast<float>(rings - 1);
    }
    set.coaxialCircles = true;
    return set;
}

TEST_F(RingExpanderTest, RefusesARingSetLargerThanTheDevicesStorageBufferRange) {
    RingExpander gpu = expander();
    const std::uint64_t range = gpu.storageRange();
    ASSERT_GT(range, 0u);
    // One ring more than the positions stream can hold: described (64 bytes a ring), never expanded.
    const std::uint32_t n = kMaxPointsPerRing;
    const std::size_t rings = static_cast<std::size_t>(range / (12ull * n)) + 1;
    const RingSet huge = circles(rings, n);
    Mesh out;
    out.positions = {glm::vec3(7)};
    Result<RingExpansionStats> r = gpu.expandAndRead(huge, out);
    ASSERT_FALSE(r.ok());
    std::cout << r.error().message << "\n";
    EXPECT_NE(r.error().message.find("GPU vertex pass"), std::string::npos) << r.error().message;
    EXPECT_TRUE(r.error().message.find("storage buffer range") != std::string::npos ||
                r.error().message.find("32-bit") != std::string::npos)
        << r.error().message;
    EXPECT_EQ(out.positions.size(), 1u) << "a refused set leaves the mesh as it was";
    EXPECT_FALSE(gpu.check(huge).ok());
}

TEST_F(RingExpanderTest, RefusesWhatASmallerDeviceCouldNotHold) {
    // A device whose storage buffers hold 64 KiB: 5462 vertices of positions at most.
    RingExpander small = expander({.maxStorageRange = 65536});
    EXPECT_EQ(small.storageRange(), 65536u);
    Mesh out;
    EXPECT_TRUE(small.expandAndRead(circles(100, 32), out).ok());  // 3200 vertices: 38400 bytes
    Result<RingExpansionStats> r = small.expandAndRead(circles(200, 32), out);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("76800 bytes"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("65536 bytes"), std::string::npos) << r.error().message;
}

TEST_F(RingExpanderTest, RefusesMalformedRingSets) {
    RingExpander gpu = expander();
    Mesh out;
    RingSet one = circles(2, 16);
    one.rings.pop_back();
    EXPECT_FALSE(gpu.check(one).ok());
    RingSet badSection = circles(4, 16);
    badSection.rings[2].sectionB = 1;  // the table has one shape
    badSection.coaxialCircles = false;
    Result<RingExpansionStats> r = gpu.expandAndRead(badSection, out);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("ring 2"), std::string::npos) << r.error().message;
    RingSet ragged = circles(4, 16);
    ragged.sections.points.pop_back();
    EXPECT_FALSE(gpu.check(ragged).ok());
    RingSet twoPoints = circles(4, 16);
    twoPoints.sections.pointsPerRing = 2;
    EXPECT_FALSE(gpu.check(twoPoints).ok());
}

}  // namespace
}  // namespace sf
