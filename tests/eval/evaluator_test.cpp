#include <sketchform/anim/keyframes.hpp>
#include <sketchform/eval/evaluator.hpp>

#include "anim/anim_fixtures.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace sf {
namespace {

Component lathe(float radius) {
    Component c;
    c.name = "lathe";
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = {{0, radius}, {1, radius * 1.5f}, {2, radius}};
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 8;
    return c;
}

// The anim tests' fixtures: one definition of a valid small sweep and of a key.
using testing::keyAt;
Component sweep(float height) {
    return testing::sweepComponent(height);
}

// Two keys at frames 1 and 11 whose profiles differ (the radius grows).
void animateProfile(Component& c, EasingKind easing = EasingKind::Linear) {
    Component end = c;
    if (c.kind == ComponentKind::Lathe) {
        for (glm::vec2& p : end.lathe.profile.points) p.y *= 2.0f;
    } else {
        for (glm::vec2& p : end.sweep.bounding.points) p.y *= 1.5f;
    }
    c.track.keys = {keyAt(1, c, easing), keyAt(11, end)};
}

std::vector<ComponentId> addStatic(Document& doc, int count) {
    std::vector<ComponentId> ids;
    for (int i = 0; i < count; ++i) {
        const float size = 1.0f + 0.1f * static_cast<float>(i);
        Result<ComponentId> id = doc.add(i % 3 == 2 ? sweep(size) : lathe(size));
        EXPECT_TRUE(id.ok());
        ids.push_back(*id);
    }
    return ids;
}

TEST(Evaluator, AStaticSceneRegeneratesEverythingOnTheFirstFrameAndNothingAfter) {
    Document doc;
    const std::vector<ComponentId> ids = addStatic(doc, 21);
    Evaluator eval;
    FrameStats first = eval.evaluate(doc, 1);
    EXPECT_EQ(first.regenerated, 21u);
    EXPECT_EQ(first.reused, 0u);
    EXPECT_EQ(first.failed, 0u);
    for (ComponentId id : ids) {
        ASSERT_NE(eval.mesh(id), nullptr);
        EXPECT_FALSE(eval.mesh(id)->empty());
        EXPECT_EQ(eval.error(id), nullptr);
    }
    for (float frame = 2; frame <= 5; ++frame) {
        FrameStats stats = eval.evaluate(doc, frame);
        EXPECT_EQ(stats.regenerated, 0u) << frame;
        EXPECT_EQ(stats.reused, 21u) << frame;
        EXPECT_EQ(stats.verticesGenerated, 0u) << frame;
    }
}

TEST(Evaluator, OneComponentWithChangingProfileRegeneratesExactlyOnePerFrameBetweenItsKeys) {
    Document doc;
    addStatic(doc, 20);
    Component animated = lathe(1.0f);
    animateProfile(animated);
    const ComponentId id = *doc.add(animated);
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 21u);
    for (float frame = 2; frame <= 11; frame += 0.5f) {
        FrameStats stats = eval.evaluate(doc, frame);
        EXPECT_EQ(stats.regenerated, 1u) << frame;
        EXPECT_EQ(stats.reused, 20u) << frame;
        EXPECT_EQ(stats.verticesGenerated, eval.mesh(id)->vertexCount()) << frame;
    }
    EXPECT_EQ(eval.evaluate(doc, 12).regenerated, 0u);  // after the last key: held
}

TEST(Evaluator, ASteppedSegmentRegeneratesNothingAcrossItsFramesAfterTheFirst) {
    Document doc;
    addStatic(doc, 20);
    Component held = lathe(1.0f);
    animateProfile(held, EasingKind::Stepped);
    ASSERT_TRUE(doc.add(held).ok());
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 21u);
    for (float frame = 1.5f; frame < 11; frame += 0.5f) {
        EXPECT_EQ(eval.evaluate(doc, frame).regenerated, 0u) << frame;
    }
    EXPECT_EQ(eval.evaluate(doc, 11).regenerated, 1u);  // the segment ends at the second key
}

TEST(Evaluator, AComponentWhoseKeysChangeOnlyTransformAndColourIsNeverRegenerated) {
    Document doc;
    Component moving = sweep(1.0f);
    Component end = moving;
    end.transform.translate = {5, 1, 0};
    end.transform.rotateDegrees = {0, 90, 0};
    end.colour = {0.1f, 0.2f, 0.9f};
    end.visible = false;
    moving.track.keys = {keyAt(1, moving), keyAt(11, end)};
    const ComponentId id = *doc.add(moving);
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 1u);
    const Mesh* mesh = eval.mesh(id);
    for (float frame = 1.25f; frame <= 12; frame += 0.75f) {
        FrameStats stats = eval.evaluate(doc, frame);
        EXPECT_EQ(stats.regenerated, 0u) << frame;
        EXPECT_EQ(stats.reused, 1u) << frame;
    }
    EXPECT_EQ(eval.mesh(id), mesh);
}

