// See app/fuse_selection.hpp.
#include "app/fuse_selection.hpp"

#include <unordered_set>

namespace sf::editor {

std::vector<ComponentId> fuseSelection(const Document& document, ComponentId selected) {
    std::vector<ComponentId> out;
    if (selected == kNoComponent || document.find(selected) == nullptr) {
        for (const Component& c : document.components()) {
            if (c.visible) out.push_back(c.id);
        }
        return out;
    }
    // Children may come before their parents in document order (a re-parent moves nothing), so the
    // subtree grows until a pass adds nothing: at most depth passes.
    std::unordered_set<ComponentId> subtree = {selected};
    for (bool grew = true; grew;) {
        grew = false;
        for (const Component& c : document.components()) {
            if (c.parent != kNoComponent && subtree.contains(c.parent) && subtree.insert(c.id).second)
                grew = true;
        }
    }
    for (const Component& c : document.components()) {
        if (subtree.contains(c.id) && (c.visible || c.id == selected)) out.push_back(c.id);
    }
    return out;
}

}  // namespace sf::editor
