#include <sketchform/eval/evaluator.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/render/png.hpp>
#include <sketchform/render/scene_renderer.hpp>

#include "render/golden.hpp"
#include "render/render_fixture.hpp"

#include <gtest/gtest.h>
#include <glm/ext/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <ostream>

// Golden images live in tests/render/golden/. To regenerate them after an intended change of the
// picture, run the render tests with SKETCHFORM_UPDATE_GOLDEN=1 (they then write the golden files and
// pass), look at the new PNGs, and commit them:
//   SKETCHFORM_UPDATE_GOLDEN=1 ctest --test-dir build/release -R SceneRenderer
namespace sf {
namespace {

using SceneRendererTest = testing::RenderTest;
using testing::compare;

constexpr std::uint32_t kSize = 128;

// A capped lathe around x: a squashed sphere, closed (both caps), so it is drawn with culling. Its rings
// are sampleLength apart along the profile (about 30 at 0.1).
Mesh ballMesh(int pointsPerRing = 24, float sampleLength = 0.1f) {
    Component c;
    c.kind = ComponentKind::Lathe;
    for (int i = 0; i <= 16; ++i) {
        const float a = std::numbers::pi_v<float> * (0.92f - 0.84f * static_cast<float>(i) / 16.0f);
        c.lathe.profile.points.push_back({std::cos(a), std::sin(a)});
    }
    c.lathe.sampleLength = sampleLength;
    c.lathe.pointsPerRing = pointsPerRing;
    c.lathe.capStart = true;
    c.lathe.capEnd = true;
    Mesh mesh;
    Result<void> r = generateComponent(c, mesh);
    EXPECT_TRUE(r.ok()) << r.error().message;
    return mesh;
}

std::uint64_t indexCountOf(const Mesh& mesh) {
    return mesh.topology->triangles.size() + mesh.capTriangles.size();
}

Camera frontCamera() {
    Camera camera;
    camera.target = {0, 0.5f, 0};
    camera.distance = 6.0f;
    camera.yawDegrees = 25.0f;
    camera.pitchDegrees = 20.0f;
    return camera;
}

// Straight down -z at the origin from `distance` away: world x is right on screen, y up.
Camera headOn(float distance) {
    Camera camera;
    camera.target = {0, 0, 0};
    camera.distance = distance;
    camera.yawDegrees = 0.0f;
    camera.pitchDegrees = 0.0f;
    return camera;
}

bool isBackground(const std::uint8_t* p, const RgbaImage& reference) {
    const std::uint8_t* bg = reference.at(0, 0);
    return std::abs(p[0] - bg[0]) < 3 && std::abs(p[1] - bg[1]) < 3 && std::abs(p[2] - bg[2]) < 3;
}

void expectMatchesGolden(const RgbaImage& actual, const std::string& name) {
    testing::expectMatchesGolden(
        actual, std::filesystem::path(SKETCHFORM_SOURCE_DIR) / "tests" / "render" / "golden", name);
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

// The upload tests run on both paths: direct writes (what lavapipe takes by default) and staging (what a
// discrete GPU takes; forced here).
class SceneRendererUploads : public testing::RenderTest, public ::testing::WithParamInterface<UploadPath> {
protected:
    Result<SceneRenderer> makeRenderer() { return SceneRenderer::create(context(), {GetParam()}); }
};

INSTANTIATE_TEST_SUITE_P(Paths, SceneRendererUploads,
                         ::testing::Values(UploadPath::Auto, UploadPath::Staging),
                         [](const ::testing::TestParamInfo<UploadPath>& param) {
                             return param.param == UploadPath::Auto ? std::string("Direct")
                                                                    : std::string("Staging");
                         });

TEST_F(SceneRendererTest, LavapipeWritesMeshesDirectlyUnlessStagingIsAskedFor) {
    Result<SceneRenderer> direct = SceneRenderer::create(context());
    Result<SceneRenderer> staged = SceneRenderer::create(context(), {UploadPath::Staging});
    ASSERT_TRUE(direct.ok() && staged.ok());
    EXPECT_TRUE(direct->writesDirectly());  // lavapipe's one memory type is host-visible and coherent
    EXPECT_FALSE(staged->writesDirectly());
}

TEST_P(SceneRendererUploads, AStaticSecondFrameUploadsNothing) {
    const Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 4});
    Result<SceneRenderer> renderer = makeRenderer();
    ASSERT_TRUE(target.ok() && renderer.ok());
    std::vector<DrawItem> items{{1, &ball, 1, glm::mat4(1.0f)}, {2, &ball, 1, glm::mat4(1.0f)}};
    Result<RenderStats> first = renderer->render(*target, frontCamera(), items);
    ASSERT_TRUE(first.ok()) << first.error().message;
    // Positions and normals, and 16-bit indices (the ball has far fewer than 65,536 vertices).
    const std::uint64_t meshBytes =
        2 * (ball.positions.size() * 24 + (ball.topology->triangles.size() + ball.capTriangles.size()) * 2);
    EXPECT_EQ(first->meshBytesUploaded, meshBytes);
    EXPECT_GT(first->bytesUploaded, meshBytes);  // the grid, once
    EXPECT_EQ(first->buffersCreated, 2u);
    if (GetParam() == UploadPath::Auto) {
        EXPECT_EQ(first->meshesWrittenDirectly, 2u);
        EXPECT_EQ(first->stagingBytes, 0u);
    } else {
        EXPECT_EQ(first->meshesStaged, 2u);
        EXPECT_EQ(first->stagingBytes, first->bytesUploaded);
    }
    Result<RenderStats> second = renderer->render(*target, frontCamera(), items);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->bytesUploaded, 0u);
    EXPECT_EQ(second->stagingBytes, 0u);
    EXPECT_EQ(second->spareBuffersCreated, 0u);
    EXPECT_EQ(second->meshesUnchanged, 2u);
    EXPECT_EQ(second->draws, 2u);
    EXPECT_EQ(renderer->cachedMeshes(), 2u);
}

