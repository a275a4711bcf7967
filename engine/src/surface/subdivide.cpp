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
#include <new>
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

    // The fast path (see "Evaluation" below). The regular grid: rows of the finest level's ring
    // parameter (in units of 1 / scale of a base band) that lie in a regular band, each with its band
    // and fraction, and the base rings their B-spline reads.
    struct GridRow {
        std::uint32_t band = 0;  // the base band (ring i to i + 1) whose patch the row lies in
        float fraction = 0.0f;   // 0..1 across it
    };
    std::uint32_t n = 0;            // points per ring
    std::uint32_t scale = 1;        // 2^level: sub-columns per base point, sub-rows per band
    std::uint32_t periodRings = 0;  // wrap: the rings before the repeated one; else 0
    float normalSign = 1.0f;        // outward is sign * (d/dring x d/dpoint)
    std::vector<GridRow> rows;
    std::vector<std::uint32_t> controlRings;  // the base rings the rows read, ascending
    // Output corner -> where its position and normal come from: >= 0, the grid (row slot * n * scale +
    // column); < 0, ~k for the k-th irregular vertex.
    std::vector<std::int32_t> cornerSource;
    // The irregular vertices (near poles, caps, open ends, and any grid too small to be regular), by
    // recorded stencils: per level 1..L, the vertices to compute and their weights over the level
    // before (CSR); then each irregular vertex's limit position and tangents over the last level.
    struct Sparse {
        std::vector<std::uint32_t> vertices, start, source;
        std::vector<float> weight;
    };
    std::vector<Sparse> levels;  // [l - 1] makes level l
    Sparse limit;                // vertices: last-level indices; weight: 3 per source (position, du, dv)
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

// Recording OpenSubdiv's masks once, at planning (the way its own StencilTableFactory does): a source
// is its index, a destination collects (index, weight) terms. A destination may add another
// destination of the same level (an edge point adds face points): its terms, scaled.
struct Tag {
    std::uint32_t index;
};
struct Tags {
    Tag operator[](int i) const { return Tag{static_cast<std::uint32_t>(i)}; }
};
struct Collector {
    std::vector<std::pair<std::uint32_t, float>> terms;
    void Clear(void* = nullptr) { terms.clear(); }
    void AddWithWeight(const Tag& src, float weight) { terms.emplace_back(src.index, weight); }
    void AddWithWeight(const Collector& src, float weight) {
        for (const auto& [index, w] : src.terms) terms.emplace_back(index, w * weight);
    }
    // One term per source, summed, in source order.
    void merge() {
        std::sort(terms.begin(), terms.end());
        std::size_t out = 0;
        for (std::size_t k = 0; k < terms.size(); ++k) {
            if (out > 0 && terms[out - 1].first == terms[k].first) {
                terms[out - 1].second += terms[k].second;
            } else {
                terms[out++] = terms[k];
            }
        }
        terms.resize(out);
    }
};

// Where PrimvarRefiner writes a level's (or the limit's) masks: the kept vertices' own collectors, and
// one shared scratch for the rest (each mask is cleared before it is written, and only a face point
// is ever read back, which is always kept).
struct Targets {
    const std::vector<std::int32_t>* slot;  // vertex -> index in `kept`, or -1
    std::vector<Collector>* kept;
    Collector* sink;
    Collector& operator[](int i) const {
        const std::int32_t k = (*slot)[static_cast<std::size_t>(i)];
        return k >= 0 ? (*kept)[static_cast<std::size_t>(k)] : *sink;
    }
};

// Grid coordinates of a refined vertex in units of 1 / scale of a base band (ring) and point, or none
// (a pole, a cap's middle and everything refined from them).
struct GridPoint {
    std::int64_t ring = 0, point = 0;
    bool valid = false;
};

