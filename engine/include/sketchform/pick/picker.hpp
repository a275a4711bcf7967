// sketchform/pick/picker.hpp: which component a world-space ray hits first (issue 4, "Picking"; the
// paper's 3D raycasting, used by the editor for selection and drag-and-drop).
//
// Who may include: pick and the modules above it (editor, cli, render's picking support). No Vulkan.
//
// What it keeps: one Intel Embree BVH per component, in the component's local frame, rebuilt exactly when
// the Evaluator's meshRevision of that mesh differs from the one it was built from; plus the component's
// world matrix and box, recomputed by every update(). A rebuild costs milliseconds per component: during
// playback call update() when a pick is needed (a click, a hover), not every frame.
//
// Placement and visibility: as at the Evaluator's last frame (Evaluator::placement); a component the
// Evaluator has not seen uses Document::worldMatrix and its saved visibility. A hidden component is never
// picked (a hidden parent does not hide its children), nor is one whose world matrix is singular or not
// finite.
//
// When data is current: pick() answers for the Document and the Evaluator's meshes as they were at the
// last update(). The Picker copies what it needs and holds no reference to either. Call update() after
// every Evaluator::evaluate() (or Document edit) and before picking; it drops components no longer in the
// Document.
//
// Threads: update() is not thread-safe; pick() is const and may run on several threads at once between
// updates.
#pragma once

#include <sketchform/eval/evaluator.hpp>
#include <sketchform/geometry/mesh_bvh.hpp>
#include <sketchform/pick/embree_mesh.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace sf {

struct PickHit {
    ComponentId component = kNoComponent;
    glm::vec3 position{0.0f};  // world space: the hit point on the surface
    // World space, unit length: the hit triangle's face normal on its outward side (see MeshHit::normal),
    // carried to world space by the inverse transpose of the world matrix, so it stays perpendicular to
    // the surface under non-uniform scale and outward under mirroring. Not flipped towards the ray.
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    float distance = 0.0f;       // world units from the ray's origin to `position`, along the ray
    std::uint32_t triangle = 0;  // the component mesh's triangle number (see mesh_bvh.hpp)
    bool frontFace = true;       // the ray came from the outward side
};

// Counters of one update(). Every component of the document is counted in exactly one of rebuilt,
// reused, hidden, withoutMesh and missed, so they sum to doc.size().
struct PickStats {
    std::size_t rebuilt = 0;         // visible, its mesh changed (or new): BVH built this call
    std::size_t reused = 0;          // visible, mesh unchanged since its BVH was built: no BVH work
    std::size_t hidden = 0;          // visible == false: not pickable, BVH untouched
    std::size_t withoutMesh = 0;     // the Evaluator has no mesh for it (never generated), or an empty one
    std::size_t missed = 0;          // update(..., &ray): its box is off the ray, so it was not brought up
    std::size_t removed = 0;         // cache entries dropped because their component left the document
    std::size_t singular = 0;        // of rebuilt + reused: world matrix not invertible, so not pickable
    std::size_t trianglesBuilt = 0;  // triangles in the BVHs rebuilt this call
    double seconds = 0.0;            // wall time of the call (std::chrono::steady_clock)
};

class Picker {
public:
    // Brings the cache up to date with `doc` and the meshes of `eval` (see the top of this file). Never
    // fails: components without a usable mesh or placement are counted and left unpickable.
    //
    // With `along` (the ray a click is about to pick with), only the components whose box
    // (Evaluator::localBounds at their placement) the ray crosses are brought up to date; the others
    // keep what they had but are not pickable until an update that includes them, and are counted as
    // missed. What a click needs and no more: with the GPU vertex pass (eval/evaluator.hpp,
    // VertexPass::Gpu) reading a mesh expands it on the CPU, and a click then expands only the
    // components under the cursor. pick() with that same ray answers as a full update would.
    PickStats update(const Document& doc, const Evaluator& eval, const Ray* along = nullptr);

    // The nearest hit of the world ray within maxDistance world units, over every pickable component,
    // or none. The ray's direction need not be unit length (distances are in world units regardless). A
    // non-finite or zero ray, or a NaN or negative maxDistance, hits nothing. Each component's world box
    // is tested first; components are searched nearest box first and skipped once their box is beyond
    // the best hit. Equal distances on two components go to the lower id.
    [[nodiscard]] std::optional<PickHit> pick(
        const Ray& worldRay, float maxDistance = std::numeric_limits<float>::infinity()) const;

    // The counters of the last update().
    [[nodiscard]] const PickStats& stats() const { return stats_; }
    // Components in the cache (including hidden and unpickable ones).
    [[nodiscard]] std::size_t size() const { return entries_.size(); }
    // The mesh revision the component's acceleration structure was built from; 0 if it has none.
    [[nodiscard]] std::uint64_t builtFrom(ComponentId id) const;
    // Drops everything; the next update() rebuilds every BVH.
    void clear();

private:
    struct Entry {
        ComponentId id = kNoComponent;
        detail::EmbreeMesh bvh;  // Embree's BVH over the mesh, local frame (see the top of this file)
        bool built = false;
        std::uint64_t revision = 0;  // the mesh revision the BVH was built from (see "Change tracking")
        // Placement, refreshed by every update().
        glm::mat4 world{1.0f};
        glm::mat4 inverse{1.0f};
        glm::mat3 normalMatrix{1.0f};
        glm::vec3 worldLo{0.0f}, worldHi{0.0f};
        bool pickable = false;  // visible, built, non-empty, invertible placement
    };

    std::unordered_map<ComponentId, Entry> entries_;
    std::vector<const Entry*> pickable_;  // the entries pick() searches, rebuilt by update()
    PickStats stats_;
};

}  // namespace sf
