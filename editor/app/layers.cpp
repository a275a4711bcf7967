#include "app/layers.hpp"

#include "app/stroke.hpp"

#include <sketchform/anim/easing.hpp>
#include <sketchform/geometry/function.hpp>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace sf::editor {
namespace {

constexpr std::array kLatheLayers{Layer::Profile, Layer::YOffset, Layer::ZOffset, Layer::CrossSection,
                                  Layer::Easing};
constexpr std::array kSweepLayers{Layer::Bounding, Layer::Central, Layer::CrossSection, Layer::Easing};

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
            Polyline shape = closedShape(closeIfEndsMeet(std::move(drawn->curve), options.closeGap));
            Result<void> ok = validateCurve(shape, what, 3);
            if (!ok) return ok.error();
            // Relative to the size, so float noise on a straight stroke does not count as an area.
            const double length = arcLength(shape);
            if (std::abs(signedArea(shape)) <= 1.0e-4 * length * length) {
                return fail("a cross section must enclose an area; this stroke is a straight line");
            }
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
