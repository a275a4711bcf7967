// The Evaluator's subdivided components (issue 14): the mesh drawn is the generated one subdivided, in
// both vertex passes; detail lowers the level first; a level past the vertex budget is an error on the
// component that keeps its last good mesh; an animation re-evaluates the cached plan.
#include <sketchform/anim/evaluate.hpp>
#include <sketchform/anim/keyframes.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/surface/subdivide.hpp>

#include "anim/anim_fixtures.hpp"

#include <gtest/gtest.h>

namespace sf {
namespace {

Component lathe(std::uint8_t subdivision) {
    Component c;
    c.name = "lathe";
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = {{0, 1}, {1, 1.5f}, {2, 1}};
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 16;
    c.lathe.capStart = c.lathe.capEnd = true;
    c.subdivision = subdivision;
    return c;
}

Mesh expected(const Component& c, int level) {
    Mesh base, out;
    EXPECT_TRUE(generateLathe(c.lathe, base));
    EXPECT_TRUE(subdivide(base, level, out));
    return out;
}

TEST(EvaluatorSubdivision, DrawsTheSubdividedMeshInBothVertexPasses) {
    for (const VertexPass pass : {VertexPass::Cpu, VertexPass::Gpu}) {
        SCOPED_TRACE(pass == VertexPass::Cpu ? "cpu" : "gpu");
        Document doc;
        const ComponentId id = *doc.add(lathe(2));
        Evaluator eval;
        eval.setVertexPass(pass);
        const FrameStats stats = eval.evaluate(doc, 1);
        EXPECT_EQ(stats.regenerated, 1u);
        const Mesh want = expected(*doc.find(id), 2);
        ASSERT_NE(eval.faces(id), nullptr);
        EXPECT_EQ(eval.faces(id)->positions, want.positions) << "faces() is the whole mesh, never expanded";
        ASSERT_NE(eval.mesh(id), nullptr);
        EXPECT_EQ(eval.mesh(id)->positions, want.positions);
        EXPECT_EQ(eval.mesh(id)->normals, want.normals);
        EXPECT_EQ(eval.mesh(id)->uvs, want.uvs);
        EXPECT_EQ(eval.mesh(id)->topology->quads, want.topology->quads);
        EXPECT_EQ(eval.rings(id), nullptr) << "a subdivided component has nothing for the GPU to expand";
        EXPECT_EQ(stats.verticesGenerated, want.vertexCount());
        const Bounds b = eval.localBounds(id), w = computeBounds(want);
        EXPECT_EQ(b.lo, w.lo);
        EXPECT_EQ(b.hi, w.hi);

        // Back to level 0: the ring mesh again (with rings on the GPU path).
        Component plain = *doc.find(id);
        plain.subdivision = 0;
        ASSERT_TRUE(doc.update(id, plain));
        EXPECT_EQ(eval.evaluate(doc, 1).regenerated, 1u);
        EXPECT_TRUE(eval.mesh(id)->topology->welds.empty());
        EXPECT_EQ(eval.rings(id) != nullptr, pass == VertexPass::Gpu);
    }
}

TEST(EvaluatorSubdivision, DetailLowersTheSubdivisionBeforeTheCurves) {
    Document doc;
    const ComponentId id = *doc.add(lathe(2));
    Evaluator eval;
    const DetailLevel one[] = {previewDetail(1)};
    eval.evaluate(doc, 1, 1, one);
    EXPECT_EQ(eval.mesh(id)->positions, expected(*doc.find(id), 1).positions) << "level 2 less one";
    EXPECT_EQ(eval.meshDetail(id), previewDetail(1)) << "the detail level asked, whatever it lowered";
    const DetailLevel three[] = {previewDetail(3)};
    eval.evaluate(doc, 1, 1, three);
    // Two levels of detail take the subdivision away, the third coarsens the curves once.
    Mesh coarse;
    ASSERT_TRUE(generateLathe(coarsened(doc.find(id)->lathe, 1), coarse));
    EXPECT_EQ(eval.mesh(id)->positions, coarse.positions);
    EXPECT_TRUE(eval.mesh(id)->topology->welds.empty());
}

TEST(EvaluatorSubdivision, AnAnimationReusesThePlanAndOnlyReEvaluates) {
    Document doc;
    Component c = lathe(1);
    Component end = c;
    for (glm::vec2& p : end.lathe.profile.points) p.y *= 2.0f;
    c.track.keys = {testing::keyAt(1, c), testing::keyAt(11, end)};
    c.track.constantTopology = true;  // one ring count for the whole animation, so one topology
    const ComponentId id = *doc.add(c);
    Evaluator eval;
    eval.evaluate(doc, 1);
    const MeshTopology* topology = eval.mesh(id)->topology.get();
    const std::vector<glm::vec3> first = eval.mesh(id)->positions;
    EXPECT_EQ(eval.evaluate(doc, 5).regenerated, 1u);
    EXPECT_EQ(eval.mesh(id)->topology.get(), topology) << "the same refinement, shared";
    EXPECT_NE(eval.mesh(id)->positions, first);
    Component at5 = c;
    at5.track = {};
    at5.lathe = evaluateAt(c, c.track, 5)->lathe;
    EXPECT_EQ(eval.mesh(id)->positions, expected(at5, 1).positions);
}

TEST(EvaluatorSubdivision, ALevelPastTheVertexBudgetIsAnErrorThatKeepsTheLastGoodMesh) {
    Document doc;
    Component c = lathe(1);
    c.lathe.pointsPerRing = 2048;
    c.lathe.sampleLength = 0.01f;  // about 230 rings of 2048: 470k vertices, inside the budget
    const ComponentId id = *doc.add(c);
    Evaluator eval;
    eval.evaluate(doc, 1);
    ASSERT_EQ(eval.error(id), nullptr) << *eval.error(id);
    const std::vector<glm::vec3> good = eval.mesh(id)->positions;
    c.subdivision = 3;  // about 30 million
    ASSERT_TRUE(doc.update(id, c));
    const FrameStats stats = eval.evaluate(doc, 1);
    EXPECT_EQ(stats.failed, 1u);
    ASSERT_NE(eval.error(id), nullptr);
    EXPECT_NE(eval.error(id)->find("would make"), std::string::npos) << *eval.error(id);
    ASSERT_NE(eval.mesh(id), nullptr);
    EXPECT_EQ(eval.mesh(id)->positions, good);
}

}  // namespace
}  // namespace sf
