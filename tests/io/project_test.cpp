#include <sketchform/anim/keyframes.hpp>
#include <sketchform/io/project.hpp>

#include "io/io_fixtures.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <random>

namespace sf {
namespace {

using test::ScratchDir;
using test::slurp;
using test::spit;

// A project file around the given components array text.
std::string project(const std::string& components, int version = 1) {
    return R"({"format": "sketchform", "version": )" + std::to_string(version) + R"(, "components": [)" +
           components + "]}";
}

// One lathe component's JSON with `extra` members appended (later duplicates of a member are ignored,
// so tests replace a member by renaming the base one).
std::string latheJson(const std::string& extra = "", const std::string& id = "1") {
    std::string text = R"({"id": )" + id + R"(, "name": "Pot", "kind": "lathe",
        "lathe": {"profile": {"points": [[0, 0.5], [1, 1], [2, 0.5]], "closed": false},
                  "sampleLength": 0.25, "pointsPerRing": 8}})";
    if (!extra.empty()) {
        text.pop_back();
        text += ", " + extra + "}";
    }
    return text;
}

std::string errorOf(std::string_view text) {
    auto result = parseProject(text);
    if (result.ok()) return "(loaded)";
    return result.error().message;
}

TEST(ProjectFile, RoundTripIsExact) {
    const Document original = test::richDocument();
    const std::string text = serializeProject(original);
    auto loaded = parseProject(text);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    test::expectSameComponents(original, *loaded);
    EXPECT_EQ(serializeProject(*loaded), text);
}

TEST(ProjectFile, FloatsRoundTripBitExactly) {
    // Awkward values (no short decimal, denormal, negative zero, the coordinate limit, values next to
    // powers of ten) and many random ones within the coordinate limit.
    std::vector<float> values = {0.1f,
                                 1.0f / 3.0f,
                                 -0.0f,
                                 std::numeric_limits<float>::denorm_min(),
                                 std::numeric_limits<float>::min(),
                                 kMaxCoordinate,
                                 -kMaxCoordinate,
                                 std::nextafter(1.0f, 2.0f),
                                 std::nextafter(0.001f, 0.0f),
                                 std::nextafter(kMaxCoordinate, 0.0f),
                                 123456.789f};
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::uint32_t> bits;
    while (values.size() < 20000) {
        const float v = std::bit_cast<float>(bits(rng));
        if (std::isfinite(v) && std::fabs(v) <= kMaxCoordinate) values.push_back(v);
    }
    Component c = test::cappedLathe();
    // The profile must stay valid, so the values ride in an offset curve with a fixed first point.
    c.lathe.yOffset.points.emplace_back(0.0f, 0.0f);
    for (std::size_t i = 0; i + 1 < values.size(); i += 2)
        c.lathe.yOffset.points.emplace_back(values[i], values[i + 1]);
    c.transform.translate = {values[0], values[2], values[3]};
    Document doc;
    ASSERT_TRUE(doc.add(c).ok());

    auto loaded = parseProject(serializeProject(doc));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const auto& before = doc.components()[0].lathe.yOffset.points;
    const auto& after = loaded->components()[0].lathe.yOffset.points;
    ASSERT_EQ(before.size(), after.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        ASSERT_EQ(std::bit_cast<std::uint32_t>(before[i].x), std::bit_cast<std::uint32_t>(after[i].x)) << i;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(before[i].y), std::bit_cast<std::uint32_t>(after[i].y)) << i;
    }
    EXPECT_EQ(std::bit_cast<std::uint32_t>(loaded->components()[0].transform.translate.y),
              std::bit_cast<std::uint32_t>(-0.0f));
}

TEST(ProjectFile, WritesShortDecimals) {
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe()).ok());
    const std::string text = serializeProject(doc);
    EXPECT_NE(text.find("0.25"), std::string::npos);
    EXPECT_NE(text.find("\"format\": \"sketchform\""), std::string::npos);
    EXPECT_EQ(text.find("0.2500000"), std::string::npos) << text;
}

TEST(ProjectFile, LoadsAnEmptyProject) {
    auto loaded = parseProject(R"({"format": "sketchform", "version": 1})");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->size(), 0u);
}

TEST(ProjectFile, FillsMissingOptionalFieldsWithDefaults) {
    auto loaded = parseProject(project(latheJson()));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const Component& c = loaded->components()[0];
    const Component defaults;
    EXPECT_EQ(c.id, 1u);
    EXPECT_EQ(c.name, "Pot");
    EXPECT_EQ(c.transform, defaults.transform);
    EXPECT_EQ(c.colour, defaults.colour);
    EXPECT_TRUE(c.visible);
    EXPECT_EQ(c.parent, kNoComponent);
    EXPECT_EQ(c.lathe.lean, LatheParams{}.lean);
    EXPECT_TRUE(c.lathe.crossSections.empty());
    EXPECT_EQ(c.sweep, SweepParams{});
    EXPECT_EQ(c.lathe.profile.points.size(), 3u);
}

TEST(ProjectFile, RejectsTextThatIsNotJson) {
    EXPECT_EQ(errorOf("hello"), "input is not valid JSON (line 1, column 1: Invalid value.)");
    EXPECT_EQ(errorOf(""), "input is not valid JSON (line 1, column 1: The document is empty.)");
    EXPECT_EQ(errorOf("{\"format\": \"sketchform\",\n \"version\": 1,,}"),
              "input is not valid JSON (line 2, column 15: Missing a name for object member.)");
    EXPECT_EQ(errorOf("[1, 2]"), "input is not a Sketchform project (its top level is not a JSON object)");
    EXPECT_EQ(errorOf("{} {}"),
              "input is not valid JSON (line 1, column 4: The document root must not be followed by other "
              "values.)");
}