TEST(Evaluator, EditingOneComponentRegeneratesExactlyThatOne) {
    Document doc;
    addStatic(doc, 20);
    Component c = lathe(1.0f);
    c.lathe.yOffset = Polyline{{{0, 0}, {2, 0.5f}}, false};
    const ComponentId id = *doc.add(c);
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 21u);
    const std::vector<glm::vec3> before = eval.mesh(id)->positions;
    Component edited = *doc.find(id);
    edited.lathe.lean = 1.0f;
    ASSERT_TRUE(doc.update(id, edited).ok());
    FrameStats stats = eval.evaluate(doc, 1);
    EXPECT_EQ(stats.regenerated, 1u);
    EXPECT_EQ(stats.reused, 20u);
    EXPECT_NE(eval.mesh(id)->positions, before);
    // A revision bump alone (same inputs) regenerates nothing.
    ASSERT_TRUE(doc.update(id, *doc.find(id)).ok());
    EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 0u);
}

// A static component is checked by its (id, revision) once its content has matched (the fast path of
// large static scenes). Two copies of one document edited apart, evaluated in turn by one Evaluator,
// must each get their own mesh: per-document edit counters would give both edits the same revision.
TEST(Evaluator, CopiesOfADocumentEditedApartEachGetTheirOwnMesh) {
    Document a;
    Result<ComponentId> id = a.add(lathe(1.0f));
    ASSERT_TRUE(id.ok());
    Document b = a;
    ASSERT_TRUE(a.update(*id, lathe(2.0f)).ok());
    ASSERT_TRUE(b.update(*id, lathe(3.0f)).ok());
    EXPECT_NE(a.find(*id)->revision, b.find(*id)->revision);
    auto radius = [&](const Evaluator& eval) {
        const Mesh* mesh = eval.mesh(*id);
        float r = 0.0f;
        for (const glm::vec3& p : mesh->positions) r = std::max(r, std::hypot(p.y, p.z));
        return r;
    };
    // Each document's radius, from an Evaluator of its own.
    Evaluator alone;
    alone.evaluate(a, 1.0f);
    const float ra = radius(alone);
    alone.clear();
    alone.evaluate(b, 1.0f);
    const float rb = radius(alone);
    ASSERT_GT(rb, ra * 1.3f);
    Evaluator eval;
    for (int round = 0; round < 2; ++round) {
        for (int frame = 1; frame <= 2; ++frame) {  // the second frame takes the fast path
            eval.evaluate(a, static_cast<float>(frame));
            EXPECT_EQ(radius(eval), ra) << "round " << round;
        }
        EXPECT_EQ(eval.evaluate(b, 3.0f).regenerated, 1u);
        EXPECT_EQ(radius(eval), rb);
        EXPECT_EQ(eval.evaluate(b, 4.0f).regenerated, 0u);
    }
    // Content that matches under a new revision is still no work.
    Component same = *a.find(*id);
    ASSERT_TRUE(a.update(*id, same).ok());
    EXPECT_EQ(eval.evaluate(a, 5.0f).regenerated, 1u) << "a's content differs from b's";
    ASSERT_TRUE(a.update(*id, same).ok());
    EXPECT_EQ(eval.evaluate(a, 6.0f).regenerated, 0u);
}

TEST(Evaluator, MemoryUseCountsEachCacheAndSharedFacesOnce) {
    Document doc;
    for (int i = 0; i < 3; ++i) {
        Component c = lathe(1.0f);  // the same counts: one shared topology
        c.transform.translate.z = 3.0f * static_cast<float>(i);
        ASSERT_TRUE(doc.add(c).ok());
    }
    Evaluator eval;
    EXPECT_EQ(eval.memoryUse().total(), 0u);
    eval.evaluate(doc, 1.0f);
    const MemoryUse use = eval.memoryUse();
    const Mesh& first = *eval.mesh(doc.components()[0].id);
    const std::size_t perMesh = first.vertexCount();  // `first` goes with its component below
    EXPECT_EQ(use.components, 3u);
    EXPECT_EQ(use.vertices, 3 * first.vertexCount());
    EXPECT_GE(use.vertexStreams, use.vertices * (12 + 12 + 8)) << "positions, normals and UVs";
    EXPECT_LT(use.vertexStreams, use.vertices * (12 + 12 + 8) * 2);
    EXPECT_GE(use.topology, first.topology->triangles.size() * 4) << "its triangles at least";
    EXPECT_LT(use.topology, 2 * (first.topology->triangles.size() + first.topology->quads.size()) * 4 + 4096)
        << "counted once, not once per component";
    EXPECT_EQ(use.rings, 0u) << "the CPU path keeps no rings";
    EXPECT_GT(use.inputs, 0u);
    EXPECT_EQ(use.total(),
              use.vertexStreams + use.topology + use.rings + use.subdivision + use.inputs + use.entries);
    ASSERT_TRUE(doc.remove(doc.components()[0].id).ok());
    eval.evaluate(doc, 1.0f);
    EXPECT_EQ(eval.memoryUse().vertices, 2 * perMesh);
    eval.setVertexPass(VertexPass::Gpu);
    eval.evaluate(doc, 1.0f);
    const MemoryUse gpu = eval.memoryUse();
    EXPECT_EQ(gpu.vertices, use.vertices * 2 / 3) << "counted from the rings";
    EXPECT_GT(gpu.rings, 0u);
    EXPECT_LT(gpu.vertexStreams, use.vertexStreams / 10) << "the vertices are the GPU's";
}

