// Triangle BVH. The build is the binned SAH of Wald, "On fast Construction of SAH-based Bounding Volume
// Hierarchies" (2007): centroids are binned into 16 slots per axis and only the 15 planes between slots
// are costed, which is O(n) per level instead of a sort. The ray/triangle test is Woop, Benthin and Wald,
// "Watertight Ray/Triangle Intersection" (JCGT 2013); the box test pads the exit distance as in Ize,
// "Robust BVH Ray Traversal" (JCGT 2013) so rounding can never cull a box the ray really enters.
#include <sketchform/geometry/mesh_bvh.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace sf {

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kMinLeaf = 2;   // never split below this: a node costs about as much as 2 tests
constexpr std::uint32_t kMaxLeaf = 8;   // SAH may stop splitting at or below this
constexpr std::size_t kSahDepth = 32;   // deeper than this, split at the median (see kMaxDepth)
constexpr float kTraversalCost = 1.0f;  // relative to one ray/triangle test

// 1 + 2 gamma(3) with gamma(n) = n eps / (1 - n eps), eps = 2^-24: Ize's bound on the relative error of
// the slab distances (one subtraction, one product with a rounded reciprocal).
constexpr float kExitPad = 1.0f + 2.0f * (3.0f * 5.9604645e-8f) / (1.0f - 3.0f * 5.9604645e-8f);
// A box is skipped when the ray enters it beyond best * (1 + kPruneSlack). The slack is far above the
// slab test's rounding, so a box holding a triangle whose computed t equals (or rounds a few ulps
// below) the current best is still visited and the lowest-numbered tie wins, as in the brute force.
constexpr float kPruneSlack = 1e-5f;

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