TEST(ProjectFile, RejectsEveryTruncation) {
    const std::string text = serializeProject(test::richDocument());
    const std::size_t complete = text.rfind('}') + 1;  // the trailing newline is not needed
    for (std::size_t length = 0; length < complete; ++length) {
        auto result = parseProject(std::string_view(text).substr(0, length), "cut.sketchform");
        ASSERT_FALSE(result.ok()) << "a file cut to " << length << " bytes loaded";
        ASSERT_EQ(result.error().message.rfind("cut.sketchform is not valid JSON (line ", 0), 0u)
            << result.error().message;
    }
    EXPECT_TRUE(parseProject(std::string_view(text).substr(0, complete)).ok());
}

TEST(ProjectFile, RejectsWrongTypesNamingWhere) {
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "name": 5})")),
              "input: components[0].name: expected a string");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"pointsPerRing": "32"}})")),
              "input: components[0].lathe.pointsPerRing: expected a whole number");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"pointsPerRing": 8.5}})")),
              "input: components[0].lathe.pointsPerRing: expected a whole number");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": []})")),
              "input: components[0].lathe: expected an object");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": 3})")),
              "input: components[0].lathe: expected an object");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": {}}}})")),
              "input: components[0].lathe.profile.points: expected an array");
    EXPECT_EQ(
        errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [[0, 1], [2]]}}})")),
        "input: components[0].lathe.profile.points[1]: expected [x, y], an array of 2 numbers");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [[0, "1"]]}}})")),
              "input: components[0].lathe.profile.points[0][1]: expected a number");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [5]}}})")),
              "input: components[0].lathe.profile.points[0]: expected an array");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "visible": 1})")),
              "input: components[0].visible: expected true or false");
    EXPECT_EQ(errorOf(project(R"({"id": -1, "kind": "lathe"})")),
              "input: components[0].id: expected a whole number >= 0");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "colour": [1, 1]})")),
              "input: components[0].colour: expected [x, y, z], an array of 3 numbers");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "transform": {"scale": null}})")),
              "input: components[0].transform.scale: expected an array");
    EXPECT_EQ(
        errorOf(project(R"({"id": 1, "kind": "sweep", "sweep": {"crossSections": [{"position": true}]}})")),
        "input: components[0].sweep.crossSections[0].position: expected a number");
    EXPECT_EQ(errorOf(project(R"(1)")), "input: components[0]: expected an object");
    EXPECT_EQ(errorOf(R"({"format": "sketchform", "version": 1, "components": {}})"),
              "input: components: expected an array");
    EXPECT_EQ(errorOf(R"({"format": "sketchform", "version": "1"})"),
              "input: version: expected a whole number");
    EXPECT_EQ(errorOf(R"({"format": 7, "version": 1})"), "input: format: expected a string");
}

// Every kind of value in every kind of slot: rapidjson's accessors must report the mismatch (the
// fuzzer once found a string read from `true` dereferencing a null pointer).
TEST(ProjectFile, RejectsEveryValueOfTheWrongType) {
    const std::vector<std::string> values = {"true",  "false", "null", "0",  "-1",         "2.5",
                                             "\"s\"", "[]",    "[1]",  "{}", R"({"a": 1})"};
    const std::vector<std::string> slots = {"name",    "kind",   "id",        "parent",
                                            "visible", "colour", "transform", "lathe"};
    for (const std::string& slot : slots) {
        for (const std::string& value : values) {
            const std::string text =
                project(R"({")" + slot + R"(": )" + value + R"(, "id": 1, "name": "n", "kind": "lathe"})");
            (void)parseProject(text);  // must not crash; many of these are errors, a few load
        }
    }
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "name": true})")),
              "input: components[0].name: expected a string");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": null})")), "input: components[0].kind: expected a string");
    EXPECT_EQ(errorOf(R"({"format": [], "version": 1})"), "input: format: expected a string");
    EXPECT_EQ(errorOf(project(R"({"id": true, "kind": "lathe"})")),
              "input: components[0].id: expected a whole number >= 0");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"capEnd": "yes"}})")),
              "input: components[0].lathe.capEnd: expected true or false");
}

TEST(ProjectFile, RejectsMissingRequiredFields) {
    EXPECT_EQ(errorOf(R"({"version": 1, "components": []})"),
              "input is not a Sketchform project (it has no \"format\" field)");
    EXPECT_EQ(errorOf(R"({"format": "glTF", "version": 1})"),
              "input is not a Sketchform project (its format is \"glTF\")");
    EXPECT_EQ(errorOf(R"({"format": "sketchform"})"),
              "input is not a Sketchform project (it has no \"version\" field)");
    EXPECT_EQ(errorOf(R"({"format": "sketchform", "version": 0})"),
              "input: version: 0 is not a valid format version");
    EXPECT_EQ(errorOf(project(R"({"kind": "lathe"})")), "input: components[0].id: is missing");
    EXPECT_EQ(errorOf(project(R"({"id": 1})")), "input: components[0].kind: is missing");
    EXPECT_EQ(errorOf(project(R"({"id": 0, "kind": "lathe"})")),
              "input: components[0].id: 0 is not a valid id (ids start at 1)");
}

TEST(ProjectFile, RejectsNewerVersion) {
    EXPECT_EQ(errorOf(project(latheJson(), 3)),
              "input was written by a newer Sketchform (format version 3; this build reads up to 2)");
    auto result = parseProject(project("", 7), "scene.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(
        result.error().message,
        "scene.sketchform was written by a newer Sketchform (format version 7; this build reads up to 2)");
}