TEST(Evaluator, MemoryUseCountsAGradientsColours) {
    Document doc;
    Component c = lathe(1.0f);
    const ComponentId id = *doc.add(c);
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    const MemoryUse plain = eval.memoryUse();
    c.lathe.along.colours = {{0.0f, {1, 0, 0}}, {1.0f, {0, 0, 1}}};
    ASSERT_TRUE(doc.update(id, c).ok());
    eval.evaluate(doc, 2.0f);
    const MemoryUse coloured = eval.memoryUse();
    ASSERT_EQ(eval.mesh(id)->colours.size(), eval.mesh(id)->vertexCount());
    EXPECT_GE(coloured.vertexStreams, plain.vertexStreams + coloured.vertices * 12) << "a vec3 a vertex";
}

TEST(Evaluator, AMeshRegeneratedCoarserGivesBackItsMemory) {
    Document doc;
    Component fine = lathe(1.0f);
    fine.lathe.sampleLength = 0.01f;
    fine.lathe.pointsPerRing = 64;
    ASSERT_TRUE(doc.add(fine).ok());
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    const MemoryUse full = eval.memoryUse();
    ASSERT_GT(full.vertices, 10000u);
    const std::vector<DetailLevel> coarse = {previewDetail(kMaxDetailLevel)};
    eval.evaluate(doc, 1.0f, 1, coarse);
    const MemoryUse preview = eval.memoryUse();
    ASSERT_LT(preview.vertices * 4, full.vertices) << "the test wants a much coarser mesh";
    EXPECT_LT(preview.vertexStreams, full.vertexStreams / 2) << "the full-detail streams were released";
    eval.evaluate(doc, 1.0f);
    EXPECT_EQ(eval.memoryUse().vertices, full.vertices) << "and come back at full detail";
}

TEST(Evaluator, RemovingAComponentDropsItFromTheCache) {
    Document doc;
    const std::vector<ComponentId> ids = addStatic(doc, 3);
    Evaluator eval;
    eval.evaluate(doc, 1);
    ASSERT_NE(eval.mesh(ids[1]), nullptr);
    ASSERT_TRUE(doc.remove(ids[1]).ok());
    FrameStats stats = eval.evaluate(doc, 1);
    EXPECT_EQ(stats.reused, 2u);
    EXPECT_EQ(eval.mesh(ids[1]), nullptr);
    EXPECT_EQ(eval.error(ids[1]), nullptr);
    EXPECT_EQ(eval.size(), 2u);
    EXPECT_NE(eval.mesh(ids[0]), nullptr);
}

TEST(Evaluator, AFailingComponentReportsItsErrorAndKeepsItsLastGoodMesh) {
    Document doc;
    addStatic(doc, 2);
    const ComponentId id = *doc.add(lathe(1.0f));
    Evaluator eval;
    eval.evaluate(doc, 1);
    const std::vector<glm::vec3> good = eval.mesh(id)->positions;
    Component broken = *doc.find(id);
    broken.lathe.pointsPerRing = 1;
    ASSERT_TRUE(doc.update(id, broken).ok());
    for (float frame = 1; frame <= 3; ++frame) {
        FrameStats stats = eval.evaluate(doc, frame);
        EXPECT_EQ(stats.failed, 1u) << frame;
        EXPECT_EQ(stats.regenerated, 0u) << frame;
        EXPECT_EQ(stats.reused, 2u) << frame;
        ASSERT_NE(eval.error(id), nullptr);
        EXPECT_FALSE(eval.error(id)->empty());
        ASSERT_NE(eval.mesh(id), nullptr);
        EXPECT_EQ(eval.mesh(id)->positions, good);
    }
    // Fixing it clears the error.
    broken.lathe.pointsPerRing = 12;
    ASSERT_TRUE(doc.update(id, broken).ok());
    FrameStats fixed = eval.evaluate(doc, 4);
    EXPECT_EQ(fixed.regenerated, 1u);
    EXPECT_EQ(fixed.failed, 0u);
    EXPECT_EQ(eval.error(id), nullptr);
    EXPECT_EQ(eval.mesh(id)->vertexCount() % 12, 0u);
}

