#include <sketchform/io/obj.hpp>
#include <sketchform/io/project.hpp>

#include "io/io_fixtures.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace sf {
namespace {

using test::ScratchDir;

// Just enough of an OBJ reader to check what the exporter writes: every index is resolved and checked
// against what has been declared so far, as an importer would.
struct ParsedObj {
    struct Corner {
        std::size_t v, vt, vn;  // 0-based
    };
    struct Object {
        std::string name;
        std::vector<std::vector<Corner>> faces;
    };
    std::vector<glm::vec3> v;
    std::vector<glm::vec2> vt;
    std::vector<glm::vec3> vn;
    std::vector<glm::vec3> colours;  // of `v x y z r g b` lines, by v index
    std::vector<Object> objects;
    std::vector<std::string> problems;
};

ParsedObj parseObj(const std::string& text) {
    ParsedObj out;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream in(line);
        std::string tag;
        in >> tag;
        if (tag.empty() || tag[0] == '#') continue;
        if (tag == "o") {
            out.objects.push_back({});
            in >> out.objects.back().name;
        } else if (tag == "v" || tag == "vn") {
            glm::vec3 p;
            in >> p.x >> p.y >> p.z;
            (tag == "v" ? out.v : out.vn).push_back(p);
            glm::vec3 colour;
            if (tag == "v" && in >> colour.r >> colour.g >> colour.b) {
                out.colours.resize(out.v.size() - 1, glm::vec3(-1.0f));  // -1: a vertex without one
                out.colours.push_back(colour);
            }
        } else if (tag == "vt") {
            glm::vec2 t;
            in >> t.x >> t.y;
            out.vt.push_back(t);
        } else if (tag == "f") {
            if (out.objects.empty()) out.problems.push_back("face before any object");
            std::vector<ParsedObj::Corner> face;
            std::string corner;
            while (in >> corner) {
                std::size_t a = 0, b = 0, c = 0;
                if (std::sscanf(corner.c_str(), "%zu/%zu/%zu", &a, &b, &c) != 3 || a == 0 || b == 0 ||
                    c == 0 || a > out.v.size() || b > out.vt.size() || c > out.vn.size()) {
                    out.problems.push_back("bad corner " + corner);
                    continue;
                }
                face.push_back({a - 1, b - 1, c - 1});
            }
            if (!out.objects.empty()) out.objects.back().faces.push_back(std::move(face));
        } else {
            out.problems.push_back("unexpected line: " + line);
        }
        if (in.fail() && !in.eof()) out.problems.push_back("unreadable line: " + line);
    }
    return out;
}

Mesh meshOf(const Component& c) {
    Mesh mesh;
    const auto generated = generateComponent(c, mesh);
    EXPECT_TRUE(generated.ok()) << generated.error().message;
    return mesh;
}

glm::vec3 newellNormal(const ParsedObj& obj, const std::vector<ParsedObj::Corner>& face) {
    glm::vec3 n{0.0f};
    for (std::size_t i = 0; i < face.size(); ++i) {
        const glm::vec3 a = obj.v[face[i].v];
        const glm::vec3 b = obj.v[face[(i + 1) % face.size()].v];
        n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    return n;
}

TEST(ObjExport, WritesCountsThatMatchTheMesh) {
    Document doc;
    const Component lathe = test::cappedLathe("Vase", 8);
    ASSERT_TRUE(doc.add(lathe).ok());
    const Mesh mesh = meshOf(lathe);
    ASSERT_TRUE(mesh.topology);
    const std::size_t rings = mesh.topology->rings;

    ObjExportReport report;
    const ParsedObj obj = parseObj(writeObj(doc, &report));
    EXPECT_TRUE(obj.problems.empty()) << obj.problems.front();
    EXPECT_TRUE(report.errors.empty());
    EXPECT_EQ(report.objects, 1u);
    EXPECT_EQ(report.vertices, mesh.vertexCount());
    EXPECT_EQ(report.faces, mesh.faceCount());

    EXPECT_EQ(obj.v.size(), rings * 8);
    EXPECT_EQ(obj.vt.size(), rings * 9) << "each ring has one extra texture coordinate for the seam";
    EXPECT_EQ(obj.vn.size(), rings * 8 + 2) << "one normal per vertex and one per cap";
    ASSERT_EQ(obj.objects.size(), 1u);
    EXPECT_EQ(obj.objects[0].name, "Vase");
    EXPECT_EQ(obj.objects[0].faces.size(), (rings - 1) * 8 + 2);
}

TEST(ObjExport, KeepsQuadsAndCapsAsNGons) {
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("Vase", 12)).ok());
    const ParsedObj obj = parseObj(writeObj(doc));
    ASSERT_EQ(obj.objects.size(), 1u);
    std::map<std::size_t, std::size_t> bySize;
    for (const auto& face : obj.objects[0].faces) ++bySize[face.size()];
    ASSERT_EQ(bySize.size(), 2u);
    EXPECT_GT(bySize[4], 0u);
    EXPECT_EQ(bySize[12], 2u);
}

