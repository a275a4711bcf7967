#include "app/transform_tool.hpp"

#include <glm/ext/matrix_transform.hpp>
#include <glm/ext/scalar_constants.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace sf::editor {
namespace {

bool finite(glm::vec2 v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}
bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::mat3 rotationOf(glm::vec3 degrees) {
    glm::mat4 m(1.0f);
    m = glm::rotate(m, glm::radians(degrees.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(degrees.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(degrees.x), glm::vec3(1, 0, 0));
    return glm::mat3(m);
}

// The mouse in a y-up frame centred on the pivot (pixels).
glm::vec2 fromPivot(glm::vec2 mouse, glm::vec2 pivot) {
    return {mouse.x - pivot.x, pivot.y - mouse.y};
}

// Keeps a scale within what validateComponent accepts, keeping its sign.
float clampScale(float s) {
    const float magnitude = std::clamp(std::abs(s), 1.0e-6f, 1.0e6f);
    return s < 0.0f ? -magnitude : magnitude;
}

}  // namespace

glm::vec3 eulerDegreesOf(const glm::mat3& r) {
    // R = Rz(c) Ry(b) Rx(a); glm is column-major, r[col][row]. Row 2 is (-sin b, cos b sin a, cos b cos a).
    const float sinB = std::clamp(-r[0][2], -1.0f, 1.0f);
    const float b = std::asin(sinB);
    float a = 0.0f;
    float c = 0.0f;
    if (std::abs(sinB) < 0.99999f) {
        a = std::atan2(r[1][2], r[2][2]);
        c = std::atan2(r[0][1], r[0][0]);
    } else {
        // Gimbal lock: only a +- c is defined; put it all in c.
        c = std::atan2(-r[1][0], r[1][1]);
    }
    return glm::degrees(glm::vec3(a, b, c));
}

bool TransformTool::start(TransformMode mode, std::vector<Item> items, glm::vec2 mouse,
                          const ViewBasis& view) {
    if (running_ || items.empty() || !finite(mouse) || !finite(view.right) || !finite(view.up) ||
        !finite(view.forward) || !finite(view.pivot) || !(view.worldPerPixel > 0.0f) ||
        !std::isfinite(view.worldPerPixel)) {
        return false;
    }
    running_ = true;
    cancelled_ = false;
    mode_ = mode;
    axis_ = AxisLock::Free;
    items_ = std::move(items);
    view_ = view;
    startMouse_ = mouse_ = mouse;
    return true;
}

const char* TransformTool::label() const {
    static constexpr const char* kLabels[3][4] = {{"Grab", "Grab X", "Grab Y", "Grab Z"},
                                                  {"Scale", "Scale X", "Scale Y", "Scale Z"},
                                                  {"Rotate", "Rotate X", "Rotate Y", "Rotate Z"}};
    return kLabels[static_cast<int>(mode_)][static_cast<int>(axis_)];
}

glm::vec3 TransformTool::axisVector() const {
    switch (axis_) {
        case AxisLock::X:
            return {1, 0, 0};
        case AxisLock::Y:
            return {0, 1, 0};
        case AxisLock::Z:
            return {0, 0, 1};
        case AxisLock::Free:
            break;
    }
    return {0, 0, 0};
}

Transform TransformTool::apply(const Item& item) const {
    Transform t = item.original;
    if (cancelled_) return t;
    const glm::vec2 pixels = mouse_ - startMouse_;
    switch (mode_) {
        case TransformMode::Grab: {
            const glm::vec2 m = glm::vec2(pixels.x, -pixels.y) * view_.worldPerPixel;  // in (right, up)
            glm::vec3 world = m.x * view_.right + m.y * view_.up;
            if (axis_ != AxisLock::Free) {
                // Move along the axis so the object follows the mouse's projection on the axis as seen
                // on screen. An axis pointing at the viewer barely shows, so its screen length is
                // clamped: the motion stays finite rather than flying off.
                const glm::vec3 axis = axisVector();
                const glm::vec2 onScreen(glm::dot(axis, view_.right), glm::dot(axis, view_.up));
                const float lengthSquared = std::max(glm::dot(onScreen, onScreen), 0.01f);
                world = axis * (glm::dot(m, onScreen) / lengthSquared);
            }
            t.translate += item.worldToParent * world;
            break;
        }
        case TransformMode::Scale: {
            // Ratio of distances to the pivot; a start within a few pixels of the pivot would make the
            // first pixel of motion a huge jump, so the start distance is at least 4 px.
            const float from = std::max(glm::length(startMouse_ - view_.pivot), 4.0f);
            const float factor = std::clamp(glm::length(mouse_ - view_.pivot) / from, 1.0e-4f, 1.0e4f);
            if (axis_ == AxisLock::Free) {
                t.scale *= factor;
            } else {
                t.scale[static_cast<int>(axis_) - 1] *= factor;
            }
            for (int i = 0; i < 3; ++i) t.scale[i] = clampScale(t.scale[i]);
            break;
        }
        case TransformMode::Rotate: {
            const glm::vec2 a = fromPivot(startMouse_, view_.pivot);
            const glm::vec2 b = fromPivot(mouse_, view_.pivot);
            if (glm::length(a) < 1.0f || glm::length(b) < 1.0f) break;  // at the pivot the angle is undefined
            // Counter-clockwise on screen turns about the axis that points at the viewer.
            const float angle = std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
            glm::vec3 axis = -view_.forward;
            if (axis_ != AxisLock::Free) {
                axis = axisVector();
                if (glm::dot(axis, view_.forward) > 0.0f) axis = -axis;  // it points away: turn the other way
            }
            const glm::mat3 turn = glm::mat3(glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis)));
            t.rotateDegrees = eulerDegreesOf(turn * rotationOf(t.rotateDegrees));
            break;
        }
    }
    return t;
}

