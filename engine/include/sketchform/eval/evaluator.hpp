// sketchform/eval/evaluator.hpp: per-frame evaluation of a Document that regenerates only the components
// whose generator inputs changed (issue 3; README, "How it works: the evaluator").
//
// Who may include: eval and the modules above it (io, editor, cli, bench).
//
// Ownership: the Document owns the components; the Evaluator owns derived data only, one entry per
// ComponentId. It matches components by id alone: use one Evaluator per Document.
//
// Dirty rule: a component regenerates when its generator inputs at the frame (curves, numbers, detail
// level; not transform, colour or visibility) differ, by operator==, from those of its last attempt. A
// mirror's generator inputs are its source's, and it is in error when its source is.
//
// When data is current: after evaluate(doc, frame), every accessor describes that frame until the next
// evaluate() (which may reuse a mesh's storage) or the Evaluator's destruction. A component in error keeps
// its last good mesh (null if none) and is not retried until its inputs change. Components no longer in
// doc are dropped at each evaluate().
//
// Threads: evaluate() is not thread-safe (one caller, no reads while it runs). With threads > 1 it runs
// on a persistent oneTBB pool and gives the same bytes as one thread.
//
// Mesh revisions: meshRevision(id) changes exactly when the mesh is regenerated (0: no mesh), and is
// unique across components and Evaluators and never reused: equal revisions mean equal mesh bytes.
//
// Vertex pass (setVertexPass): with VertexPass::Cpu a regeneration writes every vertex. With
// VertexPass::Gpu it runs the ring pass and the faces only (generate/rings.hpp, attachFaces): rings(id)
// is what the renderer's GPU vertex pass expands (render/scene_renderer.hpp, DrawItem::rings), faces(id)
// the topology and cap triangles it draws them with, and localBounds(id) comes from the rings. mesh(id)
// still answers with the whole mesh, expanding it on the CPU the first time it is asked for after a
// regeneration (what picking, export and info need, for the components they read and no others); that
// makes mesh() a writing call in this mode: call it from one thread, like evaluate().
//
// Subdivision: a component's `subdivision` level (scene/document.hpp) is a generator input. Its mesh is
// the generated one subdivided (surface/subdivide.hpp; the refinement is planned once per topology and
// level, each regeneration only re-evaluates it). Subdivision runs on the CPU in both vertex passes: a
// subdivided component has no rings(), and the renderer draws its mesh() as it is. A detail level lowers
// the subdivision first: detail d on a component of level s subdivides max(0, s - d) times and coarsens
// the curves by max(0, d - s) (generate/params.hpp, coarsened). A subdivision past the vertex budget is
// a generation error on the component (its last good mesh kept).
#pragma once

#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/scene/document.hpp>
#include <sketchform/surface/subdivide.hpp>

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
                                        // (VertexPass::Gpu: of the vertices their rings make)
    double seconds = 0.0;               // wall time of the whole call (std::chrono::steady_clock)
    // Of that, the generators' time, summed over the components regenerated (on several threads it
    // can exceed `seconds`): both passes with VertexPass::Cpu, the ring pass and faces with
    // VertexPass::Gpu. The rest is evaluating the animation, the dirty checks and placements.
    double generateSeconds = 0.0;
};

// Detail levels, one per component in document order, for evaluate(): {0, 0} is full detail; coarser
// levels regenerate the same curves coarser in either direction (generate/params.hpp, DetailLevel and
// coarsened; the preview's uniform levels are previewDetail(L)); kDeferDetail keeps the mesh the
// component has, from an earlier frame, until it is asked for at a level again. The level is a generator
// input: changing it regenerates the component.
inline constexpr DetailLevel kDeferDetail{0xFF, 0xFF, 0};

// Where a regenerated component's vertices are made (see "Vertex pass" above).
enum class VertexPass : std::uint8_t {
    Cpu,  // every vertex on the CPU: mesh() is complete after evaluate()
    Gpu,  // the ring pass and faces on the CPU, the vertices by whoever expands rings() (or by mesh())
};

// What the Evaluator's caches hold, in bytes of allocated capacity (bench reports it per vertex).
struct MemoryUse {
    std::size_t components = 0;
    std::size_t vertices = 0;       // of the cached meshes (vertexCount())
    std::size_t vertexStreams = 0;  // positions, normals, UVs and cap triangles of the cached meshes
    std::size_t topology = 0;       // faces, each shared MeshTopology counted once
    std::size_t rings = 0;          // VertexPass::Gpu: both ring sets of each component
    std::size_t subdivision = 0;    // subdivided components' base meshes and UV memos (not their plans)
    std::size_t inputs = 0;         // the curves of the inputs each mesh was made from
    std::size_t entries = 0;        // the cache's own records (sizeof an entry, per component)
    [[nodiscard]] std::size_t total() const {
        return vertexStreams + topology + rings + subdivision + inputs + entries;
    }
};

class Evaluator {
public:
    Evaluator();
    ~Evaluator();
    Evaluator(Evaluator&&) noexcept;
    Evaluator& operator=(Evaluator&&) noexcept;