TEST(ObjExport, FacesAreWoundCounterClockwiseFromOutside) {
    for (const glm::vec3 scale :
         {glm::vec3(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f), glm::vec3(2.0f, -1.0f, -3.0f)}) {
        Document doc;
        Component c = test::cappedLathe();
        c.transform.scale = scale;
        c.transform.rotateDegrees = {30.0f, 0.0f, 45.0f};
        ASSERT_TRUE(doc.add(c).ok());
        const ParsedObj obj = parseObj(writeObj(doc));
        ASSERT_EQ(obj.objects.size(), 1u);
        for (const auto& face : obj.objects[0].faces) {
            glm::vec3 vertexNormals{0.0f};
            for (const auto& corner : face) {
                EXPECT_NEAR(glm::length(obj.vn[corner.vn]), 1.0f, 1e-4f);
                vertexNormals += obj.vn[corner.vn];
            }
            EXPECT_GT(glm::dot(newellNormal(obj, face), vertexNormals), 0.0f)
                << "a face is wound against its normals with scale " << scale.x << " " << scale.y << " "
                << scale.z;
        }
    }
}

TEST(ObjExport, AMirrorIsExportedReflectedWithFacesWoundOutward) {
    Document doc;
    Component c = test::cappedLathe("Right");
    c.transform.translate = {3.0f, 1.0f, 0.0f};
    c.transform.rotateDegrees = {30.0f, 0.0f, 45.0f};
    const ComponentId right = doc.add(c).value();
    Component m = test::cappedLathe("Left");
    m.mirrorOf = right;
    ASSERT_TRUE(doc.add(m).ok());
    const ParsedObj obj = parseObj(writeObj(doc));
    ASSERT_TRUE(obj.problems.empty());
    ASSERT_EQ(obj.objects.size(), 2u);
    const std::size_t count = obj.v.size() / 2;
    for (std::size_t k = 0; k < count; ++k) {
        EXPECT_NEAR(obj.v[count + k].x, -obj.v[k].x, 1e-4f) << k;
        EXPECT_NEAR(obj.v[count + k].y, obj.v[k].y, 1e-4f) << k;
        EXPECT_NEAR(obj.v[count + k].z, obj.v[k].z, 1e-4f) << k;
    }
    ASSERT_EQ(obj.objects[1].faces.size(), obj.objects[0].faces.size());
    for (const auto& face : obj.objects[1].faces) {
        glm::vec3 vertexNormals{0.0f};
        for (const auto& corner : face) vertexNormals += obj.vn[corner.vn];
        EXPECT_GT(glm::dot(newellNormal(obj, face), vertexNormals), 0.0f) << "a mirrored face is inside out";
    }
}

TEST(ObjExport, AppliesWorldTransforms) {
    Document doc;
    Component parent = test::cappedLathe("Parent");
    parent.transform.translate = {10.0f, 0.0f, 0.0f};
    const ComponentId parentId = doc.add(parent).value();
    Component child = test::cappedLathe("Child");
    child.transform.translate = {0.0f, 5.0f, 0.0f};
    child.parent = parentId;
    ASSERT_TRUE(doc.add(child).ok());

    const Bounds local = computeBounds(meshOf(child));
    const ParsedObj obj = parseObj(writeObj(doc));
    ASSERT_EQ(obj.objects.size(), 2u);
    // The child's vertices are the second half of the v list.
    const std::size_t count = obj.v.size() / 2;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (std::size_t k = count; k < obj.v.size(); ++k) {
        lo = glm::min(lo, obj.v[k]);
        hi = glm::max(hi, obj.v[k]);
    }
    const glm::vec3 shift(10.0f, 5.0f, 0.0f);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(lo[axis], local.lo[axis] + shift[axis], 1e-4f) << axis;
        EXPECT_NEAR(hi[axis], local.hi[axis] + shift[axis], 1e-4f) << axis;
    }
}