// The regular grid and the irregular vertices' stencils (see "Evaluation").
void planFastPath(SubdivisionPlan& plan) {
    const MeshTopology& t = *plan.base;
    const int level = plan.level;
    const std::uint32_t n = t.pointsPerRing, R = t.rings;
    const std::uint32_t S = 1u << level;
    plan.n = n;
    plan.scale = S;
    plan.periodRings = t.wrap ? R - 1 : 0;
    // Quads are (ring i point j, the next ring's or the next point's, ...): CCW from outside, so the
    // outward normal is d/dring x d/dpoint unless the second corner is the next point (flipped).
    plan.normalSign = !t.quads.empty() && t.quads[1] != t.quads[0] + n ? -1.0f : 1.0f;
    const std::int64_t pointPeriod = static_cast<std::int64_t>(n) * S;
    const std::int64_t ringPeriod = static_cast<std::int64_t>(plan.periodRings) * S;

    // A band's patch is the bicubic B-spline of its 4 x 4 control points when its own corners are
    // inner vertices of the grid (valence 4) and the bands beside it are quads: Catmull-Clark's limit
    // in a regular region. Too small a grid has none.
    const std::uint32_t bands = R - 1;
    auto quadBand = [&](std::int64_t b) {
        if (t.wrap) return true;
        if (b < 0 || b >= static_cast<std::int64_t>(bands)) return false;
        return !(b == 0 && t.poleStart) && !(b + 1 == bands && t.poleEnd);
    };
    const bool gridUsable = n >= 4 && (t.wrap ? bands >= 4 : R >= 4);
    auto regularBand = [&](std::int64_t b) {
        if (!gridUsable) return false;
        if (t.wrap) return true;
        return b >= 1 && b + 2 <= static_cast<std::int64_t>(R) - 1 && quadBand(b - 1) && quadBand(b) &&
               quadBand(b + 1);
    };

    // Grid coordinates through the levels, from each child's parent face, edge or vertex.
    const auto wrapPoint = [&](std::int64_t p) { return ((p % pointPeriod) + pointPeriod) % pointPeriod; };
    const auto wrapRing = [&](std::int64_t r) {
        return ringPeriod > 0 ? ((r % ringPeriod) + ringPeriod) % ringPeriod : r;
    };
    // `b` moved to within half a period of `a`, so that an average does not straddle the seam.
    const auto near = [](std::int64_t a, std::int64_t b, std::int64_t period) {
        if (period <= 0) return b;
        while (b - a > period / 2) b -= period;
        while (a - b > period / 2) b += period;
        return b;
    };
    std::vector<GridPoint> coords(plan.baseVertex.size());
    for (std::size_t w = 0; w < plan.baseVertex.size(); ++w) {
        const std::uint32_t k = plan.baseVertex[w], ring = k / n;
        const bool pole = (t.poleStart && ring == 0) || (t.poleEnd && ring + 1 == R);
        coords[w] = {static_cast<std::int64_t>(ring) * S, static_cast<std::int64_t>(k % n) * S, !pole};
    }
    for (int l = 1; l <= level; ++l) {
        const Far::TopologyLevel& parent = plan.refiner->GetLevel(l - 1);
        std::vector<GridPoint> next(static_cast<std::size_t>(plan.refiner->GetLevel(l).GetNumVertices()));
        for (int f = 0; f < parent.GetNumFaces(); ++f) {
            const Far::ConstIndexArray fv = parent.GetFaceVertices(f);
            GridPoint g;
            g.valid = fv.size() == 4;
            std::int64_t sumRing = 0, sumPoint = 0;
            const GridPoint first = coords[static_cast<std::size_t>(fv[0])];
            for (int c = 0; c < fv.size() && g.valid; ++c) {
                const GridPoint p = coords[static_cast<std::size_t>(fv[c])];
                g.valid = p.valid;
                sumRing += near(first.ring, p.ring, ringPeriod);
                sumPoint += near(first.point, p.point, pointPeriod);
            }
            if (g.valid) g = {wrapRing(sumRing / 4), wrapPoint(sumPoint / 4), true};
            next[static_cast<std::size_t>(parent.GetFaceChildVertex(f))] = g;
        }
        for (int e = 0; e < parent.GetNumEdges(); ++e) {
            const Far::ConstIndexArray ev = parent.GetEdgeVertices(e);
            const GridPoint a = coords[static_cast<std::size_t>(ev[0])],
                            b = coords[static_cast<std::size_t>(ev[1])];
            GridPoint g;
            if (a.valid && b.valid) {
                g = {wrapRing((a.ring + near(a.ring, b.ring, ringPeriod)) / 2),
                     wrapPoint((a.point + near(a.point, b.point, pointPeriod)) / 2), true};
            }
            next[static_cast<std::size_t>(parent.GetEdgeChildVertex(e))] = g;
        }
        for (int v = 0; v < parent.GetNumVertices(); ++v) {
            next[static_cast<std::size_t>(parent.GetVertexChildVertex(v))] =
                coords[static_cast<std::size_t>(v)];
        }
        coords = std::move(next);
    }

    // Rows: each finest ring parameter in a regular band (a row on a band's edge belongs to either).
    const std::int64_t rowCount = t.wrap ? ringPeriod : static_cast<std::int64_t>(bands) * S + 1;
    std::vector<std::int32_t> rowSlot(static_cast<std::size_t>(rowCount), -1);
    for (std::int64_t r = 0; r < rowCount; ++r) {
        std::int64_t band = r / S, within = r % S;
        if (!regularBand(band) && within == 0 && regularBand(band - 1)) band -= 1, within = S;
        if (!regularBand(band)) continue;
        rowSlot[static_cast<std::size_t>(r)] = static_cast<std::int32_t>(plan.rows.size());
        plan.rows.push_back(
            {static_cast<std::uint32_t>(band), static_cast<float>(within) / static_cast<float>(S)});
    }
    std::vector<bool> control(R, false);
    for (const SubdivisionPlan::GridRow& row : plan.rows) {
        for (std::int64_t k = -1; k <= 2; ++k) {
            const std::int64_t ring = static_cast<std::int64_t>(row.band) + k;
            control[static_cast<std::size_t>(t.wrap ? wrapRing(ring * S) / S : ring)] = true;
        }
    }
    for (std::uint32_t ring = 0; ring < R; ++ring) {
        if (control[ring]) plan.controlRings.push_back(ring);
    }

    // Every last-level vertex: on the grid, or irregular.
    const std::size_t lastCount = coords.size();
    std::vector<std::int32_t> source(lastCount, 0);
    std::vector<std::uint32_t> irregular;
    for (std::size_t v = 0; v < lastCount; ++v) {
        const GridPoint g = coords[v];
        const std::int32_t slot =
            g.valid && g.ring >= 0 && g.ring < rowCount ? rowSlot[static_cast<std::size_t>(g.ring)] : -1;
        if (slot >= 0) {
            source[v] = static_cast<std::int32_t>(static_cast<std::int64_t>(slot) * pointPeriod + g.point);
        } else {
            source[v] = ~static_cast<std::int32_t>(irregular.size());
            irregular.push_back(static_cast<std::uint32_t>(v));
        }
    }
    plan.cornerSource.resize(plan.cornerVertex.size());
    for (std::size_t c = 0; c < plan.cornerVertex.size(); ++c)
        plan.cornerSource[c] = source[plan.cornerVertex[c]];

    // The irregular vertices' stencils: OpenSubdiv's masks recorded from the last level down, each
    // level's kept only for the vertices the level above (or the irregular limits) read, and for the
    // face points (an edge or vertex point adds its neighbouring face points' masks). Every other
    // vertex's mask goes to one scratch collector, cleared for each: memory follows the irregular
    // part, not the whole surface.
    const Far::PrimvarRefiner refiner(*plan.refiner);
    const Tags tags;
    Collector sink;
    // The limit of each irregular vertex, the union of its three masks' sources, three weights each.
    {
        std::vector<std::int32_t> slot(lastCount, -1);
        for (std::size_t k = 0; k < irregular.size(); ++k) slot[irregular[k]] = static_cast<std::int32_t>(k);
        std::vector<Collector> position(irregular.size()), du(irregular.size()), dv(irregular.size());
        Targets p{&slot, &position, &sink}, a{&slot, &du, &sink}, b{&slot, &dv, &sink};
        refiner.Limit(tags, p, a, b);
        SubdivisionPlan::Sparse& lim = plan.limit;
        lim.start.push_back(0);
        std::vector<std::uint32_t> sources;
        for (std::size_t k = 0; k < irregular.size(); ++k) {
            Collector* parts[3] = {&position[k], &du[k], &dv[k]};
            sources.clear();
            for (Collector* part : parts) {
                part->merge();
                for (const auto& term : part->terms) sources.push_back(term.first);
            }
            std::sort(sources.begin(), sources.end());
            sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
            lim.vertices.push_back(irregular[k]);
            for (const std::uint32_t src : sources) {
                lim.source.push_back(src);
                for (Collector* part : parts) {
                    const auto it = std::lower_bound(part->terms.begin(), part->terms.end(),
                                                     std::pair<std::uint32_t, float>(src, -1e30f));
                    lim.weight.push_back(it != part->terms.end() && it->first == src ? it->second : 0.0f);
                }
            }
            lim.start.push_back(static_cast<std::uint32_t>(lim.source.size()));
        }
    }
    // Then down through the levels: what each level's needed vertices read.
    std::vector<bool> needed(lastCount, false);
    for (const std::uint32_t src : plan.limit.source) needed[src] = true;
    plan.levels.assign(static_cast<std::size_t>(level), {});
    for (int l = level; l >= 1; --l) {
        const Far::TopologyLevel& parent = plan.refiner->GetLevel(l - 1);
        const std::size_t count = static_cast<std::size_t>(plan.refiner->GetLevel(l).GetNumVertices());
        std::vector<std::int32_t> slot(count, -1);
        std::vector<std::uint32_t> kept;
        for (std::size_t v = 0; v < count; ++v) {
            if (needed[v]) slot[v] = 0;
        }
        for (int f = 0; f < parent.GetNumFaces(); ++f)
            slot[static_cast<std::size_t>(parent.GetFaceChildVertex(f))] = 0;
        for (std::size_t v = 0; v < count; ++v) {
            if (slot[v] < 0) continue;
            slot[v] = static_cast<std::int32_t>(kept.size());
            kept.push_back(static_cast<std::uint32_t>(v));
        }
        std::vector<Collector> masks(kept.size());
        Targets targets{&slot, &masks, &sink};
        refiner.Interpolate(l, tags, targets);
        SubdivisionPlan::Sparse& sp = plan.levels[static_cast<std::size_t>(l - 1)];
        const std::size_t below = static_cast<std::size_t>(parent.GetNumVertices());
        std::vector<bool> neededBelow(below, false);
        sp.start.push_back(0);
        for (std::size_t k = 0; k < kept.size(); ++k) {
            const std::uint32_t v = kept[k];
            if (!needed[v]) continue;
            masks[k].merge();
            sp.vertices.push_back(v);
            for (const auto& [src, w] : masks[k].terms) {
                sp.source.push_back(src);
                sp.weight.push_back(w);
                neededBelow[src] = true;
            }
            sp.start.push_back(static_cast<std::uint32_t>(sp.source.size()));
        }
        needed = std::move(neededBelow);
    }
}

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
    // wind the same way, so does this. A cap's UVs (one ring's) enclose no area, which counts as the
    // positive winding: where the side's UVs wind the other way, the cap is a UV island of its own. The
    // winding is that of the generators' UVs (geometry/ mesh.hpp: u grows with the ring, v with the point),
    // whose order, and so sign, only the topology decides: the grid's own (ring / (rings - 1), point / n)
    // stand in for them.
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
    planFastPath(*plan);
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
    // Out of memory (a huge mesh near the budget, several planned at once) is an error on the component,
    // not an exception out of the Evaluator's worker threads.
    Result<std::shared_ptr<SubdivisionPlan>> built =
        fail("out of memory while planning subdivision level ", level);
    try {
        built = buildPlan(topology, level);
    } catch (const std::bad_alloc&) {
    }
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

