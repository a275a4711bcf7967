// Fusing components into one surface through OpenVDB level sets. See fuse.hpp for what it computes;
// the comments here say why it is done this way.
//
// Level sets rather than mesh booleans: the components of a model overlap freely, intersect each other
// at grazing angles, and some self-intersect (a leaning lathe); an exact boolean on such input is
// fragile and gives slivers, while a signed distance union is robust by construction and its zero set,
// meshed by OpenVDB's dual method, is a closed 2-manifold of near-uniform quads (what the issue asks
// for). The price is the voxel: detail below it is lost, which the default resolution keeps small.
//
// Memory: one source's grids are made, folded into the union and freed before the next, so the peak is
// the union plus the largest source, not the sum of all of them.
#include <sketchform/surface/fuse.hpp>

#include <openvdb/openvdb.h>
#include <openvdb/tools/ChangeBackground.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <new>
#include <string>

namespace sf {
namespace {

using openvdb::Coord;
using openvdb::FloatGrid;
using openvdb::Int32Grid;
using openvdb::Vec3s;
using openvdb::Vec4I;

// One source's welded faces in world space: the points the faces read (each welded vertex once), and
// for each point the mesh corner it came from (for per-vertex colours).
struct WeldedSource {
    std::vector<glm::vec3> points;
    std::vector<std::uint32_t> corner;  // point -> a mesh corner of that vertex
    std::vector<Vec4I> polygons;        // quads, and triangles with [3] = INVALID_IDX
    bool open = false;                  // some edge has only one face
    double area = 0.0;                  // world surface area
};

Vec4I polygon(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    return Vec4I(a, b, c, d);
}

// The faces of `mesh` read through weld(), transformed by `world`: pole fans and caps (as their
// triangles) included, so a closed component is watertight; faces that weld to fewer than three
// distinct vertices (none in a valid mesh) are dropped. Fails for a mesh whose indices are out of range
// or whose positions are not finite.
Result<WeldedSource> weldSource(const FuseSource& source, std::size_t number) {
    WeldedSource out;
    if (source.mesh == nullptr || source.mesh->empty() || !source.mesh->topology) {
        return fail("source ", number, " has no mesh to fuse");
    }
    const Mesh& mesh = *source.mesh;
    const MeshTopology& t = *mesh.topology;
    const std::size_t count = mesh.positions.size();
    std::vector<std::int64_t> remap(count, -1);
    auto point = [&](std::uint32_t corner) -> std::int64_t {
        if (corner >= count) return -1;
        const std::uint32_t welded = t.weld(corner);
        if (welded >= count) return -1;
        std::int64_t& slot = remap[welded];
        if (slot < 0) {
            const glm::vec3 p(source.world * glm::vec4(mesh.positions[welded], 1.0f));
            slot = static_cast<std::int64_t>(out.points.size());
            out.points.push_back(p);
            out.corner.push_back(welded);
        }
        return slot;
    };
    // A mirroring world matrix turns counter-clockwise faces clockwise; reversing keeps them outward
    // (the distance field does not care, but the boundary check and the area do not either: only tidy).
    const bool mirrored = glm::determinant(glm::mat3(source.world)) < 0.0f;
    bool bad = false;
    auto addFace = [&](const std::uint32_t* corners, std::size_t n) {
        std::uint32_t v[4];
        std::size_t distinct = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::int64_t p = point(corners[mirrored ? n - 1 - k : k]);
            if (p < 0) {
                bad = true;
                return;
            }
            const auto index = static_cast<std::uint32_t>(p);
            if (distinct > 0 && (v[distinct - 1] == index || v[0] == index)) continue;
            v[distinct++] = index;
        }
        if (distinct == 3) out.polygons.push_back(polygon(v[0], v[1], v[2], openvdb::util::INVALID_IDX));
        if (distinct == 4) out.polygons.push_back(polygon(v[0], v[1], v[2], v[3]));
    };
    for (std::size_t q = 0; q + 4 <= t.quads.size(); q += 4) addFace(&t.quads[q], 4);
    for (std::size_t f = 0; f + 3 <= t.fans.size(); f += 3) addFace(&t.fans[f], 3);
    for (std::size_t f = 0; f + 3 <= mesh.capTriangles.size(); f += 3) addFace(&mesh.capTriangles[f], 3);
    if (bad) return fail("source ", number, " has a face index out of range");
    if (out.polygons.empty()) return fail("source ", number, " has no faces to fuse");
    for (const glm::vec3& p : out.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return fail("source ", number, " has a position that is not a finite number");
    }