    // Evaluates every component of `doc` at `frame` and regenerates the dirty ones. Never
    // fails as a whole: per-component errors are kept and counted. threads == 0 is treated as 1.
    FrameStats evaluate(const Document& doc, float frame, unsigned threads = 1);
    // The same with a detail level per component (see kDeferDetail): `detail` is empty (all full) or has
    // doc.size() entries; a span of any other size is read as all full detail.
    FrameStats evaluate(const Document& doc, float frame, unsigned threads,
                        std::span<const DetailLevel> detail);

    // Chooses the vertex pass (see above). A change drops every cached mesh, as clear() does, so the next
    // evaluate() regenerates everything in the new mode. The default is VertexPass::Cpu.
    void setVertexPass(VertexPass pass);
    [[nodiscard]] VertexPass vertexPass() const { return pass_; }

    // The detail level the cached mesh was generated at ({0, 0}: full); full when there is no mesh.
    [[nodiscard]] DetailLevel meshDetail(ComponentId id) const;

    // How far coarser levels would move the component's surface from its full detail (generate/params.hpp,
    // DetailErrors), for the inputs of its last generation (the frame before when animated), in its own
    // model units; screen detail (render/detail.hpp) chooses from them. Computed on first use after those
    // inputs changed (a full-detail ring pass, about the cost of the ring pass), then kept. Null when the
    // component never generated or its last attempt failed. Valid until the next evaluate().
    [[nodiscard]] const DetailErrors* detailErrors(ComponentId id) const;

    // The cached mesh in the component's local frame; null if the component never generated (or is not
    // in the cache). Valid until the next evaluate() or the Evaluator's destruction. With VertexPass::Gpu
    // the first call after a regeneration expands the rings on the CPU (see "Vertex pass").
    [[nodiscard]] const Mesh* mesh(ComponentId id) const;

    // The mesh as evaluate() left it: with VertexPass::Cpu the same as mesh(); with VertexPass::Gpu its
    // topology and capTriangles, and vertex streams only if mesh() expanded them since (empty otherwise).
    // Null when mesh() is. Never expands.
    [[nodiscard]] const Mesh* faces(ComponentId id) const;

    // With VertexPass::Gpu, the ring set the cached mesh is expanded from (expandRings(*rings(id), m)
    // makes mesh(id)'s bytes); null with VertexPass::Cpu or when there is no mesh.
    [[nodiscard]] const RingSet* rings(ComponentId id) const;

    // A box around the cached mesh in its local frame: computeBounds(*mesh(id)) with VertexPass::Cpu,
    // ringBounds(*rings(id)) (O(rings), never expands) with VertexPass::Gpu; empty when there is no mesh.
    [[nodiscard]] Bounds localBounds(ComponentId id) const;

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

    // The bytes every cache holds (O(components)).
    [[nodiscard]] MemoryUse memoryUse() const;

    // Drops every cached mesh; the next evaluate() regenerates everything.
    void clear() { cache_.clear(); }

private:
    // The generator inputs: only the params of `kind` are kept and compared.
    struct GeneratorInputs {
        ComponentKind kind = ComponentKind::Lathe;
        LatheParams lathe;    // kind == Lathe
        SweepParams sweep;    // kind == Sweep
        DetailLevel detail;   // the level the params are coarsened by at generation
        int subdivision = 0;  // Catmull-Clark levels applied after (see "Subdivision")
        bool operator==(const GeneratorInputs&) const = default;
    };
    struct Entry {
        std::optional<GeneratorInputs> attempted;  // inputs of the last generation attempt
        // A static component's shape (id, revision) whose content equals `attempted` (see evaluate()).
        ComponentId staticId = kNoComponent;
        std::uint64_t staticRevision = 0;
        // The last good mesh. With VertexPass::Gpu its vertex streams are written by mesh() on demand
        // (`expanded`), so both are mutable: mesh() is const to its callers.
        mutable Mesh mesh;
        mutable bool expanded = true;  // VertexPass::Gpu: mesh's streams are those of `rings`
        RingSet rings;                 // VertexPass::Gpu: what `mesh` is expanded from
        RingSet spareRings;            // VertexPass::Gpu: the next regeneration's, swapped in on success
        // Subdivided (attempted->subdivision > 0): `mesh` is `base` subdivided by `plan`, on the CPU in
        // either vertex pass, and `rings` is unused.
        bool subdivided = false;
        Mesh base;
        std::shared_ptr<const SubdivisionPlan> plan;
        std::vector<glm::vec2> planUvs;  // the base UVs mesh's UVs were made from (surface/subdivide.hpp)
        std::uint64_t revision = 0;      // of `mesh`; 0 until it first generates
        DetailLevel meshDetail;          // the detail level `mesh` was generated at (as asked)
        DetailLevel askedDetail;         // the detail level of the generation under way
        mutable std::optional<DetailErrors> errors;  // of `attempted`'s full inputs, made on demand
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
    VertexPass pass_ = VertexPass::Cpu;
};

}  // namespace sf