TEST(Evaluator, AComponentThatNeverGeneratedHasNoMeshAndAnError) {
    Document doc;
    Component broken = lathe(1.0f);
    broken.lathe.pointsPerRing = 1;
    const ComponentId id = *doc.add(broken);
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 1).failed, 1u);
    EXPECT_EQ(eval.mesh(id), nullptr);
    EXPECT_NE(eval.error(id), nullptr);
}

TEST(Evaluator, TwoThreadsGiveByteIdenticalMeshesToOneThread) {
    Document doc;
    std::vector<ComponentId> ids;
    for (int i = 0; i < 21; ++i) {
        const float size = 1.0f + 0.05f * static_cast<float>(i);
        Component c = i % 3 == 2 ? sweep(size) : lathe(size);
        animateProfile(c, i % 2 == 0 ? EasingKind::Sine : EasingKind::Elastic);
        ids.push_back(*doc.add(c));
    }
    Evaluator serial;
    Evaluator parallel;
    for (float frame : {1.0f, 2.5f, 4.0f, 7.25f, 11.0f}) {
        FrameStats a = serial.evaluate(doc, frame, 1);
        FrameStats b = parallel.evaluate(doc, frame, 2);
        EXPECT_EQ(a.regenerated, b.regenerated) << frame;
        EXPECT_EQ(a.verticesGenerated, b.verticesGenerated) << frame;
        EXPECT_EQ(b.regenerated, 21u) << frame;
        for (ComponentId id : ids) {
            const Mesh* ma = serial.mesh(id);
            const Mesh* mb = parallel.mesh(id);
            ASSERT_NE(ma, nullptr);
            ASSERT_NE(mb, nullptr);
            ASSERT_EQ(ma->positions.size(), mb->positions.size());
            ASSERT_EQ(ma->normals.size(), mb->normals.size());
            EXPECT_EQ(std::memcmp(ma->positions.data(), mb->positions.data(),
                                  ma->positions.size() * sizeof(glm::vec3)),
                      0);
            EXPECT_EQ(
                std::memcmp(ma->normals.data(), mb->normals.data(), ma->normals.size() * sizeof(glm::vec3)),
                0);
        }
    }
}

TEST(Evaluator, TheVertexCounterEqualsTheSumOfTheRegeneratedMeshes) {
    Document doc;
    const std::vector<ComponentId> ids = addStatic(doc, 21);
    Evaluator eval;
    FrameStats stats = eval.evaluate(doc, 1, 2);
    std::size_t sum = 0;
    for (ComponentId id : ids) sum += eval.mesh(id)->vertexCount();
    EXPECT_GT(sum, 0u);
    EXPECT_EQ(stats.verticesGenerated, sum);
    EXPECT_GE(stats.seconds, 0.0);
    EXPECT_EQ(eval.evaluate(doc, 2).verticesGenerated, 0u);
}

TEST(Evaluator, MeshRevisionsChangeOnlyWhenAMeshIsRegenerated) {
    Document doc;
    const std::vector<ComponentId> ids = addStatic(doc, 3);
    Component animated = lathe(2.0f);
    animateProfile(animated);
    const ComponentId moving = *doc.add(animated);
    Evaluator eval;
    EXPECT_EQ(eval.meshRevision(moving), 0u) << "no mesh before the first evaluation";
    eval.evaluate(doc, 1, 2);
    std::vector<std::uint64_t> first;
    for (ComponentId id : ids) first.push_back(eval.meshRevision(id));
    const std::uint64_t movingFirst = eval.meshRevision(moving);
    for (std::uint64_t r : first) EXPECT_NE(r, 0u);
    EXPECT_NE(movingFirst, 0u);
    // Unique across components.
    for (std::size_t a = 0; a < first.size(); ++a) {
        EXPECT_NE(first[a], movingFirst);
        for (std::size_t b = a + 1; b < first.size(); ++b) EXPECT_NE(first[a], first[b]);
    }
    eval.evaluate(doc, 2, 2);
    for (std::size_t k = 0; k < ids.size(); ++k) EXPECT_EQ(eval.meshRevision(ids[k]), first[k]) << "reused";
    EXPECT_NE(eval.meshRevision(moving), movingFirst) << "regenerated";
    // Cleared and regenerated: new numbers, never an old one again.
    eval.clear();
    EXPECT_EQ(eval.meshRevision(ids[0]), 0u);
    eval.evaluate(doc, 2, 1);
    EXPECT_NE(eval.meshRevision(ids[0]), first[0]);
}

