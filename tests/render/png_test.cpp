#include <sketchform/render/png.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sf {
namespace {

RgbaImage gradient(std::uint32_t w, std::uint32_t h) {
    RgbaImage image{w, h, std::vector<std::uint8_t>(std::size_t{w} * h * 4)};
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            std::uint8_t* p = image.pixels.data() + (std::size_t{y} * w + x) * 4;
            p[0] = static_cast<std::uint8_t>(x * 7);
            p[1] = static_cast<std::uint8_t>(y * 11);
            p[2] = static_cast<std::uint8_t>(x ^ y);
            p[3] = static_cast<std::uint8_t>(255 - x);
        }
    }
    return image;
}

TEST(Png, RoundTripsThroughAFile) {
    const std::filesystem::path path =
        std::filesystem::path(::testing::TempDir()) / "sketchform_png_test.png";
    const RgbaImage image = gradient(37, 19);
    ASSERT_TRUE(writePng(path, image).ok());
    Result<RgbaImage> read = readPng(path);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->width, 37u);
    EXPECT_EQ(read->height, 19u);
    EXPECT_EQ(read->pixels, image.pixels);
    std::filesystem::remove(path);
}

TEST(Png, RejectsEmptyAndMismatchedImages) {
    EXPECT_FALSE(encodePng(RgbaImage{0, 4, {}}).ok());
    RgbaImage wrong = gradient(4, 4);
    wrong.pixels.pop_back();
    Result<std::vector<std::uint8_t>> r = encodePng(wrong);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("expected 64"), std::string::npos) << r.error().message;
}

TEST(Png, RejectsTruncatedAndCorruptData) {
    Result<std::vector<std::uint8_t>> bytes = encodePng(gradient(16, 16));
    ASSERT_TRUE(bytes.ok());
    // Every cut into the signature, header or image data fails. (A cut inside the final 12-byte IEND
    // chunk still decodes: the pixels are all there, and libpng does not read on to the end.)
    for (std::size_t length = 0; length + 12 < bytes->size(); ++length) {
        std::vector<std::uint8_t> cut(bytes->begin(), bytes->begin() + static_cast<long>(length));
        EXPECT_FALSE(decodePng(cut).ok()) << "length " << length;
    }
    std::vector<std::uint8_t> corrupt = *bytes;
    corrupt[corrupt.size() / 2] ^= 0xFF;
    EXPECT_FALSE(decodePng(corrupt, "corrupt.png").ok());
}

TEST(Png, WriteFailsCleanlyIntoAMissingDirectory) {
    Result<void> r = writePng("/nonexistent-dir/x.png", gradient(2, 2));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("/nonexistent-dir/x.png"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace sf
