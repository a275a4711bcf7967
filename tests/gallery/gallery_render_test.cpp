// Every example project in assets/ renders on lavapipe with the validation layer clean, and looks as
// recorded: a golden image per project in tests/gallery/golden/, compared with a tolerance
// (tests/render/golden.hpp; SKETCHFORM_UPDATE_GOLDEN=1 re-records, then look at the pictures).
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/frustum.hpp>
#include <sketchform/render/render_target.hpp>
#include <sketchform/render/scene_renderer.hpp>

#include "render/golden.hpp"
#include "render/render_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace sf {
namespace {

namespace fs = std::filesystem;
using GalleryRender = testing::RenderTest;

std::vector<fs::path> projects() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(SKETCHFORM_SOURCE_DIR) / "assets")) {
        if (entry.path().extension() == ".sketchform") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST_F(GalleryRender, EveryProjectRendersCleanlyAndMatchesItsGoldenImage) {
    const std::vector<fs::path> files = projects();
    ASSERT_GE(files.size(), 13u) << "the gallery's projects are in assets/";
    Result<RenderTarget> target = RenderTarget::create(context(), {160, 120, 4});
    ASSERT_TRUE(target.ok()) << target.error().message;
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    for (const fs::path& file : files) {
        const std::string name = file.stem().string();
        SCOPED_TRACE(name);
        Result<Document> doc = loadProject(file);
        ASSERT_TRUE(doc.ok()) << doc.error().message;
        // The middle of the timeline: animated projects are caught between their keys.
        const Timeline& timeline = doc->timeline();
        const float frame =
            static_cast<float>(timeline.startFrame + (timeline.endFrame - timeline.startFrame) / 2);
        Evaluator eval;
        const FrameStats stats = eval.evaluate(*doc, frame, 2);
        EXPECT_EQ(stats.failed, 0u);
        std::vector<DrawItem> items;
        Bounds all;
        for (const Component& c : doc->components()) {
            const Mesh* mesh = eval.mesh(c.id);
            const Placement* placed = eval.placement(c.id);
            ASSERT_NE(mesh, nullptr) << c.name;
            ASSERT_NE(placed, nullptr) << c.name;
            if (!placed->visible) continue;
            items.push_back(DrawItem{c.id, mesh, eval.meshRevision(c.id), placed->world, placed->colour});
            const Bounds world = transformBounds(computeBounds(*mesh), placed->world);
            all.lo = all.empty ? world.lo : glm::min(all.lo, world.lo);
            all.hi = all.empty ? world.hi : glm::max(all.hi, world.hi);
            all.empty = false;
        }
        Camera camera;
        camera.frameAll(all, 160.0f / 120.0f);
        Result<RenderStats> drawn = renderer->render(*target, camera, items);
        ASSERT_TRUE(drawn.ok()) << drawn.error().message;
        EXPECT_EQ(drawn->draws + drawn->culled, items.size());
        Result<RgbaImage> image = target->readback();
        ASSERT_TRUE(image.ok()) << image.error().message;
        testing::expectMatchesGolden(*image, fs::path(SKETCHFORM_SOURCE_DIR) / "tests" / "gallery" / "golden",
                                     name);
    }
}

}  // namespace
}  // namespace sf
