// sketchform/eval/evaluator.hpp: per-frame evaluation of a Document with dirty tracking and a mesh cache
// (issue 3, "Per-frame evaluation with dirty tracking"; STYLE.md, "Change tracking by revision").
//
// Who may include: eval and the modules above it (io, editor, cli, bench).
//
// Ownership: the Document owns every component and its animation; the Evaluator owns only derived data,
// one cache entry per ComponentId: the generator inputs its mesh was built from (kind plus the LatheParams
// or SweepParams of that kind), the Mesh itself, and the last error. World placement is not cached here:
// it stays the Document's (Document::worldMatrix), so a component that only moves costs nothing.
//
// Dirty rule: evaluate() evaluates every component at the frame (evaluateAt, anim/evaluate.hpp) and
// regenerates a component only when its evaluated generator inputs differ from those of its last
// generation attempt. Transform, colour and visibility are not generator inputs and never make a
// component dirty. Inputs are compared exactly with operator== rather than by hash or revision:
//   - a revision cannot see animation (the same revision gives different inputs at different frames);
//   - a hash has collisions, which would silently show a stale mesh;
//   - comparing is O(curve points), far cheaper than regenerating (O(rings x pointsPerRing)), and an
//     unchanged frame must evaluate the inputs anyway.
// The cost is one copy of the inputs per component (curves included).
//
// Mirrors (scene/document.hpp): a mirror's generator inputs are its source's evaluated ones at the
// frame (the source's keys, not the mirror's own copied shape), so a mirror regenerates exactly when its
// source's inputs change and is reused otherwise, by the same comparison. Its mesh bytes therefore equal
// its source's (both local frames are the generator's). Its placement is mirrorMatrix(axis) * the
// source's placement world, with its own colour and visibility; when its source fails to evaluate, the
// mirror is in error too ("its source '<name>': <message>").
//
// Constant segments: between two keys whose generator inputs are equal, interpolation returns those
// inputs exactly (anim/interpolate.hpp), so a key pair that only moves or recolours a component does not
// regenerate it. Transform, colour and visibility are not the Evaluator's to cache: callers read them
// from evaluateAt at `frame`.
//
// When data is current: after evaluate(doc, frame) returns, mesh(id) is the mesh of component id at that
// frame, for every component of doc that is not in error, until the next evaluate() call (which may
// overwrite it in place, reusing its storage) or the Evaluator's destruction. A component in error keeps
// its last good mesh (from an earlier frame or edit; null if it never generated) and error(id) says why.
// A failed attempt is not retried until the inputs change again. Components no longer in doc are dropped
// from the cache at each evaluate(). The Evaluator is tied to no Document: evaluating a different one
// treats matching ids as the same component, so use one Evaluator per Document.
//
// Threads: with threads > 1, every component's evaluation, dirty check and regeneration run as one task
// on a oneTBB arena of `threads` workers, created on the first call that asks for that many and kept for
// the next calls (a persistent pool: no thread is started per frame). Work stealing balances components
// of different sizes. Each mesh depends only on its own inputs, and every worker has its own scratch,
// so results are byte-identical to the serial path. evaluate() is not itself thread-safe: one caller at
// a time, and no mesh() reads while it runs.
//
// Mesh revisions: meshRevision(id) is a number that changes every time the component's mesh is
// regenerated and at no other time (0: no mesh). It is unique across components and across every
// Evaluator of the process, and never reused, so a consumer that keeps derived data per mesh (GPU buffers, a
// picking BVH) compares the revision it built from with the current one: equal means the mesh bytes are the
// same.
#pragma once

#include <sketchform/generate/params.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>

