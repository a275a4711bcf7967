// app/selection.hpp: several components selected at once (issue 17, "Many at once"). Window-free.
//
// The selection is the active component (EditorState::selected: what Properties and the canvas show, the
// pivot of G / S / R) and the others selected with it (Shift+click in the viewport or the component
// list). Actions that can act on several (move, scale, rotate, duplicate, delete, hide, mirror, add key)
// act on members(), the active one first, as one undo step.
#pragma once

#include <sketchform/scene/document.hpp>

#include <vector>

namespace sf::editor {

struct Selection {
    ComponentId active = kNoComponent;
    std::vector<ComponentId> others;  // never holds `active`, no repeats
    bool operator==(const Selection&) const = default;
};

// A click on `clicked` (kNoComponent: on nothing). Without `add` it selects just that (or nothing). With
// `add` (Shift held) it toggles: a component not selected joins and becomes active; the active one leaves
// (the most recently added other becomes active); another member leaves. Shift+click on nothing changes
// nothing.
void clickSelect(Selection& selection, ComponentId clicked, bool add);

// The members that are still in `document`, the active one first, then the others in the order they were
// added. Also drops the vanished ones from `selection` (an undo removed them); if the active one vanished,
// the first remaining other becomes active.
[[nodiscard]] std::vector<ComponentId> members(Selection& selection, const Document& document);

[[nodiscard]] bool isSelected(const Selection& selection, ComponentId id);

}  // namespace sf::editor
