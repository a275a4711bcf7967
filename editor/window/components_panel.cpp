// window/components_panel.cpp: the component tree (window/panels.hpp, drawComponentsPanel).
//
// Immediate mode: the tree is rebuilt from the Document every frame. An edit made by a row (hide, a
// drop that re-parents, a finished rename) would invalidate the Document's component references the
// loop is still walking, so rows only note what they want and the edit runs after the tree is drawn.
// The only state kept here is the view state of an unfinished rename.
#include "window/panels.hpp"

#include "app/edit.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sf::editor {
namespace {

constexpr const char* kRowPayload = kComponentPayload;  // the viewport accepts it too (drop on a surface)
const ImVec4 kErrorColour{1.0f, 0.35f, 0.3f, 1.0f};

// The row being renamed, and its text so far. Not the Document: it is dropped if the component goes.
struct Rename {
    ComponentId id = kNoComponent;
    std::string text;
    bool focus = false;  // give the field keyboard focus on its first frame
};
Rename g_rename;

// What the rows asked for this frame (at most one of each: one mouse can only do one thing).
struct Pending {
    std::optional<std::pair<ComponentId, ComponentId>> parent;  // child, new parent (kNoComponent: none)
    std::optional<ComponentId> toggleVisible;
    std::optional<std::pair<ComponentId, std::string>> rename;
};

using Children = std::unordered_map<ComponentId, std::vector<const Component*>>;

bool visibleNow(const EditorState& state, const Component& c) {
    if (state.evaluator) {
        if (const Placement* placed = state.evaluator->placement(c.id)) return placed->visible;
    }
    return shownAt(c, state.keyFrame()).visible;
}

void acceptDrop(Pending& pending, ComponentId parent) {
    if (!ImGui::BeginDragDropTarget()) return;
    if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kRowPayload)) {
        if (payload->DataSize == static_cast<int>(sizeof(ComponentId))) {
            ComponentId child = kNoComponent;
            std::memcpy(&child, payload->Data, sizeof child);
            pending.parent = std::make_pair(child, parent);
        }
    }
    ImGui::EndDragDropTarget();
}

void drawRow(EditorState& state, const Component& c, const Children& children, Pending& pending) {
    char id[32];
    std::snprintf(id, sizeof id, "%llu", static_cast<unsigned long long>(c.id));
    ImGui::PushID(id);

    const auto kids = children.find(c.id);
    const bool hasChildren = kids != children.end() && !kids->second.empty();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth |
                               ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_AllowItemOverlap;
    if (!hasChildren) flags |= ImGuiTreeNodeFlags_Leaf;
    if (state.isSelected(c.id)) flags |= ImGuiTreeNodeFlags_Selected;

    const bool visible = visibleNow(state, c);
    const bool renaming = g_rename.id == c.id;
    // "###row" keeps the node's id when the name changes, so its open state survives a rename.
    const std::string label = (renaming         ? std::string{}
                               : c.name.empty() ? std::string{"(unnamed)"}
                                                : c.name) +
                              "###row";
    if (!visible) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    const bool open = ImGui::TreeNodeEx(label.c_str(), flags);
    if (!visible) ImGui::PopStyleColor();

    if (ImGui::IsItemClicked(ImGuiMouseButton_Left) && !ImGui::IsItemToggledOpen()) {
        state.select(c.id, ImGui::GetIO().KeyShift);  // Shift+click adds to the selection
    }
    if (!renaming && ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        g_rename.id = c.id;
        g_rename.text = c.name;
        g_rename.focus = true;
        state.selected = c.id;
    }
    if (ImGui::BeginDragDropSource()) {
        ImGui::SetDragDropPayload(kRowPayload, &c.id, sizeof c.id);
        ImGui::Text("Parent '%s' to ...", c.name.c_str());
        ImGui::EndDragDropSource();
    }
    acceptDrop(pending, c.id);
    // The row's own menu (right click): Fuse takes this component and its visible children
    // (window/fuse_action.cpp); the app opens the save dialog after the panels have drawn.
    if (ImGui::BeginPopupContextItem("##component menu")) {
        state.selected = c.id;
        if (ImGui::MenuItem("Fuse...")) state.fuseRequested = true;
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip(
                "Export this component and its visible children as one closed mesh, their overlaps\n"
                "remeshed (.obj or .glb); the components stay as they are");
        }
        ImGui::EndPopup();
    }

    if (renaming) {
        ImGui::SameLine();
        if (g_rename.focus) {
            ImGui::SetKeyboardFocusHere();
            g_rename.focus = false;
        }
        ImGui::SetNextItemWidth(-1.0f);
        const bool entered =
            ImGui::InputText("##rename", &g_rename.text,
                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        if (entered) {
            pending.rename = std::make_pair(c.id, g_rename.text);
            g_rename = Rename{};
        } else if (ImGui::IsItemDeactivated()) {
            g_rename = Rename{};  // Escape or a click elsewhere: keep the old name
        }
    } else {
        // The error mark and the hide toggle, right-aligned on the row.
        const char* toggle = visible ? "Hide" : "Show";
        const ImGuiStyle& style = ImGui::GetStyle();
        const float toggleWidth = ImGui::CalcTextSize(toggle).x + 2.0f * style.FramePadding.x;
        const float markWidth = ImGui::CalcTextSize("!").x + style.ItemSpacing.x;
        const float right = ImGui::GetWindowContentRegionMax().x;
        const std::string* error = state.evaluator ? state.evaluator->error(c.id) : nullptr;
        if (error) {
            ImGui::SameLine(right - toggleWidth - markWidth);
            ImGui::TextColored(kErrorColour, "!");
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", error->c_str());
        }
        ImGui::SameLine(right - toggleWidth);
        if (ImGui::SmallButton(toggle)) pending.toggleVisible = c.id;
    }

    if (open) {
        if (hasChildren) {
            for (const Component* child : kids->second) drawRow(state, *child, children, pending);
        }
        ImGui::TreePop();
    }
    ImGui::PopID();
}