    // Open or closed: an edge of one face is a boundary. Sorting the undirected edge keys and counting
    // runs is cheaper than a hash map for these sizes.
    std::vector<std::uint64_t> edges;
    edges.reserve(out.polygons.size() * 4);
    for (const Vec4I& f : out.polygons) {
        const int n = f[3] == openvdb::util::INVALID_IDX ? 3 : 4;
        for (int k = 0; k < n; ++k) {
            const std::uint64_t a = f[k], b = f[(k + 1) % n];
            edges.push_back(a < b ? (a << 32) | b : (b << 32) | a);
        }
        const glm::vec3 p0 = out.points[f[0]], p1 = out.points[f[1]], p2 = out.points[f[2]];
        if (n == 3) {
            out.area += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
        } else {
            out.area += 0.5 * glm::length(glm::cross(p2 - p0, out.points[f[3]] - p1));
        }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t k = 0; k < edges.size();) {
        std::size_t end = k + 1;
        while (end < edges.size() && edges[end] == edges[k]) ++end;
        if (end - k == 1) {
            out.open = true;
            break;
        }
        k = end;
    }
    return out;
}

// See fuseMemoryEstimate.
double memoryEstimate(const std::vector<WeldedSource>& welded, float voxelSize) {
    if (!(voxelSize > 0.0f)) return std::numeric_limits<double>::infinity();
    double voxels = 0.0;
    const double v2 = static_cast<double>(voxelSize) * static_cast<double>(voxelSize);
    for (const WeldedSource& w : welded) {
        const double thickness =
            w.open ? 2.0 * (kFuseHalfWidth + kFuseShellHalfThickness) : 2.0 * kFuseHalfWidth;
        voxels += w.area / v2 * thickness;
    }
    const double bytes = voxels * kFuseBytesPerBandVoxel;
    return std::isfinite(bytes) ? bytes : std::numeric_limits<double>::infinity();
}

void initialiseOpenVdb() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

// The world-space level set of one source on the shared grid, with its closest-polygon grid (polygon
// numbers offset by `firstPolygon`, so that they name a polygon across all sources).
struct SourceField {
    FloatGrid::Ptr distance;
    Int32Grid::Ptr polygon;
};

SourceField sourceField(const WeldedSource& source, const openvdb::math::Transform::Ptr& xform,
                        std::int32_t firstPolygon) {
    std::vector<Vec3s> points(source.points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        const glm::vec3 p = source.points[k];
        const openvdb::Vec3d index = xform->worldToIndex(openvdb::Vec3d(p.x, p.y, p.z));
        points[k] = Vec3s(static_cast<float>(index.x()), static_cast<float>(index.y()),
                          static_cast<float>(index.z()));
    }
    openvdb::tools::QuadAndTriangleDataAdapter<Vec3s, Vec4I> adapter(points, source.polygons);
    SourceField field;
    field.polygon = Int32Grid::create(-1);
    field.polygon->setTransform(xform);
    const float dx = static_cast<float>(xform->voxelSize()[0]);
    if (!source.open) {
        field.distance = openvdb::tools::meshToVolume<FloatGrid>(adapter, *xform, kFuseHalfWidth,
                                                                 kFuseHalfWidth, 0, field.polygon.get());
    } else {
        // A shell: the unsigned distance less the half thickness, whose band then reaches
        // kFuseHalfWidth voxels beyond the shell's outside like a closed source's.
        field.distance = openvdb::tools::meshToVolume<FloatGrid>(
            adapter, *xform, kFuseHalfWidth + kFuseShellHalfThickness, kFuseHalfWidth,
            openvdb::tools::UNSIGNED_DISTANCE_FIELD, field.polygon.get());
        const float shift = kFuseShellHalfThickness * dx;
        for (auto leaf = field.distance->tree().beginLeaf(); leaf; ++leaf) {
            for (auto v = leaf->beginValueOn(); v; ++v) v.setValue(*v - shift);
        }
        openvdb::tools::changeBackground(field.distance->tree(), kFuseHalfWidth * dx);
        field.distance->setGridClass(openvdb::GRID_LEVEL_SET);
    }
    if (firstPolygon != 0) {
        for (auto leaf = field.polygon->tree().beginLeaf(); leaf; ++leaf) {
            for (auto v = leaf->beginValueOn(); v; ++v) v.setValue(*v + firstPolygon);
        }
    }
    return field;
}

// The connected pieces of the mesh that are not part of the model's outside: cavities (a closed piece
// of negative volume, its faces wound towards its inside: the hollow of a shell whose open end is buried
// in another component, or a void enclosed between components; invisible from outside) and specks of
// less than kFuseMinPieceVoxels voxels (a feature below the voxel's resolution). Both are removed and
// counted; the vertices are renumbered in their order.
void dropInnerPieces(FusedMesh& mesh, float dx) {
    const std::size_t n = mesh.positions.size();
    std::vector<std::uint32_t> parent(n);
    for (std::size_t k = 0; k < n; ++k) parent[k] = static_cast<std::uint32_t>(k);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    auto join = [&](const std::uint32_t* f, std::size_t size) {
        const std::uint32_t root = find(f[0]);
        for (std::size_t k = 1; k < size; ++k) {
            const std::uint32_t other = find(f[k]);
            if (other != root) parent[other] = root;
        }
    };
    for (std::size_t q = 0; q + 4 <= mesh.quads.size(); q += 4) join(&mesh.quads[q], 4);
    for (std::size_t t = 0; t + 3 <= mesh.triangles.size(); t += 3) join(&mesh.triangles[t], 3);
    // Signed volume per piece (the divergence theorem over its triangles), about the mesh's first point
    // so that far-from-origin models keep their precision.
    std::vector<double> volume(n, 0.0);
    const glm::dvec3 origin = n > 0 ? glm::dvec3(mesh.positions[0]) : glm::dvec3(0.0);
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const glm::dvec3 pa = glm::dvec3(mesh.positions[a]) - origin,
                         pb = glm::dvec3(mesh.positions[b]) - origin,
                         pc = glm::dvec3(mesh.positions[c]) - origin;
        volume[find(a)] += glm::dot(pa, glm::cross(pb, pc)) / 6.0;
    };
    for (std::size_t q = 0; q + 4 <= mesh.quads.size(); q += 4) {
        const std::uint32_t* f = &mesh.quads[q];
        add(f[0], f[1], f[2]);
        add(f[0], f[2], f[3]);
    }
    for (std::size_t t = 0; t + 3 <= mesh.triangles.size(); t += 3) {
        add(mesh.triangles[t], mesh.triangles[t + 1], mesh.triangles[t + 2]);
    }
    const double smallest = kFuseMinPieceVoxels * static_cast<double>(dx) * dx * dx;
    std::vector<std::uint32_t> index(n, std::numeric_limits<std::uint32_t>::max());
    std::vector<char> seen(n, 0);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t root = find(static_cast<std::uint32_t>(k));
        const double v = volume[root];
        if (!seen[root]) {
            seen[root] = 1;
            if (v < 0.0)
                ++mesh.cavities;
            else if (v < smallest)
                ++mesh.specks;
            else
                ++mesh.pieces;
        }
        if (v < smallest) continue;
        mesh.positions[kept] = mesh.positions[k];
        index[k] = static_cast<std::uint32_t>(kept++);
    }
    if (kept == n) return;
    mesh.positions.resize(kept);
    auto compact = [&](std::vector<std::uint32_t>& faces, std::size_t size) {
        std::size_t out = 0;
        for (std::size_t f = 0; f + size <= faces.size(); f += size) {
            if (index[faces[f]] == std::numeric_limits<std::uint32_t>::max()) continue;
            for (std::size_t c = 0; c < size; ++c) faces[out + c] = index[faces[f + c]];
            out += size;
        }
        faces.resize(out);
    };
    compact(mesh.quads, 4);
    compact(mesh.triangles, 3);
}

