// Issue 16: frame ranges split into chunks (--chunk I/N), resumed (--skip-existing) and joined into a
// video (--join), run as a user (or a cluster's job array) would. Every frame's file must be the same,
// byte for byte, whichever run, chunk or thread count made it.
#include "run_process.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/png.hpp>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#ifndef SKETCHFORM_EXE
#error "SKETCHFORM_EXE must be the path of the built sketchform executable (tests/cli/CMakeLists.txt)"
#endif

namespace sf {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::ProcessResult;
using test::readText;
using test::ScratchDir;

ProcessResult sketchform(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    return test::runValidated(SKETCHFORM_EXE, args, env);
}

// Two lathes, one growing and turning over frames 1-12, one still; a project of its own per test.
fs::path writeProject(const fs::path& dir) {
    Document doc;
    Component grower;
    grower.name = "grower";
    grower.lathe.profile.points = {{0.0f, 0.6f}, {1.0f, 1.2f}, {2.0f, 0.8f}, {3.0f, 0.3f}};
    grower.lathe.sampleLength = 0.1f;
    grower.lathe.pointsPerRing = 24;
    grower.lathe.capStart = grower.lathe.capEnd = true;
    grower.colour = {0.9f, 0.4f, 0.2f};
    Component grown = grower;
    for (glm::vec2& p : grown.lathe.profile.points) p.y *= 1.8f;
    grown.transform.rotateDegrees = {0.0f, 0.0f, 40.0f};
    grower.track.keys = {Key{1.0f, inputsOf(grower), Easing{EasingKind::Sine, {}}},
                         Key{12.0f, inputsOf(grown), {}}};
    EXPECT_TRUE(doc.add(grower).ok());
    Component still = grower;
    still.name = "still";
    still.track = {};
    still.transform.translate = {0.0f, 0.0f, -4.0f};
    still.colour = {0.2f, 0.5f, 0.9f};
    EXPECT_TRUE(doc.add(still).ok());
    Timeline timeline;
    timeline.endFrame = 12;
    doc.setTimeline(timeline);
    const fs::path path = dir / "spin.sketchform";
    EXPECT_TRUE(saveProject(doc, path).ok());
    return path;
}

fs::path numbered(const fs::path& folder, const std::string& stem, int frame, const std::string& extension) {
    char number[16];
    std::snprintf(number, sizeof number, "%04d", frame);
    return folder / (stem + "_" + number + extension);
}

std::vector<std::string> filesIn(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Every file of `a` is in `b` with the same bytes, and `b` has no other.
void expectSameFiles(const fs::path& a, const fs::path& b) {
    const std::vector<std::string> names = filesIn(a);
    ASSERT_EQ(names, filesIn(b));
    ASSERT_FALSE(names.empty());
    for (const std::string& name : names) {
        EXPECT_TRUE(readText(a / name) == readText(b / name)) << name << " differs";
    }
}

TEST(CliChunks, RenderedChunksEqualOneRunByteForByteOnAnyThreadCount) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    const std::string one = (scratch.path() / "one/").string();
    ProcessResult result =
        sketchform({"render", project.string(), "--frames", "1-12", "-o", one, "--size", "64x48"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    // Three chunks of four frames, each on another thread count (the Evaluator's and lavapipe's).
    const std::string parts = (scratch.path() / "parts/").string();
    const char* threads[] = {"1", "2", "5"};
    for (int i = 1; i <= 3; ++i) {
        result =
            sketchform({"render", project.string(), "--frames", "1-12", "--chunk", std::to_string(i) + "/3",
                        "--threads", threads[i - 1], "-o", parts, "--size", "64x48"},
                       {std::string("LP_NUM_THREADS=") + threads[i - 1]});
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_TRUE(contains(result.out, "wrote 4 frames")) << result.out;
        EXPECT_TRUE(contains(result.out, "(part " + std::to_string(i) + " of 3)")) << result.out;
    }
    EXPECT_TRUE(fs::exists(numbered(parts, "spin", 5, ".png")));
    expectSameFiles(one, parts);
    // The frames differ from one another (the test would pass trivially on a still scene).
    EXPECT_NE(readText(numbered(one, "spin", 1, ".png")), readText(numbered(one, "spin", 12, ".png")));
}

TEST(CliChunks, ExportedChunksEqualOneRun) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    const std::string one = (scratch.path() / "one/").string();
    ProcessResult result = sketchform({"export", project.string(), "--frames", "1-12", "-o", one});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string parts = (scratch.path() / "parts/").string();
    for (int i = 1; i <= 5; ++i) {
        result = sketchform({"export", project.string(), "--frames", "1-12", "--chunk",
                             std::to_string(i) + "/5", "--threads", i % 2 ? "1" : "3", "-o", parts});
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_TRUE(contains(result.out, "part " + std::to_string(i) + " of 5")) << result.out;
    }
    expectSameFiles(one, parts);
    EXPECT_EQ(filesIn(parts).size(), 24u) << "an .obj and an .mtl per frame";
}

TEST(CliChunks, SkipExistingMakesOnlyTheMissingFrames) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    const fs::path folder = scratch.path() / "f";
    const std::vector<std::string> render = {"render", project.string(),      "--frames", "3-8",
                                             "-o",     folder.string() + "/", "--size",   "40x30"};
    ProcessResult result = sketchform(render);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string five = readText(numbered(folder, "spin", 5, ".png"));
    fs::remove(numbered(folder, "spin", 5, ".png"));
    fs::remove(numbered(folder, "spin", 8, ".png"));
    // A frame that exists is left alone, whatever it holds: this one is marked to show it.
    test::writeText(numbered(folder, "spin", 4, ".png"), "kept");
    std::vector<std::string> resume = render;
    resume.push_back("--skip-existing");
    result = sketchform(resume);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "wrote 2 frames")) << result.out;
    EXPECT_TRUE(contains(result.out, "4 already there")) << result.out;
    EXPECT_EQ(readText(numbered(folder, "spin", 4, ".png")), "kept");
    EXPECT_TRUE(readText(numbered(folder, "spin", 5, ".png")) == five) << "remade as it was";
    EXPECT_TRUE(fs::exists(numbered(folder, "spin", 8, ".png")));
    result = sketchform(resume);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "wrote no frames: all 6 frames of 3-8 already exist")) << result.out;

    // Export resumes the same way (an .obj is there only once its .mtl is).
    const fs::path objs = scratch.path() / "o";
    const std::vector<std::string> exporting = {"export", project.string(),    "--frames",       "1-4",
                                                "-o",     objs.string() + "/", "--skip-existing"};
    result = sketchform(exporting);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    fs::remove(numbered(objs, "spin", 2, ".obj"));
    result = sketchform(exporting);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "wrote 1 frame: ")) << result.out;
    EXPECT_TRUE(contains(result.out, "3 already there")) << result.out;
}

