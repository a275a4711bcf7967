// Catmull-Clark subdivision on OpenSubdiv's Far layer. See subdivide.hpp for what it computes; the
// comments here say how.
#include <sketchform/generate/params.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <list>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace sf {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

class SubdivisionPlan {
public:
    std::shared_ptr<const MeshTopology> base;
    int level = 0;
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::vector<std::uint32_t> baseVertex;    // welded base vertex w -> the grid corner holding it
    std::vector<std::uint32_t> baseUv;        // base face-varying value -> its corner, bit 31: the v = 1 seam
    std::vector<int> vertexOffset;            // where each level's vertices start in one buffer (level + 2)
    std::vector<int> uvOffset;                // likewise the face-varying values
    std::vector<std::uint32_t> cornerVertex;  // output corner -> last level's vertex
    std::vector<std::uint32_t> cornerUv;      // output corner -> last level's face-varying value
    std::shared_ptr<const MeshTopology> topology;
};

namespace {

constexpr std::uint32_t kSeamBit = 0x80000000u;
constexpr std::uint32_t kWindingBit = 0x40000000u;  // only while the plan is built: see buildPlan
constexpr std::uint32_t kCornerBits = kWindingBit - 1;

// OpenSubdiv's primvar interface: Clear() and AddWithWeight(), applied by its refiner's masks.
template <int N>
struct Primvar {
    float v[N];
    void Clear(void* = nullptr) {
        for (float& x : v) x = 0.0f;
    }
    void AddWithWeight(const Primvar& src, float weight) {
        for (int k = 0; k < N; ++k) v[k] += weight * src.v[k];
    }
};
using Point = Primvar<3>;
using TexCoord = Primvar<2>;

// The open ends of a ring topology: neither capped, nor a pole, nor wrapped round to the other end.
std::size_t boundaryEdges(const MeshTopology& t) {
    if (t.wrap) return 0;
    const std::size_t n = t.pointsPerRing;
    return (t.capStart || t.poleStart ? 0 : n) + (t.capEnd || t.poleEnd ? 0 : n);
}

std::size_t capCorners(const MeshTopology& t) {
    return t.capStartLoop.size() + t.capEndLoop.size();
}

}  // namespace

Result<void> validateSubdivisionLevel(long long level, const char* field) {
    if (level < 0 || level > kMaxSubdivisionLevel) {
        return fail(field, " must be a whole number from 0 to ", kMaxSubdivisionLevel, " (it is ", level,
                    ")");
    }
    return {};
}

std::size_t subdividedVertexCount(const MeshTopology& t, int level) {
    // Catmull-Clark adds a vertex per face and per edge: V' = V + E + F. Every face of size s becomes s
    // quads, so F' = S (the sum of face sizes), S' = 4 F', and each edge splits in two while each face
    // adds one edge per side: E' = 2 E + S. E itself: every inside edge has two face sides, a boundary
    // edge one, so E = (S + B) / 2. In double: a huge ring count must saturate, not wrap.
    double v = static_cast<double>(t.weldedVertexCount());
    double f = static_cast<double>(t.faceCount());
    double s = 4.0 * static_cast<double>(t.quadCount()) + 3.0 * static_cast<double>(t.fanCount()) +
               static_cast<double>(capCorners(t));
    double e = (s + static_cast<double>(boundaryEdges(t))) / 2.0;
    for (int l = 0; l < level; ++l) {
        v += e + f;
        e = 2.0 * e + s;
        f = s;
        s = 4.0 * f;
    }
    return v >= 1e18 ? static_cast<std::size_t>(1e18) : static_cast<std::size_t>(v);
}

