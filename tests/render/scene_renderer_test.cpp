#include <sketchform/eval/evaluator.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/png.hpp>
#include <sketchform/render/scene_renderer.hpp>

#include "render/render_fixture.hpp"

#include <gtest/gtest.h>
#include <glm/ext/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

// Golden images live in tests/render/golden/. To regenerate them after an intended change of the
// picture, run the render tests with SKETCHFORM_UPDATE_GOLDEN=1 (they then write the golden files and
// pass), look at the new PNGs, and commit them:
//   SKETCHFORM_UPDATE_GOLDEN=1 ctest --test-dir build/release -R SceneRenderer
namespace sf {
namespace {

using SceneRendererTest = testing::RenderTest;

constexpr std::uint32_t kSize = 128;

// A capped lathe around x: a squashed sphere, closed (both caps), so it is drawn with culling.
Mesh ballMesh(int pointsPerRing = 24) {
    Component c;
    c.kind = ComponentKind::Lathe;
    for (int i = 0; i <= 16; ++i) {
        const float a = std::numbers::pi_v<float> * (0.92f - 0.84f * static_cast<float>(i) / 16.0f);
        c.lathe.profile.points.push_back({std::cos(a), std::sin(a)});
    }
    c.lathe.sampleLength = 0.1f;
    c.lathe.pointsPerRing = pointsPerRing;
    c.lathe.capStart = true;
    c.lathe.capEnd = true;
    Mesh mesh;
    Result<void> r = generateComponent(c, mesh);
    EXPECT_TRUE(r.ok()) << r.error().message;
    return mesh;
}

Camera frontCamera() {
    Camera camera;
    camera.target = {0, 0.5f, 0};
    camera.distance = 6.0f;
    camera.yawDegrees = 25.0f;
    camera.pitchDegrees = 20.0f;
    return camera;
}

bool isBackground(const std::uint8_t* p, const RgbaImage& reference) {
    const std::uint8_t* bg = reference.at(0, 0);
    return std::abs(p[0] - bg[0]) < 3 && std::abs(p[1] - bg[1]) < 3 && std::abs(p[2] - bg[2]) < 3;
}

struct Difference {
    std::size_t differing = 0;
    int maxChannel = 0;
    RgbaImage diff;
};

Difference compare(const RgbaImage& a, const RgbaImage& b, int threshold) {
    Difference d;
    d.diff = {a.width, a.height, std::vector<std::uint8_t>(a.pixels.size())};
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.pixels[i + c] - b.pixels[i + c]));
        d.maxChannel = std::max(d.maxChannel, worst);
        const bool differs = worst > threshold;
        d.differing += differs ? 1 : 0;
        // Diff image: the reference in dim grey, differing pixels in red scaled by how much.
        const auto grey = static_cast<std::uint8_t>(b.pixels[i + 1] / 3);
        d.diff.pixels[i] = differs ? static_cast<std::uint8_t>(std::min(255, 128 + worst)) : grey;
        d.diff.pixels[i + 1] = differs ? 0 : grey;
        d.diff.pixels[i + 2] = differs ? 0 : grey;
        d.diff.pixels[i + 3] = 255;
    }
    return d;
}

// Compares with tests/render/golden/<name>.png: a pixel differs when a channel is off by more than 12
// (lavapipe's rasterisation and LLVM's float code may move an edge or round differently between Mesa
// builds), and at most 0.5% of the pixels may differ.
void expectMatchesGolden(const RgbaImage& actual, const std::string& name) {
    const std::filesystem::path golden =
        std::filesystem::path(SKETCHFORM_SOURCE_DIR) / "tests" / "render" / "golden" / (name + ".png");
    if (const char* update = std::getenv("SKETCHFORM_UPDATE_GOLDEN"); update && std::string(update) == "1") {
        Result<void> w = writePng(golden, actual);
        ASSERT_TRUE(w.ok()) << w.error().message;
        std::cout << "wrote golden image " << golden << "\n";
        return;
    }
    Result<RgbaImage> expected = readPng(golden);
    ASSERT_TRUE(expected.ok()) << expected.error().message
                               << " (run with SKETCHFORM_UPDATE_GOLDEN=1 to create it)";
    ASSERT_EQ(expected->width, actual.width);
    ASSERT_EQ(expected->height, actual.height);
    const Difference d = compare(actual, *expected, 12);
    const std::size_t allowed = actual.pixels.size() / 4 / 200;
    if (d.differing > allowed) {
        const std::filesystem::path dir = std::filesystem::current_path();
        const std::filesystem::path actualPath = dir / (name + ".actual.png");
        const std::filesystem::path diffPath = dir / (name + ".diff.png");
        EXPECT_TRUE(writePng(actualPath, actual).ok());
        EXPECT_TRUE(writePng(diffPath, d.diff).ok());
        ADD_FAILURE() << name << ": " << d.differing << " pixels differ from " << golden << " (allowed "
                      << allowed << ", largest channel difference " << d.maxChannel
                      << ");\n  actual: " << actualPath << "\n  diff:   " << diffPath;
    }
}

