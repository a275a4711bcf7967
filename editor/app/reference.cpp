#include "app/reference.hpp"

#include <sketchform/io/atomic_file.hpp>

#include <stb_image.h>
#include <stb_image_resize.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace sf::editor {
namespace {

bool finite(glm::vec2 v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}

glm::vec2 clampCentre(glm::vec2 c) {
    return glm::clamp(c, glm::vec2(-kMaxReferenceExtent), glm::vec2(kMaxReferenceExtent));
}

glm::vec2 rotate(glm::vec2 v, float degrees) {
    const float r = glm::radians(degrees);
    const float c = std::cos(r);
    const float s = std::sin(r);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

float usableAspect(float aspect) {
    return std::isfinite(aspect) && aspect > 0.0f ? aspect : 1.0f;
}

// -180..180, so a long drag of turns does not walk towards the rotation limit.
float wrapDegrees(float degrees) {
    float d = std::fmod(degrees, 360.0f);
    if (d > 180.0f) d -= 360.0f;
    if (d < -180.0f) d += 360.0f;
    return d;
}

std::string number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
    return text;
}

Result<std::string> readPicture(const std::filesystem::path& path) {
    return readFile(path, kMaxReferenceFileBytes);  // "cannot open PATH: why", "PATH is larger than..."
}

std::span<const std::uint8_t> asBytes(const std::string& text) {
    return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

}  // namespace

ReferenceView referenceViewFor(const Component* shown) {
    return shown && shown->kind == ComponentKind::Sweep ? ReferenceView::Sweep : ReferenceView::Lathe;
}

Result<ReferencePixels> decodeReferencePixels(std::span<const std::uint8_t> bytes, std::string_view source,
                                              int maxSide) {
    maxSide = std::clamp(maxSide, 1, kMaxReferenceSide);
    if (bytes.empty()) return fail(source, " is empty, not a picture");
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return fail(source, " is too large to be a picture");
    }
    const int length = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    // The header first: a huge picture is refused before a byte of it is decoded.
    if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
        return fail(source, " is not a picture Sketchform can read (PNG or JPEG): ", stbi_failure_reason());
    }
    if (width < 1 || height < 1) return fail(source, " has no pixels");
    if (width > kMaxReferenceSide || height > kMaxReferenceSide) {
        return fail(source, " is ", width, " x ", height, " pixels; a reference image may be at most ",
                    kMaxReferenceSide, " pixels on each side");
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> decoded(
        stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4), stbi_image_free);
    if (!decoded) return fail(source, " could not be decoded: ", stbi_failure_reason());

    ReferencePixels out;
    out.sourceWidth = width;
    out.sourceHeight = height;
    const int longer = std::max(width, height);
    if (longer <= maxSide) {
        out.width = width;
        out.height = height;
        const std::size_t size = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
        out.rgba.assign(decoded.get(), decoded.get() + size);
        return out;
    }
    const double scale = static_cast<double>(maxSide) / static_cast<double>(longer);
    out.width = std::max(1, static_cast<int>(std::lround(width * scale)));
    out.height = std::max(1, static_cast<int>(std::lround(height * scale)));
    out.rgba.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4);
    // In linear light (the picture is sRGB), alpha in channel 3: thin pencil lines keep their weight.
    if (!stbir_resize_uint8_srgb(decoded.get(), width, height, 0, out.rgba.data(), out.width, out.height, 0,
                                 4, 3, 0)) {
        return fail(source, " could not be scaled down (out of memory)");
    }
    return out;
}

Result<ReferencePixels> loadReferencePixels(const std::filesystem::path& path, int maxSide) {
    Result<std::string> bytes = readPicture(path);
    if (!bytes) return bytes.error();
    return decodeReferencePixels(asBytes(*bytes), path.string(), maxSide);
}

Result<ReferenceSize> referenceSize(const std::filesystem::path& path) {
    Result<std::string> bytes = readPicture(path);
    if (!bytes) return bytes.error();
    ReferenceSize size;
    int channels = 0;
    const std::span<const std::uint8_t> data = asBytes(*bytes);
    if (data.empty() || data.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        !stbi_info_from_memory(data.data(), static_cast<int>(data.size()), &size.width, &size.height,
                               &channels)) {
        return fail(path.string(), " is not a picture Sketchform can read (PNG or JPEG)");
    }
    return size;
}

namespace {

// sRGB bytes to linear light, and back (a table of 4096 steps: finer than a byte's steps near black).
const std::array<float, 256>& srgbToLinear() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            t[static_cast<std::size_t>(i)] =
                static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    return table;
}

constexpr int kEncodeSteps = 4096;
const std::array<std::uint8_t, kEncodeSteps + 1>& linearToSrgb() {
    static const std::array<std::uint8_t, kEncodeSteps + 1> table = [] {
        std::array<std::uint8_t, kEncodeSteps + 1> t{};
        for (int i = 0; i <= kEncodeSteps; ++i) {
            const double l = static_cast<double>(i) / kEncodeSteps;
            const double c = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
            t[static_cast<std::size_t>(i)] =
                static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
        }
        return t;
    }();
    return table;
}

