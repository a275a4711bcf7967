// assets/gallery/shapes.hpp: the small curve toolkit the example projects are authored with. Every curve
// in assets/ is one of these evaluated at a few hand-placed control points, so a project reads as the
// list of points an artist would have clicked rather than as thousands of coordinates.
//
// Coordinates are canvas units = model units (params.hpp). Lathe profiles run along local x (the axis
// of revolution) with y the radius; kStandUp turns that axis onto world +y. Cross-section shapes are in
// the ring's (A, B) plane: for a lathe A is local y and B local z (lathe.cpp), for a sweep A lies in
// the side view across the body and B is the depth along z (sweep.cpp).
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace sf::assets {

using Points = std::vector<glm::dvec2>;
inline constexpr double kPi = std::numbers::pi;

// The lathe axis is model x; a quarter turn about z stands a lathe up along world +y (local y then
// points along world -x, local z stays world z).
inline constexpr glm::vec3 kStandUp{0.0f, 0.0f, 90.0f};

// Centripetal Catmull-Rom splines (make_assets.cpp says why centripetal). `perSegment` samples per
// span. openSpline ends exactly on the last control point and leaves both ends straight; closedSpline
// starts at c[0].
[[nodiscard]] Polyline openSpline(const Points& c, int perSegment);
[[nodiscard]] Polyline closedSpline(const Points& c, int perSegment);

// A closed curve sampled counter-clockwise from theta = 0 (pointAt(theta) for theta in [0, 2 pi)).
[[nodiscard]] Polyline polarShape(int count, const std::function<glm::dvec2(double)>& pointAt);
// A closed curve of radius r(theta).
[[nodiscard]] Polyline radialShape(int count, const std::function<double(double)>& radius);
[[nodiscard]] Polyline circle(int count);
[[nodiscard]] Polyline roundedSquare(int count);                       // |x|^4 + |y|^4 = 1
[[nodiscard]] Polyline lobes(int count, int lobeCount, double depth);  // r = 1 + depth cos(k theta)
[[nodiscard]] Polyline ellipse(int count, double depthRatio);          // x radius 1, y radius depthRatio
// Pumpkin-like ribs: round lobes meeting in sharp grooves of relative depth `depth`.
[[nodiscard]] Polyline ribbed(int count, int ribCount, double depth, double phase = 0.0);

// An open curve through point(t) for t = 0..1, both ends included.
[[nodiscard]] Polyline openCurve(int count, const std::function<glm::dvec2(double)>& point);
// A drawn function y = f(x), as the stroke an artist would make left to right.
[[nodiscard]] Polyline functionStroke(double x0, double x1, int count,
                                      const std::function<double(double)>& f);
// A lathe profile for a closed blob: from (0, 0) to (length, 0) on the axis, radius `radius` at the
// middle, `bulge` moving the widest point (0: symmetric ellipsoid; > 0: towards the end).
[[nodiscard]] Polyline ellipsoidProfile(double length, double radius, int count, double bulge = 0.0);

[[nodiscard]] double length(const Polyline& line);
// The sample length that gives an open curve `rings` rings (resampleBySpacing keeps both ends).
[[nodiscard]] float spacingFor(const Polyline& curve, int rings);
// Proportion of the curve's arc length (0..1) at its first point whose x reaches `x` (walking from the
// start). For keying cross sections at a height of a profile. 1 when x is never reached.
[[nodiscard]] float proportionAtX(const Polyline& curve, double x);

// Components with a sample length chosen for `rings` rings. sweep() leaves the central curve empty (the
// generator folds the outline) and measures the automatic one to pick the spacing; it fails only for an
// outline the generator would refuse.
[[nodiscard]] Component lathe(std::string name, Polyline profile, int rings, int pointsPerRing,
                              glm::vec3 colour);
[[nodiscard]] Result<Component> sweep(std::string name, Polyline outline, int rings, int pointsPerRing,
                                      glm::vec3 colour);

[[nodiscard]] Transform place(glm::vec3 translate, glm::vec3 rotateDegrees = glm::vec3(0.0f),
                              glm::vec3 scale = glm::vec3(1.0f));

// The key that stores `c` as it is now (inputsOf), at `frame`, easing the segment that starts there.
[[nodiscard]] Key keyOf(const Component& c, float frame, Easing easing = {});

// Builds a document from components added in order; a component's `parent` field is an index + 1 into
// the list so far (0: none) and is translated to the id Document::add returned.
class Builder {
public:
    // Returns the index + 1 to use as a later component's parent.
    ComponentId add(Component component);
    [[nodiscard]] Result<Document> finish(const Timeline& timeline = {});

private:
    std::vector<Component> components_;
};

}  // namespace sf::assets
