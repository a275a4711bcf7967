// The crab (paper, Figure 13: "a crab jubilantly bouncing up and down. The scene consists of 21 mesh
// components"). A carapace with eyes on stalks, a mouth and a belly plate, two claws of three parts
// each and eight walking legs, all children of the carapace. One bounce per second, looping: keys at
// frames 1, 13 and 25 (25 equal to 1, one frame past the timeline's end, so frame 24 runs into frame 1
// without a hitch). The carapace is keyed on its translation; the legs are keyed on their drawn y
// offset curves, so as the body rises they straighten and their tips stay on the ground; the claws
// wave up, their fingers snap, and the eye stalks sway.
#include "gallery.hpp"
#include "shapes.hpp"

#include <array>
#include <cmath>
#include <functional>

namespace sf::assets {

namespace {

constexpr glm::vec3 kShellRed{0.86f, 0.24f, 0.11f};
constexpr glm::vec3 kLegRed{0.92f, 0.36f, 0.16f};
constexpr float kLowY = 0.9f;   // carapace height at frames 1 and 25
constexpr float kHighY = 1.5f;  // at frame 13
constexpr float kAttachY = -0.1f;

Easing sine() {
    Easing e;
    e.kind = EasingKind::Sine;
    return e;
}

// Keys the bounce: `c` as it is at frames 1 and 25, and as `high` makes it at frame 13.
void animate(Component& c, const std::function<void(Component&)>& high) {
    Component top = c;
    high(top);
    c.track.keys = {keyOf(c, 1.0f, sine()), keyOf(top, 13.0f, sine()), keyOf(c, 25.0f)};
}

// A walking leg's bend, in its own frame (x outward from the body): up over the knee, then down to a
// tip `drop` below the hip. Same control-point count in every pose, so the keys line up point by point.
Polyline legBend(double reach, double drop) {
    return openSpline({{-0.1, 0.0},
                       {0.0, 0.0},
                       {0.35 * reach, 0.42},
                       {0.62 * reach, 0.36},
                       {reach, -drop},
                       {reach + 0.1, -drop - 0.1}},
                      10);
}

}  // namespace

Result<Document> crab() {
    Builder b;

    // The carapace: a lathe across the crab's width (world x), its rings flattened top to bottom.
    Polyline shellProfile = ellipsoidProfile(3.0, 1.0, 60);
    for (glm::vec2& p : shellProfile.points) p.x -= 1.5f;
    Component shell = lathe("Carapace", shellProfile, 72, 64, kShellRed);
    shell.lathe.crossSections = {
        {0.0f, ellipse(96, 1.6)},
        {0.5f, polarShape(128,
                          [](double a) {
                              // Ring A is up, B is forward: a low dome, a little fuller at the front edge.
                              const double front = 1.0 + 0.08 * std::max(0.0, std::sin(a));
                              return glm::dvec2(0.48 * std::cos(a), front * std::sin(a));
                          })},
        {1.0f, ellipse(96, 1.6)},
    };
    shell.transform = place({0.0f, kLowY, 0.0f});
    animate(shell, [](Component& c) { c.transform.translate.y = kHighY; });
    const ComponentId body = b.add(std::move(shell));

    Component belly = lathe("Belly plate", ellipsoidProfile(2.2, 0.7, 48), 40, 48, {0.96f, 0.78f, 0.56f});
    belly.lathe.crossSections = {{0.5f, ellipse(96, 3.0)}};
    belly.transform = place({-1.1f, -0.28f, 0.05f});
    belly.parent = body;
    b.add(std::move(belly));

    Component mouth = lathe("Mouth", ellipsoidProfile(0.5, 0.12, 40), 24, 24, {0.45f, 0.08f, 0.08f});
    mouth.transform = place({-0.25f, 0.0f, 0.9f});
    mouth.parent = body;
    b.add(std::move(mouth));

    for (int side : {1, -1}) {
        const float s = static_cast<float>(side);
        const bool right = side > 0;

        // Eyes on stalks from the front of the carapace, swaying outward at the top of the bounce.
        Component stalk =
            lathe(right ? "Right eye stalk" : "Left eye stalk",
                  openSpline({{0.0, 0.09}, {0.4, 0.07}, {0.8, 0.06}, {0.85, 0.0}}, 14), 28, 16, kLegRed);
        stalk.transform = place({0.32f * s, 0.3f, 0.72f}, {0.0f, 0.0f, 90.0f - 8.0f * s});
        stalk.parent = body;
        animate(stalk, [s](Component& c) { c.transform.rotateDegrees.z = 90.0f - 22.0f * s; });
        const ComponentId stalkId = b.add(std::move(stalk));
        Component eye = lathe(right ? "Right eye" : "Left eye", ellipsoidProfile(0.34, 0.14, 40), 30, 24,
                              {0.05f, 0.05f, 0.06f});
        eye.transform = place({0.7f, 0.0f, 0.0f});
        eye.parent = stalkId;
        b.add(std::move(eye));

        // The claw: an arm bent at the elbow, the pincer's palm and fixed finger, and the moving finger.
        Component arm =
            lathe(right ? "Right arm" : "Left arm",
                  openSpline({{0.0, 0.16}, {0.5, 0.13}, {0.9, 0.16}, {1.4, 0.12}, {1.5, 0.1}}, 14), 40, 24,
                  kLegRed);
        arm.lathe.yOffset = openSpline({{-0.1, 0.0}, {0.0, 0.0}, {0.9, 0.2}, {1.5, 0.55}, {1.6, 0.6}}, 10);
        arm.lathe.lean = 1.0f;
        arm.transform = place({1.15f * s, 0.0f, 0.55f}, {0.0f, right ? -40.0f : -140.0f, 12.0f * s});
        arm.parent = body;
        animate(arm, [s](Component& c) { c.transform.rotateDegrees.z = 42.0f * s; });
        const ComponentId armId = b.add(std::move(arm));

        Component pincer = lathe(
            right ? "Right pincer" : "Left pincer",
            openSpline(
                {{0.0, 0.0}, {0.1, 0.28}, {0.45, 0.4}, {0.85, 0.34}, {1.15, 0.16}, {1.55, 0.06}, {1.62, 0.0}},
                12),
            56, 40, kShellRed);
        pincer.lathe.crossSections = {{0.5f, ellipse(96, 0.62)}};
        pincer.lathe.yOffset = functionStroke(-0.1, 1.7, 40, [](double x) { return -0.12 * x * x; });
        pincer.lathe.lean = 1.0f;
        // The left arm is the right one turned about y, not mirrored, so its local z points the other way:
        // the pincer turns inward on both sides with opposite yaws.
        pincer.transform = place({1.45f, 0.58f, 0.0f}, {0.0f, -25.0f * s, 0.0f});
        pincer.parent = armId;
        const ComponentId pincerId = b.add(std::move(pincer));

        Component finger =
            lathe(right ? "Right claw finger" : "Left claw finger",
                  openSpline({{0.0, 0.12}, {0.4, 0.1}, {0.9, 0.05}, {1.05, 0.0}}, 14), 36, 16, kShellRed);
        finger.lathe.yOffset = functionStroke(-0.1, 1.2, 40, [](double x) { return -0.18 * x * x; });
        finger.lathe.lean = 1.0f;
        finger.transform = place({0.55f, 0.3f, 0.0f}, {0.0f, 0.0f, 6.0f});
        finger.parent = pincerId;
        animate(finger, [](Component& c) { c.transform.rotateDegrees.z = 28.0f; });  // snapping open
        b.add(std::move(finger));

        // Four walking legs, fanned from front to back.
        constexpr std::array<float, 4> kAttachZ{0.42f, 0.12f, -0.2f, -0.5f};
        constexpr std::array<float, 4> kFan{-38.0f, -12.0f, 14.0f, 38.0f};
        for (std::size_t i = 0; i < 4; ++i) {
            const double reach = 1.75 - 0.12 * static_cast<double>(i == 0 || i == 3);
            Component leg = lathe((right ? "Right leg " : "Left leg ") + std::to_string(i + 1),
                                  openSpline({{0.0, 0.18},
                                              {0.3 * reach, 0.15},
                                              {0.36 * reach, 0.16},
                                              {0.65 * reach, 0.11},
                                              {0.7 * reach, 0.12},
                                              {reach, 0.03},
                                              {reach + 0.04, 0.0}},
                                             10),
                                  60, 16, kLegRed);
            leg.lathe.yOffset = legBend(reach, kLowY + kAttachY);
            leg.lathe.lean = 1.0f;
            // The left legs are the right ones turned half round y, so local x points outward on both.
            const float yaw = right ? kFan[i] : 180.0f - kFan[i];
            leg.transform = place({1.3f * s, kAttachY, kAttachZ[i]}, {0.0f, yaw, 0.0f});
            leg.parent = body;
            animate(leg, [reach](Component& c) { c.lathe.yOffset = legBend(reach, kHighY + kAttachY); });
            b.add(std::move(leg));
        }
    }

    Timeline timeline;
    timeline.framesPerSecond = 24.0f;
    timeline.startFrame = 1;
    timeline.endFrame = 24;
    timeline.loop = true;
    return b.finish(timeline);
}

}  // namespace sf::assets
