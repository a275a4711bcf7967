// glTF export (io/gltf.hpp): what the file holds, read back independently (gltf_reader.hpp), for static
// scenes, animation (transforms, visibility, morph targets within the tolerance, topology changes),
// mirrors, both file forms, and bad input. The real clients (the Khronos validator, three.js, Blender)
// are run on the same files by gltf_clients_test.cpp.
#include "io/gltf_reader.hpp"
#include "io/io_fixtures.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/anim/timeline.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/io/gltf.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace sf {
namespace {

using test::Gltf;
using test::ScratchDir;

Document example(const std::string& name) {
    Result<Document> doc =
        loadProject(std::string(SKETCHFORM_SOURCE_DIR) + "/assets/" + name + ".sketchform");
    EXPECT_TRUE(doc.ok()) << (doc ? "" : doc.error().message);
    return doc ? std::move(*doc) : Document{};
}

struct Exported {
    Gltf gltf;
    GltfExportReport report;
};

Exported exported(const Document& doc, const std::filesystem::path& path, const GltfOptions& options = {}) {
    Exported out;
    Result<GltfExportReport> report = exportGltf(doc, path, options);
    EXPECT_TRUE(report.ok()) << (report ? "" : report.error().message);
    if (!report) return out;
    out.report = *report;
    out.gltf = test::readGltf(path);
    return out;
}

GltfOptions withTolerance(float value, bool relative) {
    GltfOptions o;
    o.tolerance = {value, relative};
    return o;
}
GltfOptions atFrame(float frame) {
    GltfOptions o;
    o.frame = frame;
    return o;
}
GltfOptions overFrames(int first, int last) {
    GltfOptions o;
    o.frames = GltfFrameRange{first, last};
    return o;
}
GltfOptions onThreads(unsigned threads) {
    GltfOptions o;
    o.threads = threads;
    return o;
}

float largestSide(const std::vector<float>& lo, const std::vector<float>& hi) {
    return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

std::vector<float> numbers(const test::rj::Value& array) {
    std::vector<float> out;
    for (const auto& v : array.GetArray()) out.push_back(v.GetFloat());
    return out;
}

// What the file shows of component `name` at time t: the blended positions (in the component's own
// frame) of the first of its mesh nodes whose scale is not zero, and that mesh's extent (from its
// POSITION bounds). Empty when none is shown.
struct Shown {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    float extent = 0.0f;
    std::size_t targets = 0;
};
Shown shownAt(const Gltf& g, const std::string& name, float t) {
    for (const std::size_t node : g.meshNodes(name)) {
        const auto& n = g.at("nodes", node);
        std::vector<float> scale = n.HasMember("scale") ? numbers(n["scale"]) : std::vector<float>{1, 1, 1};
        if (auto sampler = g.channel(node, "scale")) scale = g.sample(*sampler, t);
        if (scale[0] == 0.0f && scale[1] == 0.0f && scale[2] == 0.0f) continue;
        const auto& mesh = g.at("meshes", n["mesh"].GetUint64());
        const auto& primitive = mesh["primitives"][0];
        const std::size_t position = primitive["attributes"]["POSITION"].GetUint64();
        Shown shown;
        shown.positions = g.vec3s(position);
        shown.indices = g.indices(primitive["indices"].GetUint64());
        const auto& accessor = g.at("accessors", position);
        shown.extent = largestSide(numbers(accessor["min"]), numbers(accessor["max"]));
        if (primitive.HasMember("targets")) {
            const auto& targets = primitive["targets"];
            shown.targets = targets.Size();
            std::vector<float> weights = numbers(mesh["weights"]);
            if (auto sampler = g.channel(node, "weights")) weights = g.sample(*sampler, t);
            EXPECT_EQ(weights.size(), targets.Size());
            for (std::size_t k = 0; k < targets.Size() && k < weights.size(); ++k) {
                if (weights[k] == 0.0f) continue;
                const std::vector<glm::vec3> delta =
                    g.vec3s(targets[static_cast<test::rj::SizeType>(k)]["POSITION"].GetUint64());
                for (std::size_t v = 0; v < shown.positions.size(); ++v)
                    shown.positions[v] += weights[k] * delta[v];
            }
        }
        return shown;
    }
    return {};
}

// Every frame of the exported range, for every component: glTF shows it exactly when the Evaluator
// has it visible with a mesh, and its blended positions are within `fraction` of its extent of the
// Evaluator's mesh. Returns the worst error as a fraction of the tolerance.
float checkEveryFrame(const Document& doc, const Gltf& g, int first, int last, float fraction) {
    Evaluator evaluator;
    float worst = 0.0f;
    std::set<std::string> names;
    for (const Component& c : doc.components()) names.insert(c.name);
    EXPECT_EQ(names.size(), doc.size()) << "the check finds components by name";
    for (int f = first; f <= last; ++f) {
        evaluator.evaluate(doc, static_cast<float>(f));
        const float t = static_cast<float>(f - first) / doc.timeline().framesPerSecond;
        for (const Component& c : doc.components()) {
            const Mesh* mesh = evaluator.mesh(c.id);
            const Shown shown = shownAt(g, c.name, t);
            const bool visible = evaluator.placement(c.id)->visible && mesh;
            EXPECT_EQ(!shown.positions.empty(), visible) << c.name << " at frame " << f;
            if (!visible || shown.positions.empty()) continue;
            EXPECT_GE(shown.positions.size(), mesh->vertexCount()) << c.name << " at frame " << f;
            if (shown.positions.size() < mesh->vertexCount()) continue;
            const float tolerance = fraction * std::max(shown.extent, 1e-6f);
            float error = 0.0f;
            for (std::size_t v = 0; v < mesh->vertexCount(); ++v) {
                error = std::max(error, glm::distance(shown.positions[v], mesh->positions[v]));
            }
            // The bound, and float rounding of base + weight x (key - base).
            const float bound = tolerance + 1e-6f * std::max(shown.extent, 1.0f);
            EXPECT_LE(error, bound) << c.name << " at frame " << f;
            worst = std::max(worst, error / tolerance);
            // The faces are the frame's own: triangle by triangle, corner by corner, where the renderer
            // draws them (the quads' triangles, then the caps', whose ear-clipping follows the shape).
            const std::vector<std::uint32_t>& quads = mesh->topology->triangles;
            const std::vector<std::uint32_t>& caps = mesh->capTriangles;
            EXPECT_EQ(shown.indices.size(), quads.size() + caps.size()) << c.name << " at frame " << f;
            if (shown.indices.size() != quads.size() + caps.size()) continue;
            std::size_t wrong = 0;
            for (std::size_t k = 0; k < shown.indices.size(); ++k) {
                const std::uint32_t mine = k < quads.size() ? quads[k] : caps[k - quads.size()];
                if (shown.indices[k] >= shown.positions.size() ||
                    glm::distance(shown.positions[shown.indices[k]], mesh->positions[mine]) > bound) {
                    ++wrong;
                }
            }
            EXPECT_EQ(wrong, 0u) << c.name << " at frame " << f << ": corners off the frame's own faces";
        }
    }
    return worst;
}

// ---------------------------------------------------------------------------------------------------

TEST(GltfExport, StaticSceneIsOneNodePerComponentInTheDocumentsHierarchy) {
    ScratchDir dir;
    const Document doc = example("default");
    const Exported e = exported(doc, dir / "default.glb");
    const Gltf& g = e.gltf;
    ASSERT_TRUE(g.ok);
    EXPECT_EQ(std::string(g.json["asset"]["version"].GetString()), "2.0");
    EXPECT_EQ(std::string(g.json["asset"]["generator"].GetString()).rfind("Sketchform", 0), 0u);
    EXPECT_EQ(g.count("animations"), 0u) << "an unanimated project has no animation";
    ASSERT_EQ(g.count("nodes"), doc.size());
    ASSERT_EQ(g.count("meshes"), doc.size());
    ASSERT_EQ(g.count("materials"), doc.size());
    std::set<std::size_t> roots;
    for (const auto& r : g.at("scenes", 0)["nodes"].GetArray()) roots.insert(r.GetUint64());
    for (const Component& c : doc.components()) {
        const std::optional<std::size_t> node = g.node(c.name);
        ASSERT_TRUE(node) << c.name;
        const auto& n = g.at("nodes", *node);
        ASSERT_TRUE(n.HasMember("mesh")) << c.name;
        EXPECT_EQ(std::string(g.at("meshes", n["mesh"].GetUint64())["name"].GetString()), c.name);
        // The parent's node lists it as a child; a root is in the scene.
        if (c.parent == kNoComponent) {
            EXPECT_TRUE(roots.contains(*node)) << c.name;
        } else {
            const auto& parent = g.at("nodes", *g.node(doc.find(c.parent)->name));
            ASSERT_TRUE(parent.HasMember("children"));
            const auto children = numbers(parent["children"]);
            EXPECT_NE(std::find(children.begin(), children.end(), static_cast<float>(*node)), children.end());
        }
        // TRS: the component's own transform.
        const glm::vec3 t = n.HasMember("translation")
                                ? glm::vec3(numbers(n["translation"])[0], numbers(n["translation"])[1],
                                            numbers(n["translation"])[2])
                                : glm::vec3(0.0f);
        const std::vector<float> r =
            n.HasMember("rotation") ? numbers(n["rotation"]) : std::vector<float>{0, 0, 0, 1};
        const glm::vec3 s = n.HasMember("scale") ? glm::vec3(numbers(n["scale"])[0], numbers(n["scale"])[1],
                                                             numbers(n["scale"])[2])
                                                 : glm::vec3(1.0f);
        const glm::mat4 trs = glm::translate(glm::mat4(1.0f), t) *
                              glm::mat4_cast(glm::quat(r[3], r[0], r[1], r[2])) *
                              glm::scale(glm::mat4(1.0f), s);
        const glm::mat4 own = c.transform.matrix();
        for (int col = 0; col < 4; ++col) {
            for (int row = 0; row < 4; ++row) EXPECT_NEAR(trs[col][row], own[col][row], 1e-5f) << c.name;
        }
        // Material: the colour, metallic-roughness.
        const auto& primitive = g.at("meshes", n["mesh"].GetUint64())["primitives"][0];
        const auto& material = g.at("materials", primitive["material"].GetUint64());
        const auto colour = numbers(material["pbrMetallicRoughness"]["baseColorFactor"]);
        EXPECT_FLOAT_EQ(colour[0], c.colour.r);
        EXPECT_FLOAT_EQ(colour[1], c.colour.g);
        EXPECT_FLOAT_EQ(colour[2], c.colour.b);
        EXPECT_FLOAT_EQ(colour[3], 1.0f);
        for (const char* attribute : {"POSITION", "NORMAL", "TEXCOORD_0"}) {
            EXPECT_TRUE(primitive["attributes"].HasMember(attribute)) << c.name << " " << attribute;
        }
        EXPECT_EQ(g.at("accessors", primitive["indices"].GetUint64())["componentType"].GetInt(), 5123)
            << "16-bit indices for a mesh under 65,536 vertices";
    }
    EXPECT_EQ(e.report.nodes, doc.size());
    EXPECT_EQ(e.report.frames, 1u);
    EXPECT_EQ(e.report.bytes, std::filesystem::file_size(dir / "default.glb"));
}

TEST(GltfExport, TrianglesAreTheRenderersAndVerticesKeepTheMeshOrder) {
    ScratchDir dir;
    for (const bool capped : {true, false}) {
        Document doc;
        Component vase = test::cappedLathe("Vase", 12);
        vase.lathe.capStart = vase.lathe.capEnd = capped;
        ASSERT_TRUE(doc.add(vase).ok());
        Mesh mesh;
        ASSERT_TRUE(generateComponent(doc.components()[0], mesh).ok());
        const Exported e = exported(doc, dir / "vase.glb");
        const Gltf& g = e.gltf;
        ASSERT_TRUE(g.ok);
        const auto& primitive = g.at("meshes", 0)["primitives"][0];
        EXPECT_EQ(primitive["mode"].GetInt(), 4);
        const std::vector<glm::vec3> p = g.vec3s(primitive["attributes"]["POSITION"].GetUint64());
        const std::vector<glm::vec3> n = g.vec3s(primitive["attributes"]["NORMAL"].GetUint64());
        const std::vector<float> uv = g.floats(primitive["attributes"]["TEXCOORD_0"].GetUint64());
        const std::vector<std::uint32_t> indices = g.indices(primitive["indices"].GetUint64());
        const MeshTopology& topology = *mesh.topology;
        EXPECT_EQ(indices.size(), topology.triangles.size() + mesh.capTriangles.size());
        // The mesh's vertices first, in order; then a seam copy per ring at v = 1; then the caps' copies.
        const std::size_t count = mesh.vertexCount();
        const std::size_t caps = topology.capStartLoop.size() + topology.capEndLoop.size();
        ASSERT_EQ(p.size(), count + topology.rings + caps);
        for (std::size_t k = 0; k < count; ++k) {
            EXPECT_EQ(p[k], mesh.positions[k]);
            EXPECT_NEAR(glm::distance(n[k], mesh.normals[k]), 0.0f, 1e-6f);
            EXPECT_EQ(uv[2 * k], mesh.uvs[k].x);
            EXPECT_EQ(uv[2 * k + 1], mesh.uvs[k].y);
        }
        for (std::size_t ring = 0; ring < topology.rings; ++ring) {
            EXPECT_EQ(p[count + ring], mesh.positions[ring * topology.pointsPerRing]);
            EXPECT_EQ(uv[2 * (count + ring) + 1], 1.0f) << "the seam column is at v = 1";
        }
        // Every triangle keeps its winding and its corners' positions; the quad closing each ring uses
        // the seam copy, so no triangle spans v from 0.9 back to 0.
        for (std::size_t t = 0; t < topology.triangles.size(); t += 3) {  // the side (caps span the ring)
            float lo = 1.0f, hi = 0.0f;
            for (std::size_t c = 0; c < 3; ++c) {
                ASSERT_LT(indices[t + c], p.size());
                lo = std::min(lo, uv[2 * indices[t + c] + 1]);
                hi = std::max(hi, uv[2 * indices[t + c] + 1]);
            }
            EXPECT_LE(hi - lo, 1.5f / static_cast<float>(topology.pointsPerRing) + 1e-6f)
                << "triangle " << t / 3;
        }
        for (std::size_t t = 0; t < topology.triangles.size(); ++t) {
            EXPECT_EQ(p[indices[t]], mesh.positions[topology.triangles[t]]);
        }
        // Cap vertices have the cap's flat normal, pointing out along the axis.
        for (std::size_t k = count + topology.rings; k < p.size(); ++k) {
            EXPECT_NEAR(glm::length(n[k]), 1.0f, 1e-5f);
            EXPECT_NEAR(std::abs(n[k].x), 1.0f, 1e-4f) << "a cap of a lathe along x faces along x";
        }
        const auto& material = g.at("materials", 0);
        EXPECT_EQ(material.HasMember("doubleSided") && material["doubleSided"].GetBool(), !capped)
            << "open ends show their inside";
    }
}

// A capped lathe whose profile ends on the axis at both ends: two poles.
Component poledEgg() {
    Component egg = test::cappedLathe("Egg", 16);
    egg.lathe.profile.points.clear();
    for (int k = 0; k <= 20; ++k) {
        const float a = 3.14159265f * static_cast<float>(k) / 20.0f;
        egg.lathe.profile.points.push_back({-std::cos(a), 0.7f * std::sin(a)});
    }
    return egg;
}

// A profile ending on the axis at both ends: the poles' fan triangles are in the file, each pole corner
// with its own UV (glTF has per-vertex attributes only, as at the seam), and merged by position the
// triangles are a closed surface, so the material is single-sided.
TEST(GltfExport, PolesAreFansAndTheSurfaceIsClosedWhenMergedByPosition) {
    ScratchDir dir;
    Document doc;
    Component egg = poledEgg();
    ASSERT_TRUE(doc.add(egg).ok());
    Mesh mesh;
    ASSERT_TRUE(generateComponent(doc.components()[0], mesh).ok());
    ASSERT_TRUE(mesh.topology->poleStart && mesh.topology->poleEnd);
    const Exported e = exported(doc, dir / "egg.glb");
    const Gltf& g = e.gltf;
    ASSERT_TRUE(g.ok);
    const auto& primitive = g.at("meshes", 0)["primitives"][0];
    const std::vector<glm::vec3> p = g.vec3s(primitive["attributes"]["POSITION"].GetUint64());
    const std::vector<std::uint32_t> indices = g.indices(primitive["indices"].GetUint64());
    EXPECT_EQ(indices.size(), mesh.topology->triangles.size());
    EXPECT_EQ(indices.size() / 3, 2 * mesh.topology->quadCount() + mesh.topology->fanCount());
    std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> edges;
    auto key = [](glm::vec3 v) { return std::array<float, 3>{v.x, v.y, v.z}; };
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        for (std::size_t c = 0; c < 3; ++c) {
            const glm::vec3 a = p[indices[t + c]], b = p[indices[t + (c + 1) % 3]];
            ASSERT_NE(a, b) << "triangle " << t / 3 << " has an edge of zero length";
            ++edges[{key(a), key(b)}];
        }
    }
    for (const auto& [edge, count] : edges) {
        EXPECT_EQ(count, 1) << "a directed edge used twice";
        EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "an edge without its twin: a hole";
    }
    const auto& material = g.at("materials", 0);
    EXPECT_FALSE(material.HasMember("doubleSided") && material["doubleSided"].GetBool())
        << "a closed surface shows no inside";
}

TEST(GltfExport, SubdividedComponentsAreWrittenAsTheirSubdividedSurface) {
    ScratchDir dir;
    Document doc;
    Component egg = poledEgg();
    egg.subdivision = 2;
    ASSERT_TRUE(doc.add(egg).ok());
    Mesh base, subdivided;
    ASSERT_TRUE(generateComponent(doc.components()[0], base).ok());
    ASSERT_TRUE(subdivide(base, 2, subdivided));
    const Exported e = exported(doc, dir / "egg.glb");
    const Gltf& g = e.gltf;
    ASSERT_TRUE(g.ok);
    EXPECT_TRUE(e.report.errors.empty()) << e.report.errors.front();
    const auto& primitive = g.at("meshes", 0)["primitives"][0];
    const std::vector<glm::vec3> p = g.vec3s(primitive["attributes"]["POSITION"].GetUint64());
    const std::vector<std::uint32_t> indices = g.indices(primitive["indices"].GetUint64());
    EXPECT_EQ(p.size(), subdivided.vertexCount());
    EXPECT_EQ(indices.size(), 6 * subdivided.topology->quadCount()) << "two triangles a quad, nothing else";
    for (std::size_t k = 0; k < p.size(); ++k) ASSERT_EQ(p[k], subdivided.positions[k]) << "vertex " << k;
    // Closed when merged by position, as the plain export is.
    std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> edges;
    auto key = [](glm::vec3 v) { return std::array<float, 3>{v.x, v.y, v.z}; };
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        for (std::size_t c = 0; c < 3; ++c)
            ++edges[{key(p[indices[t + c]]), key(p[indices[t + (c + 1) % 3]])}];
    }
    for (const auto& [edge, count] : edges) {
        EXPECT_EQ(count, 1) << "a directed edge used twice";
        EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "an edge without its twin: a hole";
    }
}

