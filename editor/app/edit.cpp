#include "app/edit.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/anim/keyframes.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

namespace sf::editor {

Component shownAt(const Component& component, float frame) {
    if (component.track.keys.empty()) return component;
    Result<Component> posed = evaluateAt(component, component.track, frame);
    if (!posed) return component;
    Component shown = std::move(*posed);
    shown.track = component.track;  // the panels show the keys too
    return shown;
}

namespace {

// The easing a key inserted at `frame` gets: the one of the key already there, else the one of the
// segment it splits (so the motion keeps its character), else Linear.
Easing easingFor(const Track& track, float frame) {
    const Key* before = nullptr;
    for (const Key& key : track.keys) {
        if (key.frame == frame) return key.easing;
        if (key.frame < frame) before = &key;
    }
    return before ? before->easing : Easing{};
}

Result<void> checkFrame(float frame) {
    if (!std::isfinite(frame) || std::abs(frame) > kMaxFrame) {
        return fail("frame ", frame, " is not a frame a key can be at (finite, within ", kMaxFrame, ")");
    }
    return {};
}

}  // namespace

Result<void> applyEdit(EditorSession& session, ComponentId id, const Component& edited, float frame,
                       std::string label) {
    const Component* base = session.document().find(id);
    if (!base) return fail("no component with id ", id);
    if (edited.kind != base->kind) return fail("an edit cannot change a component's kind");
    if (Result<void> ok = checkFrame(frame); !ok) return ok;
    if (base->track.keys.empty()) {
        Component next = edited;
        const bool constantTopology = edited.track.constantTopology;
        next.track = base->track;
        next.track.constantTopology = constantTopology;
        return session.updateComponent(id, std::move(next), std::move(label));
    }
    Component next = *base;
    next.name = edited.name;
    next.parent = edited.parent;
    next.track.constantTopology = edited.track.constantTopology;
    next.subdivision = edited.subdivision;  // topology: never keyed (scene/document.hpp)
    // Only a change of the inputs is keyed: renaming on an in-between frame must not add a key (which
    // would split that segment and change the motion).
    const ComponentInputs inputs = inputsOf(edited);
    if (!(inputs == inputsOf(shownAt(*base, frame)))) {
        Key key{frame, inputs, easingFor(base->track, frame)};
        if (Result<void> keyed = setKey(next.track, std::move(key)); !keyed) return keyed;
    }
    return session.updateComponent(id, std::move(next), std::move(label));
}

Result<void> addKeyAt(EditorSession& session, ComponentId id, float frame) {
    const Component* base = session.document().find(id);
    if (!base) return fail("no component with id ", id);
    if (Result<void> ok = checkFrame(frame); !ok) return ok;
    const Component shown = shownAt(*base, frame);
    Component next = *base;
    Key key{frame, inputsOf(shown), easingFor(base->track, frame)};
    if (Result<void> keyed = setKey(next.track, std::move(key)); !keyed) return keyed;
    return session.updateComponent(id, std::move(next), "Add key");
}

namespace {

// name + " mirror", cut (at a UTF-8 character boundary) so the result fits kMaxNameLength.
std::string mirrorName(const std::string& name) {
    constexpr std::string_view suffix = " mirror";
    constexpr std::size_t limit = kMaxNameLength - suffix.size();
    std::string base = name;
    if (base.size() > limit) {
        base.resize(limit);
        // Drop continuation bytes and then the lead byte of a character that the cut split.
        std::size_t end = base.size();
        std::size_t lead = end;
        while (lead > 0 && (static_cast<unsigned char>(base[lead - 1]) & 0xC0u) == 0x80u) --lead;
        if (lead > 0) {
            const auto first = static_cast<unsigned char>(base[lead - 1]);
            const std::size_t length = first >= 0xF0u ? 4 : first >= 0xE0u ? 3 : first >= 0xC0u ? 2 : 1;
            if (end - (lead - 1) < length) base.resize(lead - 1);
        }
    }
    return base + std::string(suffix);
}

}  // namespace

Result<ComponentId> mirrorComponent(EditorSession& session, ComponentId sourceId, int axis) {
    const Document& doc = session.document();
    const Component* source = doc.find(sourceId);
    if (!source) return fail("no component with id ", sourceId);
    if (source->mirrorOf != kNoComponent) {
        const Component* original = doc.find(source->mirrorOf);
        const std::string originalName = original ? original->name : std::string("its source");
        return fail("'", source->name, "' is a mirror of '", originalName, "': mirror '", originalName,
                    "' instead");
    }
    if (axis < 0 || axis > 2) return fail("mirror axis must be 0 (x), 1 (y) or 2 (z), not ", axis);
    Component mirror;
    mirror.name = mirrorName(source->name);
    mirror.kind = source->kind;
    mirror.lathe = source->lathe;
    mirror.sweep = source->sweep;
    mirror.colour = source->colour;
    mirror.visible = source->visible;
    mirror.mirrorOf = sourceId;
    mirror.mirrorAxis = static_cast<std::uint8_t>(axis);
    return session.addComponent(std::move(mirror), "Mirror");
}

Result<void> detachMirror(EditorSession& session, ComponentId mirrorId) {
    const Document& doc = session.document();
    const Component* mirror = doc.find(mirrorId);
    if (!mirror) return fail("no component with id ", mirrorId);
    if (mirror->mirrorOf == kNoComponent) return fail("'", mirror->name, "' is not a mirror");
    Component detached = *mirror;
    if (const Component* source = doc.find(mirror->mirrorOf)) {
        detached.kind = source->kind;
        detached.lathe = source->lathe;
        detached.sweep = source->sweep;
        detached.transform = mirroredTransform(source->transform, mirror->mirrorAxis);
    }
    detached.mirrorOf = kNoComponent;
    return session.updateComponent(mirrorId, std::move(detached), "Detach mirror");
}

}  // namespace sf::editor
