// The gourd (paper, Figure 7: "Gourd with Textured Stem from Use of Multiple Cross Sections"). One lathe
// from the blossom end to the cut stem. Its profile gives the bottle shape; cross sections keyed along
// it (the paper's orange dots) shape everything else: faint ribs on the bulbs, a plain round waist, and
// on the stem a run of closely keyed ridged, knobbly sections whose ridges turn from key to key, which
// reads as a twisted, fibrous stalk.
#include "gallery.hpp"
#include "shapes.hpp"

#include <cmath>

namespace sf::assets {

namespace {

// A stem section: `ridges` sharp ridges, rotated by `turn` radians, with a few irregular knobs so no
// two keys are alike (the texture), all at relative depth within the ring.
Polyline stemSection(int ridges, double turn, double knobs, int seed) {
    return radialShape(160, [=](double a) {
        const double s = std::fabs(std::sin(0.5 * ridges * (a - turn)));
        const double ridge = 1.0 - 0.34 * std::pow(1.0 - s, 2.0) - 0.1 * s * s;
        const double knob = knobs * (std::sin(3.0 * a + seed) + 0.6 * std::sin(5.0 * a + 2.0 * seed));
        return ridge + knob;
    });
}

}  // namespace

Result<Document> gourd() {
    constexpr double kStemStart = 4.05;  // where the neck becomes stem
    Component c = lathe("Gourd",
                        openSpline({{0.12, 0.0},
                                    {0.0, 0.35},
                                    {0.25, 0.95},
                                    {0.85, 1.15},
                                    {1.5, 0.95},
                                    {2.05, 0.55},
                                    {2.45, 0.58},
                                    {2.95, 0.74},
                                    {3.4, 0.58},
                                    {3.75, 0.3},
                                    {kStemStart, 0.25},
                                    {4.35, 0.2},
                                    {4.9, 0.18},
                                    {5.4, 0.2},
                                    {5.5, 0.22}},
                                   14),
                        220, 80, {0.86f, 0.70f, 0.28f});
    c.lathe.capEnd = true;  // the cut end of the stem
    // The stem bends off the axis as it rises; the body stays upright (the offset is flat below it).
    c.lathe.yOffset = functionStroke(-0.1, 5.7, 60, [=](double x) {
        const double t = std::max(0.0, x - kStemStart);
        return 0.3 * t * t;
    });
    c.lathe.lean = 1.0f;

    const Polyline& profile = c.lathe.profile;
    const float stem = proportionAtX(profile, kStemStart);
    const float neck = proportionAtX(profile, 3.6);
    c.lathe.crossSections = {
        {0.0f, lobes(160, 6, 0.015)},
        {proportionAtX(profile, 0.85), lobes(160, 6, 0.045)},
        {proportionAtX(profile, 2.2), circle(160)},
        {proportionAtX(profile, 2.95), lobes(160, 5, 0.035)},
        {neck, circle(160)},
    };
    // The stem: eight keys between its base and its cut end, each ridge set turned a little further.
    constexpr int kStemKeys = 8;
    for (int k = 0; k < kStemKeys; ++k) {
        const float u = stem + (1.0f - stem) * static_cast<float>(k) / (kStemKeys - 1);
        c.lathe.crossSections.push_back({u, stemSection(7, 0.12 * k, k == 0 ? 0.0 : 0.05, k)});
    }
    c.transform.rotateDegrees = kStandUp;
    Builder b;
    b.add(std::move(c));
    return b.finish();
}

}  // namespace sf::assets
