// The paper's proposed extension, parameters along arc length (seed paper, Discussion; issue 15): a
// twist drill and a ram's horn, each one lathe whose rings are turned, scaled and coloured by functions
// of the normalised length of its profile (generate/params.hpp, AlongParams).
//   - The drill: a round shank, then a two-flute cross section twisted three turns along the flutes and
//     tapered to its point by a scale function (not by the profile, which stays straight); steel grey
//     on the shank, titanium gold along the flutes, bright at the cutting tip.
//   - The horn: a rounded-triangle section swept round a curl by y and z offsets, twisted as it goes,
//     tapered to a point by scale, bone at the root darkening to the tip. It is keyed: between frames 1
//     and 24 the twist winds on by half a turn and the gradient's dark band moves towards the root, so
//     the functions interpolate like every other input.
#include "gallery.hpp"
#include "shapes.hpp"

#include <cmath>

namespace sf::assets {

namespace {

// Two flutes: a disc with two deep, rounded grooves opposite each other (the drill's web between them).
Polyline flutes(int count) {
    return radialShape(count, [](double theta) {
        const double groove = std::pow(std::abs(std::sin(theta)), 6.0);
        return 1.0 - 0.55 * groove;
    });
}

// A rounded triangle, flatter on one side, as a horn's section is.
Polyline hornSection(int count) {
    return radialShape(
        count, [](double theta) { return 1.0 + 0.18 * std::cos(3.0 * theta) + 0.08 * std::cos(theta); });
}

Polyline function(std::initializer_list<glm::vec2> points) {
    return Polyline{std::vector<glm::vec2>(points), false};
}

}  // namespace

Result<Document> drillAndHorn() {
    // The drill, standing up: a straight profile, shank radius 0.28, body 0.3.
    const Polyline drillProfile =
        openSpline({{0.0, 0.0}, {0.0, 0.28}, {1.6, 0.28}, {1.75, 0.3}, {5.0, 0.3}}, 12);
    Component drill = lathe("Drill bit", drillProfile, 220, 64, {1.0f, 1.0f, 1.0f});
    drill.lathe.capStart = true;
    const float body = proportionAtX(drillProfile, 1.75);
    drill.lathe.crossSections = {{body - 0.02f, circle(96)}, {body + 0.02f, flutes(96)}};
    drill.lathe.along.twist = function({{0.0f, 0.0f}, {body, 0.0f}, {1.0f, 1080.0f}});
    drill.lathe.along.scale = function({{0.0f, 1.0f}, {0.9f, 1.0f}, {0.97f, 0.55f}, {1.0f, 0.0f}});
    drill.lathe.along.colours = {{0.0f, {0.18f, 0.19f, 0.21f}},
                                 {body - 0.01f, {0.32f, 0.33f, 0.36f}},
                                 {body + 0.01f, {0.62f, 0.42f, 0.10f}},
                                 {0.9f, {0.80f, 0.58f, 0.16f}},
                                 {1.0f, {1.0f, 0.92f, 0.70f}}};
    drill.transform = place({-1.8f, 0.0f, 0.0f}, kStandUp);

    // The horn: a straight profile (the radius comes from scale), curled by its offsets.
    const Polyline hornProfile = functionStroke(0.0, 6.0, 60, [](double) { return 0.55; });
    Component horn = lathe("Horn", hornProfile, 160, 48, {1.0f, 1.0f, 1.0f});
    horn.lathe.capStart = true;
    horn.lathe.yOffset = functionStroke(0.0, 6.0, 40, [](double x) { return 1.9 * std::sin(x * 0.75); });
    horn.lathe.zOffset =
        functionStroke(0.0, 6.0, 40, [](double x) { return 1.6 * (1.0 - std::cos(x * 0.75)); });
    horn.lathe.lean = 1.0f;
    horn.lathe.crossSections = {{0.0f, hornSection(72)}};
    horn.lathe.along.twist = function({{0.0f, 0.0f}, {1.0f, 180.0f}});
    horn.lathe.along.scale = function({{0.0f, 1.0f}, {0.5f, 0.7f}, {0.85f, 0.35f}, {1.0f, 0.0f}});
    horn.lathe.along.colours = {
        {0.0f, {0.86f, 0.80f, 0.66f}}, {0.35f, {0.72f, 0.62f, 0.46f}}, {0.7f, {0.16f, 0.12f, 0.09f}}};
    horn.transform = place({0.8f, 0.5f, -1.2f}, {0.0f, -100.0f, 0.0f}, glm::vec3(0.85f));
    Component wound = horn;
    wound.lathe.along.twist = function({{0.0f, 0.0f}, {1.0f, 540.0f}});
    wound.lathe.along.colours = {
        {0.0f, {0.86f, 0.80f, 0.66f}}, {0.2f, {0.72f, 0.62f, 0.46f}}, {0.55f, {0.10f, 0.07f, 0.05f}}};
    Easing sine;
    sine.kind = EasingKind::Sine;
    horn.track.keys = {keyOf(horn, 1.0f, sine), keyOf(wound, 24.0f)};

    Builder b;
    b.add(std::move(drill));
    b.add(std::move(horn));
    Timeline timeline;
    timeline.startFrame = 1;
    timeline.endFrame = 24;
    timeline.loop = false;  // two keys: looping would snap back
    return b.finish(timeline);
}

}  // namespace sf::assets
