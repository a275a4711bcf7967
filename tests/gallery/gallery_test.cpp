// The gallery in assets/ as a regression suite (issue 6): every project loads, every component generates
// at the chosen frames (first, middle and last of the timeline; the first only for static projects),
// passes the shared mesh property checks, and its counts and geometry hashes match tests/gallery/
// expected.txt. After an intended change, re-record and read the diff of expected.txt to see what moved:
//
//   SKETCHFORM_RECORD_GALLERY=1 ./build/release/tests/gallery/gallery_tests
//
// Hashes are FNV-1a over values quantised to 1e-4 (positions, normals and any vertex colours, in the
// component's local frame) plus the face indices, so float noise far below what a viewer could see does not
// break them, while any change a generator makes to a shape does. A second hash covers the placement (world
// matrix, colour, visibility), so the diff says whether a component changed shape or only moved.
#include "generate/mesh_properties.hpp"

#include <sketchform/anim/easing.hpp>
#include <sketchform/anim/evaluate.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/scene/document.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace sf {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(SKETCHFORM_SOURCE_DIR) / "assets";
const fs::path kExpected = fs::path(SKETCHFORM_SOURCE_DIR) / "tests" / "gallery" / "expected.txt";

// The projects issue 6 asks for; each must exist (the suite covers every .sketchform file in assets/).
const char* const kGallery[] = {"snail", "pumpkin", "gourd",    "pot",      "leg",
                                "biped", "crab",    "porpoise", "run_cycle"};

std::vector<std::string> projectNames() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(kAssets)) {
        if (entry.path().extension() == ".sketchform") names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

Document load(const std::string& name) {
    Result<Document> doc = loadProject(kAssets / (name + ".sketchform"));
    EXPECT_TRUE(doc.ok()) << name << ": " << doc.error().message;
    return doc.ok() ? std::move(doc).value() : Document{};
}

bool animated(const Document& doc) {
    return std::any_of(doc.components().begin(), doc.components().end(),
                       [](const Component& c) { return !c.track.keys.empty(); });
}

// First, middle and last frame of the timeline; just the first for a static project.
std::vector<int> chosenFrames(const Document& doc) {
    const Timeline& t = doc.timeline();
    if (!animated(doc)) return {t.startFrame};
    return {t.startFrame, t.startFrame + (t.endFrame - t.startFrame) / 2, t.endFrame};
}

class Hash {
public:
    void add(std::int64_t v) {
        for (int i = 0; i < 8; ++i) {
            state_ ^= static_cast<std::uint64_t>(v >> (8 * i)) & 0xffu;
            state_ *= 0x100000001b3ull;
        }
    }
    void addQuantised(float v) { add(std::llround(static_cast<double>(v) * 1e4)); }
    void add(glm::vec3 v) {
        addQuantised(v.x);
        addQuantised(v.y);
        addQuantised(v.z);
    }
    [[nodiscard]] std::string hex() const {
        char buffer[17];
        std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(state_));
        return buffer;
    }

private:
    std::uint64_t state_ = 0xcbf29ce484222325ull;
};

std::string meshHash(const Mesh& mesh) {
    Hash h;
    for (glm::vec3 p : mesh.positions) h.add(p);
    for (glm::vec3 n : mesh.normals) h.add(n);
    // Vertex colours (a colour gradient) only where there are any, so meshes without keep their hashes.
    for (glm::vec3 c : mesh.colours) h.add(c);
    if (mesh.topology) {
        for (const auto* indices : {&mesh.topology->quads, &mesh.topology->fans, &mesh.topology->capStartLoop,
                                    &mesh.topology->capEndLoop}) {
            h.add(static_cast<std::int64_t>(indices->size()));
            for (std::uint32_t i : *indices) h.add(i);
        }
    }
    return h.hex();
}