TEST(ProjectFile, AlongFunctionsRoundTripAsVersion2AndOlderFilesLoadWithout) {
    Document doc = test::richDocument();
    const ComponentId id = doc.components().front().id;
    Component c = *doc.find(id);
    AlongParams& along = c.kind == ComponentKind::Lathe ? c.lathe.along : c.sweep.along;
    along.twist = Polyline{{{0.0f, 0.0f}, {0.5f, 30.0f}, {1.0f, 720.0f}}, false};
    along.scale = Polyline{{{0.0f, 1.0f}, {1.0f, 0.125f}}, false};
    along.colours = {{0.0f, {0.9f, 0.1f, 0.0f}}, {0.4f, {1.0f, 1.0f, 1.0f}}, {1.0f, {0.0f, 0.2f, 0.7f}}};
    ASSERT_TRUE(doc.update(id, c));
    const std::string text = serializeProject(doc);
    EXPECT_NE(text.find(R"("version": 2)"), std::string::npos);
    auto loaded = parseProject(text);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const Component& back = *loaded->find(id);
    EXPECT_EQ(back.kind == ComponentKind::Lathe ? back.lathe.along : back.sweep.along, along);
    EXPECT_EQ(serializeProject(*loaded), text);
    // Without any, the file is version 1 and has no "along": what older Sketchforms wrote and read.
    const std::string plain = serializeProject(test::richDocument());
    EXPECT_NE(plain.find(R"("version": 1)"), std::string::npos);
    EXPECT_EQ(plain.find("along"), std::string::npos);
    auto old = parseProject(project(latheJson()));
    ASSERT_TRUE(old.ok()) << old.error().message;
    EXPECT_TRUE(old->components().front().lathe.along.empty());
    // Only a gradient, only on a key: still version 2.
    Document keyed = test::richDocument();
    Component k = *keyed.find(id);
    k.track.keys = {Key{0.0f, inputsOf(k), {}}, Key{10.0f, inputsOf(k), {}}};
    (k.kind == ComponentKind::Lathe ? k.track.keys[1].inputs.lathe.along : k.track.keys[1].inputs.sweep.along)
        .colours = {{0.0f, {0, 0, 0}}, {1.0f, {1, 1, 1}}};
    ASSERT_TRUE(keyed.update(id, k));
    EXPECT_NE(serializeProject(keyed).find(R"("version": 2)"), std::string::npos);
}

TEST(ProjectFile, RejectsBadAlongFunctionsNamingWhatIsWrong) {
    const std::pair<const char*, const char*> cases[] = {
        {R"({"twist": {"points": [[0, 1]]}})", "twist: a function needs at least 2 points"},
        {R"({"scale": {"points": [[0, 1], [0.7, 1], [0.2, 1]]}})", "scale: the points are unsorted"},
        {R"({"scale": {"points": [[0, 1], [1, -2]]}})", "scale: point 1 is -2"},
        {R"({"colours": [{"position": 0, "colour": [2, 0, 0]}, {"position": 1}]})",
         "colour gradient: stop 0's colour"},
        {R"({"colours": [{"position": 0.5, "colour": [1, 0, 0]}]})",
         "colour gradient: it needs at least 2 stops"},
        {R"({"colours": 3})", "components[0].lathe.along.colours: expected an array"},
        {R"({"twist": [[0, 0], [1, 1]]})", "components[0].lathe.along.twist: expected an object"},
        {R"({"colours": [{"position": "start", "colour": [1, 0, 0]}]})",
         "components[0].lathe.along.colours[0].position: expected a number"},
    };
    for (const auto& [along, message] : cases) {
        const std::string text =
            R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [[0, 0.5], [2, 0.5]]},
            "along": )" +
            std::string(along) + "}}";
        const std::string error = errorOf(project(text, 2));
        EXPECT_NE(error.find(message), std::string::npos) << along << ": " << error;
    }
    std::string many = R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [[0, 0.5], [2, 0.5]]},
        "along": {"colours": [)";
    for (int i = 0; i < 300; ++i) many += std::string(i ? "," : "") + R"({"position": 0})";
    many += "]}}}";
    EXPECT_NE(errorOf(project(many, 2)).find("more than the limit of 256"), std::string::npos);
}

TEST(ProjectFile, RejectsUnknownKind) {
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "extrude"})")),
              "input: components[0].kind: unknown kind \"extrude\" (expected \"lathe\" or \"sweep\")");
    const std::string longKind(5000, 'k');
    const std::string message = errorOf(project(R"({"id": 1, "kind": ")" + longKind + "\"}"));
    EXPECT_LT(message.size(), 200u) << "a long value from the file is shortened in the message";
}

TEST(ProjectFile, RejectsDuplicateIds) {
    EXPECT_EQ(errorOf(project(latheJson() + "," + latheJson("", "2") + "," + latheJson("", "1"))),
              "input: components[2].id: id 1 is also used by components[0]");
}

TEST(ProjectFile, RejectsUnknownParentsAndCycles) {
    EXPECT_EQ(errorOf(project(latheJson(R"("parent": 9)"))),
              "input: components[0].parent: 9 is not the id of any component");
    EXPECT_EQ(errorOf(project(latheJson(R"("parent": 1)"))),
              "input: components[0].parent: the parent links form a cycle (a component would be its own "
              "ancestor)");
    const std::string cycle = latheJson(R"("parent": 3)", "1") + "," + latheJson(R"("parent": 1)", "2") +
                              "," + latheJson(R"("parent": 2)", "3") + "," + latheJson("", "4");
    EXPECT_NE(errorOf(project(cycle)).find("the parent links form a cycle"), std::string::npos);
    // A long chain is fine.
    std::string chain = latheJson("", "1");
    for (int id = 2; id <= 300; ++id) {
        // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict, a known false positive) on "," + string.
        chain += ',';
        chain += latheJson(R"("parent": )" + std::to_string(id - 1), std::to_string(id));
    }
    auto loaded = parseProject(project(chain));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->size(), 300u);
}

