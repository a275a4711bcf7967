// Runs the real `sketchform` executable, as a user would, on the assets and on broken inputs.
#include "run_process.hpp"

#include <sketchform/io/project.hpp>
#include <sketchform/scene/document.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#ifndef SKETCHFORM_EXE
#error "SKETCHFORM_EXE must be the path of the built sketchform executable (tests/cli/CMakeLists.txt)"
#endif

namespace sf {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::ProcessResult;
using test::ScratchDir;

const fs::path kAssets = fs::path(SKETCHFORM_SOURCE_DIR) / "assets";

ProcessResult sketchform(const std::vector<std::string>& args, const fs::path& cwd = {}) {
    return test::runProcess(SKETCHFORM_EXE, args, cwd);
}

std::vector<fs::path> assetFiles() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(kAssets)) {
        if (entry.path().extension() == ".sketchform") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// The line of `info` output that describes component `id`, or "" when there is none.
std::string componentLine(const std::string& out, ComponentId id) {
    std::istringstream lines(out);
    const std::string prefix = "  [" + std::to_string(id) + "] ";
    for (std::string line; std::getline(lines, line);) {
        if (line.starts_with(prefix)) {
            return line;
        }
    }
    return {};
}

struct Counts {
    std::size_t vertices = 0;
    std::size_t faces = 0;
    bool found = false;
};

Counts parseCounts(const std::string& line) {
    static const std::regex pattern(R"((\d+) vertices, (\d+) faces)");
    std::smatch match;
    if (!std::regex_search(line, match, pattern)) {
        return {};
    }
    return {std::stoul(match[1].str()), std::stoul(match[2].str()), true};
}

struct ObjStats {
    std::size_t objects = 0;
    std::size_t vertices = 0;
    std::size_t faces = 0;
    std::size_t smallestFace = 0;  // fewest vertices in any face line
    std::size_t triangles = 0;     // face lines of three vertices
};

ObjStats readObj(const fs::path& path) {
    std::ifstream in(path);
    ObjStats stats;
    stats.smallestFace = std::size_t(-1);
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("o ")) {
            ++stats.objects;
        } else if (line.starts_with("v ")) {
            ++stats.vertices;
        } else if (line.starts_with("f ")) {
            ++stats.faces;
            std::istringstream refs(line.substr(2));
            std::size_t count = 0;
            for (std::string ref; refs >> ref;) {
                ++count;
            }
            stats.smallestFace = std::min(stats.smallestFace, count);
            if (count == 3) ++stats.triangles;
        }
    }
    return stats;
}

std::size_t visibleCount(const Document& doc) {
    return static_cast<std::size_t>(std::count_if(doc.components().begin(), doc.components().end(),
                                                  [](const Component& c) { return c.visible; }));
}

void expectUsageError(const ProcessResult& result, const std::string& mentions) {
    EXPECT_TRUE(result.exited) << "killed by a signal";
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_TRUE(contains(result.err, mentions)) << result.err;
    EXPECT_TRUE(contains(result.err, "--help")) << result.err;
}

void expectFailure(const ProcessResult& result, const std::string& mentions) {
    EXPECT_TRUE(result.exited) << "killed by a signal";
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, mentions)) << result.err;
}

// A project with one good lathe and one sweep whose outline is nowhere near its central curve, so the
// sweep's rays never hit it.
Document documentWithABrokenComponent() {
    Document doc;
    Component good;
    good.name = "Good lathe";
    good.kind = ComponentKind::Lathe;
    good.lathe.profile.points = {{0.0f, 1.0f}, {1.0f, 1.2f}, {2.0f, 1.0f}};
    good.lathe.pointsPerRing = 16;
    EXPECT_TRUE(doc.add(good).ok());

    Component bad;
    bad.name = "Lost sweep";
    bad.kind = ComponentKind::Sweep;
    for (int i = 0; i < 32; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / 32.0f;
        bad.sweep.bounding.points.push_back({std::cos(a), std::sin(a)});
    }
    bad.sweep.bounding.closed = true;
    bad.sweep.central.points = {{5.0f, 0.0f}, {6.0f, 0.0f}, {8.0f, 0.0f}};
    EXPECT_TRUE(doc.add(bad).ok());
    return doc;
}

