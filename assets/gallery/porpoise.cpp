// The aghast porpoise (paper, Figure 14: "Using only two keyframes and a user-drawn, bouncy easing
// function, the porpoise-like figure ... shifts from a calm to aghast state in a manner reminiscent of
// classical 2D squash and stretch"). Two keys, frames 1 (calm) and 20 (aghast), and the segment between
// them eased by a drawn curve that overshoots to about 1.2, dips back under 1 and settles: the body stretches
// thin and bends its head and tail up past the aghast pose, springs back, and settles. Keys hold the body's
// profile and y offset curves, the eyes' scale (wide), the pupils' (pinpricks), the mouth's (agape) and
// the flippers' angles (thrown up); the face parts' positions follow the bent head.
#include "gallery.hpp"
#include "shapes.hpp"

#include <cmath>
#include <functional>

namespace sf::assets {

namespace {

constexpr glm::vec3 kGrey{0.42f, 0.52f, 0.62f};

// One state of the animation: 0 calm, 1 aghast. Everything keyed is a function of it, so the face
// stays on the head in both keys.
struct State {
    double stretch;  // body length factor
    double thin;     // body radius factor
    double bend;     // how far head and tail curl up
};
constexpr State kCalm{1.0, 1.0, 0.0};
constexpr State kAghast{1.12, 0.84, 1.0};

double radiusAt(double x) {  // the calm body's radius along its length (tail at 0, beak at 5.6)
    const double t = std::clamp(x / 5.6, 0.0, 1.0);
    return 0.92 * std::pow(std::sin(kPi * std::pow(t, 0.78)), 0.8);
}

Polyline bodyProfile(const State& s) {
    return openCurve(90, [&](double t) {
        const double x = 5.6 * t;
        return glm::dvec2(x * s.stretch, radiusAt(x) * s.thin);
    });
}

double bendAt(const State& s, double x) {  // the y offset: a calm sag, or head and tail flung up
    const double u = (x - 3.0) / 3.2;
    return 0.08 * std::sin(kPi * x / 6.3) * (1.0 - s.bend) + s.bend * 0.75 * u * u;
}

Polyline bodyBend(const State& s) {
    return functionStroke(-0.2, 6.6, 80, [&](double x) { return bendAt(s, x); });
}

// The drawn easing: one stroke from (0, 0) to (3, 2), overshooting and ringing down, as drawn in the
// easing editor. Canvas units; it is normalised by its end points (scene/animation.hpp).
Polyline bouncyEasing() {
    return functionStroke(0.0, 3.0, 48, [](double x) {
        const double t = x / 3.0;
        return 2.0 * (1.0 - std::exp(-4.0 * t) * std::cos(2.6 * kPi * t));
    });
}

}  // namespace

Result<Document> porpoise() {
    Builder b;
    Easing bouncy;
    bouncy.kind = EasingKind::Drawn;
    bouncy.drawn = bouncyEasing();

    // `keyed` gives a component its two keys: as `pose` makes it calm and aghast.
    auto keyed = [&](Component c, const std::function<void(Component&, const State&)>& pose) {
        pose(c, kCalm);
        Component aghast = c;
        pose(aghast, kAghast);
        c.track.keys = {keyOf(c, 1.0f, bouncy), keyOf(aghast, 20.0f)};
        return b.add(std::move(c));
    };

    Component body = lathe("Body", bodyProfile(kCalm), 150, 56, kGrey);
    body.lathe.lean = 1.0f;
    body.lathe.crossSections = {{0.5f, ellipse(96, 0.9)}};  // a little narrower than deep
    body.transform = place({-2.8f, 1.0f, 0.0f});
    const ComponentId bodyId = keyed(std::move(body), [](Component& c, const State& s) {
        c.lathe.profile = bodyProfile(s);
        c.lathe.yOffset = bodyBend(s);
        c.lathe.sampleLength = spacingFor(c.lathe.profile, 150);
    });

    // A point on the head, at calm body length x, `up` and `side` in units of the radius there.
    auto onBody = [](const State& s, double x, double up, double side) {
        const double xs = x * s.stretch;
        const double r = radiusAt(x) * s.thin;
        return glm::vec3(static_cast<float>(xs), static_cast<float>(bendAt(s, xs) + up * r),
                         static_cast<float>(side * r));
    };

    for (int side : {1, -1}) {
        const bool left = side > 0;
        const double sd = side;
        Component eye = lathe(left ? "Left eye" : "Right eye", ellipsoidProfile(0.3, 0.16, 40), 30, 28,
                              {0.97f, 0.97f, 0.95f});
        eye.parent = bodyId;
        const ComponentId eyeId = keyed(std::move(eye), [=](Component& c, const State& s) {
            c.transform =
                place(onBody(s, 4.55, 0.32, 0.82 * sd), {0.0f, -65.0f * static_cast<float>(sd), 0.0f},
                      glm::vec3(static_cast<float>(1.0 + 0.9 * s.bend)));
        });
        Component pupil = lathe(left ? "Left pupil" : "Right pupil", ellipsoidProfile(0.12, 0.09, 40), 24, 20,
                                {0.05f, 0.06f, 0.08f});
        pupil.parent = eyeId;
        keyed(std::move(pupil), [](Component& c, const State& s) {
            c.transform = place({0.25f, 0.0f, 0.0f}, {}, glm::vec3(static_cast<float>(1.0 - 0.45 * s.bend)));
        });

        Result<Component> flipper = sweep(left ? "Left flipper" : "Right flipper",
                                          closedSpline({{1.3, -0.55},
                                                        {0.9, -0.3},
                                                        {0.3, 0.0},
                                                        {0.0, 0.12},
                                                        {0.35, 0.25},
                                                        {1.0, -0.1},
                                                        {1.35, -0.45}},
                                                       10),
                                          40, 24, kGrey);
        if (!flipper) return flipper.error();
        flipper->sweep.crossSections = {{0.5f, ellipse(64, 0.3)}};
        flipper->parent = bodyId;
        keyed(std::move(*flipper), [=](Component& c, const State& s) {
            const glm::vec3 root = onBody(s, 3.9, -0.45, 0.8 * sd);
            c.transform =
                place(root, {static_cast<float>(-sd * (30.0 + 30.0 * s.bend)), static_cast<float>(sd * 12.0),
                             -25.0f + 40.0f * static_cast<float>(s.bend)});
        });
    }

    Component mouth = lathe("Mouth", ellipsoidProfile(0.7, 0.22, 40), 30, 32, {0.55f, 0.12f, 0.16f});
    mouth.parent = bodyId;
    keyed(std::move(mouth), [&](Component& c, const State& s) {
        c.transform = place(onBody(s, 4.85, -0.3, 0.0), {0.0f, 0.0f, -8.0f},
                            {1.0f, static_cast<float>(0.2 + 0.9 * s.bend), 0.9f});
    });

    Result<Component> fin = sweep(
        "Dorsal fin",
        closedSpline({{0.55, 0.75}, {0.75, 0.3}, {1.0, 0.0}, {0.3, -0.05}, {-0.4, 0.0}, {0.1, 0.35}}, 10), 40,
        24, kGrey);
    if (!fin) return fin.error();
    fin->sweep.crossSections = {{0.5f, ellipse(64, 0.25)}};
    fin->parent = bodyId;
    keyed(std::move(*fin), [&](Component& c, const State& s) {
        c.transform = place(onBody(s, 2.6, 0.82, 0.0), {0.0f, 0.0f, static_cast<float>(-12.0 * s.bend)});
    });

    Polyline flukeProfile = ellipsoidProfile(1.9, 0.42, 60, 0.0);
    for (glm::vec2& p : flukeProfile.points) p.x -= 0.95f;
    Component flukes = lathe("Flukes", flukeProfile, 50, 32, kGrey);
    flukes.lathe.crossSections = {{0.5f, ellipse(64, 0.22)}};
    flukes.lathe.zOffset = functionStroke(-1.0, 1.0, 40, [](double x) { return 0.35 * x * x; });
    flukes.parent = bodyId;
    keyed(std::move(flukes), [&](Component& c, const State& s) {
        // Across the tail (local x along world z), the flat side up, swept back.
        c.transform = place(onBody(s, 0.15, 0.0, 0.0), {90.0f, 90.0f, static_cast<float>(30.0 * s.bend)});
    });

    Timeline timeline;
    timeline.startFrame = 1;
    timeline.endFrame = 36;
    timeline.loop = false;
    return b.finish(timeline);
}

}  // namespace sf::assets
