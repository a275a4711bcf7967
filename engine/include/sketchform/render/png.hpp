// sketchform/render/png.hpp: PNG encoding and decoding of RgbaImage (libpng's simplified API).
//
// Who may include: render, cli, editor and their tests. libpng stays inside engine/src/render.
//
// Files are 8-bit RGBA, sRGB. writePng writes atomically on its own: the bytes go to a temporary file
// beside `path` (same directory), are flushed (fsync), and the temporary file is renamed over `path`;
// on failure `path` is untouched and the temporary file removed. (render may not use io, DESIGN.md's
// module table, so it does not call io's writeFileAtomically; a caller that wants io's backups can
// write encodePng's bytes itself.)
//
// Errors: an image of zero or more than kMaxPngSide pixels a side, or whose pixels.size() is not
// width * height * 4, is refused; unreadable, truncated or corrupt PNG data is an error naming the
// source and libpng's reason. Any PNG colour type and bit depth reads, converted to 8-bit RGBA.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/render/image.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace sf {

inline constexpr std::uint32_t kMaxPngSide = 1u << 16;

[[nodiscard]] Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image);
[[nodiscard]] Result<RgbaImage> decodePng(std::span<const std::uint8_t> bytes,
                                          std::string_view source = "PNG data");
[[nodiscard]] Result<void> writePng(const std::filesystem::path& path, const RgbaImage& image);
[[nodiscard]] Result<RgbaImage> readPng(const std::filesystem::path& path);

}  // namespace sf
