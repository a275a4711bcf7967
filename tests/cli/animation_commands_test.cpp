// The animation side of the command line, run as a user would: `export --frame N`, `export --frames
// A-B` and `bench`, on an animated project written by the test and on the synthetic scene.
#include "run_process.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/io/project.hpp>

#include <gtest/gtest.h>

// rapidjson in a namespace of its own: sf_io, linked into this test, compiles rapidjson with
// RAPIDJSON_ASSERT defined to throw, and the same inline templates compiled here with the default
// assert() would be an ODR violation (the linker keeps one copy for both, and the loader's tests then
// abort on an assert() meant to be an exception).
#define RAPIDJSON_NAMESPACE sketchform_test_rapidjson
#define RAPIDJSON_NAMESPACE_BEGIN namespace sketchform_test_rapidjson {
#define RAPIDJSON_NAMESPACE_END }
#include <rapidjson/document.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#ifndef SKETCHFORM_EXE
#error "SKETCHFORM_EXE must be the path of the built sketchform executable (tests/cli/CMakeLists.txt)"
#endif

namespace sf {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::ProcessResult;
using test::ScratchDir;

ProcessResult sketchform(const std::vector<std::string>& args) {
    return test::runProcess(SKETCHFORM_EXE, args);
}

Component cylinder(const std::string& name, float radius) {
    Component c;
    c.name = name;
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = {{0.0f, radius}, {2.0f, radius}};
    c.lathe.sampleLength = 0.5f;
    c.lathe.pointsPerRing = 12;
    return c;
}

// Three components: "grower" (radius 1 at frame 1 to radius 2 at frame 11, linear), "mover" (moves
// +10 in z from frame 1 to 11, same shape) and "still" (no keys).
fs::path writeAnimatedProject(const fs::path& dir) {
    Document doc;
    Component grower = cylinder("grower", 1.0f);
    Component big = grower;
    big.lathe.profile.points = {{0.0f, 2.0f}, {2.0f, 2.0f}};
    grower.track.keys = {Key{1.0f, inputsOf(grower), {}}, Key{11.0f, inputsOf(big), {}}};
    EXPECT_TRUE(doc.add(grower).ok());

    Component mover = cylinder("mover", 0.5f);
    mover.transform.translate = {0.0f, 0.0f, 5.0f};
    Component moved = mover;
    moved.transform.translate = {0.0f, 0.0f, 15.0f};
    mover.track.keys = {Key{1.0f, inputsOf(mover), {}}, Key{11.0f, inputsOf(moved), {}}};
    EXPECT_TRUE(doc.add(mover).ok());

    Component still = cylinder("still", 0.25f);
    still.transform.translate = {0.0f, 0.0f, -5.0f};
    EXPECT_TRUE(doc.add(still).ok());

    Timeline timeline;
    timeline.startFrame = 1;
    timeline.endFrame = 11;
    doc.setTimeline(timeline);
    const fs::path path = dir / "anim.sketchform";
    EXPECT_TRUE(saveProject(doc, path).ok());
    return path;
}

// The vertices of each `o` object of an OBJ file, by object name.
struct ObjObject {
    std::string name;
    std::vector<glm::vec3> vertices;
};
std::vector<ObjObject> readObjects(const fs::path& path) {
    std::ifstream in(path);
    std::vector<ObjObject> objects;
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("o ")) {
            objects.push_back({line.substr(2), {}});
        } else if (line.starts_with("v ") && !objects.empty()) {
            std::istringstream values(line.substr(2));
            glm::vec3 v;
            values >> v.x >> v.y >> v.z;
            objects.back().vertices.push_back(v);
        }
    }
    return objects;
}

const ObjObject* find(const std::vector<ObjObject>& objects, const std::string& name) {
    auto it =
        std::find_if(objects.begin(), objects.end(), [&](const ObjObject& o) { return o.name == name; });
    return it == objects.end() ? nullptr : &*it;
}

// Largest distance of an object's vertices from its own axis line (x axis through its centre in y, z).
float radius(const ObjObject& object) {
    glm::vec3 centre(0.0f);
    for (const glm::vec3& v : object.vertices) centre += v;
    centre /= static_cast<float>(object.vertices.size());
    float r = 0.0f;
    for (const glm::vec3& v : object.vertices) r = std::max(r, std::hypot(v.y - centre.y, v.z - centre.z));
    return r;
}

