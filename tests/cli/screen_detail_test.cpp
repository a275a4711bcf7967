// Issue 13: screen detail draws every example as it looks at full detail. Each example is rendered at
// 1280x720 by `sketchform render --detail full` and `--detail screen` (4 samples a pixel, the validation
// layer on); at most 1% of the pixels may differ by more than 8 of 255 in any channel. And screen detail
// must be doing something: across the examples it draws fewer triangles than full detail.
#include "run_process.hpp"
#include "view/scene_view.hpp"

#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/render/png.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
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

// The triangle count render prints: "... (1234 triangles...) drawn on ...".
long long trianglesOf(const std::string& out) {
    const std::size_t close = out.find(" triangles");
    if (close == std::string::npos) return -1;
    const std::size_t open = out.rfind('(', close);
    return open == std::string::npos ? -1 : std::atoll(out.c_str() + open + 1);
}

// Pixels whose largest channel difference is more than `tolerance`.
std::size_t pixelsApart(const RgbaImage& a, const RgbaImage& b, int tolerance) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4) {
        int diff = 0;
        for (int c = 0; c < 3; ++c)
            diff = std::max(diff, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
        if (diff > tolerance) ++count;
    }
    return count;
}

TEST(ScreenDetail, EveryExampleLooksAsItDoesAtFullDetail) {
    const test::ScratchDir scratch;
    std::vector<fs::path> examples;
    for (const auto& entry : fs::directory_iterator(fs::path(SKETCHFORM_SOURCE_DIR) / "assets")) {
        if (entry.path().extension() == ".sketchform") examples.push_back(entry.path());
    }
    std::sort(examples.begin(), examples.end());
    ASSERT_GE(examples.size(), 10u);
    long long fullTriangles = 0, screenTriangles = 0;
    for (const fs::path& example : examples) {
        SCOPED_TRACE(example.filename().string());
        RgbaImage pictures[2];
        long long triangles[2] = {};
        const char* modes[2] = {"full", "screen"};
        for (int m = 0; m < 2; ++m) {
            const fs::path png = scratch.path() / (example.stem().string() + "-" + modes[m] + ".png");
            const ProcessResult result = test::runValidated(
                SKETCHFORM_EXE,
                {"render", example.string(), "-o", png.string(), "--size", "1280x720", "--detail", modes[m]});
            ASSERT_EQ(result.exitCode, 0) << result.err;
            triangles[m] = trianglesOf(result.out);
            ASSERT_GT(triangles[m], 0) << result.out;
            Result<RgbaImage> image = readPng(png);
            ASSERT_TRUE(image.ok()) << image.error().message;
            pictures[m] = std::move(*image);
        }
        EXPECT_LE(triangles[1], triangles[0]) << "never finer than the component's own settings";
        const std::size_t apart = pixelsApart(pictures[0], pictures[1], 8);
        const std::size_t total = std::size_t{1280} * 720;
        EXPECT_LE(apart, total / 100)
            << apart << " pixels (" << 100.0 * double(apart) / double(total)
            << "%) differ by more than 8 of 255; " << triangles[1] << " of " << triangles[0] << " triangles";
        std::printf("%s: %lld of %lld triangles, %.3f%% of pixels apart by more than 8\n",
                    example.stem().string().c_str(), triangles[1], triangles[0],
                    100.0 * double(apart) / double(total));
        fullTriangles += triangles[0];
        screenTriangles += triangles[1];
    }
    EXPECT_LT(screenTriangles * 10, fullTriangles * 9)
        << "screen detail drew " << screenTriangles << " of " << fullTriangles << " triangles";
}

