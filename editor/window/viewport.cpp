#include "window/viewport.hpp"

#include "app/edit.hpp"
#include "view/scene_view.hpp"

#include <sketchform/render/frustum.hpp>

#include <imgui.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/ext/scalar_constants.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace sf::editor {

namespace {

constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kZoomPerWheelStep = 0.85f;

bool finite(glm::vec2 v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}

// The world bounds of one component's last mesh where the Evaluator last placed it (empty if none).
Bounds componentBounds(const Evaluator& eval, ComponentId id) {
    const Placement* placed = eval.placement(id);
    const Bounds local = eval.localBounds(id);  // never expands a GPU-path mesh on the CPU
    if (!placed || local.empty) return {};
    return transformBounds(local, placed->world);
}

const char* modeName(TransformMode mode) {
    switch (mode) {
        case TransformMode::Grab:
            return "Grab";
        case TransformMode::Scale:
            return "Scale";
        case TransformMode::Rotate:
            return "Rotate";
    }
    return "?";
}

}  // namespace

void Viewport::draw(EditorState& state) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.x = std::max(size.x, 1.0f);
    size.y = std::max(size.y, 1.0f);
    regionMin_ = {origin.x, origin.y};
    regionSize_ = {size.x, size.y};
    moving_ = false;

    ImGui::InvisibleButton("##viewport", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    const bool active = ImGui::IsItemActive();
    ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse{io.MousePos.x - origin.x, io.MousePos.y - origin.y};

    if (ImGui::BeginDragDropTarget()) {
        if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kComponentPayload)) {
            if (payload->DataSize == sizeof(ComponentId)) {
                ComponentId dragged = kNoComponent;
                std::memcpy(&dragged, payload->Data, sizeof dragged);
                drop(state, dragged, mouse);
            }
        }
        ImGui::EndDragDropTarget();
    }

    if (tool_.running()) {
        moving_ = true;
        if (finite(mouse) && tool_.mouseMove(mouse) == ToolEvent::Updated) applyTool(state);
        if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            if (tool_.click(MouseButton::Left) == ToolEvent::Confirmed) state.session.commit();
        } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
            if (tool_.click(MouseButton::Right) == ToolEvent::Cancelled) state.session.cancel();
        }
    } else if (active || hovered) {
        const bool orbitDrag = ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) ||
                               (io.KeyAlt && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f));
        if (orbitDrag && active) {
            const glm::vec2 delta{io.MouseDelta.x, io.MouseDelta.y};
            if (finite(delta) && (delta.x != 0.0f || delta.y != 0.0f)) {
                if (io.KeyShift) {
                    camera.pan(delta, regionSize_);
                } else {
                    camera.orbit(-delta.x * kOrbitDegreesPerPixel, delta.y * kOrbitDegreesPerPixel);
                }
            }
            moving_ = true;
        }
        if (hovered && io.MouseWheel != 0.0f && std::isfinite(io.MouseWheel)) {
            camera.zoom(std::pow(kZoomPerWheelStep, io.MouseWheel));
            moving_ = true;
        }
        // A click is a release without a drag past ImGui's threshold.
        if (hovered && !io.KeyAlt && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
            const ImVec2 dragged = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
            if (dragged.x * dragged.x + dragged.y * dragged.y <=
                io.MouseDragThreshold * io.MouseDragThreshold) {
                pick(state, mouse);
            }
        }
    }

    // The overlay: what the tool does, or how to navigate.
    ImDrawList* draw = ImGui::GetWindowDrawList();
    std::string text;
    if (tool_.running()) {
        text = std::string(tool_.label()) +
               ": move the mouse, X/Y/Z lock an axis, click or Enter confirms, "
               "right click or Esc cancels";
    } else {
        text = "Middle drag orbit, Shift+middle pan, wheel zoom, click select, G/S/R move/scale/rotate";
    }
    draw->AddText({origin.x + 8.0f, origin.y + size.y - ImGui::GetTextLineHeight() - 6.0f},
                  IM_COL32(255, 255, 255, 200), text.c_str());
    char timing[96];
    std::snprintf(timing, sizeof timing, "%.1f ms  (%.0f fps)", state.times.totalMs,
                  state.times.totalMs > 0.0 ? 1000.0 / state.times.totalMs : 0.0);
    draw->AddText({origin.x + 8.0f, origin.y + 6.0f}, IM_COL32(255, 255, 255, 200), timing);
}

void Viewport::pick(EditorState& state, glm::vec2 local) {
    if (!state.evaluator || regionSize_.x <= 0.0f || regionSize_.y <= 0.0f || !finite(local)) return;
    const Ray ray = camera.screenRay(local, regionSize_);
    picker_.update(state.session.document(), *state.evaluator, &ray);  // only what the click can reach
    const std::optional<PickHit> hit = picker_.pick(ray);
    const bool add = ImGui::GetIO().KeyShift;  // Shift+click adds to (or takes from) the selection
    state.select(hit ? hit->component : kNoComponent, add);
    if (hit) {
        const std::size_t count = state.selection().size();
        if (const Component* c = state.session.document().find(hit->component)) {
            state.report(count > 1
                             ? (state.isSelected(c->id) ? "Added " + c->name : "Took " + c->name + " out") +
                                   ": " + std::to_string(count) + " selected"
                             : "Selected " + c->name);
        }
    }
}

