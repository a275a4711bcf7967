#include "app/canvas_view.hpp"

#include "app/edit.hpp"

#include <sketchform/anim/keyframes.hpp>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace sf::editor {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void expectNear(glm::vec2 a, glm::vec2 b, float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
}

void expectSameView(const CanvasView& a, const CanvasView& b) {
    EXPECT_EQ(a.zoom(), b.zoom());
    EXPECT_EQ(a.centre(), b.centre());
    EXPECT_EQ(a.viewport(), b.viewport());
}

Polyline line(std::vector<glm::vec2> points, bool closed = false) {
    return Polyline{std::move(points), closed};
}

LayerTarget layer(Layer l) {
    LayerTarget target;
    target.layer = l;
    return target;
}

// --- The transform

TEST(CanvasView, MapsCanvasUnitsUpToPixelsDown) {
    CanvasView view;  // 800 x 600, origin in the middle, 100 px per unit
    EXPECT_EQ(view.toScreen({0, 0}), glm::vec2(400, 300));
    EXPECT_EQ(view.toScreen({1, 1}), glm::vec2(500, 200));  // canvas +y is up, screen +y is down
    EXPECT_EQ(view.toCanvas({400, 400}), glm::vec2(0, -1));
    EXPECT_FLOAT_EQ(view.unitsPerPixel(), 0.01f);
}

TEST(CanvasView, ScreenAndCanvasRoundTripAfterPanAndZoom) {
    CanvasView view;
    view.setViewport({1280, 720});
    ASSERT_TRUE(view.pan({37, -91}));
    ASSERT_TRUE(view.zoomAbout({200, 100}, 3.7f));
    const glm::vec2 points[] = {{0, 0}, {1.5f, -2.25f}, {-100, 42}, {0.001f, 0.002f}};
    for (glm::vec2 p : points) expectNear(view.toCanvas(view.toScreen(p)), p, 1e-4f);
    const glm::vec2 pixels[] = {{0, 0}, {1280, 720}, {17.5f, 600}};
    for (glm::vec2 s : pixels) expectNear(view.toScreen(view.toCanvas(s)), s, 1e-2f);
}

TEST(CanvasView, PanMovesTheContentWithTheMouse) {
    CanvasView view;
    ASSERT_TRUE(view.pan({100, 50}));
    EXPECT_EQ(view.toScreen({0, 0}), glm::vec2(500, 350));
    EXPECT_EQ(view.centre(), glm::vec2(-1.0f, 0.5f));
}

TEST(CanvasView, PanStopsAtTheCoordinateLimit) {
    CanvasView view;
    ASSERT_TRUE(view.setView({0, 0}, kMinCanvasZoom));
    ASSERT_TRUE(view.pan({-1e12f, 1e12f}));
    EXPECT_EQ(view.centre(), glm::vec2(kMaxCoordinate, kMaxCoordinate));
}

TEST(CanvasView, ZoomKeepsThePointUnderTheCursor) {
    CanvasView view;
    const glm::vec2 cursor{123, 456};
    const glm::vec2 under = view.toCanvas(cursor);
    ASSERT_TRUE(view.zoomAbout(cursor, 3.0f));
    EXPECT_FLOAT_EQ(view.zoom(), 300.0f);
    expectNear(view.toScreen(under), cursor, 1e-3f);
    ASSERT_TRUE(view.zoomWheel(cursor, -2.0f));
    EXPECT_NEAR(view.zoom(), 300.0f / (1.2f * 1.2f), 1e-3f);
    expectNear(view.toScreen(under), cursor, 1e-3f);
}

TEST(CanvasView, ZoomIsClampedAndStillKeepsTheCursorPoint) {
    CanvasView view;
    const glm::vec2 cursor{700, 20};
    const glm::vec2 under = view.toCanvas(cursor);
    ASSERT_TRUE(view.zoomAbout(cursor, 1e9f));
    EXPECT_EQ(view.zoom(), kMaxCanvasZoom);
    expectNear(view.toScreen(under), cursor, 0.5f);
    EXPECT_FALSE(view.zoomAbout(cursor, 2.0f)) << "already at the limit";
    ASSERT_TRUE(view.zoomAbout(cursor, 1e-20f));
    EXPECT_EQ(view.zoom(), kMinCanvasZoom);
    EXPECT_TRUE(view.zoomWheel(cursor, 1e9f)) << "a huge wheel delta zooms to the limit, not to infinity";
    EXPECT_EQ(view.zoom(), kMaxCanvasZoom);
}

TEST(CanvasView, IgnoresNonFiniteAndNonsenseInput) {
    CanvasView view;
    ASSERT_TRUE(view.pan({10, 20}));
    const CanvasView before = view;
    EXPECT_FALSE(view.pan({kNaN, 0}));
    EXPECT_FALSE(view.pan({0, kInf}));
    EXPECT_FALSE(view.zoomAbout({kNaN, 10}, 2.0f));
    EXPECT_FALSE(view.zoomAbout({10, 10}, kNaN));
    EXPECT_FALSE(view.zoomAbout({10, 10}, kInf));
    EXPECT_FALSE(view.zoomAbout({10, 10}, 0.0f));
    EXPECT_FALSE(view.zoomAbout({10, 10}, -2.0f));
    EXPECT_FALSE(view.zoomWheel({10, 10}, kNaN));
    EXPECT_FALSE(view.setView({kNaN, 0}, 10.0f));
    EXPECT_FALSE(view.setView({0, 0}, -1.0f));
    EXPECT_FALSE(view.setView({2e6f, 0}, 10.0f));
    view.setViewport({0, 0});  // a minimised window
    view.setViewport({kNaN, 100});
    view.setViewport({-5, 100});
    expectSameView(view, before);
}

