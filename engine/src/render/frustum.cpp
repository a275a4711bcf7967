// Frustum planes from the view-projection matrix (Gribb and Hartmann, "Fast extraction of viewing frustum
// planes from the world-view-projection matrix", 2001), adapted to Vulkan's 0..w depth range: the near
// plane is row 2 alone instead of row 3 + row 2.
#include <sketchform/render/frustum.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>

namespace sf {

Bounds transformBounds(const Bounds& local, const glm::mat4& world) {
    if (local.empty) return {};
    // Centre and half extents: the new half extents are |M| times the old (Arvo, "Transforming axis-
    // aligned bounding boxes", Graphics Gems 1990), the same box as the eight corners' bounds.
    const glm::vec3 centre = (local.lo + local.hi) * 0.5f;
    const glm::vec3 half = (local.hi - local.lo) * 0.5f;
    const glm::vec3 c = glm::vec3(world * glm::vec4(centre, 1.0f));
    glm::vec3 h(0.0f);
    for (int column = 0; column < 3; ++column) h += glm::abs(glm::vec3(world[column])) * half[column];
    return {c - h, c + h, false};
}

Frustum Frustum::fromViewProjection(const glm::mat4& m) {
    const auto row = [&m](int i) { return glm::vec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
    Frustum f;
    f.planes = {row(3) + row(0), row(3) - row(0), row(3) + row(1), row(3) - row(1), row(2), row(3) - row(2)};
    for (glm::vec4& p : f.planes) {
        const float length = glm::length(glm::vec3(p));
        if (length > 0.0f) p /= length;
    }
    return f;
}

bool Frustum::intersects(const Bounds& world) const {
    if (world.empty) return false;
    for (const glm::vec4& p : planes) {
        // The box corner farthest along the plane's normal: if even it is behind, all of the box is.
        const glm::vec3 far(p.x >= 0.0f ? world.hi.x : world.lo.x, p.y >= 0.0f ? world.hi.y : world.lo.y,
                            p.z >= 0.0f ? world.hi.z : world.lo.z);
        if (glm::dot(glm::vec3(p), far) + p.w < 0.0f) return false;
    }
    return true;
}

}  // namespace sf
