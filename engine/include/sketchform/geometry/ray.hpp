// sketchform/geometry/ray.hpp: a 3D ray, shared by the camera (render/camera.hpp, screenRay) and the
// ray queries (geometry/mesh_bvh.hpp, pick/picker.hpp), so a screen ray goes straight into a pick.
//
// Who may include: any module.
#pragma once

#include <glm/vec3.hpp>

namespace sf {

// A ray origin + t * direction, t >= 0. The direction need not be unit length (a transformed ray is
// not); t is then in units of the direction's length. A zero or non-finite direction hits nothing.
// Camera::screenRay returns world-space rays with a unit direction.
struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
};

}  // namespace sf
