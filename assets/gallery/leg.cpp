// The leg (paper, Figure 18: "Anatomically Realistic-ish Leg via Lathe of Multiple Cross Sections").
// One lathe from the sole to the hip. The profile gives the widths; eleven keyed cross sections give
// the anatomy the profile cannot: the foot's outline at the sole, ankle bones and the Achilles tendon,
// the two heads of the calf and the shin's edge, the kneecap with the hamstring tendons behind it, and
// the front of the thigh. A y offset slides the foot's rings forward so the ankle sits over the heel.
#include "gallery.hpp"
#include "shapes.hpp"

#include <cmath>

namespace sf::assets {

namespace {

// Sections are designed in (forward, side) coordinates: forward is world +x once the leg stands up
// (kStandUp maps the ring's A axis, local y, onto world -x), so a point (f, s) is shape point (-f, s).
Polyline section(int count, const std::function<double(double)>& radiusFromForward) {
    return polarShape(count, [&](double a) {
        const double r = radiusFromForward(a);  // a = 0 points forward, a = pi/2 to the side
        return glm::dvec2(-r * std::cos(a), r * std::sin(a));
    });
}

// A smooth bump of `height` at angle `at` (radians from forward), `width` wide.
double bump(double a, double at, double width, double height) {
    double d = std::remainder(a - at, 2.0 * kPi);
    return height * std::exp(-(d * d) / (2.0 * width * width));
}

// An ellipse `front` deep by `side` wide, as a radius at angle a.
double oval(double a, double depth, double width) {
    const double c = std::cos(a) / depth;
    const double s = std::sin(a) / width;
    return 1.0 / std::sqrt(c * c + s * s);
}

Polyline footSole() {
    // Seen from below: heel behind, the ball of the foot wide, toes rounded in front.
    Points outline = {{1.35, 0.0},  {1.25, 0.3},   {0.95, 0.46},   {0.5, 0.42},   {-0.1, 0.33},
                      {-0.55, 0.3}, {-0.78, 0.14}, {-0.82, -0.05}, {-0.7, -0.26}, {-0.3, -0.3},
                      {0.3, -0.32}, {0.85, -0.42}, {1.2, -0.3}};
    Polyline line = closedSpline(outline, 10);
    for (glm::vec2& p : line.points) p.x = -p.x;  // (forward, side) to shape coordinates
    return line;
}

Polyline instep() {
    return section(128, [](double a) { return oval(a, 1.0, 0.55) + bump(a, kPi, 0.4, 0.12); });
}

Polyline ankle() {
    return section(128, [](double a) {
        return oval(a, 0.8, 1.0) + bump(a, 0.5 * kPi, 0.25, 0.16) + bump(a, -0.5 * kPi, 0.25, 0.12) +
               bump(a, kPi, 0.16, 0.3);  // the malleoli either side, the Achilles tendon behind
    });
}

Polyline lowerCalf() {
    return section(
        128, [](double a) { return oval(a, 0.9, 1.0) + bump(a, kPi, 0.3, 0.18) + bump(a, 0.0, 0.3, 0.06); });
}

Polyline calf() {
    return section(128, [](double a) {
        return oval(a, 0.95, 1.0) + bump(a, kPi - 0.55, 0.4, 0.22) + bump(a, kPi + 0.6, 0.4, 0.16) +
               bump(a, 0.0, 0.18, 0.08);  // the calf's two heads behind, the shin's edge in front
    });
}

Polyline belowKnee() {
    return section(128, [](double a) { return oval(a, 1.0, 0.95) + bump(a, 0.0, 0.25, 0.1); });
}

Polyline knee() {
    return section(128, [](double a) {
        return oval(a, 0.9, 1.0) + bump(a, 0.0, 0.38, 0.26) + bump(a, kPi - 0.55, 0.16, 0.14) +
               bump(a, kPi + 0.55, 0.16, 0.14) - bump(a, kPi, 0.22, 0.08);  // kneecap; hamstring tendons
    });
}

Polyline thigh() {
    return section(128, [](double a) {
        return oval(a, 1.0, 0.92) + bump(a, 0.25, 0.6, 0.14) + bump(a, kPi, 0.7, 0.06);
    });
}

}  // namespace

Result<Document> leg() {
    Component c = lathe("Leg",
                        openSpline({{0.0, 0.0},
                                    {0.03, 1.05},
                                    {0.22, 1.18},
                                    {0.5, 0.95},
                                    {0.85, 0.52},
                                    {1.15, 0.4},
                                    {1.7, 0.4},
                                    {2.5, 0.56},
                                    {3.05, 0.52},
                                    {3.6, 0.43},
                                    {3.95, 0.47},
                                    {4.35, 0.53},
                                    {5.2, 0.7},
                                    {6.1, 0.8},
                                    {6.3, 0.72}},
                                   14),
                        230, 96, {0.88f, 0.67f, 0.55f});
    c.lathe.capEnd = true;
    // Forward is local -y (see section()): the foot's rings move forward, the ankle's stay on the axis.
    c.lathe.yOffset = functionStroke(-0.1, 1.4, 40, [](double x) {
        const double t = std::clamp((x - 0.35) / 0.8, 0.0, 1.0);
        return -0.42 * (1.0 - t * t * (3.0 - 2.0 * t));
    });
    const Polyline& p = c.lathe.profile;
    c.lathe.crossSections = {
        {0.0f, footSole()},
        {proportionAtX(p, 0.3), footSole()},
        {proportionAtX(p, 0.7), instep()},
        {proportionAtX(p, 1.15), ankle()},
        {proportionAtX(p, 1.7), lowerCalf()},
        {proportionAtX(p, 2.6), calf()},
        {proportionAtX(p, 3.5), belowKnee()},
        {proportionAtX(p, 3.95), knee()},
        {proportionAtX(p, 4.5), thigh()},
        {proportionAtX(p, 5.6), thigh()},
        {1.0f, circle(128)},
    };
    c.transform.rotateDegrees = kStandUp;
    Builder b;
    b.add(std::move(c));
    return b.finish();
}

}  // namespace sf::assets