TEST(CanvasView, ResizingKeepsTheCentre) {
    CanvasView view;
    ASSERT_TRUE(view.setView({2, 3}, 50.0f));
    view.setViewport({300, 200});
    EXPECT_EQ(view.toScreen({2, 3}), glm::vec2(150, 100));
    EXPECT_EQ(view.zoom(), 50.0f);
}

// --- Framing

TEST(CanvasView, FrameFitsTheCurvesWithTheMargin) {
    CanvasView view;  // 800 x 600
    const Polyline a = line({{-1, -0.5f}, {1, 1.5f}});
    const Polyline b = line({{3, 0}, {2, 1}});
    const Polyline* curves[] = {&a, nullptr, &b};
    ASSERT_TRUE(view.frame(curves, 40.0f));
    // Box (-1,-0.5)..(3,1.5): 4 x 2 units into 720 x 520 px: the width decides, 180 px per unit.
    EXPECT_FLOAT_EQ(view.zoom(), 180.0f);
    EXPECT_EQ(view.centre(), glm::vec2(1.0f, 0.5f));
    expectNear(view.toScreen({-1, 0.5f}), {40, 300});
    expectNear(view.toScreen({3, 0.5f}), {760, 300});
}

TEST(CanvasView, FrameOfAFlatCurveUsesTheOtherAxisAndOfAPointKeepsTheZoom) {
    CanvasView view;
    const Polyline flat = line({{0, 1}, {10, 1}});
    const Polyline* curves[] = {&flat};
    ASSERT_TRUE(view.frame(curves, 0.0f));
    EXPECT_FLOAT_EQ(view.zoom(), 80.0f);
    EXPECT_EQ(view.centre(), glm::vec2(5, 1));

    ASSERT_TRUE(view.setView({0, 0}, 33.0f));
    const Polyline point = line({{4, -4}});
    const Polyline* one[] = {&point};
    ASSERT_TRUE(view.frame(one, 40.0f));
    EXPECT_EQ(view.zoom(), 33.0f);
    EXPECT_EQ(view.centre(), glm::vec2(4, -4));
}

TEST(CanvasView, FrameShrinksTheMarginOnASmallRegionAndClampsTheZoom) {
    CanvasView view;
    view.setViewport({100, 100});
    const Polyline square = line({{0, 0}, {1, 1}});
    const Polyline* curves[] = {&square};
    ASSERT_TRUE(view.frame(curves, 40.0f));  // margin 25 per side: 50 px of room
    EXPECT_FLOAT_EQ(view.zoom(), 50.0f);
    const Polyline tiny = line({{0, 0}, {1e-9f, 1e-9f}});
    const Polyline* small[] = {&tiny};
    ASSERT_TRUE(view.frame(small, 40.0f));
    EXPECT_EQ(view.zoom(), kMaxCanvasZoom);
}

TEST(CanvasView, FrameOfNothingUsableShowsTheDefaultView) {
    CanvasView view;
    ASSERT_TRUE(view.setView({50, 50}, 7.0f));
    const Polyline bad = line({{kNaN, 0}, {kInf, 1}, {2e6f, 0}});
    const Polyline* curves[] = {&bad, nullptr};
    EXPECT_FALSE(view.frame(curves));
    EXPECT_EQ(view.zoom(), kDefaultCanvasZoom);
    EXPECT_EQ(view.centre(), glm::vec2(0, 0));
    ASSERT_TRUE(view.setView({50, 50}, 7.0f));
    EXPECT_FALSE(view.frame({}));
    EXPECT_EQ(view.centre(), glm::vec2(0, 0));
}

TEST(CanvasView, FrameSkipsBadPointsButKeepsTheGoodOnes) {
    CanvasView view;
    const Polyline mixed = line({{0, 0}, {kNaN, 5}, {2, 0}, {1, 2}});
    const Polyline* curves[] = {&mixed};
    ASSERT_TRUE(view.frame(curves, 0.0f));
    EXPECT_FLOAT_EQ(view.zoom(), 300.0f);  // 2 x 2 units into 800 x 600
    EXPECT_EQ(view.centre(), glm::vec2(1, 1));
}

// --- Grid

TEST(CanvasGrid, SpacingIsOneTwoOrFiveTimesAPowerOfTen) {
    EXPECT_FLOAT_EQ(gridSpacing(100.0f).spacing, 0.5f);
    EXPECT_EQ(gridSpacing(100.0f).majorEvery, 2);
    EXPECT_FLOAT_EQ(gridSpacing(40.0f).spacing, 1.0f);  // exactly 40 px
    EXPECT_EQ(gridSpacing(40.0f).majorEvery, 10);
    EXPECT_FLOAT_EQ(gridSpacing(39.0f).spacing, 2.0f);
    EXPECT_EQ(gridSpacing(39.0f).majorEvery, 5);
    EXPECT_FLOAT_EQ(gridSpacing(1000.0f).spacing, 0.05f);
    EXPECT_FLOAT_EQ(gridSpacing(kNaN).spacing, gridSpacing(kDefaultCanvasZoom).spacing);
    EXPECT_FLOAT_EQ(gridSpacing(0.0f).spacing, gridSpacing(kDefaultCanvasZoom).spacing);
    EXPECT_FLOAT_EQ(gridSpacing(-3.0f).spacing, gridSpacing(kDefaultCanvasZoom).spacing);
}

TEST(CanvasGrid, LinesStayTwentyToAHundredPixelsApartAtAnyZoom) {
    for (float zoom = kMinCanvasZoom; zoom <= kMaxCanvasZoom; zoom *= 1.07f) {
        const GridSpacing grid = gridSpacing(zoom);
        const float pixels = grid.spacing * zoom;
        EXPECT_GE(pixels, 20.0f) << "zoom " << zoom;
        EXPECT_LE(pixels, 100.0f) << "zoom " << zoom;
        // The major lines are at a power of ten.
        const double major = std::log10(static_cast<double>(grid.spacing) * grid.majorEvery);
        EXPECT_NEAR(major, std::round(major), 1e-5) << "zoom " << zoom;
    }
}

