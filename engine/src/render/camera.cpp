#include <sketchform/render/camera.hpp>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace sf {

void Camera::orbit(float deltaYawDegrees, float deltaPitchDegrees) {
    yawDegrees = std::fmod(yawDegrees + deltaYawDegrees, 360.0f);
    if (yawDegrees < 0.0f) yawDegrees += 360.0f;
    pitchDegrees = std::clamp(pitchDegrees + deltaPitchDegrees, -90.0f, 90.0f);
}

void Camera::pan(glm::vec2 deltaPixels, glm::vec2 viewport) {
    if (viewport.y <= 0.0f) return;
    // World units per pixel at the target's depth: the view's height there over the viewport's height.
    const float viewHeight = 2.0f * distance * std::tan(glm::radians(fovYDegrees) * 0.5f);
    const float perPixel = viewHeight / viewport.y;
    target -= right() * (deltaPixels.x * perPixel);
    target += up() * (deltaPixels.y * perPixel);
}

void Camera::zoom(float factor) {
    if (!(factor > 0.0f)) return;
    distance = std::clamp(distance * factor, kMinDistance, kMaxDistance);
}

void Camera::frameAll(const Bounds& bounds, float aspect, float margin) {
    if (bounds.empty) {
        target = glm::vec3(0.0f);
        distance = 5.0f;
        return;
    }
    target = (bounds.lo + bounds.hi) * 0.5f;
    const float radius = std::max(glm::length(bounds.hi - bounds.lo) * 0.5f, kMinDistance);
    const float halfY = glm::radians(fovYDegrees) * 0.5f;
    const float halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-3f));
    // The sphere around the bounds touches both pairs of side planes at distance r / sin(half angle);
    // the orthographic view's half height at that distance, r / cos(half angle), also holds it.
    const float half = std::min(halfX, halfY);
    distance = std::clamp(radius / std::sin(half) * std::max(margin, 1.0f), kMinDistance, kMaxDistance);
}

void Camera::setView(ViewPreset preset) {
    switch (preset) {
        case ViewPreset::Front:
            yawDegrees = 0.0f;
            pitchDegrees = 0.0f;
            break;
        case ViewPreset::Side:
            yawDegrees = 90.0f;
            pitchDegrees = 0.0f;
            break;
        case ViewPreset::Top:
            yawDegrees = 0.0f;
            pitchDegrees = 90.0f;
            break;
    }
}

glm::vec3 Camera::eye() const {
    return target - forward() * distance;
}

glm::vec3 Camera::forward() const {
    const float yaw = glm::radians(yawDegrees);
    const float pitch = glm::radians(std::clamp(pitchDegrees, -90.0f, 90.0f));
    return -glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
}

glm::vec3 Camera::right() const {
    const float yaw = glm::radians(yawDegrees);
    return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

glm::vec3 Camera::up() const {
    return glm::normalize(glm::cross(right(), forward()));
}

glm::mat4 Camera::viewMatrix() const {
    // Built from the basis rather than glm::lookAt so the top view (forward parallel to world y) keeps
    // its documented orientation instead of degenerating.
    const glm::vec3 r = right();
    const glm::vec3 u = up();
    const glm::vec3 f = forward();
    const glm::vec3 e = eye();
    glm::mat4 view(1.0f);
    view[0][0] = r.x;
    view[1][0] = r.y;
    view[2][0] = r.z;
    view[0][1] = u.x;
    view[1][1] = u.y;
    view[2][1] = u.z;
    view[0][2] = -f.x;
    view[1][2] = -f.y;
    view[2][2] = -f.z;
    view[3][0] = -glm::dot(r, e);
    view[3][1] = -glm::dot(u, e);
    view[3][2] = glm::dot(f, e);
    return view;
}

glm::mat4 Camera::projectionMatrix(float aspect) const {
    const float fov = glm::radians(std::clamp(fovYDegrees, 1.0f, 170.0f));
    glm::mat4 proj;
    if (projection == ProjectionKind::Perspective) {
        proj = glm::perspectiveRH_ZO(fov, aspect, nearPlane(), farPlane());
    } else {
        const float halfHeight = distance * std::tan(fov * 0.5f);
        const float halfWidth = halfHeight * aspect;
        proj = glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, nearPlane(), farPlane());
    }
    proj[1][1] = -proj[1][1];  // Vulkan's clip space has y pointing down the screen
    return proj;
}

glm::mat4 Camera::viewProjection(float aspect) const {
    return projectionMatrix(aspect) * viewMatrix();
}

glm::vec3 Camera::project(glm::vec3 world, glm::vec2 viewport) const {
    const glm::vec4 clip = viewProjection(viewport.x / viewport.y) * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * viewport.x, (ndc.y * 0.5f + 0.5f) * viewport.y, ndc.z};
}

Ray Camera::screenRay(glm::vec2 pixel, glm::vec2 viewport) const {
    const glm::mat4 inverse = glm::inverse(viewProjection(viewport.x / viewport.y));
    const glm::vec2 ndc = pixel / viewport * 2.0f - 1.0f;
    const glm::vec4 nearPoint = inverse * glm::vec4(ndc, 0.0f, 1.0f);
    const glm::vec4 farPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w;
    const glm::vec3 b = glm::vec3(farPoint) / farPoint.w;
    return {a, glm::normalize(b - a)};
}

}  // namespace sf
