#include <sketchform/scene/document.hpp>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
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

}  // namespace
}  // namespace sf
