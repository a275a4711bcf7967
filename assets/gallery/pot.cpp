// The pot of arbitrary detail (paper, Figure 17: "two versions of one pot-shaped lathe, with only the
// sample-length and points-per-ring values modified"). Both components share one profile, a pot wall
// that runs out across the base, up the outside, over a rolled rim and back down the inside to the
// inner floor (a lathe profile may double back); only the two resolution numbers (and the placement,
// side by side) differ.
#include "gallery.hpp"
#include "shapes.hpp"

namespace sf::assets {

Result<Document> pot() {
    const Polyline profile = openSpline({{0.0, 0.0},
                                         {0.0, 0.95},
                                         {0.12, 1.08},
                                         {1.1, 1.32},
                                         {2.15, 1.55},
                                         {2.32, 1.78},
                                         {2.5, 1.76},
                                         {2.46, 1.55},
                                         {2.28, 1.45},
                                         {1.2, 1.2},
                                         {0.32, 0.98},
                                         {0.22, 0.5},
                                         {0.22, 0.0}},
                                        12);
    Component detailed = lathe("Pot, fine", profile, 150, 72, {0.74f, 0.37f, 0.22f});
    detailed.transform = place({2.0f, 0.0f, 0.0f}, kStandUp);

    // Everything else equal: eighteen rings along the same profile and ten points round each (fewer rings
    // fold the rim over on itself: its faces turn inside out, which the gallery's mesh checks catch).
    Component coarse = detailed;
    coarse.name = "Pot, coarse";
    coarse.lathe.sampleLength = spacingFor(profile, 18);
    coarse.lathe.pointsPerRing = 10;
    coarse.transform.translate.x = -2.0f;

    Builder b;
    b.add(std::move(coarse));
    b.add(std::move(detailed));
    return b.finish();
}

}  // namespace sf::assets
