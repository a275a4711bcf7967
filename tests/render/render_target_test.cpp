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

void uploadAndReadBack(Context& context, PixelOrder order) {
    Result<RenderTarget> t = RenderTarget::create(context, {5, 3, 4, order});
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->order(), order);
    RgbaImage picture;
    picture.width = 5;
    picture.height = 3;
    for (std::uint32_t i = 0; i < 5 * 3 * 4; ++i)
        picture.pixels.push_back(static_cast<std::uint8_t>(i * 13 + 1));
    ASSERT_TRUE(t->upload(picture).ok());
    Result<RgbaImage> back = t->readback();
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->pixels, picture.pixels) << "sRGB bytes in, the same bytes out";
    // Again over what is there (a rendered target's resting layout).
    for (std::uint8_t& b : picture.pixels) b = static_cast<std::uint8_t>(255 - b);
    ASSERT_TRUE(t->upload(picture).ok());
    back = t->readback();
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->pixels, picture.pixels);

    RgbaImage wrong = picture;
    wrong.width = 4;
    const Result<void> refused = t->upload(wrong);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("5 x 3 render target"), std::string::npos)
        << refused.error().message;
    wrong = picture;
    wrong.pixels.pop_back();
    EXPECT_FALSE(t->upload(wrong).ok());
    back = t->readback();
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->pixels, picture.pixels) << "a refused upload changes nothing";
}

// In both pixel orders: a Bgra target swaps the bytes on the way in and back out, so RGBA comes back.
TEST_F(RenderTargetTest, AnUploadedPictureReadsBackByteForByteAndCanBeReplaced) {
    for (const PixelOrder order : {PixelOrder::Rgba, PixelOrder::Bgra}) {
        SCOPED_TRACE(order == PixelOrder::Rgba ? "RGBA" : "BGRA");
        uploadAndReadBack(context(), order);
    }
}

}  // namespace
}  // namespace sf
