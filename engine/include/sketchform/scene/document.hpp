// sketchform/scene/document.hpp: the Document, the only state Sketchform saves (DESIGN.md). Everything
// else (meshes, GPU buffers, bounds) is derived from it and cached by the revisions below.
//
// Components are addressed by a stable id (never reused within a document), not by index, so a parent
// link or a selection survives deletions and reordering. Every edit goes through a Document method and
// bumps both the document's revision and the edited component's revision; derived data records the
// revision it was built from and is current while they are equal. Revisions are stamps unique within
// the process (one counter for every document), so a component id with a revision names one content
// even across copies of a document edited apart; they only grow, and are never saved.
//
// Mirrors (issue 5, "mirror: a mirrored copy that follows its source"): a component whose mirrorOf names
// another (its source) shows the source reflected across the world plane through the origin
// perpendicular to mirrorAxis (0 = x: the y-z plane, so a right arm makes a left arm; 1 = y; 2 = z).
//   - Its shape (kind, lathe and sweep params) and its animation are the source's at every frame, and
//     its world matrix is mirrorMatrix(axis) * world(source) (worldMatrix below; the Evaluator and
//     poseAt follow the same rule). Its own name, colour and visibility are its own; its own transform
//     is not used while it is a mirror.
//   - Its own lathe/sweep hold a copy of the source's saved shape: made when it was created and kept
//     current by update() of the source, so the mirror is a valid component on its own, and that shape
//     is what it keeps when it is detached (mirrorOf cleared) or its source is removed.
//   - Rules, checked by add, update and fromComponents (errors are sentences naming the component):
//     mirrorOf names an existing component other than itself that is not itself a mirror; a mirror has
//     no parent, no keys (an empty track) and the same kind as its source; a component that has mirrors
//     cannot become a mirror; mirrorAxis is 0..2 (validateComponent checks that for every component). A
//     mirror may be a parent; the source may not be a descendant of its own mirror (a world-matrix loop).
//   - mirrorOf and mirrorAxis are not keyed (they are not in ComponentInputs).
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/scene/animation.hpp>
#include <sketchform/scene/reference.hpp>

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
    ComponentId mirrorOf = kNoComponent;  // the source this mirrors (see above); none: not a mirror
    std::uint8_t mirrorAxis = 0;          // 0 = x, 1 = y, 2 = z: the axis the mirror plane is normal to
    // Catmull-Clark levels, 0..kMaxSubdivisionLevel (generate/params.hpp): the surface drawn and exported
    // is the mesh subdivided this many times. Topology, so not keyable; a mirror has its source's (copied
    // with its shape).
    std::uint8_t subdivision = 0;
    Track track;                 // keys of the inputs above; empty: static (see anim/evaluate.hpp)
    std::uint64_t revision = 0;  // a new stamp at every edit of this component (see the top of this file)
    bool operator==(const Component&) const = default;
};

// Checks a component's own fields (a name of at most kMaxNameLength bytes; colour in 0..1; transform
// finite, translation within 1e6, rotation within 1e5 degrees, |scale| in 1e-6..1e6; mirrorAxis 0..2;
// subdivision 0..kMaxSubdivisionLevel)
// and its generator inputs (the mirror links are the Document's to check). The message starts with the
// component's name (shortened to 40 characters).
inline constexpr std::size_t kMaxNameLength = 256;
[[nodiscard]] Result<void> validateComponent(const Component& component);

// Generates the component's mesh in its local frame (lathe or sweep by kind). Checks only the generator
// inputs (validateLathe / validateSweep), not the transform or colour: see validateComponent.
[[nodiscard]] Result<void> generateComponent(const Component& component, Mesh& out);

// The per-ring pass alone (latheRings / sweepRings by kind): the RingSet that generateComponent expands,
// so expandRings(*componentRings(c), mesh) makes the same bytes as generateComponent(c, mesh). Same
// checks and errors as generateComponent. For the GPU vertex pass (render/ring_expander.hpp).
[[nodiscard]] Result<RingSet> componentRings(const Component& component);

