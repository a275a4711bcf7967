// sketchform/render/image.hpp: a CPU image, what render targets read back and PNG files hold.
//
// Who may include: anyone (plain data, no dependencies).
// Layout: rows top to bottom, pixels left to right, 4 bytes per pixel (R, G, B, A), no padding:
// pixels.size() == width * height * 4. Colour bytes are sRGB-encoded, alpha is linear coverage.
#pragma once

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

}  // namespace sf