float meanZ(const ObjObject& object) {
    float z = 0.0f;
    for (const glm::vec3& v : object.vertices) z += v.z;
    return z / static_cast<float>(object.vertices.size());
}

TEST(CliAnimation, ExportAtAFrameWritesTheSceneAsItIsAtThatFrame) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    struct Case {
        std::string frame;
        float radius;
        float moverZ;
    };
    for (const Case& c : {Case{"1", 1.0f, 5.0f}, Case{"6", 1.5f, 10.0f}, Case{"11", 2.0f, 15.0f},
                          Case{"3.5", 1.25f, 7.5f}, Case{"40", 2.0f, 15.0f}, Case{"-3", 1.0f, 5.0f}}) {
        SCOPED_TRACE("frame " + c.frame);
        const fs::path out = scratch.path() / ("frame" + c.frame + ".obj");
        const ProcessResult result =
            sketchform({"export", project.string(), "--frame", c.frame, "-o", out.string()});
        ASSERT_EQ(result.exitCode, 0) << result.err;
        const std::vector<ObjObject> objects = readObjects(out);
        ASSERT_EQ(objects.size(), 3u);
        ASSERT_NE(find(objects, "grower"), nullptr);
        EXPECT_NEAR(radius(*find(objects, "grower")), c.radius, 1e-4f);
        EXPECT_NEAR(meanZ(*find(objects, "mover")), c.moverZ, 1e-4f);
        EXPECT_NEAR(meanZ(*find(objects, "still")), -5.0f, 1e-4f);
    }
}

TEST(CliAnimation, ExportWithoutAFrameWritesTheSavedInputs) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path out = scratch.path() / "saved.obj";
    const ProcessResult result = sketchform({"export", project.string(), "-o", out.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::vector<ObjObject> objects = readObjects(out);
    ASSERT_NE(find(objects, "grower"), nullptr);
    EXPECT_NEAR(radius(*find(objects, "grower")), 1.0f, 1e-4f);  // the component's own profile
}

TEST(CliAnimation, ExportFramesWritesOneNumberedFilePerFrame) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path out = scratch.path() / "seq" / "walk.obj";
    fs::create_directories(out.parent_path());
    const ProcessResult result =
        sketchform({"export", project.string(), "--frames", "1-11", "-o", out.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << "no progress bar or noise when stderr is not a terminal: "
                                    << result.err;
    EXPECT_TRUE(contains(result.out, "wrote 11 frames")) << result.out;
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(out.parent_path()))
        names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    ASSERT_EQ(names.size(), 22u);
    EXPECT_EQ(names.front(), "walk_0001.mtl");
    EXPECT_EQ(names[1], "walk_0001.obj");
    EXPECT_EQ(names.back(), "walk_0011.obj");
    for (int f = 1; f <= 11; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "walk_%04d.obj", f);
        const std::vector<ObjObject> objects = readObjects(out.parent_path() / name);
        ASSERT_NE(find(objects, "grower"), nullptr) << name;
        EXPECT_NEAR(radius(*find(objects, "grower")), 1.0f + 0.1f * static_cast<float>(f - 1), 1e-4f) << name;
    }
}

TEST(CliAnimation, ExportFramesIntoAFolderNamesFilesAfterTheProject) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path dir = scratch.path() / "new" / "frames";
    const ProcessResult result =
        sketchform({"export", project.string(), "--frames", "9-10", "-o", dir.string() + "/"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(fs::exists(dir / "anim_0009.obj"));
    EXPECT_TRUE(fs::exists(dir / "anim_0010.obj"));
    EXPECT_TRUE(fs::exists(dir / "anim_0010.mtl"));
}

TEST(CliAnimation, ExportFramesStopsAtAWriteErrorAndSaysWhere) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path blocker = scratch.path() / "file";
    std::ofstream(blocker) << "not a folder";
    const ProcessResult result =
        sketchform({"export", project.string(), "--frames", "1-3", "-o", (blocker / "x.obj").string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "frame 1")) << result.err;
    EXPECT_TRUE(contains(result.err, "0 earlier frames were written")) << result.err;
}