TEST(Cli, HelpPrintsUsageAndExitsZero) {
    for (const char* flag : {"--help", "-h"}) {
        const ProcessResult result = sketchform({flag});
        EXPECT_EQ(result.exitCode, 0) << flag;
        EXPECT_TRUE(result.out.starts_with("Usage:")) << result.out;
        EXPECT_TRUE(contains(result.out, "sketchform info FILE"));
        EXPECT_TRUE(contains(result.out, "sketchform export FILE -o OUT.obj"));
        EXPECT_TRUE(result.err.empty()) << result.err;
    }
}

TEST(Cli, VersionPrintsTheProjectVersion) {
    const ProcessResult result = sketchform({"--version"});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_EQ(result.out, std::string("sketchform ") + SKETCHFORM_EXPECTED_VERSION + "\n");
    EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST(Cli, InfoListsEveryComponentOfEveryAssetWithItsCounts) {
    const std::vector<fs::path> files = assetFiles();
    ASSERT_GE(files.size(), 4u);
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        Result<Document> doc = loadProject(file);
        ASSERT_TRUE(doc.ok()) << doc.error().message;

        const ProcessResult result = sketchform({"info", file.string()});
        EXPECT_EQ(result.exitCode, 0) << result.err;
        EXPECT_TRUE(result.err.empty()) << result.err;
        EXPECT_FALSE(contains(result.out, "error")) << result.out;

        std::size_t vertexSum = 0;
        for (const Component& component : doc->components()) {
            const std::string line = componentLine(result.out, component.id);
            ASSERT_FALSE(line.empty()) << "no line for " << component.name << " in\n" << result.out;
            EXPECT_TRUE(contains(line, "\"" + component.name + "\" " + toString(component.kind))) << line;
            EXPECT_TRUE(contains(line, "bounds (")) << line;

            Mesh mesh;
            ASSERT_TRUE(generateComponent(component, mesh).ok());
            const Counts counts = parseCounts(line);
            ASSERT_TRUE(counts.found) << line;
            EXPECT_GT(counts.vertices, 0u);
            EXPECT_GT(counts.faces, 0u);
            EXPECT_EQ(counts.vertices, mesh.vertexCount()) << line;
            EXPECT_EQ(counts.faces, mesh.faceCount()) << line;
            vertexSum += counts.vertices;
            if (component.parent != kNoComponent) {
                EXPECT_TRUE(contains(line, "child of [" + std::to_string(component.parent) + "]")) << line;
            }
        }
        EXPECT_TRUE(contains(result.out, "\ntotal: ")) << result.out;
        EXPECT_TRUE(contains(result.out, ", " + std::to_string(vertexSum) + " vertices")) << result.out;
    }
}

TEST(Cli, InfoListsTheReferenceImagesAndAMissingOneIsNoFailure) {
    const fs::path asset = fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "traced_vase.sketchform";
    const ProcessResult result = sketchform({"info", asset.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out,
                         "\nreference lathe view: references/traced_vase.png (480 x 800), centre (1.5, "
                         "0), height 4, rotation -90, opacity 0.6, shown\n"))
        << result.out;

    // Moved without its picture: said, and the model is still listed in full.
    const ScratchDir scratch;
    const fs::path file = scratch.path() / "alone.sketchform";
    fs::copy_file(asset, file);
    const ProcessResult alone = sketchform({"info", file.string()});
    EXPECT_EQ(alone.exitCode, 0) << alone.err;
    EXPECT_TRUE(contains(alone.out, "\ntotal: 1 component")) << alone.out;
    EXPECT_TRUE(
        contains(alone.out, "reference lathe view: references/traced_vase.png (cannot be read: cannot open "))
        << alone.out;
}