std::string placementHash(const Document& posed, const Component& c) {
    Hash h;
    const glm::mat4 world = posed.worldMatrix(c.id);
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) h.addQuantised(world[col][row]);
    }
    h.add(c.colour);
    h.add(c.visible ? 1 : 0);
    return h.hex();
}

// One line of expected.txt: project, frame, component name, vertices, faces, mesh hash, placement hash,
// separated by tabs (component names hold spaces).
struct Record {
    std::string project;
    int frame = 0;
    std::string component;
    std::size_t vertices = 0;
    std::size_t faces = 0;
    std::string mesh;
    std::string placement;

    [[nodiscard]] std::string key() const {
        return project + "\t" + std::to_string(frame) + "\t" + component;
    }
    [[nodiscard]] std::string line() const {
        return key() + "\t" + std::to_string(vertices) + "\t" + std::to_string(faces) + "\t" + mesh + "\t" +
               placement;
    }
};

// Everything the suite measures of one project at one frame. Failures (evaluation, generation, mesh
// checks) are reported as test failures naming the project, frame and component.
std::vector<Record> measure(const std::string& project, const Document& doc, int frame) {
    std::vector<Record> records;
    Evaluator evaluator;
    const FrameStats stats = evaluator.evaluate(doc, static_cast<float>(frame), 1);
    EXPECT_EQ(stats.failed, 0u) << project << " frame " << frame << ": " << stats.failed
                                << " components failed";
    Result<PosedDocument> posed = poseAt(doc, static_cast<float>(frame));
    if (!posed) {
        ADD_FAILURE() << project << " frame " << frame << ": " << posed.error().message;
        return records;
    }
    for (const std::string& error : posed->errors)
        ADD_FAILURE() << project << " frame " << frame << ": " << error;
    for (const Component& c : posed->document.components()) {
        const std::string where = project + " frame " + std::to_string(frame) + " \"" + c.name + "\"";
        if (const std::string* error = evaluator.error(c.id)) {
            ADD_FAILURE() << where << ": " << *error;
            continue;
        }
        const Mesh* mesh = evaluator.mesh(c.id);
        if (mesh == nullptr || mesh->empty()) {
            ADD_FAILURE() << where << ": no mesh";
            continue;
        }
        test::MeshExpectations expect;
        expect.rings = mesh->topology->rings;
        expect.pointsPerRing = static_cast<std::size_t>(
            c.kind == ComponentKind::Lathe ? c.lathe.pointsPerRing : c.sweep.pointsPerRing);
        const bool closedProfile = c.kind == ComponentKind::Lathe && c.lathe.profile.closed;
        expect.capStart =
            !closedProfile && (c.kind == ComponentKind::Lathe ? c.lathe.capStart : c.sweep.capStart);
        expect.capEnd = !closedProfile && (c.kind == ComponentKind::Lathe ? c.lathe.capEnd : c.sweep.capEnd);
        EXPECT_TRUE(test::checkMeshProperties(*mesh, expect)) << where;
        records.push_back({project, frame, c.name, mesh->vertexCount(), mesh->faceCount(), meshHash(*mesh),
                           placementHash(posed->document, c)});
    }
    return records;
}

std::vector<Record> measureAll() {
    std::vector<Record> all;
    for (const std::string& project : projectNames()) {
        const Document doc = load(project);
        for (int frame : chosenFrames(doc)) {
            std::vector<Record> records = measure(project, doc, frame);
            all.insert(all.end(), records.begin(), records.end());
        }
    }
    return all;
}

