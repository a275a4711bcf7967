// The snail (paper, Figure 11: "a snail composed solely of lathes"). Every part is a lathe; the shell
// is a single lathe whose rings are pushed round a helix by its y and z offsets, so the whorls climb
// in a spiral to the apex instead of stacking straight up.
#include "gallery.hpp"
#include "shapes.hpp"

#include <cmath>

namespace sf::assets {

namespace {

constexpr glm::vec3 kSkin{0.45f, 0.72f, 0.80f};
constexpr glm::vec3 kShell{0.90f, 0.46f, 0.55f};

// The foot's cross section: round over the back, flat underneath where it slides on the ground.
// Shape x is the lathe's local y (up), shape y its local z (sideways).
Polyline footSection() {
    return polarShape(96, [](double a) {
        const double c = std::cos(a);
        const double s = std::sin(a);
        const double x = c >= 0.0 ? c : -0.55 * std::pow(-c, 0.3);
        return glm::dvec2(x, 1.15 * s);
    });
}

}  // namespace

Result<Document> snail() {
    Builder b;

    // The body runs tail (x = 0) to head (x = 5.1) along world x; the neck rises by the y offset, and
    // lean 1 keeps the rings square to it so the head is round rather than sheared.
    Component body = lathe("Body",
                           openSpline({{0.0, 0.0},
                                       {0.2, 0.14},
                                       {0.9, 0.3},
                                       {2.0, 0.42},
                                       {3.1, 0.46},
                                       {3.9, 0.42},
                                       {4.5, 0.4},
                                       {4.95, 0.28},
                                       {5.1, 0.0}},
                                      14),
                           140, 48, kSkin);
    body.lathe.yOffset = functionStroke(-0.2, 5.3, 80, [](double x) {
        const double t = std::clamp((x - 3.0) / 1.6, 0.0, 1.0);
        return 1.05 * t * t * (3.0 - 2.0 * t);
    });
    body.lathe.lean = 1.0f;
    body.lathe.crossSections = {{0.0f, footSection()}, {0.62f, footSection()}, {0.86f, circle(96)}};
    body.transform = place({0.0f, 0.26f, 0.0f});
    const ComponentId bodyId = b.add(std::move(body));

    // The shell's axis is its coiling axis, from the base (x = 0) to the apex. The profile pinches at
    // each suture between whorls; the offsets move each ring round a helix of shrinking radius, one turn
    // per whorl, and lean tilts the rings part of the way along it.
    constexpr double kApex = 2.3;
    constexpr double kTurn = 0.62;  // axial distance per whorl
    Component shell = lathe("Shell",
                            openSpline({{0.3, 0.0},
                                        {0.04, 0.7},
                                        {0.18, 1.22},
                                        {0.5, 1.36},
                                        {0.86, 1.12},
                                        {kTurn + 0.34, 1.0},
                                        {1.18, 1.02},
                                        {1.46, 0.8},
                                        {1.62, 0.72},
                                        {1.82, 0.58},
                                        {2.0, 0.42},
                                        {2.15, 0.26},
                                        {kApex, 0.0}},
                                       14),
                            170, 64, kShell);
    auto helixRadius = [](double x) { return 0.34 * std::clamp(1.0 - x / kApex, 0.0, 1.0); };
    shell.lathe.yOffset = functionStroke(
        -0.1, kApex + 0.1, 120, [&](double x) { return helixRadius(x) * std::cos(2.0 * kPi * x / kTurn); });
    shell.lathe.zOffset = functionStroke(
        -0.1, kApex + 0.1, 120, [&](double x) { return helixRadius(x) * std::sin(2.0 * kPi * x / kTurn); });
    shell.lathe.lean = 0.5f;
    shell.lathe.capStart = false;
    shell.transform = place({1.75f, 0.5f, 0.0f}, {0.0f, 0.0f, 108.0f}, glm::vec3(0.82f));
    shell.parent = bodyId;
    b.add(std::move(shell));

    // Eye stalks from the top of the head, leaning forward and apart; each carries an eyeball and a
    // pupil. The stalk's axis is its own x: the eyeball sits at its tip.
    for (int side : {1, -1}) {
        const float s = static_cast<float>(side);
        Component stalk =
            lathe(side > 0 ? "Left eye stalk" : "Right eye stalk",
                  openSpline({{0.0, 0.09}, {0.4, 0.065}, {1.0, 0.05}, {1.3, 0.06}, {1.36, 0.0}}, 12), 40, 20,
                  kSkin);
        stalk.lathe.yOffset = functionStroke(-0.1, 1.5, 40, [](double x) { return 0.06 * x * x; });
        stalk.lathe.lean = 1.0f;
        stalk.transform = place({4.55f, 1.5f, 0.12f * s}, {0.0f, -16.0f * s, 68.0f});
        stalk.parent = bodyId;
        const ComponentId stalkId = b.add(std::move(stalk));

        Component eye = lathe(side > 0 ? "Left eye" : "Right eye", ellipsoidProfile(0.5, 0.22, 40), 36, 32,
                              {0.96f, 0.90f, 0.55f});
        eye.transform = place({1.22f, 0.1f, 0.0f}, {0.0f, 0.0f, -60.0f});
        eye.parent = stalkId;
        const ComponentId eyeId = b.add(std::move(eye));

        Component pupil = lathe(side > 0 ? "Left pupil" : "Right pupil", ellipsoidProfile(0.14, 0.1, 40), 24,
                                24, {0.75f, 0.12f, 0.12f});
        pupil.transform = place({0.42f, 0.04f, 0.0f}, {0.0f, 0.0f, 10.0f});
        pupil.parent = eyeId;
        b.add(std::move(pupil));
    }
    return b.finish();
}

}  // namespace sf::assets
