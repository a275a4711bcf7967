// app/edit.hpp: what the canvas and the panels show and edit at the current frame, for static and
// animated components alike (issue 5, "Timeline": keys store the sketches themselves).
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
//
// The rule (the paper's: keyframes hold the inputs): a static component (no keys) is edited in place.
// An animated one is shown posed at the current frame (anim/evaluate.hpp's evaluateAt), and an edit of
// its inputs (a stroke, a slider, a G/S/R drag) is keyed at that frame: the key there is replaced, or a
// new key is added, keeping that key's easing. Drawing on an in-between frame therefore adds a key,
// as the artist expects from "the model follows what I draw". Properties that are not keyed (the name,
// the parent, the track's constant-topology flag) always change the component itself.
#pragma once

#include "app/history.hpp"

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <string>

namespace sf::editor {

// The component as it is at `frame`: evaluateAt from its keys, or itself when it has none (or when
// evaluation fails, so the panels still show something; the viewport shows the error).
[[nodiscard]] Component shownAt(const Component& component, float frame);

// Records `edited` (a copy of shownAt(...) with changes) as one undo step labelled `label`:
// static: updateComponent(id, edited); animated: the non-keyed fields of `edited` go to the component,
// and its inputs, when they differ from what shownAt showed, to the key at `frame` (inserted or replaced;
// an edit of the name alone adds no key). Inside an open edit (a slider drag) the
// changes join it. Fails, changing nothing, for an unknown id, a non-finite frame, a change of kind,
// and whatever the session refuses (a component that would no longer validate).
Result<void> applyEdit(EditorSession& session, ComponentId id, const Component& edited, float frame,
                       std::string label);

// Keys the component's pose at `frame` ("Add key", I): for a static component the first key holds its
// current inputs (so adding a second key elsewhere animates it).
Result<void> addKeyAt(EditorSession& session, ComponentId id, float frame);

// Adds a mirror of `source` (scene/document.hpp: its shape and animation follow the source, reflected
// across the world plane perpendicular to `axis`, 0 = x, 1 = y, 2 = z) as one undo step "Mirror": named
// source's name + " mirror" (shortened to fit kMaxNameLength), with the source's colour and visibility
// and a copy of its shape, no parent and no keys. Returns the new id. Fails, changing nothing, for an
// unknown id, a source that is itself a mirror ("'<name>' is a mirror of '<source>': mirror
// '<source>' instead"), or an axis outside 0..2.
Result<ComponentId> mirrorComponent(EditorSession& session, ComponentId source, int axis);

// Turns a mirror into an ordinary component, as one undo step "Detach mirror": mirrorOf cleared, the
// source's current saved shape kept (the Document keeps the mirror's own copy current), its transform
// set to mirroredTransform of the source's own so it stays where it was shown (exactly when the
// source has no parent and is not animated). Fails for an unknown id or a component that is no mirror.
Result<void> detachMirror(EditorSession& session, ComponentId mirror);

}  // namespace sf::editor
