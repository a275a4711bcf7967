// The curve toolkit of the example projects (shapes.hpp). The spline and shape functions were first
// written for make_assets.cpp and moved here unchanged, so the older assets stay byte for byte the same.
#include "shapes.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/generate/sweep.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace sf::assets {
namespace {

// One centripetal Catmull-Rom segment between p1 and p2, at local parameter s in [0, 1].
glm::dvec2 catmullRom(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 p3, double s) {
    auto knot = [](double t, glm::dvec2 a, glm::dvec2 b) {
        // Coincident control points would give a zero knot interval; a tiny floor keeps the division
        // finite and the curve still passes through both points.
        return t + std::max(std::sqrt(glm::length(b - a)), 1e-9);
    };
    const double t0 = 0.0;
    const double t1 = knot(t0, p0, p1);
    const double t2 = knot(t1, p1, p2);
    const double t3 = knot(t2, p2, p3);
    const double t = t1 + (t2 - t1) * s;
    const glm::dvec2 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
    const glm::dvec2 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
    const glm::dvec2 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
    const glm::dvec2 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
    const glm::dvec2 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
    return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

glm::vec2 toFloat(glm::dvec2 p) {
    return {static_cast<float>(p.x), static_cast<float>(p.y)};
}

}  // namespace

Polyline openSpline(const Points& c, int perSegment) {
    Polyline line;
    const std::size_t n = c.size();
    auto at = [&c, n](std::ptrdiff_t i) {
        if (i < 0) return 2.0 * c[0] - c[1];
        if (i >= static_cast<std::ptrdiff_t>(n)) return 2.0 * c[n - 1] - c[n - 2];
        return c[static_cast<std::size_t>(i)];
    };
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const auto k = static_cast<std::ptrdiff_t>(i);
        for (int j = 0; j < perSegment; ++j) {
            line.points.push_back(toFloat(
                catmullRom(at(k - 1), at(k), at(k + 1), at(k + 2), static_cast<double>(j) / perSegment)));
        }
    }
    line.points.push_back(toFloat(c.back()));
    return line;
}

Polyline closedSpline(const Points& c, int perSegment) {
    Polyline line;
    line.closed = true;
    const std::size_t n = c.size();
    auto at = [&c, n](std::size_t i) { return c[i % n]; };
    for (std::size_t i = 0; i < n; ++i) {
        for (int j = 0; j < perSegment; ++j) {
            line.points.push_back(toFloat(
                catmullRom(at(i + n - 1), at(i), at(i + 1), at(i + 2), static_cast<double>(j) / perSegment)));
        }
    }
    return line;
}

Polyline polarShape(int count, const std::function<glm::dvec2(double)>& pointAt) {
    Polyline line;
    line.closed = true;
    for (int i = 0; i < count; ++i) {
        line.points.push_back(toFloat(pointAt(2.0 * kPi * i / count)));
    }
    return line;
}

Polyline radialShape(int count, const std::function<double(double)>& radius) {
    return polarShape(count,
                      [&radius](double a) { return radius(a) * glm::dvec2(std::cos(a), std::sin(a)); });
}

Polyline circle(int count) {
    return polarShape(count, [](double a) { return glm::dvec2(std::cos(a), std::sin(a)); });
}

Polyline roundedSquare(int count) {
    return polarShape(count, [](double a) {
        const double c = std::cos(a);
        const double s = std::sin(a);
        return glm::dvec2(std::copysign(std::sqrt(std::fabs(c)), c),
                          std::copysign(std::sqrt(std::fabs(s)), s));
    });
}

Polyline lobes(int count, int lobeCount, double depth) {
    return polarShape(count, [lobeCount, depth](double a) {
        const double r = 1.0 + depth * std::cos(lobeCount * a);
        return glm::dvec2(r * std::cos(a), r * std::sin(a));
    });
}

Polyline ellipse(int count, double depthRatio) {
    return polarShape(count,
                      [depthRatio](double a) { return glm::dvec2(std::cos(a), depthRatio * std::sin(a)); });
}

Polyline ribbed(int count, int ribCount, double depth, double phase) {
    // |sin| is 0 at a groove and 1 at a rib's crown; raising (1 - |sin|) to a power keeps the crowns
    // broad and round and squeezes the grooves into creases, the way a pumpkin's ribs meet.
    return radialShape(count, [ribCount, depth, phase](double a) {
        const double s = std::fabs(std::sin(0.5 * ribCount * (a - phase)));
        return 1.0 - depth * std::pow(1.0 - s, 3.0);
    });
}