TEST(ObjExport, AGradientIsWrittenAsVertexColoursTimesTheComponentsColour) {
    Document doc;
    Component plain = test::cappedLathe("Plain", 12);
    ASSERT_TRUE(doc.add(plain).ok());
    Component horn = test::cappedLathe("Horn", 12);
    horn.colour = {1.0f, 0.5f, 1.0f};
    horn.lathe.along.colours = {{0.0f, {1.0f, 0.0f, 0.0f}}, {1.0f, {0.0f, 1.0f, 1.0f}}};
    horn.subdivision = 0;
    ASSERT_TRUE(doc.add(horn).ok());
    Component smooth = horn;
    smooth.name = "Smooth";
    smooth.subdivision = 1;
    ASSERT_TRUE(doc.add(smooth).ok());
    const ParsedObj obj = parseObj(writeObj(doc));
    ASSERT_TRUE(obj.problems.empty()) << obj.problems.front();
    ASSERT_EQ(obj.objects.size(), 3u);
    const std::size_t plainVertices = meshOf(doc.components()[0]).topology->weldedVertexCount();
    ASSERT_EQ(obj.colours.size(), obj.v.size()) << "the last objects' vertices carry colours";
    for (std::size_t k = 0; k < plainVertices; ++k) EXPECT_EQ(obj.colours[k], glm::vec3(-1.0f));
    // Each coloured vertex: the gradient at its u times (1, 0.5, 1). The vt of a corner using it gives u.
    std::size_t checked = 0;
    for (std::size_t o = 1; o < 3; ++o) {
        for (const auto& face : obj.objects[o].faces) {
            for (const ParsedObj::Corner& c : face) {
                const float u = std::clamp(obj.vt[c.vt].x, 0.0f, 1.0f);
                const glm::vec3 want = glm::vec3(1.0f - u, u, u) * glm::vec3(1.0f, 0.5f, 1.0f);
                ASSERT_NEAR(glm::distance(obj.colours[c.v], want), 0.0f, 2e-3f)
                    << obj.objects[o].name << " vertex " << c.v << " at u " << u;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000u);
}

TEST(ObjExport, SeamQuadsUseTheExtraTextureColumn) {
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("Vase", 8)).ok());
    const ParsedObj obj = parseObj(writeObj(doc));
    ASSERT_EQ(obj.objects.size(), 1u);
    std::size_t seamQuads = 0;
    for (const auto& face : obj.objects[0].faces) {
        if (face.size() != 4) continue;
        float lo = 1.0f, hi = 0.0f;
        for (const auto& corner : face) {
            lo = std::min(lo, obj.vt[corner.vt].y);
            hi = std::max(hi, obj.vt[corner.vt].y);
        }
        EXPECT_LE(hi - lo, 1.0f / 8.0f + 1e-5f) << "a quad's texture spans more than one column";
        if (hi == 1.0f) ++seamQuads;
    }
    EXPECT_EQ(seamQuads, meshOf(doc.components()[0]).topology->rings - 1)
        << "one seam quad between two rings";
}

TEST(ObjExport, SkipsHiddenComponentsAndReportsFailedOnes) {
    Document doc;
    Component hidden = test::cappedLathe("Hidden");
    hidden.visible = false;
    ASSERT_TRUE(doc.add(hidden).ok());
    Component broken = test::cappedLathe("Broken");
    broken.lathe.profile.points.resize(1);
    ASSERT_TRUE(doc.add(broken).ok());
    ASSERT_TRUE(doc.add(test::cappedLathe("Shown")).ok());

    ObjExportReport report;
    const ParsedObj obj = parseObj(writeObj(doc, &report));
    ASSERT_EQ(obj.objects.size(), 1u);
    EXPECT_EQ(obj.objects[0].name, "Shown");
    EXPECT_EQ(report.objects, 1u);
    ASSERT_EQ(report.errors.size(), 1u);
    EXPECT_EQ(report.errors[0].rfind("Broken: ", 0), 0u) << report.errors[0];
    EXPECT_EQ(report.errors[0].find("Broken: Broken"), std::string::npos) << report.errors[0];
}

