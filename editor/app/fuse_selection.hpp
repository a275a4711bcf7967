// app/fuse_selection.hpp: which components the editor's Fuse takes (issue 15).
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan.
#pragma once

#include <sketchform/scene/document.hpp>

#include <vector>

namespace sf::editor {

// The components Fuse takes from `document` (posed at the current frame) with `selected` selected: the
// selected component and its visible descendants (children, their children, ...; a hidden descendant's
// own visible children still count, as everywhere), the selected one even when hidden, in document
// order. With nothing selected (kNoComponent, or an id not in the document): every visible component.
[[nodiscard]] std::vector<ComponentId> fuseSelection(const Document& document, ComponentId selected);

}  // namespace sf::editor
