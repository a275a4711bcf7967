#include <sketchform/render/render_target.hpp>

#include "render/render_fixture.hpp"

#include <gtest/gtest.h>

namespace sf {
namespace {

using RenderTargetTest = testing::RenderTest;

TEST_F(RenderTargetTest, RejectsAnEmptySize) {
    for (RenderTargetInfo info : {RenderTargetInfo{0, 10, 1}, RenderTargetInfo{10, 0, 1}}) {
        Result<RenderTarget> t = RenderTarget::create(context(), info);
        ASSERT_FALSE(t.ok());
        EXPECT_NE(t.error().message.find("at least 1"), std::string::npos) << t.error().message;
    }
}

TEST_F(RenderTargetTest, RejectsASizeBeyondTheDeviceLimit) {
    const std::uint32_t limit = context().device().maxImageDimension2D;
    Result<RenderTarget> t = RenderTarget::create(context(), {limit + 1, 16, 1});
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().message.find(std::to_string(limit)), std::string::npos) << t.error().message;
}

TEST_F(RenderTargetTest, ClampsSamplesToWhatTheDeviceSupports) {
    Result<RenderTarget> t = RenderTarget::create(context(), {8, 8, 64});
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->samples(), 4u);  // lavapipe: 1 or 4
    Result<RenderTarget> single = RenderTarget::create(context(), {8, 8, 1});
    ASSERT_TRUE(single.ok());
    EXPECT_EQ(single->samples(), 1u);
    EXPECT_FALSE(RenderTarget::create(context(), {8, 8, 3}).ok());
    EXPECT_FALSE(RenderTarget::create(context(), {8, 8, 0}).ok());
}

TEST_F(RenderTargetTest, ReadbackBeforeAnyFrameIsAnError) {
    Result<RenderTarget> t = RenderTarget::create(context(), {8, 8, 1});
    ASSERT_TRUE(t.ok());
    Result<RgbaImage> image = t->readback();
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find("nothing has been rendered"), std::string::npos);
}

TEST_F(RenderTargetTest, AcceptsOddAndExtremeAspectSizes) {
    for (RenderTargetInfo info :
         {RenderTargetInfo{1, 1, 4}, RenderTargetInfo{1, 333, 4}, RenderTargetInfo{257, 3, 1}}) {
        Result<RenderTarget> t = RenderTarget::create(context(), info);
        ASSERT_TRUE(t.ok()) << t.error().message;
        EXPECT_EQ(t->width(), info.width);
        EXPECT_EQ(t->height(), info.height);
    }
}

}  // namespace
}  // namespace sf
