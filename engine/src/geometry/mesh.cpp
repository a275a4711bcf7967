#include <sketchform/geometry/mesh.hpp>

#include <glm/common.hpp>

namespace sf {

Bounds computeBounds(const Mesh& mesh) {
    Bounds b;
    if (mesh.positions.empty()) return b;
    b.lo = b.hi = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    b.empty = false;
    return b;
}

}  // namespace sf
