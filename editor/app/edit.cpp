#include "app/edit.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/anim/keyframes.hpp>

#include <algorithm>
#include <cmath>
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

}  // namespace sf::editor