TEST_P(SceneRendererUploads, AComponentThatOnlyMovesUploadsNoMeshBytes) {
    const Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 4});
    Result<SceneRenderer> renderer = makeRenderer();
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

TEST_P(SceneRendererUploads, ANewRevisionRewritesTheBufferAndNewCountsReplaceIt) {
    Mesh ball = ballMesh();
    Result<RenderTarget> target = RenderTarget::create(context(), {32, 32, 1});
    Result<SceneRenderer> renderer = makeRenderer();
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
    // Direct writes: the first frame may still be drawing from the buffer, so the rewrite goes into a
    // spare; staging rewrites in place behind a barrier.
    EXPECT_EQ(rewritten->spareBuffersCreated, GetParam() == UploadPath::Auto ? 1u : 0u);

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

// An animated mesh keeps its faces: a new revision rewrites its vertex streams only, in whichever of its
// two buffers it lands (a buffer's faces are written once, the first time it holds them), and what is
// drawn is the new shape with the right faces.
TEST_P(SceneRendererUploads, ANewRevisionOfTheSameFacesRewritesOnlyTheVertices) {
    Mesh ball = ballMesh();
    const std::uint64_t vertexBytes = ball.positions.size() * 24;
    const std::uint64_t indexBytes = (ball.topology->triangles.size() + ball.capTriangles.size()) * 2;
    Result<RenderTarget> target = RenderTarget::create(context(), {48, 48, 1});
    Result<SceneRenderer> renderer = makeRenderer();
    ASSERT_TRUE(target.ok() && renderer.ok());
    DrawItem item{1, &ball, 1, glm::mat4(1.0f)};
    Result<RenderStats> first = renderer->render(*target, frontCamera(), {&item, 1});
    ASSERT_TRUE(first.ok());
    EXPECT_EQ(first->meshBytesUploaded, vertexBytes + indexBytes);
    const bool spares = GetParam() == UploadPath::Auto;  // direct writes alternate two buffers
    for (std::uint64_t revision = 2; revision <= 5; ++revision) {
        for (glm::vec3& p : ball.positions) p *= 1.05f;
        item.meshRevision = revision;
        Result<RenderStats> next = renderer->render(*target, frontCamera(), {&item, 1});
        ASSERT_TRUE(next.ok());
        // Direct: revision 2 lands in the new spare, which gets the faces once; then only vertices.
        const bool newSpare = spares && revision == 2;
        EXPECT_EQ(next->meshBytesUploaded, vertexBytes + (newSpare ? indexBytes : 0))
            << "revision " << revision;
    }
    Result<RgbaImage> drawn = target->readback();
    ASSERT_TRUE(drawn.ok());
    // The same mesh drawn by a renderer that uploads it whole.
    Result<SceneRenderer> fresh = makeRenderer();
    ASSERT_TRUE(fresh.ok());
    ASSERT_TRUE(fresh->render(*target, frontCamera(), {&item, 1}).ok());
    Result<RgbaImage> reference = target->readback();
    ASSERT_TRUE(reference.ok());
    EXPECT_EQ(compare(*drawn, *reference, 0).differing, 0u);
}

// A mesh of more than 65,536 vertices has 32-bit indices (smaller ones 16-bit): it draws the same
// silhouette as a coarser mesh of the same shape.
TEST_F(SceneRendererTest, AMeshOverSixtyFiveThousandVerticesDrawsWithLongIndices) {
    const Mesh big = ballMesh(64, 0.002f);  // about 1,300 rings
    ASSERT_GT(big.positions.size(), 65536u);
    const Mesh small = ballMesh(64, 0.05f);
    ASSERT_LT(small.positions.size(), 65536u);
    Result<RenderTarget> target = RenderTarget::create(context(), {96, 96, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    ViewOptions bare;
    bare.grid = bare.axes = false;
    const DrawItem bigItem{1, &big, 1, glm::mat4(1.0f)};
    ASSERT_TRUE(renderer->render(*target, frontCamera(), {&bigItem, 1}, bare).ok());
    Result<RgbaImage> bigImage = target->readback();
    const DrawItem smallItem{2, &small, 1, glm::mat4(1.0f)};
    ASSERT_TRUE(renderer->render(*target, frontCamera(), {&smallItem, 1}, bare).ok());
    Result<RgbaImage> smallImage = target->readback();
    ASSERT_TRUE(bigImage.ok() && smallImage.ok());
    std::size_t covered = 0, silhouetteApart = 0;
    for (std::uint32_t y = 0; y < 96; ++y) {
        for (std::uint32_t x = 0; x < 96; ++x) {
            const bool a = !isBackground(bigImage->at(x, y), *bigImage);
            const bool b = !isBackground(smallImage->at(x, y), *smallImage);
            covered += a ? 1 : 0;
            silhouetteApart += a != b ? 1 : 0;
        }
    }
    EXPECT_GT(covered, 1000u);
    // Measured: none apart (a 16-bit bind of these indices wraps them: 79 pixels apart).
    EXPECT_LE(silhouetteApart, 4u) << "of " << covered << " covered pixels";
    EXPECT_LE(compare(*bigImage, *smallImage, 24).differing, 10u);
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

// Two targets, each frame submitted without waiting: frame A draws the ball on the left, then the mesh
// is rewritten (a new revision, same counts) to sit on the right and frame B draws it into the second
// target while A may still be in flight. A must still show the left ball: the rewrite must not land in
// the buffer A reads (direct writes: the spare; staging: the copy is ordered after A).
TEST_P(SceneRendererUploads, RewritingAMeshWhileAFrameIsInFlightLeavesThatFrameIntact) {
    Mesh ball = ballMesh(64);
    const Mesh original = ball;
    Result<RenderTarget> a = RenderTarget::create(context(), {64, 64, 1});
    Result<RenderTarget> b = RenderTarget::create(context(), {64, 64, 1});
    Result<SceneRenderer> renderer = makeRenderer();
    ASSERT_TRUE(a.ok() && b.ok() && renderer.ok());
    ViewOptions bare;
    bare.grid = bare.axes = false;
    Camera camera = frontCamera();
    camera.yawDegrees = 0.0f;
    camera.pitchDegrees = 0.0f;
    camera.target = {0, 0, 0};
    auto shift = [&](float dx) {
        for (std::size_t i = 0; i < ball.positions.size(); ++i) {
            ball.positions[i] = original.positions[i] * 0.4f + glm::vec3(dx, 0, 0);
        }
    };
    DrawItem item{1, &ball, 1, glm::mat4(1.0f)};
    std::uint32_t spares = 0;
    for (int round = 0; round < 4; ++round) {
        shift(-1.2f);
        item.meshRevision = 10 + 2 * static_cast<std::uint64_t>(round);
        Result<RenderStats> first = renderer->render(*a, camera, {&item, 1}, bare);
        ASSERT_TRUE(first.ok());
        spares += first->spareBuffersCreated;
        shift(1.2f);
        item.meshRevision += 1;
        Result<RenderStats> second = renderer->render(*b, camera, {&item, 1}, bare);
        ASSERT_TRUE(second.ok());
        EXPECT_EQ(second->meshesUploaded, 1u);
        spares += second->spareBuffersCreated;
        Result<RgbaImage> left = a->readback();
        Result<RgbaImage> right = b->readback();
        ASSERT_TRUE(left.ok() && right.ok());
        EXPECT_FALSE(isBackground(left->at(16, 32), *left)) << "round " << round;
        EXPECT_TRUE(isBackground(left->at(48, 32), *left)) << "round " << round;
        EXPECT_TRUE(isBackground(right->at(16, 32), *right)) << "round " << round;
        EXPECT_FALSE(isBackground(right->at(48, 32), *right)) << "round " << round;
    }
    // Direct writes: one spare, made in the first round and alternated with after that.
    EXPECT_EQ(spares, GetParam() == UploadPath::Auto ? 1u : 0u);
}

// Direct writes and staging draw the same picture, frame after frame of an animated mesh.
// A colour gradient (Mesh::colours) multiplies the component's colour: the ball red at -x and blue at +x
// draws red on the left and blue on the right, on the CPU path; removing the colours (same counts) draws
// it in its own colour again, so a buffer laid out for colours is not reused for a mesh without.
TEST_F(SceneRendererTest, VertexColoursMultiplyTheComponentsColour) {
    Mesh ball = ballMesh();
    ball.colours.resize(ball.positions.size());
    for (std::size_t i = 0; i < ball.positions.size(); ++i) {
        ball.colours[i] =
            ball.positions[i].x < 0.0f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    Result<RenderTarget> target = RenderTarget::create(context(), {kSize, kSize, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    Camera camera = frontCamera();
    camera.yawDegrees = 0.0f;
    camera.target = {0, 0, 0};
    auto count = [&](const RgbaImage& image, bool left, bool red) {
        std::size_t n = 0;
        for (std::uint32_t y = 0; y < image.height; ++y) {
            for (std::uint32_t x = left ? 0 : image.width / 2 + 8;
                 x < (left ? image.width / 2 - 8 : image.width); ++x) {
                const std::uint8_t* p = image.at(x, y);
                if (red ? (p[0] > 60 && p[0] > 3 * p[2]) : (p[2] > 60 && p[2] > 3 * p[0])) ++n;
            }
        }
        return n;
    };
    const DrawItem item{1, &ball, 1, glm::mat4(1.0f), {1.0f, 1.0f, 1.0f}};
    ASSERT_TRUE(renderer->render(*target, camera, {&item, 1}).ok());
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok());
    EXPECT_GT(count(*image, true, true), 300u) << "red on the left";
    EXPECT_GT(count(*image, false, false), 300u) << "blue on the right";
    EXPECT_EQ(count(*image, true, false), 0u);
    EXPECT_EQ(count(*image, false, true), 0u);
    // The component's colour multiplies: a green component with a red-blue gradient is black.
    const DrawItem green{1, &ball, 1, glm::mat4(1.0f), {0.0f, 1.0f, 0.0f}};
    ASSERT_TRUE(renderer->render(*target, camera, {&green, 1}).ok());
    Result<RgbaImage> dark = target->readback();
    ASSERT_TRUE(dark.ok());
    EXPECT_EQ(count(*dark, true, true) + count(*dark, false, false), 0u);
    // Without colours, the same counts: drawn in its own (orange) colour everywhere.
    ball.colours.clear();
    const DrawItem plain{1, &ball, 2, glm::mat4(1.0f), {1.0f, 0.4f, 0.0f}};
    ASSERT_TRUE(renderer->render(*target, camera, {&plain, 1}).ok());
    Result<RgbaImage> orange = target->readback();
    ASSERT_TRUE(orange.ok());
    EXPECT_EQ(count(*orange, false, false), 0u) << "no blue left from the gradient's buffer";
    EXPECT_GT(count(*orange, true, true), 300u) << "orange reads as red-dominant on both sides";
    EXPECT_GT(count(*orange, false, true), 300u);
}

TEST_F(SceneRendererTest, DirectWritesAndStagingDrawTheSamePicture) {
    Mesh ball = ballMesh();
    const Mesh original = ball;
    Result<RenderTarget> target = RenderTarget::create(context(), {96, 96, 4});
    Result<SceneRenderer> direct = SceneRenderer::create(context());
    Result<SceneRenderer> staged = SceneRenderer::create(context(), {UploadPath::Staging});
    ASSERT_TRUE(target.ok() && direct.ok() && staged.ok());
    for (std::uint64_t frame = 1; frame <= 5; ++frame) {
        const float s = 1.0f + 0.1f * static_cast<float>(frame);
        for (std::size_t i = 0; i < ball.positions.size(); ++i) ball.positions[i] = original.positions[i] * s;
        const DrawItem item{1, &ball, frame, glm::mat4(1.0f), {0.7f, 0.4f, 0.3f}};
        Result<RenderStats> d = direct->render(*target, frontCamera(), {&item, 1});
        ASSERT_TRUE(d.ok());
        EXPECT_EQ(d->meshesWrittenDirectly, 1u);
        Result<RgbaImage> directImage = target->readback();
        Result<RenderStats> st = staged->render(*target, frontCamera(), {&item, 1});
        ASSERT_TRUE(st.ok());
        EXPECT_EQ(st->meshesStaged, 1u);
        Result<RgbaImage> stagedImage = target->readback();
        ASSERT_TRUE(directImage.ok() && stagedImage.ok());
        EXPECT_EQ(directImage->pixels, stagedImage->pixels) << "frame " << frame;
    }
    // Each frame was read back (so finished) before the next: the buffer was idle at every rewrite and
    // was written in place, with no spare.
    EXPECT_EQ(direct->gpuMeshBytes(), staged->gpuMeshBytes());
}

// Frustum culling: one ball at the target (drawn), one behind the camera and one far to the side
// (culled), one straddling the left edge of the view (drawn).
TEST_F(SceneRendererTest, ComponentsOutsideTheViewAreCulledAndThoseOnTheEdgeDrawn) {
    const Mesh ball = ballMesh();  // radius about 1 around the x axis
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    const Camera camera = headOn(10.0f);  // eye at (0, 0, 10); half width at the target 3.64
    const auto at = [](glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); };
    std::vector<DrawItem> items{{1, &ball, 1, at({0, 0, 0})},
                                {2, &ball, 1, at({0, 0, 14})},      // behind the eye
                                {3, &ball, 1, at({60, 0, 0})},      // far to the right
                                {4, &ball, 1, at({-4.0f, 0, 0})}};  // half in, half out on the left
    ViewOptions bare;
    bare.grid = bare.axes = false;
    Result<RenderStats> stats = renderer->render(*target, camera, items, bare);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(stats->draws, 2u);
    EXPECT_EQ(stats->culled, 2u);
    EXPECT_EQ(stats->meshesUploaded, 2u);  // the culled ones are not uploaded either
    EXPECT_EQ(renderer->cachedMeshes(), 2u);
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok());
    EXPECT_FALSE(isBackground(image->at(32, 32), *image));  // the centre ball
    EXPECT_FALSE(isBackground(image->at(1, 32), *image));   // the straddling one, at the left edge

    // A culled component that comes into view is uploaded then, and drawn; one that goes out of view
    // keeps its buffer.
    items[2].world = at({1.5f, 2.0f, 0});
    Result<RenderStats> moved = renderer->render(*target, camera, items, bare);
    ASSERT_TRUE(moved.ok());
    EXPECT_EQ(moved->draws, 3u);
    EXPECT_EQ(moved->culled, 1u);
    EXPECT_EQ(moved->meshesUploaded, 1u);
    items[2].world = at({60, 0, 0});
    Result<RenderStats> back = renderer->render(*target, camera, items, bare);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->culled, 2u);
    EXPECT_EQ(back->buffersReleased, 0u);
    EXPECT_EQ(renderer->cachedMeshes(), 3u);

    // The same picture with culling off: culling removed nothing that was visible.
    ViewOptions all = bare;
    all.frustumCulling = false;
    Result<RenderStats> unculled = renderer->render(*target, camera, items, all);
    ASSERT_TRUE(unculled.ok());
    EXPECT_EQ(unculled->draws, 4u);
    EXPECT_EQ(unculled->culled, 0u);
    Result<RgbaImage> reference = target->readback();
    ASSERT_TRUE(reference.ok());
    EXPECT_EQ(compare(*image, *reference, 12).differing, 0u);
}

// A multisampled frame is drawn sRGB-encoded into UNORM samples and resolved through a UNORM view of
// the sRGB target (engine/src/render/vk_target.hpp, kMultisampleFormat). Where every sample of a pixel
// is the same surface (the background, a ball's interior) it must read back as the single-sample frame
// does, byte for byte but for rounding; only silhouettes may differ, and there the 4 samples must blend
// (pixels between the ball and the background, which one sample cannot give).
TEST_F(SceneRendererTest, FourSamplesMatchOneInsideSurfacesAndBlendTheirEdges) {
    const Mesh ball = ballMesh(48);
    Result<RenderTarget> one = RenderTarget::create(context(), {96, 96, 1});
    Result<RenderTarget> four = RenderTarget::create(context(), {96, 96, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(one.ok() && four.ok() && renderer.ok());
    ASSERT_EQ(four->samples(), 4u);
    ViewOptions bare;
    bare.grid = bare.axes = false;
    const DrawItem item{1, &ball, 1, glm::mat4(1.0f), {0.9f, 0.4f, 0.1f}};
    ASSERT_TRUE(renderer->render(*one, frontCamera(), {&item, 1}, bare).ok());
    ASSERT_TRUE(renderer->render(*four, frontCamera(), {&item, 1}, bare).ok());
    Result<RgbaImage> a = one->readback();
    Result<RgbaImage> b = four->readback();
    ASSERT_TRUE(a.ok() && b.ok());
    std::size_t inside = 0, outside = 0, blended = 0;
    for (std::uint32_t y = 1; y + 1 < 96; ++y) {
        for (std::uint32_t x = 1; x + 1 < 96; ++x) {
            // A pixel whose 3 x 3 neighbourhood is all background or all ball at one sample.
            bool allBall = true, allBackground = true;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const bool background = isBackground(a->at(x + dx, y + dy), *a);
                    allBall = allBall && !background;
                    allBackground = allBackground && background;
                }
            }
            const std::uint8_t* p = a->at(x, y);
            const std::uint8_t* q = b->at(x, y);
            if (allBall || allBackground) {
                (allBall ? inside : outside) += 1;
                for (int c = 0; c < 3; ++c) {
                    ASSERT_LE(std::abs(int(p[c]) - int(q[c])), allBall ? 3 : 1)
                        << "pixel (" << x << ", " << y << ") channel " << c;
                }
            } else if (!isBackground(q, *b)) {
                // An edge: is the 4-sample pixel strictly between the background and the ball's colour?
                const std::uint8_t* bg = b->at(0, 0);
                const int red = q[0], blue = q[2];
                if ((red - bg[0]) * (red - p[0]) < 0 || (blue - bg[2]) * (blue - p[2]) < 0) ++blended;
            }
        }
    }
    EXPECT_GT(inside, 500u);
    EXPECT_GT(outside, 2000u);
    EXPECT_GT(blended, 40u) << "the silhouette is antialiased";
    for (int c = 0; c < 3; ++c) {  // the clear: the same background either way (within rounding)
        EXPECT_LE(std::abs(int(a->at(0, 0)[c]) - int(b->at(0, 0)[c])), 1) << "channel " << c;
    }
}

// The static layer (render/scene_renderer.hpp): a renderer that keeps it (StaticLayer::Always, so that
// small meshes count) and one that does not (Off) draw the same frames into targets of their own, and
// every frame must come out the same, bit for bit (no two surfaces here coincide). One ball is animated,
// in front of two static ones and behind a third, so the layer's depth must hold the animated ball back
// where the front ball covers it. Along the way the layer is built, drawn from, dropped and rebuilt as
// components change, leave, get selected, and the camera and background move. Both pixel orders (the
// editor's viewport is BGRA), 1 and 4 samples, under synchronisation validation.
struct StaticLayerCase {
    std::uint32_t samples;
    PixelOrder order;
};
void PrintTo(const StaticLayerCase& c, std::ostream* os) {
    *os << c.samples << (c.samples == 1 ? " sample, " : " samples, ")
        << (c.order == PixelOrder::Bgra ? "BGRA" : "RGBA");
}

class StaticLayerTest : public testing::SyncValidatedRenderTest,
                        public ::testing::WithParamInterface<StaticLayerCase> {
protected:
    void SetUp() override {
        testing::SyncValidatedRenderTest::SetUp();
        resetScene();
    }
    // Five balls, the first animated (see above).
    void resetScene() {
        animated_ = ballMesh(16);
        original_ = animated_;
        ball_ = ballMesh(16);
        items_ = {{10, &animated_, 1, at(0.0f, 0.0f), {0.9f, 0.3f, 0.2f}},
                  {11, &ball_, 1, at(-1.2f, -1.0f), {0.2f, 0.8f, 0.3f}},
                  {12, &ball_, 1, at(1.2f, -1.0f), {0.3f, 0.4f, 0.9f}},
                  {13, &ball_, 1, at(0.8f, 1.5f), {0.8f, 0.8f, 0.2f}},
                  {14, &ball_, 1, at(-3.0f, 0.0f), {0.6f, 0.6f, 0.6f}}};
    }
    static glm::mat4 at(float x, float z) { return glm::translate(glm::mat4(1.0f), {x, 0.0f, z}); }
    // The animated ball at `revision`: it shrinks a little each time, so it lies behind where it was,
    // and a frame that kept any depth but the layer's would hide it.
    void animate(std::uint64_t revision) {
        const float scale = 1.5f - 0.02f * static_cast<float>(revision % 40);
        for (std::size_t i = 0; i < animated_.positions.size(); ++i) {
            animated_.positions[i] = original_.positions[i] * scale;
        }
        items_[0].meshRevision = revision;
    }
    Result<RenderTarget> target() {
        return RenderTarget::create(context(), {96, 96, GetParam().samples, GetParam().order});
    }

    Mesh animated_, original_, ball_;
    std::vector<DrawItem> items_;
};

INSTANTIATE_TEST_SUITE_P(Targets, StaticLayerTest,
                         ::testing::Values(StaticLayerCase{1, PixelOrder::Rgba},
                                           StaticLayerCase{4, PixelOrder::Rgba},
                                           StaticLayerCase{1, PixelOrder::Bgra},
                                           StaticLayerCase{4, PixelOrder::Bgra}),
                         [](const ::testing::TestParamInfo<StaticLayerCase>& param) {
                             return std::to_string(param.param.samples) + "Samples" +
                                    (param.param.order == PixelOrder::Bgra ? "Bgra" : "Rgba");
                         });

TEST_P(StaticLayerTest, DrawsWhatDrawingEveryComponentDrawsWhileItIsBuiltUsedAndDropped) {
    Result<RenderTarget> kept = target();
    Result<RenderTarget> plain = target();
    Result<SceneRenderer> layered = SceneRenderer::create(context());
    Result<SceneRenderer> everything = SceneRenderer::create(context());
    ASSERT_TRUE(kept.ok() && plain.ok() && layered.ok() && everything.ok());
    std::vector<DrawItem>& items = items_;
    Camera camera = headOn(9.0f);
    ViewOptions withLayer, without;
    withLayer.staticLayer = StaticLayer::Always;
    without.staticLayer = StaticLayer::Off;
    std::uint64_t revision = 1;
    std::vector<std::uint8_t> previous;
    std::size_t frames = 0, changedFrames = 0;
    // One frame: the animated ball moves on (a new revision), both renderers draw.
    auto frame = [&](const char* step) -> RenderStats {
        animate(++revision);
        Result<RenderStats> a = layered->render(*kept, camera, items, withLayer);
        Result<RenderStats> b = everything->render(*plain, camera, items, without);
        EXPECT_TRUE(a.ok() && b.ok()) << step;
        if (!a.ok() || !b.ok()) return {};
        EXPECT_EQ(b->fromLayer, 0u) << step;
        EXPECT_FALSE(b->layerBuilt) << step;
        EXPECT_EQ(a->draws + a->fromLayer, b->draws) << step;
        Result<RgbaImage> x = kept->readback();
        Result<RgbaImage> y = plain->readback();
        EXPECT_TRUE(x.ok() && y.ok()) << step;
        if (!x.ok() || !y.ok()) return {};
        EXPECT_TRUE(x->pixels == y->pixels) << step << ": the static layer changed the picture";
        ++frames;
        if (x->pixels != previous) ++changedFrames;
        previous = x->pixels;
        return *a;
    };

    RenderStats s = frame("the first frame");
    EXPECT_FALSE(s.layerBuilt);  // nothing was drawn before: nothing is known to be unchanged
    s = frame("the second frame");
    EXPECT_FALSE(s.layerBuilt);  // unchanged once: not settled yet (kLayerSettleFrames)
    s = frame("the third frame");
    EXPECT_TRUE(s.layerBuilt);
    EXPECT_EQ(s.draws, 5u);
    s = frame("the fourth frame");
    EXPECT_FALSE(s.layerBuilt);
    EXPECT_EQ(s.fromLayer, 4u);
    EXPECT_EQ(s.draws, 1u);  // only the animated ball
    EXPECT_EQ(s.layerTriangles, 4 * indexCountOf(ball_) / 3);

    items[2].colour = {0.9f, 0.2f, 0.9f};  // a static ball changes: the layer is dropped
    s = frame("a layer component's colour changed");
    EXPECT_EQ(s.fromLayer, 0u);
    EXPECT_TRUE(s.layerBuilt);  // again, from the three that are still settled
    s = frame("the recoloured ball rests");
    EXPECT_FALSE(s.layerBuilt);  // unchanged once: drawn over the layer
    EXPECT_EQ(s.fromLayer, 3u);
    EXPECT_EQ(s.draws, 2u);
    s = frame("the recoloured ball has settled");
    EXPECT_TRUE(s.layerBuilt);  // Always: rebuilt as soon as one outside it settles
    s = frame("after the rebuild");
    EXPECT_EQ(s.fromLayer, 4u);

    camera.yawDegrees = 20.0f;  // the view moves: nothing from the layer
    s = frame("the camera moved");
    EXPECT_EQ(s.fromLayer, 0u);
    EXPECT_FALSE(s.layerBuilt);
    EXPECT_EQ(s.draws, 5u);
    s = frame("the camera rests");
    EXPECT_TRUE(s.layerBuilt);  // the components did not change: they are settled
    s = frame("after the camera rested");
    EXPECT_EQ(s.fromLayer, 4u);

    items.erase(items.begin() + 3);  // the front ball leaves
    s = frame("a layer component left");
    EXPECT_EQ(s.fromLayer, 0u);
    EXPECT_TRUE(s.layerBuilt);
    s = frame("after it left");
    EXPECT_EQ(s.fromLayer, 3u);

    items[1].selected = true;
    s = frame("a layer component was selected");
    EXPECT_EQ(s.fromLayer, 0u);
    s = frame("the selected ball rests");
    EXPECT_EQ(s.fromLayer, 2u);
    s = frame("the selected ball has settled");
    EXPECT_TRUE(s.layerBuilt);
    s = frame("after the selection");
    EXPECT_EQ(s.fromLayer, 3u);

    items[3].world = at(-2.5f, 0.5f);  // a layer component moves
    s = frame("a layer component moved");
    EXPECT_EQ(s.fromLayer, 0u);

    withLayer.background = without.background = {0.1f, 0.1f, 0.1f};
    s = frame("the background changed");
    EXPECT_EQ(s.fromLayer, 0u);
    EXPECT_FALSE(s.layerBuilt);
    s = frame("the background rests");
    EXPECT_TRUE(s.layerBuilt);
    s = frame("after the background rested");
    EXPECT_EQ(s.fromLayer, 3u);

    withLayer.staticLayer = StaticLayer::Off;
    s = frame("the layer turned off");
    EXPECT_EQ(s.fromLayer, 0u);
    EXPECT_FALSE(s.layerBuilt);
    EXPECT_EQ(s.draws, 4u);
    // Every frame differs from the one before (the animated ball shrinks): they compared pictures.
    EXPECT_EQ(changedFrames, frames);
}

// The same kind of script with frames back to back, as the editor and bench draw them: nothing waits for
// a frame before the next is recorded (readbacks are streamed, two frames in flight), so a frame that
// copies the layer in runs while the next may rebuild it, under synchronisation validation. Each frame of
// the layered renderer must equal the one drawn without the layer.
TEST_P(StaticLayerTest, FramesInFlightBackToBackDrawWhatDrawingEveryComponentDraws) {
    Result<SceneRenderer> layered = SceneRenderer::create(context());
    Result<SceneRenderer> everything = SceneRenderer::create(context());
    ASSERT_TRUE(layered.ok() && everything.ok());
    constexpr std::uint64_t kFrames = 16;
    // Frame k: the animated ball at revision k; a recolour at 6 (drops the layer), the camera turns at 10
    // and rests after.
    auto play = [&](SceneRenderer& renderer, StaticLayer mode, std::uint64_t& built,
                    std::uint64_t& fromLayer) {
        Result<RenderTarget> t = target();
        EXPECT_TRUE(t.ok());
        std::vector<std::vector<std::uint8_t>> pictures;
        resetScene();  // the same items and meshes for both runs
        ViewOptions view;
        view.staticLayer = mode;
        Camera camera = headOn(9.0f);
        auto take = [&] {
            Result<RgbaImage> image = t->takeReadback();
            EXPECT_TRUE(image.ok());
            if (image.ok()) pictures.push_back(std::move(image->pixels));
        };
        for (std::uint64_t k = 1; k <= kFrames; ++k) {
            animate(k);
            if (k == 6) items_[2].colour = {0.9f, 0.2f, 0.9f};
            if (k == 10) camera.yawDegrees = 15.0f;
            Result<RenderStats> stats = renderer.render(*t, camera, items_, view);
            EXPECT_TRUE(stats.ok()) << "frame " << k;
            if (!stats.ok()) return pictures;
            built += stats->layerBuilt ? 1 : 0;
            fromLayer += stats->fromLayer;
            EXPECT_TRUE(t->queueReadback().ok());
            if (t->queuedReadbacks() == 2) take();
        }
        while (t->queuedReadbacks() > 0) take();
        return pictures;
    };
    std::uint64_t built = 0, fromLayer = 0, builtOff = 0, fromLayerOff = 0;
    const auto withLayer = play(*layered, StaticLayer::Always, built, fromLayer);
    const auto without = play(*everything, StaticLayer::Off, builtOff, fromLayerOff);
    ASSERT_EQ(withLayer.size(), kFrames);
    ASSERT_EQ(without.size(), kFrames);
    for (std::size_t k = 0; k < kFrames; ++k) {
        EXPECT_TRUE(withLayer[k] == without[k])
            << "frame " << k + 1 << ": the static layer changed the picture";
        if (k > 0) {
            EXPECT_TRUE(withLayer[k] != withLayer[k - 1]) << "frame " << k + 1 << " repeats the one before";
        }
    }
    EXPECT_GE(built, 3u) << "built at the start, after the recolour and after the camera rested";
    EXPECT_GE(fromLayer, 4u * 8u) << "most frames came from the layer";
    EXPECT_EQ(builtOff + fromLayerOff, 0u);
}

// Auto: a layer only once its components hold kLayerMinTriangles, and rebuilt only when what rests
// outside it pays back the rebuild within kLayerPaybackFrames frames.
TEST_F(SceneRendererTest, TheAutomaticStaticLayerWaitsForEnoughTrianglesAndPaysForItsRebuilds) {
    const Mesh big = ballMesh(96, 0.02f);  // about 28,000 triangles
    const Mesh small = ballMesh(12);       // about 700
    Mesh animated = ballMesh(12);
    ASSERT_GE(indexCountOf(big) / 3, kLayerMinTriangles);
    ASSERT_LT(indexCountOf(small) / 3 * kLayerPaybackFrames, indexCountOf(big) / 3);
    ASSERT_GE(indexCountOf(small) / 3 * 2 * kLayerPaybackFrames, indexCountOf(big) / 3);
    Result<RenderTarget> target = RenderTarget::create(context(), {64, 64, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    auto at = [](float x) { return glm::translate(glm::mat4(1.0f), {x, 0.0f, 0.0f}); };
    std::vector<DrawItem> items{{1, &animated, 1, at(0.0f)}, {2, &small, 1, at(-2.0f)}};
    std::uint64_t revision = 1;
    auto frame = [&] {
        items[0].meshRevision = ++revision;
        Result<RenderStats> r = renderer->render(*target, headOn(9.0f), items);
        EXPECT_TRUE(r.ok());
        return r.ok() ? *r : RenderStats{};
    };
    for (int k = 0; k < 4; ++k) {
        const RenderStats s = frame();
        EXPECT_FALSE(s.layerBuilt);  // 700 resting triangles are not worth a copy of the attachments
        EXPECT_EQ(s.fromLayer, 0u);
    }
    items.push_back({3, &big, 1, at(2.0f)});
    EXPECT_FALSE(frame().layerBuilt);  // the big ball is new
    EXPECT_FALSE(frame().layerBuilt);  // unchanged once
    EXPECT_TRUE(frame().layerBuilt);   // and now settled, with the small one
    EXPECT_EQ(frame().fromLayer, 2u);
    // A small ball that changes once, then rests, is not worth redrawing 28,000 triangles for.
    items.push_back({4, &small, 1, at(-3.0f)});
    for (int k = 0; k < 3; ++k) {
        const RenderStats s = frame();
        EXPECT_FALSE(s.layerBuilt);
        EXPECT_EQ(s.fromLayer, 2u);
        EXPECT_EQ(s.draws, 2u);
    }
    // Two of them are.
    items.push_back({5, &small, 1, at(-4.0f)});
    EXPECT_FALSE(frame().layerBuilt);  // new
    EXPECT_FALSE(frame().layerBuilt);  // unchanged once
    EXPECT_TRUE(frame().layerBuilt);   // settled: with the other, it pays for the rebuild
    const RenderStats after = frame();
    EXPECT_EQ(after.fromLayer, 4u);
    EXPECT_EQ(after.draws, 1u);
}

// Per-draw data (placement, colour) comes from the frame's draw records, bound kDrawWindow (128) at a
// time: a grid of 20 x 15 balls spans three windows, and each ball must be drawn where the camera puts
// it, in its own colour. A wrong window would draw balls 128 on with records of the first window: on
// top of others, leaving their own places empty; a wrong record would give a ball its neighbour's colour.
TEST_F(SceneRendererTest, EveryDrawOfManyIsPlacedAndColouredByItsOwnRecord) {
    const Mesh ball = ballMesh(12);
    constexpr int kColumns = 20, kRows = 15;
    constexpr std::uint32_t kWidth = 400, kHeight = 300;
    Result<RenderTarget> target = RenderTarget::create(context(), {kWidth, kHeight, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    const Camera camera = headOn(24.0f);
    std::vector<DrawItem> items;
    std::vector<glm::vec3> centres;
    for (int row = 0; row < kRows; ++row) {
        for (int column = 0; column < kColumns; ++column) {
            const glm::vec3 centre{(static_cast<float>(column) - 9.5f) * 1.1f,
                                   (static_cast<float>(row) - 7.0f) * 1.1f, 0.0f};
            const glm::mat4 world = glm::scale(glm::translate(glm::mat4(1.0f), centre), glm::vec3(0.4f));
            // Alternate red and blue, by both row and column, so no two neighbours share a colour.
            const bool red = (row + column) % 2 == 0;
            items.push_back({static_cast<ComponentId>(items.size() + 1), &ball, 1, world,
                             red ? glm::vec3(0.9f, 0.05f, 0.05f) : glm::vec3(0.05f, 0.05f, 0.9f)});
            centres.push_back(centre);
        }
    }
    ViewOptions bare;
    bare.grid = bare.axes = false;
    Result<RenderStats> stats = renderer->render(*target, camera, items, bare);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    ASSERT_EQ(stats->draws, items.size());
    ASSERT_GT(items.size(), 2 * std::size_t{128});
    Result<RgbaImage> image = target->readback();
    ASSERT_TRUE(image.ok());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const glm::vec3 p =
            camera.project(centres[i], {static_cast<float>(kWidth), static_cast<float>(kHeight)});
        const auto x = static_cast<std::uint32_t>(p.x), y = static_cast<std::uint32_t>(p.y);
        ASSERT_LT(x, kWidth);
        ASSERT_LT(y, kHeight);
        const std::uint8_t* pixel = image->at(x, y);
        const bool red = items[i].colour.r > 0.5f;
        SCOPED_TRACE(::testing::Message() << "ball " << i << " at (" << x << ", " << y << "): rgb "
                                          << int(pixel[0]) << " " << int(pixel[1]) << " " << int(pixel[2]));
        EXPECT_FALSE(isBackground(pixel, *image));
        if (red) {
            EXPECT_GT(pixel[0], pixel[2] + 40);
        } else {
            EXPECT_GT(pixel[2], pixel[0] + 40);
        }
    }
}

// Streaming readback: each frame's picture comes back in order, read from its own copy, while later
// frames are drawn; the queue is bounded and an empty queue is an error, not a wait.
TEST_F(SceneRendererTest, StreamedReadbacksReturnEachFrameInOrderWithoutWaitingForTheDevice) {
    Result<RenderTarget> target = RenderTarget::create(context(), {32, 24, 1});
    Result<SceneRenderer> renderer = SceneRenderer::create(context());
    ASSERT_TRUE(target.ok() && renderer.ok());
    EXPECT_FALSE(target->queueReadback().ok());  // nothing rendered yet
    Result<RgbaImage> none = target->takeReadback();
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("no readback is queued"), std::string::npos);

    ViewOptions view;
    view.grid = view.axes = false;
    const auto background = [](int frame) {
        return glm::vec3(0.05f * static_cast<float>(frame), 0.2f, 0.6f);
    };
    std::vector<RgbaImage> taken;
    constexpr int kFrames = 8;
    for (int frame = 0; frame < kFrames; ++frame) {
        view.background = background(frame);
        ASSERT_TRUE(renderer->render(*target, frontCamera(), {}, view).ok());
        ASSERT_TRUE(target->queueReadback().ok());
        if (target->queuedReadbacks() == 2) {
            Result<RgbaImage> image = target->takeReadback();
            ASSERT_TRUE(image.ok()) << image.error().message;
            taken.push_back(std::move(*image));
        }
    }
    while (target->queuedReadbacks() > 0) {
        Result<RgbaImage> image = target->takeReadback();
        ASSERT_TRUE(image.ok());
        taken.push_back(std::move(*image));
    }
    ASSERT_EQ(taken.size(), static_cast<std::size_t>(kFrames));
    for (int frame = 0; frame < kFrames; ++frame) {
        // Red rises by 0.05 linear per frame: each picture is its own frame's, none overwritten.
        view.background = background(frame);
        ASSERT_TRUE(renderer->render(*target, frontCamera(), {}, view).ok());
        Result<RgbaImage> expected = target->readback();
        ASSERT_TRUE(expected.ok());
        EXPECT_EQ(taken[static_cast<std::size_t>(frame)].pixels, expected->pixels) << "frame " << frame;
    }

    for (std::size_t i = 0; i < RenderTarget::kMaxQueuedReadbacks; ++i)
        ASSERT_TRUE(target->queueReadback().ok());
    Result<void> tooMany = target->queueReadback();
    ASSERT_FALSE(tooMany.ok());
    EXPECT_NE(tooMany.error().message.find("takeReadback"), std::string::npos);
    while (target->queuedReadbacks() > 0) ASSERT_TRUE(target->takeReadback().ok());
}

}  // namespace
}  // namespace sf