// The reflection across the plane through the origin perpendicular to `axis` (0 = x, 1 = y, 2 = z): the
// identity with -1 on that axis (determinant -1). An axis outside 0..2 is read as x.
[[nodiscard]] glm::mat4 mirrorMatrix(int axis);

// A transform whose matrix is mirrorMatrix(axis) * t.matrix() (up to rounding): the translation's
// `axis` coordinate and the other two rotation angles negated, and the scale's `axis` component negated
// (a negative scale, so the result mirrors). Where a mirror lands when its source (with no parent) is
// removed or it is detached. An axis outside 0..2 is read as x.
[[nodiscard]] Transform mirroredTransform(const Transform& t, int axis);

class Document {
public:
    // Adds a component and returns its new id (its `id` and `revision` fields are overwritten). Fails if
    // the parent does not exist or the mirror rules (see above) are broken.
    Result<ComponentId> add(Component component);

    // Replaces a component's contents, keeping its id. Fails for an unknown id, a parent that would
    // make a cycle, or a broken mirror rule (see above). Updating a source copies its new kind, lathe and
    // sweep into each of its mirrors (bumping their revisions), so their own shape stays the source's.
    Result<void> update(ComponentId id, Component component);

    // Removes a component; its children are re-parented to its parent, keeping their world placement
    // only approximately (their local transform is not changed). Its mirrors become ordinary components:
    // mirrorOf cleared, their own (copied) shape kept, and their transform set to mirroredTransform of
    // the source's saved own transform: exactly where they were shown when the source had no parent,
    // only approximately otherwise (a reflected world matrix with a parent's in it is in general no
    // Transform).
    // Fails for an unknown id.
    Result<void> remove(ComponentId id);

    // Sets the parent (kNoComponent for none). Fails for unknown ids or a cycle.
    Result<void> setParent(ComponentId child, ComponentId parent);

    // O(1). Null for an unknown id.
    [[nodiscard]] const Component* find(ComponentId id) const;
    [[nodiscard]] const std::vector<Component>& components() const { return components_; }
    [[nodiscard]] std::size_t size() const { return components_.size(); }

    // The component's world matrix: parent's world * own transform; for a mirror, mirrorMatrix(axis) *
    // its source's world. O(depth). Precondition: id exists.
    [[nodiscard]] glm::mat4 worldMatrix(ComponentId id) const;

    [[nodiscard]] std::uint64_t revision() const { return revision_; }

    // The frames that play (anim/timeline.hpp says how). Setting it bumps the revision; the caller
    // validates it first (validateTimeline), as the loader and the editor do.
    [[nodiscard]] const Timeline& timeline() const { return timeline_; }
    void setTimeline(const Timeline& timeline);

    // The reference images under the canvas, one per view (scene/reference.hpp). Saved, never drawn into
    // the model. Setting them bumps the revision; the caller validates them first (validateReferences).
    [[nodiscard]] const References& references() const { return references_; }
    void setReferences(const References& references);

    // For loaders: rebuilds a document from saved components, keeping their ids. Fails on duplicate or
    // zero ids, unknown parents, cycles, or a broken mirror rule (see above).
    [[nodiscard]] static Result<Document> fromComponents(std::vector<Component> components,
                                                         const Timeline& timeline = {});

private:
    Component* findMutable(ComponentId id);
    bool wouldCycle(ComponentId child, ComponentId parent) const;
    Result<void> checkMirror(const Component& component, ComponentId id) const;
    void reindex();

    std::vector<Component> components_;
    std::unordered_map<ComponentId, std::size_t> index_;  // id -> position in components_
    Timeline timeline_;
    References references_;
    ComponentId nextId_ = 1;
    std::uint64_t revision_ = 0;
};

// Sets every component's subdivision level (export and bench --subdivide N) to `level`, clamped to
// 0..kMaxSubdivisionLevel.
void setSubdivisionEverywhere(Document& document, int level);

}  // namespace sf
