// glTF 2.0 export (see io/gltf.hpp for what is written).
//
// The JSON is small and written once, so it goes through rapidjson's Writer; the binary buffer is
// written by hand, accessor by accessor, straight from the Evaluator's meshes as frames are evaluated.
// tinygltf (Debian's libtinygltf-dev) was the other choice: its Model keeps every buffer as a vector and
// copies it again to serialise, so a long animation would hold its buffer twice, and it would bring its
// own JSON library and stb_image into a module that needs neither.
//
// Morph targets. For one stretch of frames with one topology, the first frame is the base mesh and every
// later key frame K_i is a target K_i - base. The weights channel has a key at each key frame, with
// weight 1 on that key's target and 0 elsewhere (all 0 at the base), so LINEAR interpolation between
// consecutive keys shows exactly (1 - t) K_i + t K_i+1: the blend the fitting below checks. A key equal
// to the base, or to the key before it (a hold), reuses the base or that target instead of adding one.
//
// Choosing the keys is greedy and one pass: a frame extends the current segment (from the last key)
// when the straight blend from that key to it stays within the tolerance of every frame in between;
// otherwise the frame before it becomes a key. Each frame is compared with at most the frames since the
// last key, which are the only ones held in memory.
#include "export_common.hpp"

#include <sketchform/core/utf8.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/gltf.hpp>

// rapidjson in a namespace of its own: sf_io also compiles rapidjson (under cereal, io/project.cpp)
// with RAPIDJSON_ASSERT defined to throw, and the same inline templates compiled here with another
// definition would be an ODR violation.
#define RAPIDJSON_NAMESPACE sketchform_gltf_rapidjson
#define RAPIDJSON_NAMESPACE_BEGIN namespace sketchform_gltf_rapidjson {
#define RAPIDJSON_NAMESPACE_END }
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <unordered_map>

namespace sf {
namespace {

namespace fs = std::filesystem;
namespace json = sketchform_gltf_rapidjson;
using JsonWriter = json::Writer<json::StringBuffer>;

constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

// The most frames one fitted segment holds (see Stretch::offer).
constexpr std::size_t kMaxSegmentFrames = 512;

// ---------------------------------------------------------------------------------------------------
// The binary buffer and its accessors. Each accessor has a buffer view of its own, 4-byte aligned (the
// largest component here is 4 bytes), which keeps every accessor's offset valid without strides.

struct BufferView {
    std::size_t offset = 0;
    std::size_t length = 0;
    int target = 0;  // 0: none (animation data)
};

struct Accessor {
    std::size_t view = 0;
    int componentType = kFloat;
    std::size_t count = 0;
    const char* type = "SCALAR";
    std::vector<float> min, max;  // empty: not written
};

class Buffer {
public:
    // `count` elements of `components` floats each.
    std::size_t floats(const float* data, std::size_t count, int components, bool bounds, int target) {
        Accessor accessor;
        accessor.view = append(data, count * components * sizeof(float), target);
        accessor.count = count;
        accessor.type = components == 1   ? "SCALAR"
                        : components == 2 ? "VEC2"
                        : components == 3 ? "VEC3"
                                          : "VEC4";
        if (bounds && count > 0) {
            accessor.min.assign(data, data + components);
            accessor.max.assign(data, data + components);
            for (std::size_t i = 1; i < count; ++i) {
                for (int c = 0; c < components; ++c) {
                    const float v = data[i * components + c];
                    accessor.min[c] = std::min(accessor.min[c], v);
                    accessor.max[c] = std::max(accessor.max[c], v);
                }
            }
        }
        accessors_.push_back(std::move(accessor));
        return accessors_.size() - 1;
    }
    std::size_t vec3(const std::vector<glm::vec3>& data, bool bounds, int target = kArrayBuffer) {
        return floats(&data[0].x, data.size(), 3, bounds, target);
    }
    std::size_t vec2(const std::vector<glm::vec2>& data) {
        return floats(&data[0].x, data.size(), 2, false, kArrayBuffer);
    }
    // Indices as 16-bit when every one fits below 65535 (which glTF reserves), else 32-bit.
    std::size_t indices(const std::vector<std::uint32_t>& indices, std::size_t vertexCount) {
        Accessor accessor;
        accessor.count = indices.size();
        accessor.type = "SCALAR";
        if (vertexCount <= 65535) {
            std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
            accessor.componentType = kUnsignedShort;
            accessor.view = append(narrow.data(), narrow.size() * 2, kElementArrayBuffer);
        } else {
            accessor.componentType = kUnsignedInt;
            accessor.view = append(indices.data(), indices.size() * 4, kElementArrayBuffer);
        }
        accessors_.push_back(std::move(accessor));
        return accessors_.size() - 1;
    }

    // Whether accessor `accessor` holds exactly these `count` floats.
    [[nodiscard]] bool sameFloats(std::size_t accessor, const float* data, std::size_t count) const {
        const BufferView& view = views_[accessors_[accessor].view];
        return view.length == count * sizeof(float) &&
               std::memcmp(bytes_.data() + view.offset, data, view.length) == 0;
    }

    [[nodiscard]] const std::string& bytes() const { return bytes_; }
    [[nodiscard]] const std::vector<BufferView>& views() const { return views_; }
    [[nodiscard]] const std::vector<Accessor>& accessors() const { return accessors_; }

private:
    std::size_t append(const void* data, std::size_t size, int target) {
        bytes_.resize((bytes_.size() + 3) & ~std::size_t{3}, '\0');
        views_.push_back({bytes_.size(), size, target});
        bytes_.append(static_cast<const char*>(data), size);
        return views_.size() - 1;
    }

