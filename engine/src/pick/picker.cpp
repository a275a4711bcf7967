#include <sketchform/pick/picker.hpp>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_set>

namespace sf {

namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) return false;
        }
    }
    return true;
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The ray's entry into the box within [0, limit], or a negative value for a miss. The exit is padded
// (as MeshBvh pads its boxes) so rounding never rejects a box the ray grazes.
float enterBox(glm::vec3 origin, glm::vec3 invDirection, glm::vec3 lo, glm::vec3 hi, float limit) {
    const glm::vec3 t0 = (lo - origin) * invDirection;
    const glm::vec3 t1 = (hi - origin) * invDirection;
    const glm::vec3 tNear = glm::min(t0, t1), tFar = glm::max(t0, t1);
    const float enter = std::max(std::max(tNear.x, tNear.y), std::max(tNear.z, 0.0f));
    const float exit = std::min(std::min(std::min(tFar.x, tFar.y), tFar.z) * 1.000001f, limit);
    return enter <= exit ? enter : -1.0f;
}

// The world box of a local box's eight corners under `world`, padded by `relativePad` of its size and
// position so rounding of the transform never puts a surface point outside it.
Bounds worldBox(const Bounds& local, const glm::mat4& world, float relativePad) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p(corner & 1 ? local.hi.x : local.lo.x, corner & 2 ? local.hi.y : local.lo.y,
                          corner & 4 ? local.hi.z : local.lo.z);
        const glm::vec3 w = glm::vec3(world * glm::vec4(p, 1.0f));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    const glm::vec3 pad = relativePad * (glm::abs(lo) + glm::abs(hi) + (hi - lo)) + 1e-30f;
    return {lo - pad, hi + pad, false};
}

// 1 / d per axis, a zero axis giving the largest float of its sign (so a box test stays finite).
glm::vec3 reciprocal(glm::vec3 d) {
    auto one = [](float v) {
        constexpr float kMax = std::numeric_limits<float>::max();
        return v == 0.0f ? std::copysign(kMax, v) : std::clamp(1.0f / v, -kMax, kMax);
    };
    return {one(d.x), one(d.y), one(d.z)};
}

}  // namespace

PickStats Picker::update(const Document& doc, const Evaluator& eval, const Ray* along) {
    const auto start = std::chrono::steady_clock::now();
    PickStats stats;

    // Drop components that left the document.
    std::unordered_set<ComponentId> present;
    present.reserve(doc.size());
    for (const Component& c : doc.components()) present.insert(c.id);
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (present.count(it->first)) {
            ++it;
        } else {
            it = entries_.erase(it);
            ++stats.removed;
        }
    }

    pickable_.clear();
    for (const Component& c : doc.components()) {
        Entry& e = entries_[c.id];
        e.id = c.id;
        e.pickable = false;
        // Where the component is drawn at the Evaluator's frame (animated transforms and visibility), or
        // the Document's saved placement for one the Evaluator has not seen.
        const Placement* placed = eval.placement(c.id);
        if (!(placed ? placed->visible : c.visible)) {
            ++stats.hidden;
            continue;
        }
        if (along) {
            // The ray against the box from the Evaluator's bounds (rings' bounds on the GPU path: no
            // vertex is made for a component the click cannot reach).
            const Bounds local = eval.localBounds(c.id);
            const glm::mat4 world = placed ? placed->world : doc.worldMatrix(c.id);
            if (eval.faces(c.id) && !local.empty && finite(world)) {
                // Padded more than the pick boxes below: the rings' box and the mesh's differ in rounding.
                const Bounds box = worldBox(local, world, 1e-4f);
                if (finite(box.lo) && finite(box.hi) && finite(along->origin) && finite(along->direction) &&
                    enterBox(along->origin, reciprocal(along->direction), box.lo, box.hi,
                             std::numeric_limits<float>::max()) < 0.0f) {
                    ++stats.missed;
                    continue;
                }
            }
        }
        const Mesh* mesh = eval.mesh(c.id);
        if (!mesh || mesh->empty() || !mesh->topology) {
            // Nothing to pick. Forget the old BVH too: an Evaluator that has no mesh for the component
            // (cleared, or a different one) must not leave a ghost of an old mesh pickable.
            e = Entry{};
            e.id = c.id;
            ++stats.withoutMesh;
            continue;
        }
        const std::uint64_t revision = eval.meshRevision(c.id);
        if (e.built && e.revision == revision) {
            ++stats.reused;
        } else {
            e.bvh = detail::EmbreeMesh(*mesh);
            e.revision = revision;
            e.built = true;
            ++stats.rebuilt;
            stats.trianglesBuilt += e.bvh.triangleCount();
        }

        // Placement: cheap, so refreshed for every component on every call.
        e.world = placed ? placed->world : doc.worldMatrix(c.id);
        const float det = glm::determinant(glm::mat3(e.world));
        e.inverse = glm::inverse(e.world);
        const Bounds local = e.bvh.bounds();
        if (!finite(e.world) || !std::isfinite(det) || det == 0.0f || !finite(e.inverse)) {
            ++stats.singular;
            continue;
        }
        if (local.empty) continue;  // every triangle degenerate: nothing can be hit
        e.normalMatrix = glm::transpose(glm::mat3(e.inverse));
        // The world box of the local box's eight corners, padded by a relative margin that covers the
        // rounding of the transform, so the bounds test never rejects a surface point.
        const Bounds box = worldBox(local, e.world, 1e-5f);
        e.worldLo = box.lo;
        e.worldHi = box.hi;
        if (!finite(e.worldLo) || !finite(e.worldHi)) {
            ++stats.singular;
            continue;
        }
        e.pickable = true;
    }
    // Pointers into the map are stable from here on: no more inserts or erases until the next update().
    for (const Component& c : doc.components()) {
        const Entry& e = entries_.at(c.id);
        if (e.pickable) pickable_.push_back(&e);
    }
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats_ = stats;
    return stats;
}

