#include <sketchform/scene/document.hpp>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <limits>

namespace sf {
namespace {

Component lathe(const char* name) {
    Component c;
    c.name = name;
    c.lathe.profile.points = {{0, 1}, {2, 1}};
    c.lathe.sampleLength = 0.5f;
    c.lathe.pointsPerRing = 8;
    return c;
}

TEST(Document, EveryEditBumpsTheRevision) {
    Document doc;
    const std::uint64_t r0 = doc.revision();
    const ComponentId a = *doc.add(lathe("a"));
    EXPECT_GT(doc.revision(), r0);
    const std::uint64_t r1 = doc.revision();
    const std::uint64_t ra = doc.find(a)->revision;
    Component changed = *doc.find(a);
    changed.lathe.lean = 0.5f;
    ASSERT_TRUE(doc.update(a, changed));
    EXPECT_GT(doc.revision(), r1);
    EXPECT_GT(doc.find(a)->revision, ra);
    const ComponentId b = *doc.add(lathe("b"));
    const std::uint64_t rb = doc.find(b)->revision;
    ASSERT_TRUE(doc.update(a, changed));
    EXPECT_EQ(doc.find(b)->revision, rb) << "editing one component leaves the other's revision alone";
    const std::uint64_t r2 = doc.revision();
    ASSERT_TRUE(doc.remove(b));
    EXPECT_GT(doc.revision(), r2);
    EXPECT_EQ(doc.find(b), nullptr);
}

TEST(Document, IdsAreStableAndNeverReused) {
    Document doc;
    const ComponentId a = *doc.add(lathe("a"));
    const ComponentId b = *doc.add(lathe("b"));
    ASSERT_TRUE(doc.remove(a));
    const ComponentId c = *doc.add(lathe("c"));
    EXPECT_NE(c, a);
    EXPECT_NE(c, b);
    EXPECT_EQ(doc.find(b)->name, "b");
}

TEST(Document, ChildMovesWithItsParent) {
    Document doc;
    Component body = lathe("body");
    body.transform.translate = {10, 0, 0};
    body.transform.scale = {2, 2, 2};
    const ComponentId parent = *doc.add(body);
    Component arm = lathe("arm");
    arm.parent = parent;
    arm.transform.translate = {0, 1, 0};
    const ComponentId child = *doc.add(arm);
    const glm::vec4 p = doc.worldMatrix(child) * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 12.0f, 1e-5f);
    EXPECT_NEAR(p.y, 2.0f, 1e-5f);
    // Removing the parent hands the child to the grandparent (here, the root).
    ASSERT_TRUE(doc.remove(parent));
    EXPECT_EQ(doc.find(child)->parent, kNoComponent);
}

TEST(Document, TransformAppliesScaleThenRotationThenTranslation) {
    Transform t;
    t.scale = {2, 1, 1};
    t.rotateDegrees = {0, 0, 90};
    t.translate = {0, 0, 5};
    const glm::vec4 p = t.matrix() * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 0.0f, 1e-5f);
    EXPECT_NEAR(p.y, 2.0f, 1e-5f);
    EXPECT_NEAR(p.z, 5.0f, 1e-5f);
}

TEST(Document, RejectsParentCyclesAndUnknownIds) {
    Document doc;
    const ComponentId a = *doc.add(lathe("a"));
    Component cb = lathe("b");
    cb.parent = a;
    const ComponentId b = *doc.add(cb);
    Result<void> cycle = doc.setParent(a, b);
    ASSERT_FALSE(cycle);
    EXPECT_NE(cycle.error().message.find("descendant"), std::string::npos);
    EXPECT_FALSE(doc.setParent(a, a));
    EXPECT_FALSE(doc.setParent(a, 999));
    EXPECT_FALSE(doc.remove(999));
    EXPECT_FALSE(doc.update(999, lathe("x")));
    Component orphan = lathe("orphan");
    orphan.parent = 12345;
    EXPECT_FALSE(doc.add(orphan));
    EXPECT_EQ(doc.size(), 2u) << "failed edits change nothing";
}