    std::string bytes_;
    std::vector<BufferView> views_;
    std::vector<Accessor> accessors_;
};

// ---------------------------------------------------------------------------------------------------
// How a ring mesh (geometry/mesh.hpp) maps to glTF vertices: the mesh's own vertices first, in order
// (so vertex k is the OBJ export's vertex k), then a copy of each ring's j = 0 vertex at v = 1 for the
// faces that close the ring (the UV seam), then a copy of each cap loop with the cap's flat normal.

struct Vertices {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> colours;  // COLOR_0, from a colour gradient (Mesh::colours), or empty
    [[nodiscard]] std::size_t bytes() const {
        return positions.size() * (2 * sizeof(glm::vec3) + sizeof(glm::vec2)) +
               colours.size() * sizeof(glm::vec3);
    }
};

struct Layout {
    std::uint32_t count = 0;  // the mesh's vertices
    std::uint32_t rings = 0;
    std::uint32_t perRing = 0;
    std::vector<std::uint32_t> startLoop, endLoop;
    std::uint32_t seamFirst = 0, startFirst = 0, endFirst = 0, total = 0;
    std::vector<std::uint32_t> indices;  // triangles, in glTF vertex numbers
    bool closed = false;                 // a closed surface: both ends capped or poles, or a closed profile
};

// Unit length for the validator, whatever the generator gave: a normal of a degenerate vertex (zero) is
// replaced by `fallback`.
glm::vec3 unit(glm::vec3 n, glm::vec3 fallback) {
    const float lengthSquared = glm::dot(n, n);
    if (std::abs(lengthSquared - 1.0f) < 1e-6f) return n;
    if (!(lengthSquared > 1e-24f) || !std::isfinite(lengthSquared)) return fallback;
    return n / std::sqrt(lengthSquared);
}

Result<Layout> makeLayout(const Mesh& mesh) {
    const MeshTopology& topology = *mesh.topology;
    Layout l;
    if (!topology.welds.empty()) {
        // Subdivided (surface/subdivide.hpp): its corners are already split where UVs differ, and every
        // face is a quad, so the vertices are the mesh's and the triangles the topology's.
        l.count = static_cast<std::uint32_t>(mesh.positions.size());
        if (mesh.normals.size() != l.count || mesh.uvs.size() != l.count ||
            topology.triangles.size() % 3 != 0 || !mesh.capTriangles.empty()) {
            return fail("its subdivided mesh does not have one normal and UV per corner");
        }
        for (const std::uint32_t v : topology.triangles) {
            if (v >= l.count) return fail("its mesh has a face index out of range");
        }
        l.closed = topology.closed;
        l.seamFirst = l.startFirst = l.endFirst = l.total = l.count;
        l.indices = topology.triangles;
        return l;
    }
    l.rings = topology.rings;
    l.perRing = topology.pointsPerRing;
    l.count = l.rings * l.perRing;
    if (l.perRing < 3 || l.rings < 2 || mesh.positions.size() != l.count || mesh.normals.size() != l.count ||
        mesh.uvs.size() != l.count || topology.triangles.size() % 3 != 0 ||
        mesh.capTriangles.size() % 3 != 0) {
        return fail("its mesh does not have rings x points-per-ring vertices with normals and UVs");
    }
    l.startLoop = topology.capStartLoop;
    l.endLoop = topology.capEndLoop;
    l.closed = topology.wrap ||
               ((!l.startLoop.empty() || topology.poleStart) && (!l.endLoop.empty() || topology.poleEnd));
    l.seamFirst = l.count;
    l.startFirst = l.seamFirst + l.rings;
    l.endFirst = l.startFirst + static_cast<std::uint32_t>(l.startLoop.size());
    l.total = l.endFirst + static_cast<std::uint32_t>(l.endLoop.size());

    l.indices.reserve(topology.triangles.size() + mesh.capTriangles.size());
    for (std::size_t t = 0; t < topology.triangles.size(); t += 3) {
        bool hasFirst = false;
        bool hasLast = false;
        for (std::size_t c = 0; c < 3; ++c) {
            const std::uint32_t v = topology.triangles[t + c];
            if (v >= l.count) return fail("its mesh has a face index out of range");
            hasFirst = hasFirst || v % l.perRing == 0;
            hasLast = hasLast || v % l.perRing == l.perRing - 1;
        }
        const bool seam = hasFirst && hasLast;  // a triangle of the quad from j = n-1 back to j = 0
        for (std::size_t c = 0; c < 3; ++c) {
            const std::uint32_t v = topology.triangles[t + c];
            l.indices.push_back(seam && v % l.perRing == 0 ? l.seamFirst + v / l.perRing : v);
        }
    }
    std::vector<std::int64_t> capSlot(l.count, -1);
    for (std::size_t i = 0; i < l.startLoop.size(); ++i) {
        if (l.startLoop[i] >= l.count) return fail("its mesh has a cap index out of range");
        capSlot[l.startLoop[i]] = l.startFirst + static_cast<std::int64_t>(i);
    }
    for (std::size_t i = 0; i < l.endLoop.size(); ++i) {
        if (l.endLoop[i] >= l.count) return fail("its mesh has a cap index out of range");
        capSlot[l.endLoop[i]] = l.endFirst + static_cast<std::int64_t>(i);
    }
    for (const std::uint32_t v : mesh.capTriangles) {
        if (v >= l.count || capSlot[v] < 0) return fail("its mesh has a cap triangle off the cap");
        l.indices.push_back(static_cast<std::uint32_t>(capSlot[v]));
    }
    return l;
}

// The mesh's vertices in the layout's order.
void fill(const Layout& l, const Mesh& mesh, Vertices& out) {
    out.positions.resize(l.total);
    out.normals.resize(l.total);
    out.uvs.resize(l.total);
    std::copy(mesh.positions.begin(), mesh.positions.end(), out.positions.begin());
    std::copy(mesh.uvs.begin(), mesh.uvs.end(), out.uvs.begin());
    for (std::uint32_t k = 0; k < l.count; ++k) out.normals[k] = unit(mesh.normals[k], {1.0f, 0.0f, 0.0f});
    const bool coloured = mesh.colours.size() == mesh.positions.size();
    if (coloured) {
        out.colours.resize(l.total);
        std::copy(mesh.colours.begin(), mesh.colours.end(), out.colours.begin());
    } else {
        out.colours.clear();
    }
    for (std::uint32_t i = 0; i < l.rings; ++i) {
        const std::uint32_t k = i * l.perRing;
        out.positions[l.seamFirst + i] = out.positions[k];
        out.normals[l.seamFirst + i] = out.normals[k];
        out.uvs[l.seamFirst + i] = {mesh.uvs[k].x, 1.0f};
        if (coloured) out.colours[l.seamFirst + i] = mesh.colours[k];
    }
    auto cap = [&](const std::vector<std::uint32_t>& loop, std::uint32_t first, glm::vec3 fallback) {
        if (loop.empty()) return;
        const glm::vec3 n = unit(io::newellNormal(mesh.positions, loop), fallback);
        for (std::size_t i = 0; i < loop.size(); ++i) {
            out.positions[first + i] = mesh.positions[loop[i]];
            out.normals[first + i] = n;
            out.uvs[first + i] = mesh.uvs[loop[i]];
            if (coloured) out.colours[first + i] = mesh.colours[loop[i]];
        }
    };
    // A cap collapsed to a point has no normal of its own: the axis, outwards, stands in.
    cap(l.startLoop, l.startFirst, {-1.0f, 0.0f, 0.0f});
    cap(l.endLoop, l.endFirst, {1.0f, 0.0f, 0.0f});
}

// Whether `mesh` has the faces of the stretch whose topology is `a` and cap triangles `caps`: the cap
// triangulation depends on the cap's shape (a cap that turns concave is ear-clipped anew), so a change
// there is a change of faces too.
bool sameFaces(const MeshTopology& a, const std::vector<std::uint32_t>& caps, const Mesh& mesh) {
    const MeshTopology& b = *mesh.topology;
    if (mesh.capTriangles != caps) return false;
    return &a == &b ||
           (a.rings == b.rings && a.pointsPerRing == b.pointsPerRing && a.triangles == b.triangles &&
            a.capStartLoop == b.capStartLoop && a.capEndLoop == b.capEndLoop);
}

bool sameVertices(const Vertices& a, const Vertices& b) {
    return &a == &b || (a.positions == b.positions && a.normals == b.normals);
}

// ---------------------------------------------------------------------------------------------------
// One stretch of frames with one topology: its base mesh, its keys and targets, and the frames held
// since the last key while the fitting decides where the next one goes.

using Shared = std::shared_ptr<const Vertices>;

struct Pending {
    int frame = 0;
    Shared vertices;
};

struct Target {
    std::size_t position = 0;
    std::size_t normal = 0;
    int frame = 0;
};

class PendingBudget {
public:
    void add(std::size_t bytes) {
        held_ += bytes;
        peak_ = std::max(peak_, held_);
    }
    void remove(std::size_t bytes) { held_ -= bytes; }
    [[nodiscard]] bool exceeded() const { return held_ > kMaxPendingFrameBytes; }
    [[nodiscard]] std::size_t peak() const { return peak_; }

private:
    std::size_t held_ = 0;
    std::size_t peak_ = 0;
};

struct Stretch {
    int first = 0;  // frame indices into the sampled frames, both included
    int last = 0;
    std::shared_ptr<const MeshTopology> topology;  // while the stretch is open (released by finish)
    std::vector<std::uint32_t> capTriangles;       // likewise
    Layout layout;                                 // its indices are released once written
    std::size_t triangles = 0;
    float tolerance = 0.0f;
    std::size_t indices = 0, position = 0, normal = 0, texcoord = 0;  // accessors of the base
    std::size_t colour = SIZE_MAX;  // COLOR_0 of the base, when it has a gradient
    Shared base;
    std::vector<int> keyFrames;   // the frames of the keys; the first is the base
    std::vector<int> keyTargets;  // per key: its target, or -1 for the base itself
    std::vector<Target> targets;
    std::size_t keyTimes = SIZE_MAX;  // accessor of the key times, made when first needed