TEST(ProjectFile, MirrorsRoundTrip) {
    Document doc = test::richDocument();
    const ComponentId source = doc.components().front().id;
    Component mirror = doc.components().front();
    mirror.name = "Mirror";
    mirror.parent = kNoComponent;
    mirror.track = {};
    mirror.mirrorOf = source;
    mirror.mirrorAxis = 2;
    const ComponentId id = doc.add(mirror).value();
    const std::string text = serializeProject(doc);
    EXPECT_NE(text.find(R"("mirrorOf": )" + std::to_string(source)), std::string::npos);
    EXPECT_NE(text.find(R"("mirrorAxis": "z")"), std::string::npos);
    auto loaded = parseProject(text);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->find(id)->mirrorOf, source);
    EXPECT_EQ(loaded->find(id)->mirrorAxis, 2);
    EXPECT_EQ(serializeProject(*loaded), text);
    // A document without mirrors writes neither member, so older files and their saves are unchanged.
    EXPECT_EQ(serializeProject(test::richDocument()).find("mirror"), std::string::npos);
}

TEST(ProjectFile, SubdivisionLevelsRoundTripAndOlderFilesLoadAsZero) {
    Document doc = test::richDocument();
    const ComponentId id = doc.components().front().id;
    Component c = *doc.find(id);
    c.subdivision = 2;
    ASSERT_TRUE(doc.update(id, c));
    const std::string text = serializeProject(doc);
    EXPECT_NE(text.find(R"("subdivision": 2)"), std::string::npos);
    auto loaded = parseProject(text);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->find(id)->subdivision, 2);
    EXPECT_EQ(serializeProject(*loaded), text);
    // Level 0 writes nothing, so a file from before subdivision existed loads as 0 and saves unchanged.
    EXPECT_EQ(serializeProject(test::richDocument()).find("subdivision"), std::string::npos);
    auto old = parseProject(project(latheJson()));
    ASSERT_TRUE(old.ok()) << old.error().message;
    EXPECT_EQ(old->components().front().subdivision, 0);
}

TEST(ProjectFile, RejectsBadSubdivisionLevelsNamingTheField) {
    EXPECT_EQ(
        errorOf(project(latheJson(R"("subdivision": 4)"))),
        "input: components[0].subdivision: 4 is not a subdivision level (expected a whole number from 0 "
        "to 3)");
    EXPECT_EQ(
        errorOf(project(latheJson(R"("subdivision": -1)"))),
        "input: components[0].subdivision: -1 is not a subdivision level (expected a whole number from 0 "
        "to 3)");
    for (const char* bad : {R"("subdivision": 1.5)", R"("subdivision": "two")", R"("subdivision": true)"}) {
        const std::string message = errorOf(project(latheJson(bad)));
        EXPECT_EQ(message.rfind("input: components[0].subdivision: ", 0), 0u) << bad << ": " << message;
    }
}

TEST(ProjectFile, RejectsBadMirrorsNamingTheField) {
    const std::string source = latheJson("", "1");
    EXPECT_EQ(errorOf(project(source + "," + latheJson(R"("mirrorOf": 9)", "2"))),
              "input: components[1].mirrorOf: 9 is not the id of any component");
    EXPECT_EQ(errorOf(project(latheJson(R"("mirrorOf": 1)", "1"))),
              "input: components[0].mirrorOf: a component cannot be a mirror of itself");
    EXPECT_EQ(errorOf(project(source + "," + latheJson(R"("mirrorOf": 1)", "2") + "," +
                              latheJson(R"("mirrorOf": 2)", "3"))),
              "input: components[2].mirrorOf: 2 is itself a mirror (a mirror cannot mirror a mirror)");
    EXPECT_EQ(errorOf(project(source + "," + latheJson(R"("mirrorOf": 1, "mirrorAxis": "w")", "2"))),
              "input: components[1].mirrorAxis: unknown axis \"w\" (expected \"x\", \"y\" or \"z\")");
    EXPECT_EQ(errorOf(project(source + "," + latheJson(R"("mirrorOf": 1, "mirrorAxis": 1)", "2"))),
              "input: components[1].mirrorAxis: expected a string");
    EXPECT_EQ(errorOf(project(source + "," + latheJson(R"("mirrorOf": 1, "parent": 1)", "2"))),
              "input: components[1].parent: a mirror cannot have a parent");
    EXPECT_EQ(errorOf(project(latheJson(R"("parent": 2)", "1") + "," + latheJson(R"("mirrorOf": 1)", "2"))),
              "input: components[0].parent: the parent links form a cycle (a component would be its own "
              "ancestor)");
    const std::string sweep = R"({"id": 2, "name": "S", "kind": "sweep", "mirrorOf": 1, "sweep": {
        "bounding": {"points": [[0, 0], [2, -1], [4, 0], [2, 1]], "closed": true},
        "central": {"points": [[0.5, 0], [3.5, 0]], "closed": false}, "sampleLength": 0.25, "pointsPerRing": 8}})";
    EXPECT_EQ(errorOf(project(source + "," + sweep)),
              "input: components[1].kind: a mirror must have its source's kind (\"lathe\")");
    EXPECT_EQ(errorOf(project(source + "," + latheJson(R"("mirrorOf": "one")", "2"))),
              "input: components[1].mirrorOf: expected a whole number >= 0");
    auto ok = parseProject(project(source + "," + latheJson(R"("mirrorOf": 1, "mirrorAxis": "y")", "2")));
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok->find(2)->mirrorAxis, 1);
}