// Reads expected.txt; a missing file or a malformed line is an error naming the line and the fix.
Result<std::vector<Record>> readExpected() {
    std::ifstream in(kExpected);
    if (!in) {
        return fail(kExpected.string(),
                    " is missing: record it with SKETCHFORM_RECORD_GALLERY=1 (assets/README.md)");
    }
    std::vector<Record> records;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> fields;
        std::stringstream stream(line);
        for (std::string field; std::getline(stream, field, '\t');) fields.push_back(field);
        Record r;
        char* end = nullptr;
        bool ok = fields.size() == 7;
        if (ok) {
            r.project = fields[0];
            r.frame = static_cast<int>(std::strtol(fields[1].c_str(), &end, 10));
            ok = *end == '\0' && !fields[1].empty();
            r.component = fields[2];
            r.vertices = std::strtoull(fields[3].c_str(), &end, 10);
            ok = ok && *end == '\0' && !fields[3].empty();
            r.faces = std::strtoull(fields[4].c_str(), &end, 10);
            ok = ok && *end == '\0' && !fields[4].empty();
            r.mesh = fields[5];
            r.placement = fields[6];
            ok = ok && r.mesh.size() == 16 && r.placement.size() == 16;
        }
        if (!ok) {
            return fail(
                kExpected.string(), ":", number,
                ": expected 7 tab-separated fields (project, frame, component, vertices, faces, mesh hash, "
                "placement hash); re-record with SKETCHFORM_RECORD_GALLERY=1");
        }
        records.push_back(std::move(r));
    }
    return records;
}

bool recording() {
    const char* value = std::getenv("SKETCHFORM_RECORD_GALLERY");
    return value != nullptr && std::string(value) == "1";
}

TEST(Gallery, EveryRequiredProjectExists) {
    const std::vector<std::string> names = projectNames();
    for (const char* name : kGallery) {
        EXPECT_TRUE(std::find(names.begin(), names.end(), name) != names.end())
            << "assets/" << name << ".sketchform";
    }
}

TEST(Gallery, EveryComponentGeneratesAtEveryFrameOfTheTimeline) {
    // The chosen frames are checked in detail below; this walks every frame (and one past a looping
    // timeline's end) so no frame in between can fail to generate.
    for (const std::string& project : projectNames()) {
        const Document doc = load(project);
        if (!animated(doc)) continue;
        const Timeline& t = doc.timeline();
        Evaluator evaluator;
        for (int frame = t.startFrame; frame <= t.endFrame + (t.loop ? 1 : 0); ++frame) {
            const FrameStats stats = evaluator.evaluate(doc, static_cast<float>(frame), 1);
            EXPECT_EQ(stats.failed, 0u) << project << " frame " << frame;
        }
    }
}

TEST(Gallery, EveryProjectHasAReasonableVertexCount) {
    for (const std::string& project : projectNames()) {
        const Document doc = load(project);
        for (int frame : chosenFrames(doc)) {
            std::size_t total = 0;
            for (const Record& r : measure(project, doc, frame)) total += r.vertices;
            EXPECT_GE(total, 1000u) << project << " frame " << frame;
            EXPECT_LE(total, 100000u) << project << " frame " << frame;
        }
    }
}

