// sketchform/render/camera.hpp: the viewport camera (orbit, pan, zoom, frame-all, front/side/top views,
// perspective or orthographic) and the matrices and picking rays it gives. Vulkan-free maths on glm.
//
// Who may include: render, editor, cli and their tests (picking consumes screenRay).
//
// World space: model units, y up (components stand upright through their transforms). The camera looks
// at `target` from `distance` away, in the direction given by yaw and pitch in degrees:
//   eye = target + distance * (sin(yaw) cos(pitch), sin(pitch), cos(yaw) cos(pitch))
// so yaw 0, pitch 0 is the front view (eye on +z, looking down -z, x to the right); yaw 90 the side view
// (eye on +x, looking down -x, -z to the right); pitch 90 the top view (looking down -y, x to the right,
// -z up the screen). Screen right is (cos yaw, 0, -sin yaw) at every pitch, so the top view is not
// degenerate. Pitch is clamped to [-90, 90]; yaw is kept in [0, 360).
//
// Matrices are for Vulkan: right-handed view, clip space with y pointing down the screen and depth 0 at
// the near plane, 1 at the far plane. Pixels: (0, 0) is the top-left corner of the viewport, (w, h) the
// bottom-right; the centre of pixel (i, j) is (i + 0.5, j + 0.5).
//
// Orthographic: the view shows the same height at the target as the perspective view would
// (2 distance tan(fovY / 2)), so switching projection keeps the framing, and zoom works in both.
#pragma once

#include <sketchform/geometry/mesh.hpp>

#include <glm/mat4x4.hpp>
#include <sketchform/geometry/ray.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sf {

enum class ProjectionKind { Perspective, Orthographic };
enum class ViewPreset { Front, Side, Top };

struct Camera {
    glm::vec3 target{0.0f};
    float distance = 5.0f;       // > 0, model units; zoom clamps it to kMinDistance..kMaxDistance
    float yawDegrees = 30.0f;    // around world y
    float pitchDegrees = 20.0f;  // elevation, -90..90
    float fovYDegrees = 40.0f;   // perspective's vertical field of view, 1..170
    ProjectionKind projection = ProjectionKind::Perspective;

    bool operator==(const Camera&) const = default;

    static constexpr float kMinDistance = 1e-3f;
    static constexpr float kMaxDistance = 1e6f;

    // Adds to yaw and pitch (degrees), wrapping yaw and clamping pitch.
    void orbit(float deltaYawDegrees, float deltaPitchDegrees);
    // Moves target (and so the eye) in the view plane by `delta` pixels of a viewport of `viewport`
    // pixels, so the point under the cursor follows the cursor at the target's depth. Dragging right
    // moves the scene right (the camera left).
    void pan(glm::vec2 deltaPixels, glm::vec2 viewport);
    // Multiplies distance by `factor` (> 0; < 1 zooms in), clamped.
    void zoom(float factor);
    // Points at the bounds' centre from the current direction, at the distance where the bounds' sphere
    // fits the view (both the vertical and horizontal field of view of a viewport of this aspect ratio,
    // width / height > 0), with `margin` (>= 1) of room. Empty bounds: target the origin, distance 5.
    void frameAll(const Bounds& bounds, float aspect, float margin = 1.1f);
    // Sets yaw and pitch to the preset's (see above); target and distance are kept.
    void setView(ViewPreset preset);

    [[nodiscard]] glm::vec3 eye() const;
    [[nodiscard]] glm::vec3 forward() const;  // unit, from eye to target
    [[nodiscard]] glm::vec3 right() const;    // unit, screen right
    [[nodiscard]] glm::vec3 up() const;       // unit, screen up
    // Near and far planes: they scale with distance so depth precision follows the zoom.
    [[nodiscard]] float nearPlane() const { return distance * 0.01f; }
    [[nodiscard]] float farPlane() const { return distance * 100.0f; }

    [[nodiscard]] glm::mat4 viewMatrix() const;
    // aspect = width / height, > 0.
    [[nodiscard]] glm::mat4 projectionMatrix(float aspect) const;
    [[nodiscard]] glm::mat4 viewProjection(float aspect) const;

    // The world point's pixel position (x, y) and depth (z, 0..1 between the planes) in a viewport of
    // `viewport` pixels. Points behind the eye give meaningless values.
    [[nodiscard]] glm::vec3 project(glm::vec3 world, glm::vec2 viewport) const;
    // The ray through `pixel` (any real position, not only a pixel centre): origin on the near plane,
    // pointing into the scene. Perspective rays fan out from the eye; orthographic rays are parallel to
    // forward(). Precondition: viewport components > 0.
    [[nodiscard]] Ray screenRay(glm::vec2 pixel, glm::vec2 viewport) const;
};

}  // namespace sf