Polyline openCurve(int count, const std::function<glm::dvec2(double)>& point) {
    Polyline line;
    for (int i = 0; i < count; ++i) {
        line.points.push_back(toFloat(point(static_cast<double>(i) / (count - 1))));
    }
    return line;
}

Polyline functionStroke(double x0, double x1, int count, const std::function<double(double)>& f) {
    Polyline line;
    for (int i = 0; i < count; ++i) {
        const double x = x0 + (x1 - x0) * i / (count - 1);
        line.points.push_back(toFloat({x, f(x)}));
    }
    return line;
}

Polyline ellipsoidProfile(double length, double radius, int count, double bulge) {
    // phi runs 0..pi round a half ellipse; warping phi by a power moves the widest point along x
    // without changing where the ends are.
    return openCurve(count, [=](double t) {
        const double w = std::pow(t, std::exp(-bulge));
        const double phi = kPi * w;
        return glm::dvec2(0.5 * length * (1.0 - std::cos(kPi * t)), radius * std::sin(phi));
    });
}

double length(const Polyline& line) {
    double total = 0.0;
    const std::size_t n = line.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
        total += glm::length(glm::dvec2(line.points[i + 1] - line.points[i]));
    }
    if (line.closed && n > 1) {
        total += glm::length(glm::dvec2(line.points[0] - line.points[n - 1]));
    }
    return total;
}

float spacingFor(const Polyline& curve, int rings) {
    return static_cast<float>(length(curve) / (rings - 1));
}

float proportionAtX(const Polyline& curve, double x) {
    const double total = length(curve);
    double walked = 0.0;
    for (std::size_t i = 0; i + 1 < curve.points.size(); ++i) {
        const glm::dvec2 a = curve.points[i];
        const glm::dvec2 b = curve.points[i + 1];
        const double seg = glm::length(b - a);
        if ((a.x - x) * (b.x - x) <= 0.0 && a.x != b.x) {
            return static_cast<float>((walked + seg * (x - a.x) / (b.x - a.x)) / total);
        }
        walked += seg;
    }
    return 1.0f;
}

Component lathe(std::string name, Polyline profile, int rings, int pointsPerRing, glm::vec3 colour) {
    Component c;
    c.name = std::move(name);
    c.kind = ComponentKind::Lathe;
    c.lathe.sampleLength = spacingFor(profile, rings);
    c.lathe.profile = std::move(profile);
    c.lathe.pointsPerRing = pointsPerRing;
    c.colour = colour;
    return c;
}

Result<Component> sweep(std::string name, Polyline outline, int rings, int pointsPerRing, glm::vec3 colour) {
    Component c;
    c.name = std::move(name);
    c.kind = ComponentKind::Sweep;
    Result<Polyline> central = autoCentralCurve(outline);
    if (!central) return fail(c.name, ": ", central.error().message);
    c.sweep.bounding = std::move(outline);
    c.sweep.sampleLength = spacingFor(*central, rings);
    c.sweep.pointsPerRing = pointsPerRing;
    c.sweep.capStart = true;
    c.sweep.capEnd = true;
    c.colour = colour;
    return c;
}

Transform place(glm::vec3 translate, glm::vec3 rotateDegrees, glm::vec3 scale) {
    Transform t;
    t.translate = translate;
    t.rotateDegrees = rotateDegrees;
    t.scale = scale;
    return t;
}

Key keyOf(const Component& c, float frame, Easing easing) {
    Key key;
    key.frame = frame;
    key.inputs = inputsOf(c);
    key.easing = std::move(easing);
    return key;
}

ComponentId Builder::add(Component component) {
    components_.push_back(std::move(component));
    return components_.size();
}

Result<Document> Builder::finish(const Timeline& timeline) {
    Document doc;
    std::vector<ComponentId> ids;
    for (Component& c : components_) {
        if (c.parent != kNoComponent) {
            if (c.parent > ids.size())
                return fail(c.name, ": parent ", c.parent, " is not an earlier component");
            c.parent = ids[c.parent - 1];
        }
        Result<ComponentId> id = doc.add(std::move(c));
        if (!id) return id.error();
        ids.push_back(*id);
    }
    doc.setTimeline(timeline);
    return doc;
}

}  // namespace sf::assets
