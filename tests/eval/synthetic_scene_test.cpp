#include <sketchform/eval/evaluator.hpp>
#include <sketchform/eval/synthetic_scene.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace sf {
namespace {

SyntheticSceneInfo withComponents(int components, int animated = -1) {
    SyntheticSceneInfo info;
    info.components = components;
    info.animated = animated;
    return info;
}

TEST(SyntheticScene, MakesTheRequestedNumberOfAnimatedLathes) {
    const Document doc = syntheticScene(withComponents(7));
    ASSERT_EQ(doc.size(), 7u);
    for (const Component& c : doc.components()) {
        EXPECT_EQ(c.kind, ComponentKind::Lathe);
        EXPECT_EQ(c.track.keys.size(), 2u);
        EXPECT_TRUE(c.track.constantTopology);
        EXPECT_EQ(c.track.keys.front().frame, static_cast<float>(doc.timeline().startFrame));
        EXPECT_EQ(c.track.keys.back().frame, static_cast<float>(doc.timeline().endFrame));
        EXPECT_NE(c.track.keys.front().inputs.lathe.profile, c.track.keys.back().inputs.lathe.profile);
        EXPECT_TRUE(c.lathe.yOffset.empty());
    }
}

TEST(SyntheticScene, EveryFrameRegeneratesEveryComponentAt200By64) {
    const Document doc = syntheticScene(withComponents(5));
    Evaluator eval;
    const FrameStats first = eval.evaluate(doc, 1.0f, 2);
    EXPECT_EQ(first.regenerated, 5u);
    EXPECT_EQ(first.verticesGenerated, 5u * 200 * 64);
    for (float frame = 2.0f; frame <= 48.0f; frame += 1.0f) {
        const FrameStats stats = eval.evaluate(doc, frame, 2);
        EXPECT_EQ(stats.regenerated, 5u) << frame;
        EXPECT_EQ(stats.failed, 0u) << frame;
        EXPECT_EQ(stats.verticesGenerated, 5u * 200 * 64) << frame;
    }
    // Back to the start, as looping playback does: different inputs from frame 48, so again all five.
    EXPECT_EQ(eval.evaluate(doc, 1.0f, 2).regenerated, 5u);
}

TEST(SyntheticScene, AnimatesOnlyTheFirstComponentsWhenAsked) {
    const Document doc = syntheticScene(withComponents(21, 1));
    Evaluator eval;
    eval.evaluate(doc, 1.0f);
    for (float frame = 2.0f; frame <= 6.0f; frame += 1.0f)
        EXPECT_EQ(eval.evaluate(doc, frame).regenerated, 1u);
}

TEST(SyntheticScene, OffsetsTakeTheGeneralPathAndStillGenerate) {
    SyntheticSceneInfo info = withComponents(3);
    info.offsets = true;
    const Document doc = syntheticScene(info);
    ASSERT_EQ(doc.size(), 3u);
    for (const Component& c : doc.components()) EXPECT_FALSE(c.lathe.yOffset.empty());
    Evaluator eval;
    EXPECT_EQ(eval.evaluate(doc, 10.0f).regenerated, 3u);
}

// The same content; revisions are edit stamps unique in the process (scene/document.hpp), not content.
TEST(SyntheticScene, IsDeterministic) {
    std::vector<Component> a = syntheticScene(withComponents(4)).components();
    std::vector<Component> b = syntheticScene(withComponents(4)).components();
    ASSERT_EQ(a.size(), 4u);
    for (Component& c : a) c.revision = 0;
    for (Component& c : b) c.revision = 0;
    EXPECT_EQ(a, b);
}

TEST(SyntheticScene, InvalidSizesGiveAnEmptyScene) {
    EXPECT_EQ(syntheticScene(withComponents(-1)).size(), 0u);
    SyntheticSceneInfo tooFewPoints = withComponents(2);
    tooFewPoints.profilePoints = 1;
    EXPECT_EQ(syntheticScene(tooFewPoints).size(), 0u);
    SyntheticSceneInfo badRing = withComponents(2);
    badRing.pointsPerRing = 2;
    EXPECT_EQ(syntheticScene(badRing).size(), 0u);
    EXPECT_EQ(syntheticScene(withComponents(0)).size(), 0u);
}

}  // namespace
}  // namespace sf