Result<FusedMesh> fuseInArena(std::span<const FuseSource> sources, const FuseParams& params,
                              std::vector<WeldedSource>& welded, float dx, FusedMesh out, bool& coarse) {
    const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(dx);
    const float background = kFuseHalfWidth * dx;
    FloatGrid::Ptr unionGrid = FloatGrid::create(background);
    unionGrid->setTransform(xform);
    unionGrid->setGridClass(openvdb::GRID_LEVEL_SET);
    Int32Grid::Ptr owner = Int32Grid::create(-1);  // the closest polygon (across sources) of each voxel
    owner->setTransform(xform);
    FloatGrid::Ptr crease = FloatGrid::create(0.0f);  // 1 where smoothing applies
    crease->setTransform(xform);
    const bool smoothing = params.smoothIterations > 0;
    const float creaseRadius = kFuseCreaseRadius * dx;

    std::vector<std::int32_t> firstPolygon(welded.size() + 1, 0);
    for (std::size_t i = 0; i < welded.size(); ++i) {
        firstPolygon[i + 1] = firstPolygon[i] + static_cast<std::int32_t>(welded[i].polygons.size());
    }
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point start) {
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    for (std::size_t i = 0; i < welded.size(); ++i) {
        Clock::time_point start = Clock::now();
        SourceField field = sourceField(welded[i], xform, firstPolygon[i]);
        out.seconds.fields += since(start);
        start = Clock::now();
        // Before the union: the voxels where this source is nearer than the union so far take its
        // polygon (the colour lookup below), and those near both its surface and an earlier one's are
        // creases. A voxel near two surfaces but deep inside a third is not a crease; the final pass
        // below removes those.
        {
            const FloatGrid::ConstAccessor before = unionGrid->getConstAccessor();
            const Int32Grid::ConstAccessor polygonOf = field.polygon->getConstAccessor();
            Int32Grid::Accessor owners = owner->getAccessor();
            FloatGrid::Accessor creases = crease->getAccessor();
            for (auto leaf = field.distance->tree().cbeginLeaf(); leaf; ++leaf) {
                for (auto v = leaf->cbeginValueOn(); v; ++v) {
                    const Coord c = v.getCoord();
                    const float mine = *v;
                    const float theirs = before.getValue(c);
                    if (mine < theirs) owners.setValue(c, polygonOf.getValue(c));
                    if (smoothing && i > 0 && std::abs(mine) < creaseRadius &&
                        std::abs(theirs) < creaseRadius)
                        creases.setValue(c, 1.0f);
                }
            }
        }
        field.polygon.reset();
        openvdb::tools::csgUnion(*unionGrid, *field.distance);
        out.seconds.fold += since(start);
    }
    Clock::time_point start = Clock::now();
    openvdb::tools::pruneLevelSet(unionGrid->tree());

    if (smoothing && crease->activeVoxelCount() > 0) {
        {
            const FloatGrid::ConstAccessor surface = unionGrid->getConstAccessor();
            for (auto leaf = crease->tree().beginLeaf(); leaf; ++leaf) {
                for (auto v = leaf->beginValueOn(); v; ++v) {
                    // The filter samples the mask's values, active or not: clear the value too.
                    if (std::abs(surface.getValue(v.getCoord())) >= creaseRadius) {
                        v.setValue(0.0f);
                        v.setValueOff();
                    }
                }
            }
        }
        openvdb::tools::LevelSetFilter<FloatGrid, FloatGrid> filter(*unionGrid);
        for (int k = 0; k < params.smoothIterations; ++k) filter.meanCurvature(crease.get());
    }
    crease.reset();
    out.seconds.smooth = since(start);
    start = Clock::now();
    out.activeVoxels = static_cast<std::size_t>(unionGrid->activeVoxelCount());

    std::vector<Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<Vec4I> quads;
    openvdb::tools::volumeToMesh(*unionGrid, points, triangles, quads, 0.0, params.adaptivity);
    out.seconds.mesh = since(start);
    start = Clock::now();
    if (points.empty() || (quads.empty() && triangles.empty())) {
        coarse = true;
        return fail("nothing is left of the model at a voxel size of ", dx,
                    " (it is too coarse for the model's features); try a smaller voxel size");
    }

    // volumeToMesh winds its faces clockwise seen from outside (from the positive side of the level
    // set); ours are counter-clockwise, so each face is reversed.
    out.positions.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
        out.positions[k] = {points[k].x(), points[k].y(), points[k].z()};
    out.quads.resize(quads.size() * 4);
    for (std::size_t q = 0; q < quads.size(); ++q) {
        for (int k = 0; k < 4; ++k) out.quads[4 * q + static_cast<std::size_t>(k)] = quads[q][3 - k];
    }
    out.triangles.resize(triangles.size() * 3);
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        for (int k = 0; k < 3; ++k) out.triangles[3 * f + static_cast<std::size_t>(k)] = triangles[f][2 - k];
    }

    dropInnerPieces(out, dx);
    if (out.positions.empty()) {
        coarse = true;
        return fail("nothing is left of the model at a voxel size of ", dx,
                    " (it is too coarse for the model's features); try a smaller voxel size");
    }

    // Normals: the area-weighted sum of the faces around each vertex (a quad's cross product of its
    // diagonals is twice its area along its normal). Sequential: it scatters into shared vertices, and
    // is a small part of the time.
    out.normals.assign(out.positions.size(), glm::vec3(0.0f));
    const std::vector<glm::vec3>& p = out.positions;
    for (std::size_t q = 0; q < out.quads.size(); q += 4) {
        const std::uint32_t* f = &out.quads[q];
        const glm::vec3 n = glm::cross(p[f[2]] - p[f[0]], p[f[3]] - p[f[1]]);
        for (int k = 0; k < 4; ++k) out.normals[f[k]] += n;
    }
    for (std::size_t t = 0; t < out.triangles.size(); t += 3) {
        const std::uint32_t* f = &out.triangles[t];
        const glm::vec3 n = glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]);
        for (int k = 0; k < 3; ++k) out.normals[f[k]] += n;
    }

    // Colours: the polygon recorded at the vertex's nearest voxel, else at the nearest voxel around it
    // that has one (a vertex lies within half a voxel of a band voxel of the source it came from).
    const Int32Grid::ConstAccessor owners = owner->getConstAccessor();
    out.colours.resize(out.positions.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.positions.size()), [&](const auto& range) {
        Int32Grid::ConstAccessor ownersHere = owners;
        for (std::size_t k = range.begin(); k < range.end(); ++k) {
            glm::vec3& n = out.normals[k];
            const float length = glm::length(n);
            n = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);

            const glm::vec3 wp = out.positions[k];
            const openvdb::Vec3d ip = xform->worldToIndex(openvdb::Vec3d(wp.x, wp.y, wp.z));
            const Coord nearest(static_cast<int>(std::lround(ip.x())), static_cast<int>(std::lround(ip.y())),
                                static_cast<int>(std::lround(ip.z())));
            std::int32_t polygonIndex = ownersHere.getValue(nearest);
            if (polygonIndex < 0) {
                double best = std::numeric_limits<double>::infinity();
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dxi = -1; dxi <= 1; ++dxi) {
                            const Coord c = nearest.offsetBy(dxi, dy, dz);
                            const std::int32_t candidate = ownersHere.getValue(c);
                            if (candidate < 0) continue;
                            const double d = (ip - c.asVec3d()).lengthSqr();
                            if (d < best) {
                                best = d;
                                polygonIndex = candidate;
                            }
                        }
            }
            if (polygonIndex < 0) polygonIndex = 0;
            const auto source = static_cast<std::size_t>(
                std::upper_bound(firstPolygon.begin(), firstPolygon.end(), polygonIndex) -
                firstPolygon.begin() - 1);
            const std::size_t s = std::min(source, welded.size() - 1);
            const Mesh& mesh = *sources[s].mesh;
            glm::vec3 colour = sources[s].colour;
            if (!mesh.colours.empty() && mesh.colours.size() == mesh.positions.size()) {
                const WeldedSource& w = welded[s];
                const auto local = static_cast<std::size_t>(polygonIndex - firstPolygon[s]);
                const Vec4I& f = w.polygons[std::min(local, w.polygons.size() - 1)];
                const int corners = f[3] == openvdb::util::INVALID_IDX ? 3 : 4;
                float bestDistance = std::numeric_limits<float>::infinity();
                for (int c = 0; c < corners; ++c) {
                    const float d = glm::length(w.points[f[c]] - wp);
                    if (d < bestDistance) {
                        bestDistance = d;
                        colour = mesh.colours[w.corner[f[c]]];
                    }
                }
            }
            out.colours[k] = colour;
        }
    });
    out.seconds.finish = since(start);
    return out;
}

}  // namespace