TEST(CliAnimation, RejectsBadFramesAndWritesNothing) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path out = scratch.path() / "out.obj";
    const std::vector<std::vector<std::string>> cases = {
        {"--frame", "abc"},
        {"--frame", "nan"},
        {"--frame", "1e9"},
        {"--frame", ""},
        {"--frames", "3-1"},
        {"--frames", "5"},
        {"--frames", "a-b"},
        {"--frames", "1-"},
        {"--frames", "1-2.5"},
        {"--frame", "1", "--frames", "1-2"},
        {"--frames=1-2", "--frames", "3-4"},
    };
    for (const std::vector<std::string>& extra : cases) {
        std::vector<std::string> args = {"export", project.string(), "-o", out.string()};
        args.insert(args.end(), extra.begin(), extra.end());
        SCOPED_TRACE(extra.front() + " " + (extra.size() > 1 ? extra[1] : ""));
        const ProcessResult result = sketchform(args);
        EXPECT_EQ(result.exitCode, 2) << result.err;
        EXPECT_TRUE(contains(result.err, "--frame")) << result.err;
        EXPECT_FALSE(fs::exists(out));
    }
}

sketchform_test_rapidjson::Document parseJson(const std::string& text) {
    sketchform_test_rapidjson::Document json;
    json.Parse(text.c_str());
    EXPECT_FALSE(json.HasParseError()) << text;
    EXPECT_TRUE(json.IsObject()) << text;
    return json;
}