std::uint8_t encode(float linear) {
    const int step = static_cast<int>(linear * static_cast<float>(kEncodeSteps) + 0.5f);
    return linearToSrgb()[static_cast<std::size_t>(std::clamp(step, 0, kEncodeSteps))];
}

}  // namespace

ReferencePixels composeReferenceLayer(const ReferencePixels& picture, const ReferenceImage& image,
                                      const CanvasView& view, int width, int height, float pixelScale,
                                      const std::array<float, 3>& background) {
    ReferencePixels out;
    if (width <= 0 || height <= 0) return out;
    out.width = width;
    out.height = height;
    out.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    const std::array<std::uint8_t, 4> plain{encode(background[0]), encode(background[1]),
                                            encode(background[2]), 255};
    for (std::size_t i = 0; i < out.rgba.size(); i += 4) std::copy(plain.begin(), plain.end(), &out.rgba[i]);
    const bool usable = !image.empty() && image.visible && image.opacity > 0.0f && picture.width > 0 &&
                        picture.height > 0 &&
                        picture.rgba.size() == static_cast<std::size_t>(picture.width) * picture.height * 4 &&
                        std::isfinite(pixelScale) && pixelScale > 0.0f;
    if (!usable) return out;

    // Framebuffer pixel -> picture texel is affine: texel = origin + px * stepX + py * stepY.
    const float aspect = picture.aspect();
    const float pictureWidth = image.height * aspect;
    const auto toTexel = [&](float px, float py) {
        const glm::vec2 canvas = view.toCanvas({px / pixelScale, py / pixelScale});
        const glm::vec2 local = rotate(canvas - image.centre, -image.rotation);
        const float u = local.x / pictureWidth + 0.5f;
        const float v = 0.5f - local.y / image.height;
        return glm::vec2(u * static_cast<float>(picture.width) - 0.5f,
                         v * static_cast<float>(picture.height) - 0.5f);
    };
    const glm::vec2 origin = toTexel(0.5f, 0.5f);
    const glm::vec2 stepX = toTexel(1.5f, 0.5f) - origin;
    const glm::vec2 stepY = toTexel(0.5f, 1.5f) - origin;
    if (!finite(origin) || !finite(stepX) || !finite(stepY)) return out;

    const std::array<float, 256>& decode = srgbToLinear();
    const std::array<std::uint8_t, kEncodeSteps + 1>& encodeTable = linearToSrgb();
    const float opacity = std::clamp(image.opacity, 0.0f, 1.0f) / 255.0f;  // times the alpha byte
    const int w = picture.width, h = picture.height;
    const float maxX = static_cast<float>(w) - 0.5f, maxY = static_cast<float>(h) - 0.5f;
    const std::uint8_t* texels = picture.rgba.data();
    const auto rowOf = [&](int y) {
        return texels + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 4;
    };
    const std::array<float, 3> backgroundSteps{background[0] * kEncodeSteps, background[1] * kEncodeSteps,
                                               background[2] * kEncodeSteps};
    // Rows are independent: bands of them on the worker pool (the editor's 2 cores halve the time).
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 32), [&](const tbb::blocked_range<int>& rows) {
        for (int py = rows.begin(); py < rows.end(); ++py) {
            const glm::vec2 start = origin + stepY * static_cast<float>(py);
            // The run of this row inside the picture: where -0.5 <= t < size - 0.5 on both axes (t is affine
            // in px), widened by a pixel each way and checked exactly below.
            float lo = 0.0f, hi = static_cast<float>(width);
            for (int axis = 0; axis < 2; ++axis) {
                const float t0 = start[axis], dt = stepX[axis];
                const float limit = axis == 0 ? maxX : maxY;
                if (std::abs(dt) < 1e-12f) {
                    if (!(t0 >= -0.5f && t0 < limit)) hi = -1.0f;
                    continue;
                }
                float a = (-0.5f - t0) / dt, b = (limit - t0) / dt;
                if (a > b) std::swap(a, b);
                lo = std::max(lo, a);
                hi = std::min(hi, b);
            }
            if (!(hi >= lo)) continue;
            const int first = std::max(0, static_cast<int>(std::floor(lo)) - 1);
            const int last = std::min(width - 1, static_cast<int>(std::ceil(hi)) + 1);
            std::uint8_t* row = &out.rgba[(static_cast<std::size_t>(py) * static_cast<std::size_t>(width) +
                                           static_cast<std::size_t>(first)) *
                                          4];
            glm::vec2 t = start + stepX * static_cast<float>(first);
            for (int px = first; px <= last; ++px, t += stepX, row += 4) {
                if (!(t.x >= -0.5f && t.y >= -0.5f && t.x < maxX && t.y < maxY)) continue;
                const float fx = std::floor(t.x), fy = std::floor(t.y);
                const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
                const float ax = t.x - fx, ay = t.y - fy;
                // Neighbours clamped at the edges (the outer half texel repeats the edge).
                const std::size_t left = static_cast<std::size_t>(std::max(x0, 0)) * 4;
                const std::size_t right = static_cast<std::size_t>(std::min(x0 + 1, w - 1)) * 4;
                const std::uint8_t* top = rowOf(std::max(y0, 0));
                const std::uint8_t* bottom = rowOf(std::min(y0 + 1, h - 1));
                const std::uint8_t* c00 = top + left;
                const std::uint8_t* c10 = top + right;
                const std::uint8_t* c01 = bottom + left;
                const std::uint8_t* c11 = bottom + right;
                const float w00 = (1.0f - ax) * (1.0f - ay), w10 = ax * (1.0f - ay), w01 = (1.0f - ax) * ay,
                            w11 = ax * ay;
                const float alpha = opacity * (w00 * c00[3] + w10 * c10[3] + w01 * c01[3] + w11 * c11[3]);
                const float keep = (1.0f - alpha);
                for (int c = 0; c < 3; ++c) {
                    const float colour = w00 * decode[c00[c]] + w10 * decode[c10[c]] + w01 * decode[c01[c]] +
                                         w11 * decode[c11[c]];
                    const int step =
                        static_cast<int>(alpha * colour * kEncodeSteps +
                                         keep * backgroundSteps[static_cast<std::size_t>(c)] + 0.5f);
                    row[c] = encodeTable[static_cast<std::size_t>(std::clamp(step, 0, kEncodeSteps))];
                }
            }
        }
    });
    return out;
}

