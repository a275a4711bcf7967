#include "app/selection.hpp"

#include <algorithm>

namespace sf::editor {

void clickSelect(Selection& selection, ComponentId clicked, bool add) {
    if (!add) {
        selection = Selection{clicked, {}};
        return;
    }
    if (clicked == kNoComponent) return;
    std::vector<ComponentId>& others = selection.others;
    if (clicked == selection.active) {
        if (others.empty()) {
            selection.active = kNoComponent;
        } else {
            selection.active = others.back();
            others.pop_back();
        }
        return;
    }
    if (const auto it = std::find(others.begin(), others.end(), clicked); it != others.end()) {
        others.erase(it);
        return;
    }
    if (selection.active != kNoComponent) others.push_back(selection.active);
    selection.active = clicked;
}

std::vector<ComponentId> members(Selection& selection, const Document& document) {
    std::erase_if(selection.others,
                  [&](ComponentId id) { return !document.find(id) || id == selection.active; });
    if (selection.active != kNoComponent && !document.find(selection.active)) {
        selection.active = kNoComponent;
    }
    if (selection.active == kNoComponent && !selection.others.empty()) {
        selection.active = selection.others.front();
        selection.others.erase(selection.others.begin());
    }
    std::vector<ComponentId> out;
    if (selection.active != kNoComponent) out.push_back(selection.active);
    out.insert(out.end(), selection.others.begin(), selection.others.end());
    return out;
}

bool isSelected(const Selection& selection, ComponentId id) {
    return id != kNoComponent &&
           (id == selection.active ||
            std::find(selection.others.begin(), selection.others.end(), id) != selection.others.end());
}

}  // namespace sf::editor