TEST_F(SceneRendererTest, AnEmptySceneRendersBackgroundAndGrid) {
    Result<RenderTarget> target = RenderTarget::create(context(), {kSize, kSize, 4});
    ASSERT_TRUE(target.ok()) << target.error().message;
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    Result<RenderStats> stats = renderer->render(*target, frontCamera(), {});
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(stats->draws, 0u);
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok()) << image.error().message;
    // The default background, linear 0.40 0.43 0.48, stored sRGB-encoded: about 170 174 184.
    const std::uint8_t* corner = image->at(0, 0);
    EXPECT_NEAR(corner[0], 170, 2);
    EXPECT_NEAR(corner[1], 174, 2);
    EXPECT_NEAR(corner[2], 184, 2);
    EXPECT_EQ(corner[3], 255);
    std::size_t lines = 0;
    for (std::size_t i = 0; i < image->pixels.size(); i += 4)
        lines += isBackground(&image->pixels[i], *image) ? 0 : 1;
    EXPECT_GT(lines, 200u);  // grid and axes are drawn

    ViewOptions bare;
    bare.grid = false;
    bare.axes = false;
    ASSERT_TRUE(renderer->render(*target, frontCamera(), {}, bare).ok());
    Result<RgbaImage> plain = target->readback();
    ASSERT_TRUE(plain.ok());
    for (std::size_t i = 0; i < plain->pixels.size(); i += 4) {
        ASSERT_TRUE(isBackground(&plain->pixels[i], *plain)) << "pixel " << i / 4;
    }
}

TEST_F(SceneRendererTest, TheVaseAssetMatchesItsGoldenImage) {
    Result<Document> doc =
        loadProject(std::filesystem::path(SKETCHFORM_SOURCE_DIR) / "assets" / "vase.sketchform");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    Evaluator eval;
    eval.evaluate(*doc, static_cast<float>(doc->timeline().startFrame));
    std::vector<DrawItem> items;
    Bounds all;
    for (const Component& c : doc->components()) {
        const Mesh* mesh = eval.mesh(c.id);
        ASSERT_NE(mesh, nullptr) << c.name;
        DrawItem item{c.id, mesh, 1, doc->worldMatrix(c.id), c.colour};
        items.push_back(item);
        for (const glm::vec3& p : mesh->positions) {
            const glm::vec3 w = glm::vec3(item.world * glm::vec4(p, 1.0f));
            all.lo = all.empty ? w : glm::min(all.lo, w);
            all.hi = all.empty ? w : glm::max(all.hi, w);
            all.empty = false;
        }
    }
    Camera camera = frontCamera();
    camera.frameAll(all, 1.0f);
    Result<RenderTarget> target = RenderTarget::create(context(), {kSize, kSize, 4});
    ASSERT_TRUE(target.ok());
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok());
    Result<RenderStats> stats = renderer->render(*target, camera, items);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(stats->draws, items.size());
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok());
    expectMatchesGolden(*image, "vase");
}

TEST_F(SceneRendererTest, ASelectedClosedBallMatchesItsGoldenImageAndCullsOnlyItsBack) {
    const Mesh ball = ballMesh();
    ASSERT_TRUE(ball.topology->capStart && ball.topology->capEnd);
    Result<RenderTarget> target = RenderTarget::create(context(), {kSize, kSize, 4});
    ASSERT_TRUE(target.ok());
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok());
    // Standing up (the lathe axis x turned to y), lifted off the grid, and a second one mirrored.
    const glm::mat4 upright = glm::rotate(glm::translate(glm::mat4(1.0f), {-1.2f, 1.0f, 0.0f}),
                                          std::numbers::pi_v<float> / 2, glm::vec3(0, 0, 1));
    const glm::mat4 mirrored =
        glm::scale(glm::translate(glm::mat4(1.0f), {1.2f, 1.0f, 0.0f}), {-1.0f, 1.0f, 1.0f});
    std::vector<DrawItem> items{{1, &ball, 1, upright, {0.75f, 0.25f, 0.2f}, true},
                                {2, &ball, 1, mirrored, {0.3f, 0.6f, 0.25f}, false}};
    ASSERT_TRUE(renderer->render(*target, frontCamera(), items).ok());
    Result<RgbaImage> culled = target->readback();
    ASSERT_TRUE(culled.ok());
    expectMatchesGolden(*culled, "balls");

    // Drawing every face gives the same picture: culling removed only faces hidden anyway, so the
    // winding (counter-clockwise from outside, flipped by the mirror) is read the right way round.
    for (DrawItem& item : items) item.culling = Culling::None;
    ASSERT_TRUE(renderer->render(*target, frontCamera(), items).ok());
    Result<RgbaImage> unculled = target->readback();
    ASSERT_TRUE(unculled.ok());
    EXPECT_LE(compare(*culled, *unculled, 12).differing, 4u);
}

