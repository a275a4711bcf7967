#include "app/layers.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/sweep.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace sf::editor {
namespace {

Polyline line(std::vector<glm::vec2> points, bool closed = false) {
    return Polyline{std::move(points), closed};
}

bool mentions(const Result<Component>& r, const std::string& text) {
    return !r.ok() && r.error().message.find(text) != std::string::npos;
}

TEST(Layers, EachKindListsItsOwnLayers) {
    EXPECT_TRUE(hasLayer(ComponentKind::Lathe, Layer::Profile));
    EXPECT_TRUE(hasLayer(ComponentKind::Lathe, Layer::YOffset));
    EXPECT_FALSE(hasLayer(ComponentKind::Lathe, Layer::Bounding));
    EXPECT_TRUE(hasLayer(ComponentKind::Sweep, Layer::Central));
    EXPECT_FALSE(hasLayer(ComponentKind::Sweep, Layer::Profile));
    EXPECT_TRUE(hasLayer(ComponentKind::Sweep, Layer::CrossSection));
    EXPECT_EQ(layersFor(ComponentKind::Lathe).size(), 7u);
    EXPECT_TRUE(hasLayer(ComponentKind::Sweep, Layer::Twist));
    EXPECT_TRUE(hasLayer(ComponentKind::Lathe, Layer::Scale));
    EXPECT_STREQ(toString(Layer::Twist), "twist");
    EXPECT_STREQ(toString(Layer::Bounding), "bounding curve");
}

TEST(Layers, StarterComponentsAreValid) {
    EXPECT_TRUE(validateComponent(starterLathe()).ok());
    EXPECT_TRUE(validateComponent(starterSweep()).ok());
}

TEST(ApplyStroke, AStrokeAwayFromTheProfileReplacesIt) {
    const Polyline stroke = line({{-2, 3}, {0, 4}, {2, 3}});
    Result<Component> r = applyStroke(starterLathe(), {Layer::Profile}, stroke);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->lathe.profile, stroke);
    EXPECT_EQ(r->lathe.yOffset, Polyline{}) << "other layers untouched";
}

TEST(ApplyStroke, ANewProfileWhoseEndsMeetIsClosed) {
    const Polyline ring = line({{0, 2}, {1, 3}, {0, 4}, {-1, 3}, {0.05f, 2.05f}});
    Result<Component> r = applyStroke(starterLathe(), {Layer::Profile}, ring);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->lathe.profile.closed);
    EXPECT_EQ(r->lathe.profile.size(), 4u);
}

TEST(ApplyStroke, OversketchesPartOfTheProfile) {
    const Component base = starterLathe();  // (-1, .05) (-.8, .5) (0, .7) (.8, .4) (1, .05)
    const Polyline fix = line({{-0.8f, 0.52f}, {0.0f, 1.2f}, {0.8f, 0.42f}});
    Result<Component> r = applyStroke(base, {Layer::Profile}, fix);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->lathe.profile.points.front(), base.lathe.profile.points.front());
    EXPECT_EQ(r->lathe.profile.points.back(), base.lathe.profile.points.back());
    bool raised = false;
    for (glm::vec2 p : r->lathe.profile.points) {
        raised = raised || p == glm::vec2(0.0f, 1.2f);
        EXPECT_NE(p, glm::vec2(0.0f, 0.7f)) << "the old middle is replaced";
    }
    EXPECT_TRUE(raised);
}

TEST(ApplyStroke, OffsetsAreFunctionsAndNeedSomeWidth) {
    Result<Component> r = applyStroke(starterLathe(), {Layer::YOffset}, line({{-1, 0}, {0, 0.3f}, {1, 0}}));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->lathe.yOffset.size(), 3u);
    Result<Component> vertical =
        applyStroke(starterLathe(), {Layer::ZOffset}, line({{0, 0}, {0, 1}, {0, 2}}));
    EXPECT_TRUE(mentions(vertical, "z-offset")) << (vertical.ok() ? "" : vertical.error().message);
}

TEST(ApplyStroke, TheBoundingCurveIsClosedAutomatically) {
    const Polyline open = line({{-2, 0}, {0, 1}, {2, 0}, {0, -1}});
    Result<Component> r = applyStroke(starterSweep(), {Layer::Bounding}, open);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->sweep.bounding.closed);
    EXPECT_EQ(r->sweep.bounding.size(), 4u);
    Result<Component> twoPoints = applyStroke(starterSweep(), {Layer::Bounding}, line({{-5, 5}, {5, 5}}));
    EXPECT_FALSE(twoPoints.ok()) << "a closed outline needs 3 points";
}

