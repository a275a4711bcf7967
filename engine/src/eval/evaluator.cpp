// Per-frame evaluation with dirty tracking. See evaluator.hpp for the contract.
#include <sketchform/anim/evaluate.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <unordered_set>
#include <utility>
#include <vector>

namespace sf {

// oneTBB caps its workers at the machine's cores unless told otherwise, and says so on stderr; a user
// who asks for more threads (to measure oversubscription) gets them, for as long as this pool lives.
struct Evaluator::Workers {
    explicit Workers(unsigned n)
        : threads(n),
          allowance(tbb::global_control::max_allowed_parallelism,
                    std::max<std::size_t>(n, tbb::this_task_arena::max_concurrency())),
          arena(static_cast<int>(n)) {}
    unsigned threads;
    tbb::global_control allowance;
    tbb::task_arena arena;
};

Evaluator::Evaluator() = default;
Evaluator::~Evaluator() = default;
Evaluator::Evaluator(Evaluator&&) noexcept = default;
Evaluator& Evaluator::operator=(Evaluator&&) noexcept = default;

namespace {

enum class Outcome : unsigned char { Regenerated, Reused, Failed, Deferred };

// One counter for the whole process, so a revision also tells meshes of two Evaluators apart (a cache
// fed by one Evaluator and then another never mistakes a mesh for one it has seen).
std::uint64_t nextRevision() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

namespace {

template <class T>
std::size_t bytesOf(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

std::size_t bytesOf(const Polyline& line) {
    return bytesOf(line.points);
}

std::size_t bytesOf(const std::vector<CrossSectionKey>& keys) {
    std::size_t bytes = bytesOf<CrossSectionKey>(keys);
    for (const CrossSectionKey& key : keys) bytes += bytesOf(key.shape);
    return bytes;
}

std::size_t streamBytes(const Mesh& mesh) {
    return bytesOf(mesh.positions) + bytesOf(mesh.normals) + bytesOf(mesh.uvs) + bytesOf(mesh.colours) +
           bytesOf(mesh.capTriangles);
}

std::size_t topologyBytes(const MeshTopology& t) {
    return sizeof(MeshTopology) + bytesOf(t.quads) + bytesOf(t.fans) + bytesOf(t.capStartLoop) +
           bytesOf(t.capEndLoop) + bytesOf(t.triangles) + bytesOf(t.welds);
}

// A mesh regenerated much smaller (a coarser detail level) gives back what it no longer uses: the
// preview of a 10,000-component scene otherwise keeps the full-detail streams' memory for ever. Only
// past half empty, so a mesh whose size wobbles between frames does not reallocate each time.
void releaseSlack(Mesh& mesh) {
    constexpr std::size_t kKeep = 1024;  // vertices worth keeping spare
    if (mesh.positions.capacity() <= 2 * mesh.positions.size() + kKeep) return;
    mesh.positions.shrink_to_fit();
    mesh.normals.shrink_to_fit();
    mesh.uvs.shrink_to_fit();
    mesh.colours.shrink_to_fit();
    mesh.capTriangles.shrink_to_fit();
}

std::size_t ringBytes(const RingSet& set) {
    return bytesOf(set.rings) + bytesOf(set.sections.points) + bytesOf(set.ringColours);
}

}  // namespace

MemoryUse Evaluator::memoryUse() const {
    MemoryUse use;
    std::unordered_set<const MeshTopology*> topologies;
    auto addTopology = [&](const std::shared_ptr<const MeshTopology>& t) {
        if (t && topologies.insert(t.get()).second) use.topology += topologyBytes(*t);
    };
    for (const auto& [id, entry] : cache_) {
        ++use.components;
        use.entries += sizeof(ComponentId) + sizeof(Entry);
        use.vertices += entry.expanded ? entry.mesh.vertexCount()
                                       : entry.rings.rings.size() * entry.rings.sections.pointsPerRing;
        use.vertexStreams += streamBytes(entry.mesh);
        addTopology(entry.mesh.topology);
        use.rings += ringBytes(entry.rings) + ringBytes(entry.spareRings);
        use.subdivision += streamBytes(entry.base) + bytesOf(entry.planUvs);
        addTopology(entry.base.topology);
        if (entry.attempted) {
            const GeneratorInputs& in = *entry.attempted;
            use.inputs += bytesOf(in.lathe.profile) + bytesOf(in.lathe.yOffset) + bytesOf(in.lathe.zOffset) +
                          bytesOf(in.lathe.crossSections) + bytesOf(in.sweep.bounding) +
                          bytesOf(in.sweep.central) + bytesOf(in.sweep.crossSections);
        }
    }
    return use;
}

FrameStats Evaluator::evaluate(const Document& doc, float frame, unsigned threads) {
    return evaluate(doc, frame, threads, {});
}

FrameStats Evaluator::evaluate(const Document& doc, float frame, unsigned threads,
                               std::span<const DetailLevel> detail) {
    const auto start = std::chrono::steady_clock::now();
    FrameStats stats;

    // Entries are created here, serially; the tasks below only touch their own entry (references into
    // an unordered_map stay valid through insertions and erasures of other elements).
    const std::vector<Component>& components = doc.components();
    std::vector<Entry*> entries(components.size());
    for (std::size_t k = 0; k < components.size(); ++k) entries[k] = &cache_[components[k].id];
    // Drop components that left the document: only then is the cache larger than the document (ids
    // are unique), so a frame of an unchanged document builds no set of ids.
    if (cache_.size() != components.size()) {
        std::unordered_set<ComponentId> present;
        present.reserve(components.size());
        for (const Component& c : components) present.insert(c.id);
        std::erase_if(cache_, [&](const auto& item) { return !present.contains(item.first); });
    }
    std::vector<Outcome> outcomes(components.size(), Outcome::Reused);
    std::vector<double> generateSeconds(components.size(), 0.0);  // per task, summed after

    // Both vertex passes on the CPU, at the inputs' detail level.
    auto generateInto = [](const GeneratorInputs& in, Mesh& out) {
        return in.kind == ComponentKind::Lathe
                   ? generateLathe(in.detail.full() ? in.lathe : coarsened(in.lathe, in.detail), out)
                   : generateSweep(in.detail.full() ? in.sweep : coarsened(in.sweep, in.detail), out);
    };
    // The base mesh into entry.base, then its subdivision into entry.mesh (see "Subdivision"): a plan
    // that fails (the vertex budget) leaves the last good mesh as it was.
    auto subdivideInto = [&generateInto](Entry& entry, const GeneratorInputs& in) -> Result<void> {
        if (Result<void> ok = generateInto(in, entry.base); !ok) return ok;
        if (!entry.plan || subdivisionBase(*entry.plan) != entry.base.topology.get() ||
            subdivisionLevel(*entry.plan) != in.subdivision) {
            Result<std::shared_ptr<const SubdivisionPlan>> plan =
                subdivisionPlan(entry.base.topology, in.subdivision);
            if (!plan) return plan.error();
            entry.plan = std::move(*plan);
            entry.planUvs.clear();
        }
        if (!entry.subdivided) entry.planUvs.clear();  // entry.mesh holds another kind of mesh
        if (Result<void> ok = subdivide(*entry.plan, entry.base, entry.mesh, &entry.planUvs); !ok) return ok;
        entry.subdivided = true;
        entry.expanded = true;
        return {};
    };

    auto run = [&](std::size_t k) {
        const Component& c = components[k];
        Entry& entry = *entries[k];
        // A mirror takes its shape and animation from its source (the Document keeps the link valid).
        const Component* source = c.mirrorOf != kNoComponent ? doc.find(c.mirrorOf) : nullptr;
        const Component& shaped = source ? *source : c;
        entry.transform = c.transform;
        entry.parent = c.parent;
        entry.mirrorOf = source ? c.mirrorOf : kNoComponent;
        entry.mirrorAxis = c.mirrorAxis;
        entry.placement.colour = c.colour;
        entry.placement.visible = c.visible;
        const DetailLevel asked = detail.size() == components.size() ? detail[k] : DetailLevel{};
        const bool defer = asked == kDeferDetail;
        DetailLevel level = defer ? DetailLevel{} : asked;
        level.along = static_cast<std::uint8_t>(std::min<int>(level.along, kMaxScreenDetailLevel));
        level.around = static_cast<std::uint8_t>(std::min<int>(level.around, kMaxScreenDetailLevel));
        // Detail lowers the subdivision before it coarsens the curves (see "Subdivision"): by its
        // coarser direction, and each direction coarsens by what is left of it.
        const int subdivisionLevel = std::min<int>(shaped.subdivision, kMaxSubdivisionLevel);
        DetailLevel coarsenBy = level;
        coarsenBy.along = static_cast<std::uint8_t>(std::max(0, level.along - subdivisionLevel));
        coarsenBy.around = static_cast<std::uint8_t>(std::max(0, level.around - subdivisionLevel));
        if (coarsenBy.full()) coarsenBy = DetailLevel{};  // one spelling of full detail, for the compares
        const int subdivideBy = std::max(0, subdivisionLevel - std::max<int>(level.along, level.around));
        // A static component is its own inputs (evaluateAt returns it unchanged): compare in place
        // rather than copying the whole component. Its (id, revision) names its content (revisions are
        // unique stamps, scene/document.hpp), so once the content compare has passed for a revision,
        // the frames after only compare the stamp: a static scene costs O(1) per component, not
        // O(curve points).
        const bool sameSettings =
            entry.attempted &&
            (defer || (entry.attempted->detail == coarsenBy && entry.attempted->subdivision == subdivideBy));
        if (shaped.track.keys.empty() && sameSettings) {
            const bool sameStamp = entry.staticId == shaped.id && entry.staticRevision == shaped.revision;
            if (sameStamp ||
                (entry.attempted->kind == shaped.kind &&
                 (shaped.kind == ComponentKind::Lathe ? entry.attempted->lathe == shaped.lathe
                                                      : entry.attempted->sweep == shaped.sweep))) {
                entry.staticId = shaped.id;
                entry.staticRevision = shaped.revision;
                entry.evaluationError.reset();
                outcomes[k] = entry.generationError ? Outcome::Failed : Outcome::Reused;
                return;
            }
        }
        entry.staticId = kNoComponent;  // checked again by content after this generation
        Result<Component> evaluated = evaluateAt(shaped, shaped.track, frame);
        if (!evaluated) {
            entry.evaluationError = source ? "its source '" + source->name + "': " + evaluated.error().message
                                           : evaluated.error().message;
            outcomes[k] = Outcome::Failed;
            return;
        }
        entry.evaluationError.reset();
        if (!source) {  // a mirror's own colour and visibility stay (it has no keys)
            entry.transform = evaluated->transform;
            entry.placement.colour = evaluated->colour;
            entry.placement.visible = evaluated->visible;
        }
        GeneratorInputs inputs{evaluated->kind, {}, {}, coarsenBy, subdivideBy};
        if (inputs.kind == ComponentKind::Lathe) {
            inputs.lathe = std::move(evaluated->lathe);
        } else {
            inputs.sweep = std::move(evaluated->sweep);
        }
        if (defer && entry.attempted) {  // compare as it was made
            inputs.detail = entry.attempted->detail;
            inputs.subdivision = entry.attempted->subdivision;
        }
        if (entry.attempted && *entry.attempted == inputs) {
            // Same inputs as the last attempt: its mesh (or its generation error) still holds.
            outcomes[k] = entry.generationError ? Outcome::Failed : Outcome::Reused;
            return;
        }
        if (defer) {
            // Out of view: the old mesh stays (stale) and the new inputs wait for a frame that wants them.
            outcomes[k] = Outcome::Deferred;
            return;
        }
        // The error tables measure the full-detail curves: a new level alone keeps them.
        if (!entry.attempted || entry.attempted->kind != inputs.kind ||
            (inputs.kind == ComponentKind::Lathe ? entry.attempted->lathe != inputs.lathe
                                                 : entry.attempted->sweep != inputs.sweep)) {
            entry.errors.reset();
        }
        entry.attempted = std::move(inputs);
        entry.askedDetail = level;
        const GeneratorInputs& in = *entry.attempted;
        const auto generateStart = std::chrono::steady_clock::now();
        // The generators validate before writing, so a failure leaves the last good mesh untouched.
        Result<void> result;
        if (in.subdivision > 0) {
            result = subdivideInto(entry, in);
        } else if (pass_ == VertexPass::Cpu) {
            result = generateInto(in, entry.mesh);
            if (result) {
                entry.subdivided = false;
                releaseSlack(entry.mesh);
            }
        } else {
            // Into the spare set, swapped in on success: the last good rings survive a failure, and in
            // steady state neither set reallocates.
            result = in.kind == ComponentKind::Lathe
                         ? latheRings(in.detail.full() ? in.lathe : coarsened(in.lathe, in.detail),
                                      entry.spareRings)
                         : sweepRings(in.detail.full() ? in.sweep : coarsened(in.sweep, in.detail),
                                      entry.spareRings);
            if (result) {
                entry.subdivided = false;
                std::swap(entry.rings, entry.spareRings);
                attachFaces(entry.rings, entry.mesh);
                // Cleared, not freed: a later mesh() expands into the same storage.
                entry.mesh.positions.clear();
                entry.mesh.normals.clear();
                entry.mesh.uvs.clear();
                entry.expanded = false;
            }
        }
        if (result) {
            entry.generationError.reset();
            outcomes[k] = Outcome::Regenerated;
            generateSeconds[k] =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - generateStart).count();
        } else {
            entry.generationError = result.error().message;
            outcomes[k] = Outcome::Failed;
        }
    };