float halfArea(glm::vec3 lo, glm::vec3 hi) {
    const glm::vec3 d = hi - lo;
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

// The per-ray constants of the watertight test and the slab test, computed once per query.
struct PreparedRay {
    glm::vec3 origin;
    glm::vec3 direction;
    glm::vec3 invDirection;
    int kx = 0, ky = 1, kz = 2;  // kz: the dominant axis; kx, ky keep the winding (swapped if dir[kz] < 0)
    float sx = 0, sy = 0, sz = 0;
};

// A direction whose largest component is denormal counts as zero: 1 / dir[kz] would overflow.
bool validRay(const Ray& ray) {
    const glm::vec3 a = glm::abs(ray.direction);
    return finite(ray.origin) && finite(ray.direction) &&
           std::max(a.x, std::max(a.y, a.z)) >= std::numeric_limits<float>::min();
}

// Precondition: validRay(ray).
PreparedRay prepare(const Ray& ray) {
    PreparedRay p;
    p.origin = ray.origin;
    p.direction = ray.direction;
    const glm::vec3 a = glm::abs(ray.direction);
    p.kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
    p.kx = (p.kz + 1) % 3;
    p.ky = (p.kx + 1) % 3;
    if (ray.direction[p.kz] < 0.0f) std::swap(p.kx, p.ky);
    p.sx = ray.direction[p.kx] / ray.direction[p.kz];
    p.sy = ray.direction[p.ky] / ray.direction[p.kz];
    p.sz = 1.0f / ray.direction[p.kz];
    // An axis-parallel ray would give 1/0 = inf and, for an origin on a slab plane, 0 * inf = NaN, which
    // poisons the slab test's min/max. FLT_MAX instead of inf gives 0 there and still overflows to +-inf
    // for any other distance, so the slab is all or nothing, as it should be. Unlike a fixed cap such as
    // 1e30, it stays right for rays whose other components are tiny too.
    auto reciprocal = [](float d) {
        constexpr float kMax = std::numeric_limits<float>::max();
        return d == 0.0f ? std::copysign(kMax, d) : std::clamp(1.0f / d, -kMax, kMax);
    };
    p.invDirection = {reciprocal(ray.direction.x), reciprocal(ray.direction.y), reciprocal(ray.direction.z)};
    return p;
}

// The watertight test. On a hit in [tMin, tMax] returns true with t and the weights of b and c.
inline bool hitTriangle(const PreparedRay& r, glm::vec3 a, glm::vec3 b, glm::vec3 c, float tMin, float tMax,
                        float& t, float& u, float& v) {
    const glm::vec3 pa = a - r.origin, pb = b - r.origin, pc = c - r.origin;
    // Shear and scale so the ray runs along +z from the origin: the test becomes a 2D point-in-triangle
    // test at (0, 0), decided by the signs of three edge functions.
    const float ax = pa[r.kx] - r.sx * pa[r.kz], ay = pa[r.ky] - r.sy * pa[r.kz];
    const float bx = pb[r.kx] - r.sx * pb[r.kz], by = pb[r.ky] - r.sy * pb[r.kz];
    const float cx = pc[r.kx] - r.sx * pc[r.kz], cy = pc[r.ky] - r.sy * pc[r.kz];
    float eu = cx * by - cy * bx;  // weight of a
    float ev = ax * cy - ay * cx;  // weight of b
    float ew = bx * ay - by * ax;  // weight of c
    // An edge function of exactly 0 means the ray passes through an edge's line as far as float can tell;
    // redo all three in double so the two triangles sharing that edge agree on which side the ray is.
    if (eu == 0.0f || ev == 0.0f || ew == 0.0f) {
        eu = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
        ev = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
        ew = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
    }
    // Both windings hit: mixed signs mean the point is outside.
    if ((eu < 0.0f || ev < 0.0f || ew < 0.0f) && (eu > 0.0f || ev > 0.0f || ew > 0.0f)) return false;
    const float det = eu + ev + ew;
    // det == 0: a degenerate triangle, or a ray in the triangle's plane (its projection is a segment).
    if (det == 0.0f || !std::isfinite(det)) return false;
    const float az = r.sz * pa[r.kz], bz = r.sz * pb[r.kz], cz = r.sz * pc[r.kz];
    const float depth = eu * az + ev * bz + ew * cz;
    const float inv = 1.0f / det;
    t = depth * inv;
    if (!(t >= tMin && t <= tMax) || !std::isfinite(t)) return false;  // written so NaN fails
    u = ev * inv;
    v = ew * inv;
    return true;
}

MeshHit finishHit(const PreparedRay& r, glm::vec3 a, glm::vec3 b, glm::vec3 c, std::uint32_t triangle,
                  float t, float u, float v) {
    MeshHit hit;
    hit.t = t;
    hit.triangle = triangle;
    hit.barycentric = {u, v};
    hit.position = (1.0f - u - v) * a + u * b + v * c;
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    // A hit triangle has a non-zero projected area, so n is zero only by underflow (edges near 1e-20).
    hit.normal = length > 0.0f && std::isfinite(length) ? n / length : -glm::normalize(r.direction);
    hit.frontFace = glm::dot(r.direction, hit.normal) < 0.0f;
    return hit;
}

// Slab test with Ize's padded exit. Returns the entry distance, or a value > limit for a miss.
inline float enterBox(const PreparedRay& r, glm::vec3 lo, glm::vec3 hi, float tMin, float limit) {
    const glm::vec3 t0 = (lo - r.origin) * r.invDirection;
    const glm::vec3 t1 = (hi - r.origin) * r.invDirection;
    const glm::vec3 tNear = glm::min(t0, t1);
    const glm::vec3 tFar = glm::max(t0, t1);
    const float enter = std::max(std::max(tNear.x, tNear.y), std::max(tNear.z, tMin));
    const float exit = std::min(std::min(tFar.x, tFar.y), tFar.z) * kExitPad;
    return enter <= exit && enter <= limit ? enter : std::numeric_limits<float>::infinity();
}

float pruneLimit(float best) {
    return best + std::abs(best) * kPruneSlack;
}

}  // namespace

std::optional<MeshHit> intersectTriangle(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c,
                                         std::uint32_t triangle, float tMin, float tMax) {
    if (!validRay(ray) || !(tMin <= tMax)) return std::nullopt;
    const PreparedRay r = prepare(ray);
    float t = 0, u = 0, v = 0;
    if (!hitTriangle(r, a, b, c, tMin, tMax, t, u, v)) return std::nullopt;
    return finishHit(r, a, b, c, triangle, t, u, v);
}

MeshBvh::MeshBvh(const Mesh& mesh) {
    if (mesh.topology) build(mesh.positions, mesh.topology->triangles, mesh.capTriangles);
}

MeshBvh::MeshBvh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
    build(positions, indices, {});
}