void applyPending(EditorState& state, Pending& pending) {
    EditorSession& session = state.session;
    if (pending.rename) {
        const auto& [id, name] = *pending.rename;
        if (const Component* c = session.document().find(id)) {
            if (name.empty()) {
                state.report("a component needs a name; '" + c->name + "' kept its name", true);
            } else if (name != c->name) {
                // The name is not keyed (app/edit.hpp), so it changes the component itself whatever the
                // frame; going through updateComponent keeps a rename from also adding a key.
                Component renamed = *c;
                renamed.name = name;
                if (Result<void> done = session.updateComponent(id, std::move(renamed), "Rename"); !done) {
                    state.report(done.error().message, true);
                }
            }
        }
    }
    if (pending.toggleVisible) {
        const ComponentId id = *pending.toggleVisible;
        if (const Component* c = session.document().find(id)) {
            const float frame = state.keyFrame();
            Component edited = shownAt(*c, frame);
            edited.visible = !visibleNow(state, *c);
            const char* label = edited.visible ? "Show" : "Hide";
            if (Result<void> done = applyEdit(session, id, edited, frame, label); !done) {
                state.report(done.error().message, true);
            }
        }
    }
    if (pending.parent) {
        const auto [child, parent] = *pending.parent;
        const Component* c = session.document().find(child);
        if (c && child != parent && c->parent != parent) {
            if (Result<void> done = session.setParent(child, parent, parent ? "Set parent" : "Unparent");
                !done) {
                state.report(done.error().message, true);
            }
        } else if (c && child == parent) {
            state.report("'" + c->name + "' cannot be its own parent", true);
        }
    }
}

}  // namespace

void drawComponentsPanel(EditorState& state) {
    const Document& doc = state.session.document();
    const bool hasSelection = state.selectedComponent() != nullptr;

    // The buttons flow onto a second row when the panel is too narrow for one (2x interface scale in a
    // small window), so none is cut off.
    bool first = true;
    const auto button = [&](const char* label) {
        const float width = ImGui::CalcTextSize(label).x + 2.0f * ImGui::GetStyle().FramePadding.x;
        if (!first) {
            const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
            if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
        }
        first = false;
        return ImGui::Button(label);
    };
    if (button("New lathe")) state.request(Action::NewLathe);
    if (button("New sweep")) state.request(Action::NewSweep);
    ImGui::BeginDisabled(!hasSelection);
    if (button("Duplicate")) state.request(Action::Duplicate);
    if (button("Mirror")) state.request(Action::Mirror);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A mirrored copy across x that follows its source");
    if (button("Delete")) state.request(Action::Delete);
    ImGui::EndDisabled();
    ImGui::Separator();

    if (g_rename.id != kNoComponent && !doc.find(g_rename.id)) g_rename = Rename{};  // an undo removed it

    if (doc.size() == 0) {
        ImGui::TextDisabled("No components yet: make a lathe or a sweep.");
        return;
    }

    // Children in document order; a parent that is missing counts as none (the Document does not allow
    // one, but a row must never vanish because of it).
    Children children;
    std::vector<const Component*> roots;
    for (const Component& c : doc.components()) {
        if (c.parent != kNoComponent && doc.find(c.parent)) {
            children[c.parent].push_back(&c);
        } else {
            roots.push_back(&c);
        }
    }

    Pending pending;
    ImGui::BeginChild("##tree", ImVec2(0.0f, -ImGui::GetFrameHeightWithSpacing()));
    for (const Component* root : roots) drawRow(state, *root, children, pending);
    // Clicking the empty space under the rows clears the selection, as file browsers do.
    if (ImGui::IsWindowHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) &&
        !ImGui::IsAnyItemHovered()) {
        state.selected = kNoComponent;
    }
    ImGui::EndChild();

    const bool dragging = ImGui::GetDragDropPayload() != nullptr;
    ImGui::Selectable(dragging ? "(unparent: drop here to move to the top level)" : "(unparent)", dragging);
    acceptDrop(pending, kNoComponent);

    applyPending(state, pending);
}

}  // namespace sf::editor
