// `sketchform render` and `--list-devices`, run as a user would, on lavapipe with the validation layer
// on (SKETCHFORM_VALIDATION=1 makes any validation message fail the command).
#include "run_process.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/png.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <utility>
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

const fs::path kAssets = fs::path(SKETCHFORM_SOURCE_DIR) / "assets";

// sketchform with the validation layer on, and any extra environment settings ("NAME=value").
ProcessResult sketchform(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    return test::runValidated(SKETCHFORM_EXE, args, env);
}

// Pixels that differ from the top-left corner's colour (the background) by more than a little.
std::size_t foregroundPixels(const RgbaImage& image) {
    const std::uint8_t* corner = image.at(0, 0);
    std::size_t count = 0;
    for (std::uint32_t y = 0; y < image.height; ++y) {
        for (std::uint32_t x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            int diff = 0;
            for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(int(p[c]) - int(corner[c])));
            if (diff > 24) ++count;
        }
    }
    return count;
}

std::size_t differingPixels(const RgbaImage& a, const RgbaImage& b) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4) {
        if (a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] ||
            a.pixels[i + 2] != b.pixels[i + 2])
            ++count;
    }
    return count;
}

std::string header(const fs::path& path, std::size_t bytes) {
    std::ifstream in(path, std::ios::binary);
    std::string text(bytes, '\0');
    in.read(text.data(), static_cast<std::streamsize>(bytes));
    return text.substr(0, static_cast<std::size_t>(in.gcount()));
}

// One lathe whose radius grows from 1 (frame 1) to 2 (frame 11) beside one that never changes.
fs::path writeAnimatedProject(const fs::path& dir) {
    Document doc;
    Component grower;
    grower.name = "grower";
    grower.lathe.profile.points = {{0.0f, 1.0f}, {1.0f, 1.2f}, {2.0f, 1.0f}};
    grower.lathe.sampleLength = 0.1f;
    grower.lathe.pointsPerRing = 24;
    grower.lathe.capStart = grower.lathe.capEnd = true;
    grower.colour = {0.9f, 0.3f, 0.2f};
    Component big = grower;
    for (glm::vec2& p : big.lathe.profile.points) p.y *= 2.0f;
    grower.track.keys = {Key{1.0f, inputsOf(grower), {}}, Key{11.0f, inputsOf(big), {}}};
    EXPECT_TRUE(doc.add(grower).ok());
    Component still = grower;
    still.name = "still";
    still.track = {};
    still.transform.translate = {0.0f, 0.0f, -5.0f};
    still.colour = {0.2f, 0.5f, 0.9f};
    EXPECT_TRUE(doc.add(still).ok());
    Timeline timeline;
    timeline.endFrame = 11;
    doc.setTimeline(timeline);
    const fs::path path = dir / "grow.sketchform";
    EXPECT_TRUE(saveProject(doc, path).ok());
    return path;
}