TEST(ProjectFile, RejectsHugeSizes) {
    std::string points = "[0, 0.5]";
    for (std::size_t i = 0; i < kMaxCurvePoints; ++i) points += ",[1,1]";
    EXPECT_EQ(
        errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [)" + points + "]}}}")),
        "input: components[0].lathe.profile.points: has 1048577 points, more than the limit of 1048576");

    std::string components = "{}";
    for (std::size_t i = 0; i < kMaxComponents; ++i) components += ",{}";
    EXPECT_EQ(errorOf(project(components)),
              "input: components: has 100001 components, more than the limit of 100000");
}

TEST(ProjectFile, RejectsNonFiniteAndAbsurdNumbers) {
    const std::string nanText = project(R"({"id": 1, "kind": "lathe", "lathe": {"lean": NaN}})");
    EXPECT_EQ(errorOf(nanText).rfind("input is not valid JSON (line 1, column ", 0), 0u) << errorOf(nanText);
    const std::string infText = project(R"({"id": 1, "kind": "lathe", "lathe": {"lean": -Infinity}})");
    EXPECT_EQ(errorOf(infText).rfind("input is not valid JSON (line 1, column ", 0), 0u) << errorOf(infText);
    EXPECT_NE(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"lean": 1e400}})"))
                  .find("(it is too large for a 64-bit float)"),
              std::string::npos);
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"lean": 1e39}})")),
              "input: components[0].lathe.lean: 1e+39 is too large for a 32-bit float");
    EXPECT_EQ(
        errorOf(
            project(R"({"id": 1, "kind": "lathe", "lathe": {"profile": {"points": [[0, 1], [2e6, 1]]}}})")),
        "input: components[0].lathe.profile.points[1][0]: 2e+06 is beyond the coordinate limit of 1e+06");
    EXPECT_EQ(errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"pointsPerRing": 99999999999}})")),
              "input: components[0].lathe.pointsPerRing: 99999999999 is out of range");
    EXPECT_EQ(errorOf(project(R"({"id": 18446744073709551616, "kind": "lathe"})")),
              "input: components[0].id: expected a whole number >= 0");
}

// Numbers that would reach undefined behaviour inside rapidjson 1.1.0 are refused first.
TEST(ProjectFile, RejectsNumbersTheJsonParserCannotReadSafely) {
    EXPECT_EQ(
        errorOf(project(R"({"id": 1, "kind": "lathe", "lathe": {"lean": 0e300}})")),
        "input has a number Sketchform cannot read at line 1, column 100 (a zero with a large exponent or "
        "many decimal places; write it as 0)");
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": -0.000e-40})")
                  .find("a zero with a large exponent"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": 0.00000000000000000000000})")
                  .find("a zero with"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": 1)" + std::string(1000, '0') + "}")
                  .find("it is 1001 characters long, more than 1000"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": )" + std::string(66, '6') + "e308}")
                  .find("(it is too large for a 64-bit float)"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": 0.0012e-330})").find("too small"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": 0.)" + std::string(329, '0') + "1}")
                  .find("too small"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"format": "sketchform", "version": 1, "x": 1.84467440737095516155e3})")
                  .find("its digits start with 18446744073709551615"),
              std::string::npos);
    EXPECT_EQ(
        errorOf(
            R"({"format": "sketchform", "version": 1, "x": [18446744073709551615, 1.8446744073709551615000]})"),
        "(loaded)");
    // Zeros with small exponents, numbers near the ends of the range, and numbers inside strings are fine.
    EXPECT_EQ(
        errorOf(R"({"format": "sketchform", "version": 1, "x": [1.5e308, 123e306, 4.9e-324, 0.01e-322]})"),
        "(loaded)");
    auto loaded = parseProject(project(R"({"id": 1, "name": "0e300", "kind": "lathe", "lathe": {"lean": 0e5,
        "profile": {"points": [[0, 0.5], [1, 1]]}, "capStart": false}, "colour": [0.0e-3, 1E0, 5e-1]})"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->components()[0].colour, glm::vec3(0.0f, 1.0f, 0.5f));
    EXPECT_EQ(loaded->components()[0].name, "0e300");
}

// Generator inputs are checked by validateComponent, whose message follows the path.
TEST(ProjectFile, RejectsInvalidGeneratorInputs) {
    const std::string profile = R"("profile": {"points": [[0, 0.5], [1, 1]]})";
    for (const std::string bad :
         {R"("pointsPerRing": 2)", R"("pointsPerRing": 100000)", R"("sampleLength": 0)",
          R"("sampleLength": -1)", R"("profile": {"points": [[0, 1]]})",
          R"("profile": {"points": [[0, 1], [0, 1]]})"}) {
        const std::string members = bad.find("profile") == std::string::npos ? profile + ", " + bad : bad;
        const std::string message =
            errorOf(project(R"({"id": 1, "name": "Pot", "kind": "lathe", "lathe": {)" + members + "}}"));
        EXPECT_EQ(message.rfind("input: components[0]: ", 0), 0u) << bad << ": " << message;
        EXPECT_NE(message.find("Pot"), std::string::npos) << bad << ": " << message;
    }
}

TEST(ProjectFile, RejectsMalformedBytes) {
    const std::string badUtf8 =
        errorOf(project(R"({"id": 1, "kind": "lathe", "name": "bad )" + std::string("\xC3\x28") + "\"}"));
    EXPECT_EQ(badUtf8.rfind("input is not valid JSON (line 1, column ", 0), 0u) << badUtf8;
    EXPECT_NE(badUtf8.find(": Invalid encoding in string.)"), std::string::npos) << badUtf8;
    const std::string withNul = project(latheJson()) + std::string(1, '\0') + "junk";
    EXPECT_EQ(errorOf(withNul).rfind("input is not a text file (it holds a NUL byte at line 3, column ", 0),
              0u)
        << errorOf(withNul);
}