std::vector<Transform> TransformTool::transforms() const {
    std::vector<Transform> out;
    out.reserve(items_.size());
    for (const Item& item : items_) out.push_back(apply(item));
    return out;
}

ToolEvent TransformTool::mouseMove(glm::vec2 mouse) {
    if (!running_ || !finite(mouse)) return ToolEvent::Ignored;
    mouse_ = mouse;
    return ToolEvent::Updated;
}

ToolEvent TransformTool::key(Key key) {
    if (!running_) return ToolEvent::Ignored;
    auto lock = [this](AxisLock axis) {
        axis_ = axis_ == axis ? AxisLock::Free : axis;
        return ToolEvent::Updated;
    };
    switch (key) {
        case Key::X:
            return lock(AxisLock::X);
        case Key::Y:
            return lock(AxisLock::Y);
        case Key::Z:
            return lock(AxisLock::Z);
        case Key::Enter:
            running_ = false;
            return ToolEvent::Confirmed;
        case Key::Escape:
            running_ = false;
            cancelled_ = true;
            return ToolEvent::Cancelled;
        default:
            return ToolEvent::Ignored;
    }
}

ToolEvent TransformTool::click(MouseButton button) {
    if (!running_) return ToolEvent::Ignored;
    if (button == MouseButton::Left) return key(Key::Enter);
    if (button == MouseButton::Right) return key(Key::Escape);
    return ToolEvent::Ignored;
}

Transform placeOnSurface(const glm::mat4& targetWorld, glm::vec3 hitPosition, glm::vec3 hitNormal,
                         const Transform& current) {
    const float det = glm::determinant(glm::mat3(targetWorld));
    if (!std::isfinite(det) || std::abs(det) < 1e-12f) return current;
    const glm::mat4 toLocal = glm::inverse(targetWorld);
    Transform placed = current;
    placed.translate = glm::vec3(toLocal * glm::vec4(hitPosition, 1.0f));
    // Normals go to the local frame by the transpose of the world's linear part (the inverse of the
    // inverse-transpose that took them to world space).
    glm::vec3 normal = glm::mat3(glm::transpose(targetWorld)) * hitNormal;
    const float length = glm::length(normal);
    normal = std::isfinite(length) && length > 1e-12f ? normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const float cosAngle = std::clamp(glm::dot(up, normal), -1.0f, 1.0f);
    const glm::vec3 axis = glm::cross(up, normal);
    glm::mat3 rotation(1.0f);
    if (glm::length(axis) > 1e-6f) {
        rotation = glm::mat3(glm::rotate(glm::mat4(1.0f), std::acos(cosAngle), glm::normalize(axis)));
    } else if (cosAngle < 0.0f) {
        rotation = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(1.0f, 0.0f, 0.0f)));
    }
    placed.rotateDegrees = eulerDegreesOf(rotation);
    return placed;
}

}  // namespace sf::editor
