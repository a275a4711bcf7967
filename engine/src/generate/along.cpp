// Twist, scale and colour along a component's arc length. See along.hpp.
#include <sketchform/generate/along.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace sf {

namespace {

Result<void> validateFunction(const Polyline& f, const char* name, float lo, float hi, const char* unit) {
    if (f.empty()) return {};
    if (f.size() < 2) return fail(name, ": a function needs at least 2 points (it has ", f.size(), ")");
    if (f.size() > kMaxAlongPoints) {
        return fail(name, ": ", f.size(), " points, more than the ", kMaxAlongPoints, " a function may have");
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
        const glm::vec2 p = f.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
            return fail(name, ": point ", i, " is not a finite number (", p.x, ", ", p.y, ")");
        }
        if (p.x < 0.0f || p.x > 1.0f) {
            return fail(name, ": point ", i, " is at t = ", p.x, "; t runs from 0 (start) to 1 (end)");
        }
        if (i > 0 && p.x < f.points[i - 1].x) {
            return fail(name, ": the points are unsorted: point ", i, " at t = ", p.x, " comes after point ",
                        i - 1, " at t = ", f.points[i - 1].x);
        }
        if (p.y < lo || p.y > hi) {
            return fail(name, ": point ", i, " is ", p.y, unit, "; it must be between ", lo, " and ", hi);
        }
    }
    return {};
}

// The index of the last point at or before t (0 when t is before the first).
template <class T, class Key>
std::size_t lastAtOrBefore(std::span<const T> items, float t, Key key) {
    const auto it = std::upper_bound(items.begin(), items.end(), t,
                                     [&](float value, const T& item) { return value < key(item); });
    return it == items.begin() ? 0 : static_cast<std::size_t>(it - items.begin()) - 1;
}

}  // namespace

Result<void> validateAlong(const AlongParams& along) {
    if (Result<void> ok =
            validateFunction(along.twist, "twist", -kMaxTwistDegrees, kMaxTwistDegrees, " degrees");
        !ok) {
        return ok;
    }
    if (Result<void> ok = validateFunction(along.scale, "scale", 0.0f, kMaxScale, ""); !ok) return ok;
    const std::vector<ColourStop>& stops = along.colours;
    if (stops.empty()) return {};
    if (stops.size() < 2)
        return fail("colour gradient: it needs at least 2 stops (it has ", stops.size(), ")");
    if (stops.size() > kMaxColourStops) {
        return fail("colour gradient: ", stops.size(), " stops, more than the ", kMaxColourStops,
                    " it may have");
    }
    for (std::size_t i = 0; i < stops.size(); ++i) {
        const ColourStop& s = stops[i];
        if (!std::isfinite(s.position) || s.position < 0.0f || s.position > 1.0f) {
            return fail("colour gradient: stop ", i, " is at ", s.position, "; positions run from 0 to 1");
        }
        if (i > 0 && s.position < stops[i - 1].position) {
            return fail("colour gradient: the stops are unsorted: stop ", i, " at ", s.position,
                        " comes after stop ", i - 1, " at ", stops[i - 1].position);
        }
        for (int c = 0; c < 3; ++c) {
            if (!(s.colour[c] >= 0.0f && s.colour[c] <= 1.0f)) {
                return fail("colour gradient: stop ", i, "'s colour (", s.colour.r, ", ", s.colour.g, ", ",
                            s.colour.b, ") is not linear RGB in 0..1");
            }
        }
    }
    return {};
}

float alongValue(const Polyline& function, float t) {
    const std::span<const glm::vec2> p(function.points);
    if (t <= p.front().x) return p.front().y;
    if (t >= p.back().x) return p.back().y;
    const std::size_t i = lastAtOrBefore(p, t, [](const glm::vec2& q) { return q.x; });
    const glm::vec2 a = p[i], b = p[i + 1];
    const float w = b.x > a.x ? (t - a.x) / (b.x - a.x) : 1.0f;
    return a.y + (b.y - a.y) * w;
}

glm::vec3 gradientColour(std::span<const ColourStop> stops, float t) {
    if (t <= stops.front().position) return stops.front().colour;
    if (t >= stops.back().position) return stops.back().colour;
    const std::size_t i = lastAtOrBefore(stops, t, [](const ColourStop& s) { return s.position; });
    const ColourStop& a = stops[i];
    const ColourStop& b = stops[i + 1];
    const float w = b.position > a.position ? (t - a.position) / (b.position - a.position) : 1.0f;
    return a.colour + (b.colour - a.colour) * w;
}

void applyAlong(RingSet& set, const AlongParams& along) {
    const bool twist = !along.twist.empty(), scale = !along.scale.empty();
    if (twist || scale) {
        for (RingFrame& r : set.rings) {
            const float s = scale ? alongValue(along.scale, r.u) : 1.0f;
            glm::vec3 a = r.axisA * s, b = r.axisB * s;
            if (twist) {
                const float angle = glm::radians(alongValue(along.twist, r.u));
                const float c = std::cos(angle), sn = std::sin(angle);
                const glm::vec3 turnedA = c * a + sn * b;
                b = c * b - sn * a;
                a = turnedA;
            }
            r.axisA = a;
            r.axisB = b;
        }
        if (twist) set.coaxialCircles = false;  // the circle's A axis is no longer (0, r, 0)
    }
    if (along.colours.empty()) {
        set.ringColours.clear();
    } else {
        set.ringColours.resize(set.rings.size());
        for (std::size_t i = 0; i < set.rings.size(); ++i) {
            set.ringColours[i] = gradientColour(along.colours, set.rings[i].u);
        }
    }
    if (set.wrap && set.rings.size() >= 2) {
        set.rings.back().axisA = set.rings.front().axisA;
        set.rings.back().axisB = set.rings.front().axisB;
        if (!set.ringColours.empty()) set.ringColours.back() = set.ringColours.front();
    }
}

void colourByGradient(std::span<const ColourStop> stops, const std::vector<glm::vec2>& uvs,
                      std::vector<glm::vec3>& colours) {
    if (stops.empty()) {
        colours.clear();
        return;
    }
    colours.resize(uvs.size());
    for (std::size_t i = 0; i < uvs.size(); ++i) colours[i] = gradientColour(stops, uvs[i].x);
}

}  // namespace sf
