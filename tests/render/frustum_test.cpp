#include <sketchform/render/camera.hpp>
#include <sketchform/render/frustum.hpp>

#include <gtest/gtest.h>
#include <glm/ext/matrix_transform.hpp>

#include <limits>
#include <numbers>

namespace sf {
namespace {

Bounds box(glm::vec3 lo, glm::vec3 hi) {
    return {lo, hi, false};
}

Camera frontCamera() {
    Camera camera;
    camera.target = {0, 0, 0};
    camera.distance = 10.0f;
    camera.yawDegrees = 0.0f;  // eye on +z looking down -z
    camera.pitchDegrees = 0.0f;
    return camera;
}

TEST(TransformBounds, TranslatesAndScalesTheBox) {
    const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1.0f), {1, 2, 3}), {2, 3, 4});
    const Bounds b = transformBounds(box({-1, -1, -1}, {1, 1, 1}), m);
    EXPECT_FALSE(b.empty);
    EXPECT_FLOAT_EQ(b.lo.x, -1.0f);
    EXPECT_FLOAT_EQ(b.hi.x, 3.0f);
    EXPECT_FLOAT_EQ(b.lo.y, -1.0f);
    EXPECT_FLOAT_EQ(b.hi.z, 7.0f);
}

TEST(TransformBounds, ARotatedBoxHoldsEveryRotatedCorner) {
    const glm::mat4 m = glm::rotate(glm::mat4(1.0f), std::numbers::pi_v<float> / 4, glm::vec3(0, 0, 1));
    const Bounds local = box({0, 0, 0}, {2, 1, 1});
    const Bounds b = transformBounds(local, m);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? 2.0f : 0.0f, (i & 2) ? 1.0f : 0.0f, (i & 4) ? 1.0f : 0.0f);
        const glm::vec3 w = glm::vec3(m * glm::vec4(corner, 1.0f));
        for (int a = 0; a < 3; ++a) {
            EXPECT_LE(b.lo[a], w[a] + 1e-5f);
            EXPECT_GE(b.hi[a], w[a] - 1e-5f);
        }
    }
}

TEST(TransformBounds, EmptyStaysEmpty) {
    EXPECT_TRUE(transformBounds(Bounds{}, glm::mat4(1.0f)).empty);
}

TEST(Frustum, KeepsWhatIsInViewAndDropsWhatIsBehindOrFarToTheSide) {
    const Camera camera = frontCamera();
    const Frustum f = Frustum::fromViewProjection(camera.viewProjection(1.0f));
    EXPECT_TRUE(f.intersects(box({-1, -1, -1}, {1, 1, 1})));          // at the target
    EXPECT_FALSE(f.intersects(box({-1, -1, 11}, {1, 1, 13})));        // behind the eye (z = 10)
    EXPECT_FALSE(f.intersects(box({40, -1, -1}, {42, 1, 1})));        // far to the right
    EXPECT_FALSE(f.intersects(box({-1, 40, -1}, {1, 42, 1})));        // far above
    EXPECT_FALSE(f.intersects(box({-1, -1, -2000}, {1, 1, -1990})));  // beyond the far plane (1000)
}

TEST(Frustum, KeepsABoxStraddlingTheEdge) {
    const Camera camera = frontCamera();
    const Frustum f = Frustum::fromViewProjection(camera.viewProjection(1.0f));
    // Half width of the view at the target: 10 tan(20 deg) = 3.64. A box from 3 to 5 crosses the edge.
    EXPECT_TRUE(f.intersects(box({3, -0.5f, -0.5f}, {5, 0.5f, 0.5f})));
    EXPECT_FALSE(f.intersects(box({4, -0.5f, -0.5f}, {5, 0.5f, 0.5f})));
    // And a box that holds the eye itself.
    EXPECT_TRUE(f.intersects(box({-1, -1, 9}, {1, 1, 11})));
}

TEST(Frustum, WorksOrthographicAndFromAnyDirection) {
    Camera camera = frontCamera();
    camera.projection = ProjectionKind::Orthographic;
    camera.yawDegrees = 90.0f;  // eye on +x
    const Frustum f = Frustum::fromViewProjection(camera.viewProjection(2.0f));
    EXPECT_TRUE(f.intersects(box({-1, -1, -1}, {1, 1, 1})));
    EXPECT_FALSE(f.intersects(box({11, -1, -1}, {12, 1, 1})));  // behind the eye
    EXPECT_FALSE(f.intersects(box({-1, -1, 20}, {1, 1, 21})));  // off the side of the view
    EXPECT_TRUE(f.intersects(box({-1, -1, 6}, {1, 1, 8})));     // within the wider (aspect 2) view
}

TEST(Frustum, EmptyBoundsAreOutsideAndNaNIsNeverCulled) {
    const Frustum f = Frustum::fromViewProjection(frontCamera().viewProjection(1.0f));
    EXPECT_FALSE(f.intersects(Bounds{}));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(f.intersects(box({nan, nan, nan}, {nan, nan, nan})));
}

}  // namespace
}  // namespace sf