Bounds fuseBounds(std::span<const FuseSource> sources) {
    Bounds bounds;
    for (const FuseSource& s : sources) {
        if (s.mesh == nullptr) continue;
        for (const glm::vec3& local : s.mesh->positions) {
            const glm::vec3 p(s.world * glm::vec4(local, 1.0f));
            if (bounds.empty) {
                bounds.lo = bounds.hi = p;
                bounds.empty = false;
            } else {
                bounds.lo = glm::min(bounds.lo, p);
                bounds.hi = glm::max(bounds.hi, p);
            }
        }
    }
    return bounds;
}

float defaultFuseVoxelSize(const Bounds& bounds) {
    if (bounds.empty) return 0.0f;
    const glm::vec3 size = bounds.hi - bounds.lo;
    return std::max({size.x, size.y, size.z}) / kFuseDefaultResolution;
}

double fuseMemoryEstimate(std::span<const FuseSource> sources, float voxelSize) {
    std::vector<WeldedSource> welded;
    for (const FuseSource& s : sources) {
        Result<WeldedSource> w = weldSource(s, 0);
        if (w) welded.push_back(std::move(*w));
    }
    return memoryEstimate(welded, voxelSize);
}

Result<void> validateFuseParams(const FuseParams& params) {
    if (!std::isfinite(params.voxelSize) || params.voxelSize < 0.0f) {
        return fail("--voxel must be a positive size in model units (it is ", params.voxelSize, ")");
    }
    if (params.smoothIterations < 0 || params.smoothIterations > kMaxFuseSmoothIterations) {
        return fail("--smooth must be a whole number of iterations from 0 to ", kMaxFuseSmoothIterations,
                    " (it is ", params.smoothIterations, ")");
    }
    if (!(params.adaptivity >= 0.0f && params.adaptivity <= 1.0f)) {
        return fail("the fuse adaptivity must be from 0 to 1 (it is ", params.adaptivity, ")");
    }
    return {};
}

