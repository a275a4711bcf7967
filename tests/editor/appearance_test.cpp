#include "app/appearance.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <vector>

namespace sf::editor {
namespace {

// The install script installs fonts-dejavu-core, so the real font is there on every machine that builds.
TEST(UiFont, DejaVuSansAtTheScalesOwnPixelSize) {
    const UiFont one = chooseUiFont(1.0f, defaultFontCandidates());
    ASSERT_FALSE(one.path.empty()) << one.note;
    EXPECT_EQ(one.path.filename(), "DejaVuSans.ttf");
    EXPECT_TRUE(std::filesystem::is_regular_file(one.path));
    EXPECT_EQ(one.pixels, 15.0f);
    EXPECT_EQ(one.globalScale, 1.0f) << "rasterised at size, never scaled afterwards";
    EXPECT_EQ(chooseUiFont(2.0f, defaultFontCandidates()).pixels, 30.0f);
    EXPECT_EQ(chooseUiFont(1.5f, defaultFontCandidates()).pixels, 23.0f) << "whole pixels";
    EXPECT_EQ(chooseUiFont(9.0f, defaultFontCandidates()).pixels, 45.0f) << "the scale's limit, 3";
    EXPECT_EQ(chooseUiFont(std::numeric_limits<float>::quiet_NaN(), defaultFontCandidates()).pixels, 15.0f);
}

TEST(UiFont, WithoutTheFontTheBuiltInOneIsScaledAndSaysWhy) {
    const std::vector<std::filesystem::path> missing = {"/nonexistent/DejaVuSans.ttf"};
    const UiFont font = chooseUiFont(2.0f, missing);
    EXPECT_TRUE(font.path.empty());
    EXPECT_EQ(font.globalScale, 2.0f);
    EXPECT_NE(font.note.find("fonts-dejavu-core"), std::string::npos);
    // A folder of that name is not a font.
    const std::vector<std::filesystem::path> folder = {"/usr/share"};
    EXPECT_TRUE(chooseUiFont(1.0f, folder).path.empty());
}

TEST(Theme, DarkAndLightAndNothingElse) {
    Theme t = Theme::Dark;
    EXPECT_TRUE(parseTheme("light", t));
    EXPECT_EQ(t, Theme::Light);
    EXPECT_STREQ(toString(t), "light");
    EXPECT_TRUE(parseTheme("dark", t));
    EXPECT_EQ(t, Theme::Dark);
    EXPECT_FALSE(parseTheme("Solarized", t));
    EXPECT_EQ(t, Theme::Dark) << "unchanged";
}

}  // namespace
}  // namespace sf::editor

namespace sf::editor {
namespace {

TEST(FitText, CutsWholeCharactersAndEndsWithDots) {
    // One unit a byte: "é" (2 bytes) is 2 wide.
    const auto bytes = [](std::string_view t) { return static_cast<float>(t.size()); };
    EXPECT_EQ(fitText("short", 10.0f, bytes), "short");
    EXPECT_EQ(fitText("a longer message", 10.0f, bytes), "a longe...");
    EXPECT_EQ(fitText("caf\xc3\xa9 au lait", 7.0f, bytes), "caf...") << "never half of the e-acute";
    EXPECT_EQ(fitText("caf\xc3\xa9 au lait", 8.0f, bytes), "caf\xc3\xa9...");
    EXPECT_EQ(fitText("anything", 1.0f, bytes), "...");
    EXPECT_EQ(fitText("", 0.0f, bytes), "");
}

}  // namespace
}  // namespace sf::editor