TEST(ObjExport, SanitisesObjectNames) {
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("my vase\nf 1 2 3 #x")).ok());
    ASSERT_TRUE(doc.add(test::cappedLathe("")).ok());
    const ParsedObj obj = parseObj(writeObj(doc));
    EXPECT_TRUE(obj.problems.empty()) << obj.problems.front();
    ASSERT_EQ(obj.objects.size(), 2u);
    EXPECT_EQ(obj.objects[0].name, "my_vase_f_1_2_3__x");
    EXPECT_EQ(obj.objects[1].name, "component_2");
}

TEST(ObjExport, ExportWritesTheFileAtomically) {
    ScratchDir dir;
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe()).ok());
    auto report = exportObj(doc, dir / "out.obj");
    ASSERT_TRUE(report.ok()) << report.error().message;
    EXPECT_EQ(report->objects, 1u);
    EXPECT_EQ(test::slurp(dir / "out.obj"), writeObj(doc, nullptr, "out.mtl"));
    EXPECT_EQ(test::slurp(dir / "out.mtl"), writeMtl(doc));
    EXPECT_EQ(report->materialLibrary, dir / "out.mtl");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.mtl", "out.obj"}));

    auto failed = exportObj(doc, dir / "missing" / "out.obj");
    ASSERT_FALSE(failed.ok());
    EXPECT_NE(failed.error().message.find("No such file or directory"), std::string::npos);

    // The OBJ cannot be written (a directory is in the way) but its library could: nothing is left.
    std::filesystem::create_directory(dir / "blocked.obj");
    ASSERT_FALSE(exportObj(doc, dir / "blocked.obj").ok());
    EXPECT_FALSE(std::filesystem::exists(dir / "blocked.mtl"));
}

TEST(ObjExport, EachComponentGetsAMaterialWithItsColour) {
    Document doc;
    Component red = test::cappedLathe("Red pot");
    red.colour = {1.0f, 0.25f, 0.0f};
    Component blue = test::cappedLathe("Blue pot");
    blue.colour = {0.0f, 0.5f, 1.0f};
    const ComponentId redId = *doc.add(red);
    const ComponentId blueId = *doc.add(blue);
    const std::string mtl = writeMtl(doc);
    const std::string redName = "Red_pot_" + std::to_string(redId);
    const std::string blueName = "Blue_pot_" + std::to_string(blueId);
    EXPECT_NE(mtl.find("newmtl " + redName + "\nKd 1 0.25 0\n"), std::string::npos) << mtl;
    EXPECT_NE(mtl.find("newmtl " + blueName + "\nKd 0 0.5 1\n"), std::string::npos) << mtl;
    const std::string obj = writeObj(doc, nullptr, "pots.mtl");
    EXPECT_EQ(obj.rfind("# Sketchform OBJ export\nmtllib pots.mtl\n", 0), 0u);
    EXPECT_NE(obj.find("o Red_pot\nusemtl " + redName + "\n"), std::string::npos);
    EXPECT_NE(obj.find("o Blue_pot\nusemtl " + blueName + "\n"), std::string::npos);
    EXPECT_EQ(writeObj(doc).find("usemtl"), std::string::npos) << "no library, no materials";
}