TEST(CliRender, WritesAPictureOfTheSceneWithCleanValidation) {
    const ScratchDir scratch;
    const fs::path out = scratch.path() / "vase.png";
    const ProcessResult result =
        sketchform({"render", (kAssets / "vase.sketchform").string(), "-o", out.string(), "--size", "96x72"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;
    EXPECT_TRUE(contains(result.out, "96x72, 1 component (")) << result.out;
    EXPECT_TRUE(contains(result.out, " triangles) drawn on")) << result.out;
    Result<RgbaImage> image = readPng(out);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->width, 96u);
    EXPECT_EQ(image->height, 72u);
    const std::size_t fg = foregroundPixels(*image);
    EXPECT_GT(fg, 96u * 72u / 20) << "the vase fills a fair part of the frame";
    EXPECT_LT(fg, 96u * 72u * 9 / 10) << "and leaves background around it";
}

TEST(CliRender, EachCameraLooksFromItsOwnSide) {
    const ScratchDir scratch;
    std::vector<RgbaImage> images;
    for (const char* camera : {"front", "top", "orbit:120"}) {
        const fs::path out = scratch.path() / (std::string(camera).substr(0, 5) + ".png");
        const ProcessResult result = sketchform({"render", (kAssets / "default.sketchform").string(), "-o",
                                                 out.string(), "--size", "80x60", "--camera", camera});
        ASSERT_EQ(result.exitCode, 0) << camera << ": " << result.err;
        Result<RgbaImage> image = readPng(out);
        ASSERT_TRUE(image) << image.error().message;
        EXPECT_GT(foregroundPixels(*image), 80u * 60u / 50) << camera;
        images.push_back(std::move(*image));
    }
    EXPECT_GT(differingPixels(images[0], images[1]), 80u * 60u / 10);
    EXPECT_GT(differingPixels(images[0], images[2]), 80u * 60u / 10);
}

TEST(CliRender, AFrameShowsTheSceneAsItIsThenAndASequenceKeepsTheCameraStill) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path dir = scratch.path() / "frames";
    const ProcessResult result = sketchform(
        {"render", project.string(), "--frames", "1-11", "-o", dir.string() + "/", "--size", "64x48"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "wrote 11 frames")) << result.out;
    Result<RgbaImage> first = readPng(dir / "grow_0001.png");
    Result<RgbaImage> last = readPng(dir / "grow_0011.png");
    ASSERT_TRUE(first && last);
    EXPECT_GT(foregroundPixels(*last), foregroundPixels(*first)) << "the grower is bigger at frame 11";
    // The camera holds still over a sequence: a single render of frame 11 frames the scene on its own
    // bounds, the sequence on the bounds of the whole range, so they differ only through the grower.
    const fs::path single = scratch.path() / "eleven.png";
    const ProcessResult one =
        sketchform({"render", project.string(), "--frame", "11", "-o", single.string(), "--size", "64x48"});
    ASSERT_EQ(one.exitCode, 0) << one.err;
    Result<RgbaImage> alone = readPng(single);
    ASSERT_TRUE(alone);
    EXPECT_EQ(differingPixels(*alone, *last), 0u) << "frame 11's bounds are the range's largest";
}

