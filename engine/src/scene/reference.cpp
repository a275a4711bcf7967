#include <sketchform/scene/reference.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace sf {
namespace {

// Well-formed UTF-8: no stray continuation bytes, no truncated or overlong sequences, no surrogates,
// nothing past U+10FFFF (what a JSON project file can hold).
bool isUtf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        std::size_t length = c < 0x80           ? 1
                             : (c >> 5) == 0x6  ? 2
                             : (c >> 4) == 0xE  ? 3
                             : (c >> 3) == 0x1E ? 4
                                                : 0;
        if (length == 0 || i + length > s.size()) return false;
        std::uint32_t code = length == 1 ? c : c & (0x7Fu >> length);
        for (std::size_t k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(s[i + k]);
            if ((next & 0xC0) != 0x80) return false;
            code = (code << 6) | (next & 0x3Fu);
        }
        const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < least[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += length;
    }
    return true;
}

std::string text(float value) {  // "0.0001", "100000": as a person writes them
    char out[32];
    std::snprintf(out, sizeof out, "%g", static_cast<double>(value));
    return out;
}

}  // namespace

const char* toString(ReferenceView view) {
    switch (view) {
        case ReferenceView::Lathe:
            return "lathe";
        case ReferenceView::Sweep:
            return "sweep";
    }
    return "unknown";
}

std::optional<ReferenceView> referenceViewFromName(std::string_view name) {
    if (name == "lathe") return ReferenceView::Lathe;
    if (name == "sweep") return ReferenceView::Sweep;
    return std::nullopt;
}

bool References::empty() const {
    return std::all_of(views.begin(), views.end(), [](const ReferenceImage& r) { return r.empty(); });
}

Result<void> validateReferencePlacement(const ReferenceImage& image) {
    const glm::vec2 c = image.centre;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || std::abs(c.x) > kMaxReferenceExtent ||
        std::abs(c.y) > kMaxReferenceExtent) {
        return fail("the reference image's centre must be finite and within ", text(kMaxReferenceExtent),
                    " units of the origin");
    }
    if (!(image.height >= kMinReferenceHeight && image.height <= kMaxReferenceExtent)) {
        return fail("the reference image's height must be ", text(kMinReferenceHeight), " to ",
                    text(kMaxReferenceExtent), " units");
    }
    if (!(std::abs(image.rotation) <= kMaxReferenceRotation)) {
        return fail("the reference image's rotation must be within ", text(kMaxReferenceRotation),
                    " degrees");
    }
    if (!(image.opacity >= 0.0f && image.opacity <= 1.0f)) {
        return fail("the reference image's opacity must be 0 to 1");
    }
    return {};
}

Result<void> validateReference(const ReferenceImage& image) {
    if (Result<void> placed = validateReferencePlacement(image); !placed) return placed;
    const std::string& path = image.path.native();
    if (path.size() > kMaxReferencePathBytes) {
        return fail("the reference image's path is longer than ", kMaxReferencePathBytes, " bytes");
    }
    if (!isUtf8(path)) return fail("the reference image's path is not valid UTF-8");
    return {};
}

Result<void> validateReferences(const References& references) {
    for (std::size_t v = 0; v < kReferenceViewCount; ++v) {
        if (Result<void> ok = validateReference(references.views[v]); !ok) {
            return fail(toString(static_cast<ReferenceView>(v)), " view: ", ok.error().message);
        }
    }
    return {};
}

}  // namespace sf