namespace {

// One triangle's box during the build. The boxes themselves are partitioned (not indices into them), so
// every pass over a node's range reads memory in order.
struct BuildRef {
    glm::vec3 lo;
    std::uint32_t number;  // the triangle's number
    glm::vec3 hi;
    float pad;
    [[nodiscard]] glm::vec3 centroid() const { return 0.5f * (lo + hi); }  // box centre: fine for SAH
};

struct Bin {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};
    std::uint32_t count = 0;
    void add(glm::vec3 l, glm::vec3 h, std::uint32_t n) {
        lo = glm::min(lo, l);
        hi = glm::max(hi, h);
        count += n;
    }
};

}  // namespace

void MeshBvh::build(std::span<const glm::vec3> positions, std::span<const std::uint32_t> first,
                    std::span<const std::uint32_t> second) {
    const std::size_t firstCount = first.size() / 3;
    const std::size_t total = std::min<std::size_t>(firstCount + second.size() / 3, UINT32_MAX);
    auto vertexIndices = [&](std::size_t tri) {
        const std::uint32_t* idx = tri < firstCount ? &first[3 * tri] : &second[3 * (tri - firstCount)];
        return std::array<std::uint32_t, 3>{idx[0], idx[1], idx[2]};
    };

    // Keep only triangles that can be hit. The refs carry the triangle number; the triangles' vertices
    // are copied once, in leaf order, at the end (one large allocation fewer: on this VM a build's cost
    // is as much first-touch page faults as arithmetic).
    std::vector<BuildRef> refs;
    refs.reserve(total);
    for (std::size_t tri = 0; tri < total; ++tri) {
        const auto idx = vertexIndices(tri);
        if (idx[0] >= positions.size() || idx[1] >= positions.size() || idx[2] >= positions.size()) continue;
        const glm::vec3 a = positions[idx[0]], b = positions[idx[1]], c = positions[idx[2]];
        // Two equal vertices make two edge functions exact negatives and the third zero, so det is exactly
        // 0 and the test can never hit: no point storing it.
        if (!finite(a) || !finite(b) || !finite(c) || a == b || b == c || a == c) continue;
        refs.push_back({glm::min(a, glm::min(b, c)), static_cast<std::uint32_t>(tri),
                        glm::max(a, glm::max(b, c)), 0.0f});
    }
    skipped_ = total - refs.size();
    if (refs.empty()) return;
    const std::size_t n = refs.size();

    nodes_.reserve(n);  // SAH leaves average 2 to 3 triangles: about 0.8 n nodes
    nodes_.emplace_back();
    // Explicit work list instead of recursion: (node, begin, end, depth). Children are allocated as an
    // adjacent pair so an inner node needs only the left child's index. Indices, not references: nodes_
    // grows while building.
    struct Task {
        std::uint32_t node, begin, end;
        std::size_t depth;
    };
    std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(n), 0}};
    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        const std::uint32_t count = task.end - task.begin;
        const auto begin = refs.begin() + task.begin, end = refs.begin() + task.end;
        Bin box, centroids;
        for (auto it = begin; it != end; ++it) {
            box.add(it->lo, it->hi, 1);
            const glm::vec3 c = it->centroid();
            centroids.add(c, c, 0);
        }
        nodes_[task.node].lo = box.lo;
        nodes_[task.node].hi = box.hi;
        auto makeLeaf = [&] {
            nodes_[task.node].first = task.begin;
            nodes_[task.node].count = count;
            depth_ = std::max(depth_, task.depth);
        };
        if (count <= kMinLeaf || task.depth >= kMaxDepth) {
            makeLeaf();
            continue;
        }

        const glm::vec3 clo = centroids.lo;
        const glm::vec3 extent = centroids.hi - clo;
        const int longest =
            extent.x >= extent.y ? (extent.x >= extent.z ? 0 : 2) : (extent.y >= extent.z ? 1 : 2);
        auto medianSplit = [&](int axis) {
            const std::uint32_t half = count / 2;
            std::nth_element(begin, begin + half, end, [axis](const BuildRef& x, const BuildRef& y) {
                return x.lo[axis] + x.hi[axis] < y.lo[axis] + y.hi[axis];
            });
            return task.begin + half;
        };
        std::uint32_t mid = 0;
        if (!(extent[longest] > 0.0f)) {
            // Every centroid in one point: no plane separates them. Split arbitrarily if too many to test.
            if (count <= kMaxLeaf) {
                makeLeaf();
                continue;
            }
            mid = task.begin + count / 2;
        } else if (task.depth >= kSahDepth) {
            mid = medianSplit(longest);
        } else {
            // Bin all three axes in one pass. An axis of zero (or denormal) extent gets scale 0, which
            // puts everything in bin 0 and so offers no split.
            glm::vec3 scale(0.0f);
            for (int axis = 0; axis < 3; ++axis) {
                const float s = static_cast<float>(kBins) / extent[axis];
                if (extent[axis] > 0.0f && std::isfinite(s)) scale[axis] = s;
            }
            std::array<std::array<Bin, kBins>, 3> bins{};
            for (auto it = begin; it != end; ++it) {
                const glm::ivec3 b =
                    glm::min(glm::ivec3(kBins - 1), glm::ivec3((it->centroid() - clo) * scale));
                bins[0][b.x].add(it->lo, it->hi, 1);
                bins[1][b.y].add(it->lo, it->hi, 1);
                bins[2][b.z].add(it->lo, it->hi, 1);
            }
            float bestCost = std::numeric_limits<float>::infinity();
            int bestAxis = -1, bestPlane = 0;
            for (int axis = 0; axis < 3; ++axis) {
                // Sweep from the right for the area x count right of each plane, then from the left.
                std::array<float, kBins> rightCost{};
                Bin acc;
                for (int b = kBins - 1; b > 0; --b) {
                    acc.add(bins[axis][b].lo, bins[axis][b].hi, bins[axis][b].count);
                    rightCost[b] =
                        acc.count ? halfArea(acc.lo, acc.hi) * static_cast<float>(acc.count) : 0.0f;
                }
                acc = Bin{};
                for (int plane = 1; plane < kBins; ++plane) {  // plane p: bins [0, p) left, [p, kBins) right
                    const Bin& b = bins[axis][plane - 1];
                    acc.add(b.lo, b.hi, b.count);
                    if (acc.count == 0 || acc.count == count) continue;
                    const float cost =
                        halfArea(acc.lo, acc.hi) * static_cast<float>(acc.count) + rightCost[plane];
                    if (cost < bestCost) {
                        bestCost = cost;
                        bestAxis = axis;
                        bestPlane = plane;
                    }
                }
            }
            const float area = halfArea(box.lo, box.hi);
            const float splitCost = area > 0.0f ? kTraversalCost + bestCost / area : 0.0f;
            if (bestAxis < 0) {
                mid = medianSplit(longest);
            } else if (splitCost >= static_cast<float>(count) && count <= kMaxLeaf) {
                makeLeaf();
                continue;
            } else {
                // The same bin computation as the costing, so the partition matches its counts exactly.
                const auto split = std::partition(begin, end, [&](const BuildRef& r) {
                    const glm::ivec3 b =
                        glm::min(glm::ivec3(kBins - 1), glm::ivec3((r.centroid() - clo) * scale));
                    return b[bestAxis] < bestPlane;
                });
                mid = static_cast<std::uint32_t>(split - refs.begin());
                // Cannot happen while the two bin computations agree; an empty child would read as an
                // inner node, so never risk it.
                if (mid == task.begin || mid == task.end) mid = medianSplit(bestAxis);
            }
        }
        const auto left = static_cast<std::uint32_t>(nodes_.size());
        nodes_[task.node].first = left;
        nodes_[task.node].count = 0;
        nodes_.resize(nodes_.size() + 2);
        tasks.push_back({left + 1, mid, task.end, task.depth + 1});
        tasks.push_back({left, task.begin, mid, task.depth + 1});
    }

    triangles_.resize(n);
    index_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto idx = vertexIndices(refs[i].number);
        triangles_[i] = {positions[idx[0]], positions[idx[1]], positions[idx[2]]};
        index_[i] = refs[i].number;
    }
}