TEST(Document, FromComponentsChecksIdsAndParents) {
    Component a = lathe("a");
    a.id = 5;
    Component b = lathe("b");
    b.id = 9;
    b.parent = 5;
    Result<Document> ok = Document::fromComponents({a, b});
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->find(9)->parent, 5u);
    EXPECT_GT(*ok->add(lathe("c")), 9u) << "new ids continue after the loaded ones";
    Component dup = b;
    dup.id = 5;
    EXPECT_FALSE(Document::fromComponents({a, dup}));
    Component zero = a;
    zero.id = 0;
    EXPECT_FALSE(Document::fromComponents({zero}));
    a.parent = 9;
    Result<Document> cycle = Document::fromComponents({a, b});
    ASSERT_FALSE(cycle);
    EXPECT_NE(cycle.error().message.find("cycle"), std::string::npos);
    Component lost = lathe("lost");
    lost.id = 1;
    lost.parent = 77;
    EXPECT_FALSE(Document::fromComponents({lost}));
}

TEST(Document, ValidateComponentChecksOwnFieldsAndGeneratorInputs) {
    EXPECT_TRUE(validateComponent(lathe("ok")));
    Component c = lathe("bad");
    c.transform.scale = {0, 1, 1};
    EXPECT_NE(validateComponent(c).error().message.find("component 'bad': scale"), std::string::npos);
    c = lathe("bad");
    c.transform.translate.x = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(validateComponent(c));
    c = lathe("bad");
    c.colour = {2, 0, 0};
    EXPECT_FALSE(validateComponent(c));
    c = lathe("bad");
    c.lathe.pointsPerRing = 1;
    EXPECT_NE(validateComponent(c).error().message.find("component 'bad': points per ring"),
              std::string::npos);
    c = lathe("sweepy");
    c.kind = ComponentKind::Sweep;  // a sweep with no outline
    EXPECT_NE(validateComponent(c).error().message.find("bounding curve"), std::string::npos);
}

TEST(Document, LongNamesAreRefusedWithAShortMessage) {
    Component c = lathe("");
    c.name.assign(kMaxNameLength + 1, 'x');
    Result<void> r = validateComponent(c);
    ASSERT_FALSE(r);
    EXPECT_LT(r.error().message.size(), 100u);
    EXPECT_NE(r.error().message.find("name is longer than 256 bytes"), std::string::npos);
    c.name.assign(kMaxNameLength, 'x');
    EXPECT_TRUE(validateComponent(c));
}

TEST(Document, DeepHierarchiesStayFast) {
    // A chain of 5000 parents: lookups are by id, so loading and placing it is O(n * depth) at worst,
    // not O(n^2 * depth). (Correctness check; speed is for benchmarks, but a quadratic walk here would
    // take minutes under the sanitizers.)
    std::vector<Component> chain;
    for (ComponentId id = 1; id <= 5000; ++id) {
        Component c = lathe("link");
        c.id = id;
        c.parent = id - 1;
        c.transform.translate = {1, 0, 0};
        chain.push_back(c);
    }
    Result<Document> doc = Document::fromComponents(std::move(chain));
    ASSERT_TRUE(doc) << doc.error().message;
    EXPECT_NEAR((doc->worldMatrix(5000) * glm::vec4(0, 0, 0, 1)).x, 5000.0f, 1e-2f);
    ASSERT_TRUE(doc->remove(2500));
    EXPECT_EQ(doc->find(2501)->parent, 2499u);
    EXPECT_EQ(doc->find(5000)->name, "link");
}