TEST(CanvasGrid, LinesCoverTheViewAtExactMultiples) {
    CanvasView view;  // x -4..4, y -3..3 at 0.5 units
    const GridLines lines = gridLines(view);
    ASSERT_EQ(lines.vertical.size(), 17u);
    ASSERT_EQ(lines.horizontal.size(), 13u);
    EXPECT_EQ(lines.vertical.front().at, -4.0f);
    EXPECT_EQ(lines.vertical.back().at, 4.0f);
    EXPECT_EQ(lines.vertical[8].at, 0.0f);
    EXPECT_TRUE(lines.vertical[8].major);
    EXPECT_EQ(lines.vertical[9].at, 0.5f);
    EXPECT_FALSE(lines.vertical[9].major);
    EXPECT_TRUE(lines.vertical[10].major);
    EXPECT_EQ(lines.horizontal.front().at, -3.0f);
    EXPECT_EQ(lines.horizontal.back().at, 3.0f);

    // Far from the origin the lines are still exact multiples of the spacing.
    ASSERT_TRUE(view.setView({12345.0f, -678.0f}, 1000.0f));
    const GridLines far = gridLines(view);
    ASSERT_FALSE(far.vertical.empty());
    EXPECT_FLOAT_EQ(far.spacing.spacing, 0.05f);
    for (const GridLine& l : far.vertical) {
        // Within a float's precision at 12345 (about 0.001) of a multiple of 0.05.
        const double k = std::round(static_cast<double>(l.at) / 0.05);
        EXPECT_NEAR(static_cast<double>(l.at), k * 0.05, 1e-3);
        EXPECT_EQ(l.major, static_cast<long long>(k) % 2 == 0);
    }
}

TEST(CanvasGrid, StrokeTolerancesAreTwelvePixels) {
    const StrokeEditOptions options = strokeEditOptionsForPixelSize(0.01f);
    EXPECT_FLOAT_EQ(options.snap, 0.12f);
    EXPECT_FLOAT_EQ(options.closeGap, 0.12f);
    const StrokeEditOptions fallback = strokeEditOptionsForPixelSize(kNaN);
    EXPECT_EQ(fallback.snap, StrokeEditOptions{}.snap);
    EXPECT_EQ(strokeEditOptionsForPixelSize(0.0f).closeGap, StrokeEditOptions{}.closeGap);
}

// --- The stroke recorder

TEST(StrokeRecorder, PressMoveReleaseGivesTheSamplesInCanvasUnits) {
    CanvasView view;
    StrokeRecorder recorder;
    EXPECT_FALSE(recorder.active());
    EXPECT_EQ(recorder.press(view, {400, 300}, 1.0), StrokeEvent::Started);
    EXPECT_TRUE(recorder.active());
    EXPECT_FALSE(recorder.moved());
    EXPECT_EQ(recorder.move(view, {450, 300}, 1.1), StrokeEvent::Extended);
    EXPECT_TRUE(recorder.moved());
    EXPECT_EQ(recorder.move(view, {500, 250}, 1.2), StrokeEvent::Extended);
    EXPECT_EQ(recorder.samples().size(), 3u);
    const StrokeEnd end = recorder.release(view, {500, 200}, 1.3);
    EXPECT_EQ(end.event, StrokeEvent::Finished);
    ASSERT_EQ(end.samples.size(), 4u);
    EXPECT_EQ(end.samples[0].position, glm::vec2(0, 0));
    EXPECT_EQ(end.samples[1].position, glm::vec2(0.5f, 0));
    EXPECT_EQ(end.samples[2].position, glm::vec2(1, 0.5f));
    EXPECT_EQ(end.samples[3].position, glm::vec2(1, 1));
    EXPECT_EQ(end.samples[3].time, 1.3);
    EXPECT_FALSE(recorder.active());
    EXPECT_TRUE(recorder.samples().empty());
}

TEST(StrokeRecorder, APressWithoutMovementIsAClick) {
    CanvasView view;
    StrokeRecorder recorder;
    ASSERT_EQ(recorder.press(view, {100, 100}, 0.0), StrokeEvent::Started);
    EXPECT_EQ(recorder.move(view, {101, 102}, 0.1), StrokeEvent::Extended);  // within the slop
    EXPECT_FALSE(recorder.moved());
    const StrokeEnd end = recorder.release(view, {102, 101}, 0.2);
    EXPECT_EQ(end.event, StrokeEvent::Clicked);
    EXPECT_TRUE(end.samples.empty());
    EXPECT_FALSE(recorder.active());
}

TEST(StrokeRecorder, ReleasingFarFromThePressIsAStrokeEvenWithoutMoves) {
    CanvasView view;
    StrokeRecorder recorder;
    ASSERT_EQ(recorder.press(view, {100, 100}, 0.0), StrokeEvent::Started);
    const StrokeEnd end = recorder.release(view, {200, 100}, 0.1);
    EXPECT_EQ(end.event, StrokeEvent::Finished);
    EXPECT_EQ(end.samples.size(), 2u);
}

TEST(StrokeRecorder, CancelDropsTheStroke) {
    CanvasView view;
    StrokeRecorder recorder;
    EXPECT_EQ(recorder.cancel(), StrokeEvent::Ignored) << "nothing to cancel";
    ASSERT_EQ(recorder.press(view, {100, 100}, 0.0), StrokeEvent::Started);
    recorder.move(view, {200, 150}, 0.1);
    EXPECT_EQ(recorder.cancel(), StrokeEvent::Cancelled);
    EXPECT_FALSE(recorder.active());
    EXPECT_TRUE(recorder.samples().empty());
    EXPECT_EQ(recorder.move(view, {250, 150}, 0.2), StrokeEvent::Ignored);
    EXPECT_EQ(recorder.release(view, {300, 150}, 0.3).event, StrokeEvent::Ignored);
}