namespace sf {

// Where and how a component is drawn at the evaluated frame: its animated transform composed with its
// parents' (parent world * own, as Document::worldMatrix does with the saved transforms), its animated
// colour and visibility. A hidden parent does not hide its children (as in OBJ export). A component
// whose evaluation failed is placed by its saved transform, colour and visibility.
struct Placement {
    glm::mat4 world{1.0f};
    glm::vec3 colour{0.8f, 0.8f, 0.8f};
    bool visible = true;
};

// Counters of one evaluate() call. Every component of the document is counted in exactly one of
// regenerated, reused, failed and deferred, so they sum to doc.size().
struct FrameStats {
    std::size_t regenerated = 0;        // generated this call, successfully
    std::size_t reused = 0;             // inputs unchanged since its mesh was built: no work
    std::size_t failed = 0;             // in error after this call (evaluation or generation failed)
    std::size_t deferred = 0;           // asked to wait (kDeferDetail): inputs changed, not regenerated
    std::size_t verticesGenerated = 0;  // sum of vertexCount() of the meshes regenerated this call
    double seconds = 0.0;               // wall time of the whole call (std::chrono::steady_clock)
};

// Detail levels, one per component in document order, for evaluate(): 0 is full detail; 1..
// kMaxDetailLevel regenerate the same curves coarser (generate/params.hpp, coarsened), for the preview
// under a frame budget; kDeferDetail (a component out of view during playback) keeps the mesh it has,
// from an earlier frame, and regenerates it once it is asked for at a level again. The level is part of
// the generator inputs, so changing it regenerates the component, and returning to full detail rebuilds
// the full mesh (exports and renders to file always evaluate at level 0).
inline constexpr std::uint8_t kDeferDetail = 255;

class Evaluator {
public:
    Evaluator();
    ~Evaluator();
    Evaluator(Evaluator&&) noexcept;
    Evaluator& operator=(Evaluator&&) noexcept;

    // Evaluates every component of `doc` at `frame` and regenerates the dirty ones (see above). Never
    // fails as a whole: per-component errors are kept and counted. threads == 0 is treated as 1.
    FrameStats evaluate(const Document& doc, float frame, unsigned threads = 1);
    // The same with a detail level per component (see kDeferDetail): `detail` is empty (all full) or has
    // doc.size() entries; a span of any other size is read as all full detail.
    FrameStats evaluate(const Document& doc, float frame, unsigned threads,
                        std::span<const std::uint8_t> detail);

    // The detail level the cached mesh was generated at (0: full); 0 when there is no mesh.
    [[nodiscard]] int meshDetail(ComponentId id) const;

    // The cached mesh in the component's local frame; null if the component never generated (or is not
    // in the cache). Valid until the next evaluate() or the Evaluator's destruction.
    [[nodiscard]] const Mesh* mesh(ComponentId id) const;

    // The error of the component's last evaluation or generation; null if it succeeded (or the component
    // is not in the cache). Valid until the next evaluate().
    [[nodiscard]] const std::string* error(ComponentId id) const;

    // The component's placement at the last evaluated frame; null if it is not in the cache. Valid until
    // the next evaluate().
    [[nodiscard]] const Placement* placement(ComponentId id) const;

    // The component's own transform (not composed with its parents) at the last evaluated frame: the
    // animated one, or the saved one when its evaluation failed; for a mirror, its own saved transform,
    // which its placement does not use. Null if it is not in the cache. Valid until the next evaluate().
    [[nodiscard]] const Transform* localTransform(ComponentId id) const;

    // The revision of the cached mesh (see above); 0 if the component has no mesh.
    [[nodiscard]] std::uint64_t meshRevision(ComponentId id) const;

    // Number of components in the cache.
    [[nodiscard]] std::size_t size() const { return cache_.size(); }

    // Drops every cached mesh; the next evaluate() regenerates everything.
    void clear() { cache_.clear(); }

private:
    // The generator inputs: only the params of `kind` are kept and compared.
    struct GeneratorInputs {
        ComponentKind kind = ComponentKind::Lathe;
        LatheParams lathe;  // kind == Lathe
        SweepParams sweep;  // kind == Sweep
        int detail = 0;     // the level the params are coarsened by at generation
        bool operator==(const GeneratorInputs&) const = default;
    };
    struct Entry {
        std::optional<GeneratorInputs> attempted;    // inputs of the last generation attempt
        Mesh mesh;                                   // the last good mesh
        std::uint64_t revision = 0;                  // of `mesh`; 0 until it first generates
        int meshDetail = 0;                          // the level `mesh` was generated at
        std::optional<std::string> evaluationError;  // evaluateAt failed at the last frame
        std::optional<std::string> generationError;  // generating `attempted` failed
        Transform transform;                         // at the last frame (own, not composed)
        ComponentId parent = kNoComponent;
        ComponentId mirrorOf = kNoComponent;  // at the last frame; world = mirror * source's world
        int mirrorAxis = 0;
        Placement placement;  // world composed after every component is evaluated
    };

    struct Workers;  // the oneTBB arena, kept out of this header

    std::unordered_map<ComponentId, Entry> cache_;
    std::unique_ptr<Workers> workers_;
};

}  // namespace sf