TEST(ProjectFile, RejectsANameEscapingALoneSurrogate) {
    // Valid JSON text whose \u escape decodes to bytes that are not UTF-8: the name could not be saved
    // and opened again, so it is refused on loading (found by the fuzzer's round trip).
    auto named = [](const std::string& name) {
        std::string text = latheJson();
        return project(text.replace(text.find("\"Pot\""), 5, "\"" + name + "\""));
    };
    const std::string message = errorOf(named("a\\udc00b"));
    EXPECT_NE(message.find("components[0].name: is not valid UTF-8"), std::string::npos) << message;
    auto fine = parseProject(named("\\u00e9\\ud83d\\ude00"));
    ASSERT_TRUE(fine.ok()) << "escaped BMP characters and surrogate pairs are fine: " << fine.error().message;
    EXPECT_EQ(fine->components()[0].name, "\xC3\xA9\xF0\x9F\x98\x80");
}

TEST(ProjectFile, RejectsDeepNesting) {
    const std::string deep(200000, '[');
    EXPECT_EQ(errorOf(deep),
              "input is not a Sketchform project (it nests more than 32 levels deep at line 1, column 33)");
    std::string deepMember = R"({"format": "sketchform", "version": 1, "x": )" + std::string(100000, '[');
    EXPECT_NE(errorOf(deepMember).find("nests more than 32 levels"), std::string::npos);
}

TEST(ProjectFile, IgnoresUnknownMembers) {
    auto loaded = parseProject(project(latheJson(R"("future": {"a": [1, 2, {"b": null}]})")));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->size(), 1u);
}

TEST(ProjectFile, RoundTripOfAnimatedComponentsAndTimelineIsExact) {
    const Document original = test::animatedDocument();
    ASSERT_EQ(original.components()[0].track.keys.size(), 3u);
    ASSERT_EQ(original.components()[1].track.keys.size(), 2u);
    const std::string text = serializeProject(original);
    auto loaded = parseProject(text);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    test::expectSameComponents(original, *loaded);
    EXPECT_EQ(loaded->timeline(), original.timeline());
    EXPECT_TRUE(loaded->components()[0].track.constantTopology);
    EXPECT_EQ(loaded->components()[1].track.keys[0].easing.kind, EasingKind::Elastic);
    EXPECT_NE(text.find(R"("kind": "stepped")"), std::string::npos) << "easing kinds are saved by name";
    EXPECT_EQ(serializeProject(*loaded), text);
}

TEST(ProjectFile, LoadsAFileWithoutTrackOrTimelineWithDefaults) {
    auto loaded = parseProject(project(latheJson()));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->components()[0].track, Track{});
    EXPECT_EQ(loaded->timeline(), Timeline{});
}

// Keeps the files saved before animation existed (and the committed assets) byte-identical.
TEST(ProjectFile, WritesNoTrackOrTimelineForAStaticDocument) {
    const std::string text = serializeProject(test::richDocument());
    EXPECT_EQ(text.find("\"track\""), std::string::npos) << text;
    EXPECT_EQ(text.find("\"timeline\""), std::string::npos) << text;
}

// A key of the lathe in latheJson at `frame`, with its own `extra` members appended to the key.
std::string keyJson(const std::string& frame, const std::string& extra = "",
                    const std::string& pointsPerRing = "8") {
    return R"({"frame": )" + frame +
           R"(, "inputs": {"lathe": {"profile": {"points": [[0, 0.5], [1, 1], [2, 0.5]]},
        "sampleLength": 0.25, "pointsPerRing": )" +
           pointsPerRing + "}}" + (extra.empty() ? "" : ", " + extra) + "}";
}

// Two components, the second with a track of the given keys: the message must name components[1].
std::string animatedProject(const std::string& keys) {
    return project(latheJson() + "," + latheJson(R"("track": {"keys": [)" + keys + "]}", "2"));
}

TEST(ProjectFile, LoadsAValidTrackAndTimelineWrittenByHand) {
    auto loaded = parseProject(R"({"format": "sketchform", "version": 1, "components": [)" +
                               latheJson(R"("track": {"keys": [)" + keyJson("1") + "," +
                                         keyJson("5", R"("easing": {"kind": "sine"})") + "]}") +
                               R"(], "timeline": {"framesPerSecond": 30, "endFrame": 90}})");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->components()[0].track.keys.size(), 2u);
    EXPECT_EQ(loaded->components()[0].track.keys[1].frame, 5.0f);
    EXPECT_EQ(loaded->components()[0].track.keys[1].easing.kind, EasingKind::Sine);
    EXPECT_EQ(loaded->timeline().framesPerSecond, 30.0f);
    EXPECT_EQ(loaded->timeline().startFrame, Timeline{}.startFrame);
    EXPECT_EQ(loaded->timeline().endFrame, 90);
}

TEST(ProjectFile, RejectsDuplicateKeyFrames) {
    EXPECT_EQ(errorOf(animatedProject(keyJson("1") + "," + keyJson("5") + "," + keyJson("5"))),
              "input: components[1].track.keys[2].frame: two keys are at frame 5; a frame can hold one key");
    EXPECT_EQ(errorOf(animatedProject(keyJson("5") + "," + keyJson("1")))
                  .rfind("input: components[1].track.keys[1].frame: key at frame 1 comes after", 0),
              0u);
}

TEST(ProjectFile, RejectsAHugeOrMissingKeyFrame) {
    const std::string huge = errorOf(animatedProject(keyJson("1") + "," + keyJson("1e30")));
    EXPECT_EQ(huge.rfind("input: components[1].track.keys[1].frame: ", 0), 0u) << huge;
    EXPECT_NE(huge.find("is outside the range"), std::string::npos) << huge;
    EXPECT_EQ(errorOf(animatedProject(keyJson("1e39"))),
              "input: components[1].track.keys[0].frame: 1e+39 is too large for a 32-bit float");
    EXPECT_EQ(errorOf(animatedProject(R"({"easing": {"kind": "sine"}})")),
              "input: components[1].track.keys[0].frame: is missing");
}