TEST(Evaluator, AFailedRegenerationKeepsTheRevisionOfTheLastGoodMesh) {
    Document doc;
    const ComponentId id = *doc.add(lathe(1.0f));
    Evaluator eval;
    eval.evaluate(doc, 1);
    const std::uint64_t good = eval.meshRevision(id);
    Component broken = *doc.find(id);
    broken.lathe.pointsPerRing = 1;  // out of range: generation fails
    ASSERT_TRUE(doc.update(id, broken));
    EXPECT_EQ(eval.evaluate(doc, 1).failed, 1u);
    EXPECT_EQ(eval.meshRevision(id), good);
    ASSERT_NE(eval.mesh(id), nullptr);
}

TEST(Evaluator, ChangingTheThreadCountBetweenFramesKeepsResults) {
    Document doc;
    std::vector<ComponentId> ids;
    for (int i = 0; i < 9; ++i) {
        Component c = lathe(1.0f + 0.1f * static_cast<float>(i));
        animateProfile(c);
        ids.push_back(*doc.add(c));
    }
    Evaluator reference, varying;
    for (unsigned threads : {2u, 1u, 4u, 3u, 0u}) {
        const float frame = 1.0f + static_cast<float>(threads) * 2.0f;
        reference.evaluate(doc, frame, 1);
        const FrameStats stats = varying.evaluate(doc, frame, threads);
        EXPECT_EQ(stats.regenerated, ids.size()) << threads;
        for (ComponentId id : ids) {
            ASSERT_EQ(reference.mesh(id)->positions.size(), varying.mesh(id)->positions.size());
            EXPECT_EQ(std::memcmp(reference.mesh(id)->positions.data(), varying.mesh(id)->positions.data(),
                                  reference.mesh(id)->positions.size() * sizeof(glm::vec3)),
                      0)
                << threads;
        }
    }
}

TEST(Evaluator, PlacementsFollowAnimatedTransformsThroughTheHierarchy) {
    Document doc;
    Component parent = lathe(1.0f);
    parent.name = "parent";
    Component moved = parent;
    moved.transform.translate = {10.0f, 0.0f, 0.0f};
    moved.colour = {1.0f, 0.0f, 0.0f};
    moved.visible = false;
    parent.track.keys = {keyAt(1, parent), keyAt(11, moved)};
    const ComponentId p = *doc.add(parent);
    Component child = lathe(0.5f);
    child.transform.translate = {0.0f, 2.0f, 0.0f};
    const ComponentId c = *doc.add(child);
    ASSERT_TRUE(doc.setParent(c, p));
    Evaluator eval;
    eval.evaluate(doc, 6.0f);
    const Placement* pp = eval.placement(p);
    const Placement* cp = eval.placement(c);
    ASSERT_NE(pp, nullptr);
    ASSERT_NE(cp, nullptr);
    EXPECT_FLOAT_EQ(pp->world[3].x, 5.0f) << "halfway through the move";
    EXPECT_FLOAT_EQ(cp->world[3].x, 5.0f) << "the child follows its animated parent";
    EXPECT_FLOAT_EQ(cp->world[3].y, 2.0f);
    EXPECT_FLOAT_EQ(pp->colour.r, 0.9f);  // lerp of 0.8 and 1.0
    ASSERT_NE(eval.localTransform(c), nullptr);
    EXPECT_FLOAT_EQ(eval.localTransform(p)->translate.x, 5.0f) << "the own transform, animated";
    EXPECT_FLOAT_EQ(eval.localTransform(c)->translate.x, 0.0f) << "not composed with the parent's";
    EXPECT_FLOAT_EQ(eval.localTransform(c)->translate.y, 2.0f);
    EXPECT_EQ(eval.localTransform(9999), nullptr);
    EXPECT_FALSE(pp->visible) << "flags switch to the second key's at t = 0.5";
    eval.evaluate(doc, 5.0f);
    EXPECT_TRUE(eval.placement(p)->visible) << "and hold the first key's before";
    eval.evaluate(doc, 11.0f);
    EXPECT_FALSE(eval.placement(p)->visible);
    EXPECT_TRUE(eval.placement(c)->visible) << "a hidden parent does not hide its child";
    EXPECT_EQ(eval.placement(9999), nullptr);
    // The saved scene's matrices are unchanged: only the evaluation moved.
    EXPECT_FLOAT_EQ(doc.worldMatrix(c)[3].x, 0.0f);
}