    threads = std::max(threads, 1u);
    if (threads == 1 || components.size() <= 1) {
        for (std::size_t k = 0; k < components.size(); ++k) run(k);
    } else {
        if (!workers_ || workers_->threads != threads) workers_ = std::make_unique<Workers>(threads);
        workers_->arena.execute([&] {
            // One component per task: a component is thousands of vertices, far above the scheduling cost,
            // and sizes differ enough that finer stealing pays.
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, components.size(), 1),
                              [&](const tbb::blocked_range<std::size_t>& range) {
                                  for (std::size_t k = range.begin(); k != range.end(); ++k) run(k);
                              });
        });
    }

    // World matrices, parents (and a mirror's source) first: each entry's own matrix times its parent's
    // world, memoised (a parent may come after its child in document order). The Document has no cycles (it
    // refuses them), and the depth bound keeps even a corrupt chain finite.
    {
        std::vector<char> done(components.size(), 0);
        std::unordered_map<ComponentId, std::size_t> index;
        index.reserve(components.size());
        for (std::size_t k = 0; k < components.size(); ++k) index.emplace(components[k].id, k);
        auto world = [&](auto&& self, std::size_t k, std::size_t depth) -> const glm::mat4& {
            Entry& e = *entries[k];
            if (!done[k]) {
                const bool mirror = e.mirrorOf != kNoComponent;
                e.placement.world = mirror ? mirrorMatrix(e.mirrorAxis) : e.transform.matrix();
                auto up = index.find(mirror ? e.mirrorOf : e.parent);
                if (up != index.end() && depth < components.size()) {
                    e.placement.world = mirror ? e.placement.world * self(self, up->second, depth + 1)
                                               : self(self, up->second, depth + 1) * e.placement.world;
                }
                done[k] = 1;
            }
            return e.placement.world;
        };
        for (std::size_t k = 0; k < components.size(); ++k) world(world, k, 0);
    }

