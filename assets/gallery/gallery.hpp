// assets/gallery/gallery.hpp: the example projects that recreate the paper's Results (seed paper,
// Figures 11-18), one function per project, each building the whole Document from hand-placed control
// points (shapes.hpp). assets/README.md describes what each one shows.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <cstdint>
#include <vector>

namespace sf::assets {

[[nodiscard]] Result<Document> snail();     // Figure 11: lathes only
[[nodiscard]] Result<Document> pumpkin();   // Figure 3: lathes with drawn, lobed cross sections
[[nodiscard]] Result<Document> gourd();     // Figure 7: one lathe, many cross sections, textured stem
[[nodiscard]] Result<Document> pot();       // Figure 17: one pot at two levels of detail
[[nodiscard]] Result<Document> leg();       // Figure 18: one lathe, joints, tendons and a foot
[[nodiscard]] Result<Document> biped();     // Figure 12: a Charmander-like creature
[[nodiscard]] Result<Document> crab();      // Figure 13: 21 components bouncing, looping
[[nodiscard]] Result<Document> porpoise();  // Figure 14: calm to aghast, two keys, drawn easing
[[nodiscard]] Result<Document> runCycle();  // Figure 15: two keys, the passing pose interpolated
// The Discussion's proposed extension: twist, scale and colour along the arc length (issue 15).
[[nodiscard]] Result<Document> drillAndHorn();
// A reference image to trace (issue 17): the vase drawn in pencil, and the lathe traced over it. The
// picture is made here too (tracedVasePicture, RGBA rows top to bottom), and make_assets writes it to
// the reference's path beside the project.
struct PictureSize {
    int width;
    int height;
    float pixelsPerUnit;
};
inline constexpr PictureSize kTracedVasePicture{480, 800, 200.0f};
[[nodiscard]] Result<Document> tracedVase();
[[nodiscard]] ReferenceImage tracedVaseReference();
[[nodiscard]] std::vector<std::uint8_t> tracedVasePicture();

}  // namespace sf::assets
