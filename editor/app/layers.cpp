#include "app/layers.hpp"

#include "app/stroke.hpp"

#include <sketchform/anim/easing.hpp>
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/geometry/function.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace sf::editor {
namespace {

constexpr std::array kLatheLayers{Layer::Profile, Layer::YOffset,      Layer::ZOffset, Layer::Twist,
                                  Layer::Scale,   Layer::CrossSection, Layer::Easing};
constexpr std::array kSweepLayers{Layer::Bounding, Layer::Central,      Layer::Twist,
                                  Layer::Scale,    Layer::CrossSection, Layer::Easing};

AlongParams& alongOf(Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.along : c.sweep.along;
}
const AlongParams& alongOf(const Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.along : c.sweep.along;
}
Polyline& alongFunction(Component& c, Layer layer) {
    return layer == Layer::Twist ? alongOf(c).twist : alongOf(c).scale;
}
const Polyline& alongFunction(const Component& c, Layer layer) {
    return layer == Layer::Twist ? alongOf(c).twist : alongOf(c).scale;
}
float valueUnit(Layer layer) {
    return layer == Layer::Twist ? kTwistDegreesPerUnit : 1.0f;
}

std::vector<CrossSectionKey>& sectionsOf(Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.crossSections : c.sweep.crossSections;
}
const std::vector<CrossSectionKey>& sectionsOf(const Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.crossSections : c.sweep.crossSections;
}

// The curve a layer edits (const or not, as the component is). Null for CrossSection and Easing, whose
// curve depends on the target's index (handled by the caller).
template <class C>
auto plainCurve(C& c, Layer layer) -> decltype(&c.lathe.profile) {
    switch (layer) {
        case Layer::Profile:
            return &c.lathe.profile;
        case Layer::YOffset:
            return &c.lathe.yOffset;
        case Layer::ZOffset:
            return &c.lathe.zOffset;
        case Layer::Bounding:
            return &c.sweep.bounding;
        case Layer::Central:
            return &c.sweep.central;
        case Layer::Twist:
        case Layer::Scale:
        case Layer::CrossSection:
        case Layer::Easing:
            break;
    }
    return nullptr;
}

Polyline closedShape(Polyline shape) {
    if (shape.closed) return shape;
    // Drop an end point that sits on the start: the closing segment would have zero length.
    if (shape.points.size() > 2 && shape.points.back() == shape.points.front()) shape.points.pop_back();
    shape.closed = true;
    return shape;
}

Result<void> checkFunction(const Polyline& curve, const char* what) {
    Result<PiecewiseFunction> f = PiecewiseFunction::create(curve);
    if (!f) return fail(what, ": ", f.error().message);
    return {};
}

Result<void> checkKind(const Component& c, Layer layer) {
    if (hasLayer(c.kind, layer)) return {};
    return fail("a ", toString(c.kind), " has no ", toString(layer), " layer");
}

}  // namespace

const char* toString(Layer layer) {
    switch (layer) {
        case Layer::Profile:
            return "profile";
        case Layer::YOffset:
            return "y-offset";
        case Layer::ZOffset:
            return "z-offset";
        case Layer::Bounding:
            return "bounding curve";
        case Layer::Central:
            return "central curve";
        case Layer::Twist:
            return "twist";
        case Layer::Scale:
            return "scale";
        case Layer::CrossSection:
            return "cross section";
        case Layer::Easing:
            return "easing";
    }
    return "unknown layer";
}

std::span<const Layer> layersFor(ComponentKind kind) {
    if (kind == ComponentKind::Lathe) return kLatheLayers;
    return kSweepLayers;
}

LayerTarget stepLayer(ComponentKind kind, LayerTarget target, int step) {
    const std::span<const Layer> layers = layersFor(kind);
    const auto it = std::find(layers.begin(), layers.end(), target.layer);
    if (it == layers.end()) {
        target.layer = layers.front();
        return target;
    }
    const auto n = static_cast<long>(layers.size());
    const long at = ((static_cast<long>(it - layers.begin()) + step) % n + n) % n;
    target.layer = layers[static_cast<std::size_t>(at)];
    return target;
}

bool hasLayer(ComponentKind kind, Layer layer) {
    for (Layer l : layersFor(kind)) {
        if (l == layer) return true;
    }
    return false;
}

const Polyline* layerCurve(const Component& component, const LayerTarget& target) {
    if (!hasLayer(component.kind, target.layer)) return nullptr;
    const Polyline* curve = nullptr;
    if (target.layer == Layer::CrossSection) {
        const auto& sections = sectionsOf(component);
        if (target.crossSection < sections.size()) curve = &sections[target.crossSection].shape;
    } else if (target.layer == Layer::Easing) {
        const auto& keys = component.track.keys;
        if (target.key + 1 < keys.size()) curve = &keys[target.key].easing.drawn;
    } else {
        curve = plainCurve(component, target.layer);
    }
    return curve && !curve->empty() ? curve : nullptr;
}

Result<Polyline> enclosedShape(Polyline curve, const char* what, const char* source) {
    Polyline shape = closedShape(std::move(curve));
    if (Result<void> ok = validateCurve(shape, what, 3); !ok) return ok.error();
    // Relative to the size, so float noise on a straight line does not count as an area.
    const double length = arcLength(shape);
    if (std::abs(signedArea(shape)) <= 1.0e-4 * length * length) {
        return fail("a ", what, " must enclose an area; ", source, " is a straight line");
    }
    return shape;
}

AlongSpan alongSpan(const Component& component) {
    Polyline curve;
    if (component.kind == ComponentKind::Lathe) {
        curve = component.lathe.profile;
    } else if (!component.sweep.central.empty()) {
        curve = component.sweep.central;
    } else if (Result<Polyline> automatic = autoCentralCurve(component.sweep.bounding)) {
        curve = std::move(*automatic);
    }
    AlongSpan span;
    if (curve.points.size() >= 2 && std::isfinite(curve.points.front().x) &&
        std::isfinite(curve.points.back().x)) {
        // A closed profile returns to its start: its span runs over its whole x extent instead.
        float x0 = curve.points.front().x, x1 = curve.points.back().x;
        if (curve.closed || std::abs(x1 - x0) < 1e-4f) {
            x0 = x1 = curve.points.front().x;
            for (const glm::vec2 p : curve.points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
        }
        if (std::abs(x1 - x0) >= 1e-4f) span = {x0, x1};
    }
    return span;
}

Polyline alongToCanvas(const Polyline& function, const AlongSpan& span, Layer layer) {
    Polyline out;
    out.points.reserve(function.size());
    for (const glm::vec2 p : function.points) {
        out.points.push_back({span.x0 + p.x * (span.x1 - span.x0), p.y / valueUnit(layer)});
    }
    return out;
}

Result<Polyline> alongFromCanvas(const Polyline& stroke, const AlongSpan& span, Layer layer) {
    const char* what = toString(layer);
    Result<PiecewiseFunction> f = PiecewiseFunction::create(stroke);
    if (!f) return fail(what, ": ", f.error().message);
    // The function's points in t (a span drawn right to left reverses the order).
    std::vector<glm::vec2> points;
    for (const glm::vec2 p : f->points()) {
        const float t = std::clamp((p.x - span.x0) / (span.x1 - span.x0), 0.0f, 1.0f);
        float value = p.y * valueUnit(layer);
        if (layer == Layer::Scale) value = std::max(value, 0.0f);
        points.push_back({t, value});
    }
    if (span.x1 < span.x0) std::reverse(points.begin(), points.end());
    // Parts drawn beyond an end collapse onto it: keep one point there (the nearest the curve's inside).
    std::vector<glm::vec2> kept;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const bool beforeStart = points[i].x <= 0.0f && i + 1 < points.size() && points[i + 1].x <= 0.0f;
        const bool afterEnd = points[i].x >= 1.0f && !kept.empty() && kept.back().x >= 1.0f;
        if (!beforeStart && !afterEnd) kept.push_back(points[i]);
    }
    Polyline out{std::move(kept), false};
    if (out.size() < 2 || out.points.front().x == out.points.back().x) {
        return fail(what,
                    ": the stroke must run along the curve (it has no length between the curve's ends)");
    }
    AlongParams probe;
    (layer == Layer::Twist ? probe.twist : probe.scale) = out;
    if (Result<void> ok = validateAlong(probe); !ok) return ok.error();
    return out;
}

std::optional<Polyline> alongCurve(const Component& component, Layer layer) {
    if (layer != Layer::Twist && layer != Layer::Scale) return std::nullopt;
    const Polyline& f = alongFunction(component, layer);
    if (f.empty()) return std::nullopt;
    return alongToCanvas(f, alongSpan(component), layer);
}

Result<Component> applyStroke(const Component& component, const LayerTarget& target, const Polyline& stroke,
                              const StrokeEditOptions& options) {
    Result<void> kind = checkKind(component, target.layer);
    if (!kind) return kind.error();
    const char* what = toString(target.layer);
    if (stroke.points.size() < 2) {
        return fail("a ", what, " stroke needs at least 2 points, this one has ", stroke.points.size());
    }
    Result<void> strokeOk = validateCurve(stroke, what);
    if (!strokeOk) return strokeOk.error();

    Component edited = component;
    switch (target.layer) {
        case Layer::Profile:
        case Layer::YOffset:
        case Layer::ZOffset:
        case Layer::Bounding:
        case Layer::Central: {
            Polyline& curve = *plainCurve(edited, target.layer);
            Result<OversketchResult> drawn = oversketch(curve, stroke, options.snap);
            if (!drawn) return drawn.error();
            Polyline next = std::move(drawn->curve);
            if (target.layer == Layer::Profile) {
                if (drawn->kind == OversketchKind::NewCurve) {
                    next = closeIfEndsMeet(std::move(next), options.closeGap);
                }
            } else if (target.layer == Layer::Bounding) {
                next = closedShape(closeIfEndsMeet(std::move(next), options.closeGap));
            }
            const std::size_t minPoints = target.layer == Layer::Bounding ? 3 : 2;
            Result<void> ok = validateCurve(next, what, minPoints);
            if (!ok) return ok.error();
            if (target.layer == Layer::YOffset || target.layer == Layer::ZOffset) {
                Result<void> function = checkFunction(next, what);
                if (!function) return function.error();
            }
            curve = std::move(next);
            break;
        }
        case Layer::Twist:
        case Layer::Scale: {
            const AlongSpan span = alongSpan(component);
            const Polyline old = alongCurve(component, target.layer).value_or(Polyline{});
            Result<OversketchResult> drawn = oversketch(old, stroke, options.snap);
            if (!drawn) return drawn.error();
            Result<Polyline> function = alongFromCanvas(drawn->curve, span, target.layer);
            if (!function) return function.error();
            alongFunction(edited, target.layer) = std::move(*function);
            break;
        }
        case Layer::CrossSection: {
            auto& sections = sectionsOf(edited);
            const bool redraw = target.crossSection < sections.size();
            if (!redraw) {
                if (!(target.position >= 0.0f && target.position <= 1.0f)) {
                    return fail("a cross section is placed at a proportion of the arc from 0 to 1, not ",
                                target.position);
                }
                if (sections.size() >= kMaxCrossSections) {
                    return fail("a component can have at most ", kMaxCrossSections, " cross sections");
                }
            }
            const Polyline empty;
            const Polyline& old = redraw ? sections[target.crossSection].shape : empty;
            Result<OversketchResult> drawn = oversketch(old, stroke, options.snap);
            if (!drawn) return drawn.error();
            Result<Polyline> enclosed = enclosedShape(
                closeIfEndsMeet(std::move(drawn->curve), options.closeGap), what, "this stroke");
            if (!enclosed) return enclosed.error();
            Polyline shape = std::move(*enclosed);
            if (redraw) {
                sections[target.crossSection].shape = std::move(shape);
            } else {
                sections.push_back(CrossSectionKey{target.position, std::move(shape)});
            }
            break;
        }
        case Layer::Easing: {
            auto& keys = edited.track.keys;
            if (target.key + 1 >= keys.size()) {
                return fail("key ", target.key, " starts no segment to ease (the component has ", keys.size(),
                            " keys; the last key has no easing)");
            }
            Easing& easing = keys[target.key].easing;
            const Polyline old = easing.kind == EasingKind::Drawn ? easing.drawn : Polyline{};
            Result<OversketchResult> drawn = oversketch(old, stroke, options.snap);
            if (!drawn) return drawn.error();
            Easing next{EasingKind::Drawn, std::move(drawn->curve)};
            Result<void> ok = validateEasing(next);
            if (!ok) return ok.error();
            easing = std::move(next);
            break;
        }
    }

    if (validateComponent(component).ok()) {
        Result<void> ok = validateComponent(edited);
        if (!ok) return ok.error();
    }
    return edited;
}

Result<Component> clearLayer(const Component& component, const LayerTarget& target) {
    Result<void> kind = checkKind(component, target.layer);
    if (!kind) return kind.error();
    Component edited = component;
    switch (target.layer) {
        case Layer::Profile:
        case Layer::Bounding:
            return fail(
                "the ", toString(target.layer),
                " cannot be cleared, a component needs one; draw a new one away from the old to replace it");
        case Layer::YOffset:
        case Layer::ZOffset:
        case Layer::Central:
            *plainCurve(edited, target.layer) = Polyline{};
            break;
        case Layer::Twist:
        case Layer::Scale:
            alongFunction(edited, target.layer) = Polyline{};
            break;
        case Layer::CrossSection: {
            auto& sections = sectionsOf(edited);
            if (target.crossSection >= sections.size()) {
                return fail("there is no cross section ", target.crossSection, " to clear");
            }
            sections.erase(sections.begin() + static_cast<std::ptrdiff_t>(target.crossSection));
            break;
        }
        case Layer::Easing: {
            auto& keys = edited.track.keys;
            if (target.key + 1 >= keys.size()) return fail("key ", target.key, " starts no segment to ease");
            keys[target.key].easing.kind = EasingKind::Linear;
            break;
        }
    }
    return edited;
}

Component starterLathe(std::string name) {
    Component c;
    c.name = std::move(name);
    c.kind = ComponentKind::Lathe;
    c.lathe.profile.points = {{-1.0f, 0.05f}, {-0.8f, 0.5f}, {0.0f, 0.7f}, {0.8f, 0.4f}, {1.0f, 0.05f}};
    return c;
}

Component starterSweep(std::string name) {
    Component c;
    c.name = std::move(name);
    c.kind = ComponentKind::Sweep;
    constexpr int kPoints = 16;
    for (int i = 0; i < kPoints; ++i) {
        const float angle = 2.0f * 3.14159265f * static_cast<float>(i) / kPoints;
        c.sweep.bounding.points.push_back({std::cos(angle), 0.5f * std::sin(angle)});
    }
    c.sweep.bounding.closed = true;
    return c;
}

}  // namespace sf::editor