// Far away a lathe goes coarse; a subdivided one stays at full detail (its tables measure the curves,
// not what dropping a subdivision level costs), and so does everything rendered to a file.
TEST(ScreenDetail, FarAwayIsCoarseButNotWhenSubdividedOrFinal) {
    SyntheticSceneInfo info;
    info.components = 2;
    info.animated = 0;
    Document doc = syntheticScene(info);
    Component subdivided = doc.components()[1];
    subdivided.subdivision = 1;
    ASSERT_TRUE(doc.update(subdivided.id, subdivided).ok());
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    Camera camera;
    camera.distance = 200.0f;  // each lathe a few pixels across
    ScreenDetail screen;
    const std::span<const DetailLevel> chosen =
        screen.choose(doc, eval, camera, {1280.0f, 720.0f}, DetailFrame{});
    const std::vector<DetailLevel> levels(chosen.begin(), chosen.end());  // choose() reuses its span
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_GT(levels[0].along + levels[0].around, 4) << "a few pixels: far coarser";
    EXPECT_TRUE(levels[1].full()) << "subdivided: full detail";
    DetailFrame final;
    final.finalQuality = true;
    for (const DetailLevel& level : screen.choose(doc, eval, camera, {1280.0f, 720.0f}, final)) {
        EXPECT_TRUE(level.full());
    }
    camera.distance = 3.0f;  // close up: the bound keeps it fine
    const std::span<const DetailLevel> close =
        screen.choose(doc, eval, camera, {1280.0f, 720.0f}, DetailFrame{});
    EXPECT_LT(close[0].along + close[0].around, levels[0].along + levels[0].around);
}

// A component whose mesh, placement and view are unchanged keeps its last choice without being measured
// again, and that never changes what is chosen: over frames of playback, a still view, an orbit and an
// edit, the levels equal those of a ScreenDetail that measures everything every frame (its settings
// change before each frame, which forgets every kept choice: relaxFrames, which only the pressure reads).
// Setting the same settings again, as the editor does every frame, forgets nothing.
TEST(ScreenDetail, KeptChoicesEqualMeasuringEveryComponentEveryFrame) {
    SyntheticSceneInfo info;
    info.components = 30;
    info.animated = 4;
    info.profilePoints = 40;
    info.pointsPerRing = 32;
    Document doc = syntheticScene(info);
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    Camera camera;
    camera.target = {6.0f, 0.0f, 6.0f};
    camera.distance = 40.0f;
    ScreenDetail kept, measuring;
    const glm::vec2 viewport{1280.0f, 720.0f};
    std::size_t leastMeasured = doc.size(), orbitMeasured = 0, coarse = 0, pressed = 0;
    for (int frame = 2; frame <= 48; ++frame) {
        if (frame >= 20 && frame < 24) camera.orbit(7.0f, 2.0f);  // the view moves for four frames
        // Frames 36-43 under frame-time pressure while moving (the preview rule on top), then still.
        DetailFrame detailFrame;
        if (frame >= 36 && frame < 44) detailFrame.pressure.level = frame < 40 ? 2 : 1;
        detailFrame.viewStill = frame >= 44;
        if (frame == 30) {  // an edit: a static component is recoloured
            Component c = doc.components()[10];
            c.colour = {0.2f, 0.6f, 0.9f};
            ASSERT_TRUE(doc.update(c.id, c).ok());
        }
        DetailSettings alternating;
        alternating.relaxFrames = 30 + static_cast<std::uint32_t>(frame % 2);
        measuring.setPreviewSettings(alternating);
        kept.setPreviewSettings(DetailSettings{});
        const std::span<const DetailLevel> a = kept.choose(doc, eval, camera, viewport, detailFrame);
        const std::vector<DetailLevel> levels(a.begin(), a.end());
        const std::span<const DetailLevel> b = measuring.choose(doc, eval, camera, viewport, detailFrame);
        ASSERT_EQ(levels.size(), b.size());
        for (std::size_t k = 0; k < levels.size(); ++k) {
            ASSERT_EQ(levels[k], b[k]) << "component " << k << " at frame " << frame;
        }
        EXPECT_EQ(measuring.measured(), doc.size());
        for (const DetailLevel& level : levels) {
            coarse += level.full() ? 0 : 1;
            pressed +=
                frame >= 36 && frame < 40 && level.minPointsPerRing == kMinPreviewPointsPerRing ? 1 : 0;
        }
        if (frame < 20) leastMeasured = std::min(leastMeasured, kept.measured());
        if (frame == 21) orbitMeasured = kept.measured();
        eval.evaluate(doc, static_cast<float>(frame), 1, levels);
    }
    // Settled and still, only the animated components (whose meshes change every frame) are measured.
    EXPECT_LE(leastMeasured, std::size_t{4});
    EXPECT_EQ(orbitMeasured, doc.size());
    EXPECT_GT(coarse, 20u * doc.size()) << "most choices are coarser than full detail";
    EXPECT_GT(pressed, 0u) << "under pressure the preview rule coarsens some components further";
}

}  // namespace
}  // namespace sf
