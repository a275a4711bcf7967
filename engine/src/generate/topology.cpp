#include <sketchform/generate/topology.hpp>

#include <algorithm>
#include <list>
#include <mutex>

namespace sf {

std::shared_ptr<const MeshTopology> buildTopology(const TopologyKey& key) {
    auto t = std::make_shared<MeshTopology>();
    const std::uint32_t rings = key.rings;
    const std::uint32_t n = key.pointsPerRing;
    t->rings = rings;
    t->pointsPerRing = n;
    t->wrap = key.wrap;
    t->poleStart = key.poleStart && !key.wrap;
    t->poleEnd = key.poleEnd && !key.wrap && (rings >= 3 || !t->poleStart);
    t->capStart = key.capStart && !t->poleStart && !key.wrap;
    t->capEnd = key.capEnd && !t->poleEnd && !key.wrap;
    t->closed = t->wrap || ((t->capStart || t->poleStart) && (t->capEnd || t->poleEnd));
    // Band i joins ring i to ring i + 1; a band beside a pole is a fan of triangles, the others quads.
    const std::uint32_t bands = rings - 1;
    const std::uint32_t fanBands = (t->poleStart ? 1u : 0u) + (t->poleEnd ? 1u : 0u);
    const std::size_t quadCount = static_cast<std::size_t>(bands - fanBands) * n;
    const std::size_t fanCount = static_cast<std::size_t>(fanBands) * n;
    t->quads.resize(quadCount * 4);
    t->fans.reserve(fanCount * 3);
    t->triangles.resize(quadCount * 6);
    t->triangles.reserve(quadCount * 6 + fanCount * 3);
    std::uint32_t* q = t->quads.data();
    std::uint32_t* tri = t->triangles.data();
    for (std::uint32_t i = 0; i < bands; ++i) {
        const bool startFan = t->poleStart && i == 0;
        const bool endFan = t->poleEnd && i + 1 == bands;
        for (std::uint32_t j = 0; j < n; ++j) {
            const std::uint32_t jn = j + 1 == n ? 0 : j + 1;
            const std::uint32_t a = i * n + j, b = (i + 1) * n + j, c = (i + 1) * n + jn, d = i * n + jn;
            // Counter-clockwise from outside; the per-ring pass decided which way round that is.
            const std::uint32_t v1 = key.flipWinding ? d : b;
            const std::uint32_t v3 = key.flipWinding ? b : d;
            if (startFan || endFan) {
                // The quad less its second pole corner (d at a start pole, c at an end pole): a triangle
                // wound like the quad, whose pole corner is point j of the pole ring.
                const std::uint32_t drop = startFan ? d : c;
                for (const std::uint32_t k : {a, v1, c, v3}) {
                    if (k != drop) t->fans.push_back(k);
                }
                continue;
            }
            q[0] = a, q[1] = v1, q[2] = c, q[3] = v3;
            tri[0] = a, tri[1] = v1, tri[2] = c, tri[3] = a, tri[4] = c, tri[5] = v3;
            q += 4;
            tri += 6;
        }
    }
    t->triangles.insert(t->triangles.end(), t->fans.begin(), t->fans.end());
    // A cap must run each boundary edge opposite to the quad beside it, which fixes its direction: the
    // first ring's quads use edge (0, j+1) -> (0, j) when not flipped, so the start cap ascends in j;
    // the last ring's use (R-1, j) -> (R-1, j+1), so the end cap descends.
    auto loop = [n](std::uint32_t ring, bool ascending) {
        std::vector<std::uint32_t> l(n);
        for (std::uint32_t j = 0; j < n; ++j) l[j] = ring * n + (ascending ? j : (n - j) % n);
        return l;
    };
    if (t->capStart) t->capStartLoop = loop(0, !key.flipWinding);
    if (t->capEnd) t->capEndLoop = loop(rings - 1, key.flipWinding);
    return t;
}

namespace {

// A handful of shapes is enough: an animated scene reuses the few (rings, points) pairs its
// components have, and a key miss only costs a rebuild.
constexpr std::size_t kCacheCapacity = 64;

struct Entry {
    TopologyKey key;
    std::shared_ptr<const MeshTopology> topology;
};

std::mutex cacheMutex;
std::list<Entry> cache;  // most recently used first

}  // namespace

std::shared_ptr<const MeshTopology> sharedTopology(const TopologyKey& key) {
    {
        std::lock_guard lock(cacheMutex);
        for (auto it = cache.begin(); it != cache.end(); ++it) {
            if (it->key == key) {
                cache.splice(cache.begin(), cache, it);
                return it->topology;
            }
        }
    }
    // Built outside the lock: a large topology takes milliseconds and other threads may want others.
    std::shared_ptr<const MeshTopology> built = buildTopology(key);
    std::lock_guard lock(cacheMutex);
    for (const Entry& e : cache) {
        if (e.key == key) return e.topology;  // another thread built it meanwhile
    }
    cache.push_front({key, built});
    if (cache.size() > kCacheCapacity) cache.pop_back();
    return built;
}

}  // namespace sf