TEST(GltfExport, AGradientIsColour0AndOthersHaveNone) {
    ScratchDir dir;
    Document doc;
    Component egg = poledEgg();
    egg.lathe.along.colours = {
        {0.0f, {1.0f, 0.0f, 0.0f}}, {0.5f, {1.0f, 1.0f, 1.0f}}, {1.0f, {0.0f, 0.0f, 1.0f}}};
    ASSERT_TRUE(doc.add(egg).ok());
    Component smooth = egg;
    smooth.name = "Smooth";
    smooth.subdivision = 1;
    ASSERT_TRUE(doc.add(smooth).ok());
    Component plain = poledEgg();
    plain.name = "Plain";
    ASSERT_TRUE(doc.add(plain).ok());
    const Exported e = exported(doc, dir / "eggs.glb");
    const Gltf& g = e.gltf;
    ASSERT_TRUE(g.ok);
    for (std::size_t m = 0; m < 2; ++m) {
        SCOPED_TRACE(m == 0 ? "rings" : "subdivided");
        const auto& attributes = g.at("meshes", m)["primitives"][0]["attributes"];
        ASSERT_TRUE(attributes.HasMember("COLOR_0"));
        const std::vector<glm::vec3> colours = g.vec3s(attributes["COLOR_0"].GetUint64());
        const std::vector<glm::vec2> uvs = g.vec2s(attributes["TEXCOORD_0"].GetUint64());
        ASSERT_EQ(colours.size(), uvs.size());
        if (m == 1) {
            // Subdivided: the surface's own colours (surface/subdivide.hpp interpolates the rings').
            Mesh base, subdivided;
            ASSERT_TRUE(generateComponent(doc.components()[1], base).ok());
            ASSERT_TRUE(subdivide(base, 1, subdivided));
            EXPECT_EQ(colours, subdivided.colours);
            continue;
        }
        for (std::size_t k = 0; k < colours.size(); ++k) {
            // The gradient at the vertex's u: red to white to blue.
            const float u = std::clamp(uvs[k].x, 0.0f, 1.0f);
            const glm::vec3 want = u < 0.5f ? glm::vec3(1.0f, 2.0f * u, 2.0f * u)
                                            : glm::vec3(2.0f - 2.0f * u, 2.0f - 2.0f * u, 1.0f);
            ASSERT_NEAR(glm::distance(colours[k], want), 0.0f, 2e-3f) << "vertex " << k << " at u " << u;
        }
    }
    EXPECT_FALSE(g.at("meshes", 2)["primitives"][0]["attributes"].HasMember("COLOR_0"));
}

