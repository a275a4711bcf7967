#include <sketchform/render/camera.hpp>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace sf {
namespace {

constexpr glm::vec2 kViewport{320.0f, 200.0f};

float distanceToRay(const Ray& ray, glm::vec3 p) {
    return glm::length(glm::cross(p - ray.origin, ray.direction));
}

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

class CameraBoth : public ::testing::TestWithParam<ProjectionKind> {};

TEST_P(CameraBoth, TheRayThroughAPointsPixelPassesThroughThePoint) {
    Camera camera;
    camera.projection = GetParam();
    camera.target = {0.5f, 1.0f, -0.25f};
    camera.yawDegrees = 37.0f;
    camera.pitchDegrees = 24.0f;
    camera.distance = 6.0f;
    for (glm::vec3 p :
         {glm::vec3(0.5f, 1.0f, -0.25f), glm::vec3(1.7f, 0.2f, 0.4f), glm::vec3(-1.0f, 2.5f, 1.0f)}) {
        const glm::vec3 pixel = camera.project(p, kViewport);
        EXPECT_GT(pixel.z, 0.0f);
        EXPECT_LT(pixel.z, 1.0f);
        const Ray ray = camera.screenRay({pixel.x, pixel.y}, kViewport);
        EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-5f);
        EXPECT_LT(distanceToRay(ray, p), 1e-3f);
        EXPECT_GT(glm::dot(p - ray.origin, ray.direction), 0.0f);  // in front of the origin
    }
}

TEST_P(CameraBoth, FrameAllKeepsEveryCornerOfTheBoundsInView) {
    Camera camera;
    camera.projection = GetParam();
    camera.yawDegrees = 200.0f;
    camera.pitchDegrees = -30.0f;
    Bounds bounds{{-3.0f, 0.0f, -1.0f}, {5.0f, 2.0f, 0.5f}, false};
    for (float aspect : {0.5f, 1.0f, 2.5f}) {
        camera.frameAll(bounds, aspect);
        const glm::vec2 viewport{100.0f * aspect, 100.0f};
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner{(i & 1) ? bounds.hi.x : bounds.lo.x, (i & 2) ? bounds.hi.y : bounds.lo.y,
                                   (i & 4) ? bounds.hi.z : bounds.lo.z};
            const glm::vec3 p = camera.project(corner, viewport);
            EXPECT_GE(p.x, 0.0f) << "aspect " << aspect << " corner " << i;
            EXPECT_LE(p.x, viewport.x);
            EXPECT_GE(p.y, 0.0f);
            EXPECT_LE(p.y, viewport.y);
            EXPECT_GT(p.z, 0.0f);
            EXPECT_LT(p.z, 1.0f);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Projections, CameraBoth,
                         ::testing::Values(ProjectionKind::Perspective, ProjectionKind::Orthographic));

TEST(Camera, ViewsLookDownTheirAxes) {
    Camera camera;
    camera.setView(ViewPreset::Front);
    expectNear(camera.forward(), {0, 0, -1});
    expectNear(camera.up(), {0, 1, 0});
    expectNear(camera.right(), {1, 0, 0});
    camera.setView(ViewPreset::Side);
    expectNear(camera.forward(), {-1, 0, 0});
    expectNear(camera.up(), {0, 1, 0});
    camera.setView(ViewPreset::Top);
    expectNear(camera.forward(), {0, -1, 0});
    expectNear(camera.right(), {1, 0, 0});
    expectNear(camera.up(), {0, 0, -1});
}

TEST(Camera, WorldUpIsUpOnScreenAndRightIsRight) {
    Camera camera;
    camera.setView(ViewPreset::Front);
    const glm::vec3 centre = camera.project({0, 0, 0}, kViewport);
    const glm::vec3 above = camera.project({0, 1, 0}, kViewport);
    const glm::vec3 right = camera.project({1, 0, 0}, kViewport);
    EXPECT_NEAR(centre.x, kViewport.x / 2, 1e-3f);
    EXPECT_NEAR(centre.y, kViewport.y / 2, 1e-3f);
    EXPECT_LT(above.y, centre.y);  // pixel y grows downwards
    EXPECT_GT(right.x, centre.x);
    const glm::vec3 near = camera.project(camera.target + camera.forward() * -1.0f, kViewport);
    EXPECT_LT(near.z, centre.z);  // closer to the eye: smaller depth
}

TEST(Camera, OrbitWrapsYawAndClampsPitch) {
    Camera camera;
    camera.yawDegrees = 350.0f;
    camera.pitchDegrees = 80.0f;
    camera.orbit(20.0f, 30.0f);
    EXPECT_NEAR(camera.yawDegrees, 10.0f, 1e-4f);
    EXPECT_EQ(camera.pitchDegrees, 90.0f);
    camera.orbit(-30.0f, -500.0f);
    EXPECT_NEAR(camera.yawDegrees, 340.0f, 1e-4f);
    EXPECT_EQ(camera.pitchDegrees, -90.0f);
}

TEST(Camera, PanKeepsThePointUnderTheCursorAtTheTargetsDepth) {
    Camera camera;
    const glm::vec3 point = camera.target + camera.right() * 0.3f;
    const glm::vec3 before = camera.project(point, kViewport);
    camera.pan({25.0f, -10.0f}, kViewport);
    const glm::vec3 after = camera.project(point, kViewport);
    EXPECT_NEAR(after.x - before.x, 25.0f, 0.05f);
    EXPECT_NEAR(after.y - before.y, -10.0f, 0.05f);
}

TEST(Camera, ZoomScalesDistanceWithinLimits) {
    Camera camera;
    camera.distance = 4.0f;
    camera.zoom(0.5f);
    EXPECT_FLOAT_EQ(camera.distance, 2.0f);
    camera.zoom(0.0f);  // ignored
    EXPECT_FLOAT_EQ(camera.distance, 2.0f);
    camera.zoom(1e-12f);
    EXPECT_FLOAT_EQ(camera.distance, Camera::kMinDistance);
}

TEST(Camera, FrameAllOfNothingLooksAtTheOrigin) {
    Camera camera;
    camera.target = {4, 4, 4};
    camera.frameAll(Bounds{}, 1.0f);
    expectNear(camera.target, {0, 0, 0});
    EXPECT_FLOAT_EQ(camera.distance, 5.0f);
}

}  // namespace
}  // namespace sf
