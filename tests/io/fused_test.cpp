// The fused export (io/fused.hpp): the OBJ reads back with the mesh's counts, positions and colours;
// the GLB passes the Khronos glTF validator; Blender imports the fused crab OBJ and reports every edge
// manifold (issue 15's "done when").
#include "io/io_fixtures.hpp"

#include <sketchform/io/fused.hpp>
#include <sketchform/io/project.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

namespace sf {
namespace {

using test::ScratchDir;

const std::string kSource = SKETCHFORM_SOURCE_DIR;

// An example fused at the default voxel, once per test program (several tests write the crab).
const FusedMesh& fusedExample(const std::string& name) {
    static std::map<std::string, FusedMesh> made;
    if (auto it = made.find(name); it != made.end()) return it->second;
    Result<Document> doc = loadProject(kSource + "/assets/" + name + ".sketchform");
    EXPECT_TRUE(doc.ok());
    Result<FuseReport> report = doc ? fuseDocument(*doc) : Result<FuseReport>(Error{"not loaded"});
    EXPECT_TRUE(report.ok()) << report.error().message;
    return made[name] = report ? std::move(report->mesh) : FusedMesh{};
}

std::string quote(const std::string& text) {
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

int run(const std::string& command, const std::filesystem::path& log) {
    const int status = std::system((command + " > " + quote(log.string()) + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FusedObj, ReadsBackWithTheMeshsCountsPositionsAndColours) {
    const FusedMesh& mesh = fusedExample("crab");
    ASSERT_FALSE(mesh.positions.empty());
    ScratchDir dir;
    ASSERT_TRUE(writeFused(mesh, dir / "crab.obj").ok());
    std::istringstream in(test::slurp(dir / "crab.obj"));
    std::size_t v = 0, vn = 0, quads = 0, triangles = 0, objects = 0;
    std::set<std::tuple<float, float, float>> colours;
    for (std::string line; std::getline(in, line);) {
        std::istringstream fields(line);
        std::string tag;
        fields >> tag;
        if (tag == "v") {
            float x, y, z, r, g, b;
            ASSERT_TRUE(fields >> x >> y >> z >> r >> g >> b) << line;
            ASSERT_LT(v, mesh.positions.size());
            // Written shortest-round-trip: the very same floats.
            EXPECT_EQ(glm::vec3(x, y, z), mesh.positions[v]);
            EXPECT_EQ(glm::vec3(r, g, b), mesh.colours[v]);
            colours.emplace(r, g, b);
            ++v;
        } else if (tag == "vn") {
            ++vn;
        } else if (tag == "f") {
            std::size_t corners = 0;
            for (std::string corner; fields >> corner; ++corners) {
                const std::size_t slashes = corner.find("//");
                ASSERT_NE(slashes, std::string::npos) << line;
                const std::size_t index = std::stoul(corner.substr(0, slashes));
                ASSERT_GE(index, 1u);
                ASSERT_LE(index, mesh.positions.size());
                ASSERT_EQ(corner.substr(slashes + 2), corner.substr(0, slashes));
            }
            ASSERT_TRUE(corners == 3 || corners == 4) << line;
            (corners == 4 ? quads : triangles) += 1;
        } else if (tag == "o") {
            ++objects;
        }
    }
    EXPECT_EQ(objects, 1u);
    EXPECT_EQ(v, mesh.positions.size());
    EXPECT_EQ(vn, mesh.positions.size());
    EXPECT_EQ(quads, mesh.quadCount());
    EXPECT_EQ(triangles, mesh.triangleCount());
    // The crab's components have several colours, and each shows somewhere.
    EXPECT_GE(colours.size(), 3u);
}

TEST(FusedExport, RefusesOtherExtensionsAndLeavesTheOldFile) {
    const FusedMesh& mesh = fusedExample("vase");
    ScratchDir dir;
    for (const char* name : {"x.gltf", "x.ply", "x"}) {
        Result<void> r = writeFused(mesh, dir / name);
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_NE(r.error().message.find(".glb"), std::string::npos) << r.error().message;
        EXPECT_FALSE(std::filesystem::exists(dir / name));
    }
    EXPECT_TRUE(fusedExtensionSupported("A.OBJ"));
    EXPECT_TRUE(fusedExtensionSupported("a.Glb"));
    // Unwritable: a directory where the file would go.
    std::filesystem::create_directories(dir / "taken.obj" / "inside");
    EXPECT_FALSE(writeFused(mesh, dir / "taken.obj").ok());
}

TEST(FusedGlb, PassesTheKhronosValidator) {
    ASSERT_EQ(std::system("command -v node >/dev/null 2>&1"), 0)
        << "Node.js is not installed; run cmake/install-deps.sh (it installs Debian's nodejs and npm)";
    ASSERT_TRUE(std::filesystem::exists(kSource + "/tests/gltf/node_modules/gltf-validator/package.json"))
        << "the npm package gltf-validator is missing from tests/gltf/node_modules; run "
           "cmake/install-deps.sh";
    ScratchDir dir;
    std::vector<std::filesystem::path> files;
    // The crab (32-bit indices) and the pot at a coarse voxel (under 65,536 vertices: 16-bit indices).
    files.push_back(dir / "crab.glb");
    const FusedMesh& crab = fusedExample("crab");
    ASSERT_GT(crab.positions.size(), 65535u);
    ASSERT_TRUE(writeFused(crab, files.back()).ok());
    Result<Document> pot = loadProject(kSource + "/assets/pot.sketchform");
    ASSERT_TRUE(pot.ok());
    FuseParams coarse;
    coarse.voxelSize = 0.1f;
    coarse.smoothIterations = 4;
    Result<FuseReport> small = fuseDocument(*pot, coarse);
    ASSERT_TRUE(small.ok()) << small.error().message;
    ASSERT_LE(small->mesh.positions.size(), 65535u);
    files.push_back(dir / "pot.glb");
    ASSERT_TRUE(writeFused(small->mesh, files.back(), "Sketchform \"test\"").ok());

    // The layout: a glb header, a JSON chunk naming COLOR_0, a binary chunk.
    const std::string bytes = test::slurp(files.back());
    ASSERT_GE(bytes.size(), 28u);
    std::uint32_t header[5];
    std::memcpy(header, bytes.data(), sizeof header);
    EXPECT_EQ(header[0], 0x46546C67u);
    EXPECT_EQ(header[2], bytes.size());
    EXPECT_NE(bytes.find("\"COLOR_0\":2"), std::string::npos);
    EXPECT_NE(bytes.find("\"componentType\":5123"), std::string::npos);  // 16-bit indices

    std::string command = "node " + quote(kSource + "/tests/gltf/validate.mjs");
    for (const auto& f : files) command.append(1, ' ').append(quote(f.string()));  // GCC bug 105651
    const int status = run(command, dir / "validator.log");
    const std::string log = test::slurp(dir / "validator.log");
    EXPECT_EQ(status, 0) << log;
    for (const auto& f : files) {
        EXPECT_NE(log.find(f.string() + ": 0 errors, 0 warnings"), std::string::npos) << f << "\n" << log;
    }
}

// Issue 15's "done when": the fused crab is one closed mesh that Blender reports as manifold.
TEST(FusedObj, BlenderImportsTheFusedCrabWithEveryEdgeManifold) {
    if (std::system("command -v blender >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "Blender is not installed (no `blender` on PATH; SKETCHFORM_NO_BLENDER=1 skips it)";
    }
    const FusedMesh& mesh = fusedExample("crab");
    ScratchDir dir;
    ASSERT_TRUE(writeFused(mesh, dir / "crab.obj").ok());
    const std::string command = "blender -b --factory-startup --python-exit-code 1 --python " +
                                quote(kSource + "/tests/io/blender_fused_check.py") + " -- " +
                                quote((dir / "crab.obj").string());
    const int status = run(command, dir / "blender.log");
    const std::string log = test::slurp(dir / "blender.log");
    ASSERT_EQ(status, 0) << log;
    const std::size_t at = log.find("SKETCHFORM_FUSED ");
    ASSERT_NE(at, std::string::npos) << log;
    EXPECT_EQ(log.find("SKETCHFORM_FUSED ", at + 1), std::string::npos) << "more than one object:\n" << log;
    const std::string line = log.substr(at, log.find('\n', at) - at);
    auto field = [&](const std::string& name) -> long {
        std::string key(1, ' ');  // appended: g++ 12 warns falsely on " " + name (GCC bug 105651)
        key.append(name).append(1, '=');
        const std::size_t p = line.find(key);
        return p == std::string::npos ? -1 : std::stol(line.substr(p + name.size() + 2));
    };
    EXPECT_EQ(field("vertices"), static_cast<long>(mesh.positions.size())) << line;
    EXPECT_EQ(field("faces"), static_cast<long>(mesh.faceCount())) << line;
    EXPECT_EQ(field("quads"), static_cast<long>(mesh.quadCount())) << line;
    EXPECT_GT(field("edges"), 0) << line;
    EXPECT_EQ(field("manifold_edges"), field("edges")) << line;
    EXPECT_EQ(field("nonmanifold_edges"), 0) << line;
    EXPECT_EQ(field("colour_attributes"), 1) << line;
}

}  // namespace
}  // namespace sf