// Blender 3.4's OBJ importer must see the same faces: quads stay quads, each cap one n-gon.
TEST(ObjExport, BlenderImportsQuadsAndCaps) {
    if (std::system("command -v blender >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "Blender is not installed (no `blender` on PATH), so the import check cannot run";
    }
    ScratchDir dir;
    Document doc;
    Component vase = test::cappedLathe("Vase", 16);
    vase.colour = {0.75f, 0.25f, 0.5f};
    ASSERT_TRUE(doc.add(vase).ok());
    ASSERT_TRUE(exportObj(doc, dir / "vase.obj").ok());
    const Mesh mesh = meshOf(doc.components()[0]);

    const std::string script = std::string(SKETCHFORM_SOURCE_DIR) + "/tests/io/blender_face_counts.py";
    const std::string command = "blender -b --factory-startup --python '" + script + "' -- '" +
                                (dir / "vase.obj").string() + "' > '" + (dir / "blender.log").string() +
                                "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << test::slurp(dir / "blender.log");
    const std::string log = test::slurp(dir / "blender.log");
    const std::size_t at = log.find("SKETCHFORM_FACES ");
    ASSERT_NE(at, std::string::npos) << log;

    // "SKETCHFORM_FACES objects=1 4:240 16:2"
    std::istringstream in(log.substr(at + std::string("SKETCHFORM_FACES ").size()));
    std::string field;
    std::map<std::size_t, std::size_t> bySize;
    std::size_t objects = 0;
    in >> field;
    ASSERT_EQ(std::sscanf(field.c_str(), "objects=%zu", &objects), 1) << log;
    while (in >> field && field.find(':') != std::string::npos) {
        std::size_t size = 0, count = 0;
        ASSERT_EQ(std::sscanf(field.c_str(), "%zu:%zu", &size, &count), 2) << field;
        bySize[size] = count;
    }
    EXPECT_EQ(objects, 1u);
    EXPECT_EQ(bySize[4], mesh.topology->quadCount());
    EXPECT_EQ(bySize[16], 2u);
    EXPECT_EQ(bySize.size(), 2u) << "Blender saw faces that are neither quads nor caps:\n" << log;
    EXPECT_NE(log.find("SKETCHFORM_MATERIAL Vase_1 0.750 0.250 0.500"), std::string::npos)
        << "Blender did not take the component's colour from the .mtl:\n"
        << log;
}

// Issue 14, as a new user would find it: every example's OBJ imported into Blender 3.4 is clean. A
// component closed at both ends (caps or poles) or a closed profile is a closed surface, an open end is
// exactly one boundary loop, and nothing is doubled, non-manifold or of zero area.
TEST(ObjExport, BlenderSeesEveryExampleAsCleanSurfaces) {
    if (std::system("command -v blender >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "Blender is not installed (no `blender` on PATH), so the import check cannot run";
    }
    ScratchDir dir;
    std::map<std::string, std::size_t> openEnds;  // "file object" -> open ends
    std::string files;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(SKETCHFORM_SOURCE_DIR) + "/assets")) {
        if (entry.path().extension() != ".sketchform") continue;
        Result<Document> doc = loadProject(entry.path());
        ASSERT_TRUE(doc.ok()) << entry.path();
        const std::filesystem::path obj = dir / (entry.path().stem().string() + ".obj");
        ASSERT_TRUE(exportObj(*doc, obj).ok());
        files += " '" + obj.string() + "'";
        for (const Component& c : doc->components()) {
            if (!c.visible) continue;
            const Mesh mesh = meshOf(c);
            const MeshTopology& t = *mesh.topology;
            const std::size_t ends =
                t.wrap ? 0 : (t.capStart || t.poleStart ? 0 : 1) + (t.capEnd || t.poleEnd ? 0 : 1);
            // The object's name as the OBJ export writes it (io/obj.hpp).
            std::string name = c.name;
            for (char& ch : name) {
                const auto byte = static_cast<unsigned char>(ch);
                if (byte <= 0x20 || byte == 0x7f || ch == '#') ch = '_';
            }
            ASSERT_TRUE(openEnds.emplace(obj.string() + " " + name, ends).second)
                << "two components named " << name << " in " << entry.path()
                << ": the test cannot tell them apart";
        }
    }
    ASSERT_GE(openEnds.size(), 50u);
    const std::string script = std::string(SKETCHFORM_SOURCE_DIR) + "/tests/io/blender_surface_check.py";
    const std::string command = "blender -b --factory-startup --python '" + script + "' --" + files + " > '" +
                                (dir / "blender.log").string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << test::slurp(dir / "blender.log");
    std::istringstream log(test::slurp(dir / "blender.log"));
    std::size_t seen = 0, closed = 0;
    for (std::string line; std::getline(log, line);) {
        if (!line.starts_with("SKETCHFORM_SURFACE ")) continue;
        std::istringstream in(line.substr(19));
        std::string file, object;
        std::size_t loops = 0, boundary = 0, nonmanifold = 0, doubles = 0, zero = 0;
        in >> file >> object;
        std::string field;
        for (std::size_t* value : {&loops, &boundary, &nonmanifold, &doubles, &zero}) {
            in >> field;
            *value = std::stoul(field.substr(field.find('=') + 1));
        }
        auto expected = openEnds.find(file + " " + object);
        if (expected == openEnds.end() && object.size() > 4 && object[object.size() - 4] == '.') {
            // Blender names an object "name.001" when "name" is taken (by an earlier file's).
            expected = openEnds.find(file + " " + object.substr(0, object.size() - 4));
        }
        ASSERT_NE(expected, openEnds.end()) << line;
        EXPECT_EQ(loops, expected->second) << line;
        EXPECT_EQ(nonmanifold, 0u) << line;
        EXPECT_EQ(doubles, 0u) << line;
        EXPECT_EQ(zero, 0u) << line;
        ++seen;
        closed += expected->second == 0 ? 1 : 0;
    }
    EXPECT_EQ(seen, openEnds.size()) << "Blender reported a different number of objects";
    EXPECT_GT(closed, seen / 2) << "most example components are closed surfaces";
}

