#include "app/transform_tool.hpp"
#include "app/history.hpp"
#include "app/layers.hpp"

#include <gtest/gtest.h>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/vec4.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace sf::editor {
namespace {

// Looking down -z from the front: screen right is +x, screen up is +y; 0.01 world units a pixel.
ViewBasis front() {
    ViewBasis view;
    view.pivot = {400, 300};
    return view;
}

std::vector<TransformTool::Item> one(Transform t = {}) {
    return {TransformTool::Item{7, t, glm::mat3(1.0f)}};
}

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(TransformTool, GrabFollowsTheMouseInTheViewPlane) {
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Grab, one(), {100, 100}, front()));
    EXPECT_STREQ(tool.label(), "Grab");
    EXPECT_EQ(tool.mouseMove({150, 80}), ToolEvent::Updated);
    expectNear(tool.transforms()[0].translate, {0.5f, 0.2f, 0.0f});  // screen y grows downwards
    EXPECT_EQ(tool.key(Key::Enter), ToolEvent::Confirmed);
    EXPECT_FALSE(tool.running());
    expectNear(tool.transforms()[0].translate, {0.5f, 0.2f, 0.0f});  // confirm keeps the move
}

TEST(TransformTool, AxisLockKeepsOnlyThatAxisAndPressingAgainFreesIt) {
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Grab, one(), {0, 0}, front()));
    tool.mouseMove({100, -100});
    EXPECT_EQ(tool.key(Key::X), ToolEvent::Updated);
    EXPECT_EQ(tool.axis(), AxisLock::X);
    EXPECT_STREQ(tool.label(), "Grab X");
    expectNear(tool.transforms()[0].translate, {1.0f, 0.0f, 0.0f});
    tool.key(Key::Y);
    expectNear(tool.transforms()[0].translate, {0.0f, 1.0f, 0.0f});
    tool.key(Key::Y);
    EXPECT_EQ(tool.axis(), AxisLock::Free);
    expectNear(tool.transforms()[0].translate, {1.0f, 1.0f, 0.0f});
}

TEST(TransformTool, AnAxisPointingAtTheViewerMovesAFiniteAmount) {
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Grab, one(), {0, 0}, front()));
    tool.key(Key::Z);
    tool.mouseMove({300, 0});
    const glm::vec3 t = tool.transforms()[0].translate;
    EXPECT_TRUE(std::isfinite(t.z));
    EXPECT_EQ(t.x, 0.0f);
    EXPECT_EQ(t.y, 0.0f);
}

TEST(TransformTool, GrabOfAChildMovesItInItsParentsSpace) {
    TransformTool tool;
    // The parent is scaled by 2: a world move of 1 is 0.5 in its space.
    std::vector<TransformTool::Item> items{{7, Transform{}, glm::mat3(0.5f)}};
    ASSERT_TRUE(tool.start(TransformMode::Grab, items, {0, 0}, front()));
    tool.mouseMove({100, 0});
    expectNear(tool.transforms()[0].translate, {0.5f, 0.0f, 0.0f});
}

TEST(TransformTool, EscapeAndRightClickCancelRestoringTheOriginals) {
    Transform original;
    original.translate = {1, 2, 3};
    original.scale = {2, 2, 2};
    for (int how = 0; how < 2; ++how) {
        TransformTool tool;
        ASSERT_TRUE(tool.start(TransformMode::Scale, one(original), {500, 300}, front()));
        tool.mouseMove({600, 300});
        EXPECT_NE(tool.transforms()[0], original);
        const ToolEvent e = how == 0 ? tool.key(Key::Escape) : tool.click(MouseButton::Right);
        EXPECT_EQ(e, ToolEvent::Cancelled);
        EXPECT_EQ(tool.transforms()[0], original);
        EXPECT_EQ(tool.mouseMove({700, 300}), ToolEvent::Ignored) << "stopped";
    }
}

TEST(TransformTool, LeftClickConfirmsAndOtherInputIsIgnored) {
    TransformTool tool;
    EXPECT_EQ(tool.key(Key::X), ToolEvent::Ignored) << "not running";
    ASSERT_TRUE(tool.start(TransformMode::Grab, one(), {0, 0}, front()));
    EXPECT_FALSE(tool.start(TransformMode::Grab, one(), {0, 0}, front())) << "already running";
    EXPECT_EQ(tool.key(Key::Q), ToolEvent::Ignored);
    EXPECT_EQ(tool.click(MouseButton::Middle), ToolEvent::Ignored);
    EXPECT_EQ(tool.click(MouseButton::Left), ToolEvent::Confirmed);
}

