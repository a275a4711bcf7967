// sketchform/scene/reference.hpp: reference images (issue 17): a picture under the canvas for the artist
// to trace, one per view of the canvas. They are saved with the Document but are no part of the model:
// no mesh, export or render reads them.
//
// Views: the canvas draws a lathe's profile (and its offsets) in the lathe view and a sweep's side-view
// outline and centre line in the sweep view; the two may hold different pictures (a turnaround's front
// for one, its side for the other). Which view the canvas shows follows the selected component's kind.
//
// Placement is in canvas units (model units, +y up, as the curves): the image's centre, its height (the
// scale: the width follows the picture's aspect ratio), a rotation in degrees counter-clockwise about
// the centre, and an opacity.
#pragma once

#include <sketchform/core/result.hpp>

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

namespace sf {

enum class ReferenceView : std::uint8_t { Lathe, Sweep };
inline constexpr std::size_t kReferenceViewCount = 2;
// "lathe" and "sweep": the names in project files and messages.
[[nodiscard]] const char* toString(ReferenceView view);
[[nodiscard]] std::optional<ReferenceView> referenceViewFromName(std::string_view name);

// Limits a placement must keep (validateReference).
inline constexpr float kMaxReferenceExtent = 1.0e5f;         // |centre| and height, canvas units
inline constexpr float kMinReferenceHeight = 1.0e-4f;        // canvas units
inline constexpr float kMaxReferenceRotation = 36000.0f;     // |degrees|
inline constexpr std::size_t kMaxReferencePathBytes = 4096;  // Linux's PATH_MAX

struct ReferenceImage {
    // Empty: this view has none. In memory an absolute path (io/project.hpp resolves a saved one
    // against the project's folder); on disk relative to the project file.
    std::filesystem::path path;
    glm::vec2 centre{0.0f};
    float height = 2.0f;
    float rotation = 0.0f;  // degrees, counter-clockwise
    float opacity = 0.5f;   // 0 (invisible) .. 1 (opaque)
    bool visible = true;    // shown or hidden (a key toggles it); hidden ones are still saved
    [[nodiscard]] bool empty() const { return path.empty(); }
    bool operator==(const ReferenceImage&) const = default;
};

struct References {
    std::array<ReferenceImage, kReferenceViewCount> views;
    [[nodiscard]] ReferenceImage& operator[](ReferenceView v) { return views[static_cast<std::size_t>(v)]; }
    [[nodiscard]] const ReferenceImage& operator[](ReferenceView v) const {
        return views[static_cast<std::size_t>(v)];
    }
    // No view has an image.
    [[nodiscard]] bool empty() const;
    bool operator==(const References&) const = default;
};

// Checks a placement: finite numbers, |centre| <= kMaxReferenceExtent, height in kMinReferenceHeight ..
// kMaxReferenceExtent, |rotation| <= kMaxReferenceRotation, opacity in 0..1. Fails with a sentence naming
// the field ("the reference image's height must be ...").
[[nodiscard]] Result<void> validateReferencePlacement(const ReferenceImage& image);
// The placement, and a path a project file can keep: valid UTF-8 (project files are), at most
// kMaxReferencePathBytes bytes. An empty path is valid (none).
[[nodiscard]] Result<void> validateReference(const ReferenceImage& image);
[[nodiscard]] Result<void> validateReferences(const References& references);

}  // namespace sf
