// Picking agrees with the picture: a ray through a pixel where the renderer drew a component picks that
// component, and a ray through the background picks nothing (issue 4, "Picking hits what the projection
// says it should"). Real lavapipe, validation on.
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/pick/picker.hpp>
#include <sketchform/render/scene_renderer.hpp>

#include "render/render_fixture.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sf {
namespace {

using PickingTest = testing::RenderTest;

Component coloured(glm::vec3 colour, float x) {
    Component c;
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = {{0.0f, 0.2f}, {0.3f, 0.9f}, {1.7f, 0.9f}, {2.0f, 0.2f}};
    c.lathe.sampleLength = 0.05f;
    c.lathe.pointsPerRing = 48;
    c.lathe.capStart = c.lathe.capEnd = true;
    c.transform.translate = {x, 1.0f, 0.0f};
    c.colour = colour;
    return c;
}

TEST_F(PickingTest, ARayThroughADrawnPixelPicksTheComponentDrawnThere) {
    Document doc;
    const ComponentId red = *doc.add(coloured({0.9f, 0.05f, 0.05f}, -3.0f));
    const ComponentId blue = *doc.add(coloured({0.05f, 0.1f, 0.9f}, 1.0f));
    Evaluator eval;
    eval.evaluate(doc, 0.0f);
    Picker picker;
    picker.update(doc, eval);

    std::vector<DrawItem> items;
    for (const Component& c : doc.components()) {
        items.push_back(DrawItem{c.id, eval.mesh(c.id), eval.meshRevision(c.id), eval.placement(c.id)->world,
                                 eval.placement(c.id)->colour});
    }
    constexpr std::uint32_t kWidth = 160, kHeight = 96;
    Camera camera;
    camera.target = {0.0f, 1.0f, 0.0f};
    camera.distance = 9.0f;
    camera.yawDegrees = 20.0f;
    camera.pitchDegrees = 15.0f;
    Result<RenderTarget> target = RenderTarget::create(context(), {kWidth, kHeight, 1});
    ASSERT_TRUE(target.ok()) << target.error().message;
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    ViewOptions view;
    view.grid = view.axes = false;  // only the two components and the background
    ASSERT_TRUE(renderer->render(*target, camera, items, view).ok());
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok()) << image.error().message;

    int redPixels = 0, bluePixels = 0, backgroundPixels = 0;
    const glm::vec2 viewport(kWidth, kHeight);
    for (std::uint32_t y = 1; y + 1 < kHeight; y += 3) {
        for (std::uint32_t x = 1; x + 1 < kWidth; x += 3) {
            const std::uint8_t* p = image->at(x, y);
            const bool isRed = p[0] > p[1] + 60 && p[0] > p[2] + 60;
            const bool isBlue = p[2] > p[0] + 60 && p[2] > p[1] + 40;
            const bool isBackground =
                std::abs(p[0] - image->at(0, 0)[0]) < 3 && std::abs(p[2] - image->at(0, 0)[2]) < 3;
            if (!isRed && !isBlue && !isBackground) continue;  // an edge or a highlight: no clear answer
            // Surrounded by the same class, so the pixel centre is not on a silhouette.
            const Ray ray =
                camera.screenRay({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}, viewport);
            const auto hit = picker.pick(ray);
            if (isBackground) {
                ++backgroundPixels;
                EXPECT_FALSE(hit) << "background pixel " << x << "," << y << " picked " << hit->component;
            } else {
                isRed ? ++redPixels : ++bluePixels;
                ASSERT_TRUE(hit) << "drawn pixel " << x << "," << y << " picked nothing";
                EXPECT_EQ(hit->component, isRed ? red : blue) << "pixel " << x << "," << y;
                // And the hit point projects back onto that pixel.
                const glm::vec3 back = camera.project(hit->position, viewport);
                EXPECT_NEAR(back.x, static_cast<float>(x) + 0.5f, 0.05f);
                EXPECT_NEAR(back.y, static_cast<float>(y) + 0.5f, 0.05f);
            }
        }
    }
    EXPECT_GT(redPixels, 20);
    EXPECT_GT(bluePixels, 20);
    EXPECT_GT(backgroundPixels, 100);
}

}  // namespace
}  // namespace sf