TEST(Gallery, CountsAndGeometryMatchTheRecord) {
    const std::vector<Record> actual = measureAll();
    ASSERT_FALSE(actual.empty());
    if (recording()) {
        std::ofstream out(kExpected, std::ios::trunc);
        ASSERT_TRUE(out) << "cannot write " << kExpected;
        out << "# Recorded by tests/gallery/gallery_test.cpp with SKETCHFORM_RECORD_GALLERY=1; do not edit "
               "by hand.\n"
               "# project\tframe\tcomponent\tvertices\tfaces\tmesh hash (positions, normals, faces)\t"
               "placement hash (world matrix, colour, visibility)\n";
        for (const Record& r : actual) out << r.line() << '\n';
        ASSERT_TRUE(out.good()) << "writing " << kExpected << " failed";
        std::printf("gallery_tests: recorded %zu lines into %s\n", actual.size(), kExpected.string().c_str());
        return;
    }
    Result<std::vector<Record>> expected = readExpected();
    ASSERT_TRUE(expected.ok()) << expected.error().message;
    std::map<std::string, Record> byKey;
    for (const Record& r : *expected) {
        EXPECT_TRUE(byKey.emplace(r.key(), r).second) << "expected.txt lists \"" << r.key() << "\" twice";
    }
    const char* hint =
        " (if the change is intended, re-record with SKETCHFORM_RECORD_GALLERY=1 and review the diff)";
    std::set<std::string> seen;
    for (const Record& r : actual) {
        seen.insert(r.key());
        const auto found = byKey.find(r.key());
        if (found == byKey.end()) {
            ADD_FAILURE() << "no recorded values for " << r.project << " frame " << r.frame << " \""
                          << r.component << "\"" << hint;
            continue;
        }
        const Record& e = found->second;
        const std::string where =
            r.project + " frame " + std::to_string(r.frame) + " \"" + r.component + "\"";
        EXPECT_EQ(r.vertices, e.vertices) << where << ": vertex count changed" << hint;
        EXPECT_EQ(r.faces, e.faces) << where << ": face count changed" << hint;
        EXPECT_EQ(r.mesh, e.mesh) << where << ": the generated geometry changed" << hint;
        EXPECT_EQ(r.placement, e.placement)
            << where << ": the placement (world matrix, colour) changed" << hint;
    }
    for (const Record& e : *expected) {
        EXPECT_TRUE(seen.count(e.key()))
            << "expected.txt records " << e.project << " frame " << e.frame << " \"" << e.component
            << "\", which the projects no longer have" << hint;
    }
}

// ---- What each project promises (the paper's figures) ----

std::vector<const Component*> ofKind(const Document& doc, ComponentKind kind) {
    std::vector<const Component*> out;
    for (const Component& c : doc.components()) {
        if (c.kind == kind) out.push_back(&c);
    }
    return out;
}

const Component* named(const Document& doc, const std::string& name) {
    for (const Component& c : doc.components()) {
        if (c.name == name) return &c;
    }
    ADD_FAILURE() << "no component named \"" << name << "\"";
    return nullptr;
}

// World-space positions of a component's mesh at a frame.
std::vector<glm::vec3> worldPositions(const Document& doc, const std::string& name, float frame) {
    Result<PosedDocument> posed = poseAt(doc, frame);
    if (!posed) {
        ADD_FAILURE() << posed.error().message;
        return {};
    }
    const Component* c = named(posed->document, name);
    if (c == nullptr) return {};
    Mesh mesh;
    if (Result<void> ok = generateComponent(*c, mesh); !ok) {
        ADD_FAILURE() << name << ": " << ok.error().message;
        return {};
    }
    const glm::mat4 world = posed->document.worldMatrix(c->id);
    std::vector<glm::vec3> out;
    for (glm::vec3 p : mesh.positions) out.emplace_back(world * glm::vec4(p, 1.0f));
    return out;
}

float lowestY(const std::vector<glm::vec3>& points) {
    float y = 1e30f;
    for (glm::vec3 p : points) y = std::min(y, p.y);
    return y;
}

int depth(const Document& doc, const Component& c) {
    int d = 0;
    for (ComponentId p = c.parent; p != kNoComponent; p = doc.find(p)->parent) ++d;
    return d;
}

TEST(Snail, IsMadeOnlyOfLathesWithASpirallingShell) {
    const Document doc = load("snail");
    EXPECT_TRUE(ofKind(doc, ComponentKind::Sweep).empty());
    EXPECT_GE(doc.size(), 4u);
    const Component* shell = named(doc, "Shell");
    ASSERT_NE(shell, nullptr);
    EXPECT_FALSE(shell->lathe.yOffset.empty());
    EXPECT_FALSE(shell->lathe.zOffset.empty());
    EXPECT_NE(shell->lathe.lean, 0.0f);
}