    // Revisions are handed out in document order, after the parallel part, so they do not depend on
    // which worker finished first.
    for (std::size_t k = 0; k < components.size(); ++k) {
        switch (outcomes[k]) {
            case Outcome::Deferred:
                ++stats.deferred;
                break;
            case Outcome::Regenerated:
                stats.generateSeconds += generateSeconds[k];
                entries[k]->revision = nextRevision();
                entries[k]->meshDetail = entries[k]->askedDetail;
                ++stats.regenerated;
                stats.verticesGenerated +=
                    pass_ == VertexPass::Gpu && !entries[k]->subdivided
                        ? entries[k]->rings.rings.size() * entries[k]->rings.sections.pointsPerRing
                        : entries[k]->mesh.vertexCount();
                break;
            case Outcome::Reused:
                ++stats.reused;
                break;
            case Outcome::Failed:
                ++stats.failed;
                break;
        }
    }

    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

void Evaluator::setVertexPass(VertexPass pass) {
    if (pass == pass_) return;
    pass_ = pass;
    cache_.clear();
}

const Mesh* Evaluator::mesh(ComponentId id) const {
    auto it = cache_.find(id);
    if (it == cache_.end() || it->second.revision == 0) return nullptr;
    const Entry& e = it->second;
    if (!e.expanded && !e.subdivided) {
        expandRings(e.rings, e.mesh);
        e.expanded = true;
    }
    return &e.mesh;
}

const Mesh* Evaluator::faces(ComponentId id) const {
    auto it = cache_.find(id);
    return it == cache_.end() || it->second.revision == 0 ? nullptr : &it->second.mesh;
}

const RingSet* Evaluator::rings(ComponentId id) const {
    if (pass_ != VertexPass::Gpu) return nullptr;
    auto it = cache_.find(id);
    return it == cache_.end() || it->second.revision == 0 || it->second.subdivided ? nullptr
                                                                                   : &it->second.rings;
}

Bounds Evaluator::localBounds(ComponentId id) const {
    auto it = cache_.find(id);
    if (it == cache_.end() || it->second.revision == 0) return {};
    return pass_ == VertexPass::Gpu && !it->second.subdivided ? ringBounds(it->second.rings)
                                                              : computeBounds(it->second.mesh);
}

DetailLevel Evaluator::meshDetail(ComponentId id) const {
    auto it = cache_.find(id);
    return it == cache_.end() || it->second.revision == 0 ? DetailLevel{} : it->second.meshDetail;
}

const DetailErrors* Evaluator::detailErrors(ComponentId id) const {
    auto it = cache_.find(id);
    if (it == cache_.end() || !it->second.attempted || it->second.generationError) return nullptr;
    const Entry& entry = it->second;
    if (!entry.errors) {
        const GeneratorInputs& in = *entry.attempted;
        RingSet full;
        const Result<void> ok =
            in.kind == ComponentKind::Lathe ? latheRings(in.lathe, full) : sweepRings(in.sweep, full);
        if (!ok) return nullptr;
        entry.errors = sf::detailErrors(full);
    }
    return &*entry.errors;
}

const Placement* Evaluator::placement(ComponentId id) const {
    auto it = cache_.find(id);
    return it == cache_.end() ? nullptr : &it->second.placement;
}

const Transform* Evaluator::localTransform(ComponentId id) const {
    auto it = cache_.find(id);
    return it == cache_.end() ? nullptr : &it->second.transform;
}

std::uint64_t Evaluator::meshRevision(ComponentId id) const {
    auto it = cache_.find(id);
    return it == cache_.end() ? 0 : it->second.revision;
}

const std::string* Evaluator::error(ComponentId id) const {
    auto it = cache_.find(id);
    if (it == cache_.end()) return nullptr;
    const Entry& entry = it->second;
    if (entry.evaluationError) return &*entry.evaluationError;
    return entry.generationError ? &*entry.generationError : nullptr;
}

}  // namespace sf
