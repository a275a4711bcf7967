#include "app/clipboard.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/generate/along.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace sf::editor {
namespace {

bool mentions(const Result<Component>& r, const std::string& text) {
    return !r.ok() && r.error().message.find(text) != std::string::npos;
}

TEST(Clipboard, AProfilePastedIntoACrossSectionIsClosedAndKeyedAtTheTargetsPosition) {
    const Component lathe = starterLathe();
    Result<CurveClipboard> copied = copyCurve(lathe, {Layer::Profile});
    ASSERT_TRUE(copied.ok());
    EXPECT_EQ(copied->curve, lathe.lathe.profile);
    LayerTarget section{Layer::CrossSection};
    section.position = 0.25f;
    Result<Component> pasted = pasteCurve(lathe, section, *copied);
    ASSERT_TRUE(pasted.ok()) << pasted.error().message;
    ASSERT_EQ(pasted->lathe.crossSections.size(), 1u);
    EXPECT_TRUE(pasted->lathe.crossSections[0].shape.closed);
    EXPECT_EQ(pasted->lathe.crossSections[0].shape.points, lathe.lathe.profile.points);
    EXPECT_FLOAT_EQ(pasted->lathe.crossSections[0].position, 0.25f);
    EXPECT_TRUE(validateComponent(*pasted).ok());
    // Into an existing one: it is replaced, the position kept.
    section.crossSection = 0;
    section.position = 0.9f;
    Result<Component> again =
        pasteCurve(*pasted, section, CurveClipboard{Polyline{{{0, 0}, {1, 0}, {0, 1}}, true}});
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->lathe.crossSections.size(), 1u);
    EXPECT_FLOAT_EQ(again->lathe.crossSections[0].position, 0.25f);
}

TEST(Clipboard, CurvesGoBetweenComponentsAndKinds) {
    const Component sweep = starterSweep();
    Result<CurveClipboard> outline = copyCurve(sweep, {Layer::Bounding});
    ASSERT_TRUE(outline.ok());
    // An outline as a lathe profile: a closed profile, a torus.
    Result<Component> torus = pasteCurve(starterLathe(), {Layer::Profile}, *outline);
    ASSERT_TRUE(torus.ok()) << torus.error().message;
    EXPECT_TRUE(torus->lathe.profile.closed);
    // A lathe's profile as a sweep's central curve stays open.
    Result<Component> central =
        pasteCurve(sweep, {Layer::Central}, *copyCurve(starterLathe(), {Layer::Profile}));
    ASSERT_TRUE(central.ok()) << central.error().message;
    EXPECT_FALSE(central->sweep.central.closed);
    // As an offset, the function it draws.
    Result<Component> offset =
        pasteCurve(starterLathe(), {Layer::YOffset}, *copyCurve(starterLathe(), {Layer::Profile}));
    ASSERT_TRUE(offset.ok());
    EXPECT_EQ(offset->lathe.yOffset.points.front(), starterLathe().lathe.profile.points.front());
}

TEST(Clipboard, TwistAndScaleCopyWhatTheCanvasShowsAndPasteAlongTheTarget) {
    Component a = starterLathe();
    a.lathe.along.twist = Polyline{{{0, 0}, {1, 180}}, false};
    Result<CurveClipboard> copied = copyCurve(a, {Layer::Twist});
    ASSERT_TRUE(copied.ok());
    EXPECT_EQ(copied->curve.points.back(), glm::vec2(1.0f, 0.5f))
        << "the canvas curve: x along the profile, turns";
    // Into another lathe's twist, whose profile spans -1..1 too: the same function.
    Result<Component> b = pasteCurve(starterLathe(), {Layer::Twist}, *copied);
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->lathe.along.twist, a.lathe.along.twist);
    // Into the scale layer: half a turn high is a scale of 0.5 there.
    Result<Component> scaled = pasteCurve(starterLathe(), {Layer::Scale}, *copied);
    ASSERT_TRUE(scaled.ok());
    EXPECT_FLOAT_EQ(alongValue(scaled->lathe.along.scale, 1.0f), 0.5f);
}

TEST(Clipboard, WhatCannotGoThereIsRefusedSayingWhy) {
    const Component lathe = starterLathe();
    EXPECT_FALSE(copyCurve(lathe, {Layer::YOffset}).ok()) << "empty offset";
    EXPECT_FALSE(copyCurve(lathe, {Layer::Bounding}).ok()) << "a lathe has no outline";
    EXPECT_FALSE(copyCurve(lathe, {Layer::Twist}).ok()) << "no twist";
    const CurveClipboard line{Polyline{{{0, 0}, {1, 1}}, false}};
    const CurveClipboard straight{Polyline{{{0, 0}, {0.5f, 0.5f}, {1, 1}}, false}};
    EXPECT_TRUE(mentions(pasteCurve(lathe, {Layer::CrossSection}, straight), "enclose an area"));
    EXPECT_FALSE(pasteCurve(lathe, {Layer::CrossSection}, line).ok()) << "two points are no shape";
    EXPECT_TRUE(mentions(pasteCurve(lathe, {Layer::Bounding}, line), "no bounding curve"));
    EXPECT_TRUE(mentions(pasteCurve(lathe, {Layer::Easing}, line), "starts no segment"));
    const CurveClipboard vertical{Polyline{{{0, 0}, {0, 1}}, false}};
    EXPECT_TRUE(mentions(pasteCurve(lathe, {Layer::YOffset}, vertical), "function"));
    const CurveClipboard nan{Polyline{{{0, 0}, {std::numeric_limits<float>::quiet_NaN(), 1}}, false}};
    EXPECT_FALSE(pasteCurve(lathe, {Layer::Profile}, nan).ok());
}

TEST(Clipboard, ADrawnEasingPastesIntoAnotherSegment) {
    Component c = starterLathe();
    c.track.keys = {Key{0.0f, inputsOf(c), {}}, Key{10.0f, inputsOf(c), {}}, Key{20.0f, inputsOf(c), {}}};
    c.track.keys[0].easing = Easing{EasingKind::Drawn, Polyline{{{0, 0}, {0.5f, 1.2f}, {1, 1}}, false}};
    LayerTarget first{Layer::Easing};
    Result<CurveClipboard> copied = copyCurve(c, first);
    ASSERT_TRUE(copied.ok());
    LayerTarget second{Layer::Easing};
    second.key = 1;
    EXPECT_FALSE(copyCurve(c, second).ok()) << "that segment is linear: no drawn curve";
    Result<Component> pasted = pasteCurve(c, second, *copied);
    ASSERT_TRUE(pasted.ok()) << pasted.error().message;
    EXPECT_EQ(pasted->track.keys[1].easing, c.track.keys[0].easing);
}

}  // namespace
}  // namespace sf::editor