TEST(StrokeRecorder, IgnoresBadAndRedundantInput) {
    CanvasView view;
    StrokeRecorder recorder;
    EXPECT_EQ(recorder.move(view, {1, 1}, 0.0), StrokeEvent::Ignored) << "idle";
    EXPECT_EQ(recorder.press(view, {kNaN, 1}, 0.0), StrokeEvent::Ignored);
    EXPECT_EQ(recorder.press(view, {1, 1}, std::numeric_limits<double>::infinity()), StrokeEvent::Ignored);
    EXPECT_FALSE(recorder.active());
    ASSERT_EQ(recorder.press(view, {100, 100}, 0.0), StrokeEvent::Started);
    EXPECT_EQ(recorder.press(view, {300, 300}, 0.1), StrokeEvent::Ignored) << "a press while held";
    EXPECT_EQ(recorder.move(view, {kInf, 100}, 0.1), StrokeEvent::Ignored);
    EXPECT_EQ(recorder.move(view, {150, 100}, std::nan("")), StrokeEvent::Ignored);
    EXPECT_EQ(recorder.move(view, {100, 100}, 0.2), StrokeEvent::Ignored) << "no movement";
    EXPECT_EQ(recorder.samples().size(), 1u);
    EXPECT_EQ(recorder.move(view, {150, 100}, 0.3), StrokeEvent::Extended);
    const StrokeEnd end = recorder.release(view, {kNaN, kNaN}, 0.4);  // the last good sample ends it
    EXPECT_EQ(end.event, StrokeEvent::Finished);
    ASSERT_EQ(end.samples.size(), 2u);
    EXPECT_EQ(end.samples[1].position, view.toCanvas({150, 100}));
}

TEST(StrokeRecorder, AZoomInTheMiddleOfAStrokeKeepsTheSamplesWhereTheyWereDrawn) {
    CanvasView view;
    StrokeRecorder recorder;
    ASSERT_EQ(recorder.press(view, {400, 300}, 0.0), StrokeEvent::Started);
    recorder.move(view, {500, 300}, 0.1);
    ASSERT_TRUE(view.zoomAbout({400, 300}, 2.0f));
    recorder.move(view, {500, 300}, 0.2);  // the same pixel is now half a unit from the origin
    const StrokeEnd end = recorder.release(view, {500, 300}, 0.3);
    ASSERT_EQ(end.samples.size(), 3u);
    EXPECT_EQ(end.samples[1].position, glm::vec2(1, 0));
    EXPECT_EQ(end.samples[2].position, glm::vec2(0.5f, 0));
}

// --- Onion skins

Component animatedLathe() {
    Component c = starterLathe("Vase");
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 8;
    const float frames[] = {1.0f, 10.0f, 20.0f};
    for (float frame : frames) {
        Component posed = c;
        posed.lathe.profile = line({{-1, frame / 10.0f}, {0, 1}, {1, frame / 10.0f}});
        if (frame == 10.0f) posed.lathe.yOffset = line({{-1, 0}, {1, 0.5f}});
        Key key;
        key.frame = frame;
        key.inputs = inputsOf(posed);
        EXPECT_TRUE(setKey(c.track, key).ok());
    }
    return c;
}

float profileHeight(const std::optional<Polyline>& curve) {
    return curve ? curve->points.front().y : -1.0f;
}

TEST(OnionSkins, BetweenKeysShowThePreviousAndNextKeysCurves) {
    const Component c = animatedLathe();
    const OnionSkins skins = onionSkins(c, layer(Layer::Profile), 5.0f);
    ASSERT_TRUE(skins.previous.has_value());
    ASSERT_TRUE(skins.next.has_value());
    EXPECT_FLOAT_EQ(profileHeight(skins.previous), 0.1f);
    EXPECT_FLOAT_EQ(profileHeight(skins.next), 1.0f);
    EXPECT_EQ(skins.previousFrame, 1.0f);
    EXPECT_EQ(skins.nextFrame, 10.0f);
    EXPECT_FLOAT_EQ(profileHeight(onionSkins(c, layer(Layer::Profile), 15.5f).previous), 1.0f);
    EXPECT_FLOAT_EQ(profileHeight(onionSkins(c, layer(Layer::Profile), 15.5f).next), 2.0f);
}

TEST(OnionSkins, NoneOnAKey) {
    const Component c = animatedLathe();
    const OnionSkins skins = onionSkins(c, layer(Layer::Profile), 10.0f);
    EXPECT_FALSE(skins.previous.has_value());
    EXPECT_FALSE(skins.next.has_value());
}

TEST(OnionSkins, OutsideTheKeysOnlyTheSideThatHasOne) {
    const Component c = animatedLathe();
    const OnionSkins before = onionSkins(c, layer(Layer::Profile), -3.0f);
    EXPECT_FALSE(before.previous.has_value());
    EXPECT_FLOAT_EQ(profileHeight(before.next), 0.1f);
    EXPECT_EQ(before.nextFrame, 1.0f);
    const OnionSkins after = onionSkins(c, layer(Layer::Profile), 30.0f);
    EXPECT_FLOAT_EQ(profileHeight(after.previous), 2.0f);
    EXPECT_FALSE(after.next.has_value());
}