TEST(GltfExport, LargeMeshesUse32BitIndices) {
    ScratchDir dir;
    Document doc;
    Component big = test::cappedLathe("Big", 4096);
    big.lathe.sampleLength = 0.1f;  // 21 rings x 4096 = 86,016 vertices
    ASSERT_TRUE(doc.add(big).ok());
    const Exported e = exported(doc, dir / "big.glb");
    ASSERT_TRUE(e.gltf.ok);
    const auto& primitive = e.gltf.at("meshes", 0)["primitives"][0];
    EXPECT_EQ(e.gltf.at("accessors", primitive["indices"].GetUint64())["componentType"].GetInt(), 5125);
    EXPECT_GT(e.report.vertices, 65535u);
}

// The bound: blending the chosen targets reproduces every frame of every animated example.
TEST(GltfExport, MorphTargetsReproduceEveryFrameWithinTheTolerance) {
    ScratchDir dir;
    // Targets: the crab's legs bend with a sine easing, too far from linear for any frame to be skipped
    // at 0.1%; the porpoise's face needs a few; the run cycle only moves (two keys of transforms).
    for (const auto& [name, fewerTargetsThanFrames] : std::vector<std::pair<const char*, bool>>{
             {"crab", false}, {"porpoise", true}, {"run_cycle", false}}) {
        SCOPED_TRACE(name);
        const Document doc = example(name);
        const Exported e = exported(doc, dir / (std::string(name) + ".glb"));
        ASSERT_TRUE(e.gltf.ok);
        EXPECT_EQ(e.report.frames, static_cast<std::size_t>(frameCount(doc.timeline())));
        const float worst =
            checkEveryFrame(doc, e.gltf, doc.timeline().startFrame, doc.timeline().endFrame, 0.001f);
        if (fewerTargetsThanFrames) {
            EXPECT_GT(e.report.morphTargets, 0u);
            EXPECT_LT(e.report.morphTargets, e.report.frames);
            EXPECT_GT(worst, 0.05f) << "frames between keys are blends, close to the tolerance";
        }
    }
    EXPECT_EQ(exported(example("run_cycle"), dir / "moves.glb").report.morphTargets, 0u);
}