TEST(ApplyStroke, ABoundingLoopWhoseEndsMeetDropsTheDuplicateEnd) {
    const Polyline loop = line({{-2, 0}, {0, 1}, {2, 0}, {0, -1}, {-1.95f, 0.02f}});
    Result<Component> r = applyStroke(starterSweep(), {Layer::Bounding}, loop);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->sweep.bounding.closed);
    EXPECT_EQ(r->sweep.bounding.size(), 4u);
}

TEST(ApplyStroke, TheCentralCurveStaysOpen) {
    Result<Component> r =
        applyStroke(starterSweep(), {Layer::Central}, line({{-0.9f, 0}, {0, 0.1f}, {0.9f, 0}}));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_FALSE(r->sweep.central.closed);
}

TEST(ApplyStroke, ALayerTheKindDoesNotHaveIsRefused) {
    const Polyline stroke = line({{0, 0}, {1, 1}, {2, 0}});
    EXPECT_TRUE(mentions(applyStroke(starterLathe(), {Layer::Bounding}, stroke), "has no bounding curve"));
    EXPECT_TRUE(mentions(applyStroke(starterSweep(), {Layer::Profile}, stroke), "has no profile"));
}

TEST(ApplyStroke, RejectsStrokesOfTooFewOrBadPoints) {
    EXPECT_TRUE(mentions(applyStroke(starterLathe(), {Layer::Profile}, line({})), "at least 2 points"));
    EXPECT_TRUE(mentions(applyStroke(starterLathe(), {Layer::Profile}, line({{1, 1}})), "at least 2 points"));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(applyStroke(starterLathe(), {Layer::Profile}, line({{0, 0}, {nan, 1}})).ok());
    EXPECT_FALSE(applyStroke(starterLathe(), {Layer::Profile}, line({{0, 0}, {2e6f, 1}})).ok());
}

TEST(ApplyStroke, RefusesAProfileThatWouldExceedTheVertexLimit) {
    Component c = starterLathe();
    c.lathe.sampleLength = 0.001f;
    c.lathe.pointsPerRing = 4096;
    c.lathe.profile.points = {{0, 0.1f}, {0.01f, 0.1f}};
    ASSERT_TRUE(validateComponent(c).ok());
    Result<Component> r = applyStroke(c, {Layer::Profile}, line({{0, 5}, {1000, 5}}));
    EXPECT_FALSE(r.ok()) << "a valid component must stay valid";
}

