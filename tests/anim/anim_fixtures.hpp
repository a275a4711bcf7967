// Shared inputs for the anim tests: small lathes and sweeps that validate.
#pragma once

#include <sketchform/anim/keyframes.hpp>

#include <vector>

namespace sf::testing {

inline Component latheComponent(std::vector<glm::vec2> profile = {{0, 1}, {2, 1}}) {
    Component c;
    c.name = "lathe";
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = std::move(profile);
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = 8;
    return c;
}

inline Polyline square(float half) {
    return Polyline{{{-half, -half}, {half, -half}, {half, half}, {-half, half}}, true};
}

inline Component sweepComponent(float height = 1.0f) {
    Component c;
    c.name = "sweep";
    c.kind = ComponentKind::Sweep;
    c.sweep.bounding = Polyline{{{0, 0}, {2, -height}, {4, 0}, {2, height}}, true};
    c.sweep.central = Polyline{{{0.5f, 0}, {3.5f, 0}}, false};
    c.sweep.sampleLength = 0.25f;
    c.sweep.pointsPerRing = 8;
    return c;
}

inline Key keyAt(float frame, const Component& c, EasingKind easing = EasingKind::Linear) {
    return Key{frame, inputsOf(c), Easing{easing, {}}};
}

}  // namespace sf::testing