TEST(Document, GenerateComponentUsesItsKind) {
    Component c = lathe("a");
    Mesh mesh;
    ASSERT_TRUE(generateComponent(c, mesh));
    EXPECT_EQ(mesh.vertexCount(), 5u * 8u);
    c.kind = ComponentKind::Sweep;
    c.sweep.bounding = Polyline{{{0, -1}, {4, -1}, {4, 1}, {0, 1}}, true};
    c.sweep.sampleLength = 0.5f;
    c.sweep.pointsPerRing = 6;
    ASSERT_TRUE(generateComponent(c, mesh));
    EXPECT_EQ(mesh.vertexCount() % 6, 0u);
}

TEST(Document, ComponentRingsExpandToTheBytesGenerateComponentMakes) {
    Component c = lathe("a");
    c.lathe.yOffset = Polyline{{{0, 0}, {2, 0.5f}, {4, -0.5f}}, false};
    c.lathe.lean = 1.0f;
    for (ComponentKind kind : {ComponentKind::Lathe, ComponentKind::Sweep}) {
        c.kind = kind;
        c.sweep.bounding = Polyline{{{0, -1}, {4, -1}, {4, 1}, {0, 1}}, true};
        c.sweep.sampleLength = 0.5f;
        c.sweep.pointsPerRing = 6;
        Mesh generated;
        ASSERT_TRUE(generateComponent(c, generated));
        Result<RingSet> rings = componentRings(c);
        ASSERT_TRUE(rings.ok()) << rings.error().message;
        Mesh expanded;
        expandRings(*rings, expanded);
        ASSERT_EQ(expanded.positions.size(), generated.positions.size());
        EXPECT_EQ(std::memcmp(expanded.positions.data(), generated.positions.data(),
                              generated.positions.size() * sizeof(glm::vec3)),
                  0);
        EXPECT_EQ(std::memcmp(expanded.normals.data(), generated.normals.data(),
                              generated.normals.size() * sizeof(glm::vec3)),
                  0);
        EXPECT_EQ(expanded.uvs, generated.uvs);
        ASSERT_TRUE(expanded.topology && generated.topology);
        EXPECT_EQ(expanded.topology->triangles, generated.topology->triangles);
        EXPECT_EQ(expanded.capTriangles, generated.capTriangles);
    }
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points.resize(1);
    EXPECT_FALSE(componentRings(c).ok()) << "the same checks as generateComponent";
}

// --- Mirrors (document.hpp, "Mirrors").

Component mirrorOf(ComponentId source, std::uint8_t axis = 0, const char* name = "m") {
    Component c = lathe(name);
    c.mirrorOf = source;
    c.mirrorAxis = axis;
    return c;
}

void expectNear(const glm::mat4& a, const glm::mat4& b) {
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(a[col][row], b[col][row], 1e-5f) << col << "," << row;
    }
}

TEST(DocumentMirror, MirrorMatrixReflectsOneAxis) {
    EXPECT_EQ(mirrorMatrix(0) * glm::vec4(1, 2, 3, 1), glm::vec4(-1, 2, 3, 1));
    EXPECT_EQ(mirrorMatrix(1) * glm::vec4(1, 2, 3, 1), glm::vec4(1, -2, 3, 1));
    EXPECT_EQ(mirrorMatrix(2) * glm::vec4(1, 2, 3, 1), glm::vec4(1, 2, -3, 1));
    EXPECT_EQ(glm::determinant(mirrorMatrix(1)), -1.0f);
}