TEST_F(SceneRendererTest, WhatTheProjectionSaysIsWhereThePixelsAre) {
    const Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {160, 96, 1});
    ASSERT_TRUE(target.ok());
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok());
    Camera camera = frontCamera();
    const glm::vec3 centre{1.5f, 2.0f, -0.5f};  // right of and above the target
    const glm::mat4 world = glm::scale(glm::translate(glm::mat4(1.0f), centre), glm::vec3(0.3f));
    const DrawItem item{7, &ball, 1, world, {0.9f, 0.9f, 0.9f}};
    ViewOptions bare;
    bare.grid = bare.axes = false;
    ASSERT_TRUE(renderer->render(*target, camera, {&item, 1}, bare).ok());
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok());
    double sx = 0, sy = 0, n = 0;
    for (std::uint32_t y = 0; y < image->height; ++y) {
        for (std::uint32_t x = 0; x < image->width; ++x) {
            if (isBackground(image->at(x, y), *image)) continue;
            sx += x + 0.5;
            sy += y + 0.5;
            n += 1;
        }
    }
    ASSERT_GT(n, 20);
    const glm::vec3 expected = camera.project(centre, {160.0f, 96.0f});
    EXPECT_NEAR(sx / n, expected.x, 1.5);
    EXPECT_NEAR(sy / n, expected.y, 1.5);
    EXPECT_GT(sx / n, 80.0);  // right half
    EXPECT_LT(sy / n, 48.0);  // upper half: model y is up on screen
}

TEST_F(SceneRendererTest, AStaticSecondFrameUploadsNothing) {
    const Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    std::vector<DrawItem> items{{1, &ball, 1, glm::mat4(1.0f)}, {2, &ball, 1, glm::mat4(1.0f)}};
    Result<RenderStats> first = renderer->render(*target, frontCamera(), items);
    ASSERT_TRUE(first.ok()) << first.error().message;
    const std::uint64_t meshBytes =
        2 * (ball.positions.size() * 24 + (ball.topology->triangles.size() + ball.capTriangles.size()) * 4);
    EXPECT_EQ(first->meshBytesUploaded, meshBytes);
    EXPECT_GT(first->bytesUploaded, meshBytes);  // the grid, once
    EXPECT_EQ(first->buffersCreated, 2u);
    Result<RenderStats> second = renderer->render(*target, frontCamera(), items);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->bytesUploaded, 0u);
    EXPECT_EQ(second->meshesUnchanged, 2u);
    EXPECT_EQ(second->draws, 2u);
    EXPECT_EQ(renderer->cachedMeshes(), 2u);
}

TEST_F(SceneRendererTest, AComponentThatOnlyMovesUploadsNoMeshBytes) {
    const Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    DrawItem item{1, &ball, 5, glm::mat4(1.0f)};
    ASSERT_TRUE(renderer->render(*target, frontCamera(), {&item, 1}).ok());
    Result<RgbaImage> before = target->readback();
    item.world = glm::translate(glm::mat4(1.0f), {0.8f, 0.3f, 0.0f});
    item.colour = {0.2f, 0.3f, 0.9f};
    item.selected = true;
    Result<RenderStats> moved = renderer->render(*target, frontCamera(), {&item, 1});
    ASSERT_TRUE(moved.ok());
    EXPECT_EQ(moved->bytesUploaded, 0u);
    EXPECT_EQ(moved->meshBytesUploaded, 0u);
    Result<RgbaImage> after = target->readback();
    ASSERT_TRUE(before.ok() && after.ok());
    EXPECT_GT(compare(*before, *after, 12).differing, 100u);  // and the picture did change
}