TEST(GltfExport, ALooserToleranceNeedsFewerTargetsAndStillHoldsItsBound) {
    ScratchDir dir;
    const Document doc = example("porpoise");
    const Exported tight = exported(doc, dir / "tight.glb", withTolerance(0.0005f, true));
    const Exported loose = exported(doc, dir / "loose.glb", withTolerance(0.01f, true));
    ASSERT_TRUE(tight.gltf.ok && loose.gltf.ok);
    EXPECT_LT(loose.report.morphTargets, tight.report.morphTargets);
    EXPECT_LT(loose.report.bytes, tight.report.bytes);
    const int first = doc.timeline().startFrame, last = doc.timeline().endFrame;
    checkEveryFrame(doc, loose.gltf, first, last, 0.01f);
    checkEveryFrame(doc, tight.gltf, first, last, 0.0005f);
    // An absolute tolerance in model units.
    const Exported absolute = exported(doc, dir / "absolute.glb", withTolerance(0.05f, false));
    ASSERT_TRUE(absolute.gltf.ok);
    EXPECT_LE(absolute.report.morphTargets, tight.report.morphTargets);
}

// The keys are the fewest the tolerance allows: a shortest-path search over every pair of frames (does
// the blend between frames i and j reproduce every frame between?) finds no shorter set of keys than
// the exporter's greedy choice, for every deforming component of two examples.
TEST(GltfExport, KeysAreTheFewestTheToleranceAllows) {
    ScratchDir dir;
    for (const char* name : {"synthetic", "crab"}) {
        SCOPED_TRACE(name);
        const Document doc = std::string(name) == "synthetic"
                                 ? syntheticScene({.components = 4, .profilePoints = 60, .pointsPerRing = 16})
                                 : example(name);
        const Exported e = exported(doc, dir / (std::string(name) + ".glb"));
        ASSERT_TRUE(e.gltf.ok);
        const int first = doc.timeline().startFrame;
        const int frames = static_cast<int>(frameCount(doc.timeline()));
        std::map<ComponentId, std::vector<std::vector<glm::vec3>>> shapes;
        Evaluator evaluator;
        for (int f = 0; f < frames; ++f) {
            evaluator.evaluate(doc, static_cast<float>(first + f));
            for (const Component& c : doc.components())
                shapes[c.id].push_back(evaluator.mesh(c.id)->positions);
        }
        std::size_t checked = 0;
        for (const Component& c : doc.components()) {
            const std::vector<std::vector<glm::vec3>>& s = shapes[c.id];
            const auto node = e.gltf.meshNodes(c.name);
            if (node.size() != 1) continue;  // one stretch of topology per component here
            const std::optional<std::size_t> sampler = e.gltf.channel(node[0], "weights");
            if (!sampler) continue;  // no targets: nothing deforms
            const auto& input =
                e.gltf.at("animations", 0)["samplers"][static_cast<test::rj::SizeType>(*sampler)]["input"];
            const std::size_t keys = e.gltf.at("accessors", input.GetUint64())["count"].GetUint64();
            glm::vec3 lo = s[0][0], hi = lo;
            for (const glm::vec3& p : s[0]) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            const float tolerance = 0.001f * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
            auto fits = [&](int i, int j) {
                for (int g = i + 1; g < j; ++g) {
                    const float t = static_cast<float>(g - i) / static_cast<float>(j - i);
                    for (std::size_t k = 0; k < s[g].size(); ++k) {
                        const glm::vec3 d = s[i][k] + (s[j][k] - s[i][k]) * t - s[g][k];
                        if (glm::dot(d, d) > tolerance * tolerance) return false;
                    }
                }
                return true;
            };
            std::vector<int> fewest(static_cast<std::size_t>(frames), std::numeric_limits<int>::max());
            fewest[0] = 1;
            for (int j = 1; j < frames; ++j) {
                for (int i = 0; i < j; ++i) {
                    if (fewest[static_cast<std::size_t>(i)] + 1 < fewest[static_cast<std::size_t>(j)] &&
                        fits(i, j)) {
                        fewest[static_cast<std::size_t>(j)] = fewest[static_cast<std::size_t>(i)] + 1;
                    }
                }
            }
            EXPECT_EQ(keys, static_cast<std::size_t>(fewest.back())) << c.name;
            ++checked;
        }
        EXPECT_GT(checked, 0u);
    }
}