std::array<glm::vec2, 4> referenceCorners(const ReferenceImage& image, float aspect) {
    const float halfH = 0.5f * image.height;
    const float halfW = halfH * usableAspect(aspect);
    const std::array<glm::vec2, 4> local{glm::vec2(-halfW, halfH), glm::vec2(halfW, halfH),
                                         glm::vec2(halfW, -halfH), glm::vec2(-halfW, -halfH)};
    std::array<glm::vec2, 4> out{};
    for (std::size_t i = 0; i < 4; ++i) out[i] = image.centre + rotate(local[i], image.rotation);
    return out;
}

Polyline referenceOutline(const ReferenceImage& image, float aspect) {
    const std::array<glm::vec2, 4> corners = referenceCorners(image, aspect);
    Polyline outline;
    outline.points.assign(corners.begin(), corners.end());
    outline.closed = true;
    return outline;
}

bool referenceContains(const ReferenceImage& image, float aspect, glm::vec2 point) {
    if (!finite(point)) return false;
    const glm::vec2 local = rotate(point - image.centre, -image.rotation);
    const float halfH = 0.5f * image.height;
    const float halfW = halfH * usableAspect(aspect);
    return std::abs(local.x) <= halfW && std::abs(local.y) <= halfH;
}

ReferenceImage placedReference(std::filesystem::path path, glm::vec2 canvasCentre, float visibleHeight) {
    ReferenceImage image;
    image.path = std::move(path);
    image.centre = finite(canvasCentre) ? clampCentre(canvasCentre) : glm::vec2(0.0f);
    if (std::isfinite(visibleHeight) && visibleHeight > 0.0f) {
        image.height =
            std::clamp(kNewReferenceFraction * visibleHeight, kMinReferenceHeight, kMaxReferenceExtent);
    }
    image.opacity = kNewReferenceOpacity;
    return image;
}

ReferenceImage movedReference(ReferenceImage image, glm::vec2 deltaCanvas) {
    if (!finite(deltaCanvas)) return image;
    image.centre = clampCentre(image.centre + deltaCanvas);
    return image;
}

ReferenceImage scaledReference(ReferenceImage image, glm::vec2 about, float factor) {
    if (!finite(about) || !std::isfinite(factor) || factor <= 0.0f) return image;
    const float height = std::clamp(image.height * factor, kMinReferenceHeight, kMaxReferenceExtent);
    const float applied = height / image.height;  // after the clamp: the point stays put exactly so
    image.centre = clampCentre(about + (image.centre - about) * applied);
    image.height = height;
    return image;
}

ReferenceImage rotatedReference(ReferenceImage image, glm::vec2 about, float degrees) {
    if (!finite(about) || !std::isfinite(degrees)) return image;
    image.centre = clampCentre(about + rotate(image.centre - about, degrees));
    image.rotation = wrapDegrees(image.rotation + degrees);
    return image;
}

std::string describeReference(ReferenceView view, const ReferenceImage& image,
                              const std::filesystem::path& folder, const ReferenceSize* size,
                              std::string_view problem) {
    std::string path = image.path.generic_string();
    if (!folder.empty() && image.path.is_absolute()) {
        path = image.path.lexically_normal().lexically_proximate(folder.lexically_normal()).generic_string();
    }
    std::string line = std::string(toString(view)) + " view: " + path;
    if (size) {
        line += " (" + std::to_string(size->width) + " x " + std::to_string(size->height) + ")";
    } else {
        line += " (cannot be read: " + std::string(problem) + ")";
    }
    line += ", centre (" + number(image.centre.x) + ", " + number(image.centre.y) + "), height " +
            number(image.height) + ", rotation " + number(image.rotation) + ", opacity " +
            number(image.opacity) + (image.visible ? ", shown" : ", hidden");
    return line;
}

}  // namespace sf::editor