TEST(Pumpkin, LathesWithLobedCrossSections) {
    const Document doc = load("pumpkin");
    EXPECT_TRUE(ofKind(doc, ComponentKind::Sweep).empty());
    const Component* body = named(doc, "Pumpkin");
    ASSERT_NE(body, nullptr);
    ASSERT_GE(body->lathe.crossSections.size(), 2u);
    for (const CrossSectionKey& key : body->lathe.crossSections) {
        // Lobed: the radius from the centre varies by more than a drawn circle's would.
        float lo = 1e9f, hi = 0.0f;
        for (glm::vec2 p : key.shape.points) {
            lo = std::min(lo, glm::length(p));
            hi = std::max(hi, glm::length(p));
        }
        EXPECT_GT(hi - lo, 0.02f * hi);
    }
}

TEST(Gourd, IsOneLatheWithManyCrossSectionsAndACappedStem) {
    const Document doc = load("gourd");
    ASSERT_EQ(doc.size(), 1u);
    const Component& gourd = doc.components().front();
    EXPECT_EQ(gourd.kind, ComponentKind::Lathe);
    EXPECT_GE(gourd.lathe.crossSections.size(), 8u);
    EXPECT_TRUE(gourd.lathe.capEnd);
}

TEST(Pot, TwoLevelsOfDetailDifferOnlyInSampleLengthAndPointsPerRing) {
    const Document doc = load("pot");
    ASSERT_EQ(doc.size(), 2u);
    Component coarse = doc.components()[0];
    Component fine = doc.components()[1];
    EXPECT_GT(coarse.lathe.sampleLength, fine.lathe.sampleLength);
    EXPECT_LT(coarse.lathe.pointsPerRing, fine.lathe.pointsPerRing);
    // Equal once the two resolution numbers, the name, the id and the placement are set aside.
    coarse.lathe.sampleLength = fine.lathe.sampleLength;
    coarse.lathe.pointsPerRing = fine.lathe.pointsPerRing;
    coarse.transform.translate = fine.transform.translate;
    coarse.name = fine.name;
    coarse.id = fine.id;
    coarse.revision = fine.revision;
    EXPECT_TRUE(coarse == fine);
    Mesh a, b;
    ASSERT_TRUE(generateComponent(doc.components()[0], a).ok());
    ASSERT_TRUE(generateComponent(doc.components()[1], b).ok());
    EXPECT_GT(b.vertexCount(), 20 * a.vertexCount());
}

TEST(Leg, IsOneLatheWithManyCrossSectionsAndAFootOffsetForward) {
    const Document doc = load("leg");
    ASSERT_EQ(doc.size(), 1u);
    const Component& leg = doc.components().front();
    EXPECT_EQ(leg.kind, ComponentKind::Lathe);
    EXPECT_GE(leg.lathe.crossSections.size(), 8u);
    EXPECT_FALSE(leg.lathe.yOffset.empty());
}

TEST(Biped, MixesLathesAndSweepsInAHierarchy) {
    const Document doc = load("biped");
    EXPECT_GE(doc.size(), 12u);
    EXPECT_GE(ofKind(doc, ComponentKind::Lathe).size(), 4u);
    EXPECT_GE(ofKind(doc, ComponentKind::Sweep).size(), 4u);
    int deepest = 0;
    for (const Component& c : doc.components()) deepest = std::max(deepest, depth(doc, c));
    EXPECT_GE(deepest, 2);  // e.g. body -> tail -> flame
    const Component* flame = named(doc, "Flame");
    ASSERT_NE(flame, nullptr);
    EXPECT_EQ(doc.find(flame->parent)->name, "Tail");
}