TEST(OnionSkins, EveryLayerWithACurveAtTheKeysHasSkinsAndTheActiveOneIsMarked) {
    Component c = animatedLathe();  // profiles at every key, a y-offset at 10
    c.track.keys[2].inputs.lathe.along.twist = line({{0, 0}, {1, 90}});
    c.track.keys[2].inputs.lathe.crossSections = {{0.5f, line({{1, 0}, {0, 1}, {-1, 0}}, true)}};
    const std::vector<LayerSkins> skins = allOnionSkins(c, layer(Layer::YOffset), 15.0f);
    std::vector<Layer> layers;
    for (const LayerSkins& s : skins) layers.push_back(s.target.layer);
    EXPECT_EQ(layers,
              (std::vector<Layer>{Layer::Profile, Layer::YOffset, Layer::Twist, Layer::CrossSection}));
    ASSERT_EQ(skins.size(), 4u);
    EXPECT_FALSE(skins[0].active);
    EXPECT_TRUE(skins[1].active);
    EXPECT_TRUE(skins[1].skins.previous.has_value()) << "the key at 10 has the y-offset";
    EXPECT_FALSE(skins[1].skins.next.has_value()) << "the key at 20 has none";
    EXPECT_TRUE(skins[2].skins.next.has_value()) << "the twist at 20, as the canvas draws it";
    EXPECT_EQ(skins[2].skins.next->points.back(), glm::vec2(1.0f, 0.25f));
    EXPECT_EQ(skins[3].target.crossSection, 0u) << "a cross section only a later key has";
    EXPECT_TRUE(allOnionSkins(c, layer(Layer::Profile), 10.0f).empty()) << "on a key: none";
    EXPECT_TRUE(allOnionSkins(starterLathe(), layer(Layer::Profile), 5.0f).empty()) << "static: none";
}

TEST(OnionSkins, AKeyWithoutTheLayersCurveHasNoSkin) {
    const Component c = animatedLathe();  // only the key at 10 has a y-offset
    const OnionSkins skins = onionSkins(c, layer(Layer::YOffset), 5.0f);
    EXPECT_FALSE(skins.previous.has_value());
    ASSERT_TRUE(skins.next.has_value());
    EXPECT_EQ(skins.next->points.back(), glm::vec2(1, 0.5f));
}

TEST(OnionSkins, NoneForStaticComponentsBadFramesEasingAndMissingLayers) {
    const Component c = animatedLathe();
    EXPECT_FALSE(onionSkins(starterLathe(), layer(Layer::Profile), 5.0f).previous.has_value());
    EXPECT_FALSE(onionSkins(c, layer(Layer::Profile), kNaN).next.has_value());
    EXPECT_FALSE(onionSkins(c, layer(Layer::Profile), kInf).previous.has_value());
    EXPECT_FALSE(onionSkins(c, layer(Layer::Easing), 5.0f).previous.has_value());
    EXPECT_FALSE(onionSkins(c, layer(Layer::Bounding), 5.0f).next.has_value());
}

// --- Legend and names

TEST(CanvasLegend, SaysTheLayerAndTheComponent) {
    Component c = starterLathe("Lathe 2");
    EXPECT_EQ(canvasLegend(&c, layer(Layer::Profile)), "Drawing: profile of Lathe 2");
    EXPECT_EQ(canvasHint(&c, layer(Layer::Profile)), "");
    LayerTarget section = layer(Layer::CrossSection);
    section.position = 0.5f;
    EXPECT_EQ(canvasLegend(&c, section), "Drawing: new cross section at 50% of Lathe 2");
    c.lathe.crossSections.push_back(CrossSectionKey{0.3f, line({{0, 0}, {1, 0}, {0, 1}}, true)});
    section.crossSection = 0;
    EXPECT_EQ(canvasLegend(&c, section), "Drawing: cross section 1 of Lathe 2");
    LayerTarget easing = layer(Layer::Easing);
    easing.key = 1;
    EXPECT_EQ(canvasLegend(&c, easing), "Drawing: easing from key 2 of Lathe 2");
    EXPECT_EQ(canvasHint(&c, layer(Layer::Bounding)), "A lathe has no bounding curve: choose another layer");
}

TEST(CanvasLegend, WithNothingSelectedTellsABeginnerWhatToDo) {
    EXPECT_EQ(canvasLegend(nullptr, layer(Layer::Profile)), "Drawing: profile of a new lathe");
    EXPECT_EQ(canvasHint(nullptr, layer(Layer::Profile)), "Draw a profile to make a lathe");
    EXPECT_EQ(canvasLegend(nullptr, layer(Layer::Central)), "Nothing selected");
    EXPECT_EQ(canvasHint(nullptr, layer(Layer::Central)),
              "Select a component, or choose the profile layer to draw a new lathe");
}

TEST(CanvasLegend, UniqueNamesTakeTheFirstFreeNumber) {
    EditorSession session;
    EXPECT_EQ(uniqueComponentName(session.document(), "Lathe"), "Lathe 1");
    ASSERT_TRUE(session.addComponent(starterLathe("Lathe 1")).ok());
    ASSERT_TRUE(session.addComponent(starterLathe("Lathe 3")).ok());
    EXPECT_EQ(uniqueComponentName(session.document(), "Lathe"), "Lathe 2");
}

// --- Committing strokes

// A stroke through `corners`, sampled every `step` canvas units, a millisecond apart.
std::vector<StrokeSample> strokeThrough(const std::vector<glm::vec2>& corners, float step = 0.02f) {
    std::vector<StrokeSample> samples;
    double time = 0.0;
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
        const glm::vec2 a = corners[i];
        const glm::vec2 b = corners[i + 1];
        const int n = std::max(1, static_cast<int>(glm::length(b - a) / step));
        for (int j = 0; j < n; ++j) {
            samples.push_back(
                StrokeSample{a + (b - a) * (static_cast<float>(j) / static_cast<float>(n)), time});
            time += 0.001;
        }
    }
    samples.push_back(StrokeSample{corners.back(), time});
    return samples;
}

