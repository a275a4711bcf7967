// `sketchform export FILE --fuse` (issue 15) run as a user would: the parser's rules for --fuse, --voxel
// and --smooth, the written file, the refusals (exit 2, one line, nothing written), the empty and the
// fully hidden scene, and --frames writing one fused file per frame with the OBJ frames' names.
#include "run_process.hpp"

#include "cli/args.hpp"

#include <sketchform/io/project.hpp>
#include <sketchform/surface/fuse.hpp>

#include <gtest/gtest.h>

#include <filesystem>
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

const std::string kAssets = std::string(SKETCHFORM_SOURCE_DIR) + "/assets/";

ProcessResult sketchform(const std::vector<std::string>& args) {
    return test::runProcess(SKETCHFORM_EXE, args);
}

Result<cli::Invocation> parse(std::vector<std::string_view> args) {
    return cli::parseArguments(args);
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(FuseArguments, ParseFuseVoxelAndSmooth) {
    Result<cli::Invocation> a =
        parse({"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "0.02", "--smooth=3"});
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_TRUE(a->fuse);
    EXPECT_FLOAT_EQ(*a->voxel, 0.02f);
    EXPECT_EQ(*a->smooth, 3);
    Result<cli::Invocation> b = parse({"export", "a.sketchform", "--fuse", "-o", "x.glb", "--frames", "1-4"});
    ASSERT_TRUE(b.ok());
    EXPECT_FALSE(b->voxel.has_value());
    EXPECT_FALSE(b->smooth.has_value());
}

TEST(FuseArguments, RejectBadValuesAndMisplacedOptions) {
    struct Case {
        std::vector<std::string_view> args;
        const char* says;
    };
    const std::vector<Case> cases = {
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "0"}, "--voxel needs a positive"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "-0.1"}, "--voxel needs a positive"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "nan"}, "--voxel needs a positive"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "inf"}, "--voxel needs a positive"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "big"}, "--voxel needs a positive"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel", "1e-50"}, "--voxel needs a positive"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--voxel"}, "--voxel' needs"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--smooth", "-1"},
         "--smooth needs a whole number"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--smooth", "101"},
         "--smooth needs a whole number"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.obj", "--smooth", "2.5"},
         "--smooth needs a whole number"},
        {{"export", "a.sketchform", "-o", "x.obj", "--voxel", "0.1"}, "--voxel needs --fuse"},
        {{"export", "a.sketchform", "-o", "x.obj", "--smooth", "1"}, "--smooth needs --fuse"},
        {{"render", "a.sketchform", "-o", "x.png", "--fuse"}, "--fuse is only for export"},
        {{"info", "a.sketchform", "--fuse"}, "--fuse is only for export"},
        {{"export", "a.sketchform", "--fuse", "-o", "x.glb", "--tolerance", "1%"}, "--tolerance"},
    };
    for (const Case& c : cases) {
        Result<cli::Invocation> r = parse(c.args);
        ASSERT_FALSE(r.ok()) << c.says;
        EXPECT_TRUE(contains(r.error().message, c.says)) << r.error().message;
    }
}

TEST(FuseCommand, WritesTheCrabAsOneMeshAndSaysWhat) {
    ScratchDir dir;
    const fs::path out = dir.path() / "crab.obj";
    const ProcessResult r = sketchform({"export", kAssets + "crab.sketchform", "--fuse", "-o", out.string()});
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(contains(r.out, "21 components fused into one mesh")) << r.out;
    EXPECT_TRUE(contains(r.out, "(default)")) << r.out;
    EXPECT_TRUE(fs::is_regular_file(out));
    EXPECT_FALSE(fs::exists(dir.path() / "crab.mtl"));  // colours are per vertex
    const std::string text = test::readText(out);
    EXPECT_TRUE(contains(text, "\no Fused\n"));

    const fs::path glb = dir.path() / "crab.glb";
    const ProcessResult g = sketchform({"export", kAssets + "crab.sketchform", "--fuse", "-o", glb.string(),
                                        "--voxel", "0.05", "--smooth", "2"});
    EXPECT_EQ(g.exitCode, 0) << g.err;
    EXPECT_TRUE(contains(g.out, "voxel size 0.05;")) << g.out;
    EXPECT_EQ(test::readText(glb).substr(0, 4), "glTF");
}