// Dropping a component on another's surface puts its origin at the hit point, its up axis (+y) along the
// surface normal, and makes it a child of what it landed on, so it follows that component from then on.
// One undo step. Dropping it on itself, on empty space or on its own descendant changes nothing.
void Viewport::drop(EditorState& state, ComponentId dragged, glm::vec2 local) {
    const Component* source = state.session.document().find(dragged);
    if (!source || !state.evaluator || !finite(local)) return;
    const Ray ray = camera.screenRay(local, regionSize_);
    picker_.update(state.session.document(), *state.evaluator, &ray);
    const std::optional<PickHit> hit = picker_.pick(ray);
    if (!hit || hit->component == dragged) return;
    const Placement* target = state.evaluator->placement(hit->component);
    if (!target) return;
    if (!state.session.begin("Drop " + source->name).ok()) return;
    if (Result<void> parented = state.session.setParent(dragged, hit->component); !parented) {
        state.session.cancel();
        state.report(parented.error().message, true);
        return;
    }
    const Component* parented = state.session.document().find(dragged);
    Component edited = shownAt(*parented, state.keyFrame());
    edited.transform = placeOnSurface(target->world, hit->position, hit->normal, edited.transform);
    if (Result<void> placed = applyEdit(state.session, dragged, edited, state.keyFrame(), "Drop"); !placed) {
        state.session.cancel();
        state.report(placed.error().message, true);
        return;
    }
    state.session.commit();
    state.selected = dragged;
    state.report("Dropped " + edited.name + " onto " + state.session.document().find(hit->component)->name);
}

ViewBasis Viewport::basisFor(const EditorState& state, ComponentId id) const {
    ViewBasis basis;
    basis.right = camera.right();
    basis.up = camera.up();
    basis.forward = camera.forward();
    glm::vec3 pivot = camera.target;
    if (state.evaluator) {
        const Bounds bounds = componentBounds(*state.evaluator, id);
        if (!bounds.empty) pivot = 0.5f * (bounds.lo + bounds.hi);
    }
    const float height = std::max(regionSize_.y, 1.0f);
    const float halfTan = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
    float depth = camera.distance;
    if (camera.projection == ProjectionKind::Perspective) {
        depth = std::max(glm::dot(pivot - camera.eye(), camera.forward()), camera.nearPlane());
    }
    basis.worldPerPixel = std::max(2.0f * depth * halfTan / height, 1e-7f);
    const glm::vec3 projected = camera.project(pivot, regionSize_);
    basis.pivot = {projected.x, projected.y};
    return basis;
}

bool Viewport::startTool(EditorState& state, TransformMode mode) {
    const Component* selected = state.selectedComponent();
    if (!selected) {
        state.report(std::string(modeName(mode)) + ": select a component first (click it in the viewport)",
                     true);
        return false;
    }
    if (tool_.running()) return false;
    if (selected->mirrorOf != kNoComponent) {
        const Component* source = state.session.document().find(selected->mirrorOf);
        state.report(selected->name + " mirrors " +
                         (source ? source->name : std::string("another component")) +
                         ": move, scale or rotate that one (or detach the mirror in Properties)",
                     true);
        return false;
    }
    // Every selected component but mirrors (they follow their sources) and those whose parent is also
    // selected (they move with it): one drag, one undo step. The active one is the pivot.
    const std::vector<ComponentId> members = state.selection();
    const Document& doc = state.session.document();
    std::vector<TransformTool::Item> items;
    for (const ComponentId id : members) {
        const Component* c = doc.find(id);
        if (!c || c->mirrorOf != kNoComponent) continue;
        bool parentMoves = false;
        for (ComponentId p = c->parent; p != kNoComponent && !parentMoves;
             p = doc.find(p) ? doc.find(p)->parent : kNoComponent) {
            parentMoves = std::find(members.begin(), members.end(), p) != members.end();
        }
        if (parentMoves) continue;
        TransformTool::Item item;
        item.id = id;
        item.original = shownAt(*c, state.keyFrame()).transform;
        if (c->parent != kNoComponent && state.evaluator) {
            if (const Placement* parent = state.evaluator->placement(c->parent)) {
                item.worldToParent = glm::inverse(glm::mat3(parent->world));
            }
        }
        items.push_back(item);
    }
    ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse{io.MousePos.x - regionMin_.x, io.MousePos.y - regionMin_.y};
    const glm::vec2 start = finite(mouse) ? mouse : regionSize_ * 0.5f;
    if (!tool_.start(mode, items, start, basisFor(state, selected->id))) return false;
    if (Result<void> begun = state.session.begin(tool_.label()); !begun) {
        tool_.key(Key::Escape);
        state.report(begun.error().message, true);
        return false;
    }
    return true;
}