TEST(Cli, InfoCountsAtTheSubdivisionLevelsUsed) {
    const ScratchDir scratch;
    Result<Document> doc = loadProject(fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "pumpkin.sketchform");
    ASSERT_TRUE(doc.ok());
    Component first = doc->components().front();
    first.subdivision = 2;
    ASSERT_TRUE(doc->update(first.id, first));
    const fs::path file = scratch.path() / "subdivided.sketchform";
    ASSERT_TRUE(saveProject(*doc, file).ok());
    const ProcessResult result = sketchform({"info", file.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const Component& component : doc->components()) {
        const std::string line = componentLine(result.out, component.id);
        const Counts counts = parseCounts(line);
        ASSERT_TRUE(counts.found) << line;
        Mesh mesh, subdivided;
        ASSERT_TRUE(generateComponent(component, mesh).ok());
        if (component.subdivision == 0) {
            EXPECT_EQ(counts.vertices, mesh.vertexCount()) << line;
            EXPECT_FALSE(contains(line, "subdivision")) << line;
            continue;
        }
        ASSERT_TRUE(subdivide(mesh, component.subdivision, subdivided));
        EXPECT_EQ(counts.vertices, subdivided.topology->weldedVertexCount())
            << "as the OBJ writes them: " << line;
        EXPECT_EQ(counts.faces, subdivided.faceCount()) << line;
        EXPECT_TRUE(contains(line, "(subdivision 2)")) << line;
    }
}

TEST(Cli, InfoWorldBoundsFollowTheTransform) {
    // The vase is a lathe along model x stood up by a quarter turn about z: in the world it is taller
    // (y) than it is wide (x, z), and it starts at the origin.
    const ProcessResult result = sketchform({"info", (kAssets / "vase.sketchform").string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    static const std::regex bounds(
        R"(bounds \((-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\) to \((-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\))");
    std::smatch m;
    const std::string line = componentLine(result.out, 1);
    ASSERT_TRUE(std::regex_search(line, m, bounds)) << result.out;
    const double width = std::stod(m[4].str()) - std::stod(m[1].str());
    const double height = std::stod(m[5].str()) - std::stod(m[2].str());
    const double depth = std::stod(m[6].str()) - std::stod(m[3].str());
    EXPECT_GT(height, width);
    EXPECT_GT(height, depth);
    EXPECT_NEAR(std::stod(m[2].str()), 0.0, 1e-3);
}

TEST(Cli, ExportSubdivideWritesOnlyQuadsAndRefusesABadLevel) {
    const ScratchDir scratch;
    const fs::path file = fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "fish.sketchform";
    const fs::path out = scratch.path() / "fish.obj";
    const ProcessResult result =
        sketchform({"export", file.string(), "-o", out.string(), "--subdivide", "1"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const ObjStats stats = readObj(out);
    EXPECT_EQ(stats.triangles, 0u) << "Catmull-Clark makes quads of every face, fans and caps included";
    EXPECT_EQ(stats.smallestFace, 4u);
    Result<Document> doc = loadProject(file);
    ASSERT_TRUE(doc.ok());
    Mesh mesh;
    ASSERT_TRUE(generateComponent(doc->components().front(), mesh));
    const std::size_t sides = 4 * mesh.topology->quadCount() + 3 * mesh.topology->fanCount() +
                              mesh.topology->capStartLoop.size() + mesh.topology->capEndLoop.size();
    EXPECT_EQ(stats.faces, sides) << "level 1 turns a face of s sides into s quads";
    // A bad level is refused before anything is written.
    const fs::path refused = scratch.path() / "refused.obj";
    EXPECT_EQ(sketchform({"export", file.string(), "-o", refused.string(), "--subdivide", "4"}).exitCode, 2);
    EXPECT_FALSE(fs::exists(refused));
}

TEST(Cli, ExportWritesOneQuadObjectPerVisibleComponent) {
    const ScratchDir scratch;
    for (const fs::path& file : assetFiles()) {
        SCOPED_TRACE(file.string());
        Result<Document> doc = loadProject(file);
        ASSERT_TRUE(doc.ok()) << doc.error().message;
        const fs::path out = scratch.path() / (file.stem().string() + ".obj");

        const ProcessResult result = sketchform({"export", file.string(), "-o", out.string()});
        EXPECT_EQ(result.exitCode, 0) << result.err;
        EXPECT_TRUE(result.err.empty()) << result.err;
        ASSERT_TRUE(fs::exists(out));

        const ObjStats stats = readObj(out);
        EXPECT_EQ(stats.objects, visibleCount(*doc));
        EXPECT_GT(stats.faces, 0u);
        // Quads and n-gon caps, and triangles only where a pole's fan closes an end.
        std::size_t fans = 0;
        for (const Component& component : doc->components()) {
            Mesh mesh;
            if (component.visible && generateComponent(component, mesh).ok())
                fans += mesh.topology->fanCount();
        }
        EXPECT_GE(stats.smallestFace, 3u);
        EXPECT_EQ(stats.triangles, fans) << "the OBJ's triangles are the poles' fans, nothing else";
        EXPECT_TRUE(contains(result.out, "wrote " + out.string() + ": " + std::to_string(stats.objects) +
                                             (stats.objects == 1 ? " object, " : " objects, ") +
                                             std::to_string(stats.vertices) + " vertices, " +
                                             std::to_string(stats.faces) + " faces"))
            << result.out;
        fs::path mtl = out;
        mtl.replace_extension(".mtl");
        EXPECT_TRUE(fs::exists(mtl)) << "the colours go beside the OBJ";
        EXPECT_TRUE(contains(result.out, "; colours in " + mtl.filename().string())) << result.out;
    }
}

// Without a display the editor cannot open; it says so, points at the subcommands, and writes nothing.
// (The editor itself is tested under Xvfb in tests/editor_window.)
TEST(Cli, TheEditorWithoutADisplaySaysWhyAndWritesNothing) {
    const ScratchDir scratch;
    const fs::path vase = kAssets / "vase.sketchform";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{vase.string()}, std::vector<std::string>{}}) {
        std::vector<std::string> all = {"DISPLAY=", "WAYLAND_DISPLAY=", SKETCHFORM_EXE};
        all.insert(all.end(), args.begin(), args.end());
        const ProcessResult result = test::runProcess("/usr/bin/env", all, scratch.path());
        EXPECT_EQ(result.exitCode, 1) << result.err;
        EXPECT_TRUE(contains(result.err, "needs a display")) << result.err;
        EXPECT_TRUE(contains(result.err, "sketchform --help")) << result.err;
        EXPECT_TRUE(fs::is_empty(scratch.path()));
    }
}

TEST(Cli, RejectsUnknownSubcommand) {
    expectUsageError(sketchform({"frobnicate"}), "unknown subcommand 'frobnicate'");
}

TEST(Cli, RejectsUnknownOption) {
    expectUsageError(sketchform({"info", "--frobnicate", "x.sketchform"}), "unknown option '--frobnicate'");
}

TEST(Cli, RejectsMissingArguments) {
    expectUsageError(sketchform({"info"}), "info needs a project FILE");
    expectUsageError(sketchform({"export"}), "export needs a project FILE");
    expectUsageError(sketchform({"export", (kAssets / "vase.sketchform").string()}), "-o OUT.obj");
    expectUsageError(sketchform({"export", (kAssets / "vase.sketchform").string(), "-o"}),
                     "'-o' needs a file name");
}

TEST(Cli, ReportsMissingFile) {
    const ScratchDir scratch;
    const fs::path missing = scratch.path() / "nowhere.sketchform";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info", missing.string()},
          std::vector<std::string>{"export", missing.string(), "-o",
                                   (scratch.path() / "out.obj").string()}}) {
        const ProcessResult result = sketchform(args, scratch.path());
        expectFailure(result, "cannot open '" + missing.string() + "': no such file");
        EXPECT_TRUE(result.out.empty()) << result.out;
    }
    EXPECT_FALSE(fs::exists(scratch.path() / "out.obj"));
    EXPECT_FALSE(fs::exists(scratch.path() / "nowhere.obj"));
}

// A mirror in info and export: info says what it mirrors, and its bounds are the source's reflected.
TEST(Cli, InfoAndExportShowAMirrorAsItsSourceReflected) {
    const ScratchDir scratch;
    Result<Document> vase = loadProject(kAssets / "vase.sketchform");
    ASSERT_TRUE(vase.ok()) << vase.error().message;
    Component source = vase->components().front();
    source.transform.translate = {3.0f, 0.0f, 0.0f};  // off the mirror plane, so the two do not overlap
    Document doc;
    const ComponentId sourceId = *doc.add(source);
    Component mirror = source;
    mirror.name = "Vase mirror";
    mirror.mirrorOf = sourceId;
    mirror.mirrorAxis = 0;
    mirror.parent = kNoComponent;
    mirror.transform = Transform{};
    mirror.track = Track{};
    const Result<ComponentId> mirrorId = doc.add(mirror);
    ASSERT_TRUE(mirrorId.ok()) << mirrorId.error().message;
    const fs::path file = scratch.path() / "mirrored.sketchform";
    ASSERT_TRUE(saveProject(doc, file).ok());

    const ProcessResult info = sketchform({"info", file.string()});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_TRUE(
        contains(info.out, "\"Vase mirror\" lathe, mirror of [" + std::to_string(sourceId) + "] across x"))
        << info.out;

    const fs::path obj = scratch.path() / "mirrored.obj";
    const ProcessResult exported = sketchform({"export", file.string(), "-o", obj.string()});
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    // Every vertex of the first object (the source) has x > 0, every one of the second (the mirror) x < 0.
    std::ifstream in(obj);
    std::string line;
    int object = 0;
    std::size_t positive = 0, negative = 0;
    while (std::getline(in, line)) {
        if (line.rfind("o ", 0) == 0) ++object;
        if (line.rfind("v ", 0) != 0) continue;
        std::istringstream v(line.substr(2));
        float x = 0.0f;
        v >> x;
        if (object == 1) {
            EXPECT_GT(x, 0.0f) << line;
            ++positive;
        } else {
            EXPECT_LT(x, 0.0f) << line;
            ++negative;
        }
    }
    EXPECT_GT(positive, 0u);
    EXPECT_EQ(positive, negative) << "the mirror has the source's vertices";
}

TEST(Cli, ReportsADirectoryGivenAsTheProject) {
    const ScratchDir scratch;
    expectFailure(sketchform({"info", scratch.path().string()}), "is a directory");
}

TEST(Cli, PrintsTheLoadersMessageForBrokenProjects) {
    const ScratchDir scratch;
    const std::string whole = test::readText(kAssets / "vase.sketchform");
    ASSERT_GT(whole.size(), 100u);
    const std::vector<std::pair<std::string, std::string>> broken = {
        {"not_json.sketchform", "this is not a project file\n"},
        {"truncated.sketchform", whole.substr(0, whole.size() / 2)},
        {"empty.sketchform", ""},
        {"wrong_types.sketchform", R"({"format": 7, "version": "one", "components": {}})"},
    };
    for (const auto& [name, text] : broken) {
        SCOPED_TRACE(name);
        const fs::path file = scratch.path() / name;
        writeText(file, text);
        Result<Document> expected = loadProject(file);
        ASSERT_FALSE(expected.ok()) << "the loader accepted " << name;

        const fs::path out = scratch.path() / "out.obj";
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{"info", file.string()},
              std::vector<std::string>{"export", file.string(), "-o", out.string()}}) {
            const ProcessResult result = sketchform(args);
            expectFailure(result, expected.error().message);
            EXPECT_TRUE(contains(result.err, file.string())) << result.err;
            EXPECT_TRUE(result.out.empty()) << result.out;
        }
        EXPECT_FALSE(fs::exists(out)) << "a failed export wrote its output";
    }
}