    // Fitting state: the last key and the frames since.
    int anchorFrame = 0;
    Shared anchor;
    std::vector<Pending> pending;
    std::size_t pendingBytes = 0;
    std::unordered_multimap<std::size_t, std::size_t>
        targetsByHash;  // hash of a target's positions -> target

    void start(int frame, const Shared& vertices, Buffer& buffer, const GltfTolerance& tol) {
        first = last = frame;
        base = anchor = vertices;
        anchorFrame = frame;
        keyFrames = {frame};
        keyTargets = {-1};
        indices = buffer.indices(layout.indices, layout.total);
        triangles = layout.indices.size() / 3;
        layout.indices = {};
        position = buffer.vec3(vertices->positions, true);
        normal = buffer.vec3(vertices->normals, false);
        texcoord = buffer.vec2(vertices->uvs);
        colour = vertices->colours.empty() ? SIZE_MAX : buffer.vec3(vertices->colours, false);
        float extent = 0.0f;
        if (tol.relative) {
            glm::vec3 lo = vertices->positions[0], hi = lo;
            for (std::uint32_t k = 0; k < layout.count; ++k) {
                lo = glm::min(lo, vertices->positions[k]);
                hi = glm::max(hi, vertices->positions[k]);
            }
            const glm::vec3 size = hi - lo;
            extent = std::max({size.x, size.y, size.z});
        }
        // A component collapsed to a point still gets a usable (tiny) tolerance.
        tolerance = tol.relative ? tol.value * std::max(extent, 1e-6f) : tol.value;
    }

    // Whether blending linearly from the anchor to `vertices` at `frame` reproduces every pending frame.
    [[nodiscard]] bool fits(int frame, const Vertices& v) const {
        const float limit = tolerance * tolerance;
        const Vertices& a = *anchor;
        for (const Pending& p : pending) {
            const Vertices& g = *p.vertices;
            // A held pose shares one Vertices with the anchor (by pointer): nothing to compare. Equal
            // bytes under another pointer need no special case, the blend is exact for them too.
            if (&g == &a && &g == &v) continue;
            const float t =
                static_cast<float>(p.frame - anchorFrame) / static_cast<float>(frame - anchorFrame);
            for (std::uint32_t k = 0; k < layout.count; ++k) {
                const glm::vec3 d = a.positions[k] + (v.positions[k] - a.positions[k]) * t - g.positions[k];
                if (glm::dot(d, d) > limit) return false;
            }
        }
        return true;
    }

    void offer(int frame, const Shared& vertices, Buffer& buffer, PendingBudget& budget) {
        last = frame;
        if (!fits(frame, *vertices)) {
            commit(pending.back(), buffer);
            anchor = pending.back().vertices;
            anchorFrame = pending.back().frame;
            clearPending(budget);
        }
        // Consecutive frames with one mesh share their vertices, so a held pose costs nothing.
        if (pending.empty() || pending.back().vertices != vertices) {
            pendingBytes += vertices->bytes();
            budget.add(vertices->bytes());
        }
        pending.push_back({frame, vertices});
        // The budget bounds memory; the segment length bounds the work of fits(), which compares each
        // new frame with every pending one (a held pose would otherwise grow without end).
        if (budget.exceeded() || pending.size() >= kMaxSegmentFrames) {
            commit(pending.back(), buffer);
            anchor = pending.back().vertices;
            anchorFrame = pending.back().frame;
            clearPending(budget);
        }
    }

    // Closes the stretch: what it still holds of frames and faces goes, so a component whose topology
    // changes often does not keep every stretch's vertices until the end.
    void finish(Buffer& buffer, PendingBudget& budget) {
        if (!pending.empty()) commit(pending.back(), buffer);
        clearPending(budget);
        anchor.reset();
        base.reset();
        topology.reset();
        capTriangles = {};
        targetsByHash = {};
    }

    void clearPending(PendingBudget& budget) {
        budget.remove(pendingBytes);
        pendingBytes = 0;
        pending.clear();
    }