void Viewport::applyTool(EditorState& state) {
    const std::vector<Transform> transforms = tool_.transforms();
    for (std::size_t i = 0; i < transforms.size(); ++i) {
        const ComponentId id = tool_.items()[i].id;
        const Component* c = state.session.document().find(id);
        if (!c) continue;
        Component edited = shownAt(*c, state.keyFrame());
        edited.transform = transforms[i];
        if (Result<void> ok = applyEdit(state.session, id, edited, state.keyFrame(), tool_.label()); !ok) {
            state.report(ok.error().message, true);
        }
    }
}

bool Viewport::toolKey(EditorState& state, Key key) {
    if (!tool_.running()) return false;
    switch (tool_.key(key)) {
        case ToolEvent::Updated:
            applyTool(state);
            return true;
        case ToolEvent::Confirmed:
            state.session.commit();
            return true;
        case ToolEvent::Cancelled:
            state.session.cancel();
            return true;
        case ToolEvent::Ignored:
            return false;
    }
    return false;
}

void Viewport::frameSelected(const EditorState& state) {
    if (!state.evaluator) return;
    Bounds bounds;
    if (const Component* c = state.selectedComponent()) bounds = componentBounds(*state.evaluator, c->id);
    if (bounds.empty) bounds = worldBounds(drawItems(state.session.document(), *state.evaluator));
    if (bounds.empty) return;
    camera.frameAll(bounds, regionSize_.y > 0.0f ? regionSize_.x / regionSize_.y : 1.0f);
}

void Viewport::setView(ViewPreset preset) {
    camera.setView(preset);
}

namespace {

// FNV-1a over the bytes of trivially copyable values: the signature of what a frame would draw.
struct Signature {
    std::uint64_t value = 1469598103934665603ull;
    template <class T>
    void add(const T& v) {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));
        for (unsigned char b : bytes) value = (value ^ b) * 1099511628211ull;
    }
};

}  // namespace

Result<RenderStats> Viewport::render(Context& context, SceneRenderer& renderer, const EditorState& state,
                                     float pixelScale, std::uint32_t samples, float resolution) {
    const auto width = static_cast<std::uint32_t>(std::lround(regionSize_.x * pixelScale));
    const auto height = static_cast<std::uint32_t>(std::lround(regionSize_.y * pixelScale));
    pixelOrigin_ = {static_cast<int>(std::lround(regionMin_.x * pixelScale)),
                    static_cast<int>(std::lround(regionMin_.y * pixelScale))};
    pixelSize_ = {width, height};
    madeTarget_ = false;
    if (width < 1 || height < 1 || !state.evaluator) {
        drew_ = target_.has_value();  // the picture goes away: the window must show that
        target_.reset();
        return RenderStats{};
    }
    const float scale = std::isfinite(resolution) ? std::clamp(resolution, 0.25f, 1.0f) : 1.0f;
    const auto targetWidth = std::max<std::uint32_t>(
        1, static_cast<std::uint32_t>(std::lround(static_cast<float>(width) * scale)));
    const auto targetHeight = std::max<std::uint32_t>(
        1, static_cast<std::uint32_t>(std::lround(static_cast<float>(height) * scale)));
    // Asked-for samples are clamped by the device, so compare with what a target of that request got.
    bool fresh = false;
    if (!target_ || target_->width() != targetWidth || target_->height() != targetHeight ||
        requestedSamples_ != samples) {
        target_.reset();
        // In the window's byte order: copied into it as it is, not converted (render_target.hpp).
        Result<RenderTarget> made =
            RenderTarget::create(context, {targetWidth, targetHeight, samples, PixelOrder::Bgra});
        if (!made) return made.error();
        target_.emplace(std::move(*made));
        requestedSamples_ = samples;
        fresh = true;
        madeTarget_ = true;
    }
    std::vector<DrawItem> items = drawItems(state.session.document(), *state.evaluator);
    if (!framed_ && !items.empty()) {
        const Bounds bounds = worldBounds(items);
        if (!bounds.empty) {
            camera.frameAll(bounds, static_cast<float>(width) / static_cast<float>(height));
            framed_ = true;
        }
    }
    for (DrawItem& item : items) item.selected = state.isSelected(item.id);
    ViewOptions view;
    view.grid = view.axes = state.preferences.showGrid;

    // The same picture as last time (nothing moved, nothing regenerated: an idle editor, or a stroke
    // still being drawn) is not drawn again; the target keeps it and is copied into the window as is.
    Signature signature;
    signature.add(camera);
    signature.add(view.grid);
    for (const DrawItem& item : items) {
        signature.add(item.id);
        signature.add(item.meshRevision);
        signature.add(item.world);
        signature.add(item.colour);
        signature.add(item.selected);
    }
    if (!fresh && signature.value == lastSignature_) {
        ++framesReused_;
        drew_ = false;
        return RenderStats{};
    }
    Result<RenderStats> drawn = renderer.render(*target_, camera, items, view);
    lastSignature_ = drawn ? signature.value : 0;
    drew_ = true;
    return drawn;
}

}  // namespace sf::editor
