// The pumpkins (paper, Figure 3: "Secondary Cross Sections Applied to Lathes to Create Pumpkin"). Each
// pumpkin is one lathe whose rings are drawn, ribbed cross sections instead of circles: keyed deepest
// at the equator and shallow at the dimples, so the ribs fade into the stem socket and the base.
#include "gallery.hpp"
#include "shapes.hpp"

#include <cmath>

namespace sf::assets {

namespace {

// The body's profile from the dimple underneath (on the axis, raised) round the side to the socket on
// top, which dips back down in x: lathes allow a profile to double back.
Polyline pumpkinProfile(double height, double radius) {
    const double h = height;
    const double r = radius;
    return openSpline({{0.12 * h, 0.0},
                       {0.0, 0.28 * r},
                       {0.08 * h, 0.72 * r},
                       {0.3 * h, 0.96 * r},
                       {0.55 * h, 1.0 * r},
                       {0.8 * h, 0.86 * r},
                       {0.98 * h, 0.52 * r},
                       {1.0 * h, 0.24 * r},
                       {0.9 * h, 0.0}},
                      16);
}

Component pumpkinBody(std::string name, double height, double radius, int ribs, glm::vec3 colour) {
    Component c = lathe(std::move(name), pumpkinProfile(height, radius), 110, 8 * ribs * 2, colour);
    c.lathe.crossSections = {
        {0.0f, ribbed(200, ribs, 0.05)},  {0.25f, ribbed(200, ribs, 0.16)}, {0.55f, ribbed(200, ribs, 0.2)},
        {0.85f, ribbed(200, ribs, 0.12)}, {1.0f, ribbed(200, ribs, 0.04)},
    };
    c.transform.rotateDegrees = kStandUp;
    return c;
}

// A stem standing in the socket: ridged like a real pumpkin stalk, flaring where it meets the body,
// bending over as it rises, cut flat at the top.
Component stem(std::string name, double length, double bend) {
    Component c =
        lathe(std::move(name),
              openSpline({{0.0, 0.3}, {0.12 * length, 0.2}, {0.5 * length, 0.15}, {length, 0.17}}, 16), 40,
              48, {0.45f, 0.38f, 0.18f});
    c.lathe.yOffset = functionStroke(-0.1, length + 0.1, 40, [=](double x) { return bend * x * x; });
    c.lathe.lean = 1.0f;
    c.lathe.crossSections = {{0.0f, ribbed(96, 6, 0.25)}, {1.0f, ribbed(96, 6, 0.18, 0.3)}};
    c.lathe.capEnd = true;
    return c;
}

}  // namespace

Result<Document> pumpkin() {
    Builder b;

    const ComponentId big = b.add(pumpkinBody("Pumpkin", 2.2, 2.0, 10, {0.93f, 0.45f, 0.08f}));
    Component bigStem = stem("Pumpkin stem", 1.0, -0.25);
    bigStem.transform = place({1.92f, 0.0f, 0.0f}, {0.0f, 0.0f, 8.0f});
    bigStem.parent = big;
    b.add(std::move(bigStem));

    // A squat pale pumpkin beside it, with more ribs and a short stub of a stem.
    Component small = pumpkinBody("White pumpkin", 1.1, 1.3, 12, {0.92f, 0.86f, 0.70f});
    small.transform = place({3.3f, 0.0f, 1.2f}, {0.0f, 30.0f, 90.0f});
    const ComponentId smallId = b.add(std::move(small));
    Component smallStem = stem("White pumpkin stem", 0.5, 0.4);
    smallStem.transform = place({0.96f, 0.0f, 0.0f}, {0.0f, 0.0f, -10.0f}, glm::vec3(0.8f));
    smallStem.parent = smallId;
    b.add(std::move(smallStem));

    // A leaf on the ground between them: a lathe whose radius is the leaf's half width and whose
    // cross section is a very flat ellipse, turned so the flat side faces up.
    Component leaf = lathe(
        "Leaf", openSpline({{0.0, 0.0}, {0.3, 0.35}, {0.9, 0.62}, {1.6, 0.55}, {2.2, 0.25}, {2.5, 0.0}}, 14),
        60, 40, {0.30f, 0.55f, 0.20f});
    leaf.lathe.crossSections = {{0.5f, ellipse(80, 0.06)}};
    leaf.lathe.zOffset = functionStroke(-0.1, 2.6, 40, [](double x) { return -0.08 * x * (2.5 - x); });
    leaf.transform = place({1.4f, 0.05f, 1.7f}, {90.0f, 20.0f, 0.0f});
    b.add(std::move(leaf));

    // The vine the pumpkins grew on, curling across the ground: a thin lathe wound by both offsets.
    Component vine = lathe("Vine", openSpline({{0.0, 0.07}, {2.0, 0.06}, {4.0, 0.04}, {5.0, 0.02}}, 16), 160,
                           12, {0.38f, 0.52f, 0.20f});
    vine.lathe.yOffset = functionStroke(-0.1, 5.1, 120, [](double x) { return 0.5 * std::sin(1.6 * x); });
    vine.lathe.zOffset = functionStroke(-0.1, 5.1, 120, [](double x) { return 0.03 * std::cos(3.0 * x); });
    vine.lathe.lean = 1.0f;
    vine.transform = place({-0.6f, 0.05f, 1.9f}, {90.0f, 0.0f, 0.0f});
    b.add(std::move(vine));
    return b.finish();
}

}  // namespace sf::assets