TEST(GltfExport, StaticComponentsHaveNoChannelsAndMovingOnesNoTargets) {
    ScratchDir dir;
    Document doc;
    const ComponentId still = *doc.add(test::cappedLathe("Still"));
    Component moving = test::cappedLathe("Moving");
    Key a{1.0f, {moving.lathe, moving.sweep, moving.transform, moving.colour, true}, {}};
    Key b = a;
    b.frame = 10.0f;
    b.inputs.transform.translate = {3.0f, 0.0f, 0.0f};
    b.inputs.transform.rotateDegrees = {0.0f, 90.0f, 0.0f};
    moving.track.keys = {a, b};
    const ComponentId movingId = *doc.add(moving);
    doc.setTimeline({24.0f, 1, 10, false});
    const Exported e = exported(doc, dir / "moving.glb");
    ASSERT_TRUE(e.gltf.ok);
    const Gltf& g = e.gltf;
    const std::size_t stillNode = *g.node("Still"), movingNode = *g.node("Moving");
    for (const char* path : {"translation", "rotation", "scale", "weights"}) {
        EXPECT_FALSE(g.channel(stillNode, path)) << "a static component has no " << path << " channel";
    }
    EXPECT_TRUE(g.channel(movingNode, "translation"));
    EXPECT_TRUE(g.channel(movingNode, "rotation"));
    EXPECT_FALSE(g.channel(movingNode, "scale")) << "its scale does not change";
    EXPECT_FALSE(g.channel(movingNode, "weights"));
    EXPECT_EQ(e.report.morphTargets, 0u) << "a component that only moves has no morph targets";
    EXPECT_EQ(e.report.channels, 2u);
    // At frame 5 (t = 4 / 24), the node is where the Evaluator puts it.
    Evaluator evaluator;
    evaluator.evaluate(doc, 5.0f);
    const std::vector<float> t = g.sample(*g.channel(movingNode, "translation"), 4.0f / 24.0f);
    EXPECT_NEAR(t[0], evaluator.localTransform(movingId)->translate.x, 1e-5f);
    const std::vector<float> q = g.sample(*g.channel(movingNode, "rotation"), 4.0f / 24.0f);
    const glm::quat expected = glm::quat_cast(evaluator.localTransform(movingId)->matrix());
    EXPECT_NEAR(std::abs(glm::dot(glm::quat(q[3], q[0], q[1], q[2]), expected)), 1.0f, 1e-5f);
    (void)still;
}

TEST(GltfExport, VisibilityIsAStepScaleOnTheComponentsMeshNode) {
    ScratchDir dir;
    Document doc;
    Component blinking = test::cappedLathe("Blinking");
    Key a{1.0f, {blinking.lathe, blinking.sweep, blinking.transform, blinking.colour, true}, {}};
    Key b = a;
    b.frame = 5.0f;
    b.inputs.visible = false;
    blinking.track.keys = {a, b};
    const ComponentId parent = *doc.add(blinking);
    Component child = test::cappedLathe("Child");
    child.parent = parent;
    ASSERT_TRUE(doc.add(child).ok());
    doc.setTimeline({24.0f, 1, 8, false});
    const Exported e = exported(doc, dir / "blink.glb");
    ASSERT_TRUE(e.gltf.ok);
    const Gltf& g = e.gltf;
    const auto& component = g.at("nodes", *g.node("Blinking"));
    EXPECT_FALSE(component.HasMember("mesh")) << "the mesh hangs below, so hiding it does not hide the child";
    EXPECT_FALSE(g.channel(*g.node("Blinking"), "scale"));
    const std::vector<std::size_t> meshNodes = g.meshNodes("Blinking");
    ASSERT_EQ(meshNodes.size(), 1u);
    const std::optional<std::size_t> scale = g.channel(meshNodes[0], "scale");
    ASSERT_TRUE(scale);
    EXPECT_STREQ(g.at("animations", 0)["samplers"][static_cast<test::rj::SizeType>(*scale)]["interpolation"]
                     .GetString(),
                 "STEP");
    // Visible through frame 2, hidden from frame 3 (flags switch halfway between keys 1 and 5).
    EXPECT_EQ(g.sample(*scale, 1.0f / 24.0f)[0], 1.0f);
    EXPECT_EQ(g.sample(*scale, 2.0f / 24.0f)[0], 0.0f);
    EXPECT_EQ(g.sample(*scale, 7.0f / 24.0f)[0], 0.0f);
    checkEveryFrame(doc, g, 1, 8, 0.001f);
}