std::vector<StrokeSample> circleStroke(glm::vec2 centre, float radius, float turns) {
    std::vector<glm::vec2> points;
    for (int i = 0; i <= 200; ++i) {
        const float angle = 2.0f * std::numbers::pi_v<float> * turns * static_cast<float>(i) / 200.0f;
        points.push_back(centre + radius * glm::vec2(std::cos(angle), std::sin(angle)));
    }
    return strokeThrough(points);
}

constexpr float kUnitsPerPixel = 0.01f;  // the default zoom

TEST(CommitStroke, AProfileOnAnEmptyCanvasMakesALathe) {
    EditorSession session;
    const auto samples = strokeThrough({{-2, 0.1f}, {0, 1}, {2, 0.1f}});
    Result<StrokeCommit> r =
        commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->created);
    const Component* made = session.document().find(r->component);
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(made->kind, ComponentKind::Lathe);
    EXPECT_EQ(made->name, "Lathe 1");
    EXPECT_FALSE(made->lathe.profile.closed);
    EXPECT_EQ(made->lathe.profile.points.front(), glm::vec2(-2, 0.1f));
    EXPECT_EQ(made->lathe.profile.points.back(), glm::vec2(2, 0.1f));
    EXPECT_TRUE(validateComponent(*made).ok());
    EXPECT_EQ(session.undoSteps(), 1u);
    EXPECT_EQ(session.undoLabel(), "Draw lathe");
}

TEST(CommitStroke, ALoopDrawnOnAnEmptyCanvasIsAClosedProfile) {
    EditorSession session;
    ASSERT_TRUE(session.addComponent(starterLathe("Lathe 1")).ok());
    const auto samples = circleStroke({0, 2}, 1.0f, 0.99f);  // ends 6 px apart: within the 12 px gap
    Result<StrokeCommit> r =
        commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Component* made = session.document().find(r->component);
    ASSERT_NE(made, nullptr);
    EXPECT_TRUE(made->lathe.profile.closed);
    EXPECT_EQ(made->name, "Lathe 2");
}

TEST(CommitStroke, AStrokeOverTheHiddenStarterProfileDoesNotOversketchIt) {
    EditorSession session;
    // Starts and ends on starterLathe()'s profile (its first and last points).
    const auto samples = strokeThrough({{-1, 0.05f}, {0, 2}, {1, 0.05f}});
    Result<StrokeCommit> r =
        commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Polyline& profile = session.document().find(r->component)->lathe.profile;
    float highest = 0.0f;
    for (glm::vec2 p : profile.points) highest = std::max(highest, p.y);
    EXPECT_GT(highest, 1.5f) << "the stroke itself is the profile";
    // 5 pixels above the axis: the end also lands on it (CommitStroke.AProfileEndNearTheAxis...).
    EXPECT_EQ(profile.points.front(), glm::vec2(-1, 0.0f));
}

TEST(CommitStroke, AProfileEndNearTheAxisLandsOnItAndClosesTheLatheAtAPole) {
    EditorSession session;
    // 6 and 3 pixels above the axis at the default zoom (kAxisSnapPixels is 8).
    const auto samples = strokeThrough({{-2, 0.06f}, {0, 1}, {2, 0.03f}});
    Result<StrokeCommit> r =
        commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->axis.start && r->axis.end);
    const Component& made = *session.document().find(r->component);
    EXPECT_EQ(made.lathe.profile.points.front(), glm::vec2(-2, 0));
    EXPECT_EQ(made.lathe.profile.points.back(), glm::vec2(2, 0));
    Mesh mesh;
    ASSERT_TRUE(generateComponent(made, mesh).ok());
    EXPECT_TRUE(mesh.topology->poleStart && mesh.topology->poleEnd) << "closed at both ends";
    // Further than 8 pixels: left where it was drawn.
    const auto far = strokeThrough({{-2, 0.09f}, {0, 1}, {2, 0.5f}});
    Result<StrokeCommit> kept =
        commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, far, kUnitsPerPixel);
    ASSERT_TRUE(kept.ok());
    EXPECT_FALSE(kept->axis.start || kept->axis.end);
    EXPECT_EQ(session.document().find(kept->component)->lathe.profile.points.front(), glm::vec2(-2, 0.09f));
    // Only the profile snaps: an offset drawn near its zero line stays as drawn.
    const auto offset = strokeThrough({{-1, 0.02f}, {0, 0.5f}, {1, 0.02f}});
    Result<StrokeCommit> y =
        commitStroke(session, kept->component, layer(Layer::YOffset), 1.0f, offset, kUnitsPerPixel);
    ASSERT_TRUE(y.ok()) << y.error().message;
    EXPECT_FALSE(y->axis.start || y->axis.end);
    EXPECT_EQ(session.document().find(kept->component)->lathe.yOffset.points.front(), glm::vec2(-1, 0.02f));
}

TEST(CommitStroke, WithTheGridModifierEveryPointIsAGridPoint) {
    EditorSession session;
    const auto samples = strokeThrough({{-1.9f, 0.3f}, {-0.1f, 1.2f}, {1.7f, 0.9f}});
    Result<StrokeCommit> r = commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples,
                                          kUnitsPerPixel, StrokeSnap{true, 0.5f});
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->grid);
    const Polyline& profile = session.document().find(r->component)->lathe.profile;
    ASSERT_GE(profile.size(), 2u);
    for (const glm::vec2 p : profile.points) {
        EXPECT_FLOAT_EQ(std::remainder(p.x, 0.5f), 0.0f) << p.x;
        EXPECT_FLOAT_EQ(std::remainder(p.y, 0.5f), 0.0f) << p.y;
    }
    EXPECT_EQ(profile.points.front(), glm::vec2(-2.0f, 0.5f));
    // A stroke within one grid cell is refused, changing nothing.
    const std::size_t steps = session.undoSteps();
    const auto tiny = strokeThrough({{0.1f, 0.1f}, {0.2f, 0.15f}});
    Result<StrokeCommit> refused = commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, tiny,
                                                kUnitsPerPixel, StrokeSnap{true, 1.0f});
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("one grid cell"), std::string::npos) << refused.error().message;
    EXPECT_EQ(session.undoSteps(), steps);
}