namespace {

// Blender's measure of a face's UV winding (twice its signed area, summed as its cross_poly_v2 does).
float uvWinding(const std::vector<glm::vec2>& uvs) {
    float cross = 0.0f;
    glm::vec2 prev = uvs.back();
    for (const glm::vec2 curr : uvs) {
        cross += (prev.x - curr.x) * (curr.y + prev.y);
        prev = curr;
    }
    return cross;
}

Result<std::shared_ptr<SubdivisionPlan>> buildPlan(const std::shared_ptr<const MeshTopology>& topology,
                                                   int level) {
    const MeshTopology& t = *topology;
    const std::uint32_t n = t.pointsPerRing;
    const std::size_t count = static_cast<std::size_t>(t.rings) * n;
    auto plan = std::make_shared<SubdivisionPlan>();
    plan->base = topology;
    plan->level = level;

    // Welded vertices, numbered in grid order (as the OBJ export numbers them).
    std::vector<int> welded(count, -1);
    for (std::size_t k = 0; k < count; ++k) {
        if (t.weld(static_cast<std::uint32_t>(k)) != k) continue;
        welded[k] = static_cast<int>(plan->baseVertex.size());
        plan->baseVertex.push_back(static_cast<std::uint32_t>(k));
    }
    // Face-varying UVs, one value per distinct (corner, seam, winding): the faces that close a ring
    // (from point n - 1 back to 0) take v = 1 at their point-0 corners, as the OBJ export's extra column
    // does. And as Blender joins the corners of a vertex into one UV value only where their faces' UVs
    // wind the same way, so does this: a cap, whose UVs (one ring's) enclose no area, is its own UV
    // island, not smoothed into the side's. The winding is that of the generators' UVs (geometry/
    // mesh.hpp: u grows with the ring, v with the point), whose order, and so sign, only the topology
    // decides: the grid's own (ring / (rings - 1), point / n) stand in for them.
    std::unordered_map<std::uint32_t, int> uvIndex;
    std::vector<int> sizes, vertices, uvs;
    std::vector<glm::vec2> faceUvs;
    auto addFace = [&](const std::uint32_t* corners, std::size_t size, bool seamable) {
        bool hasLast = false, hasFirst = false;
        for (std::size_t c = 0; c < size; ++c) {
            hasLast = hasLast || corners[c] % n == n - 1;
            hasFirst = hasFirst || corners[c] % n == 0;
        }
        const bool seam = seamable && hasLast && hasFirst;
        faceUvs.clear();
        for (std::size_t c = 0; c < size; ++c) {
            const std::uint32_t ring = corners[c] / n;
            const glm::vec2 uv(static_cast<float>(ring) / static_cast<float>(t.rings - 1),
                               static_cast<float>(corners[c] % n) / static_cast<float>(n));
            faceUvs.push_back(seam && corners[c] % n == 0 ? glm::vec2(uv.x, 1.0f) : uv);
        }
        const std::uint32_t winding = uvWinding(faceUvs) < 0.0f ? kWindingBit : 0u;
        sizes.push_back(static_cast<int>(size));
        for (std::size_t c = 0; c < size; ++c) {
            const std::uint32_t corner = corners[c];
            vertices.push_back(welded[t.weld(corner)]);
            const std::uint32_t key = corner | winding | (seam && corner % n == 0 ? kSeamBit : 0u);
            auto [it, added] = uvIndex.try_emplace(key, static_cast<int>(plan->baseUv.size()));
            if (added) plan->baseUv.push_back(key & ~kWindingBit);
            uvs.push_back(it->second);
        }
    };
    for (std::size_t q = 0; q < t.quads.size(); q += 4) addFace(&t.quads[q], 4, true);
    for (std::size_t f = 0; f < t.fans.size(); f += 3) addFace(&t.fans[f], 3, true);
    for (const std::vector<std::uint32_t>* loop : {&t.capStartLoop, &t.capEndLoop}) {
        if (!loop->empty()) addFace(loop->data(), loop->size(), false);
    }

    Far::TopologyDescriptor descriptor;
    descriptor.numVertices = static_cast<int>(plan->baseVertex.size());
    descriptor.numFaces = static_cast<int>(sizes.size());
    descriptor.numVertsPerFace = sizes.data();
    descriptor.vertIndicesPerFace = vertices.data();
    Far::TopologyDescriptor::FVarChannel channel;
    channel.numValues = static_cast<int>(plan->baseUv.size());
    channel.valueIndices = uvs.data();
    descriptor.numFVarChannels = 1;
    descriptor.fvarChannels = &channel;

    // Blender 3.4's defaults (see subdivide.hpp).
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    options.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_BOUNDARIES);
    plan->refiner.reset(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
        descriptor,
        Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(Sdc::SCHEME_CATMARK, options)));
    if (!plan->refiner) return fail("OpenSubdiv could not build the subdivision of this mesh");
    Far::TopologyRefiner::UniformOptions refine(level);
    refine.fullTopologyInLastLevel = true;  // the limit needs the last level's neighbourhoods
    plan->refiner->RefineUniform(refine);

    plan->vertexOffset.assign(1, 0);
    plan->uvOffset.assign(1, 0);
    for (int l = 0; l <= level; ++l) {
        const Far::TopologyLevel& lv = plan->refiner->GetLevel(l);
        plan->vertexOffset.push_back(plan->vertexOffset.back() + lv.GetNumVertices());
        plan->uvOffset.push_back(plan->uvOffset.back() + lv.GetNumFVarValues(0));
    }

    // Output corners: one per distinct (vertex, UV value) of the last level's face corners.
    const Far::TopologyLevel& last = plan->refiner->GetLevel(level);
    auto out = std::make_shared<MeshTopology>();
    std::unordered_map<std::uint64_t, std::uint32_t> cornerOf;
    std::vector<std::int64_t> firstCorner(static_cast<std::size_t>(last.GetNumVertices()), -1);
    out->quads.reserve(static_cast<std::size_t>(last.GetNumFaces()) * 4);
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        const Far::ConstIndexArray fv = last.GetFaceVertices(f);
        const Far::ConstIndexArray fu = last.GetFaceFVarValues(f, 0);
        if (fv.size() != 4) return fail("OpenSubdiv made a face of ", fv.size(), " sides at level ", level);
        for (int c = 0; c < 4; ++c) {
            const auto v = static_cast<std::uint32_t>(fv[c]);
            const auto u = static_cast<std::uint32_t>(fu[c]);
            const std::uint64_t key = (static_cast<std::uint64_t>(v) << 32) | u;
            auto [it, added] =
                cornerOf.try_emplace(key, static_cast<std::uint32_t>(plan->cornerVertex.size()));
            if (added) {
                plan->cornerVertex.push_back(v);
                plan->cornerUv.push_back(u);
                if (firstCorner[v] < 0) firstCorner[v] = it->second;
                out->welds.push_back(static_cast<std::uint32_t>(firstCorner[v]));
            }
            out->quads.push_back(it->second);
        }
    }
    out->weldedVertices = static_cast<std::size_t>(last.GetNumVertices());
    // The base's ends, so that what is closed or open stays known (geometry/mesh.hpp).
    out->capStart = t.capStart;
    out->capEnd = t.capEnd;
    out->poleStart = t.poleStart;
    out->poleEnd = t.poleEnd;
    out->wrap = t.wrap;
    out->closed = t.closed;
    out->triangles.reserve(out->quads.size() / 4 * 6);
    for (std::size_t q = 0; q < out->quads.size(); q += 4) {
        const std::uint32_t* c = &out->quads[q];
        for (const int k : {0, 1, 2, 0, 2, 3}) out->triangles.push_back(c[k]);
    }
    plan->topology = std::move(out);
    return plan;
}

