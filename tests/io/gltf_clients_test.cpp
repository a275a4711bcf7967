// The glTF export checked by real clients (issue 11): the Khronos glTF Validator passes every file with
// no error and no warning; three.js (GLTFLoader + AnimationMixer, in Node.js) and Blender 3.4 (its own
// importer, in background mode) play the animated examples, and what they show at sampled frames is
// Sketchform's OBJ export of that frame within the tolerance. The clients are installed by
// cmake/install-deps.sh (Node.js and npm from Debian, the npm packages from tests/gltf's lockfile);
// a missing client fails the test with the reason, except Blender, which the install script may skip
// (SKETCHFORM_NO_BLENDER=1, as for the OBJ import test).
#include "io/io_fixtures.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/io/gltf.hpp>
#include <sketchform/io/obj.hpp>
#include <sketchform/io/project.hpp>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

namespace sf {
namespace {

using test::ScratchDir;

const std::string kSource = SKETCHFORM_SOURCE_DIR;

Document example(const std::string& name) {
    Result<Document> doc = loadProject(kSource + "/assets/" + name + ".sketchform");
    EXPECT_TRUE(doc.ok()) << (doc ? "" : doc.error().message);
    return doc ? std::move(*doc) : Document{};
}

std::string quote(const std::string& text) {
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// Runs a shell command with its output in `log`; returns its exit status.
int run(const std::string& command, const std::filesystem::path& log) {
    const int status = std::system((command + " > " + quote(log.string()) + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Node.js and the npm packages must be there: the install script brings them.
void requireNodeClients() {
    ASSERT_EQ(std::system("command -v node >/dev/null 2>&1"), 0)
        << "Node.js is not installed; run cmake/install-deps.sh (it installs Debian's nodejs and npm)";
    for (const char* package : {"gltf-validator", "three"}) {
        ASSERT_TRUE(
            std::filesystem::exists(kSource + "/tests/gltf/node_modules/" + package + "/package.json"))
            << "the npm package " << package
            << " is missing from tests/gltf/node_modules; run cmake/install-deps.sh";
    }
}

// A scene with what the examples lack: a mirror, a component that blinks (its child stays), and one
// whose topology changes between its keys.
Document featureScene() {
    Document doc;
    Component arm = test::cappedLathe("Arm", 12);
    arm.transform.translate = {2.0f, 1.0f, 0.5f};
    arm.transform.rotateDegrees = {0.0f, 20.0f, 30.0f};
    Key a{1.0f, {arm.lathe, arm.sweep, arm.transform, arm.colour, true}, {}};
    Key b = a;
    b.frame = 12.0f;
    b.inputs.lathe.profile.points[1].y = 1.6f;
    b.inputs.transform.rotateDegrees.z = 60.0f;
    arm.track.keys = {a, b};
    arm.track.constantTopology = true;
    const ComponentId source = *doc.add(arm);
    Component mirror;
    mirror.name = "Other arm";
    mirror.kind = arm.kind;
    mirror.lathe = arm.lathe;
    mirror.mirrorOf = source;
    mirror.colour = {0.2f, 0.3f, 0.9f};
    EXPECT_TRUE(doc.add(mirror).ok());

    Component blink = test::cappedLathe("Blink", 10);
    blink.transform.translate = {0.0f, 3.0f, 0.0f};
    Key on{1.0f, {blink.lathe, blink.sweep, blink.transform, blink.colour, true}, {}};
    Key off = on;
    off.frame = 8.0f;
    off.inputs.visible = false;
    blink.track.keys = {on, off};
    const ComponentId blinkId = *doc.add(blink);
    Component child = test::cappedLathe("Blink child", 8);
    child.parent = blinkId;
    child.transform.translate = {0.0f, 1.0f, 0.0f};
    EXPECT_TRUE(doc.add(child).ok());

    Component grow = test::cappedLathe("Grow", 8);
    grow.transform.translate = {-3.0f, 0.0f, 0.0f};
    Key small{1.0f, {grow.lathe, grow.sweep, grow.transform, grow.colour, true}, {}};
    Key big = small;
    big.frame = 12.0f;
    big.inputs.lathe.pointsPerRing = 20;
    big.inputs.lathe.profile.points.back().y = 1.5f;
    grow.track.keys = {small, big};
    EXPECT_TRUE(doc.add(grow).ok());
    doc.setTimeline({24.0f, 1, 12, false});
    return doc;
}

struct Case {
    std::string name;
    Document doc;
};

std::vector<Case> animatedCases() {
    std::vector<Case> cases;
    for (const char* name : {"crab", "porpoise", "run_cycle"}) cases.push_back({name, example(name)});
    cases.push_back({"features", featureScene()});
    return cases;
}

// Frames to compare: the ends, the middle, and frames between keys.
std::vector<int> sampledFrames(const Timeline& t) {
    const int first = t.startFrame, last = t.endFrame;
    std::set<int> frames = {first, first + 1, (first + last) / 2, (first + last) / 2 + 1, last - 1, last};
    std::vector<int> out;
    for (int f : frames) {
        if (f >= first && f <= last) out.push_back(f);
    }
    return out;
}

// Writes the OBJ of each sampled frame; returns "TIME=path" (seconds) or "FRAMEOFFSET=path" pairs.
std::string objPairs(const Case& c, const ScratchDir& dir, bool seconds) {
    std::string pairs;
    const Timeline& t = c.doc.timeline();
    for (const int f : sampledFrames(t)) {
        Result<PosedDocument> posed = poseAt(c.doc, static_cast<float>(f));
        EXPECT_TRUE(posed.ok());
        if (!posed) continue;
        const std::filesystem::path obj = dir / (c.name + "_" + std::to_string(f) + ".obj");
        EXPECT_TRUE(exportObj(posed->document, obj).ok());
        char key[64];
        if (seconds) {
            std::snprintf(key, sizeof key, "%.9g", static_cast<double>(f - t.startFrame) / t.framesPerSecond);
        } else {
            std::snprintf(key, sizeof key, "%d", f - t.startFrame);
        }
        pairs += " " + quote(std::string(key) + "=" + obj.string());
    }
    return pairs;
}

TEST(GltfClients, KhronosValidatorPassesEveryExampleWithNoErrorOrWarning) {
    requireNodeClients();
    ScratchDir dir;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kSource + "/assets")) {
        if (entry.path().extension() != ".sketchform") continue;
        const Document doc = example(entry.path().stem().string());
        const std::string stem = entry.path().stem().string();
        ASSERT_GT(doc.size(), 0u) << stem;
        files.push_back(dir / (stem + ".glb"));
        ASSERT_TRUE(exportGltf(doc, files.back()).ok()) << stem;
        files.push_back(dir / (stem + ".gltf"));
        ASSERT_TRUE(exportGltf(doc, files.back()).ok()) << stem;
        if (doc.timeline().endFrame > doc.timeline().startFrame) {
            GltfOptions still;
            still.frame = static_cast<float>(doc.timeline().endFrame);
            files.push_back(dir / (stem + "_still.glb"));
            ASSERT_TRUE(exportGltf(doc, files.back(), still).ok()) << stem;
        }
    }
    ASSERT_GE(files.size(), 13u * 2);
    files.push_back(dir / "synthetic.glb");
    ASSERT_TRUE(exportGltf(syntheticScene(), files.back()).ok());
    files.push_back(dir / "features.glb");
    ASSERT_TRUE(exportGltf(featureScene(), files.back()).ok());
    // Subdivided (export --subdivide 2): the animated crab, every component at level 2.
    Document crab = example("crab");
    setSubdivisionEverywhere(crab, 2);
    files.push_back(dir / "crab_subdivided.glb");
    Result<GltfExportReport> subdivided = exportGltf(crab, files.back());
    ASSERT_TRUE(subdivided.ok());
    EXPECT_TRUE(subdivided->errors.empty()) << subdivided->errors.front();

    std::string command = "node " + quote(kSource + "/tests/gltf/validate.mjs");
    for (const auto& f : files) command += " " + quote(f.string());
    const int status = run(command, dir / "validator.log");
    const std::string log = test::slurp(dir / "validator.log");
    EXPECT_EQ(status, 0) << log;
    for (const auto& f : files) {
        EXPECT_NE(log.find(f.string() + ": 0 errors, 0 warnings"), std::string::npos) << f << "\n" << log;
    }
}

TEST(GltfClients, ThreeJsPlaysEveryAnimatedExampleAsSketchformDoes) {
    requireNodeClients();
    ScratchDir dir;
    for (const Case& c : animatedCases()) {
        SCOPED_TRACE(c.name);
        const std::filesystem::path glb = dir / (c.name + ".glb");
        ASSERT_TRUE(exportGltf(c.doc, glb).ok());
        const std::string command = "node " + quote(kSource + "/tests/gltf/three_check.mjs") + " " +
                                    quote(glb.string()) + " 0.001" + objPairs(c, dir, true);
        const int status = run(command, dir / (c.name + "-three.log"));
        const std::string log = test::slurp(dir / (c.name + "-three.log"));
        EXPECT_EQ(status, 0) << log;
        EXPECT_EQ(log.find("off by"), std::string::npos) << log;
        EXPECT_NE(log.find("worst"), std::string::npos) << "three.js compared nothing:\n" << log;
    }
}

TEST(GltfClients, BlenderImportsEveryAnimatedExampleWithItsHierarchyAndPlaysIt) {
    if (std::system("command -v blender >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "Blender is not installed (no `blender` on PATH; SKETCHFORM_NO_BLENDER=1 skips it)";
    }
    ScratchDir dir;
    for (const Case& c : animatedCases()) {
        SCOPED_TRACE(c.name);
        const std::filesystem::path glb = dir / (c.name + ".glb");
        ASSERT_TRUE(exportGltf(c.doc, glb).ok());
        char fps[32];
        std::snprintf(fps, sizeof fps, "%g", static_cast<double>(c.doc.timeline().framesPerSecond));
        const std::string command = "blender -b --factory-startup --python-exit-code 1 --python " +
                                    quote(kSource + "/tests/io/blender_gltf_check.py") + " -- " +
                                    quote(glb.string()) + " " + fps + " 0.001" + objPairs(c, dir, false);
        const int status = run(command, dir / (c.name + "-blender.log"));
        const std::string log = test::slurp(dir / (c.name + "-blender.log"));
        EXPECT_EQ(status, 0) << log;
        EXPECT_EQ(log.find("SKETCHFORM_MISMATCH"), std::string::npos) << log;
        std::size_t frames = 0;
        for (std::size_t at = log.find("SKETCHFORM_FRAME"); at != std::string::npos;
             at = log.find("SKETCHFORM_FRAME", at + 1)) {
            ++frames;
        }
        EXPECT_EQ(frames, sampledFrames(c.doc.timeline()).size()) << log;
        // The node names and hierarchy are the Document's (a mirror is a root).
        for (const Component& component : c.doc.components()) {
            const Component* parent =
                component.parent != kNoComponent ? c.doc.find(component.parent) : nullptr;
            const std::string line =
                "SKETCHFORM_NODE " + component.name + "|" + (parent ? parent->name : "") + "|";
            EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;
        }
    }
}

}  // namespace
}  // namespace sf