Result<FusedMesh> fuse(std::span<const FuseSource> sources, const FuseParams& params, FuseErrorKind* kind) {
    FuseErrorKind local = FuseErrorKind::None;
    FuseErrorKind& why = kind ? *kind : local;
    why = FuseErrorKind::Parameters;
    if (Result<void> ok = validateFuseParams(params); !ok) return ok.error();
    why = FuseErrorKind::NothingToFuse;
    if (sources.empty()) return fail("there is nothing to fuse: no visible component");
    why = FuseErrorKind::Failed;
    try {
        std::vector<WeldedSource> welded;
        welded.reserve(sources.size());
        double polygons = 0.0;
        for (std::size_t i = 0; i < sources.size(); ++i) {
            Result<WeldedSource> w = weldSource(sources[i], i + 1);
            if (!w) return w.error();
            polygons += static_cast<double>(w->polygons.size());
            welded.push_back(std::move(*w));
        }
        if (polygons >= static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
            return fail("there are too many faces to fuse (", polygons, ")");
        }
        const Bounds bounds = fuseBounds(sources);
        const glm::vec3 size = bounds.hi - bounds.lo;
        const float longest = std::max({size.x, size.y, size.z});
        if (!(longest > 0.0f) || !std::isfinite(longest)) {
            why = FuseErrorKind::NothingToFuse;
            return fail("there is nothing to fuse: the visible components have no extent");
        }
        const float dx = params.voxelSize > 0.0f ? params.voxelSize : defaultFuseVoxelSize(bounds);
        FusedMesh out;
        out.voxelSize = dx;
        out.sources = sources.size();
        for (const WeldedSource& w : welded) out.shells += w.open ? 1 : 0;
        const double sides = static_cast<double>(longest) / static_cast<double>(dx);
        const double estimate = memoryEstimate(welded, dx);
        if (sides > kFuseMaxVoxelsPerSide || estimate > static_cast<double>(kFuseMemoryBudget)) {
            why = FuseErrorKind::Parameters;
            const auto gigabytes = [](double bytes) { return std::round(bytes / 1e8) / 10.0; };
            if (sides > kFuseMaxVoxelsPerSide) {
                return fail("a voxel size of ", dx, " is too fine for a model ", longest,
                            " across (more than ", kFuseMaxVoxelsPerSide, " voxels a side); the default is ",
                            defaultFuseVoxelSize(bounds));
            }
            return fail("a voxel size of ", dx, " is too fine for this model (", longest,
                        " across): fusing would need about ", gigabytes(estimate), " GB, more than the ",
                        gigabytes(static_cast<double>(kFuseMemoryBudget)), " GB budget; the default is ",
                        defaultFuseVoxelSize(bounds));
        }
        out.estimatedBytes = static_cast<std::size_t>(estimate);
        initialiseOpenVdb();
        const int workers =
            params.threads > 0 ? static_cast<int>(params.threads) : tbb::info::default_concurrency();
        tbb::task_arena arena(workers);
        Result<FusedMesh> result = fail("fuse did not run");
        bool coarse = false;
        arena.execute([&] { result = fuseInArena(sources, params, welded, dx, std::move(out), coarse); });
        why = result ? FuseErrorKind::None : coarse ? FuseErrorKind::Parameters : FuseErrorKind::Failed;
        return result;
    } catch (const std::bad_alloc&) {
        return fail("out of memory while fusing; try a larger voxel size");
    } catch (const openvdb::Exception& e) {
        return fail("OpenVDB could not fuse the components: ", e.what());
    } catch (const std::exception& e) {
        return fail("could not fuse the components: ", e.what());
    }
}

}  // namespace sf