std::optional<MeshHit> MeshBvh::raycast(const Ray& ray, float tMin, float tMax) const {
    if (nodes_.empty() || !validRay(ray) || !(tMin <= tMax)) return std::nullopt;
    const PreparedRay r = prepare(ray);
    float best = tMax, bestU = 0, bestV = 0;
    std::uint32_t bestSlot = 0;
    bool found = false;
    // Each stack entry carries the distance at which the ray enters its box, so a node is tested once
    // (when its parent pushes it) and skipped on pop if a nearer hit was found since. A stack of
    // kMaxDepth + 2 holds the deepest path: each level leaves at most one sibling behind.
    struct Pending {
        std::uint32_t node;
        float enter;
    };
    Pending stack[kMaxDepth + 2];
    std::uint32_t top = 0;
    const float rootEnter = enterBox(r, nodes_[0].lo, nodes_[0].hi, tMin, pruneLimit(best));
    if (rootEnter == std::numeric_limits<float>::infinity()) return std::nullopt;
    stack[top++] = {0, rootEnter};
    while (top > 0) {
        const Pending p = stack[--top];
        if (p.enter > pruneLimit(best)) continue;
        const Node& node = nodes_[p.node];
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Triangle& tri = triangles_[i];
                float t = 0, u = 0, v = 0;
                if (!hitTriangle(r, tri.a, tri.b, tri.c, tMin, best, t, u, v)) continue;
                if (!found || t < best || index_[i] < index_[bestSlot]) {  // t <= best: equal t, lower number
                    best = t;
                    bestU = u;
                    bestV = v;
                    bestSlot = i;
                    found = true;
                }
            }
            continue;
        }
        // Visit the nearer child first so `best` shrinks early and prunes the other.
        const std::uint32_t left = node.first, right = node.first + 1;
        const float limit = pruneLimit(best);
        const float dl = enterBox(r, nodes_[left].lo, nodes_[left].hi, tMin, limit);
        const float dr = enterBox(r, nodes_[right].lo, nodes_[right].hi, tMin, limit);
        constexpr float kMiss = std::numeric_limits<float>::infinity();
        if (dl != kMiss && dr != kMiss) {
            const bool leftFirst = dl <= dr;
            stack[top++] = leftFirst ? Pending{right, dr} : Pending{left, dl};
            stack[top++] = leftFirst ? Pending{left, dl} : Pending{right, dr};
        } else if (dl != kMiss) {
            stack[top++] = {left, dl};
        } else if (dr != kMiss) {
            stack[top++] = {right, dr};
        }
    }
    if (!found) return std::nullopt;
    const Triangle& tri = triangles_[bestSlot];
    return finishHit(r, tri.a, tri.b, tri.c, index_[bestSlot], best, bestU, bestV);
}