TEST(CliRender, WritesGifAndMp4ThroughFfmpeg) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path gif = scratch.path() / "grow.gif";
    const fs::path mp4 = scratch.path() / "grow.mp4";
    ProcessResult result =
        sketchform({"render", project.string(), "--frames", "1-6", "-o", gif.string(), "--size", "48x36"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(header(gif, 6), "GIF89a");
    result =
        sketchform({"render", project.string(), "--frames", "1-6", "-o", mp4.string(), "--size", "49x35"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(header(mp4, 8).substr(4), "ftyp") << "an MP4 file starts with its ftyp box";
    EXPECT_FALSE(fs::exists(scratch.path() / "grow.mp4.partial"));
}

// Frame f's picture in `folder`, as render names it: <project>_0001.png (frames under 10000).
fs::path framePng(const fs::path& folder, const fs::path& project, int f) {
    char number[16];
    std::snprintf(number, sizeof number, "%04d", f);
    return folder / (project.stem().string() + "_" + number + ".png");
}

// Issue 17: a video or a folder without --frames is the whole timeline, as --frames start-end.
TEST(CliRender, AVideoOrFolderWithoutFramesIsTheWholeTimeline) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    Result<Document> doc = loadProject(project);
    ASSERT_TRUE(doc.ok());
    const int first = doc->timeline().startFrame, last = doc->timeline().endFrame;
    ASSERT_GT(last, first) << "the test wants an animated timeline";
    const fs::path folder = scratch.path() / "shots/";
    ProcessResult result = sketchform({"render", project.string(), "-o", folder.string(), "--size", "32x24"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    std::size_t pngs = 0;
    for (const auto& entry : fs::directory_iterator(folder))
        pngs += entry.path().extension() == ".png" ? 1 : 0;
    EXPECT_EQ(pngs, static_cast<std::size_t>(last - first + 1)) << "one picture per timeline frame";
    EXPECT_TRUE(fs::exists(framePng(folder, project, first)));
    EXPECT_TRUE(fs::exists(framePng(folder, project, last)));
    const fs::path gif = scratch.path() / "clip.gif";
    result = sketchform({"render", project.string(), "-o", gif.string(), "--size", "32x24"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(header(gif, 6), "GIF89a");
    // The same frames as the explicit range: the same folder of pictures, byte for byte.
    const fs::path ranged = scratch.path() / "ranged/";
    result = sketchform({"render", project.string(), "--frames",
                         std::to_string(first) + "-" + std::to_string(last), "-o", ranged.string(), "--size",
                         "32x24"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (int f = first; f <= last; ++f) {
        Result<RgbaImage> a = readPng(framePng(folder, project, f));
        Result<RgbaImage> b = readPng(framePng(ranged, project, f));
        ASSERT_TRUE(a && b) << f;
        EXPECT_EQ(a->pixels, b->pixels) << "frame " << f;
    }
}

TEST(CliRender, SaysFfmpegIsMissingAndWritesNothing) {
    const ScratchDir scratch;
    const fs::path project = writeAnimatedProject(scratch.path());
    const fs::path mp4 = scratch.path() / "grow.mp4";
    const ProcessResult result = sketchform(
        {"render", project.string(), "--frames", "1-3", "-o", mp4.string()}, {"PATH=/nonexistent"});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "needs ffmpeg, which is not installed")) << result.err;
    EXPECT_TRUE(fs::is_empty(scratch.path()) || !fs::exists(mp4));
    EXPECT_FALSE(fs::exists(scratch.path() / "grow.mp4.partial"));
}

TEST(CliRender, RejectsBadArgumentsBeforeDoingAnyWork) {
    const ScratchDir scratch;
    const std::string vase = (kAssets / "vase.sketchform").string();
    const std::string png = (scratch.path() / "x.png").string();
    const std::vector<std::vector<std::string>> usage = {
        {"render", vase},
        {"render", vase, "-o", png, "--size", "0x10"},
        {"render", vase, "-o", png, "--size", "10"},
        {"render", vase, "-o", png, "--size", "20000x10"},
        {"render", vase, "-o", png, "--size", "axb"},
        {"render", vase, "-o", png, "--camera", "diagonal"},
        {"render", vase, "-o", png, "--camera", "orbit:"},
        {"render", vase, "-o", png, "--camera", "orbit:nan"},
        {"render", vase, "-o", (scratch.path() / "x.jpg").string()},
        {"render", vase, "-o", (scratch.path() / "x.mp4").string(), "--frame", "1"},  // a still is a .png
        {"render", vase, "-o", (scratch.path() / "dir/").string(), "--frame", "1"},
        {"render", vase, "-o", png, "--frame", "1", "--frames", "1-2"},
        {"export", vase, "-o", (scratch.path() / "x.obj").string(), "--camera", "top"},
        {"info", vase, "--size", "10x10"},
    };
    for (const std::vector<std::string>& args : usage) {
        SCOPED_TRACE(args.back());
        const ProcessResult result = sketchform(args);
        EXPECT_EQ(result.exitCode, 2) << result.err;
        EXPECT_TRUE(result.out.empty()) << result.out;
    }
    EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(CliRender, AnUnknownDeviceOrNoDriverIsAClearError) {
    const ScratchDir scratch;
    const std::string vase = (kAssets / "vase.sketchform").string();
    const fs::path png = scratch.path() / "x.png";
    ProcessResult result = sketchform({"render", vase, "-o", png.string(), "--device", "no such gpu"});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "no such gpu")) << result.err;
    EXPECT_TRUE(contains(result.err, "llvmpipe"))
        << "the message lists the devices there are: " << result.err;
    result = sketchform({"render", vase, "-o", png.string()}, {"VK_ICD_FILENAMES=/nonexistent.json"});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(result.exited);
    EXPECT_FALSE(result.err.empty());
    EXPECT_FALSE(fs::exists(png));
}

// --regen (issue 12): the GPU vertex pass draws the CPU's picture, with synchronisation validation on.
TEST(CliRender, RegenGpuDrawsWhatRegenCpuDrawsWithSynchronisationValidationClean) {
    const ScratchDir scratch;
    std::vector<RgbaImage> pictures;
    for (const char* regen : {"cpu", "gpu"}) {
        const fs::path out = scratch.path() / (std::string(regen) + ".png");
        const ProcessResult result =
            sketchform({"render", (kAssets / "crab.sketchform").string(), "--frame", "7", "-o", out.string(),
                        "--size", "160x90", "--regen", regen},
                       {"SKETCHFORM_VALIDATION=sync"});
        ASSERT_EQ(result.exitCode, 0) << regen << ": " << result.err;
        EXPECT_TRUE(result.err.empty()) << regen << ": " << result.err;
        EXPECT_EQ(contains(result.out, ", vertices by the GPU vertex pass"), std::string(regen) == "gpu")
            << result.out;
        Result<RgbaImage> image = readPng(out);
        ASSERT_TRUE(image) << image.error().message;
        pictures.push_back(std::move(*image));
    }
    ASSERT_EQ(pictures[0].pixels.size(), pictures[1].pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < pictures[0].pixels.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c)
            worst =
                std::max(worst, std::abs(int(pictures[0].pixels[i + c]) - int(pictures[1].pixels[i + c])));
        differing += worst > 12 ? 1 : 0;
    }
    EXPECT_LE(differing, 160u * 90u / 200) << "the golden-image tolerance";
    EXPECT_GT(foregroundPixels(pictures[1]), 160u * 90u / 50) << "the crab is drawn";
}

// The viewport draws subdivided components (issue 14): a coarse vase at subdivision level 2 renders in
// both vertex passes (subdivision runs on the CPU, so the GPU path draws its mesh as uploaded), the two
// pictures the same, and visibly unlike the coarse vase itself.
TEST(CliRender, SubdividedComponentsAreDrawnInBothVertexPasses) {
    const ScratchDir scratch;
    std::ifstream in(kAssets / "vase.sketchform");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto replace = [&text](const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    };
    replace("\"pointsPerRing\": 48", "\"pointsPerRing\": 6");
    const fs::path coarse = scratch.path() / "coarse.sketchform";
    std::ofstream(coarse) << text;
    replace("\"kind\": \"lathe\",", "\"kind\": \"lathe\", \"subdivision\": 2,");
    const fs::path smooth = scratch.path() / "smooth.sketchform";
    std::ofstream(smooth) << text;
    std::vector<RgbaImage> pictures;
    for (const auto& [file, regen] : {std::pair{coarse, "cpu"}, {smooth, "cpu"}, {smooth, "gpu"}}) {
        const fs::path out = scratch.path() / (file.stem().string() + "_" + regen + ".png");
        const ProcessResult result =
            sketchform({"render", file.string(), "-o", out.string(), "--size", "160x160", "--regen", regen},
                       {"SKETCHFORM_VALIDATION=sync"});
        ASSERT_EQ(result.exitCode, 0) << regen << ": " << result.err;
        EXPECT_TRUE(result.err.empty()) << regen << ": " << result.err;
        Result<RgbaImage> image = readPng(out);
        ASSERT_TRUE(image) << image.error().message;
        pictures.push_back(std::move(*image));
    }
    EXPECT_GT(foregroundPixels(pictures[2]), 160u * 160u / 20)
        << "the subdivided vase is drawn on the GPU path";
    EXPECT_LE(differingPixels(pictures[1], pictures[2]), 160u * 160u / 200) << "cpu and gpu draw the same";
    EXPECT_GT(differingPixels(pictures[0], pictures[1]), 160u * 160u / 100)
        << "subdivision changes the picture";
}

// The number after "key": in a one-line JSON object (bench --json), or -1.
double jsonNumber(const std::string& json, const std::string& key) {
    const std::string quoted = "\"" + key + "\":";
    const std::size_t at = json.find(quoted);
    if (at == std::string::npos) return -1.0;
    return std::strtod(json.c_str() + at + quoted.size(), nullptr);
}

// The "done when": bench --synthetic 21 --render --regen gpu runs validation-clean (with
// synchronisation validation), says which path ran, and uploads a twentieth of the CPU path's bytes.
TEST(CliBench, RegenGpuRunsCleanSaysSoAndUploadsATwentiethOfTheCpuPath) {
    std::map<std::string, std::string> reports;
    for (const char* regen : {"cpu", "gpu", "auto"}) {
        const ProcessResult result =
            sketchform({"bench", "--synthetic", "21", "--frames", "3", "--threads", "1", "--render", "--size",
                        "64x48", "--json", "--regen", regen, "--detail", "full"},
                       {"SKETCHFORM_VALIDATION=sync"});
        ASSERT_EQ(result.exitCode, 0) << regen << ": " << result.err;
        EXPECT_TRUE(result.err.empty()) << regen << ": " << result.err;
        reports[regen] = result.out;
    }
    EXPECT_TRUE(contains(reports["gpu"], "\"vertex_pass\":\"gpu\"")) << reports["gpu"];
    EXPECT_TRUE(contains(reports["cpu"], "\"vertex_pass\":\"cpu\"")) << reports["cpu"];
    EXPECT_TRUE(contains(reports["auto"], "\"vertex_pass\":\"cpu\"")) << "lavapipe: " << reports["auto"];
    EXPECT_TRUE(contains(reports["auto"], "CPU rasteriser")) << reports["auto"];
    const double gpuBytes = jsonNumber(reports["gpu"], "uploaded_bytes_median");
    const double cpuBytes = jsonNumber(reports["cpu"], "uploaded_bytes_median");
    // The CPU path rewrites each animated lathe's vertex streams (24 bytes a vertex), not its faces.
    EXPECT_EQ(cpuBytes, 21.0 * 200 * 64 * 24) << reports["cpu"];
    EXPECT_GT(gpuBytes, 0.0) << reports["gpu"];
    EXPECT_LE(gpuBytes * 20.0, cpuBytes) << "GPU path " << gpuBytes << " bytes, CPU path " << cpuBytes;
    EXPECT_EQ(jsonNumber(reports["gpu"], "ring_bytes_median"), gpuBytes) << "only rings cross to the GPU";
    EXPECT_EQ(jsonNumber(reports["gpu"], "dispatch_frames"), 3.0) << "a timed batch per frame";
    EXPECT_FALSE(contains(reports["gpu"], "\"dispatch_median_ms\":null")) << reports["gpu"];
    EXPECT_GT(jsonNumber(reports["gpu"], "dispatch_median_ms"), 0.0) << reports["gpu"];
    EXPECT_TRUE(contains(reports["cpu"], "\"dispatch_median_ms\":null")) << reports["cpu"];
    // The CPU-side share of the GPU path: the ring pass only, less than the CPU path's whole vertex pass.
    EXPECT_LT(jsonNumber(reports["gpu"], "median_ms"), jsonNumber(reports["cpu"], "median_ms") * 2.0);
}

TEST(CliBench, RegenTakesOnlyItsThreeValuesAndOnlyWhereSomethingRenders) {
    const ProcessResult bad = sketchform({"bench", "--synthetic", "2", "--render", "--regen", "fast"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(contains(bad.err, "--regen takes cpu, gpu or auto")) << bad.err;
    const ProcessResult noRender = sketchform({"bench", "--synthetic", "2", "--regen", "gpu"});
    EXPECT_EQ(noRender.exitCode, 2);
    EXPECT_TRUE(contains(noRender.err, "--regen is only for")) << noRender.err;
    const ProcessResult info = sketchform({"info", (kAssets / "vase.sketchform").string(), "--regen", "cpu"});
    EXPECT_EQ(info.exitCode, 2);
    EXPECT_TRUE(contains(info.err, "--regen is only for")) << info.err;
}

TEST(CliRender, ListDevicesMarksTheOneRenderUses) {
    const ProcessResult result = sketchform({"--list-devices"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "* llvmpipe")) << result.out;
    EXPECT_TRUE(contains(result.out, "(CPU, Vulkan 1.3")) << result.out;
    EXPECT_EQ(sketchform({"--list-devices", "extra"}).exitCode, 2);
}

}  // namespace
}  // namespace sf
