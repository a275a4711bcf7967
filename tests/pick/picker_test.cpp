#include <sketchform/anim/keyframes.hpp>
#include <sketchform/pick/picker.hpp>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace sf {
namespace {

// A 64-sided tube along local x from 0 to `length`: its facets lie within 1 - cos(pi / 64) = 0.0012 of
// the true circle, which bounds every position tolerance below (times the scale, where scaled), and its
// face normals within pi / 64 (cos = 0.9988) of the true normal.
constexpr float kSagitta = 1.3e-3f;
constexpr float kNormalDot = 0.998f;

Component tube(float radius = 1.0f, float length = 2.0f, glm::vec3 at = glm::vec3(0.0f)) {
    Component c;
    c.name = "tube";
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = {{0.0f, radius}, {length, radius}};
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 64;
    c.lathe.capStart = c.lathe.capEnd = true;
    c.transform.translate = at;
    return c;
}

// A Document, an Evaluator and a Picker kept in step, as the editor would.
struct Scene {
    Document doc;
    Evaluator eval;
    Picker picker;

    ComponentId add(const Component& c) {
        Result<ComponentId> id = doc.add(c);
        EXPECT_TRUE(id.ok());
        return id.ok() ? *id : kNoComponent;
    }
    void edit(ComponentId id, auto change) {
        Component c = *doc.find(id);
        change(c);
        ASSERT_TRUE(doc.update(id, c).ok());
    }
    PickStats refresh() {
        eval.evaluate(doc, 0.0f);
        const PickStats stats = picker.update(doc, eval);
        EXPECT_EQ(stats.rebuilt + stats.reused + stats.hidden + stats.withoutMesh, doc.size());
        return stats;
    }
};

void expectNear(glm::vec3 got, glm::vec3 want, float tolerance, const char* what = "") {
    EXPECT_LE(glm::length(got - want), tolerance)
        << what << ": got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", "
        << want.y << ", " << want.z << ")";
}

TEST(Picker, ARayAtAKnownSurfacePointReturnsThatComponentPointAndOutwardNormal) {
    Scene s;
    s.add(tube(1.0f, 2.0f, {-20, 0, 0}));  // elsewhere, must not interfere
    const ComponentId id = s.add(tube(1.0f, 2.0f, {10, 0, 0}));
    const PickStats stats = s.refresh();
    EXPECT_EQ(stats.rebuilt, 2u);
    EXPECT_GT(stats.trianglesBuilt, 0u);

    // Straight down at the top of the tube: world (11, 1, 0), 4 units below the origin.
    const auto hit = s.picker.pick({{11, 5, 0}, {0, -1, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, id);
    expectNear(hit->position, {11, 1, 0}, kSagitta, "position");
    EXPECT_NEAR(hit->distance, 4.0f, kSagitta);
    EXPECT_NEAR(glm::length(hit->normal), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(hit->normal, glm::vec3(0, 1, 0)), kNormalDot);
    EXPECT_TRUE(hit->frontFace);

    // The end cap at x = 12, from along the axis: an unnormalised direction still reports world units.
    const auto cap = s.picker.pick({{20, 0.3f, 0.2f}, {-4, 0, 0}});
    ASSERT_TRUE(cap);
    EXPECT_EQ(cap->component, id);
    EXPECT_NEAR(cap->distance, 8.0f, 1e-4f);
    expectNear(cap->position, {12, 0.3f, 0.2f}, 1e-4f, "cap");
    expectNear(cap->normal, {1, 0, 0}, 1e-5f, "cap normal");
}

TEST(Picker, TheNearestOfTwoOverlappingComponentsWins) {
    Scene s;
    // Both along x at y = 0; their boxes overlap in z (a: -1..1, b: 0.5..2.5).
    const ComponentId a = s.add(tube(1.0f, 2.0f, {0, 0, 0}));
    const ComponentId b = s.add(tube(1.0f, 2.0f, {0, 0, 1.5f}));
    s.refresh();
    const auto fromFront = s.picker.pick({{1, 0, 10}, {0, 0, -1}});
    ASSERT_TRUE(fromFront);
    EXPECT_EQ(fromFront->component, b);
    EXPECT_NEAR(fromFront->distance, 7.5f, kSagitta);
    const auto fromBack = s.picker.pick({{1, 0, -10}, {0, 0, 1}});
    ASSERT_TRUE(fromBack);
    EXPECT_EQ(fromBack->component, a);
    EXPECT_NEAR(fromBack->distance, 9.0f, kSagitta);
    // One inside the other: the outer one is hit first from outside.
    Scene nested;
    const ComponentId inner = nested.add(tube(0.5f, 2.0f));
    const ComponentId outer = nested.add(tube(1.5f, 2.0f));
    nested.refresh();
    EXPECT_EQ(nested.picker.pick({{1, 10, 0}, {0, -1, 0}})->component, outer);
    // From inside the outer one, the inner one is nearer.
    const auto within = nested.picker.pick({{1, 1.0f, 0}, {0, -1, 0}});
    ASSERT_TRUE(within);
    EXPECT_EQ(within->component, inner);
    EXPECT_NEAR(within->distance, 0.5f, kSagitta);
}

TEST(Picker, AMissReturnsNothing) {
    Scene s;
    s.add(tube(1.0f, 2.0f, {10, 0, 0}));
    s.refresh();
    ASSERT_TRUE(s.picker.pick({{11, 5, 0}, {0, -1, 0}})) << "the control ray hits";
    EXPECT_FALSE(s.picker.pick({{11, 5, 0}, {0, 1, 0}})) << "pointing away";
    EXPECT_FALSE(s.picker.pick({{11, 5, 3}, {0, -1, 0}})) << "passing beside it";
    EXPECT_FALSE(s.picker.pick({{11, 5, 0}, {0, -1, 0}}, 3.0f)) << "beyond maxDistance";
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(s.picker.pick({{11, 5, 0}, {kNaN, -1, 0}}));
    EXPECT_FALSE(s.picker.pick({{11, 5, 0}, {0, 0, 0}}));
    EXPECT_FALSE(s.picker.pick({{kNaN, 5, 0}, {0, -1, 0}}));
    EXPECT_FALSE(s.picker.pick({{11, 5, 0}, {0, -1, 0}}, kNaN));
    EXPECT_FALSE(s.picker.pick({{11, 5, 0}, {0, -1, 0}}, -1.0f));
    EXPECT_FALSE(Picker().pick({{11, 5, 0}, {0, -1, 0}})) << "never updated";
    Scene empty;
    EXPECT_EQ(empty.refresh().rebuilt, 0u);
    EXPECT_FALSE(empty.picker.pick({{0, 5, 0}, {0, -1, 0}}));
}

TEST(Picker, AMovedComponentIsPickedAtItsNewPlaceWithoutARebuild) {
    Scene s;
    const ComponentId id = s.add(tube());
    s.add(tube(1.0f, 2.0f, {0, 0, -10}));
    EXPECT_EQ(s.refresh().rebuilt, 2u);
    const std::uint64_t before = s.picker.builtFrom(id);
    EXPECT_NE(before, 0u);
    s.edit(id, [](Component& c) {
        c.transform.translate = {0, 0, 20};
        c.transform.rotateDegrees = {0, 0, 90};  // axis now along y
    });
    const PickStats stats = s.refresh();
    EXPECT_EQ(stats.rebuilt, 0u);
    EXPECT_EQ(stats.reused, 2u);
    EXPECT_EQ(s.picker.builtFrom(id), before) << "the same structure, from the same mesh";
    EXPECT_FALSE(s.picker.pick({{1, 5, 0}, {0, -1, 0}})) << "nothing left at the old place";
    const auto hit = s.picker.pick({{5, 1, 20}, {-1, 0, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, id);
    expectNear(hit->position, {1, 1, 20}, kSagitta);
    EXPECT_GT(glm::dot(hit->normal, glm::vec3(1, 0, 0)), kNormalDot);
}

TEST(Picker, AnEditedComponentRebuildsOnlyItself) {
    Scene s;
    std::vector<ComponentId> ids;
    for (int i = 0; i < 5; ++i) {
        Component t = tube(1.0f, 2.0f, {0, 0, 5.0f * static_cast<float>(i)});
        t.lathe.capStart = t.lathe.capEnd = i != 4;  // one without cap triangles
        ids.push_back(s.add(t));
    }
    EXPECT_EQ(s.refresh().rebuilt, 5u);
    EXPECT_EQ(s.refresh().rebuilt, 0u) << "nothing changed";
    s.edit(ids[2], [](Component& c) { c.lathe.profile.points = {{0.0f, 2.0f}, {2.0f, 2.0f}}; });
    const PickStats stats = s.refresh();
    EXPECT_EQ(stats.rebuilt, 1u);
    EXPECT_EQ(stats.reused, 4u);
    const auto hit = s.picker.pick({{1, 5, 10}, {0, -1, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, ids[2]);
    EXPECT_NEAR(hit->position.y, 2.0f, 2.0f * kSagitta) << "the new radius";
    // A colour edit bumps the component's revision but not its mesh.
    s.edit(ids[3], [](Component& c) { c.colour = {1, 0, 0}; });
    EXPECT_EQ(s.refresh().rebuilt, 0u);
}

TEST(Picker, DeletedComponentsDisappear) {
    Scene s;
    const ComponentId front = s.add(tube(1.0f, 2.0f, {0, 0, 3}));
    const ComponentId back = s.add(tube(1.0f, 2.0f, {0, 0, 0}));
    s.refresh();
    const Ray ray{{1, 0, 10}, {0, 0, -1}};
    EXPECT_EQ(s.picker.pick(ray)->component, front);
    ASSERT_TRUE(s.doc.remove(front).ok());
    const PickStats stats = s.refresh();
    EXPECT_EQ(stats.removed, 1u);
    EXPECT_EQ(s.picker.size(), 1u);
    EXPECT_EQ(s.picker.builtFrom(front), 0u);
    EXPECT_EQ(s.picker.pick(ray)->component, back);
    ASSERT_TRUE(s.doc.remove(back).ok());
    s.refresh();
    EXPECT_FALSE(s.picker.pick(ray));
}

TEST(Picker, HiddenComponentsAreSkippedAndKeepTheirBvh) {
    Scene s;
    const ComponentId front = s.add(tube(1.0f, 2.0f, {0, 0, 3}));
    const ComponentId back = s.add(tube(1.0f, 2.0f, {0, 0, 0}));
    s.refresh();
    const Ray ray{{1, 0, 10}, {0, 0, -1}};
    s.edit(front, [](Component& c) { c.visible = false; });
    PickStats stats = s.refresh();
    EXPECT_EQ(stats.hidden, 1u);
    EXPECT_EQ(s.picker.pick(ray)->component, back) << "the ray goes through the hidden one";
    s.edit(back, [](Component& c) { c.visible = false; });
    s.refresh();
    EXPECT_FALSE(s.picker.pick(ray));
    s.edit(front, [](Component& c) { c.visible = true; });
    stats = s.refresh();
    EXPECT_EQ(stats.rebuilt, 0u) << "its BVH was kept while hidden";
    EXPECT_EQ(stats.reused, 1u);
    EXPECT_EQ(s.picker.pick(ray)->component, front);
}

TEST(Picker, AHiddenParentDoesNotHideItsChildren) {
    Scene s;
    const ComponentId parent = s.add(tube(1.0f, 2.0f, {0, 0, 10}));
    Component child = tube();
    child.parent = parent;
    child.transform.translate = {0, 0, -10};  // back at the origin in world space
    const ComponentId childId = s.add(child);
    s.edit(parent, [](Component& c) { c.visible = false; });
    s.refresh();
    const auto hit = s.picker.pick({{1, 5, 0}, {0, -1, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, childId);
}

// Parent: scale (1, 2, 1), then 90 degrees about z, then up 5 in z. Child: 1 along its own x. The child
// tube (radius 1, x from 0 to 2) therefore runs along world y from 1 to 3 around the line x = 0, z = 5,
// with an elliptical section: semi-axis 2 along world x, 1 along world z.
TEST(Picker, ScaledAndRotatedParentsPlaceAndShadeTheChild) {
    Scene s;
    Component parentC = tube(0.1f, 0.1f, {0, 0, 5});
    parentC.transform.scale = {1, 2, 1};
    parentC.transform.rotateDegrees = {0, 0, 90};
    parentC.visible = false;  // only the child is under test
    const ComponentId parent = s.add(parentC);
    const ComponentId child = s.add(tube(1.0f, 2.0f, {1, 0, 0}));
    ASSERT_TRUE(s.doc.setParent(child, parent).ok());
    s.refresh();

    // Along world x: the long semi-axis, scaled by 2, so the distance is 10 - 2 in world units.
    auto hit = s.picker.pick({{10, 2, 5}, {-1, 0, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, child);
    EXPECT_NEAR(hit->distance, 8.0f, 2.0f * kSagitta);
    expectNear(hit->position, {2, 2, 5}, 2.0f * kSagitta);
    // Stretching by 2 across a facet doubles its normal's tilt there: within 2 pi / 64 (cos = 0.9952).
    EXPECT_GT(glm::dot(hit->normal, glm::vec3(1, 0, 0)), 0.995f);
    // Along world z: the short semi-axis.
    hit = s.picker.pick({{0, 2, 10}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.0f, kSagitta);
    EXPECT_GT(glm::dot(hit->normal, glm::vec3(0, 0, 1)), kNormalDot);
    // The end cap at world y = 3.
    hit = s.picker.pick({{0.2f, 10, 5.1f}, {0, -1, 0}});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 7.0f, 1e-4f);
    expectNear(hit->normal, {0, 1, 0}, 1e-4f);

    // 45 degrees round the section, where the inverse transpose matters: the point (-2c, y, 5 + c) with
    // c = cos 45 has the ellipse normal (-c / 2, 0, c), not the transformed local normal (-2c, 0, c).
    const float c = std::cos(glm::quarter_pi<float>());
    const glm::vec3 point{-2 * c, 2, 5 + c};
    const glm::vec3 normal = glm::normalize(glm::vec3(-c / 2, 0, c));
    hit = s.picker.pick({point + 3.0f * normal, -normal});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, child);
    EXPECT_NEAR(hit->distance, 3.0f, 2.0f * kSagitta);
    expectNear(hit->position, point, 2.0f * kSagitta);
    EXPECT_NEAR(glm::length(hit->normal), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(hit->normal, normal), 0.995f);
    EXPECT_LT(glm::dot(hit->normal, glm::normalize(glm::vec3(-2 * c, 0, c))), 0.95f) << "not M * n";
}

TEST(Picker, AMirroredComponentStillReportsItsOutwardNormal) {
    Scene s;
    Component mirrored = tube();
    mirrored.transform.scale = {1, -1, 1};  // flips the winding
    const ComponentId id = s.add(mirrored);
    s.refresh();
    const auto hit = s.picker.pick({{1, 5, 0}, {0, -1, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, id);
    EXPECT_GT(glm::dot(hit->normal, glm::vec3(0, 1, 0)), kNormalDot);
    EXPECT_TRUE(hit->frontFace);
}

TEST(Picker, ComponentsWithoutAMeshOrPlacementAreNotPickable) {
    Scene s;
    Component broken = tube();
    broken.lathe.pointsPerRing = 1;  // fails to generate
    s.add(broken);
    Component flat = tube(1.0f, 2.0f, {0, 0, 10});
    flat.transform.scale = {0, 1, 1};  // singular: cannot be brought back to its local frame
    s.add(flat);
    const PickStats stats = s.refresh();
    EXPECT_EQ(stats.withoutMesh, 1u);
    EXPECT_EQ(stats.singular, 1u);
    EXPECT_FALSE(s.picker.pick({{1, 5, 0}, {0, -1, 0}}));
    EXPECT_FALSE(s.picker.pick({{0, 5, 10}, {0, -1, 0}}));
    EXPECT_FALSE(s.picker.pick({{0, 0, 20}, {0, 0, -1}}));
}

TEST(Picker, ClearingTheEvaluatorLeavesNoGhosts) {
    Scene s;
    s.add(tube());
    s.refresh();
    s.eval.clear();
    const PickStats stats = s.picker.update(s.doc, s.eval);
    EXPECT_EQ(stats.withoutMesh, 1u);
    EXPECT_FALSE(s.picker.pick({{1, 5, 0}, {0, -1, 0}}));
}

TEST(Picker, AnAnimatedComponentIsPickedWhereItIsAtTheEvaluatedFrameWithoutARebuild) {
    Scene s;
    Component moving = tube(1.0f, 2.0f, {0, 0, 0});
    Component there = moving;
    there.transform.translate = {0, 0, 10};
    moving.track.keys = {Key{0.0f, inputsOf(moving), {}}, Key{10.0f, inputsOf(there), {}}};
    const ComponentId id = s.add(moving);
    s.eval.evaluate(s.doc, 5.0f);
    EXPECT_EQ(s.picker.update(s.doc, s.eval).rebuilt, 1u);
    // At frame 5 the tube is at z = 5: a ray down through (1, 5, 5) hits it, one through the saved
    // place (1, 5, 0) does not.
    const auto hit = s.picker.pick({{1, 5, 5}, {0, -1, 0}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, id);
    expectNear(hit->position, {1, 1, 5}, kSagitta, "position");
    EXPECT_FALSE(s.picker.pick({{1, 5, 0}, {0, -1, 0}}));
    // A transform-only key pair never regenerates the mesh, so the BVH is reused as it moves.
    s.eval.evaluate(s.doc, 8.0f);
    const PickStats stats = s.picker.update(s.doc, s.eval);
    EXPECT_EQ(stats.rebuilt, 0u);
    EXPECT_EQ(stats.reused, 1u);
    EXPECT_TRUE(s.picker.pick({{1, 5, 8}, {0, -1, 0}}));
}

// Issue 12: with the GPU vertex pass, a click's update brings up only the components its ray can reach,
// so only those are expanded on the CPU; the pick is the one a full update gives.
TEST(Picker, AnUpdateAlongAClicksRayExpandsOnlyTheComponentsItCanReach) {
    Document doc;
    const ComponentId near = *doc.add(tube(1.0f, 2.0f, {0, 0, 0}));
    const ComponentId far = *doc.add(tube(1.0f, 2.0f, {0, 10, 0}));
    const ComponentId behind = *doc.add(tube(1.0f, 2.0f, {0, 0, -5}));
    Evaluator eval;
    eval.setVertexPass(VertexPass::Gpu);
    eval.evaluate(doc, 1.0f);
    Picker picker;
    const Ray ray{{1, 0, 10}, {0, 0, -1}};  // through `near` and then `behind`, nowhere near `far`
    const PickStats stats = picker.update(doc, eval, &ray);
    EXPECT_EQ(stats.missed, 1u);
    EXPECT_EQ(stats.rebuilt, 2u);
    EXPECT_EQ(stats.rebuilt + stats.reused + stats.hidden + stats.withoutMesh + stats.missed, doc.size());
    EXPECT_TRUE(eval.faces(far)->positions.empty()) << "the component off the ray was not expanded";
    EXPECT_FALSE(eval.faces(near)->positions.empty());
    const std::optional<PickHit> hit = picker.pick(ray);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->component, near);
    EXPECT_NEAR(hit->distance, 9.0f, kSagitta);
    EXPECT_FALSE(picker.pick({{1, 10, 10}, {0, 0, -1}})) << "not brought up, so not pickable yet";
    // A full update brings the rest, reusing what the click built.
    const PickStats full = picker.update(doc, eval);
    EXPECT_EQ(full.missed, 0u);
    EXPECT_EQ(full.reused, 2u);
    EXPECT_EQ(full.rebuilt, 1u);
    const std::optional<PickHit> up = picker.pick({{1, 10, 10}, {0, 0, -1}});
    ASSERT_TRUE(up);
    EXPECT_EQ(up->component, far);
    EXPECT_EQ(picker.pick(ray)->component, near);
    (void)behind;
}

TEST(EmbreeMesh, AgreesWithTheBruteForceReferenceOnRandomRays) {
    Component c = tube(1.0f, 2.0f);
    c.lathe.profile.points = {{0.0f, 0.2f}, {0.5f, 1.0f}, {1.2f, 0.6f}, {2.0f, 1.1f}};
    Mesh mesh;
    ASSERT_TRUE(generateComponent(c, mesh).ok());
    const detail::EmbreeMesh embree(mesh);
    const MeshBvh reference(mesh);
    ASSERT_EQ(embree.triangleCount(), reference.triangleCount());
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
    int hits = 0, disagreements = 0;
    for (int i = 0; i < 3000; ++i) {
        // From anywhere around the tube towards a point in its box: most hit, some pass by.
        const glm::vec3 origin{coordinate(rng) + 1.0f, coordinate(rng), coordinate(rng)};
        const glm::vec3 target{0.5f * coordinate(rng) + 1.0f, 0.4f * coordinate(rng), 0.4f * coordinate(rng)};
        if (glm::distance(origin, target) < 1e-3f) continue;
        const Ray ray{origin, glm::normalize(target - origin)};
        const auto a = embree.raycast(ray);
        const auto b = reference.raycastBruteForce(ray);
        if (a.has_value() != b.has_value()) {
            ++disagreements;  // a ray grazing an edge: the two tests may round it either way
            continue;
        }
        if (!a) continue;
        ++hits;
        EXPECT_NEAR(a->t, b->t, 1e-4f * (1.0f + b->t)) << "ray " << i;
        expectNear(a->position, b->position, 1e-3f, "position");
        EXPECT_GT(glm::dot(a->normal, b->normal), 0.999f) << "ray " << i;
        EXPECT_EQ(a->frontFace, b->frontFace) << "ray " << i;
    }
    EXPECT_GT(hits, 1500);
    EXPECT_LE(disagreements, 3);
    // Bad rays hit nothing, as with MeshBvh.
    EXPECT_FALSE(embree.raycast({{0, 0, 0}, {0, 0, 0}}));
    EXPECT_FALSE(embree.raycast({{0, std::nanf(""), 0}, {0, 1, 0}}));
    EXPECT_FALSE(detail::EmbreeMesh(Mesh{}).raycast({{1, 5, 0}, {0, -1, 0}}));
}

}  // namespace
}  // namespace sf