TEST(TransformTool, ScaleIsTheRatioOfDistancesToThePivot) {
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Scale, one(), {500, 300}, front()));  // 100 px right of the pivot
    tool.mouseMove({600, 300});
    expectNear(tool.transforms()[0].scale, {2, 2, 2});
    tool.key(Key::Y);
    expectNear(tool.transforms()[0].scale, {1, 2, 1});
    tool.mouseMove({400, 300});  // onto the pivot: the smallest factor, never zero
    EXPECT_GT(tool.transforms()[0].scale.y, 0.0f);
    EXPECT_TRUE(validateComponent([&] {
                    Component c = starterLathe();
                    c.transform = tool.transforms()[0];
                    return c;
                }())
                    .ok());
}

TEST(TransformTool, RotateTurnsAboutTheViewAxisCounterClockwiseOnScreen) {
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Rotate, one(), {500, 300}, front()));  // right of the pivot
    tool.mouseMove({400, 200});  // above the pivot: a quarter turn counter-clockwise
    expectNear(tool.transforms()[0].rotateDegrees, {0, 0, 90}, 1e-3f);
    tool.key(Key::X);
    // The x axis is perpendicular to the view: the turn is about +x.
    expectNear(tool.transforms()[0].rotateDegrees, {90, 0, 0}, 1e-3f);
}

TEST(TransformTool, RotateComposesWithAnExistingRotation) {
    Transform start;
    start.rotateDegrees = {30, 0, 0};
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Rotate, one(start), {500, 300}, front()));
    tool.mouseMove({400, 200});
    const glm::mat4 expected =
        glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) * start.matrix();
    const glm::mat4 actual = tool.transforms()[0].matrix();
    for (int c = 0; c < 3; ++c) expectNear(glm::vec3(actual[c]), glm::vec3(expected[c]), 1e-4f);
}

TEST(TransformTool, RefusesNonFiniteInput) {
    TransformTool tool;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(tool.start(TransformMode::Grab, {}, {0, 0}, front())) << "nothing selected";
    EXPECT_FALSE(tool.start(TransformMode::Grab, one(), {nan, 0}, front()));
    ViewBasis bad = front();
    bad.worldPerPixel = 0.0f;
    EXPECT_FALSE(tool.start(TransformMode::Grab, one(), {0, 0}, bad));
    ASSERT_TRUE(tool.start(TransformMode::Grab, one(), {0, 0}, front()));
    tool.mouseMove({10, 0});
    EXPECT_EQ(tool.mouseMove({nan, nan}), ToolEvent::Ignored);
    expectNear(tool.transforms()[0].translate, {0.1f, 0, 0});
}

TEST(TransformTool, EulerAnglesRoundTripThroughTheTransformMatrix) {
    std::mt19937 random(5);
    std::uniform_real_distribution<float> angle(-179.0f, 179.0f);
    for (int i = 0; i < 200; ++i) {
        Transform t;
        t.rotateDegrees = {angle(random), angle(random) * 0.5f, angle(random)};
        Transform back;
        back.rotateDegrees = eulerDegreesOf(glm::mat3(t.matrix()));
        const glm::mat4 a = t.matrix();
        const glm::mat4 b = back.matrix();
        for (int c = 0; c < 3; ++c) expectNear(glm::vec3(a[c]), glm::vec3(b[c]), 1e-4f);
    }
    Transform gimbal;
    gimbal.rotateDegrees = {20, 90, 10};
    Transform back;
    back.rotateDegrees = eulerDegreesOf(glm::mat3(gimbal.matrix()));
    for (int c = 0; c < 3; ++c) expectNear(glm::vec3(back.matrix()[c]), glm::vec3(gimbal.matrix()[c]), 1e-3f);
}