TEST(StrokeSnapHint, SaysWhatTheStrokeWillSnapTo) {
    EXPECT_EQ(strokeSnapHint(layer(Layer::Profile), {1.0f, 0.05f}, kUnitsPerPixel, {}),
              "on the axis: this end closes the lathe at a pole");
    EXPECT_EQ(strokeSnapHint(layer(Layer::Profile), {1.0f, 0.5f}, kUnitsPerPixel, {}), "");
    EXPECT_EQ(strokeSnapHint(layer(Layer::YOffset), {1.0f, 0.0f}, kUnitsPerPixel, {}), "");
    EXPECT_EQ(strokeSnapHint(layer(Layer::Bounding), {1.0f, 2.0f}, kUnitsPerPixel, {true, 0.25f}),
              "Ctrl: snapping to the grid (0.25)");
    EXPECT_EQ(strokeSnapHint(layer(Layer::Profile), {1.0f, -0.01f}, kUnitsPerPixel, {true, 0.5f}),
              "Ctrl: snapping to the grid (0.5); on the axis: this end closes the lathe at a pole");
    EXPECT_EQ(strokeSnapHint(layer(Layer::Profile), {1.0f, 0.0f}, kNaN, {}), "");
}

TEST(CommitStroke, WithoutASelectionOnlyTheProfileLayerDraws) {
    EditorSession session;
    const auto samples = strokeThrough({{0, 0}, {1, 1}});
    Result<StrokeCommit> r =
        commitStroke(session, kNoComponent, layer(Layer::YOffset), 1.0f, samples, kUnitsPerPixel);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("nothing is selected"), std::string::npos) << r.error().message;
    EXPECT_EQ(session.document().size(), 0u);
    EXPECT_FALSE(session.canUndo());
}

TEST(CommitStroke, AClickOrBadScaleChangesNothing) {
    EditorSession session;
    const std::vector<StrokeSample> click{StrokeSample{{1, 1}, 0.0}, StrokeSample{{1, 1}, 0.1}};
    EXPECT_FALSE(
        commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, click, kUnitsPerPixel).ok());
    const auto samples = strokeThrough({{0, 0}, {1, 1}});
    EXPECT_FALSE(commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples, kNaN).ok());
    EXPECT_FALSE(commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples, 0.0f).ok());
    EXPECT_FALSE(commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, {}, kUnitsPerPixel).ok());
    EXPECT_EQ(session.document().size(), 0u);
    EXPECT_FALSE(session.canUndo());
}

TEST(CommitStroke, DrawsIntoTheSelectedComponentAsOneUndoStep) {
    EditorSession session;
    Result<ComponentId> id = session.addComponent(starterLathe("Vase"));
    ASSERT_TRUE(id.ok());
    const auto samples = strokeThrough({{-3, 0.5f}, {0, 3}, {3, 0.5f}});
    Result<StrokeCommit> r = commitStroke(session, *id, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->component, *id);
    EXPECT_FALSE(r->created);
    EXPECT_EQ(session.document().size(), 1u);
    EXPECT_EQ(session.document().find(*id)->lathe.profile.points.front(), glm::vec2(-3, 0.5f));
    EXPECT_EQ(session.undoLabel(), "Draw profile");
    EXPECT_EQ(session.undoSteps(), 2u);
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(*id)->lathe.profile, starterLathe().lathe.profile);
}

TEST(CommitStroke, ARefusedStrokeChangesNothing) {
    EditorSession session;
    Result<ComponentId> id = session.addComponent(starterSweep("Fish"));
    ASSERT_TRUE(id.ok());
    const Component before = *session.document().find(*id);
    const auto samples = strokeThrough({{-3, 0.5f}, {3, 0.5f}});
    Result<StrokeCommit> r = commitStroke(session, *id, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("has no profile"), std::string::npos) << r.error().message;
    // A straight stroke encloses no area: not a cross section.
    EXPECT_FALSE(commitStroke(session, *id, layer(Layer::CrossSection), 1.0f, samples, kUnitsPerPixel).ok());
    EXPECT_EQ(session.undoSteps(), 1u);
    EXPECT_EQ(*session.document().find(*id), before);
}

TEST(CommitStroke, AnUndoneSelectionMakesANewLathe) {
    EditorSession session;
    Result<ComponentId> id = session.addComponent(starterLathe("Gone"));
    ASSERT_TRUE(id.ok());
    ASSERT_TRUE(session.undo());
    const auto samples = strokeThrough({{-2, 0.1f}, {0, 1}, {2, 0.1f}});
    Result<StrokeCommit> r = commitStroke(session, *id, layer(Layer::Profile), 1.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->created);
    EXPECT_EQ(session.document().size(), 1u);
}