    void commit(const Pending& key, Buffer& buffer) {
        keyFrames.push_back(key.frame);
        if (sameVertices(*key.vertices, *base)) {
            keyTargets.push_back(-1);
        } else if (sameVertices(*key.vertices, *anchor)) {
            keyTargets.push_back(keyTargets.back());
        } else {
            std::vector<glm::vec3> dp(layout.total), dn(layout.total);
            for (std::uint32_t k = 0; k < layout.total; ++k) {
                dp[k] = key.vertices->positions[k] - base->positions[k];
                dn[k] = key.vertices->normals[k] - base->normals[k];
            }
            // A pose the animation returns to (a cycle) reuses its target: same bytes, same target.
            const std::size_t hash = std::hash<std::string_view>{}(
                std::string_view(reinterpret_cast<const char*>(dp.data()), dp.size() * sizeof(glm::vec3)));
            auto [match, end] = targetsByHash.equal_range(hash);
            for (; match != end; ++match) {
                const Target& t = targets[match->second];
                if (buffer.sameFloats(t.position, &dp[0].x, dp.size() * 3) &&
                    buffer.sameFloats(t.normal, &dn[0].x, dn.size() * 3)) {
                    break;
                }
            }
            if (match != end) {
                keyTargets.push_back(static_cast<int>(match->second));
                return;
            }
            Target target;
            target.position = buffer.vec3(dp, true);
            target.normal = buffer.vec3(dn, false);
            target.frame = key.frame;
            targets.push_back(target);
            targetsByHash.emplace(hash, targets.size() - 1);
            keyTargets.push_back(static_cast<int>(targets.size()) - 1);
        }
    }
};

// ---------------------------------------------------------------------------------------------------
// One component over the sampled frames.

struct Stream {
    const Component* component = nullptr;
    bool mirror = false;
    std::size_t source = 0;             // a mirror's source, as an index into the streams
    std::optional<std::size_t> parent;  // the parent's stream (a mirror has none)
    std::vector<glm::vec3> translation, scale;
    std::vector<glm::quat> rotation;
    std::vector<char> visible;   // the component's own visibility at each frame
    std::vector<int> stretchOf;  // the stretch drawn at each frame (a mirror: its source's); -1: none
    std::vector<Stretch> stretches;
    glm::vec3 colour{0.8f};
    std::uint64_t revision = 0;  // of the Evaluator's mesh behind `latest`
    Shared latest;
    std::string lastError;  // the last error reported, without its frame
    bool malformedReported = false;
    std::size_t node = 0;
    std::size_t material = SIZE_MAX;
};

glm::quat rotationOf(const Transform& t) {
    const glm::vec3 r = glm::radians(t.rotateDegrees);
    // Transform::matrix applies X, then Y, then Z: R = Rz Ry Rx.
    return glm::normalize(glm::angleAxis(r.z, glm::vec3(0, 0, 1)) * glm::angleAxis(r.y, glm::vec3(0, 1, 0)) *
                          glm::angleAxis(r.x, glm::vec3(1, 0, 0)));
}

// A mirror's world matrix as TRS, with the reflection as a negative scale on the mirror's axis. Exact
// unless the source's parents shear it (a non-uniform scale above a rotation), which TRS cannot hold;
// `exact` says which.
void decompose(const glm::mat4& m, int axis, glm::vec3& t, glm::quat& r, glm::vec3& s, bool& exact) {
    t = glm::vec3(m[3]);
    glm::mat3 a(m);
    s = {glm::length(a[0]), glm::length(a[1]), glm::length(a[2])};
    if (glm::determinant(a) < 0.0f) s[axis] = -s[axis];
    glm::mat3 rotation;
    for (int c = 0; c < 3; ++c) rotation[c] = s[c] != 0.0f ? a[c] / s[c] : glm::vec3(c == 0, c == 1, c == 2);
    r = glm::normalize(glm::quat_cast(rotation));
    const glm::mat3 back = glm::mat3_cast(r) * glm::mat3(s.x, 0, 0, 0, s.y, 0, 0, 0, s.z);
    float error = 0.0f, size = 1e-6f;
    for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) {
            error = std::max(error, std::abs(back[c][k] - a[c][k]));
            size = std::max(size, std::abs(a[c][k]));
        }
    }
    exact = error <= 1e-4f * size;
}

// ---------------------------------------------------------------------------------------------------
// JSON helpers.

void number(JsonWriter& w, float v) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;
    w.RawValue(text, static_cast<json::SizeType>(end - text), json::kNumberType);
}
void key(JsonWriter& w, const char* name) {
    w.Key(name);
}
// JSON strings must be UTF-8; names made in code or a file name may not be: each byte that does not
// start a well-formed sequence becomes '?' (core/utf8.hpp).
void string(JsonWriter& w, const std::string& s) {
    const std::string text = sanitizedUtf8(s);
    w.String(text.c_str(), static_cast<json::SizeType>(text.size()));
}
void floats(JsonWriter& w, const float* v, int n) {
    w.StartArray();
    for (int i = 0; i < n; ++i) number(w, v[i]);
    w.EndArray();
}
void index(JsonWriter& w, const char* name, std::size_t value) {
    w.Key(name);
    w.Uint64(value);
}