TEST(ProjectFile, RejectsAnUnknownEasingKindNamingIt) {
    EXPECT_EQ(errorOf(animatedProject(keyJson("1", R"("easing": {"kind": "bouncy"})"))),
              "input: components[1].track.keys[0].easing.kind: unknown easing kind \"bouncy\" (expected "
              "\"linear\", \"sine\", \"elastic\", \"stepped\" or \"drawn\")");
}

TEST(ProjectFile, RejectsAFlatDrawnEasing) {
    const std::string flat =
        R"("easing": {"kind": "drawn", "drawn": {"points": [[0, 1], [0.5, 1], [1, 1]]}})";
    const std::string message = errorOf(animatedProject(keyJson("1") + "," + keyJson("2", flat)));
    EXPECT_EQ(message.rfind("input: components[1].track.keys[1].easing: key at frame 2: drawn easing", 0), 0u)
        << message;
}

TEST(ProjectFile, RejectsAKeyWhoseInputsAreInvalid) {
    const std::string message = errorOf(animatedProject(keyJson("1") + "," + keyJson("2", "", "1")));
    EXPECT_EQ(message.rfind("input: components[1].track.keys[1].inputs: key at frame 2: ", 0), 0u) << message;
    EXPECT_NE(message.find("Pot"), std::string::npos) << "the component is named: " << message;
}

TEST(ProjectFile, RejectsTooManyKeysBeforeReadingThem) {
    std::string keys = "{}";
    for (std::size_t i = 0; i < kMaxKeys; ++i) keys += ",{}";
    EXPECT_EQ(errorOf(animatedProject(keys)),
              "input: components[1].track.keys: has 100001 keys, more than the limit of 100000");
}

TEST(ProjectFile, RejectsAnInvalidTimelineNamingTheField) {
    const std::string start = R"({"format": "sketchform", "version": 1, "timeline": )";
    const std::string zeroRate = errorOf(start + R"({"framesPerSecond": 0}})");
    EXPECT_EQ(zeroRate.rfind("input: timeline.framesPerSecond: frame rate must be more than 0", 0), 0u)
        << zeroRate;
    EXPECT_EQ(errorOf(start + R"({"startFrame": 10, "endFrame": 3}})"),
              "input: timeline.endFrame: end frame 3 is before start frame 10; the timeline must end at or "
              "after its start");
    EXPECT_EQ(errorOf(start + R"({"startFrame": 20000000, "endFrame": 20000001}})")
                  .rfind("input: timeline.startFrame: start frame 20000000 is outside", 0),
              0u);
    EXPECT_EQ(errorOf(start + R"({"loop": 1}})"), "input: timeline.loop: expected true or false");
}

TEST(ProjectFile, SaveRefusesAnInvalidTrackAndWritesNothing) {
    ScratchDir dir;
    Document doc = test::animatedDocument();
    Component broken = doc.components()[0];
    broken.track.keys[1].inputs.lathe.pointsPerRing = 1;
    ASSERT_TRUE(doc.update(broken.id, broken).ok());
    const auto result = saveProject(doc, dir / "scene.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("key at frame 12.5"), std::string::npos) << result.error().message;
    EXPECT_TRUE(dir.entries().empty());
}

TEST(ProjectFile, SaveKeepsThePreviousFileAsBackup) {
    ScratchDir dir;
    Document first;
    ASSERT_TRUE(first.add(test::cappedLathe("First")).ok());
    ASSERT_TRUE(saveProject(first, dir / "scene.sketchform").ok());
    const Document second = test::richDocument();
    ASSERT_TRUE(saveProject(second, dir / "scene.sketchform").ok());

    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"scene.sketchform", "scene.sketchform.bak"}));
    auto loaded = loadProject(dir / "scene.sketchform");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    test::expectSameComponents(second, *loaded);
    auto backup = loadProject(dir / "scene.sketchform.bak");
    ASSERT_TRUE(backup.ok()) << backup.error().message;
    test::expectSameComponents(first, *backup);
}

TEST(ProjectFile, SaveRefusesAnInvalidDocumentAndWritesNothing) {
    ScratchDir dir;
    spit(dir / "scene.sketchform", "previous");
    Document doc;
    Component bad = test::cappedLathe("Broken");
    bad.lathe.pointsPerRing = 1;
    ASSERT_TRUE(doc.add(bad).ok());
    const auto result = saveProject(doc, dir / "scene.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().message.rfind("cannot save " + (dir / "scene.sketchform").string() + ": ", 0),
              0u)
        << result.error().message;
    EXPECT_NE(result.error().message.find("Broken"), std::string::npos) << result.error().message;
    EXPECT_EQ(slurp(dir / "scene.sketchform"), "previous");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.sketchform"});
}

TEST(ProjectFile, SaveRefusesANameThatIsNotUtf8) {
    ScratchDir dir;
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("bad \xff name")).ok());
    const auto result = saveProject(doc, dir / "scene.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("is not valid UTF-8"), std::string::npos) << result.error().message;
    EXPECT_TRUE(dir.entries().empty());
}

TEST(ProjectFile, FailedSaveLeavesTheOldFile) {
    ScratchDir dir;
    const auto result = saveProject(test::richDocument(), dir / "missing" / "scene.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("No such file or directory"), std::string::npos)
        << result.error().message;
}

TEST(ProjectFile, LoadNamesTheFileInErrors) {
    ScratchDir dir;
    spit(dir / "bad.sketchform", "{\"format\": \"sketchform\", \"version\": 1, \"components\": [");
    auto result = loadProject(dir / "bad.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(
        result.error().message.rfind((dir / "bad.sketchform").string() + " is not valid JSON (line 1", 0), 0u)
        << result.error().message;
    auto missing = loadProject(dir / "none.sketchform");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("No such file or directory"), std::string::npos);
}

}  // namespace
}  // namespace sf