TEST(Evaluator, ACoarserDetailLevelRegeneratesTheSameCurvesWithFewerVertices) {
    Document doc;
    Component big = lathe(1.0f);
    big.lathe.pointsPerRing = 64;
    big.lathe.sampleLength = 0.05f;
    const ComponentId id = *doc.add(big);
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    const std::size_t full = eval.mesh(id)->vertexCount();
    const std::uint64_t fullRevision = eval.meshRevision(id);
    const std::vector<DetailLevel> coarse = {previewDetail(2)};
    FrameStats stats = eval.evaluate(doc, 1.0f, 1, coarse);
    EXPECT_EQ(stats.regenerated, 1u) << "a new level is a new input";
    EXPECT_EQ(eval.meshDetail(id), previewDetail(2));
    EXPECT_NE(eval.meshRevision(id), fullRevision);
    const Mesh* preview = eval.mesh(id);
    EXPECT_EQ(preview->topology->pointsPerRing, 16u);
    EXPECT_LT(preview->vertexCount() * 8, full * 2) << "about a sixteenth of the vertices";
    EXPECT_EQ(eval.evaluate(doc, 2.0f, 1, coarse).reused, 1u) << "the same level again is reused";
    stats = eval.evaluate(doc, 2.0f, 1);
    EXPECT_EQ(stats.regenerated, 1u) << "full detail returns";
    EXPECT_EQ(eval.mesh(id)->vertexCount(), full);
    EXPECT_TRUE(eval.meshDetail(id).full());
    // A span of the wrong size is read as full detail.
    const std::vector<DetailLevel> wrong = {previewDetail(1), previewDetail(1)};
    EXPECT_EQ(eval.evaluate(doc, 2.0f, 1, wrong).reused, 1u);
}

TEST(Evaluator, ADeferredComponentKeepsItsMeshUntilItIsAskedForAgain) {
    Document doc;
    Component c = lathe(1.0f);
    animateProfile(c);
    const ComponentId id = *doc.add(c);
    const ComponentId other = *doc.add(lathe(2.0f));
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    const std::uint64_t before = eval.meshRevision(id);
    const std::vector<DetailLevel> away = {kDeferDetail, kDeferDetail};
    FrameStats stats = eval.evaluate(doc, 5.0f, 2, away);
    EXPECT_EQ(stats.deferred, 1u) << "the animated one waits";
    EXPECT_EQ(stats.reused, 1u) << "the static one has nothing to do anyway";
    EXPECT_EQ(stats.regenerated + stats.reused + stats.failed + stats.deferred, doc.size());
    EXPECT_EQ(eval.meshRevision(id), before) << "its old mesh stays";
    ASSERT_NE(eval.mesh(id), nullptr);
    EXPECT_NE(eval.placement(other), nullptr);
    stats = eval.evaluate(doc, 5.0f, 2);
    EXPECT_EQ(stats.regenerated, 1u) << "back in view: brought up to date";
    EXPECT_NE(eval.meshRevision(id), before);
    // Never generated and deferred from the start: no mesh until asked for.
    Evaluator fresh;
    EXPECT_EQ(fresh.evaluate(doc, 3.0f, 1, away).deferred, 2u);
    EXPECT_EQ(fresh.mesh(id), nullptr);
}

// --- Mirrors (evaluator.hpp, "Mirrors").

Component mirrorOf(ComponentId source, std::uint8_t axis = 0) {
    Component c = lathe(3.0f);  // its own shape differs; the source's is what it shows
    c.name = "mirror";
    c.colour = {0.9f, 0.1f, 0.1f};
    c.mirrorOf = source;
    c.mirrorAxis = axis;
    return c;
}

void expectNearMatrix(const glm::mat4& a, const glm::mat4& b) {
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(a[col][row], b[col][row], 1e-5f);
    }
}