TEST(Crab, HasTwentyOneComponentsAndBouncesInALoop) {
    const Document doc = load("crab");
    EXPECT_EQ(doc.size(), 21u);
    const Timeline& t = doc.timeline();
    EXPECT_TRUE(t.loop);
    const float first = static_cast<float>(t.startFrame);
    const float middle = static_cast<float>(t.startFrame + (t.endFrame - t.startFrame) / 2);
    // The carapace goes up and comes down.
    const float low = lowestY(worldPositions(doc, "Carapace", first));
    const float high = lowestY(worldPositions(doc, "Carapace", middle));
    EXPECT_GT(high - low, 0.3f);
    // The legs reshape (their curves are keyed) and their tips stay near the ground.
    const std::vector<glm::vec3> legLow = worldPositions(doc, "Right leg 2", first);
    const std::vector<glm::vec3> legHigh = worldPositions(doc, "Right leg 2", middle);
    ASSERT_EQ(legLow.size(), legHigh.size());
    EXPECT_NE(legLow, legHigh);
    EXPECT_NEAR(lowestY(legLow), lowestY(legHigh), 0.15f);
    EXPECT_NEAR(lowestY(legLow), 0.0f, 0.2f);
    // Seamless loop: the frame after the last is the first again.
    Result<PosedDocument> a = poseAt(doc, first);
    Result<PosedDocument> b = poseAt(doc, static_cast<float>(t.endFrame + 1));
    ASSERT_TRUE(a.ok() && b.ok());
    for (std::size_t i = 0; i < doc.size(); ++i) {
        EXPECT_TRUE(inputsOf(a->document.components()[i]) == inputsOf(b->document.components()[i]))
            << doc.components()[i].name;
    }
}

TEST(Porpoise, GoesFromCalmToAghastWithTwoKeysAndADrawnOvershootingEasing) {
    const Document doc = load("porpoise");
    const Component* body = named(doc, "Body");
    ASSERT_NE(body, nullptr);
    ASSERT_EQ(body->track.keys.size(), 2u);
    const Easing& easing = body->track.keys[0].easing;
    EXPECT_EQ(easing.kind, EasingKind::Drawn);
    ASSERT_TRUE(validateEasing(easing).ok());
    float peak = 0.0f;
    for (int i = 0; i <= 100; ++i) peak = std::max(peak, ease(easing, static_cast<float>(i) / 100.0f));
    EXPECT_GT(peak, 1.1f) << "the drawn easing should overshoot (bounce past the aghast pose)";
    for (const Component& c : doc.components()) EXPECT_EQ(c.track.keys.size(), 2u) << c.name;
    // The body's shape changes between the keys, not only its placement.
    const std::vector<glm::vec3> calm = worldPositions(doc, "Body", body->track.keys[0].frame);
    const std::vector<glm::vec3> aghast = worldPositions(doc, "Body", body->track.keys[1].frame);
    EXPECT_NE(calm, aghast);
}

TEST(RunCycle, HasTwoKeysAndTheMiddlePoseComesOnlyFromInterpolation) {
    const Document doc = load("run_cycle");
    const Timeline& t = doc.timeline();
    const float middle = static_cast<float>(t.startFrame + (t.endFrame - t.startFrame) / 2);
    int animatedParts = 0;
    for (const Component& c : doc.components()) {
        if (c.track.keys.empty()) continue;
        ++animatedParts;
        ASSERT_EQ(c.track.keys.size(), 2u) << c.name;
        EXPECT_EQ(c.track.keys[0].frame, static_cast<float>(t.startFrame)) << c.name;
        EXPECT_EQ(c.track.keys[1].frame, static_cast<float>(t.endFrame)) << c.name;
    }
    EXPECT_GE(animatedParts, 8);
    // Frame by frame, a foot passes through a pose that neither key holds.
    for (const char* part : {"Left shoe", "Right shoe", "Left forearm"}) {
        const std::vector<glm::vec3> a = worldPositions(doc, part, static_cast<float>(t.startFrame));
        const std::vector<glm::vec3> m = worldPositions(doc, part, middle);
        const std::vector<glm::vec3> b = worldPositions(doc, part, static_cast<float>(t.endFrame));
        EXPECT_NE(m, a) << part;
        EXPECT_NE(m, b) << part;
        EXPECT_NE(a, b) << part;
    }
}

}  // namespace
}  // namespace sf