TEST_F(SceneRendererTest, ANewRevisionRewritesTheBufferAndNewCountsReplaceIt) {
    Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {32, 32, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    DrawItem item{1, &ball, 1, glm::mat4(1.0f)};
    ASSERT_TRUE(renderer->render(*target, frontCamera(), {&item, 1}).ok());
    for (glm::vec3& p : ball.positions) p *= 1.2f;
    item.meshRevision = 2;
    Result<RenderStats> rewritten = renderer->render(*target, frontCamera(), {&item, 1});
    ASSERT_TRUE(rewritten.ok());
    EXPECT_EQ(rewritten->buffersReused, 1u);
    EXPECT_EQ(rewritten->buffersCreated, 0u);
    EXPECT_GT(rewritten->meshBytesUploaded, 0u);

    const Mesh finer = ballMesh(40);
    item.mesh = &finer;
    item.meshRevision = 3;
    Result<RenderStats> replaced = renderer->render(*target, frontCamera(), {&item, 1});
    ASSERT_TRUE(replaced.ok());
    EXPECT_EQ(replaced->buffersCreated, 1u);
    EXPECT_EQ(replaced->buffersReleased, 1u);
    // Counts changed under an unchanged revision: still uploaded (the safety net in the header).
    item.mesh = &ball;
    Result<RenderStats> sameRevision = renderer->render(*target, frontCamera(), {&item, 1});
    ASSERT_TRUE(sameRevision.ok());
    EXPECT_EQ(sameRevision->meshesUploaded, 1u);
}

TEST_F(SceneRendererTest, AComponentDeletedBetweenFramesIsReleasedAndTheFrameRenders) {
    const Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    std::vector<DrawItem> items{{1, &ball, 1, glm::translate(glm::mat4(1.0f), {-1, 0, 0})},
                                {2, &ball, 1, glm::translate(glm::mat4(1.0f), {1, 0, 0})}};
    for (int frame = 0; frame < 3; ++frame) ASSERT_TRUE(renderer->render(*target, frontCamera(), items).ok());
    items.pop_back();
    Result<RenderStats> after = renderer->render(*target, frontCamera(), items);
    ASSERT_TRUE(after.ok());
    EXPECT_EQ(after->buffersReleased, 1u);
    EXPECT_EQ(renderer->cachedMeshes(), 1u);
    EXPECT_GT(context().pendingDestructions(), 0u);  // its buffer waits for the frames that used it
    ASSERT_TRUE(target->readback().ok());
    for (int frame = 0; frame < 3; ++frame) ASSERT_TRUE(renderer->render(*target, frontCamera(), items).ok());
    context().waitIdle();
    EXPECT_EQ(context().pendingDestructions(), 0u);
}

TEST_F(SceneRendererTest, ANewTargetSizeRendersFine) {
    const Mesh ball = ballMesh();
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(renderer.ok());
    const DrawItem item{1, &ball, 1, glm::mat4(1.0f)};
    std::optional<RenderTarget> target;
    for (auto [w, h] : {std::pair{64u, 64u}, std::pair{100u, 40u}, std::pair{17u, 90u}}) {
        Result<RenderTarget> t = RenderTarget::create(context(), {w, h, 4});
        ASSERT_TRUE(t.ok());
        target.emplace(std::move(*t));  // the old target goes while its frame may be in flight
        Result<RenderStats> stats = renderer->render(*target, frontCamera(), {&item, 1});
        ASSERT_TRUE(stats.ok()) << stats.error().message;
        Result<RgbaImage> image = target->readback();
        ASSERT_TRUE(image.ok());
        EXPECT_EQ(image->width, w);
        EXPECT_EQ(image->height, h);
        EXPECT_FALSE(isBackground(image->at(w / 2, h / 2), *image));  // the ball is in the middle
    }
}

TEST_F(SceneRendererTest, BadInputFailsTheFrameWithAMessage) {
    Mesh broken = ballMesh();
    broken.normals.pop_back();
    Result<RenderTarget> target = RenderTarget::create(context(), {16, 16, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    const DrawItem bad{9, &broken, 1, glm::mat4(1.0f)};
    Result<RenderStats> r = renderer->render(*target, frontCamera(), {&bad, 1});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("component 9"), std::string::npos) << r.error().message;

    Mesh outOfRange = ballMesh();
    outOfRange.capTriangles.back() = static_cast<std::uint32_t>(outOfRange.positions.size());
    const DrawItem bad2{4, &outOfRange, 1, glm::mat4(1.0f)};
    EXPECT_FALSE(renderer->render(*target, frontCamera(), {&bad2, 1}).ok());

    const Mesh ball = ballMesh();
    const DrawItem twice[2] = {{3, &ball, 1, glm::mat4(1.0f)}, {3, &ball, 1, glm::mat4(1.0f)}};
    Result<RenderStats> dup = renderer->render(*target, frontCamera(), twice);
    ASSERT_FALSE(dup.ok());
    EXPECT_NE(dup.error().message.find("twice"), std::string::npos);

    const Mesh empty;
    const DrawItem nothing{5, &empty, 1, glm::mat4(1.0f)};
    Result<RenderStats> skipped = renderer->render(*target, frontCamera(), {&nothing, 1});
    ASSERT_TRUE(skipped.ok());  // a component that never generated is skipped, not an error
    EXPECT_EQ(skipped->skipped, 1u);
}

}  // namespace
}  // namespace sf