std::size_t subdivisionGridCorners(const SubdivisionPlan& plan) {
    return static_cast<std::size_t>(std::count_if(plan.cornerSource.begin(), plan.cornerSource.end(),
                                                  [](std::int32_t s) { return s >= 0; }));
}

namespace {

// The uniform cubic B-spline's four weights at `f` (0..1 across a span) and their derivatives.
void bspline(float f, float b[4], float d[4]) {
    const float g = 1.0f - f, f2 = f * f, f3 = f2 * f;
    b[0] = g * g * g / 6.0f;
    b[1] = (3.0f * f3 - 6.0f * f2 + 4.0f) / 6.0f;
    b[2] = (-3.0f * f3 + 3.0f * f2 + 3.0f * f + 1.0f) / 6.0f;
    b[3] = f3 / 6.0f;
    d[0] = -0.5f * g * g;
    d[1] = 0.5f * (3.0f * f2 - 4.0f * f);
    d[2] = 0.5f * (-3.0f * f2 + 2.0f * f + 1.0f);
    d[3] = 0.5f * f2;
}

bool checkBase(const SubdivisionPlan& plan, const Mesh& base) {
    const std::size_t count = static_cast<std::size_t>(plan.base->rings) * plan.base->pointsPerRing;
    return base.topology.get() == plan.base.get() && base.positions.size() == count &&
           base.uvs.size() == count;
}

// OpenSubdiv's PrimvarRefiner over every level, for the UVs (and the reference path's positions).
void refineUvs(const SubdivisionPlan& plan, const Mesh& base, std::vector<glm::vec2>& uvs) {
    const int level = plan.level;
    const Far::PrimvarRefiner refiner(*plan.refiner);
    thread_local std::vector<TexCoord> texCoords, limitUv;
    texCoords.resize(static_cast<std::size_t>(plan.uvOffset.back()));
    for (std::size_t k = 0; k < plan.baseUv.size(); ++k) {
        const std::uint32_t key = plan.baseUv[k];
        const glm::vec2 uv = base.uvs[key & kCornerBits];
        texCoords[k] = TexCoord{{uv.x, (key & kSeamBit) != 0 ? 1.0f : uv.y}};
    }
    for (int l = 1; l <= level; ++l) {
        TexCoord* src = texCoords.data() + plan.uvOffset[l - 1];
        TexCoord* dst = texCoords.data() + plan.uvOffset[l];
        refiner.InterpolateFaceVarying(l, src, dst, 0);
    }
    limitUv.resize(static_cast<std::size_t>(plan.uvOffset[level + 1] - plan.uvOffset[level]));
    TexCoord* last = texCoords.data() + plan.uvOffset[level];
    TexCoord* limit = limitUv.data();
    refiner.LimitFaceVarying(last, limit, 0);
    uvs.resize(plan.cornerUv.size());
    for (std::size_t c = 0; c < uvs.size(); ++c) {
        const TexCoord& uv = limitUv[plan.cornerUv[c]];
        uvs[c] = glm::vec2(uv.v[0], uv.v[1]);
    }
}

// The smallest squared cross product of tangents normalised as it is (a normal of a surface pinched
// to a point or a line is shorter, and repaired).
constexpr float kShortestNormal2 = 1e-30f;

// Where the limit tangents are parallel (a surface pinched to a point or line), the normal is the
// area-weighted mean of the quads around the vertex, as a mesh's smooth normal would be.
void repairNormals(const SubdivisionPlan& plan, Mesh& out) {
    std::vector<glm::vec3> sum(plan.refiner->GetLevel(plan.level).GetNumVertices(), glm::vec3(0.0f));
    const std::vector<std::uint32_t>& quads = plan.topology->quads;
    for (std::size_t q = 0; q < quads.size(); q += 4) {
        const glm::vec3 a = out.positions[quads[q]], b = out.positions[quads[q + 1]];
        const glm::vec3 c = out.positions[quads[q + 2]], d = out.positions[quads[q + 3]];
        const glm::vec3 area = glm::cross(c - a, d - b);
        for (int k = 0; k < 4; ++k) sum[plan.cornerVertex[quads[q + k]]] += area;
    }
    for (std::size_t c = 0; c < out.normals.size(); ++c) {
        // Unit (to float rounding): fine as it is. Anything shorter is a normal the tangents could not
        // give: zero from unitOrZero, or shorter than unit from the grid's branch-free scaling.
        if (glm::dot(out.normals[c], out.normals[c]) > 0.999f) continue;
        const glm::vec3 s = sum[plan.cornerVertex[c]];
        const float length = glm::length(s);
        out.normals[c] = length > 0.0f ? s / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

// A unit normal, or zero where the tangents give none (repairNormals fills those in).
// The same test as the grid's (kShortestNormal2), so that both paths repair the same vertices.
glm::vec3 unitOrZero(const glm::vec3& n, bool& degenerate) {
    const float length2 = glm::dot(n, n);
    if (length2 >= kShortestNormal2 && std::isfinite(length2)) return n / std::sqrt(length2);
    degenerate = true;
    return glm::vec3(0.0f);
}

// One row of the grid: position and unit normal at each column from the four control rings' curves
// `q` (x, y, z, then derivative x, y, z, `ringStride` apart), weighted across the rings by `b` and its
// derivative `d`; written as x, y, z, normal x, y, z arrays `gridStride` apart from `out`. Non-zero when
// some column has no normal (left zero). Written as plain loops over restrict pointers so that it
// vectorises.
int gridRow(const float* b, const float* d, float sign, std::uint32_t columns, const float* const* q,
            std::size_t ringStride, float* out, std::size_t gridStride) {
    const std::size_t R = ringStride;
    // Each input stream on its own: ring k's curve (coordinate a) is q[k] + a * R, its derivative
    // q[k] + (3 + a) * R.
    const float* __restrict c0x = q[0];
    const float* __restrict c1x = q[1];
    const float* __restrict c2x = q[2];
    const float* __restrict c3x = q[3];
    const float* __restrict c0y = q[0] + R;
    const float* __restrict c1y = q[1] + R;
    const float* __restrict c2y = q[2] + R;
    const float* __restrict c3y = q[3] + R;
    const float* __restrict c0z = q[0] + 2 * R;
    const float* __restrict c1z = q[1] + 2 * R;
    const float* __restrict c2z = q[2] + 2 * R;
    const float* __restrict c3z = q[3] + 2 * R;
    const float* __restrict s0x = q[0] + 3 * R;
    const float* __restrict s1x = q[1] + 3 * R;
    const float* __restrict s2x = q[2] + 3 * R;
    const float* __restrict s3x = q[3] + 3 * R;
    const float* __restrict s0y = q[0] + 4 * R;
    const float* __restrict s1y = q[1] + 4 * R;
    const float* __restrict s2y = q[2] + 4 * R;
    const float* __restrict s3y = q[3] + 4 * R;
    const float* __restrict s0z = q[0] + 5 * R;
    const float* __restrict s1z = q[1] + 5 * R;
    const float* __restrict s2z = q[2] + 5 * R;
    const float* __restrict s3z = q[3] + 5 * R;
    float* __restrict px = out;
    float* __restrict py = out + gridStride;
    float* __restrict pz = out + 2 * gridStride;
    float* __restrict nxs = out + 3 * gridStride;
    float* __restrict nys = out + 4 * gridStride;
    float* __restrict nzs = out + 5 * gridStride;
    const float b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
    const float d0 = d[0], d1 = d[1], d2 = d[2], d3 = d[3];
    int bad = 0;
    // The outputs (grid rows) and inputs (ring curves) are separate buffers; GCC cannot see that
    // through restrict locals and gives up on checking 24 streams at run time.
#if defined(__GNUC__) && !defined(__clang__)  // the release compiler; clang (the fuzz build) lacks it
#pragma GCC ivdep
#endif
    for (std::uint32_t c = 0; c < columns; ++c) {
        px[c] = b0 * c0x[c] + b1 * c1x[c] + b2 * c2x[c] + b3 * c3x[c];
        py[c] = b0 * c0y[c] + b1 * c1y[c] + b2 * c2y[c] + b3 * c3y[c];
        pz[c] = b0 * c0z[c] + b1 * c1z[c] + b2 * c2z[c] + b3 * c3z[c];
        const float ax = d0 * c0x[c] + d1 * c1x[c] + d2 * c2x[c] + d3 * c3x[c];
        const float ay = d0 * c0y[c] + d1 * c1y[c] + d2 * c2y[c] + d3 * c3y[c];
        const float az = d0 * c0z[c] + d1 * c1z[c] + d2 * c2z[c] + d3 * c3z[c];
        const float rx = b0 * s0x[c] + b1 * s1x[c] + b2 * s2x[c] + b3 * s3x[c];
        const float ry = b0 * s0y[c] + b1 * s1y[c] + b2 * s2y[c] + b3 * s3y[c];
        const float rz = b0 * s0z[c] + b1 * s1z[c] + b2 * s2z[c] + b3 * s3z[c];
        const float nx = ay * rz - az * ry, ny = az * rx - ax * rz, nz = ax * ry - ay * rx;
        // Branch-free, so that the loop vectorises: a normal too short to normalise comes out shorter
        // than unit, is counted, and repairNormals replaces it.
        const float length2 = nx * nx + ny * ny + nz * nz;
        bad |= static_cast<int>(length2 < kShortestNormal2);
        const float inverse = sign / std::sqrt(length2 < kShortestNormal2 ? kShortestNormal2 : length2);
        nxs[c] = nx * inverse;
        nys[c] = ny * inverse;
        nzs[c] = nz * inverse;
    }
    return bad;
}

}  // namespace

// Evaluation. Most of a ring mesh is a regular quad grid, where Catmull-Clark's limit surface is the
// uniform bicubic B-spline of the base vertices: there each output row is four weighted sums of the
// control rings' B-spline curves around the ring (evaluated once per control ring and sub-column), the
// tangents the same sums with the derivative weights, all streaming and cheap. The rest (next to poles,
// caps and open ends) goes through OpenSubdiv's own masks, recorded once in the plan and applied only to
// the vertices that need them. The two agree to float rounding (tests: subdivideReference).
namespace {
Result<void> subdivideFast(const SubdivisionPlan& plan, const Mesh& base, Mesh& out,
                           std::vector<glm::vec2>* uvMemo);

// Mesh::colours of a subdivided mesh. A ring mesh's colours are one per ring, the colour gradient at the
// ring's u (generate/along.hpp), so each output vertex takes the base rings' colours linearly
// interpolated at its own u (its UV's): exact at every ring and as smooth as the rings are dense.
void colourFromRings(const Mesh& base, Mesh& out) {
    const MeshTopology& t = *base.topology;
    if (base.colours.size() != base.positions.size() || t.rings < 1 || t.pointsPerRing < 1) {
        out.colours.clear();
        return;
    }
    thread_local std::vector<float> ringU;
    ringU.resize(t.rings);
    for (std::uint32_t i = 0; i < t.rings; ++i) ringU[i] = base.uvs[std::size_t{i} * t.pointsPerRing].x;
    auto colourOf = [&](std::uint32_t i) { return base.colours[std::size_t{i} * t.pointsPerRing]; };
    out.colours.resize(out.positions.size());
    for (std::size_t v = 0; v < out.colours.size(); ++v) {
        const float u = out.uvs[v].x;
        const auto it = std::upper_bound(ringU.begin(), ringU.end(), u);
        if (it == ringU.begin()) {
            out.colours[v] = colourOf(0);
        } else if (it == ringU.end()) {
            out.colours[v] = colourOf(t.rings - 1);
        } else {
            const auto i = static_cast<std::uint32_t>(it - ringU.begin());
            const float span = ringU[i] - ringU[i - 1];
            const float w = span > 0.0f ? (u - ringU[i - 1]) / span : 1.0f;
            out.colours[v] = colourOf(i - 1) + (colourOf(i) - colourOf(i - 1)) * w;
        }
    }
}
}  // namespace

Result<void> subdivide(const SubdivisionPlan& plan, const Mesh& base, Mesh& out,
                       std::vector<glm::vec2>* uvMemo) {
    try {
        Result<void> ok = subdivideFast(plan, base, out, uvMemo);
        if (ok) colourFromRings(base, out);
        return ok;
    } catch (const std::bad_alloc&) {
        if (uvMemo) uvMemo->clear();  // out's UVs may be half written
        return fail("out of memory while subdividing");
    }
}

namespace {

Result<void> subdivideFast(const SubdivisionPlan& plan, const Mesh& base, Mesh& out,
                           std::vector<glm::vec2>* uvMemo) {
    if (!checkBase(plan, base))
        return fail("the mesh to subdivide is not the one its subdivision was planned for");
    const std::size_t corners = plan.cornerVertex.size();
    // The UVs are a function of the base UVs alone: the same base UVs as last time keep out's.
    const bool uvsKept =
        uvMemo && out.topology == plan.topology && out.uvs.size() == corners && *uvMemo == base.uvs;
    if (!uvsKept) {
        refineUvs(plan, base, out.uvs);
        if (uvMemo) *uvMemo = base.uvs;
    }

    // The grid: each control ring's curve around the ring (and its derivative) at every sub-column.
    // Coordinates are kept apart (x, y, z arrays), so that the row loop below is straight-line float
    // arithmetic over contiguous arrays, which the compiler turns into SIMD.
    const std::uint32_t n = plan.n, S = plan.scale, columns = n * S;
    const std::size_t ringStride = static_cast<std::size_t>(plan.base->rings) * columns;
    thread_local std::vector<float> curve, grid;
    curve.resize(6 * ringStride);  // x, y, z of the curve, then of its derivative, per ring and column
    float cb[8][4], cd[8][4];      // per sub-column; S <= 8
    for (std::uint32_t k = 0; k < S; ++k)
        bspline(static_cast<float>(k) / static_cast<float>(S), cb[k], cd[k]);
    for (const std::uint32_t ring : plan.controlRings) {
        const glm::vec3* p = base.positions.data() + static_cast<std::size_t>(ring) * n;
        float* q = curve.data() + static_cast<std::size_t>(ring) * columns;
        for (std::uint32_t j = 0; j < n; ++j) {
            const glm::vec3 p0 = p[j == 0 ? n - 1 : j - 1], p1 = p[j], p2 = p[j + 1 == n ? 0 : j + 1],
                            p3 = p[j + 2 >= n ? j + 2 - n : j + 2];
            for (std::uint32_t k = 0; k < S; ++k) {
                const float* b = cb[k];
                const float* d = cd[k];
                const glm::vec3 value = b[0] * p0 + b[1] * p1 + b[2] * p2 + b[3] * p3;
                const glm::vec3 slope = d[0] * p0 + d[1] * p1 + d[2] * p2 + d[3] * p3;
                const std::size_t c = j * S + k;
                for (int axis = 0; axis < 3; ++axis) {
                    q[axis * ringStride + c] = value[axis];
                    q[(3 + axis) * ringStride + c] = slope[axis];
                }
            }
        }
    }
    const std::size_t gridStride = plan.rows.size() * columns;
    grid.resize(6 * gridStride);  // position x, y, z, then normal x, y, z, per row slot and column
    int degenerateGrid = 0;
    const std::uint32_t period = plan.periodRings;
    const float sign = plan.normalSign;
    for (std::size_t slot = 0; slot < plan.rows.size(); ++slot) {
        const SubdivisionPlan::GridRow row = plan.rows[slot];
        float b[4], d[4];
        bspline(row.fraction, b, d);
        const float* q[4];
        for (int k = 0; k < 4; ++k) {
            std::int64_t ring = static_cast<std::int64_t>(row.band) + k - 1;
            if (period > 0) ring = ((ring % period) + period) % period;
            q[k] = curve.data() + static_cast<std::size_t>(ring) * columns;
        }
        const std::size_t R = ringStride, G = gridStride;
        float* row0 = grid.data() + slot * columns;
        degenerateGrid |= gridRow(b, d, sign, columns, q, R, row0, G);
    }
    bool degenerate = degenerateGrid != 0;

    // The irregular vertices: the recorded stencils, level by level, then their limit.
    // One buffer per level, each keeping its size from frame to frame (a swap of two would resize, and
    // so clear, hundreds of thousands of entries every frame); only the needed entries are written.
    thread_local std::vector<std::vector<glm::vec3>> levelValues;
    thread_local std::vector<glm::vec3> irregularPosition, irregularNormal;
    levelValues.resize(static_cast<std::size_t>(kMaxSubdivisionLevel) + 1);
    levelValues[0].resize(plan.baseVertex.size());
    for (std::size_t w = 0; w < plan.baseVertex.size(); ++w)
        levelValues[0][w] = base.positions[plan.baseVertex[w]];
    for (int l = 1; l <= plan.level; ++l) {
        const SubdivisionPlan::Sparse& sp = plan.levels[static_cast<std::size_t>(l - 1)];
        const std::vector<glm::vec3>& prior = levelValues[static_cast<std::size_t>(l - 1)];
        std::vector<glm::vec3>& values = levelValues[static_cast<std::size_t>(l)];
        values.resize(static_cast<std::size_t>(plan.refiner->GetLevel(l).GetNumVertices()));
        for (std::size_t k = 0; k < sp.vertices.size(); ++k) {
            glm::vec3 sum(0.0f);
            for (std::uint32_t e = sp.start[k]; e < sp.start[k + 1]; ++e)
                sum += sp.weight[e] * prior[sp.source[e]];
            values[sp.vertices[k]] = sum;
        }
    }
    const std::vector<glm::vec3>& below = levelValues[static_cast<std::size_t>(plan.level)];
    const SubdivisionPlan::Sparse& lim = plan.limit;
    irregularPosition.resize(lim.vertices.size());
    irregularNormal.resize(lim.vertices.size());
    for (std::size_t k = 0; k < lim.vertices.size(); ++k) {
        glm::vec3 position(0.0f), du(0.0f), dv(0.0f);
        for (std::uint32_t e = lim.start[k]; e < lim.start[k + 1]; ++e) {
            const glm::vec3 v = below[lim.source[e]];
            position += lim.weight[3 * e] * v;
            du += lim.weight[3 * e + 1] * v;
            dv += lim.weight[3 * e + 2] * v;
        }
        irregularPosition[k] = position;
        irregularNormal[k] = unitOrZero(glm::cross(du, dv), degenerate);
    }

    out.positions.resize(corners);
    out.normals.resize(corners);
    out.capTriangles.clear();
    out.topology = plan.topology;
    for (std::size_t c = 0; c < corners; ++c) {
        const std::int32_t src = plan.cornerSource[c];
        if (src >= 0) {
            const float* g = grid.data() + src;
            out.positions[c] = glm::vec3(g[0], g[gridStride], g[2 * gridStride]);
            out.normals[c] = glm::vec3(g[3 * gridStride], g[4 * gridStride], g[5 * gridStride]);
        } else {
            out.positions[c] = irregularPosition[static_cast<std::size_t>(~src)];
            out.normals[c] = irregularNormal[static_cast<std::size_t>(~src)];
        }
    }
    if (degenerate) repairNormals(plan, out);
    return {};
}

}  // namespace

Result<void> subdivideReference(const SubdivisionPlan& plan, const Mesh& base, Mesh& out) {
    if (!checkBase(plan, base))
        return fail("the mesh to subdivide is not the one its subdivision was planned for");
    const int level = plan.level;
    const Far::PrimvarRefiner refiner(*plan.refiner);
    std::vector<Point> points(static_cast<std::size_t>(plan.vertexOffset.back()));
    for (std::size_t w = 0; w < plan.baseVertex.size(); ++w) {
        const glm::vec3 p = base.positions[plan.baseVertex[w]];
        points[w] = Point{{p.x, p.y, p.z}};
    }
    for (int l = 1; l <= level; ++l) {
        Point* src = points.data() + plan.vertexOffset[l - 1];
        Point* dst = points.data() + plan.vertexOffset[l];
        refiner.Interpolate(l, src, dst);
    }
    const auto last = static_cast<std::size_t>(plan.vertexOffset[level + 1] - plan.vertexOffset[level]);
    std::vector<Point> limit(last), tangentU(last), tangentV(last);
    Point* lastLevel = points.data() + plan.vertexOffset[level];
    Point* limitPtr = limit.data();
    Point* duPtr = tangentU.data();
    Point* dvPtr = tangentV.data();
    refiner.Limit(lastLevel, limitPtr, duPtr, dvPtr);
    refineUvs(plan, base, out.uvs);
    const std::size_t corners = plan.cornerVertex.size();
    out.positions.resize(corners);
    out.normals.resize(corners);
    out.capTriangles.clear();
    out.topology = plan.topology;
    bool degenerate = false;
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t v = plan.cornerVertex[c];
        out.positions[c] = glm::vec3(limit[v].v[0], limit[v].v[1], limit[v].v[2]);
        const glm::vec3 du(tangentU[v].v[0], tangentU[v].v[1], tangentU[v].v[2]);
        const glm::vec3 dv(tangentV[v].v[0], tangentV[v].v[1], tangentV[v].v[2]);
        out.normals[c] = unitOrZero(glm::cross(du, dv), degenerate);
    }
    if (degenerate) repairNormals(plan, out);
    colourFromRings(base, out);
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