TEST(Cli, ReportsAnUnwritableOutputAndWritesNothing) {
    const ScratchDir scratch;
    const std::string vase = (kAssets / "vase.sketchform").string();
    const fs::path noDir = scratch.path() / "no" / "such" / "dir" / "out.obj";
    // The writer's message names the path and the system's reason.
    const ProcessResult result = sketchform({"export", vase, "-o", noDir.string()});
    expectFailure(result, noDir.string());
    EXPECT_TRUE(contains(result.err, "No such file or directory")) << result.err;
    EXPECT_FALSE(fs::exists(noDir));
    EXPECT_FALSE(fs::exists(scratch.path() / "no"));

    expectFailure(sketchform({"export", vase, "-o", scratch.path().string()}), "is a directory");
}

TEST(Cli, RefusesToOverwriteTheInputProject) {
    const ScratchDir scratch;
    const fs::path copy = scratch.path() / "vase.sketchform";
    fs::copy_file(kAssets / "vase.sketchform", copy);
    const std::string before = test::readText(copy);

    const ProcessResult result = sketchform({"export", copy.string(), "-o", copy.string()});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_TRUE(contains(result.err, "it is the input project")) << result.err;
    EXPECT_EQ(test::readText(copy), before);
}

TEST(Cli, ReportsAComponentThatFailsToGenerateAndKeepsTheOthers) {
    const ScratchDir scratch;
    const Document doc = documentWithABrokenComponent();
    const fs::path file = scratch.path() / "broken.sketchform";
    writeText(file, serializeProject(doc));
    Result<Document> loaded = loadProject(file);
    ASSERT_TRUE(loaded.ok()) << "generation errors are not load errors: " << loaded.error().message;

    const ProcessResult info = sketchform({"info", file.string()});
    EXPECT_TRUE(info.exited);
    EXPECT_EQ(info.exitCode, 1);
    const Counts good = parseCounts(componentLine(info.out, 1));
    EXPECT_TRUE(good.found && good.vertices > 0) << info.out;
    EXPECT_TRUE(contains(componentLine(info.out, 2), "\"Lost sweep\" sweep: error: ")) << info.out;
    EXPECT_TRUE(contains(info.out, "(1 failed)")) << info.out;
    EXPECT_TRUE(contains(info.err, "1 of 2 components failed to generate")) << info.err;

    const fs::path out = scratch.path() / "broken.obj";
    const ProcessResult exported = sketchform({"export", file.string(), "-o", out.string()});
    EXPECT_EQ(exported.exitCode, 1);
    EXPECT_TRUE(contains(exported.err, "skipped Lost sweep: ")) << exported.err;
    ASSERT_TRUE(fs::exists(out));
    EXPECT_EQ(readObj(out).objects, 1u);
}

TEST(Cli, EscapesControlCharactersInComponentNames) {
    const ScratchDir scratch;
    Document doc;
    Component c;
    c.name = "two\nlines \"quoted\"";
    c.lathe.profile.points = {{0.0f, 1.0f}, {2.0f, 1.0f}};
    ASSERT_TRUE(doc.add(c).ok());
    const fs::path file = scratch.path() / "names.sketchform";
    writeText(file, serializeProject(doc));

    const ProcessResult result = sketchform({"info", file.string()});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, R"("two\x0alines \"quoted\"")")) << result.out;
}

}  // namespace
}  // namespace sf