// A task killed while it renders (a cluster's time limit, a pre-empted node) leaves only whole frames
// under frame names; --skip-existing then finishes the range as one run would have made it.
TEST(CliChunks, AKilledRenderLeavesOnlyWholeFramesAndResumes) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    const fs::path folder = scratch.path() / "f";
    fs::create_directories(folder);
    const std::vector<std::string> args = {SKETCHFORM_EXE, "render", project.string(),      "--frames",
                                           "1-48",         "-o",     folder.string() + "/", "--size",
                                           "640x480"};
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::execv(SKETCHFORM_EXE, argv.data());
        ::_exit(127);
    }
    // Kill it once the first frame is in place: 48 frames of 640x480 take seconds, so most are left.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(numbered(folder, "spin", 1, ".png")) && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::size_t frames = 0;
    for (const std::string& name : filesIn(folder)) {
        if (!name.ends_with(".png")) {
            EXPECT_NE(name.find(".png.tmp-"), std::string::npos)
                << "only temporary files besides frames: " << name;
            continue;
        }
        ++frames;
        EXPECT_TRUE(readPng(folder / name).ok()) << name << " is a whole PNG";
    }
    EXPECT_GE(frames, 1u);
    EXPECT_LT(frames, 48u) << "killed before the end: the resume below has frames to make";
    std::vector<std::string> resume(args.begin() + 1, args.end());
    resume.push_back("--skip-existing");
    ProcessResult result = sketchform(resume);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const fs::path one = scratch.path() / "one";
    result = sketchform(
        {"render", project.string(), "--frames", "1-48", "-o", one.string() + "/", "--size", "640x480"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (int f = 1; f <= 48; ++f) {
        EXPECT_TRUE(readText(numbered(folder, "spin", f, ".png")) ==
                    readText(numbered(one, "spin", f, ".png")))
            << "frame " << f;
    }
}

TEST(CliChunks, JoinEncodesTheFramesAsOneRunWould) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    const fs::path folder = scratch.path() / "f";
    for (int i = 1; i <= 2; ++i) {
        ProcessResult part =
            sketchform({"render", project.string(), "--frames", "1-12", "--chunk", std::to_string(i) + "/2",
                        "-o", folder.string() + "/", "--size", "48x36"});
        ASSERT_EQ(part.exitCode, 0) << part.err;
    }
    for (const char* ext : {".mp4", ".gif"}) {
        const fs::path joined = scratch.path() / (std::string("joined") + ext);
        const fs::path direct = scratch.path() / (std::string("direct") + ext);
        ProcessResult result = sketchform({"render", project.string(), "--frames", "1-12", "-o",
                                           folder.string() + "/", "--join", joined.string()});
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_TRUE(contains(result.out, "joined 12 frames (1-12) into")) << result.out;
        result = sketchform(
            {"render", project.string(), "--frames", "1-12", "-o", direct.string(), "--size", "48x36"});
        ASSERT_EQ(result.exitCode, 0) << result.err;
        const std::string bytes = readText(joined);
        EXPECT_GT(bytes.size(), 100u);
        EXPECT_TRUE(bytes == readText(direct)) << ext << ": the joined video is the one a single run writes";
    }
}

