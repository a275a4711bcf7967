// Golden-image comparison for tests that render (tests/render, tests/gallery), after filament's habit:
// compare with a tolerance, and on a failure write the actual picture and a diff next to the test's
// working directory and print their paths. With SKETCHFORM_UPDATE_GOLDEN=1 the golden file is written
// instead (look at it before committing).
#pragma once

#include <sketchform/render/image.hpp>
#include <sketchform/render/png.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace sf::testing {

struct Difference {
    std::size_t differing = 0;
    int maxChannel = 0;
    RgbaImage diff;
};

inline Difference compare(const RgbaImage& a, const RgbaImage& b, int threshold) {
    Difference d;
    d.diff = {a.width, a.height, std::vector<std::uint8_t>(a.pixels.size())};
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.pixels[i + c] - b.pixels[i + c]));
        d.maxChannel = std::max(d.maxChannel, worst);
        const bool differs = worst > threshold;
        d.differing += differs ? 1 : 0;
        // Diff image: the reference in dim grey, differing pixels in red scaled by how much.
        const auto grey = static_cast<std::uint8_t>(b.pixels[i + 1] / 3);
        d.diff.pixels[i] = differs ? static_cast<std::uint8_t>(std::min(255, 128 + worst)) : grey;
        d.diff.pixels[i + 1] = differs ? 0 : grey;
        d.diff.pixels[i + 2] = differs ? 0 : grey;
        d.diff.pixels[i + 3] = 255;
    }
    return d;
}

// Compares with tests/render/golden/<name>.png: a pixel differs when a channel is off by more than 12
// (lavapipe's rasterisation and LLVM's float code may move an edge or round differently between Mesa
// builds), and at most 0.5% of the pixels may differ.
inline void expectMatchesGolden(const RgbaImage& actual, const std::filesystem::path& directory,
                                const std::string& name) {
    const std::filesystem::path golden = directory / (name + ".png");
    if (const char* update = std::getenv("SKETCHFORM_UPDATE_GOLDEN"); update && std::string(update) == "1") {
        Result<void> w = writePng(golden, actual);
        ASSERT_TRUE(w.ok()) << w.error().message;
        std::cout << "wrote golden image " << golden << "\n";
        return;
    }
    Result<RgbaImage> expected = readPng(golden);
    ASSERT_TRUE(expected.ok()) << expected.error().message
                               << " (run with SKETCHFORM_UPDATE_GOLDEN=1 to create it)";
    ASSERT_EQ(expected->width, actual.width);
    ASSERT_EQ(expected->height, actual.height);
    const Difference d = compare(actual, *expected, 12);
    const std::size_t allowed = actual.pixels.size() / 4 / 200;
    if (d.differing > allowed) {
        const std::filesystem::path dir = std::filesystem::current_path();
        const std::filesystem::path actualPath = dir / (name + ".actual.png");
        const std::filesystem::path diffPath = dir / (name + ".diff.png");
        EXPECT_TRUE(writePng(actualPath, actual).ok());
        EXPECT_TRUE(writePng(diffPath, d.diff).ok());
        ADD_FAILURE() << name << ": " << d.differing << " pixels differ from " << golden << " (allowed "
                      << allowed << ", largest channel difference " << d.maxChannel
                      << ");\n  actual: " << actualPath << "\n  diff:   " << diffPath;
    }
}

}  // namespace sf::testing
