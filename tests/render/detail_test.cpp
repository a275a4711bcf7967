#include <sketchform/render/detail.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sf {
namespace {

Camera frontCamera() {
    Camera camera;
    camera.distance = 10.0f;
    camera.yawDegrees = 0.0f;
    camera.pitchDegrees = 0.0f;
    return camera;
}

// A cube of side `side` at the camera's target, whose bounding sphere has diameter side * sqrt(3).
Bounds cubeAtTarget(float side) {
    return {glm::vec3(-side / 2), glm::vec3(side / 2), false};
}

TEST(DetailFactor, HalvesPerLevelAndClamps) {
    EXPECT_FLOAT_EQ(detailFactor(0), 1.0f);
    EXPECT_FLOAT_EQ(detailFactor(1), 0.5f);
    EXPECT_FLOAT_EQ(detailFactor(2), 0.25f);
    EXPECT_FLOAT_EQ(detailFactor(3), 0.125f);
    EXPECT_FLOAT_EQ(detailFactor(9), 0.125f);
}

TEST(DetailPressure, RisesAtOnceOnASlowFrameUpToTheMaximum) {
    DetailPressure p;
    p = updatePressure(p, 20.0f);
    EXPECT_EQ(p.level, 1);
    for (int i = 0; i < 10; ++i) p = updatePressure(p, 40.0f);
    EXPECT_EQ(p.level, kMaxPressure);
}

TEST(DetailPressure, FallsOnlyAfterManyCalmFramesInARow) {
    DetailPressure p{2, 0};
    const DetailSettings settings;  // 16 ms budget, calm below 8 ms, 30 frames
    for (std::uint32_t i = 0; i + 1 < settings.relaxFrames; ++i) p = updatePressure(p, 5.0f);
    EXPECT_EQ(p.level, 2);
    p = updatePressure(p, 5.0f);
    EXPECT_EQ(p.level, 1);
    EXPECT_EQ(p.calmFrames, 0u);
}

TEST(DetailPressure, AFrameWithinBudgetButWithoutRoomHoldsAndRestartsTheCalmCount) {
    DetailPressure p{1, 0};
    for (int i = 0; i < 20; ++i) p = updatePressure(p, 5.0f);
    p = updatePressure(p, 12.0f);  // under 16 ms, over 8 ms
    EXPECT_EQ(p.level, 1);
    EXPECT_EQ(p.calmFrames, 0u);
}

TEST(DetailPressure, DoesNotFlickerWhenTheCoarserLevelIsFastAndTheFinerSlow) {
    // A scene that takes 20 ms at level n and 6 ms at level n + 1: the pressure must not alternate
    // frame by frame; it may step down at most once per relaxFrames.
    DetailPressure p;
    int changes = 0;
    std::uint8_t last = 0;
    for (int frame = 0; frame < 300; ++frame) {
        const float ms = p.level == 0 ? 20.0f : 6.0f;
        p = updatePressure(p, ms);
        if (p.level != last) ++changes;
        last = p.level;
    }
    EXPECT_LE(changes, 2 * 300 / 30 + 1);
    EXPECT_GE(changes, 1);
}

TEST(DetailPressure, ABrokenClockCountsAsCalm) {
    DetailPressure p{1, 0};
    for (int i = 0; i < 30; ++i) p = updatePressure(p, std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(p.level, 0);
    EXPECT_EQ(updatePressure({}, -3.0f).level, 0);
}

TEST(ProjectedSize, FollowsDistanceAndViewportHeight) {
    const Camera camera = frontCamera();
    const float near = projectedSize(cubeAtTarget(2.0f), camera, {1280, 720});
    Camera far = camera;
    far.distance = 20.0f;
    EXPECT_NEAR(projectedSize(cubeAtTarget(2.0f), far, {1280, 720}), near / 2, near * 0.01f);
    EXPECT_NEAR(projectedSize(cubeAtTarget(2.0f), camera, {640, 360}), near / 2, near * 0.01f);
    // The sphere of a 2-unit cube (radius sqrt 3) at depth 10 with a 40 degree field of view.
    EXPECT_NEAR(near, 1.7320508f / (10.0f * 0.36397f) * 720.0f, 1.0f);
}

TEST(ProjectedSize, OrthographicMatchesPerspectiveAtTheTarget) {
    Camera camera = frontCamera();
    const float perspective = projectedSize(cubeAtTarget(1.0f), camera, {800, 600});
    camera.projection = ProjectionKind::Orthographic;
    EXPECT_NEAR(projectedSize(cubeAtTarget(1.0f), camera, {800, 600}), perspective, perspective * 0.01f);
}

TEST(ProjectedSize, ASphereAroundTheEyeIsHugeAndEmptyBoundsAreNothing) {
    const Camera camera = frontCamera();
    EXPECT_EQ(projectedSize({{-1, -1, 9}, {1, 1, 11}, false}, camera, {100, 100}), kHugeProjection);
    EXPECT_EQ(projectedSize(Bounds{}, camera, {100, 100}), 0.0f);
}

TEST(SizeLevel, HalvesWithEachHalvingOfTheSizeOnScreen) {
    EXPECT_EQ(sizeLevel(400.0f, kNoSizeLevel), 0);
    EXPECT_EQ(sizeLevel(360.0f, kNoSizeLevel), 0);
    EXPECT_EQ(sizeLevel(200.0f, kNoSizeLevel), 1);
    EXPECT_EQ(sizeLevel(100.0f, kNoSizeLevel), 2);
    EXPECT_EQ(sizeLevel(10.0f, kNoSizeLevel), 3);
    EXPECT_EQ(sizeLevel(std::numeric_limits<float>::quiet_NaN(), kNoSizeLevel), 3);
}

TEST(SizeLevel, KeepsItsLevelNearAThresholdAndChangesPastTheMargin) {
    // The 180-pixel threshold between levels 1 and 2, with hysteresis 1.25: 144..225 keeps either level.
    EXPECT_EQ(sizeLevel(150.0f, 1), 1);
    EXPECT_EQ(sizeLevel(150.0f, 2), 2);
    EXPECT_EQ(sizeLevel(220.0f, 2), 2);
    EXPECT_EQ(sizeLevel(230.0f, 2), 1);
    EXPECT_EQ(sizeLevel(140.0f, 1), 2);
    // A component jittering around the threshold every frame keeps the level it had.
    std::uint8_t level = sizeLevel(181.0f, kNoSizeLevel);
    for (int i = 0; i < 50; ++i) level = sizeLevel(i % 2 ? 175.0f : 185.0f, level);
    EXPECT_EQ(level, 1);
    // Large jumps go straight to the right level.
    EXPECT_EQ(sizeLevel(1000.0f, 3), 0);
    EXPECT_EQ(sizeLevel(5.0f, 0), 3);
}

TEST(ChooseDetail, IsFullWhenStillWhenRenderingToAFileOrWithoutPressure) {
    const Camera camera = frontCamera();
    const Bounds small = cubeAtTarget(0.1f);  // a few pixels: size level 3
    DetailFrame frame;
    frame.pressure.level = 3;
    EXPECT_EQ(chooseDetail(small, camera, {1280, 720}, frame, kNoSizeLevel).level, 3);
    frame.viewStill = true;
    EXPECT_EQ(chooseDetail(small, camera, {1280, 720}, frame, kNoSizeLevel).level, 0);
    frame.viewStill = false;
    frame.finalQuality = true;
    const DetailChoice toFile = chooseDetail(small, camera, {1280, 720}, frame, kNoSizeLevel);
    EXPECT_EQ(toFile.level, 0);
    EXPECT_FLOAT_EQ(toFile.factor(), 1.0f);
    EXPECT_EQ(toFile.sizeLevel, 3);  // still tracked, for the hysteresis
    EXPECT_EQ(chooseDetail(small, camera, {1280, 720}, DetailFrame{}, kNoSizeLevel).level, 0);
}

TEST(ChooseDetail, BigComponentsKeepMoreDetailThanSmallOnesUnderTheSamePressure) {
    const Camera camera = frontCamera();
    DetailFrame frame;
    frame.pressure.level = 1;
    const DetailChoice big = chooseDetail(cubeAtTarget(4.0f), camera, {1280, 720}, frame, kNoSizeLevel);
    const DetailChoice mid = chooseDetail(cubeAtTarget(1.0f), camera, {1280, 720}, frame, kNoSizeLevel);
    const DetailChoice tiny = chooseDetail(cubeAtTarget(0.05f), camera, {1280, 720}, frame, kNoSizeLevel);
    EXPECT_EQ(big.level, 0);
    EXPECT_GT(mid.level, big.level);
    EXPECT_EQ(tiny.level, static_cast<std::uint8_t>(kMaxDetailLevel));
    // More pressure coarsens everyone, down to 1/8.
    frame.pressure.level = kMaxPressure;
    EXPECT_EQ(chooseDetail(cubeAtTarget(4.0f), camera, {1280, 720}, frame, kNoSizeLevel).level,
              static_cast<std::uint8_t>(kMaxDetailLevel));
}

// Screen detail (issue 13): errors of 2^-L model units per level L in both directions, so at p pixels a
// unit the bound of half a pixel allows the L with 2^-L * p <= 0.5.
DetailErrors halvingErrors() {
    DetailErrors e;
    for (int level = 1; level <= kMaxScreenDetailLevel; ++level) {
        e.along[level] = std::ldexp(1.0f, level - kMaxScreenDetailLevel);  // 1/32 .. 1
        e.around[level] = 2.0f * e.along[level];
    }
    return e;
}

TEST(ScreenDetail, ChoosesTheCoarsestLevelWithinHalfAPixelInEachDirection) {
    const DetailErrors e = halvingErrors();
    ScreenDetailSettings plain;  // without hysteresis: coming from full detail it would keep more
    plain.hysteresis = 1.0f;
    // At 16 pixels a unit half a pixel is 1/32 unit: along level 1 (error 1/32), around level 0.
    EXPECT_EQ(chooseScreenDetail(e, 16.0f, {}, plain), (DetailLevel{1, 0}));
    // At 1 pixel a unit the two directions share half a pixel: 1/4 along and 1/4 around (7 levels in
    // all), not 1/2 each.
    EXPECT_EQ(chooseScreenDetail(e, 1.0f, {}, plain), (DetailLevel{4, 3}));
    EXPECT_EQ(chooseScreenDetail(e, 0.1f, {}, plain), (DetailLevel{6, 6}))
        << "tiny: as coarse as the tables go";
    EXPECT_EQ(chooseScreenDetail(e, 1000.0f, {}, plain), (DetailLevel{0, 0})) << "close up: full detail";
    EXPECT_EQ(chooseScreenDetail(e, 0.0f, {}, plain), (DetailLevel{6, 6})) << "nothing on screen";
    EXPECT_EQ(chooseScreenDetail(e, std::numeric_limits<float>::quiet_NaN(), {}, plain), (DetailLevel{}));
    EXPECT_EQ(chooseScreenDetail(e, -1.0f, {}, plain), (DetailLevel{}));
    // A level the component cannot be made at (infinite error) is never chosen.
    DetailErrors short_ = e;
    short_.along[4] = short_.along[5] = short_.along[6] = std::numeric_limits<float>::infinity();
    EXPECT_EQ(chooseScreenDetail(short_, 0.0f, {}, plain).along, 3);
    // A ceiling (a level that failed to generate) is never passed.
    EXPECT_EQ(chooseScreenDetail(e, 0.0f, {}, plain, DetailLevel{2, 1}), (DetailLevel{2, 1}));
    EXPECT_EQ(chooseScreenDetail(e, 0.0f, DetailLevel{5, 5}, plain, DetailLevel{2, 1}), (DetailLevel{2, 1}))
        << "a previous level above the ceiling does not hold";
    EXPECT_EQ(chooseScreenDetail(e, 16.0f, {}), (DetailLevel{0, 0}))
        << "with hysteresis, 1/32 * 16 is not room";
    // The bound holds for every choice.
    for (float ppu = 0.05f; ppu < 5000.0f; ppu *= 1.1f) {
        const DetailLevel level = chooseScreenDetail(e, ppu, {}, plain);
        EXPECT_LE((e.along[level.along] + e.around[level.around]) * ppu, 0.5f)
            << ppu << ": both on one point";
    }
}

TEST(ScreenDetail, GoesFinerAtOnceAndCoarserOnlyWithRoomToSpare) {
    const DetailErrors e = halvingErrors();
    ScreenDetailSettings settings;  // hysteresis 1.5
    // Zooming in from level 3 along: finer at once, so the bound always holds.
    DetailLevel level{3, 3};
    // At 8.5 pixels a unit level 2 (1/16 unit) is 0.53 pixels, too much; level 1 (1/32) is 0.27.
    level = chooseScreenDetail(e, 8.5f, level, settings);
    EXPECT_EQ(level.along, 1);
    // Zooming out just past level 2's threshold (1/16 * p <= 0.5 from p = 8): not yet coarser...
    level = chooseScreenDetail(e, 7.5f, level, settings);
    EXPECT_EQ(level.along, 1) << "within the hysteresis";
    // ...only once 1/16 * p <= 0.5 / 1.5.
    level = chooseScreenDetail(e, 5.0f, level, settings);
    EXPECT_EQ(level.along, 2);
    // Orbiting at one distance (the scale wobbling a little) never changes it.
    for (int step = 0; step < 100; ++step) {
        const float wobble = 5.0f * (1.0f + 0.2f * std::sin(0.3f * static_cast<float>(step)));
        const DetailLevel next = chooseScreenDetail(e, wobble, level, settings);
        EXPECT_EQ(next.along, level.along) << wobble;
        level = next;
    }
}

TEST(ScreenDetail, PixelsPerUnitIsTakenAtTheNearestPointAndScalesWithTheModel) {
    const Camera camera = frontCamera();
    const glm::vec2 viewport(1280.0f, 720.0f);
    const Bounds cube = cubeAtTarget(1.0f);
    const float ppu = pixelsPerUnit(cube, 1.0f, camera, viewport);
    // The sphere's near side is at depth 10 - sqrt(3) / 2; the view is 720 pixels over 2 tan(fov / 2) there.
    const float halfTan = std::tan(camera.fovYDegrees * 3.14159265f / 360.0f);
    EXPECT_NEAR(ppu, 720.0f / (2.0f * (10.0f - std::sqrt(3.0f) / 2.0f) * halfTan), 1e-2f);
    EXPECT_FLOAT_EQ(pixelsPerUnit(cube, 2.0f, camera, viewport), 2.0f * ppu) << "model units twice as large";
    EXPECT_GT(pixelsPerUnit(cube, 1.0f, camera, viewport * 2.0f), 1.99f * ppu) << "a larger view shows more";
    Camera far = camera;
    far.distance = 40.0f;
    EXPECT_LT(pixelsPerUnit(cube, 1.0f, far, viewport), ppu / 3.0f);
    EXPECT_EQ(pixelsPerUnit(cubeAtTarget(30.0f), 1.0f, camera, viewport), kHugeProjection)
        << "around the eye";
    EXPECT_EQ(pixelsPerUnit(Bounds{}, 1.0f, camera, viewport), 0.0f);
    Camera ortho = camera;
    ortho.projection = ProjectionKind::Orthographic;
    EXPECT_NEAR(pixelsPerUnit(cube, 1.0f, ortho, viewport), 720.0f / (2.0f * 10.0f * halfTan), 1e-2f);
}

}  // namespace
}  // namespace sf