// A URI for a file name beside the .gltf: unreserved characters pass, others are percent-encoded.
std::string uriOf(const std::string& name) {
    std::string out;
    for (const char c : name) {
        const auto b = static_cast<unsigned char>(c);
        if ((b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z') || (b >= '0' && b <= '9') || c == '-' ||
            c == '.' || c == '_' || c == '~') {
            out += c;
        } else {
            static const char* hex = "0123456789ABCDEF";
            out += '%';
            out += hex[b >> 4];
            out += hex[b & 15];
        }
    }
    return out;
}

struct Sampler {
    std::size_t input = 0;
    std::size_t output = 0;
    const char* interpolation = "LINEAR";
};
struct Channel {
    std::size_t sampler = 0;
    std::size_t node = 0;
    const char* path = "translation";
};

struct NodeJson {
    std::string name;
    std::optional<std::string> component;  // extras: the component a node's mesh draws
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::optional<std::size_t> mesh;
    std::vector<std::size_t> children;
};

struct MeshJson {
    std::string name;
    const Stretch* stretch = nullptr;
    std::size_t material = 0;
};

bool lowerExtensionIs(const fs::path& path, const char* extension) {
    std::string e = path.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e == extension;
}

bool animatedDocument(const Document& document) {
    return std::any_of(document.components().begin(), document.components().end(),
                       [](const Component& c) { return !c.track.keys.empty(); });
}

// ---------------------------------------------------------------------------------------------------

class Exporter {
public:
    Exporter(const Document& document, const GltfOptions& options) : document_(document), options_(options) {}

    Result<GltfExportReport> run(const fs::path& path) {
        chooseFrames();
        makeStreams();
        Evaluator evaluator;
        for (std::size_t i = 0; i < frames_.size(); ++i) sample(evaluator, static_cast<int>(i));
        for (Stream& s : streams_) {
            for (Stretch& stretch : s.stretches) stretch.finish(buffer_, budget_);
        }
        for (Stream& s : streams_) {
            if (s.mirror) s.stretchOf = streams_[s.source].stretchOf;
        }
        buildScene();
        const std::string text = writeJson();
        return write(path, text);
    }

private:
    void chooseFrames() {
        if (options_.frame) {
            frames_ = {*options_.frame};
        } else if (options_.frames) {
            for (long long f = options_.frames->first; f <= options_.frames->last; ++f)
                frames_.push_back(static_cast<float>(f));
        } else if (animatedDocument(document_)) {
            const Timeline& t = document_.timeline();
            for (long long f = t.startFrame; f <= t.endFrame; ++f) frames_.push_back(static_cast<float>(f));
        } else {
            frames_ = {static_cast<float>(document_.timeline().startFrame)};
        }
        report_.frames = frames_.size();
    }

    void makeStreams() {
        const std::vector<Component>& components = document_.components();
        std::unordered_map<ComponentId, std::size_t> index;
        for (std::size_t k = 0; k < components.size(); ++k) index.emplace(components[k].id, k);
        streams_.resize(components.size());
        for (std::size_t k = 0; k < components.size(); ++k) {
            Stream& s = streams_[k];
            s.component = &components[k];
            s.node = k;
            if (components[k].mirrorOf != kNoComponent && index.contains(components[k].mirrorOf)) {
                s.mirror = true;
                s.source = index.at(components[k].mirrorOf);
            } else if (components[k].parent != kNoComponent && index.contains(components[k].parent)) {
                s.parent = index.at(components[k].parent);
            }
        }
    }

    void sample(Evaluator& evaluator, int i) {
        const float frame = frames_[static_cast<std::size_t>(i)];
        evaluator.evaluate(document_, frame, std::max(options_.threads, 1u));
        for (Stream& s : streams_) {
            const Component& c = *s.component;
            const Placement* placement = evaluator.placement(c.id);
            const Transform* local = evaluator.localTransform(c.id);
            // One line per component and message (not per frame): evaluation errors already name their
            // frame, so they are compared without it; generation errors do not.
            if (const std::string* error = evaluator.error(c.id);
                error && withoutFrame(*error) != s.lastError) {
                s.lastError = withoutFrame(*error);
                const bool named = error->starts_with("frame ") || frames_.size() == 1;
                report_.errors.push_back((named ? "" : "frame " + formatFrame(frame) + ": ") +
                                         io::reportLine(c, *error));
            } else if (!error) {
                s.lastError.clear();
            }
            if (s.mirror) {
                glm::vec3 t, sc;
                glm::quat r;
                bool exact = true;
                decompose(placement->world, c.mirrorAxis, t, r, sc, exact);
                if (!exact && !inexactReported_.contains(c.id)) {
                    inexactReported_.insert({c.id, true});
                    report_.warnings.push_back(
                        io::reportLine(c,
                                       "its source's parents shear it, which a glTF node "
                                       "cannot hold; it is exported approximately"));
                }
                s.translation.push_back(t);
                s.rotation.push_back(r);
                s.scale.push_back(sc);
            } else {
                s.translation.push_back(local->translate);
                s.rotation.push_back(rotationOf(*local));
                s.scale.push_back(local->scale);
            }
            // Keep rotations in one hemisphere, so clients that blend them linearly take the short way.
            if (s.rotation.size() > 1 &&
                glm::dot(s.rotation[s.rotation.size() - 2], s.rotation.back()) < 0.0f) {
                s.rotation.back() = -s.rotation.back();
            }
            if (i == 0) s.colour = placement->colour;
            s.visible.push_back(placement->visible ? 1 : 0);
            if (s.mirror) continue;
            const Mesh* mesh = evaluator.mesh(c.id);
            // A still leaves out the geometry of what it does not show (over several frames a hidden
            // component may show later, so its shape is kept).
            const bool shown = frames_.size() > 1 || placement->visible || shownByMirror(s, evaluator);
            s.stretchOf.push_back(shown && mesh && mesh->topology && !mesh->empty()
                                      ? offer(s, i, *mesh, evaluator.meshRevision(c.id))
                                      : -1);
        }
    }

    bool shownByMirror(const Stream& source, const Evaluator& evaluator) const {
        return std::any_of(streams_.begin(), streams_.end(), [&](const Stream& m) {
            return m.mirror && streams_[m.source].component == source.component &&
                   evaluator.placement(m.component->id)->visible;
        });
    }

    // "frame 12: the profile ..." without its "frame 12: ".
    static std::string withoutFrame(const std::string& message) {
        if (!message.starts_with("frame ")) return message;
        const std::size_t colon = message.find(": ");
        return colon == std::string::npos ? message : message.substr(colon + 2);
    }

    static std::string formatFrame(float frame) {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, frame).ptr;
        return std::string(text, end);
    }

    // Adds the frame's mesh to the component's current stretch, or starts a new one; returns the stretch
    // (-1 when the mesh is malformed).
    int offer(Stream& s, int i, const Mesh& mesh, std::uint64_t revision) {
        Stretch* current = s.stretches.empty() ? nullptr : &s.stretches.back();
        if (current && revision == s.revision && s.latest) {
            current->offer(i, s.latest, buffer_, budget_);
            return static_cast<int>(s.stretches.size()) - 1;
        }
        if (!current || !sameFaces(*current->topology, current->capTriangles, mesh)) {
            Result<Layout> layout = makeLayout(mesh);
            if (!layout) {
                if (!s.malformedReported)
                    report_.errors.push_back(io::reportLine(*s.component, layout.error().message));
                s.malformedReported = true;
                s.latest.reset();
                return -1;
            }
            if (current) current->finish(buffer_, budget_);
            s.stretches.emplace_back();
            current = &s.stretches.back();
            current->topology = mesh.topology;
            current->capTriangles = mesh.capTriangles;
            current->layout = std::move(*layout);
            auto vertices = std::make_shared<Vertices>();
            fill(current->layout, mesh, *vertices);
            s.latest = vertices;
            s.revision = revision;
            current->start(i, s.latest, buffer_, options_.tolerance);
            return static_cast<int>(s.stretches.size()) - 1;
        }
        auto vertices = std::make_shared<Vertices>();
        fill(current->layout, mesh, *vertices);
        s.latest = vertices;
        s.revision = revision;
        current->offer(i, s.latest, buffer_, budget_);
        return static_cast<int>(s.stretches.size()) - 1;
    }

    [[nodiscard]] bool animated() const { return frames_.size() > 1; }

    float timeOf(int i) const {
        return (frames_[static_cast<std::size_t>(i)] - frames_[0]) / document_.timeline().framesPerSecond;
    }

    std::size_t frameTimes() {
        if (frameTimes_ == SIZE_MAX) {
            std::vector<float> times(frames_.size());
            for (std::size_t i = 0; i < frames_.size(); ++i) times[i] = timeOf(static_cast<int>(i));
            frameTimes_ = buffer_.floats(times.data(), times.size(), 1, true, 0);
        }
        return frameTimes_;
    }

    void channel(std::size_t node, const char* path, std::size_t input, std::size_t output,
                 const char* interpolation) {
        samplers_.push_back({input, output, interpolation});
        channels_.push_back({samplers_.size() - 1, node, path});
    }

    // TRS channels for what changes over the frames.
    void transformChannels(const Stream& s, std::size_t node) {
        auto varies = [](const auto& values) {
            return std::any_of(values.begin(), values.end(),
                               [&](const auto& v) { return v != values.front(); });
        };
        if (varies(s.translation)) {
            channel(node, "translation", frameTimes(),
                    buffer_.floats(&s.translation[0].x, s.translation.size(), 3, false, 0), "LINEAR");
        }
        if (varies(s.rotation)) {
            std::vector<float> xyzw;
            xyzw.reserve(s.rotation.size() * 4);
            for (const glm::quat& q : s.rotation) xyzw.insert(xyzw.end(), {q.x, q.y, q.z, q.w});
            channel(node, "rotation", frameTimes(),
                    buffer_.floats(xyzw.data(), s.rotation.size(), 4, false, 0), "LINEAR");
        }
        if (varies(s.scale)) {
            channel(node, "scale", frameTimes(), buffer_.floats(&s.scale[0].x, s.scale.size(), 3, false, 0),
                    "LINEAR");
        }
    }

    void weightsChannel(Stretch& stretch, std::size_t node) {
        if (stretch.targets.empty() || !animated()) return;
        if (stretch.keyTimes == SIZE_MAX) {
            std::vector<float> times;
            for (int f : stretch.keyFrames) times.push_back(timeOf(f));
            stretch.keyTimes = buffer_.floats(times.data(), times.size(), 1, true, 0);
        }
        std::vector<float> weights(stretch.keyFrames.size() * stretch.targets.size(), 0.0f);
        for (std::size_t k = 0; k < stretch.keyTargets.size(); ++k) {
            if (stretch.keyTargets[k] >= 0)
                weights[k * stretch.targets.size() + static_cast<std::size_t>(stretch.keyTargets[k])] = 1.0f;
        }
        channel(node, "weights", stretch.keyTimes,
                buffer_.floats(weights.data(), weights.size(), 1, false, 0), "LINEAR");
    }

    std::size_t materialOf(Stream& s, const std::vector<Stretch>& geometry) {
        if (s.material == SIZE_MAX) {
            const bool closed = std::all_of(geometry.begin(), geometry.end(),
                                            [](const Stretch& st) { return st.layout.closed; });
            materials_.push_back({s.component->name, s.colour, !closed});
            s.material = materials_.size() - 1;
        }
        return s.material;
    }

    std::size_t meshFor(Stream& s, const std::vector<Stretch>& geometry, std::size_t k,
                        const std::string& name) {
        meshes_.push_back({name, &geometry[k], materialOf(s, geometry)});
        return meshes_.size() - 1;
    }

    void buildScene() {
        nodes_.resize(streams_.size());
        for (Stream& s : streams_) {
            NodeJson& n = nodes_[s.node];
            n.name = s.component->name;
            n.translation = s.translation[0];
            n.rotation = s.rotation[0];
            n.scale = s.scale[0];
            if (animated()) transformChannels(s, s.node);
            if (s.parent) {
                nodes_[streams_[*s.parent].node].children.push_back(s.node);
            } else {
                roots_.push_back(s.node);
            }
        }
        for (Stream& s : streams_) {
            std::vector<Stretch>& geometry = s.mirror ? streams_[s.source].stretches : s.stretches;
            if (geometry.empty()) continue;
            const std::size_t frames = frames_.size();
            auto shownIn = [&](std::size_t i, int k) { return s.visible[i] && s.stretchOf[i] == k; };
            bool always = geometry.size() == 1;
            for (std::size_t i = 0; i < frames && always; ++i) always = shownIn(i, 0);
            if (always) {
                nodes_[s.node].mesh = meshFor(s, geometry, 0, s.component->name);
                nodes_[s.node].component = s.component->name;
                weightsChannel(geometry[0], s.node);
                continue;
            }
            for (std::size_t k = 0; k < geometry.size(); ++k) {
                std::vector<float> scale(frames);
                bool ever = false;
                for (std::size_t i = 0; i < frames; ++i) {
                    scale[i] = shownIn(i, static_cast<int>(k)) ? 1.0f : 0.0f;
                    ever = ever || scale[i] != 0.0f;
                }
                if (!ever) continue;
                Stretch& stretch = geometry[k];
                NodeJson child;
                child.name = s.component->name;
                if (animated()) {
                    child.name += " [frames " +
                                  formatFrame(frames_[static_cast<std::size_t>(stretch.first)]) + "-" +
                                  formatFrame(frames_[static_cast<std::size_t>(stretch.last)]) + "]";
                }
                child.component = s.component->name;
                child.scale = glm::vec3(scale[0]);
                child.mesh = meshFor(s, geometry, k, child.name);
                nodes_.push_back(std::move(child));
                const std::size_t node = nodes_.size() - 1;
                nodes_[s.node].children.push_back(node);
                weightsChannel(stretch, node);
                if (!animated()) continue;
                // STEP keys only where the scale switches, and half a frame early: a player that asks
                // for frame f at f / fps in double precision lands just before the float key at f / fps
                // and would show the switch one frame late.
                std::vector<float> times, values;
                for (std::size_t i = 0; i < frames; ++i) {
                    if (i > 0 && scale[i] == scale[i - 1]) continue;
                    times.push_back(
                        i == 0 ? 0.0f
                               : 0.5f * (timeOf(static_cast<int>(i) - 1) + timeOf(static_cast<int>(i))));
                    values.insert(values.end(), {scale[i], scale[i], scale[i]});
                }
                if (times.size() < 2) continue;  // never switches: the node's own scale says it
                channel(node, "scale", buffer_.floats(times.data(), times.size(), 1, true, 0),
                        buffer_.floats(values.data(), times.size(), 3, false, 0), "STEP");
            }
        }
    }

    std::string writeJson() {
        json::StringBuffer text;
        JsonWriter w(text);
        w.StartObject();
        key(w, "asset");
        w.StartObject();
        key(w, "version");
        w.String("2.0");
        key(w, "generator");
        string(w, options_.generator);
        w.EndObject();
        index(w, "scene", 0);
        key(w, "scenes");
        w.StartArray();
        w.StartObject();
        if (!roots_.empty()) {
            key(w, "nodes");
            w.StartArray();
            for (std::size_t r : roots_) w.Uint64(r);
            w.EndArray();
        }
        w.EndObject();
        w.EndArray();

        if (!nodes_.empty()) {
            key(w, "nodes");
            w.StartArray();
            for (const NodeJson& n : nodes_) writeNode(w, n);
            w.EndArray();
        }
        if (!meshes_.empty()) {
            key(w, "meshes");
            w.StartArray();
            for (const MeshJson& m : meshes_) writeMesh(w, m);
            w.EndArray();
            key(w, "materials");
            w.StartArray();
            for (const Material& m : materials_) {
                w.StartObject();
                key(w, "name");
                string(w, m.name);
                key(w, "pbrMetallicRoughness");
                w.StartObject();
                key(w, "baseColorFactor");
                const float colour[4] = {m.colour.r, m.colour.g, m.colour.b, 1.0f};
                floats(w, colour, 4);
                key(w, "metallicFactor");
                number(w, 0.0f);
                key(w, "roughnessFactor");
                number(w, 0.6f);
                w.EndObject();
                if (m.doubleSided) {
                    key(w, "doubleSided");
                    w.Bool(true);
                }
                w.EndObject();
            }
            w.EndArray();
        }
        if (!channels_.empty()) {
            key(w, "animations");
            w.StartArray();
            w.StartObject();
            key(w, "name");
            string(w, options_.animationName);
            key(w, "channels");
            w.StartArray();
            for (const Channel& c : channels_) {
                w.StartObject();
                index(w, "sampler", c.sampler);
                key(w, "target");
                w.StartObject();
                index(w, "node", c.node);
                key(w, "path");
                w.String(c.path);
                w.EndObject();
                w.EndObject();
            }
            w.EndArray();
            key(w, "samplers");
            w.StartArray();
            for (const Sampler& s : samplers_) {
                w.StartObject();
                index(w, "input", s.input);
                key(w, "interpolation");
                w.String(s.interpolation);
                index(w, "output", s.output);
                w.EndObject();
            }
            w.EndArray();
            w.EndObject();
            w.EndArray();
        }
        if (!buffer_.bytes().empty()) {
            key(w, "buffers");
            w.StartArray();
            w.StartObject();
            index(w, "byteLength", buffer_.bytes().size());
            if (!binaryName_.empty()) {
                key(w, "uri");
                string(w, uriOf(binaryName_));
            }
            w.EndObject();
            w.EndArray();
            key(w, "bufferViews");
            w.StartArray();
            for (const BufferView& v : buffer_.views()) {
                w.StartObject();
                index(w, "buffer", 0);
                index(w, "byteOffset", v.offset);
                index(w, "byteLength", v.length);
                if (v.target != 0) index(w, "target", static_cast<std::size_t>(v.target));
                w.EndObject();
            }
            w.EndArray();
            key(w, "accessors");
            w.StartArray();
            for (const Accessor& a : buffer_.accessors()) {
                w.StartObject();
                index(w, "bufferView", a.view);
                index(w, "componentType", static_cast<std::size_t>(a.componentType));
                index(w, "count", a.count);
                key(w, "type");
                w.String(a.type);
                if (!a.min.empty()) {
                    key(w, "min");
                    floats(w, a.min.data(), static_cast<int>(a.min.size()));
                    key(w, "max");
                    floats(w, a.max.data(), static_cast<int>(a.max.size()));
                }
                w.EndObject();
            }
            w.EndArray();
        }
        w.EndObject();
        return std::string(text.GetString(), text.GetSize());
    }

    void writeNode(JsonWriter& w, const NodeJson& n) {
        w.StartObject();
        key(w, "name");
        string(w, n.name);
        if (n.translation != glm::vec3(0.0f)) {
            key(w, "translation");
            floats(w, &n.translation.x, 3);
        }
        if (n.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
            key(w, "rotation");
            const float xyzw[4] = {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w};
            floats(w, xyzw, 4);
        }
        if (n.scale != glm::vec3(1.0f)) {
            key(w, "scale");
            floats(w, &n.scale.x, 3);
        }
        if (n.mesh) index(w, "mesh", *n.mesh);
        if (!n.children.empty()) {
            key(w, "children");
            w.StartArray();
            for (std::size_t c : n.children) w.Uint64(c);
            w.EndArray();
        }
        if (n.component) {
            key(w, "extras");
            w.StartObject();
            key(w, "component");
            string(w, *n.component);
            w.EndObject();
        }
        w.EndObject();
    }

    void writeMesh(JsonWriter& w, const MeshJson& m) {
        const Stretch& s = *m.stretch;
        w.StartObject();
        key(w, "name");
        string(w, m.name);
        key(w, "primitives");
        w.StartArray();
        w.StartObject();
        key(w, "attributes");
        w.StartObject();
        index(w, "POSITION", s.position);
        index(w, "NORMAL", s.normal);
        index(w, "TEXCOORD_0", s.texcoord);
        if (s.colour != SIZE_MAX) index(w, "COLOR_0", s.colour);
        w.EndObject();
        index(w, "indices", s.indices);
        index(w, "material", m.material);
        index(w, "mode", 4);
        if (!s.targets.empty()) {
            key(w, "targets");
            w.StartArray();
            for (const Target& t : s.targets) {
                w.StartObject();
                index(w, "POSITION", t.position);
                index(w, "NORMAL", t.normal);
                w.EndObject();
            }
            w.EndArray();
        }
        w.EndObject();
        w.EndArray();
        if (!s.targets.empty()) {
            key(w, "weights");
            w.StartArray();
            for (std::size_t k = 0; k < s.targets.size(); ++k) number(w, 0.0f);
            w.EndArray();
            // Blender names its shape keys after these.
            key(w, "extras");
            w.StartObject();
            key(w, "targetNames");
            w.StartArray();
            for (const Target& t : s.targets)
                string(w, "frame " + formatFrame(frames_[static_cast<std::size_t>(t.frame)]));
            w.EndArray();
            w.EndObject();
        }
        w.EndObject();
    }

    Result<GltfExportReport> write(const fs::path& path, const std::string& text) {
        report_.nodes = nodes_.size();
        report_.meshes = meshes_.size();
        for (const Stream& s : streams_) {
            for (const Stretch& st : s.stretches) {
                report_.vertices += st.layout.total;
                report_.triangles += st.triangles;
                report_.morphTargets += st.targets.size();
            }
        }
        report_.channels = channels_.size();
        report_.peakPendingBytes = budget_.peak();
        const std::string& bin = buffer_.bytes();
        if (binaryName_.empty()) {
            // GLB: a 12-byte header, the JSON chunk padded with spaces, the BIN chunk padded with zeros.
            const std::size_t jsonPadded = (text.size() + 3) & ~std::size_t{3};
            const std::size_t binPadded = (bin.size() + 3) & ~std::size_t{3};
            const std::size_t total = 12 + 8 + jsonPadded + (bin.empty() ? 0 : 8 + binPadded);
            if (total > 0xffffffffu)
                return fail("cannot write ", path.string(), ": a .glb holds at most 4 GiB");
            auto u32 = [](std::string& out, std::uint32_t v) {
                for (int b = 0; b < 4; ++b) out += static_cast<char>((v >> (8 * b)) & 0xff);
            };
            std::string header;
            u32(header, 0x46546C67u);  // "glTF"
            u32(header, 2);
            u32(header, static_cast<std::uint32_t>(total));
            u32(header, static_cast<std::uint32_t>(jsonPadded));
            u32(header, 0x4E4F534Au);  // "JSON"
            std::string jsonTail(jsonPadded - text.size(), ' ');
            std::string binHeader;
            if (!bin.empty()) {
                u32(binHeader, static_cast<std::uint32_t>(binPadded));
                u32(binHeader, 0x004E4942u);  // "BIN\0"
            }
            const std::string binTail(bin.empty() ? 0 : binPadded - bin.size(), '\0');
            const std::array<std::string_view, 6> pieces = {header, text, jsonTail, binHeader, bin, binTail};
            if (auto written = writeFileAtomically(path, pieces); !written) return written.error();
            report_.bytes = total;
            return report_;
        }
        // Both files are staged (each written and flushed under a name of its own) before either replaces
        // anything, so a failure leaves the old pair as it was; then the .bin goes in, then the .gltf.
        // A .gltf reached through a link keeps its .bin beside the file it points to.
        std::error_code ec;
        const fs::path target = fs::is_symlink(path, ec) ? fs::weakly_canonical(path, ec) : path;
        fs::path binPath = target;
        binPath.replace_filename(binaryName_);
        auto staged = [](const fs::path& p) {
            fs::path s = p;
            s += ".staged";
            return s;
        };
        std::error_code ignored;
        bool binStaged = false, gltfStaged = false;  // only what this call wrote is removed again
        auto unstage = [&] {
            if (binStaged) fs::remove(staged(binPath), ignored);
            if (gltfStaged) fs::remove(staged(target), ignored);
        };
        if (fs::is_directory(target, ec))
            return fail("cannot write ", target.string(), ": it is a directory");
        if (!bin.empty()) {
            if (auto written = writeFileAtomically(staged(binPath), bin); !written) return written.error();
            binStaged = true;
        }
        if (auto written = writeFileAtomically(staged(target), text); !written) {
            unstage();
            return written.error();
        }
        gltfStaged = true;
        if (!bin.empty()) {
            fs::rename(staged(binPath), binPath, ec);
            if (ec) {
                unstage();
                return fail("cannot replace ", binPath.string(), ": ", ec.message());
            }
            report_.binary = binPath;
        }
        fs::rename(staged(target), target, ec);
        if (ec) {
            unstage();
            return fail("cannot replace ", target.string(), ": ", ec.message());
        }
        report_.bytes = text.size() + bin.size();
        return report_;
    }

public:
    void setBinaryName(std::string name) { binaryName_ = std::move(name); }

private:
    struct Material {
        std::string name;
        glm::vec3 colour;
        bool doubleSided = true;
    };

    const Document& document_;
    const GltfOptions& options_;
    std::vector<float> frames_;
    std::vector<Stream> streams_;
    Buffer buffer_;
    PendingBudget budget_;
    GltfExportReport report_;
    std::unordered_map<ComponentId, bool> inexactReported_;
    std::size_t frameTimes_ = SIZE_MAX;
    std::vector<NodeJson> nodes_;
    std::vector<std::size_t> roots_;
    std::vector<MeshJson> meshes_;
    std::vector<Material> materials_;
    std::vector<Sampler> samplers_;
    std::vector<Channel> channels_;
    std::string binaryName_;  // empty: .glb
};

}  // namespace