TEST(DocumentMirror, WorldMatrixIsTheReflectionOfTheSourcesWorld) {
    Document doc;
    Component parent = lathe("body");
    parent.transform.translate = {0, 5, 0};
    const ComponentId body = *doc.add(parent);
    Component arm = lathe("right arm");
    arm.parent = body;
    arm.transform.translate = {2, 0, 1};
    arm.transform.rotateDegrees = {10, 20, 30};
    const ComponentId right = *doc.add(arm);
    Component m = mirrorOf(right, 0, "left arm");
    m.transform.translate = {100, 100, 100};  // not used while it is a mirror
    const ComponentId left = *doc.add(m);
    expectNear(doc.worldMatrix(left), mirrorMatrix(0) * doc.worldMatrix(right));
    const glm::vec4 hand = doc.worldMatrix(left) * glm::vec4(1, 0, 0, 1);
    const glm::vec4 source = doc.worldMatrix(right) * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(hand.x, -source.x, 1e-5f);
    EXPECT_NEAR(hand.y, source.y, 1e-5f);
    EXPECT_NEAR(hand.z, source.z, 1e-5f);
    EXPECT_LT(glm::determinant(doc.worldMatrix(left)), 0.0f);
    // A child of a mirror sits in the mirror's (reflected) frame.
    Component hat = lathe("glove");
    hat.parent = left;
    hat.transform.translate = {0, 1, 0};
    const ComponentId glove = *doc.add(hat);
    expectNear(doc.worldMatrix(glove), doc.worldMatrix(left) * hat.transform.matrix());
}

TEST(DocumentMirror, AMirrorTakesAndKeepsItsSourcesShape) {
    Document doc;
    Component src = lathe("a");
    src.lathe.lean = 0.25f;
    const ComponentId a = *doc.add(src);
    const ComponentId m = *doc.add(mirrorOf(a));  // its own profile differs: the source's is copied
    EXPECT_EQ(doc.find(m)->lathe, doc.find(a)->lathe);
    const std::uint64_t before = doc.find(m)->revision;
    Component edited = *doc.find(a);
    edited.lathe.profile.points = {{0, 2}, {3, 2}};
    ASSERT_TRUE(doc.update(a, edited));
    EXPECT_EQ(doc.find(m)->lathe, edited.lathe) << "an edit of the source is copied into its mirrors";
    EXPECT_GT(doc.find(m)->revision, before);
    // A source may change kind: its mirrors follow.
    edited.kind = ComponentKind::Sweep;
    edited.sweep.bounding = Polyline{{{0, 0}, {2, -1}, {4, 0}, {2, 1}}, true};
    edited.sweep.central = Polyline{{{0.5f, 0}, {3.5f, 0}}, false};
    ASSERT_TRUE(doc.update(a, edited));
    EXPECT_EQ(doc.find(m)->kind, ComponentKind::Sweep);
    EXPECT_EQ(doc.find(m)->sweep, edited.sweep);
}

TEST(DocumentMirror, RulesAreCheckedWithSentences) {
    Document doc;
    const ComponentId a = *doc.add(lathe("a"));
    const ComponentId b = *doc.add(lathe("b"));
    const ComponentId m = *doc.add(mirrorOf(a, 0, "m"));

    auto refused = [](const auto& result, const char* says) {
        ASSERT_FALSE(result.ok()) << says;
        EXPECT_NE(result.error().message.find(says), std::string::npos) << result.error().message;
    };
    refused(doc.add(mirrorOf(99)), "mirrors component 99, which does not exist");
    refused(doc.add(mirrorOf(m, 0, "mm")), "cannot mirror 'm', which is itself a mirror");
    Component self = *doc.find(b);
    self.mirrorOf = b;
    refused(doc.update(b, self), "'b' cannot be a mirror of itself");
    Component parented = mirrorOf(a);
    parented.parent = b;
    refused(doc.add(parented), "is a mirror and cannot have a parent");
    refused(doc.setParent(m, b), "is a mirror and cannot have a parent");
    Component keyed = mirrorOf(a);
    keyed.track.keys.push_back(Key{});
    refused(doc.add(keyed), "is a mirror and cannot have keys");
    Component sweepMirror = mirrorOf(a);
    sweepMirror.kind = ComponentKind::Sweep;
    refused(doc.add(sweepMirror), "is a sweep but mirrors 'a', a lathe");
    Component becomes = *doc.find(a);
    becomes.mirrorOf = b;
    refused(doc.update(a, becomes), "'a' has mirrors ('m') and cannot become a mirror itself");
    // The source under its own mirror would make the world matrix a loop.
    Component under = *doc.find(a);
    under.parent = m;
    refused(doc.update(a, under), "cannot be a child of its own descendant");
    Component badAxis = mirrorOf(a);
    badAxis.mirrorAxis = 3;
    EXPECT_FALSE(validateComponent(badAxis).ok());
    refused(doc.add(badAxis), "'m' has mirror axis 3 (expected 0, 1 or 2)");
    EXPECT_NE(validateComponent(badAxis).error().message.find("mirror axis must be 0 (x), 1 (y) or 2 (z)"),
              std::string::npos);
    EXPECT_EQ(doc.size(), 3u) << "nothing refused was added";
    EXPECT_EQ(doc.find(m)->parent, kNoComponent);
}

