// app/transform_tool.hpp: the viewport's G / S / R tool (move, scale, rotate the selection with the
// mouse, as in Blender) as a state machine without a window (issue 5, "Viewport").
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// Use with EditorSession so a whole drag is one undo step: on start() call session.begin(label()); on
// every move, updateComponent() each selected component with transforms(); on Confirmed commit(); on
// Cancelled cancel() (the tool's transforms() are then the originals again, for a window without a
// session).
//
// Spaces: the mouse in viewport pixels, +x right, +y DOWN (as windows report it). The ViewBasis gives
// the camera's world axes and the world size of one pixel at the selection, so the moved object stays
// under the cursor. Transforms are the components' local ones (scene/animation.hpp): translation is
// converted from world to the parent's space with Item::worldToParent; rotation axes are the parent's
// (the world's for components without a parent); scale axes are the component's own, because a
// Transform scales before it rotates (a scale along a world axis of a rotated object would shear).
#pragma once

#include "app/keymap.hpp"

#include <sketchform/scene/animation.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace sf::editor {

enum class TransformMode : std::uint8_t { Grab, Scale, Rotate };
enum class AxisLock : std::uint8_t { Free, X, Y, Z };
enum class MouseButton : std::uint8_t { Left, Right, Middle };

struct ViewBasis {
    glm::vec3 right{1.0f, 0.0f, 0.0f};     // world direction of screen +x, unit length
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // world direction of screen up (-y in pixels), unit length
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  // world direction the camera looks, unit length
    float worldPerPixel = 0.01f;           // world units of one pixel at the pivot's depth, > 0
    glm::vec2 pivot{0.0f};                 // the selection's centre on screen, pixels (scale and rotate)
};

// What an input did to the tool.
enum class ToolEvent : std::uint8_t {
    Ignored,    // not the tool's input (or the tool is not running)
    Updated,    // the transforms changed (mouse move, axis lock): update the Document
    Confirmed,  // Enter or left click: keep the transforms, the tool stops
    Cancelled,  // Escape or right click: transforms() are the originals again, the tool stops
};

class TransformTool {
public:
    struct Item {
        ComponentId id = kNoComponent;
        Transform original;
        glm::mat3 worldToParent{1.0f};  // inverse of the parent's world linear part; identity for none
    };

    // Starts the tool at `mouse` over `items` (ignored if empty, or while running: returns false).
    // Non-finite input (a mouse position, a basis with NaN or worldPerPixel <= 0) is refused the same way.
    bool start(TransformMode mode, std::vector<Item> items, glm::vec2 mouse, const ViewBasis& view);
    [[nodiscard]] bool running() const { return running_; }
    [[nodiscard]] TransformMode mode() const { return mode_; }
    [[nodiscard]] AxisLock axis() const { return axis_; }
    // "Grab", "Scale" or "Rotate", with the axis when locked ("Grab X"): an undo label.
    [[nodiscard]] const char* label() const;

    // The mouse moved. Non-finite positions are ignored.
    ToolEvent mouseMove(glm::vec2 mouse);
    // X, Y, Z lock to that axis (pressing the locked axis again frees it); Enter confirms;
    // Escape cancels; other keys are Ignored. Modifiers are ignored.
    ToolEvent key(Key key);
    // Left confirms, right cancels, middle is Ignored.
    ToolEvent click(MouseButton button);

    // The transforms to show now, one per item in start()'s order (the originals after a cancel).
    [[nodiscard]] const std::vector<Item>& items() const { return items_; }
    [[nodiscard]] std::vector<Transform> transforms() const;

private:
    Transform apply(const Item& item) const;
    [[nodiscard]] glm::vec3 axisVector() const;

    bool running_ = false;
    bool cancelled_ = false;
    TransformMode mode_ = TransformMode::Grab;
    AxisLock axis_ = AxisLock::Free;
    std::vector<Item> items_;
    ViewBasis view_;
    glm::vec2 startMouse_{0.0f};
    glm::vec2 mouse_{0.0f};
};

// The XYZ Euler angles, in degrees, of a rotation matrix in Transform's convention (X first, then Y,
// then Z: R = Rz * Ry * Rx). Exposed for tests; used by Rotate.
[[nodiscard]] glm::vec3 eulerDegreesOf(const glm::mat3& rotation);

// Dropping a component onto another's surface (the viewport's drag and drop): the transform, in the
// frame of the component it lands on (which becomes its parent), that puts its origin at the hit point
// and its up axis (+y) along the surface normal. `targetWorld` is that component's world matrix;
// `hitPosition` and `hitNormal` are world space, as the picker reports them. The scale is `current`'s.
// A normal that is zero or not finite counts as the target's own up; a target matrix that cannot be
// inverted (a zero scale) leaves `current` as it is.
[[nodiscard]] Transform placeOnSurface(const glm::mat4& targetWorld, glm::vec3 hitPosition,
                                       glm::vec3 hitNormal, const Transform& current);

}  // namespace sf::editor
