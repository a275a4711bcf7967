// PNG through libpng's simplified API (png_image_*), which handles every colour type on read and does
// its own error recovery (it reports through png_image::message instead of longjmp-ing into our frames).
#include <sketchform/render/png.hpp>

#include <png.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace sf {
namespace {

Result<void> checkImage(const RgbaImage& image) {
    if (image.width == 0 || image.height == 0 || image.width > kMaxPngSide || image.height > kMaxPngSide) {
        return fail("cannot write a PNG of ", image.width, "x", image.height,
                    " pixels (each side must be 1..", kMaxPngSide, ")");
    }
    const std::size_t expected = std::size_t{image.width} * image.height * 4;
    if (image.pixels.size() != expected) {
        return fail("image of ", image.width, "x", image.height, " has ", image.pixels.size(),
                    " bytes of pixels, expected ", expected);
    }
    return {};
}

std::string systemError() {
    return std::strerror(errno);
}

}  // namespace

Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image) {
    if (Result<void> ok = checkImage(image); !ok) return ok.error();
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = image.width;
    png.height = image.height;
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    // The first call measures, the second writes.
    if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.pixels.data(), 0, nullptr)) {
        return fail("PNG encoding failed: ", png.message);
    }
    std::vector<std::uint8_t> bytes(size);
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.pixels.data(), 0, nullptr)) {
        return fail("PNG encoding failed: ", png.message);
    }
    bytes.resize(size);
    return bytes;
}

Result<RgbaImage> decodePng(std::span<const std::uint8_t> bytes, std::string_view source) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
        return fail(source, " is not a readable PNG: ", png.message);
    }
    if (png.width == 0 || png.height == 0 || png.width > kMaxPngSide || png.height > kMaxPngSide) {
        png_image_free(&png);
        return fail(source, ": a PNG of ", png.width, "x", png.height,
                    " pixels is larger than Sketchform reads");
    }
    png.format = PNG_FORMAT_RGBA;
    RgbaImage image;
    image.width = png.width;
    image.height = png.height;
    image.pixels.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
        return fail(source, " is not a readable PNG: ", png.message);
    }
    return image;
}

Result<void> writePng(const std::filesystem::path& path, const RgbaImage& image) {
    Result<std::vector<std::uint8_t>> bytes = encodePng(image);
    if (!bytes) return bytes.error();
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return fail("cannot write ", temporary.string(), ": ", systemError());
    std::size_t written = 0;
    while (written < bytes->size()) {
        const ssize_t n = ::write(fd, bytes->data() + written, bytes->size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string reason = systemError();
            ::close(fd);
            std::remove(temporary.c_str());
            return fail("cannot write ", temporary.string(), ": ", reason);
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string reason = systemError();
        std::remove(temporary.c_str());
        return fail("cannot write ", temporary.string(), ": ", reason);
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::remove(temporary.c_str());
        return fail("cannot rename ", temporary.string(), " to ", path.string(), ": ", error.message());
    }
    return {};
}

Result<RgbaImage> readPng(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("cannot open ", path.string(), ": ", systemError());
    // A PNG of kMaxPngSide^2 pixels compresses to far less than this; the cap keeps a wrong path to a
    // huge file from exhausting memory.
    constexpr std::uintmax_t kMaxBytes = std::uintmax_t{256} << 20;
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error || size > kMaxBytes) return fail(path.string(), " is not a PNG Sketchform reads (too large)");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!in) return fail("cannot read ", path.string(), ": ", systemError());
    return decodePng(bytes, path.string());
}

}  // namespace sf