TEST(GltfExport, ATopologyChangeStartsAMeshNodeOfItsOwn) {
    ScratchDir dir;
    Document doc;
    Component growing = test::cappedLathe("Growing", 8);
    Key a{1.0f, {growing.lathe, growing.sweep, growing.transform, growing.colour, true}, {}};
    Key b = a;
    b.frame = 9.0f;
    b.inputs.lathe.pointsPerRing = 24;  // no constant topology: the vertex count changes between keys
    b.inputs.lathe.profile.points.back().y = 2.0f;
    growing.track.keys = {a, b};
    ASSERT_TRUE(doc.add(growing).ok());
    doc.setTimeline({24.0f, 1, 9, false});
    const Exported e = exported(doc, dir / "growing.glb");
    ASSERT_TRUE(e.gltf.ok);
    const std::vector<std::size_t> stretches = e.gltf.meshNodes("Growing");
    EXPECT_GT(stretches.size(), 2u) << "points per ring steps through several counts";
    std::set<std::size_t> counts;
    for (const std::size_t node : stretches) {
        EXPECT_TRUE(e.gltf.channel(node, "scale")) << "each stretch switches on and off";
        const auto& mesh = e.gltf.at("meshes", e.gltf.at("nodes", node)["mesh"].GetUint64());
        counts.insert(
            e.gltf.at("accessors", mesh["primitives"][0]["attributes"]["POSITION"].GetUint64())["count"]
                .GetUint64());
    }
    EXPECT_EQ(counts.size(), stretches.size()) << "one mesh per topology";
    checkEveryFrame(doc, e.gltf, 1, 9, 0.001f);
}

TEST(GltfExport, AMirrorIsAReflectedNodeDrawingItsSourcesAccessors) {
    ScratchDir dir;
    Document doc;
    Component arm = test::cappedLathe("Arm");
    arm.transform.translate = {2.0f, 1.0f, 0.5f};
    arm.transform.rotateDegrees = {0.0f, 0.0f, 30.0f};
    arm.colour = {1.0f, 0.0f, 0.0f};
    const ComponentId source = *doc.add(arm);
    Component mirror;
    mirror.name = "Other arm";
    mirror.kind = arm.kind;
    mirror.lathe = arm.lathe;
    mirror.mirrorOf = source;
    mirror.colour = {0.0f, 0.0f, 1.0f};
    const ComponentId mirrorId = *doc.add(mirror);
    const Exported e = exported(doc, dir / "mirror.glb");
    ASSERT_TRUE(e.gltf.ok);
    const Gltf& g = e.gltf;
    const auto& node = g.at("nodes", *g.node("Other arm"));
    const std::vector<float> s = numbers(node["scale"]);
    EXPECT_LT(s[0] * s[1] * s[2], 0.0f) << "a reflection: clients flip its winding by the determinant";
    // Its TRS is the mirror's world matrix.
    const std::vector<float> t = numbers(node["translation"]), r = numbers(node["rotation"]);
    const glm::mat4 trs = glm::translate(glm::mat4(1.0f), glm::vec3(t[0], t[1], t[2])) *
                          glm::mat4_cast(glm::quat(r[3], r[0], r[1], r[2])) *
                          glm::scale(glm::mat4(1.0f), glm::vec3(s[0], s[1], s[2]));
    const glm::mat4 world = doc.worldMatrix(mirrorId);
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(trs[col][row], world[col][row], 1e-5f);
    }
    const auto& mine = g.at("meshes", node["mesh"].GetUint64())["primitives"][0];
    const auto& theirs = g.at("meshes", g.at("nodes", *g.node("Arm"))["mesh"].GetUint64())["primitives"][0];
    EXPECT_EQ(mine["attributes"]["POSITION"].GetUint64(), theirs["attributes"]["POSITION"].GetUint64())
        << "no copy of the geometry";
    EXPECT_EQ(mine["indices"].GetUint64(), theirs["indices"].GetUint64()) << "and the same winding";
    EXPECT_NE(mine["material"].GetUint64(), theirs["material"].GetUint64()) << "but its own colour";
    EXPECT_TRUE(e.report.errors.empty());
}

TEST(GltfExport, StillAtAFrameIsThePoseWithoutAnimation) {
    ScratchDir dir;
    const Document doc = example("porpoise");
    const Exported e = exported(doc, dir / "pose.glb", atFrame(20.0f));
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_EQ(e.gltf.count("animations"), 0u);
    EXPECT_EQ(e.report.morphTargets, 0u);
    Evaluator evaluator;
    evaluator.evaluate(doc, 20.0f);
    for (const Component& c : doc.components()) {
        const Shown shown = shownAt(e.gltf, c.name, 0.0f);
        ASSERT_FALSE(shown.positions.empty()) << c.name;
        const Mesh& mesh = *evaluator.mesh(c.id);
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
            ASSERT_EQ(shown.positions[v], mesh.positions[v]) << c.name;
    }
}

TEST(GltfExport, FrameRangeIsASubAnimationStartingAtTimeZero) {
    ScratchDir dir;
    const Document doc = example("crab");
    const Exported e = exported(doc, dir / "part.glb", overFrames(5, 12));
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_EQ(e.report.frames, 8u);
    checkEveryFrame(doc, e.gltf, 5, 12, 0.001f);
}

TEST(GltfExport, GltfFormWritesItsBufferBeside) {
    ScratchDir dir;
    const Document doc = example("run_cycle");
    const Exported e = exported(doc, dir / "run cycle.gltf");
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_EQ(std::string(e.gltf.at("buffers", 0)["uri"].GetString()), "run%20cycle.bin");
    EXPECT_EQ(e.report.binary, dir / "run cycle.bin");
    EXPECT_EQ(e.report.bytes, std::filesystem::file_size(dir / "run cycle.gltf") +
                                  std::filesystem::file_size(dir / "run cycle.bin"));
    checkEveryFrame(doc, e.gltf, doc.timeline().startFrame, doc.timeline().endFrame, 0.001f);
    // The same content as the binary form.
    const Exported glb = exported(doc, dir / "run_cycle.glb");
    EXPECT_EQ(glb.gltf.bin.substr(0, e.gltf.bin.size()), e.gltf.bin);
}

TEST(GltfExport, SameBytesOnAnyThreadCount) {
    ScratchDir dir;
    const Document doc = example("crab");
    ASSERT_TRUE(exportGltf(doc, dir / "one.glb", onThreads(1)).ok());
    ASSERT_TRUE(exportGltf(doc, dir / "two.glb", onThreads(2)).ok());
    EXPECT_TRUE(test::readBytes(dir / "one.glb") == test::readBytes(dir / "two.glb"));
}

