// sketchform/render/frustum.hpp: world-space bounds of a transformed box and the view-frustum test that
// the scene renderer culls components with (and that the preview level of detail and, later, playback
// use to skip what is out of view). Vulkan-free maths on glm.
//
// Who may include: render, editor, cli and their tests.
//
// Space: world, model units (see camera.hpp). The frustum is the one of a view-projection matrix with
// Vulkan's clip conventions (camera.hpp): -w <= x, y <= w and 0 <= z <= w inside, so it has six planes,
// near and far included.
//
// The test is conservative: a box is reported outside only when it lies wholly behind one of the six
// planes. A box outside near a corner of the frustum (outside two planes at once but behind neither
// alone) is reported inside and drawn: a false "inside" costs a draw, a false "outside" would lose a
// visible component, so only the first may happen. Empty bounds are outside; bounds with NaN are inside
// (never culled, so a bad transform shows rather than vanishes).
#pragma once

#include <sketchform/geometry/mesh.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <array>

namespace sf {

// The box that holds `local` transformed by `world` (the eight corners' bounds, so rotated boxes grow).
// Empty in, empty out.
[[nodiscard]] Bounds transformBounds(const Bounds& local, const glm::mat4& world);

struct Frustum {
    // Plane i is (n, d) with |n| = 1: a point p is on the inside when dot(n, p) + d >= 0.
    // Order: left, right, bottom, top, near, far.
    std::array<glm::vec4, 6> planes{};

    [[nodiscard]] static Frustum fromViewProjection(const glm::mat4& viewProjection);
    // False when `world` is certainly outside (see above).
    [[nodiscard]] bool intersects(const Bounds& world) const;
};

}  // namespace sf