TEST(CliChunks, JoinNamesTheMissingFramesAndWritesNothing) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    const fs::path folder = scratch.path() / "f";
    ProcessResult result = sketchform(
        {"render", project.string(), "--frames", "1-12", "-o", folder.string() + "/", "--size", "32x24"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (int f : {4, 7, 8, 9}) fs::remove(numbered(folder, "spin", f, ".png"));
    const fs::path video = scratch.path() / "v.mp4";
    result = sketchform({"render", project.string(), "--frames", "1-12", "-o", folder.string() + "/",
                         "--join", video.string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "4 of the 12 frames 1-12 are missing (frames 4, 7-9;")) << result.err;
    EXPECT_TRUE(contains(result.err, "spin_0004.png")) << result.err;
    EXPECT_FALSE(fs::exists(video));
    EXPECT_FALSE(fs::exists(scratch.path() / "v.mp4.partial"));
    // A frame that is not a PNG (a disk error, a stray file): named, and nothing written.
    test::writeText(numbered(folder, "spin", 4, ".png"), "not a picture");
    result = sketchform({"render", project.string(), "--frames", "1-6", "-o", folder.string() + "/", "--join",
                         video.string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "spin_0004.png")) << result.err;
    EXPECT_FALSE(fs::exists(video));
    EXPECT_FALSE(fs::exists(scratch.path() / "v.mp4.partial"));
}

TEST(CliChunks, WhatCannotBeSplitIsRefusedAndNothingIsWritten) {
    const ScratchDir scratch;
    const fs::path project = writeProject(scratch.path());
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::string p = project.string();
    const std::string dir = (scratch.path() / "out/").string();
    const std::vector<Case> cases = {
        {{"render", p, "--frames", "1-12", "--chunk", "1/2", "-o", (scratch.path() / "a.mp4").string()},
         "a video is one file, so it cannot be made in parts"},
        {{"render", p, "--frames", "1-12", "--skip-existing", "-o", (scratch.path() / "a.gif").string()},
         "a video is one file"},
        {{"export", p, "--frames", "1-12", "--chunk", "1/2", "-o", (scratch.path() / "a.glb").string()},
         "a glTF file holds the whole animation"},
        {{"render", p, "--frames", "1-12", "-o", dir, "--join", (scratch.path() / "a.avi").string()},
         "--join writes a video, .mp4 or .gif"},
        {{"render", p, "--frames", "1-12", "-o", (scratch.path() / "b.mp4").string(), "--join",
          (scratch.path() / "a.mp4").string()},
         "--join reads the PNG frames under -o"},
        {{"render", p, "--frames", "1-12", "--chunk", "5/4", "-o", dir}, "part 5 is not one of 1 to 4"},
        {{"render", p, "--frames", "1-12", "--chunk", "1/13", "-o", dir}, "13 parts of the 12 frames"},
        {{"export", p, "--frames", "1-12", "--chunk", "x", "-o", dir}, "option --chunk needs I/N"},
        {{"export", p, "--skip-existing", "-o", dir}, "--skip-existing needs --frames"},
        {{"bench", "--synthetic", "3", "--animated", "4"}, "from 0 to 3"},
    };
    for (const Case& c : cases) {
        const ProcessResult result = sketchform(c.args);
        EXPECT_TRUE(result.exited);
        EXPECT_EQ(result.exitCode, 2) << c.args.back() << ": " << result.err;
        EXPECT_TRUE(contains(result.err, c.message)) << result.err;
        std::size_t lines = 0;  // of the message itself; the parser's also point to --help
        for (std::size_t at = result.err.find("sketchform: "); at != std::string::npos;
             at = result.err.find("sketchform: ", at + 1)) {
            ++lines;
        }
        EXPECT_EQ(lines, 1u) << "one line: " << result.err;
    }
    EXPECT_EQ(filesIn(scratch.path()), std::vector<std::string>{"spin.sketchform"}) << "nothing written";
}

}  // namespace
}  // namespace sf