TEST(CliAnimation, BenchSyntheticRegeneratesEveryComponentEveryFrame) {
    const ProcessResult result =
        sketchform({"bench", "--synthetic", "5", "--frames", "12", "--threads", "2", "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), 1) << "one JSON object, one line";
    const sketchform_test_rapidjson::Document json = parseJson(result.out);
    ASSERT_TRUE(json.IsObject());
    for (const char* key :
         {"scene", "components", "frames", "threads", "first_frame_ms", "min_ms", "median_ms", "max_ms",
          "mean_ms", "regenerated_min", "regenerated_median", "regenerated_max", "vertices_per_frame_median",
          "vertices_per_second", "failed_max", "peak_memory_mib"}) {
        EXPECT_TRUE(json.HasMember(key)) << key;
    }
    EXPECT_EQ(json["components"].GetUint(), 5u);
    EXPECT_EQ(json["frames"].GetUint(), 12u);
    EXPECT_EQ(json["threads"].GetUint(), 2u);
    EXPECT_EQ(json["regenerated_min"].GetDouble(), 5.0);
    EXPECT_EQ(json["regenerated_max"].GetDouble(), 5.0);
    EXPECT_EQ(json["vertices_per_frame_median"].GetDouble(), 5.0 * 200 * 64);
    EXPECT_GT(json["median_ms"].GetDouble(), 0.0);
    EXPECT_LE(json["min_ms"].GetDouble(), json["median_ms"].GetDouble());
    EXPECT_LE(json["median_ms"].GetDouble(), json["max_ms"].GetDouble());
    EXPECT_GT(json["vertices_per_second"].GetDouble(), 0.0);
    EXPECT_GT(json["peak_memory_mib"].GetDouble(), 1.0);
    EXPECT_EQ(json["failed_max"].GetUint(), 0u);
}

TEST(CliAnimation, BenchSubdividesAndSavesTheSceneItMeasured) {
    const ScratchDir scratch;
    const std::filesystem::path saved = scratch.path() / "synthetic.sketchform";
    const ProcessResult result = sketchform({"bench", "--synthetic", "3", "--frames", "2", "--threads", "1",
                                             "--subdivide", "1", "--json", "--save", saved.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const sketchform_test_rapidjson::Document json = parseJson(result.out);
    ASSERT_TRUE(json.IsObject());
    // Level 1 of a 200 x 64 lathe: more than four times the grid's vertices less the seam's.
    EXPECT_GT(json["vertices_per_frame_median"].GetDouble(), 3.0 * 4 * 199 * 64);
    EXPECT_NE(std::string(json["scene"].GetString()).find("subdivision level 1"), std::string::npos);
    Result<Document> doc = loadProject(saved);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    ASSERT_EQ(doc->size(), 3u);
    for (const Component& c : doc->components()) {
        EXPECT_EQ(c.subdivision, 1);
        EXPECT_EQ(c.track.keys.size(), 2u) << "the animation is saved too";
    }
    // Never over the project it measures (as export never writes over its input).
    std::ifstream in(saved);
    const std::string before((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const ProcessResult onto =
        sketchform({"bench", saved.string(), "--frames", "1", "--subdivide", "2", "--save", saved.string()});
    EXPECT_EQ(onto.exitCode, 2) << onto.err;
    EXPECT_NE(onto.err.find("it is the project benchmarked"), std::string::npos) << onto.err;
    std::ifstream again(saved);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()), before);
    const ProcessResult unwritable =
        sketchform({"bench", "--synthetic", "1", "--frames", "1", "--save", "/nonexistent-dir/x.sketchform"});
    EXPECT_EQ(unwritable.exitCode, 1);
    EXPECT_NE(unwritable.err.find("/nonexistent-dir/x.sketchform"), std::string::npos) << unwritable.err;
}

TEST(CliAnimation, BenchOfAProjectRegeneratesOnlyWhatChanges) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    // The timeline is 1..11: the default plays frames 2..11 and then 1, where the grower's inputs are the
    // first key's, different from frame 11's: it regenerates at every frame; the mover only moves.
    const ProcessResult result = sketchform({"bench", project.string(), "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const sketchform_test_rapidjson::Document json = parseJson(result.out);
    ASSERT_TRUE(json.IsObject());
    EXPECT_EQ(json["frames"].GetUint(), 11u);
    EXPECT_EQ(json["regenerated_min"].GetDouble(), 1.0);
    EXPECT_EQ(json["regenerated_max"].GetDouble(), 1.0);
}

TEST(CliAnimation, BenchPrintsAReadableReport) {
    const ProcessResult result = sketchform({"bench", "--synthetic", "3", "--frames", "4", "--threads", "1"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* part :
         {"3 components, 4 frames", "1 thread", "first frame: 3 generated", "frame time: min ", "median ",
          "regenerated per frame: min 3, median 3, max 3 of 3", "38400 per frame (median)",
          "peak memory: "}) {
        EXPECT_TRUE(contains(result.out, part)) << part << "\n" << result.out;
    }
}

TEST(CliAnimation, BenchRejectsBadArguments) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const std::vector<std::vector<std::string>> usage = {
        {"bench"},
        {"bench", "--synthetic", "0"},
        {"bench", "--synthetic", "-4"},
        {"bench", "--synthetic", "many"},
        {"bench", "--synthetic", "1000000000"},
        {"bench", project.string(), "--synthetic", "3"},
        {"bench", "--synthetic", "3", "--threads", "0"},
        {"bench", "--synthetic", "3", "--frames", "0"},
        {"bench", "--synthetic", "3", "--frames", "1-4"},
        {"bench", "--synthetic", "3", "-o", "x.obj"},
        {"export", project.string(), "-o", "x.obj", "--json"},
        {"info", project.string(), "--threads", "2"},
    };
    for (const std::vector<std::string>& args : usage) {
        SCOPED_TRACE(args.size() > 2 ? args[1] + " " + args[2] : args[0]);
        const ProcessResult result = sketchform(args);
        EXPECT_EQ(result.exitCode, 2) << result.err;
        EXPECT_TRUE(result.out.empty()) << result.out;
        EXPECT_TRUE(contains(result.err, "--help")) << result.err;
    }
    const ProcessResult missing = sketchform({"bench", (scratch.path() / "nope.sketchform").string()});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.err, "nope.sketchform")) << missing.err;
}

ProcessResult sketchformValidated(const std::vector<std::string>& args) {
    return test::runValidated(SKETCHFORM_EXE, args);
}

TEST(CliAnimation, BenchRenderUploadsOnlyWhatChanged) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const ProcessResult result = sketchformValidated(
        {"bench", project.string(), "--render", "--readback", "--size", "64x48", "--frames", "4", "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const sketchform_test_rapidjson::Document json = parseJson(result.out);
    ASSERT_TRUE(json.IsObject());
    for (const char* key : {"device", "width", "height", "readback", "render_min_ms", "render_median_ms",
                            "render_max_ms", "frame_median_ms", "uploaded_bytes_median"}) {
        EXPECT_TRUE(json.HasMember(key)) << key;
    }
    EXPECT_EQ(json["width"].GetUint(), 64u);
    EXPECT_TRUE(json["readback"].GetBool());
    EXPECT_GT(json["render_median_ms"].GetDouble(), 0.0);
    // The grower's mesh changes every frame, so something is uploaded; the static scene below uploads
    // nothing at all after its first frame.
    const double uploaded = json["uploaded_bytes_median"].GetDouble();
    EXPECT_GT(uploaded, 0.0);

    const fs::path still = scratch.path() / "still.sketchform";
    Document doc;
    Component c = cylinder("still", 1.0f);
    ASSERT_TRUE(doc.add(c).ok());
    ASSERT_TRUE(saveProject(doc, still).ok());
    const ProcessResult staticRun = sketchformValidated(
        {"bench", still.string(), "--render", "--size", "32x32", "--frames", "3", "--json"});
    ASSERT_EQ(staticRun.exitCode, 0) << staticRun.err;
    const sketchform_test_rapidjson::Document quiet = parseJson(staticRun.out);
    ASSERT_TRUE(quiet.IsObject());
    EXPECT_EQ(quiet["uploaded_bytes_median"].GetDouble(), 0.0) << "a static scene uploads nothing per frame";
    EXPECT_STREQ(quiet["detail"].GetString(), "screen") << "bench --render is at screen detail by default";
    EXPECT_LT(quiet["uploaded_bytes_median"].GetDouble(), uploaded);
}

// Issue 13: bench --render is at screen detail unless told otherwise, and says so; full detail draws
// every triangle, screen detail far fewer of the 21 lathes at 320x180, in both sample counts.
TEST(CliAnimation, BenchRenderIsAtScreenDetailByDefault) {
    auto bench = [](std::vector<std::string> extra) {
        std::vector<std::string> args = {"bench",     "--synthetic", "21",       "--render",
                                         "--size",    "320x180",     "--frames", "4",
                                         "--threads", "2",           "--json"};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult result = sketchformValidated(args);
        EXPECT_EQ(result.exitCode, 0) << result.err;
        return parseJson(result.out);
    };
    const auto screen = bench({});
    const auto full = bench({"--detail", "full", "--samples", "1"});
    ASSERT_TRUE(screen.IsObject() && full.IsObject());
    EXPECT_STREQ(screen["detail"].GetString(), "screen");
    EXPECT_EQ(screen["samples"].GetUint(), 4u);
    EXPECT_STREQ(full["detail"].GetString(), "full");
    EXPECT_EQ(full["samples"].GetUint(), 1u);
    EXPECT_EQ(full["triangles_median"].GetDouble(), 537516.0) << "every triangle of the 21 lathes";
    EXPECT_LT(screen["triangles_median"].GetDouble() * 10.0, full["triangles_median"].GetDouble());
    EXPECT_EQ(screen["failed_max"].GetUint(), 0u);
    EXPECT_EQ(screen["regenerated_min"].GetDouble(), 21.0) << "every animated lathe, every frame";
}

// The static layer: with 5 of 6 lathes still and the camera at rest, bench --render draws the 5 once and
// then only the animated one each frame (reported as from_layer); --static-layer off draws all 6, and so
// does an orbit.
TEST(CliAnimation, BenchRenderDrawsStillComponentsOnceUnlessTheStaticLayerIsOff) {
    auto bench = [](std::string layer, std::string orbit = "0") {
        const ProcessResult result =
            sketchformValidated({"bench", "--synthetic", "6", "--animated", "1", "--render", "--detail",
                                 "full", "--size", "160x90", "--frames", "6", "--threads", "2", "--json",
                                 "--static-layer", layer, "--orbit", orbit});
        EXPECT_EQ(result.exitCode, 0) << result.err;
        return parseJson(result.out);
    };
    const auto kept = bench("auto");
    const auto off = bench("off");
    ASSERT_TRUE(kept.IsObject() && off.IsObject());
    EXPECT_STREQ(kept["static_layer"].GetString(), "auto");
    EXPECT_STREQ(off["static_layer"].GetString(), "off");
    EXPECT_EQ(kept["from_layer_median"].GetDouble(), 5.0);
    EXPECT_EQ(off["from_layer_median"].GetDouble(), 0.0);
    EXPECT_EQ(off["triangles_median"].GetDouble(), 6.0 * kept["triangles_median"].GetDouble())
        << "six lathes of the same size drawn, against the animated one";
    // --orbit: the camera never rests, so every frame draws everything.
    const auto orbit = bench("auto", "3");
    ASSERT_TRUE(orbit.IsObject());
    EXPECT_EQ(orbit["orbit_degrees"].GetDouble(), 3.0);
    EXPECT_EQ(orbit["from_layer_median"].GetDouble(), 0.0);
    EXPECT_EQ(orbit["triangles_median"].GetDouble(), off["triangles_median"].GetDouble());
}

TEST(CliAnimation, BenchRenderAtThePreviewLevelOfDetailPlaysEveryFrame) {
    // Which levels it picks depends on this machine's speed (the frame budget): what is fixed is that
    // every frame is evaluated and drawn, nothing fails, and the report says it was a preview.
    const ProcessResult result = sketchformValidated(
        {"bench", "--synthetic", "4", "--render", "--preview", "--size", "64x48", "--frames", "6", "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const sketchform_test_rapidjson::Document json = parseJson(result.out);
    ASSERT_TRUE(json.IsObject());
    EXPECT_STREQ(json["detail"].GetString(), "preview");
    EXPECT_EQ(json["frames"].GetUint(), 6u);
    EXPECT_EQ(json["failed_max"].GetUint(), 0u);
    EXPECT_GT(json["triangles_median"].GetDouble(), 0.0);
    EXPECT_GE(json["regenerated_max"].GetDouble(), 1.0);
}

}  // namespace
}  // namespace sf

namespace sf {
namespace {

TEST(CliAnimation, ExportGltfWritesTheTimelineAsOneAnimatedFile) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path out = scratch.path() / "anim.glb";
    const ProcessResult result = sketchform({"export", project.string(), "-o", out.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "wrote " + out.string() + ": 3 nodes, 3 meshes")) << result.out;
    EXPECT_TRUE(contains(result.out, "11 frames as ")) << result.out;
    const std::string bytes = test::readText(out);
    ASSERT_GE(bytes.size(), 20u);
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_TRUE(contains(bytes, "\"generator\":\"Sketchform " SKETCHFORM_EXPECTED_VERSION "\""));
    EXPECT_TRUE(contains(bytes, "\"animations\":[{\"name\":\"anim\""));

    const fs::path gltf = scratch.path() / "still.gltf";
    const ProcessResult still = sketchform({"export", project.string(), "--frame", "6", "-o", gltf.string()});
    ASSERT_EQ(still.exitCode, 0) << still.err;
    EXPECT_TRUE(contains(still.out, "with still.bin")) << still.out;
    EXPECT_FALSE(contains(test::readText(gltf), "animations")) << "a still has no animation";
    EXPECT_TRUE(fs::exists(scratch.path() / "still.bin"));
}

TEST(CliAnimation, ExportGltfRefusesBadInputAndWritesNothing) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());  // frames 1-11
    struct Case {
        std::vector<std::string> args;
        int exitCode;
        std::string says;
    };
    const fs::path glb = scratch.path() / "out.glb";
    const std::vector<Case> cases = {
        {{"-o", glb.string(), "--tolerance", "0"}, 2, "--tolerance"},
        {{"-o", glb.string(), "--tolerance", "-1%"}, 2, "--tolerance"},
        {{"-o", glb.string(), "--tolerance", "nan"}, 2, "--tolerance"},
        {{"-o", (scratch.path() / "out.obj").string(), "--tolerance", "1%"}, 2, "only for glTF"},
        {{"-o", (scratch.path() / "out.txt").string()}, 2, "export writes .obj"},
        {{"-o", glb.string(), "--frames", "0-5"}, 1, "outside the timeline (frames 1-11)"},
        {{"-o", glb.string(), "--frames", "5-40"}, 1, "outside the timeline"},
        {{"-o", (scratch.path() / "missing" / "out.glb").string()}, 1, "No such file or directory"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {"export", project.string()};
        args.insert(args.end(), c.args.begin(), c.args.end());
        SCOPED_TRACE(c.args[1] + (c.args.size() > 2 ? " " + c.args[2] + " " + c.args[3] : ""));
        const ProcessResult result = sketchform(args);
        EXPECT_EQ(result.exitCode, c.exitCode) << result.err;
        EXPECT_TRUE(contains(result.err, c.says)) << result.err;
        const auto lines = std::count(result.err.begin(), result.err.end(), '\n');
        EXPECT_TRUE(lines == 1 || (c.exitCode == 2 && lines == 2))
            << "one line (and a pointer to --help for a wrong command line): " << result.err;
    }
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(scratch.path())) left.push_back(entry.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{project.filename().string()}) << "nothing was written";
}

}  // namespace
}  // namespace sf