std::optional<PickHit> Picker::pick(const Ray& worldRay, float maxDistance) const {
    if (!finite(worldRay.origin) || !finite(worldRay.direction) || !(maxDistance >= 0.0f))
        return std::nullopt;
    const float length = glm::length(worldRay.direction);
    if (!(length > 0.0f) || !std::isfinite(length)) return std::nullopt;
    // A unit world direction makes the ray parameter the world distance. The local ray is the affine
    // image of this one, so a local hit's t is that same world distance, whatever the scale.
    const glm::vec3 direction = worldRay.direction / length;
    const glm::vec3 invDirection = reciprocal(direction);

    struct Candidate {
        float enter;
        const Entry* entry;
    };
    std::vector<Candidate> candidates;
    candidates.reserve(pickable_.size());
    for (const Entry* e : pickable_) {
        const float enter = enterBox(worldRay.origin, invDirection, e->worldLo, e->worldHi, maxDistance);
        if (enter >= 0.0f) candidates.push_back({enter, e});
    }
    // Nearest box first: the first hit usually bounds the rest, which are then skipped untouched.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.enter < b.enter || (a.enter == b.enter && a.entry->id < b.entry->id);
    });

    float best = maxDistance;
    std::optional<MeshHit> bestHit;
    const Entry* bestEntry = nullptr;
    for (const Candidate& c : candidates) {
        if (bestEntry && c.enter > best * 1.00001f) break;
        const Entry& e = *c.entry;
        const Ray local{glm::vec3(e.inverse * glm::vec4(worldRay.origin, 1.0f)),
                        glm::mat3(e.inverse) * direction};
        const std::optional<MeshHit> hit = e.bvh.raycast(local, 0.0f, best);
        if (!hit) continue;
        if (!bestEntry || hit->t < best || (hit->t == best && e.id < bestEntry->id)) {
            best = hit->t;
            bestHit = hit;
            bestEntry = &e;
        }
    }
    if (!bestEntry) return std::nullopt;

    PickHit out;
    out.component = bestEntry->id;
    out.position = glm::vec3(bestEntry->world * glm::vec4(bestHit->position, 1.0f));
    out.distance = bestHit->t;
    out.triangle = bestHit->triangle;
    out.frontFace = bestHit->frontFace;
    const glm::vec3 n = bestEntry->normalMatrix * bestHit->normal;
    const float nl = glm::length(n);
    out.normal = nl > 0.0f && std::isfinite(nl) ? n / nl : -direction;
    return out;
}

std::uint64_t Picker::builtFrom(ComponentId id) const {
    const auto it = entries_.find(id);
    return it != entries_.end() && it->second.built ? it->second.revision : 0;
}

void Picker::clear() {
    entries_.clear();
    pickable_.clear();
    stats_ = {};
}

}  // namespace sf