TEST(EvaluatorMirror, AMirrorsMeshIsItsSourcesAndFollowsAnEdit) {
    Document doc;
    Component src = lathe(1.0f);
    src.transform.translate = {2, 1, 0};
    src.transform.rotateDegrees = {0, 30, 0};
    const ComponentId a = *doc.add(src);
    const ComponentId m = *doc.add(mirrorOf(a));
    Evaluator eval;
    FrameStats stats = eval.evaluate(doc, 1);
    EXPECT_EQ(stats.regenerated, 2u);
    ASSERT_NE(eval.mesh(m), nullptr);
    EXPECT_EQ(eval.mesh(m)->positions, eval.mesh(a)->positions);
    EXPECT_EQ(eval.mesh(m)->normals, eval.mesh(a)->normals);

    const Placement* placed = eval.placement(m);
    ASSERT_NE(placed, nullptr);
    expectNearMatrix(placed->world, mirrorMatrix(0) * eval.placement(a)->world);
    EXPECT_LT(glm::determinant(glm::mat3(placed->world)), 0.0f);
    EXPECT_EQ(placed->colour, glm::vec3(0.9f, 0.1f, 0.1f)) << "its own colour";

    // Nothing changed: both reused.
    stats = eval.evaluate(doc, 2);
    EXPECT_EQ(stats.reused, 2u);
    EXPECT_EQ(stats.regenerated, 0u);

    // An edit of the source regenerates both, and the mirror shows the new shape.
    Component edited = *doc.find(a);
    edited.lathe.profile.points[1].y = 2.5f;
    ASSERT_TRUE(doc.update(a, edited).ok());
    const std::vector<glm::vec3> before = eval.mesh(m)->positions;
    stats = eval.evaluate(doc, 2);
    EXPECT_EQ(stats.regenerated, 2u);
    EXPECT_NE(eval.mesh(m)->positions, before);
    EXPECT_EQ(eval.mesh(m)->positions, eval.mesh(a)->positions);

    // A recolour of the mirror, or a new axis, regenerates nothing; the axis moves it.
    Component recoloured = *doc.find(m);
    recoloured.colour = {0.2f, 0.2f, 0.2f};
    recoloured.mirrorAxis = 2;
    ASSERT_TRUE(doc.update(m, recoloured).ok());
    stats = eval.evaluate(doc, 2);
    EXPECT_EQ(stats.regenerated, 0u);
    expectNearMatrix(eval.placement(m)->world, mirrorMatrix(2) * eval.placement(a)->world);
}

TEST(EvaluatorMirror, AMirrorFollowsItsSourcesAnimation) {
    Document doc;
    Component src = lathe(1.0f);
    animateProfile(src);
    const ComponentId a = *doc.add(src);
    const ComponentId m = *doc.add(mirrorOf(a, 1));
    for (unsigned threads : {1u, 3u}) {
        Evaluator eval;
        for (float frame : {1.0f, 6.0f, 11.0f}) {
            eval.evaluate(doc, frame, threads);
            ASSERT_NE(eval.mesh(m), nullptr);
            EXPECT_EQ(eval.mesh(m)->positions, eval.mesh(a)->positions) << frame;
            EXPECT_EQ(eval.error(m), nullptr);
        }
        FrameStats stats = eval.evaluate(doc, 11.0f, threads);
        EXPECT_EQ(stats.reused, 2u) << "the same frame again";
    }
}

TEST(EvaluatorMirror, AMirrorOfAFailingSourceIsInError) {
    Document doc;
    Component src = lathe(1.0f);
    animateProfile(src);
    std::swap(src.track.keys[0].frame, src.track.keys[1].frame);  // out of order: fails to evaluate
    const ComponentId a = *doc.add(src);
    const ComponentId m = *doc.add(mirrorOf(a));
    Evaluator eval;
    const FrameStats stats = eval.evaluate(doc, 5);
    EXPECT_EQ(stats.failed, 2u);
    ASSERT_NE(eval.error(m), nullptr);
    EXPECT_TRUE(eval.error(m)->starts_with("its source 'lathe': ")) << *eval.error(m);
}