TEST(GltfExport, SyntheticSceneExports) {
    ScratchDir dir;
    const Document doc = syntheticScene({.components = 3, .profilePoints = 40, .pointsPerRing = 16});
    const Exported e = exported(doc, dir / "synthetic.glb");
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_EQ(e.report.frames, static_cast<std::size_t>(frameCount(doc.timeline())));
    checkEveryFrame(doc, e.gltf, doc.timeline().startFrame, doc.timeline().endFrame, 0.001f);
}

// ---------------------------------------------------------------------------------------------------
// Bad input: a message, and nothing written.

TEST(GltfExport, RejectsOtherExtensions) {
    ScratchDir dir;
    const Document doc = example("vase");
    for (const char* name : {"vase.obj", "vase.glbx", "vase", "vase.gl"}) {
        Result<GltfExportReport> r = exportGltf(doc, dir / name);
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_NE(r.error().message.find(".glb"), std::string::npos) << r.error().message;
    }
    EXPECT_TRUE(exportGltf(doc, dir / "upper.GLB").ok()) << "extensions are case-insensitive";
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"upper.GLB"});
}

TEST(GltfExport, RejectsToleranceThatIsNotAPositiveNumber) {
    ScratchDir dir;
    const Document doc = example("porpoise");
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const GltfTolerance t : std::vector<GltfTolerance>{{0.0f, true},
                                                            {-0.1f, true},
                                                            {nan, true},
                                                            {inf, false},
                                                            {1.5f, true},
                                                            {0.0f, false},
                                                            {-1.0f, false}}) {
        Result<GltfExportReport> r = exportGltf(doc, dir / "out.glb", withTolerance(t.value, t.relative));
        ASSERT_FALSE(r.ok()) << t.value;
        EXPECT_NE(r.error().message.find("--tolerance"), std::string::npos) << r.error().message;
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(GltfExport, RejectsFramesOutsideTheTimeline) {
    ScratchDir dir;
    const Document doc = example("crab");  // frames 1-24
    for (const GltfFrameRange range :
         {GltfFrameRange{0, 10}, GltfFrameRange{20, 25}, GltfFrameRange{12, 3}}) {
        Result<GltfExportReport> r = exportGltf(doc, dir / "out.glb", overFrames(range.first, range.last));
        ASSERT_FALSE(r.ok()) << range.first << "-" << range.last;
        EXPECT_NE(r.error().message.find("frame range"), std::string::npos) << r.error().message;
    }
    EXPECT_FALSE(exportGltf(doc, dir / "out.glb", atFrame(std::numeric_limits<float>::quiet_NaN())).ok());
    EXPECT_TRUE(dir.entries().empty());
}

TEST(GltfExport, UnwritablePathLeavesNothingBehind) {
    ScratchDir dir;
    const Document doc = example("vase");
    Result<GltfExportReport> missing = exportGltf(doc, dir / "missing" / "vase.glb");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("No such file or directory"), std::string::npos)
        << missing.error().message;
    // A .gltf that cannot be written takes its .bin with it.
    std::filesystem::create_directory(dir / "taken.gltf");
    Result<GltfExportReport> taken = exportGltf(doc, dir / "taken.gltf");
    ASSERT_FALSE(taken.ok());
    EXPECT_NE(taken.error().message.find("directory"), std::string::npos) << taken.error().message;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.gltf"});
    if (::geteuid() != 0) {  // root writes anywhere
        std::filesystem::create_directory(dir / "locked");
        std::filesystem::permissions(dir / "locked",
                                     std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
        EXPECT_FALSE(exportGltf(doc, dir / "locked" / "vase.glb").ok());
    }
}

TEST(GltfExport, ComponentThatFailsToGenerateIsLeftOutWithAMessage) {
    ScratchDir dir;
    Document doc;
    Component broken = test::cappedLathe("Broken");
    broken.lathe.profile.points.resize(1);
    ASSERT_TRUE(doc.add(broken).ok());
    ASSERT_TRUE(doc.add(test::cappedLathe("Shown")).ok());
    const Exported e = exported(doc, dir / "out.glb");
    ASSERT_TRUE(e.gltf.ok);
    ASSERT_EQ(e.report.errors.size(), 1u);
    EXPECT_EQ(e.report.errors[0].rfind("Broken: ", 0), 0u) << e.report.errors[0];
    EXPECT_FALSE(e.gltf.at("nodes", *e.gltf.node("Broken")).HasMember("mesh"));
    EXPECT_TRUE(e.gltf.at("nodes", *e.gltf.node("Shown")).HasMember("mesh"));
    EXPECT_EQ(e.report.meshes, 1u);
}

TEST(GltfExport, AStillLeavesOutHiddenComponentsButKeepsTheirChildren) {
    ScratchDir dir;
    Document doc;
    Component hidden = test::cappedLathe("Hidden");
    hidden.visible = false;
    const ComponentId parent = *doc.add(hidden);
    Component child = test::cappedLathe("Child");
    child.parent = parent;
    ASSERT_TRUE(doc.add(child).ok());
    const Exported e = exported(doc, dir / "hidden.glb");
    ASSERT_TRUE(e.gltf.ok);
    const auto& node = e.gltf.at("nodes", *e.gltf.node("Hidden"));
    EXPECT_FALSE(node.HasMember("mesh"));
    ASSERT_TRUE(node.HasMember("children")) << "the child stays in the hierarchy, shown";
    EXPECT_TRUE(e.gltf.at("nodes", *e.gltf.node("Child")).HasMember("mesh"));
    EXPECT_EQ(e.report.meshes, 1u);
    EXPECT_EQ(e.gltf.count("accessors"), 4u) << "no geometry is written for what is not shown";
}

// A star-shaped (concave) capped cross section that twists: the caps' ear-clipping changes with the
// shape, and each frame must still show its own cap triangles.
TEST(GltfExport, CapsThatChangeTheirTriangulationGetMeshesOfTheirOwn) {
    ScratchDir dir;
    Document doc;
    Component star = test::cappedLathe("Star", 10);
    Polyline a, b;
    a.closed = b.closed = true;
    for (int i = 0; i < 10; ++i) {
        const float angle = 6.2831853f * static_cast<float>(i) / 10.0f;
        a.points.emplace_back((i % 2 ? 0.35f : 1.0f) * std::cos(angle),
                              (i % 2 ? 0.35f : 1.0f) * std::sin(angle));
        const float twisted = angle + (i % 2 ? 0.45f : 0.0f);
        b.points.emplace_back((i % 2 ? 0.6f : 1.0f) * std::cos(twisted),
                              (i % 2 ? 0.6f : 1.0f) * std::sin(twisted));
    }
    star.lathe.crossSections = {{0.0f, a}};
    Key first{1.0f, {star.lathe, star.sweep, star.transform, star.colour, true}, {}};
    Key last = first;
    last.frame = 12.0f;
    last.inputs.lathe.crossSections = {{0.0f, b}};
    star.track.keys = {first, last};
    star.track.constantTopology = true;
    ASSERT_TRUE(doc.add(star).ok());
    doc.setTimeline({24.0f, 1, 12, false});
    const Exported e = exported(doc, dir / "star.glb");
    ASSERT_TRUE(e.gltf.ok);
    checkEveryFrame(doc, e.gltf, 1, 12, 0.001f);
    // The evaluator's cap triangulation does change over these frames, so the check above meant it.
    Evaluator evaluator;
    std::set<std::vector<std::uint32_t>> triangulations;
    for (int f = 1; f <= 12; ++f) {
        evaluator.evaluate(doc, static_cast<float>(f));
        triangulations.insert(evaluator.mesh(doc.components()[0].id)->capTriangles);
    }
    EXPECT_GT(triangulations.size(), 1u);
    EXPECT_GE(e.gltf.meshNodes("Star").size(), 2u) << "a new triangulation is a new mesh";
}

// A pose the animation returns to is the same target, not a new one.
TEST(GltfExport, APoseThatReturnsReusesItsTarget) {
    ScratchDir dir;
    Document doc;
    Component c = test::cappedLathe("Breathing", 12);
    Key k1{1.0f, {c.lathe, c.sweep, c.transform, c.colour, true}, {}};
    k1.easing.kind = EasingKind::Stepped;
    Key k2 = k1, k3 = k1, k4 = k1;
    k2.frame = 3.0f;
    k2.inputs.lathe.profile.points[1].y = 1.5f;
    k3.frame = 5.0f;
    k3.inputs.lathe.profile.points[1].y = 2.0f;
    k4.frame = 7.0f;
    k4.inputs.lathe.profile.points[1].y = 1.5f;  // k2's pose again
    c.track.keys = {k1, k2, k3, k4};
    c.track.constantTopology = true;  // one mesh: the poses are targets of it
    ASSERT_TRUE(doc.add(c).ok());
    doc.setTimeline({24.0f, 1, 8, false});
    const Exported e = exported(doc, dir / "breathing.glb");
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_EQ(e.report.meshes, 1u);
    EXPECT_EQ(e.report.morphTargets, 2u) << "two shapes besides the base";
    checkEveryFrame(doc, e.gltf, 1, 8, 0.001f);
}

TEST(GltfExport, AFailedGltfWriteLeavesThePreviousPairAsItWas) {
    ScratchDir dir;
    const Document doc = example("run_cycle");
    ASSERT_TRUE(exportGltf(doc, dir / "out.gltf").ok());
    const std::string gltf = test::readBytes(dir / "out.gltf"), bin = test::readBytes(dir / "out.bin");
    std::filesystem::create_directory(dir / "out.gltf.staged");  // the .gltf cannot be staged
    const Result<GltfExportReport> failed = exportGltf(example("crab"), dir / "out.gltf");
    ASSERT_FALSE(failed.ok());
    EXPECT_TRUE(test::readBytes(dir / "out.gltf") == gltf);
    EXPECT_TRUE(test::readBytes(dir / "out.bin") == bin) << "the .bin was not replaced without its .gltf";
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.bin", "out.gltf", "out.gltf.staged"}));
}

TEST(GltfExport, AShearedMirrorIsWrittenWithAWarningNotAnError) {
    ScratchDir dir;
    Document doc;
    Component body = test::cappedLathe("Body");
    body.transform.scale = {3.0f, 1.0f, 1.0f};
    const ComponentId bodyId = *doc.add(body);
    Component arm = test::cappedLathe("Arm");
    arm.parent = bodyId;
    arm.transform.rotateDegrees = {0.0f, 0.0f, 40.0f};  // under a non-uniform scale: a shear
    const ComponentId armId = *doc.add(arm);
    Component mirror;
    mirror.name = "Other arm";
    mirror.kind = arm.kind;
    mirror.lathe = arm.lathe;
    mirror.mirrorOf = armId;
    ASSERT_TRUE(doc.add(mirror).ok());
    const Exported e = exported(doc, dir / "sheared.glb");
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_TRUE(e.report.errors.empty());
    ASSERT_EQ(e.report.warnings.size(), 1u);
    EXPECT_NE(e.report.warnings[0].find("Other arm"), std::string::npos) << e.report.warnings[0];
}

TEST(GltfExport, RefusesMoreFramesThanOneAnimationHolds) {
    ScratchDir dir;
    Document doc;
    Component c = test::cappedLathe("Long");
    Key a{1.0f, {c.lathe, c.sweep, c.transform, c.colour, true}, {}};
    Key b = a;
    b.frame = 2'000'000.0f;
    b.inputs.transform.translate.x = 1.0f;
    c.track.keys = {a, b};
    ASSERT_TRUE(doc.add(c).ok());
    doc.setTimeline({24.0f, 1, 2'000'000, false});
    const Result<GltfExportReport> r = exportGltf(doc, dir / "long.glb");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("--frames"), std::string::npos) << r.error().message;
    EXPECT_TRUE(dir.entries().empty());
    EXPECT_TRUE(exportGltf(doc, dir / "part.glb", overFrames(1, 600)).ok()) << "a part of it is fine";
}

TEST(GltfExport, NamesThatAreNotUtf8StillMakeValidJson) {
    ScratchDir dir;
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("bad \xff\xfe name \xc3")).ok());
    GltfOptions options;
    options.animationName = "\xed\xa0\x80";  // a surrogate
    const Exported e = exported(doc, dir / "names.glb", options);
    ASSERT_TRUE(e.gltf.ok) << "rapidjson parses it";
    EXPECT_EQ(std::string(e.gltf.at("nodes", 0)["name"].GetString()), "bad ?? name ?");
}

TEST(GltfExport, EmptyDocumentIsAValidEmptyFile) {
    ScratchDir dir;
    const Exported e = exported(Document{}, dir / "empty.glb");
    ASSERT_TRUE(e.gltf.ok);
    EXPECT_EQ(e.gltf.count("nodes"), 0u);
    EXPECT_EQ(e.gltf.count("buffers"), 0u);
}

}  // namespace
}  // namespace sf