TEST(DocumentMirror, RemovingTheSourceMakesItsMirrorsOrdinary) {
    Document doc;
    Component src = lathe("right");
    src.transform.translate = {2, 1, 3};
    src.transform.rotateDegrees = {15, 25, 35};
    src.transform.scale = {1, 2, 0.5f};
    const ComponentId a = *doc.add(src);
    const ComponentId m = *doc.add(mirrorOf(a, 0, "left"));
    const ComponentId z = *doc.add(mirrorOf(a, 2, "back"));
    const glm::mat4 shownLeft = doc.worldMatrix(m);
    const glm::mat4 shownBack = doc.worldMatrix(z);
    const LatheParams shape = doc.find(a)->lathe;
    ASSERT_TRUE(doc.remove(a));
    const Component* left = doc.find(m);
    ASSERT_NE(left, nullptr);
    EXPECT_EQ(left->mirrorOf, kNoComponent);
    EXPECT_EQ(left->lathe, shape) << "its copied shape stays";
    EXPECT_EQ(left->name, "left");
    // The source had no parent: each stays exactly where it was shown.
    expectNear(doc.worldMatrix(m), shownLeft);
    expectNear(doc.worldMatrix(z), shownBack);
    EXPECT_LT(glm::determinant(doc.worldMatrix(m)), 0.0f);
    // Ordinary now: it may take a parent and keys.
    const ComponentId p = *doc.add(lathe("p"));
    EXPECT_TRUE(doc.setParent(m, p));
}

TEST(DocumentMirror, MirroredTransformMatchesTheReflectedMatrix) {
    Transform t;
    t.translate = {1, -2, 3};
    t.rotateDegrees = {30, -45, 60};
    t.scale = {2, 0.5f, 1.5f};
    for (int axis = 0; axis < 3; ++axis) {
        expectNear(mirroredTransform(t, axis).matrix(), mirrorMatrix(axis) * t.matrix());
    }
}

TEST(DocumentMirror, FromComponentsChecksTheSameRules) {
    Component a = lathe("a");
    a.id = 1;
    Component m = mirrorOf(1, 1, "m");
    m.id = 2;
    Result<Document> ok = Document::fromComponents({a, m});
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok->find(2)->lathe, a.lathe);
    expectNear(ok->worldMatrix(2), mirrorMatrix(1) * a.transform.matrix());

    Component missing = m;
    missing.mirrorOf = 7;
    EXPECT_FALSE(Document::fromComponents({a, missing}).ok());
    Component mm = mirrorOf(2, 0, "mm");
    mm.id = 3;
    Result<Document> chained = Document::fromComponents({a, m, mm});
    ASSERT_FALSE(chained.ok());
    EXPECT_NE(chained.error().message.find("'m' has mirrors ('mm') and cannot become a mirror itself"),
              std::string::npos)
        << chained.error().message;
    Component self = mirrorOf(4, 0, "self");
    self.id = 4;
    EXPECT_FALSE(Document::fromComponents({a, self}).ok());
    // The source a child of its own mirror: a loop of parent and mirror links.
    Component child = a;
    child.parent = 2;
    Result<Document> loop = Document::fromComponents({child, m});
    ASSERT_FALSE(loop.ok());
}

}  // namespace
}  // namespace sf