namespace sf {
namespace {

// Reference images (issue 17): saved relative to the project's folder, resolved against it on load.
References oneReference(const std::filesystem::path& path) {
    References references;
    ReferenceImage& image = references[ReferenceView::Sweep];
    image.path = path;
    image.centre = {1.25f, -0.5f};
    image.height = 3.5f;
    image.rotation = -90.0f;
    image.opacity = 0.3f;
    image.visible = false;
    return references;
}

TEST(ProjectReferences, AreSavedRelativeToTheProjectAndResolvedOnLoad) {
    ScratchDir dir;
    Document doc = test::richDocument();
    doc.setReferences(oneReference(dir / "pictures" / "side.png"));
    ASSERT_TRUE(saveProject(doc, dir / "scene.sketchform").ok());
    const std::string text = slurp(dir / "scene.sketchform");
    EXPECT_NE(text.find(R"("path": "pictures/side.png")"), std::string::npos) << text;
    EXPECT_EQ(text.find(dir.path().string()), std::string::npos) << "no absolute path is kept";
    const std::size_t references = text.find(R"("references")");
    ASSERT_NE(references, std::string::npos);
    EXPECT_EQ(text.find(R"("lathe")", references), std::string::npos)
        << "a view without a picture is left out";

    auto loaded = loadProject(dir / "scene.sketchform");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->references(), oneReference(dir / "pictures" / "side.png"));
    test::expectSameComponents(doc, *loaded);
}

TEST(ProjectReferences, MoveWithTheProjectFolder) {
    ScratchDir dir;
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("Pot")).ok());
    doc.setReferences(oneReference(dir / "a" / "refs" / "pot.jpg"));
    std::filesystem::create_directories(dir / "a");
    ASSERT_TRUE(saveProject(doc, dir / "a" / "pot.sketchform").ok());
    std::filesystem::rename(dir / "a", dir / "b");
    auto loaded = loadProject(dir / "b" / "pot.sketchform");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->references()[ReferenceView::Sweep].path, dir / "b" / "refs" / "pot.jpg");
}

TEST(ProjectReferences, APictureOutsideTheFolderIsReachedWithDotDot) {
    ScratchDir dir;
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("Pot")).ok());
    doc.setReferences(oneReference(dir / "pictures" / "pot.png"));
    std::filesystem::create_directories(dir / "projects");
    ASSERT_TRUE(saveProject(doc, dir / "projects" / "pot.sketchform").ok());
    EXPECT_NE(slurp(dir / "projects" / "pot.sketchform").find(R"("path": "../pictures/pot.png")"),
              std::string::npos);
    auto loaded = loadProject(dir / "projects" / "pot.sketchform");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->references()[ReferenceView::Sweep].path, dir / "pictures" / "pot.png");
}

TEST(ProjectReferences, ADocumentWithoutThemIsWrittenAsBefore) {
    const Document doc = test::richDocument();
    EXPECT_EQ(serializeProject(doc).find("references"), std::string::npos);
}

TEST(ProjectReferences, BadPlacementsAreRefusedNamingThePlace) {
    const auto withReferences = [](const std::string& references) {
        std::string text = project(latheJson());
        text.pop_back();
        return text + R"(, "references": )" + references + "}";
    };
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"path": "a.png", "opacity": 2}})")),
              "input: references.lathe: the reference image's opacity must be 0 to 1");
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"path": "a.png", "height": 0}})")),
              "input: references.lathe: the reference image's height must be 0.0001 to 100000 units");
    EXPECT_EQ(errorOf(withReferences(R"({"sweep": {"path": "a.png", "centre": [1]}})")),
              "input: references.sweep.centre: expected [x, y], an array of 2 numbers");
    EXPECT_EQ(errorOf(withReferences(R"({"sweep": {"path": "a.png", "centre": [1e6, 0]}})")),
              "input: references.sweep.centre[0]: 1e+06 is beyond the coordinate limit of 1e+05");
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"centre": [0, 0]}})")),
              "input: references.lathe.path: is missing");
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"path": ""}})")),
              "input: references.lathe.path: is empty");
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"path": 3}})")),
              "input: references.lathe.path: expected a string");
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"path": ")" + std::string(5000, 'a') + R"("}})")),
              "input: references.lathe.path: is longer than 4096 bytes");
    EXPECT_EQ(errorOf(withReferences(R"({"lathe": {"path": "a.png", "rotation": 40000}})")),
              "input: references.lathe: the reference image's rotation must be within 36000 degrees");
    // An unknown view is ignored, as unknown members are; a relative path without a base stays relative.
    auto loaded =
        parseProject(withReferences(R"({"front": {"path": "x.png"}, "lathe": {"path": "r/a.png"}})"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->references()[ReferenceView::Lathe].path, std::filesystem::path("r/a.png"));
    EXPECT_TRUE(loaded->references()[ReferenceView::Sweep].empty());
}

TEST(ProjectReferences, SaveRefusesAnInvalidPlacementAndWritesNothing) {
    ScratchDir dir;
    Document doc;
    ASSERT_TRUE(doc.add(test::cappedLathe("Pot")).ok());
    References references = oneReference(dir / "a.png");
    references[ReferenceView::Sweep].opacity = std::numeric_limits<float>::quiet_NaN();
    doc.setReferences(references);
    const auto result = saveProject(doc, dir / "scene.sketchform");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("sweep view: the reference image's opacity"), std::string::npos)
        << result.error().message;
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace sf