// Issue 14's "done when": export --subdivide 2 gives all-quad surfaces that match Blender 3.4's own
// level-2 Subdivision Surface (its defaults) of the plain export: the same vertex and face counts, every
// vertex within 1e-5 of the object's size (and reach) of one of Blender's and back, and the same UVs. The
// examples cover poles (pumpkin), a sweep with caps and tips (fish), an open end and a cap (gourd).
TEST(ObjExport, SubdividedExportMatchesBlendersOwnSubdivision) {
    if (std::system("command -v blender >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "Blender is not installed (no `blender` on PATH), so the comparison cannot run";
    }
    ScratchDir dir;
    const std::string script = std::string(SKETCHFORM_SOURCE_DIR) + "/tests/io/blender_subdivision_check.py";
    std::size_t seen = 0;
    for (const char* example : {"pumpkin", "fish", "gourd"}) {
        SCOPED_TRACE(example);
        Result<Document> doc =
            loadProject(std::string(SKETCHFORM_SOURCE_DIR) + "/assets/" + example + ".sketchform");
        ASSERT_TRUE(doc.ok());
        const std::filesystem::path plain = dir / (std::string(example) + "_plain.obj");
        const std::filesystem::path ours = dir / (std::string(example) + "_level2.obj");
        ASSERT_TRUE(exportObj(*doc, plain).ok());
        Document subdivided = *doc;
        setSubdivisionEverywhere(subdivided, 2);
        Result<ObjExportReport> report = exportObj(subdivided, ours);
        ASSERT_TRUE(report.ok());
        ASSERT_TRUE(report->errors.empty()) << report->errors.front();
        const std::filesystem::path log = dir / (std::string(example) + ".log");
        const std::string command = "blender -b --factory-startup --python '" + script + "' -- '" +
                                    plain.string() + "' '" + ours.string() + "' > '" + log.string() +
                                    "' 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0) << test::slurp(log);
        std::istringstream lines(test::slurp(log));
        std::size_t objects = 0;
        for (std::string line; std::getline(lines, line);) {
            ASSERT_FALSE(line.starts_with("SKETCHFORM_MISSING")) << line;
            if (!line.starts_with("SKETCHFORM_SUBDIV ")) continue;
            std::map<std::string, double> field;
            std::istringstream in(line.substr(18));
            std::string object, item;
            in >> object;
            while (in >> item)
                field[item.substr(0, item.find('='))] = std::stod(item.substr(item.find('=') + 1));
            EXPECT_EQ(field["ours_vertices"], field["blender_vertices"]) << line;
            EXPECT_EQ(field["ours_faces"], field["blender_faces"]) << line;
            EXPECT_EQ(field["ours_non_quads"], 0.0) << line;
            // Within 1e-5 of the object's size, plus float rounding at its distance from the origin (the
            // OBJ is in world space: a small stem far out rounds like a large object).
            const double tolerance = 1e-5 * (field["size"] + field["reach"]);
            EXPECT_LE(field["to_ours"], tolerance) << line;
            EXPECT_LE(field["to_blender"], tolerance) << line;
            EXPECT_LE(field["uv"], 1e-4) << line;
            ++objects;
        }
        EXPECT_EQ(objects, report->objects) << test::slurp(log);
        seen += objects;
    }
    EXPECT_GE(seen, 8u);
}

}  // namespace
}  // namespace sf