// VertexPass::Gpu (issue 12): evaluate() runs the ring pass and faces only; the vertices come from the
// rings (on the GPU, or by mesh() on the CPU) and are the CPU path's bytes.
TEST(EvaluatorGpuPass, KeepsRingsAndFacesAndExpandsTheCpuPathsBytesOnDemand) {
    Document doc;
    std::vector<ComponentId> ids = addStatic(doc, 6);
    Component animated = lathe(1.0f);
    animateProfile(animated);
    Result<ComponentId> moving = doc.add(animated);
    ASSERT_TRUE(moving.ok());
    ids.push_back(*moving);
    Evaluator cpu, gpu;
    gpu.setVertexPass(VertexPass::Gpu);
    EXPECT_EQ(gpu.vertexPass(), VertexPass::Gpu);
    EXPECT_EQ(cpu.vertexPass(), VertexPass::Cpu);
    for (const float frame : {1.0f, 4.5f, 11.0f}) {
        const FrameStats a = cpu.evaluate(doc, frame);
        const FrameStats b = gpu.evaluate(doc, frame);
        EXPECT_EQ(a.regenerated, b.regenerated) << "frame " << frame;
        EXPECT_EQ(a.verticesGenerated, b.verticesGenerated) << "the vertices the rings make";
        for (const ComponentId id : ids) {
            EXPECT_EQ(cpu.rings(id), nullptr) << "the CPU path keeps no rings";
            const RingSet* rings = gpu.rings(id);
            const Mesh* faces = gpu.faces(id);
            ASSERT_NE(rings, nullptr);
            ASSERT_NE(faces, nullptr);
            const Mesh& reference = *cpu.mesh(id);
            if (frame == 1.0f || id == *moving) {
                EXPECT_TRUE(faces->positions.empty()) << "nothing expanded on the CPU yet";
            }
            EXPECT_EQ(faces->topology, reference.topology) << "the same shared topology";
            EXPECT_EQ(faces->capTriangles, reference.capTriangles);
            EXPECT_EQ(rings->rings.size() * rings->sections.pointsPerRing, reference.positions.size());
            // The box from the rings holds every vertex and is not much larger.
            const Bounds box = gpu.localBounds(id);
            const Bounds exact = cpu.localBounds(id);
            ASSERT_FALSE(box.empty);
            for (const glm::vec3& p : reference.positions) {
                EXPECT_TRUE(glm::all(glm::lessThanEqual(box.lo, p)) &&
                            glm::all(glm::lessThanEqual(p, box.hi)));
            }
            const glm::vec3 slack = (box.hi - box.lo) - (exact.hi - exact.lo);
            EXPECT_LE(std::max({slack.x, slack.y, slack.z}), 0.2f * glm::length(exact.hi - exact.lo));
            // mesh() expands on the CPU, once: the same bytes as the CPU path.
            const Mesh* expanded = gpu.mesh(id);
            ASSERT_NE(expanded, nullptr);
            EXPECT_EQ(expanded, faces) << "expanded in place";
            ASSERT_EQ(expanded->positions.size(), reference.positions.size());
            EXPECT_EQ(std::memcmp(expanded->positions.data(), reference.positions.data(),
                                  reference.positions.size() * sizeof(glm::vec3)),
                      0);
            EXPECT_EQ(std::memcmp(expanded->normals.data(), reference.normals.data(),
                                  reference.normals.size() * sizeof(glm::vec3)),
                      0);
            EXPECT_EQ(expanded->uvs, reference.uvs);
            EXPECT_EQ(gpu.faces(id)->positions.size(), reference.positions.size())
                << "kept until the next change";
        }
    }
    // Revisions follow the same rule: an unchanged component keeps its revision.
    const std::uint64_t still = gpu.meshRevision(ids[0]);
    const std::uint64_t before = gpu.meshRevision(*moving);
    gpu.evaluate(doc, 6.0f);
    EXPECT_EQ(gpu.meshRevision(ids[0]), still);
    EXPECT_NE(gpu.meshRevision(*moving), before);
    EXPECT_TRUE(gpu.faces(*moving)->positions.empty()) << "a regeneration drops the old vertices";
}

TEST(EvaluatorGpuPass, ChangingThePassRegeneratesEverythingAndKeepsErrors) {
    Document doc;
    const std::vector<ComponentId> ids = addStatic(doc, 3);
    const ComponentId last = ids.back();
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 3u);
    eval.setVertexPass(VertexPass::Cpu);  // no change: the cache stays
    EXPECT_EQ(eval.evaluate(doc, 1).reused, 3u);
    eval.setVertexPass(VertexPass::Gpu);
    const FrameStats after = eval.evaluate(doc, 1);
    EXPECT_EQ(after.regenerated, 3u) << "a new pass starts from nothing";
    // A failing ring pass keeps the last good rings, faces and revision, as a failing generation does.
    const std::uint64_t good = eval.meshRevision(last);
    const RingSet goodRings = *eval.rings(last);
    Component broken = *doc.find(last);
    broken.lathe.pointsPerRing = 1;  // out of range: the ring pass refuses it as generation does
    if (broken.kind != ComponentKind::Lathe) broken.sweep.pointsPerRing = 1;
    ASSERT_TRUE(doc.update(last, broken));
    EXPECT_EQ(eval.evaluate(doc, 1).failed, 1u);
    ASSERT_NE(eval.error(last), nullptr);
    EXPECT_EQ(eval.meshRevision(last), good);
    ASSERT_NE(eval.rings(last), nullptr);
    EXPECT_EQ(eval.rings(last)->rings.size(), goodRings.rings.size());
    ASSERT_NE(eval.mesh(last), nullptr) << "the last good mesh, expanded from the last good rings";
    EXPECT_EQ(eval.mesh(last)->positions.size(), goodRings.rings.size() * goodRings.sections.pointsPerRing);
    for (const ComponentId id : ids) EXPECT_NE(eval.rings(id), nullptr);
}

}  // namespace
}  // namespace sf
