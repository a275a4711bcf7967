// sketchform/render/image.hpp: a CPU image, what render targets read back and PNG files hold.
//
// Who may include: anyone (plain data, no dependencies).
// Layout: rows top to bottom, pixels left to right, 4 bytes per pixel (R, G, B, A), no padding:
// pixels.size() == width * height * 4. Colour bytes are sRGB-encoded, alpha is linear coverage.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sf {

struct RgbaImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels;

    [[nodiscard]] const std::uint8_t* at(std::uint32_t x, std::uint32_t y) const {
        return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
};

// The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to 0..1 first: what an sRGB
// attachment stores for a linear colour (shaders/common.glsl has the shaders' twin).
[[nodiscard]] inline float encodeSrgb(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace sf