TEST(TransformTool, AGrabThroughTheSessionIsOneUndoStepAndCancelLeavesNoStep) {
    EditorSession session;
    const ComponentId id = *session.addComponent(starterLathe());
    TransformTool tool;
    ASSERT_TRUE(tool.start(TransformMode::Grab,
                           {{id, session.document().find(id)->transform, glm::mat3(1.0f)}}, {0, 0}, front()));
    ASSERT_TRUE(session.begin(tool.label()).ok());
    for (int x = 10; x <= 100; x += 10) {
        tool.mouseMove({static_cast<float>(x), 0});
        Component c = *session.document().find(id);
        c.transform = tool.transforms()[0];
        ASSERT_TRUE(session.updateComponent(id, c).ok());
    }
    ASSERT_EQ(tool.key(Key::Enter), ToolEvent::Confirmed);
    EXPECT_TRUE(session.commit());
    EXPECT_EQ(session.undoLabel(), "Grab");
    EXPECT_NEAR(session.document().find(id)->transform.translate.x, 1.0f, 1e-5f);
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.document().find(id)->transform.translate.x, 0.0f);
}

}  // namespace
}  // namespace sf::editor

namespace sf::editor {
namespace {

glm::vec3 upOf(const Transform& t) {
    return glm::mat3(t.matrix()) * glm::vec3(0.0f, 1.0f, 0.0f);
}

TEST(PlaceOnSurface, PutsTheOriginAtTheHitAndUpAlongTheNormal) {
    Transform current;
    current.scale = glm::vec3(2.0f);
    const Transform flat = placeOnSurface(glm::mat4(1.0f), {1.0f, 2.0f, 3.0f}, {0.0f, 1.0f, 0.0f}, current);
    EXPECT_NEAR(glm::distance(flat.translate, glm::vec3(1.0f, 2.0f, 3.0f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(flat.rotateDegrees), 0.0f, 1e-4f);
    EXPECT_EQ(flat.scale, glm::vec3(2.0f)) << "the scale stays";

    for (const glm::vec3 n :
         {glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, -1, 0), glm::vec3(1, 1, 1)}) {
        const Transform t = placeOnSurface(glm::mat4(1.0f), {0.0f, 0.0f, 0.0f}, n, {});
        const glm::vec3 up = upOf(t);
        EXPECT_NEAR(glm::distance(up, glm::normalize(n)), 0.0f, 1e-4f) << n.x << " " << n.y << " " << n.z;
    }
}

TEST(PlaceOnSurface, WorksInTheFrameOfTheComponentItLandsOn) {
    // The target is moved, turned a quarter about z and scaled: the hit and its normal are world space.
    Transform target;
    target.translate = {5.0f, 0.0f, 0.0f};
    target.rotateDegrees = {0.0f, 0.0f, 90.0f};
    target.scale = {2.0f, 2.0f, 2.0f};
    const glm::mat4 world = target.matrix();
    const glm::vec3 hit(5.0f, 4.0f, 0.0f);     // local (2, 0, 0) after the turn and scale
    const glm::vec3 normal(0.0f, 1.0f, 0.0f);  // the local +x side, turned onto world +y
    const Transform placed = placeOnSurface(world, hit, normal, {});
    EXPECT_NEAR(glm::distance(placed.translate, glm::vec3(2.0f, 0.0f, 0.0f)), 0.0f, 1e-5f);
    // Child of the target: its world up is the target's world matrix applied to its own up.
    const glm::vec3 worldUp = glm::normalize(glm::mat3(world) * upOf(placed));
    EXPECT_NEAR(glm::distance(worldUp, normal), 0.0f, 1e-4f);
    const glm::vec3 worldOrigin(world * glm::vec4(placed.translate, 1.0f));
    EXPECT_NEAR(glm::distance(worldOrigin, hit), 0.0f, 1e-5f);
}

TEST(PlaceOnSurface, BadInputChangesNothingOrFallsBackToUp) {
    Transform current;
    current.translate = {1.0f, 1.0f, 1.0f};
    const Transform singular =
        placeOnSurface(glm::mat4(0.0f), {1.0f, 2.0f, 3.0f}, {0.0f, 1.0f, 0.0f}, current);
    EXPECT_EQ(singular, current);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Transform noNormal =
        placeOnSurface(glm::mat4(1.0f), {1.0f, 2.0f, 3.0f}, {nan, 0.0f, 0.0f}, current);
    EXPECT_NEAR(glm::length(noNormal.rotateDegrees), 0.0f, 1e-4f);
    const Transform zero = placeOnSurface(glm::mat4(1.0f), {1.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, current);
    EXPECT_NEAR(glm::length(zero.rotateDegrees), 0.0f, 1e-4f);
}

}  // namespace
}  // namespace sf::editor
