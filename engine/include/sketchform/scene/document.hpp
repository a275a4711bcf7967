// sketchform/scene/document.hpp: the Document, the only state Sketchform saves (DESIGN.md). Everything
// else (meshes, GPU buffers, bounds) is derived from it and cached by the revisions below.
//
// Components are addressed by a stable id (never reused within a document), not by index, so a parent
// link or a selection survives deletions and reordering. Every edit goes through a Document method and
// bumps both the document's revision and the edited component's revision; derived data records the
// revision it was built from and is current while they are equal.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/scene/animation.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace sf {

using ComponentId = std::uint64_t;
inline constexpr ComponentId kNoComponent = 0;

enum class ComponentKind : std::uint8_t { Lathe, Sweep };
[[nodiscard]] const char* toString(ComponentKind kind);

struct Component {
    ComponentId id = kNoComponent;  // assigned by Document::add
    std::string name;
    ComponentKind kind = ComponentKind::Lathe;
    LatheParams lathe;  // used when kind == Lathe
    SweepParams sweep;  // used when kind == Sweep
    Transform transform;
    ComponentId parent = kNoComponent;   // a child's world transform is parent world * own
    glm::vec3 colour{0.8f, 0.8f, 0.8f};  // linear RGB, 0..1
    bool visible = true;
    Track track;                 // keys of the inputs above; empty: static (see anim/evaluate.hpp)
    std::uint64_t revision = 0;  // bumped by every edit of this component
    bool operator==(const Component&) const = default;
};

// Checks a component's own fields (a name of at most kMaxNameLength bytes; colour in 0..1; transform
// finite, translation within 1e6, rotation within 1e5 degrees, |scale| in 1e-6..1e6) and its generator
// inputs. The message starts with the component's name (shortened to 40 characters).
inline constexpr std::size_t kMaxNameLength = 256;
[[nodiscard]] Result<void> validateComponent(const Component& component);

// Generates the component's mesh in its local frame (lathe or sweep by kind). Checks only the generator
// inputs (validateLathe / validateSweep), not the transform or colour: see validateComponent.
[[nodiscard]] Result<void> generateComponent(const Component& component, Mesh& out);

class Document {
public:
    // Adds a component and returns its new id (its `id` and `revision` fields are overwritten). Fails if
    // the parent does not exist.
    Result<ComponentId> add(Component component);

    // Replaces a component's contents, keeping its id. Fails for an unknown id or a parent that would
    // make a cycle.
    Result<void> update(ComponentId id, Component component);

    // Removes a component; its children are re-parented to its parent, keeping their world placement
    // only approximately (their local transform is not changed). Fails for an unknown id.
    Result<void> remove(ComponentId id);

    // Sets the parent (kNoComponent for none). Fails for unknown ids or a cycle.
    Result<void> setParent(ComponentId child, ComponentId parent);

    // O(1). Null for an unknown id.
    [[nodiscard]] const Component* find(ComponentId id) const;
    [[nodiscard]] const std::vector<Component>& components() const { return components_; }
    [[nodiscard]] std::size_t size() const { return components_.size(); }

    // The component's world matrix: parent's world * own transform. O(depth). Precondition: id exists.
    [[nodiscard]] glm::mat4 worldMatrix(ComponentId id) const;

    [[nodiscard]] std::uint64_t revision() const { return revision_; }

    // The frames that play (anim/timeline.hpp says how). Setting it bumps the revision; the caller
    // validates it first (validateTimeline), as the loader and the editor do.
    [[nodiscard]] const Timeline& timeline() const { return timeline_; }
    void setTimeline(const Timeline& timeline);

    // For loaders: rebuilds a document from saved components, keeping their ids. Fails on duplicate or
    // zero ids, unknown parents or cycles.
    [[nodiscard]] static Result<Document> fromComponents(std::vector<Component> components,
                                                         const Timeline& timeline = {});

private:
    Component* findMutable(ComponentId id);
    bool wouldCycle(ComponentId child, ComponentId parent) const;
    void reindex();

    std::vector<Component> components_;
    std::unordered_map<ComponentId, std::size_t> index_;  // id -> position in components_
    Timeline timeline_;
    ComponentId nextId_ = 1;
    std::uint64_t revision_ = 0;
};

}  // namespace sf