TEST(ApplyStroke, AddsACrossSectionAtItsPositionAndClosesIt) {
    LayerTarget target{Layer::CrossSection};
    target.position = 0.25f;
    Result<Component> r = applyStroke(starterLathe(), target, line({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->lathe.crossSections.size(), 1u);
    EXPECT_EQ(r->lathe.crossSections[0].position, 0.25f);
    EXPECT_TRUE(r->lathe.crossSections[0].shape.closed);

    // Redrawing it keeps its position.
    LayerTarget redraw{Layer::CrossSection, 0};
    Result<Component> again = applyStroke(*r, redraw, line({{5, 5}, {7, 5}, {6, 7}}));
    ASSERT_TRUE(again.ok()) << again.error().message;
    ASSERT_EQ(again->lathe.crossSections.size(), 1u);
    EXPECT_EQ(again->lathe.crossSections[0].position, 0.25f);
    EXPECT_EQ(again->lathe.crossSections[0].shape.size(), 3u);
}

TEST(ApplyStroke, RefusesCrossSectionsThatCannotBeShapes) {
    LayerTarget target{Layer::CrossSection};
    EXPECT_FALSE(applyStroke(starterSweep(), target, line({{0, 0}, {1, 1}})).ok()) << "two points: no area";
    EXPECT_TRUE(
        mentions(applyStroke(starterSweep(), target, line({{0, 0}, {1, 1}, {2, 2}})), "enclose an area"));
    target.position = 1.5f;
    EXPECT_TRUE(mentions(applyStroke(starterSweep(), target, line({{0, 0}, {1, 0}, {0, 1}})), "from 0 to 1"));
    target.position = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(applyStroke(starterSweep(), target, line({{0, 0}, {1, 0}, {0, 1}})).ok());
    Component full = starterSweep();
    full.sweep.crossSections.assign(kMaxCrossSections,
                                    CrossSectionKey{0.5f, line({{0, 0}, {1, 0}, {0, 1}}, true)});
    target.position = 0.5f;
    EXPECT_TRUE(mentions(applyStroke(full, target, line({{0, 0}, {1, 0}, {0, 1}})), "at most"));
}

TEST(ApplyStroke, DrawsTheEasingOfAKeySegment) {
    Component c = starterLathe();
    Key a;
    a.frame = 1;
    a.inputs = inputsOf(c);
    Key b = a;
    b.frame = 10;
    c.track.keys = {a, b};
    LayerTarget target{Layer::Easing};
    target.key = 0;
    Result<Component> r = applyStroke(c, target, line({{0, 0}, {0.5f, 1.2f}, {1, 1}}));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->track.keys[0].easing.kind, EasingKind::Drawn);
    EXPECT_EQ(r->track.keys[0].easing.drawn.size(), 3u);

    target.key = 1;
    EXPECT_TRUE(mentions(applyStroke(c, target, line({{0, 0}, {1, 1}})), "last key"));
    target.key = 0;
    EXPECT_FALSE(applyStroke(c, target, line({{0, 0}, {0.5f, 1}, {1, 0}})).ok()) << "flat ends: no rise";
}

TEST(LayerCurve, ReturnsWhatEachLayerHolds) {
    Component c = starterLathe();
    EXPECT_EQ(layerCurve(c, {Layer::Profile}), &c.lathe.profile);
    EXPECT_EQ(layerCurve(c, {Layer::YOffset}), nullptr) << "empty";
    EXPECT_EQ(layerCurve(c, {Layer::Bounding}), nullptr) << "not a sweep";
    EXPECT_EQ(layerCurve(c, {Layer::CrossSection, 0}), nullptr);
}

// The starter lathe's profile runs from x = -1 to x = 1: the along layers span it.
TEST(AlongLayers, ATwistStrokeMapsTheProfilesXToArcLengthAndHeightToTurns) {
    const Component c = starterLathe();
    const AlongSpan span = alongSpan(c);
    EXPECT_FLOAT_EQ(span.x0, -1.0f);
    EXPECT_FLOAT_EQ(span.x1, 1.0f);
    Result<Component> twisted = applyStroke(c, {Layer::Twist}, line({{-1, 0}, {0, 0.25f}, {1, 1}}));
    ASSERT_TRUE(twisted.ok()) << twisted.error().message;
    const Polyline& f = twisted->lathe.along.twist;
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f.points[0], glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(f.points[1], glm::vec2(0.5f, 90.0f)) << "a quarter of a unit up is a quarter turn";
    EXPECT_EQ(f.points[2], glm::vec2(1.0f, 360.0f));
    EXPECT_TRUE(validateComponent(*twisted).ok());
    // What the canvas draws is the stroke again.
    const std::optional<Polyline> shown = alongCurve(*twisted, Layer::Twist);
    ASSERT_TRUE(shown.has_value());
    EXPECT_EQ(shown->points[1], glm::vec2(0.0f, 0.25f));
    EXPECT_EQ(layerCurve(*twisted, {Layer::Twist}), nullptr) << "not a canvas curve: alongCurve draws it";
    EXPECT_FALSE(alongCurve(c, Layer::Scale).has_value());
}

TEST(AlongLayers, AScaleStrokeIsClampedAtZeroReadLeftToRightAndCutAtTheCurvesEnds) {
    const Component c = starterLathe();
    // Drawn right to left, starting beyond the end and dipping below zero.
    Result<Component> scaled =
        applyStroke(c, {Layer::Scale}, line({{2, 1}, {1.5f, 1}, {0, -0.5f}, {-1.5f, 1}}));
    ASSERT_TRUE(scaled.ok()) << scaled.error().message;
    const Polyline& f = scaled->lathe.along.scale;
    ASSERT_TRUE(validateAlong(AlongParams{{}, f, {}}).ok());
    EXPECT_EQ(f.points.front().x, 0.0f);
    EXPECT_EQ(f.points.back().x, 1.0f);
    EXPECT_FLOAT_EQ(alongValue(f, 0.5f), 0.0f) << "below zero is a pinch, not an inside-out ring";
    EXPECT_FLOAT_EQ(alongValue(f, 0.0f), 1.0f);
    for (std::size_t i = 1; i < f.size(); ++i) EXPECT_LE(f.points[i - 1].x, f.points[i].x);
    // Oversketching the middle keeps the ends.
    Result<Component> again =
        applyStroke(*scaled, {Layer::Scale}, line({{-0.5f, 0.5f}, {0, 2}, {0.5f, 0.5f}}));
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_FLOAT_EQ(alongValue(again->lathe.along.scale, 0.5f), 2.0f);
    EXPECT_FLOAT_EQ(alongValue(again->lathe.along.scale, 0.0f), 1.0f);
}

TEST(AlongLayers, ASweepSpansItsCentralCurveAndStrokesWithoutLengthAreRefused) {
    const Component sweep = starterSweep();
    const AlongSpan span = alongSpan(sweep);
    const Polyline central = *autoCentralCurve(sweep.sweep.bounding);
    EXPECT_FLOAT_EQ(span.x0, central.points.front().x);
    EXPECT_FLOAT_EQ(span.x1, central.points.back().x);
    Result<Component> twisted = applyStroke(sweep, {Layer::Twist}, line({{span.x0, 0}, {span.x1, -0.5f}}));
    ASSERT_TRUE(twisted.ok()) << twisted.error().message;
    EXPECT_FLOAT_EQ(alongValue(twisted->sweep.along.twist, 1.0f), -180.0f);
    EXPECT_TRUE(mentions(applyStroke(sweep, {Layer::Twist}, line({{0.3f, 0}, {0.3f, 1}})), "twist"));
    EXPECT_TRUE(mentions(applyStroke(sweep, {Layer::Scale}, line({{5, 0}, {6, 1}})), "run along the curve"))
        << "drawn wholly beyond the end";
    EXPECT_TRUE(mentions(applyStroke(sweep, {Layer::Twist}, line({{-1, 0}, {1, 200}})), "twist: point"))
        << "two hundred turns is past the limit";
    Result<Component> cleared = clearLayer(*twisted, {Layer::Twist});
    ASSERT_TRUE(cleared.ok());
    EXPECT_TRUE(cleared->sweep.along.twist.empty());
}

TEST(Layers, TabStepsThroughTheKindsLayersAndWrapsRound) {
    LayerTarget t{Layer::Profile};
    t.crossSection = 2;
    t = stepLayer(ComponentKind::Lathe, t, 1);
    EXPECT_EQ(t.layer, Layer::YOffset);
    EXPECT_EQ(t.crossSection, 2u) << "indices are kept";
    EXPECT_EQ(stepLayer(ComponentKind::Lathe, {Layer::Profile}, -1).layer, Layer::Easing);
    EXPECT_EQ(stepLayer(ComponentKind::Lathe, {Layer::Easing}, 1).layer, Layer::Profile);
    EXPECT_EQ(stepLayer(ComponentKind::Sweep, {Layer::Central}, 1).layer, Layer::Twist);
    EXPECT_EQ(stepLayer(ComponentKind::Sweep, {Layer::Profile}, 1).layer, Layer::Bounding)
        << "a layer the kind lacks goes to its first";
}

TEST(ClearLayer, EmptiesOptionalLayersAndRefusesRequiredOnes) {
    Component c = *applyStroke(starterLathe(), {Layer::YOffset}, line({{-1, 0}, {0, 0.3f}, {1, 0}}));
    Result<Component> cleared = clearLayer(c, {Layer::YOffset});
    ASSERT_TRUE(cleared.ok());
    EXPECT_TRUE(cleared->lathe.yOffset.empty());
    EXPECT_TRUE(mentions(clearLayer(c, {Layer::Profile}), "cannot be cleared"));
    EXPECT_TRUE(mentions(clearLayer(starterSweep(), {Layer::Bounding}), "cannot be cleared"));
    EXPECT_FALSE(clearLayer(c, {Layer::CrossSection, 0}).ok()) << "no cross section 0";
    EXPECT_FALSE(clearLayer(c, {Layer::Easing}).ok()) << "no keys";
    EXPECT_FALSE(clearLayer(c, {Layer::Central}).ok()) << "a lathe has no central curve";

    LayerTarget section{Layer::CrossSection};
    Component withSection = *applyStroke(starterSweep(), section, line({{0, 0}, {1, 0}, {0, 1}}));
    Result<Component> removed = clearLayer(withSection, {Layer::CrossSection, 0});
    ASSERT_TRUE(removed.ok());
    EXPECT_TRUE(removed->sweep.crossSections.empty());
}

}  // namespace
}  // namespace sf::editor