TEST(CommitStroke, OnAnAnimatedComponentAStrokeKeysTheCurrentFrame) {
    EditorSession session;
    Result<ComponentId> id = session.addComponent(animatedLathe());
    ASSERT_TRUE(id.ok());
    const auto samples = strokeThrough({{-3, 0.5f}, {0, 3}, {3, 0.5f}});
    Result<StrokeCommit> r = commitStroke(session, *id, layer(Layer::Profile), 5.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Track& track = session.document().find(*id)->track;
    ASSERT_EQ(track.keys.size(), 4u);
    EXPECT_EQ(track.keys[1].frame, 5.0f);
    EXPECT_EQ(track.keys[1].inputs.lathe.profile.points.front(), glm::vec2(-3, 0.5f));
    EXPECT_EQ(track.keys[0].inputs.lathe.profile.points.front(), glm::vec2(-1, 0.1f)) << "other keys kept";
    EXPECT_EQ(session.undoSteps(), 2u);
}

TEST(CommitStroke, AnEasingStrokeReachesTheTrack) {
    EditorSession session;
    Result<ComponentId> id = session.addComponent(animatedLathe());
    ASSERT_TRUE(id.ok());
    LayerTarget easing = layer(Layer::Easing);
    easing.key = 0;
    const auto samples = strokeThrough({{0, 0}, {0.5f, 1.2f}, {1, 1}});
    Result<StrokeCommit> r = commitStroke(session, *id, easing, 5.0f, samples, kUnitsPerPixel);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Track& track = session.document().find(*id)->track;
    ASSERT_EQ(track.keys.size(), 3u) << "drawing an easing adds no key";
    EXPECT_EQ(track.keys[0].easing.kind, EasingKind::Drawn);
    EXPECT_EQ(track.keys[0].easing.drawn.points.front(), glm::vec2(0, 0));
    EXPECT_EQ(track.keys[1].easing.kind, EasingKind::Linear);
    EXPECT_EQ(session.undoLabel(), "Draw easing");
}

// --- Cross section anchors

TEST(CrossSectionAnchors, SitOnTheGeneratingCurveAtTheirPosition) {
    Component c = starterLathe();
    c.lathe.profile = line({{0, 1}, {4, 1}});
    const Polyline shape = line({{0, 0}, {1, 0}, {0, 1}}, true);
    c.lathe.crossSections = {CrossSectionKey{0.25f, shape}, CrossSectionKey{1.0f, shape}};
    const std::vector<glm::vec2> anchors = crossSectionAnchors(c);
    ASSERT_EQ(anchors.size(), 2u);
    expectNear(anchors[0], {1, 1});
    expectNear(anchors[1], {4, 1});

    Component sweep = starterSweep();
    sweep.sweep.central = line({{-1, 0}, {1, 0}});
    sweep.sweep.crossSections = {CrossSectionKey{0.5f, shape}};
    ASSERT_EQ(crossSectionAnchors(sweep).size(), 1u);
    expectNear(crossSectionAnchors(sweep)[0], {0, 0});
    sweep.sweep.central = Polyline{};  // the fold of the outline instead
    EXPECT_EQ(crossSectionAnchors(sweep).size(), 1u);
}

TEST(CrossSectionAnchors, EmptyWithoutSectionsOrWithABrokenCurve) {
    Component c = starterLathe();
    EXPECT_TRUE(crossSectionAnchors(c).empty());
    c.lathe.crossSections = {CrossSectionKey{0.5f, line({{0, 0}, {1, 0}, {0, 1}}, true)}};
    c.lathe.profile = line({{kNaN, 0}, {1, 1}});
    EXPECT_TRUE(crossSectionAnchors(c).empty());
}

// --- The scene's scale (issue 17)

TEST(SceneScale, TheViewportsHeightAtItsTargetSetsTheEmptyCanvasAndNewComponents) {
    const SceneScale scene = sceneScale({1, 2, 3}, 10.0f, 90.0f);
    EXPECT_EQ(scene.target, glm::vec3(1, 2, 3));
    EXPECT_NEAR(scene.viewHeight, 20.0f, 1e-4f) << "2 d tan(45 degrees)";
    EXPECT_NEAR(canvasZoomForScene(scene, 400.0f), 20.0f, 1e-4f) << "400 pixels show the 20 units";
    EXPECT_EQ(canvasZoomForScene(SceneScale{}, 400.0f), kDefaultCanvasZoom) << "unknown scale";
    EXPECT_EQ(canvasZoomForScene(scene, kNaN), kDefaultCanvasZoom);
    EXPECT_EQ(sceneScale({0, 0, 0}, kNaN, 40.0f).viewHeight, 0.0f);
    EXPECT_EQ(sceneScale({kNaN, 0, 0}, 5.0f, 40.0f).target, glm::vec3(0.0f));
    // A huge scene zooms out no further than the canvas allows.
    EXPECT_EQ(canvasZoomForScene(sceneScale({}, 1e6f, 90.0f), 400.0f), kMinCanvasZoom);

    // A new lathe in a scene seen from 10 units away is 0.35 of the 20 units across, at the target, with
    // as many rings as the starter has.
    const Component starter = starterLathe();
    const Component placed = placedStarter(starter, scene);
    EXPECT_EQ(placed.transform.translate, glm::vec3(1, 2, 3));
    const float width = placed.lathe.profile.points.back().x - placed.lathe.profile.points.front().x;
    EXPECT_NEAR(width, 0.35f * 20.0f, 1e-3f);
    Mesh a, b;
    ASSERT_TRUE(generateComponent(starter, a).ok());
    ASSERT_TRUE(generateComponent(placed, b).ok());
    EXPECT_EQ(a.vertexCount(), b.vertexCount());
    EXPECT_TRUE(validateComponent(placedStarter(starterSweep(), scene)).ok());
    EXPECT_EQ(placedStarter(starter, SceneScale{}).lathe.profile, starter.lathe.profile) << "unknown scale";
}

TEST(CommitStroke, ALatheDrawnOnAnEmptyCanvasIsPlacedWhereTheViewportLooks) {
    EditorSession session;
    const auto samples = strokeThrough({{-2, 0.5f}, {0, 1}, {2, 0.5f}});
    Result<StrokeCommit> r = commitStroke(session, kNoComponent, layer(Layer::Profile), 1.0f, samples,
                                          kUnitsPerPixel, {}, glm::vec3(4, 0, -2));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(session.document().find(r->component)->transform.translate, glm::vec3(4, 0, -2));
}

}  // namespace
}  // namespace sf::editor
