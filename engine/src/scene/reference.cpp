#include <sketchform/scene/reference.hpp>

#include <sketchform/core/utf8.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace sf {
namespace {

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
    if (!isValidUtf8(path)) return fail("the reference image's path is not valid UTF-8");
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