std::optional<MeshHit> MeshBvh::raycastBruteForce(const Ray& ray, float tMin, float tMax) const {
    if (triangles_.empty() || !validRay(ray) || !(tMin <= tMax)) return std::nullopt;
    const PreparedRay r = prepare(ray);
    float best = tMax, bestU = 0, bestV = 0;
    std::size_t bestSlot = 0;
    bool found = false;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
        const Triangle& tri = triangles_[i];
        float t = 0, u = 0, v = 0;
        if (!hitTriangle(r, tri.a, tri.b, tri.c, tMin, best, t, u, v)) continue;
        if (!found || t < best || index_[i] < index_[bestSlot]) {
            best = t;
            bestU = u;
            bestV = v;
            bestSlot = i;
            found = true;
        }
    }
    if (!found) return std::nullopt;
    const Triangle& tri = triangles_[bestSlot];
    return finishHit(r, tri.a, tri.b, tri.c, index_[bestSlot], best, bestU, bestV);
}

Bounds MeshBvh::bounds() const {
    Bounds b;
    if (nodes_.empty()) return b;
    b.lo = nodes_[0].lo;
    b.hi = nodes_[0].hi;
    b.empty = false;
    return b;
}

std::size_t MeshBvh::memoryBytes() const {
    return triangles_.capacity() * sizeof(Triangle) + index_.capacity() * sizeof(std::uint32_t) +
           nodes_.capacity() * sizeof(Node);
}

glm::vec3 smoothNormal(const Mesh& mesh, const MeshHit& hit) {
    const std::size_t quadTriangles = mesh.topology ? mesh.topology->triangles.size() / 3 : 0;
    const std::uint32_t* idx = nullptr;
    if (hit.triangle < quadTriangles) {
        idx = &mesh.topology->triangles[3 * std::size_t{hit.triangle}];
    } else if (const std::size_t cap = hit.triangle - quadTriangles; cap < mesh.capTriangles.size() / 3) {
        idx = &mesh.capTriangles[3 * cap];
    }
    if (!idx) return hit.normal;
    const std::size_t count = mesh.normals.size();
    if (idx[0] >= count || idx[1] >= count || idx[2] >= count) return hit.normal;
    const float u = hit.barycentric.x, v = hit.barycentric.y;
    const glm::vec3 n =
        (1.0f - u - v) * mesh.normals[idx[0]] + u * mesh.normals[idx[1]] + v * mesh.normals[idx[2]];
    const float length = glm::length(n);
    return length > 0.0f && std::isfinite(length) ? n / length : hit.normal;
}

}  // namespace sf