// Like generate/topology.cpp's cache: a few plans serve an animated scene, a miss costs a rebuild.
constexpr std::size_t kCacheCapacity = 32;
struct CacheEntry {
    const MeshTopology* topology;  // kept alive by the plan's `base`
    int level;
    std::shared_ptr<const SubdivisionPlan> plan;
};
std::mutex cacheMutex;
std::list<CacheEntry> cache;  // most recently used first

}  // namespace

Result<std::shared_ptr<const SubdivisionPlan>> subdivisionPlan(
    const std::shared_ptr<const MeshTopology>& topology, int level) {
    if (Result<void> ok = validateSubdivisionLevel(level, "subdivision level"); !ok) return ok.error();
    if (level == 0) return fail("subdivision level 0 has no plan: the mesh is its own subdivision");
    if (!topology || topology->rings < 2 || topology->pointsPerRing < 3 || !topology->welds.empty()) {
        return fail("only a generated ring mesh can be subdivided");
    }
    const std::size_t vertices = subdividedVertexCount(*topology, level);
    if (vertices > kMaxVerticesPerComponent) {
        return fail("subdivision level ", level, " would make ", vertices, " vertices, more than the ",
                    kMaxVerticesPerComponent,
                    " a component may have: lower the level, the points per ring or "
                    "the number of rings");
    }
    {
        std::lock_guard lock(cacheMutex);
        for (auto it = cache.begin(); it != cache.end(); ++it) {
            if (it->topology == topology.get() && it->level == level) {
                cache.splice(cache.begin(), cache, it);
                return it->plan;
            }
        }
    }
    // Built outside the lock, as topologies are: refinement takes milliseconds.
    Result<std::shared_ptr<SubdivisionPlan>> built = buildPlan(topology, level);
    if (!built) return built.error();
    std::lock_guard lock(cacheMutex);
    for (const CacheEntry& e : cache) {
        if (e.topology == topology.get() && e.level == level) return e.plan;
    }
    cache.push_front({topology.get(), level, *built});
    if (cache.size() > kCacheCapacity) cache.pop_back();
    return std::shared_ptr<const SubdivisionPlan>(*built);
}