TEST(FuseCommand, RefusesBadArgumentsWithOneLineAndWritesNothing) {
    ScratchDir dir;
    const std::string crab = kAssets + "crab.sketchform";
    const std::vector<std::vector<std::string>> cases = {
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--voxel", "0"},
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--voxel", "-1"},
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--voxel", "nan"},
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--voxel", "x"},
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--smooth", "-2"},
        {"export", crab, "--fuse", "-o", (dir.path() / "a.gltf").string()},
        {"export", crab, "--fuse", "-o", (dir.path() / "a.ply").string()},
        {"export", crab, "--fuse", "-o", (dir.path() / "folder/").string()},
        // So coarse that nothing of the crab is left.
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--voxel", "100"},
        // Too fine for the memory budget: refused before any grid is made.
        {"export", crab, "--fuse", "-o", (dir.path() / "a.obj").string(), "--voxel", "0.0005"},
    };
    for (const std::vector<std::string>& args : cases) {
        const ProcessResult r = sketchform(args);
        ASSERT_TRUE(r.exited);
        EXPECT_EQ(r.exitCode, 2) << args.back() << ": " << r.err;
        EXPECT_EQ(lines(r.err), r.err.find("--help") != std::string::npos ? 2u : 1u) << r.err;
        EXPECT_TRUE(r.err.starts_with("sketchform: ")) << r.err;
    }
    const ProcessResult fine = sketchform(cases.back());
    EXPECT_TRUE(contains(fine.err, "GB budget")) << fine.err;
    EXPECT_TRUE(fs::is_empty(dir.path())) << "something was written";
}

TEST(FuseCommand, EmptyAndFullyHiddenScenesAreErrorsThatSaySo) {
    ScratchDir dir;
    ASSERT_TRUE(saveProject(Document{}, dir.path() / "empty.sketchform").ok());
    Result<Document> crab = loadProject(kAssets + "crab.sketchform");
    ASSERT_TRUE(crab.ok());
    for (const Component& c : crab->components()) {
        Component hidden = c;
        hidden.visible = false;
        ASSERT_TRUE(crab->update(c.id, hidden).ok());
    }
    ASSERT_TRUE(saveProject(*crab, dir.path() / "hidden.sketchform").ok());
    for (const auto& [name, says] : {std::pair{"empty", "the scene has no components"},
                                     std::pair{"hidden", "all 21 components are hidden"}}) {
        const fs::path out = dir.path() / (std::string(name) + ".obj");
        const ProcessResult r =
            sketchform({"export", (dir.path() / (std::string(name) + ".sketchform")).string(), "--fuse", "-o",
                        out.string()});
        EXPECT_EQ(r.exitCode, 1) << r.err;
        EXPECT_TRUE(contains(r.err, "nothing to fuse")) << r.err;
        EXPECT_TRUE(contains(r.err, says)) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
}

TEST(FuseCommand, FramesFuseEachFrameIntoFilesNamedAsObjFrames) {
    ScratchDir dir;
    const fs::path folder = dir.path() / "frames/";
    const ProcessResult r = sketchform({"export", kAssets + "run_cycle.sketchform", "--fuse", "--frames",
                                        "1-3", "-o", folder.string(), "--voxel", "0.05", "--threads", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "wrote 3 fused frames")) << r.out;
    std::vector<std::string> texts;
    for (const char* name : {"run_cycle_0001.obj", "run_cycle_0002.obj", "run_cycle_0003.obj"}) {
        ASSERT_TRUE(fs::is_regular_file(folder / name)) << name;
        texts.push_back(test::readText(folder / name));
        EXPECT_TRUE(contains(texts.back(), "o Fused"));
    }
    EXPECT_NE(texts[0], texts[1]) << "the figure runs: its frames differ";
    // --frame N: the pose at N, the same mesh as that frame of the range.
    const fs::path one = dir.path() / "pose2.obj";
    const ProcessResult posed = sketchform({"export", kAssets + "run_cycle.sketchform", "--fuse", "--frame",
                                            "2", "-o", one.string(), "--voxel", "0.05"});
    ASSERT_EQ(posed.exitCode, 0) << posed.err;
    EXPECT_EQ(test::readText(one), texts[1]);
    // .glb frames with an OUT name, and --skip-existing leaves what is there.
    const fs::path named = dir.path() / "walk.glb";
    ASSERT_EQ(sketchform({"export", kAssets + "run_cycle.sketchform", "--fuse", "--frames", "2-3", "-o",
                          named.string(), "--voxel", "0.05"})
                  .exitCode,
              0);
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "walk_0002.glb"));
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "walk_0003.glb"));
    const ProcessResult again = sketchform({"export", kAssets + "run_cycle.sketchform", "--fuse", "--frames",
                                            "2-3", "-o", named.string(), "--skip-existing"});
    EXPECT_EQ(again.exitCode, 0) << again.err;
    EXPECT_TRUE(contains(again.out, "wrote no frames")) << again.out;
}

}  // namespace
}  // namespace sf