Result<void> validateGltfOptions(const Document& document, const GltfOptions& options) {
    const GltfTolerance& t = options.tolerance;
    if (!std::isfinite(t.value) || t.value <= 0.0f || (t.relative && t.value > 1.0f)) {
        return fail(
            "--tolerance needs a positive number of model units, or a percentage up to 100% of each "
            "component's size");
    }
    if (options.frame && options.frames) return fail("give a frame or a frame range, not both");
    if (options.frame && (!std::isfinite(*options.frame) || std::abs(*options.frame) > kMaxFrame)) {
        return fail("the frame must be a finite number within ", kMaxFrame);
    }
    const Timeline& timeline = document.timeline();
    const std::int64_t frames =
        options.frame                ? 1
        : options.frames             ? std::int64_t{options.frames->last} - options.frames->first + 1
        : animatedDocument(document) ? std::int64_t{timeline.endFrame} - timeline.startFrame + 1
                                     : 1;
    if (frames > static_cast<std::int64_t>(kMaxGltfFrames)) {
        return fail("cannot export ", frames, " frames as one glTF animation (at most ", kMaxGltfFrames,
                    ", where its float times stay exact enough); export a part with --frames A-B");
    }
    if (options.frames) {
        const GltfFrameRange r = *options.frames;
        if (r.first > r.last) return fail("the frame range ", r.first, "-", r.last, " runs backwards");
        if (r.first < timeline.startFrame || r.last > timeline.endFrame) {
            return fail("the frame range ", r.first, "-", r.last, " is outside the timeline (frames ",
                        timeline.startFrame, "-", timeline.endFrame, ")");
        }
    }
    return {};
}

Result<GltfExportReport> exportGltf(const Document& document, const fs::path& path,
                                    const GltfOptions& options) {
    const bool binary = lowerExtensionIs(path, ".glb");
    if (!binary && !lowerExtensionIs(path, ".gltf")) {
        return fail("cannot write ", path.string(),
                    ": a glTF file ends in .glb (binary) or .gltf (JSON and .bin)");
    }
    if (auto valid = validateGltfOptions(document, options); !valid) return valid.error();
    try {
        Exporter exporter(document, options);
        if (!binary) {
            fs::path bin = path.filename();
            bin.replace_extension(".bin");
            exporter.setBinaryName(bin.string());
        }
        return exporter.run(path);
    } catch (const std::bad_alloc&) {
        return fail("cannot export ", path.string(), ": out of memory");
    }
}

}  // namespace sf