const std::shared_ptr<const MeshTopology>& subdividedTopology(const SubdivisionPlan& plan) {
    return plan.topology;
}

const MeshTopology* subdivisionBase(const SubdivisionPlan& plan) {
    return plan.base.get();
}

int subdivisionLevel(const SubdivisionPlan& plan) {
    return plan.level;
}

Result<void> subdivide(const SubdivisionPlan& plan, const Mesh& base, Mesh& out,
                       std::vector<glm::vec2>* uvMemo) {
    const MeshTopology& t = *plan.base;
    const std::size_t count = static_cast<std::size_t>(t.rings) * t.pointsPerRing;
    if (base.topology.get() != plan.base.get() || base.positions.size() != count ||
        base.uvs.size() != count) {
        return fail("the mesh to subdivide is not the one its subdivision was planned for");
    }
    const int level = plan.level;
    const Far::PrimvarRefiner refiner(*plan.refiner);
    // Every level's vertices in one buffer (and the UVs in another), so that each level reads the one
    // before; scratch per thread, since the Evaluator subdivides components in parallel.
    thread_local std::vector<Point> points, tangentU, tangentV, limit;
    thread_local std::vector<TexCoord> texCoords, limitUv;
    const std::size_t corners = plan.cornerVertex.size();
    // The UVs are a function of the base UVs alone: the same base UVs as last time keep out's.
    const bool uvsKept =
        uvMemo && out.topology == plan.topology && out.uvs.size() == corners && *uvMemo == base.uvs;
    points.resize(static_cast<std::size_t>(plan.vertexOffset.back()));
    for (std::size_t w = 0; w < plan.baseVertex.size(); ++w) {
        const glm::vec3 p = base.positions[plan.baseVertex[w]];
        points[w] = Point{{p.x, p.y, p.z}};
    }
    for (int l = 1; l <= level; ++l) {
        Point* src = points.data() + plan.vertexOffset[l - 1];
        Point* dst = points.data() + plan.vertexOffset[l];
        refiner.Interpolate(l, src, dst);
    }
    if (!uvsKept) {
        texCoords.resize(static_cast<std::size_t>(plan.uvOffset.back()));
        for (std::size_t k = 0; k < plan.baseUv.size(); ++k) {
            const std::uint32_t key = plan.baseUv[k];
            const glm::vec2 uv = base.uvs[key & kCornerBits];
            texCoords[k] = TexCoord{{uv.x, (key & kSeamBit) != 0 ? 1.0f : uv.y}};
        }
        for (int l = 1; l <= level; ++l) {
            TexCoord* srcUv = texCoords.data() + plan.uvOffset[l - 1];
            TexCoord* dstUv = texCoords.data() + plan.uvOffset[l];
            refiner.InterpolateFaceVarying(l, srcUv, dstUv, 0);
        }
    }
    const std::size_t lastVertices =
        static_cast<std::size_t>(plan.vertexOffset[level + 1] - plan.vertexOffset[level]);
    const std::size_t lastUvs = static_cast<std::size_t>(plan.uvOffset[level + 1] - plan.uvOffset[level]);
    limit.resize(lastVertices);
    tangentU.resize(lastVertices);
    tangentV.resize(lastVertices);
    Point* lastLevel = points.data() + plan.vertexOffset[level];
    Point* limitPtr = limit.data();
    Point* duPtr = tangentU.data();
    Point* dvPtr = tangentV.data();
    refiner.Limit(lastLevel, limitPtr, duPtr, dvPtr);
    if (!uvsKept) {
        limitUv.resize(lastUvs);
        TexCoord* lastUv = texCoords.data() + plan.uvOffset[level];
        TexCoord* limitUvPtr = limitUv.data();
        refiner.LimitFaceVarying(lastUv, limitUvPtr, 0);
        out.uvs.resize(corners);
        for (std::size_t c = 0; c < corners; ++c) {
            const TexCoord& uv = limitUv[plan.cornerUv[c]];
            out.uvs[c] = glm::vec2(uv.v[0], uv.v[1]);
        }
        if (uvMemo) *uvMemo = base.uvs;
    }

    out.positions.resize(corners);
    out.normals.resize(corners);
    out.capTriangles.clear();
    out.topology = plan.topology;
    bool degenerate = false;
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t v = plan.cornerVertex[c];
        const Point& p = limit[v];
        out.positions[c] = glm::vec3(p.v[0], p.v[1], p.v[2]);
        const glm::vec3 du(tangentU[v].v[0], tangentU[v].v[1], tangentU[v].v[2]);
        const glm::vec3 dv(tangentV[v].v[0], tangentV[v].v[1], tangentV[v].v[2]);
        const glm::vec3 n = glm::cross(du, dv);
        const float length = glm::length(n);
        const bool usable = length > 0.0f && std::isfinite(length);
        degenerate = degenerate || !usable;
        out.normals[c] = usable ? n / length : glm::vec3(0.0f);
    }
    if (degenerate) {
        // Where the limit tangents are parallel (a surface pinched to a point or line), the normal is the
        // area-weighted mean of the quads around the vertex, as a mesh's smooth normal would be.
        std::vector<glm::vec3> sum(lastVertices, glm::vec3(0.0f));
        const std::vector<std::uint32_t>& quads = plan.topology->quads;
        for (std::size_t q = 0; q < quads.size(); q += 4) {
            const glm::vec3 a = out.positions[quads[q]], b = out.positions[quads[q + 1]];
            const glm::vec3 c = out.positions[quads[q + 2]], d = out.positions[quads[q + 3]];
            const glm::vec3 area = glm::cross(c - a, d - b);
            for (int k = 0; k < 4; ++k) sum[plan.cornerVertex[quads[q + k]]] += area;
        }
        for (std::size_t c = 0; c < corners; ++c) {
            if (out.normals[c] != glm::vec3(0.0f)) continue;
            const glm::vec3 s = sum[plan.cornerVertex[c]];
            const float length = glm::length(s);
            out.normals[c] = length > 0.0f ? s / length : glm::vec3(0.0f, 0.0f, 1.0f);
        }
    }
    return {};
}

Result<void> subdivide(const Mesh& base, int level, Mesh& out) {
    if (Result<void> ok = validateSubdivisionLevel(level, "subdivision level"); !ok) return ok;
    if (level == 0) {
        out = base;
        return {};
    }
    Result<std::shared_ptr<const SubdivisionPlan>> plan = subdivisionPlan(base.topology, level);
    if (!plan) return plan.error();
    return subdivide(**plan, base, out, nullptr);
}

}  // namespace sf
