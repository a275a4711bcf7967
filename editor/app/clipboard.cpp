#include "app/clipboard.hpp"

#include <sketchform/anim/easing.hpp>
#include <sketchform/geometry/function.hpp>

#include <cmath>
#include <utility>

namespace sf::editor {

namespace {

Result<Polyline> asFunction(const Polyline& curve, const char* what) {
    Polyline open = curve;
    open.closed = false;
    Result<PiecewiseFunction> f = PiecewiseFunction::create(open);
    if (!f) return fail("a ", what, " is a function y = f(x): ", f.error().message);
    return Polyline{f->points(), false};
}

std::vector<CrossSectionKey>& sectionsOf(Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.crossSections : c.sweep.crossSections;
}

}  // namespace

Result<CurveClipboard> copyCurve(const Component& component, const LayerTarget& target) {
    if (!hasLayer(component.kind, target.layer)) {
        return fail("a ", toString(component.kind), " has no ", toString(target.layer), " to copy");
    }
    if (std::optional<Polyline> along = alongCurve(component, target.layer)) {
        return CurveClipboard{std::move(*along), target.layer};
    }
    const Polyline* curve = layerCurve(component, target);
    if (target.layer == Layer::Easing && curve) {
        const auto& keys = component.track.keys;
        if (keys[target.key].easing.kind != EasingKind::Drawn) curve = nullptr;
    }
    if (!curve)
        return fail("the ", toString(target.layer), " layer of ", component.name, " has no curve to copy");
    return CurveClipboard{*curve, target.layer};
}

Result<Component> pasteCurve(const Component& component, const LayerTarget& target,
                             const CurveClipboard& clipboard) {
    const char* what = toString(target.layer);
    if (!hasLayer(component.kind, target.layer)) {
        return fail("a ", toString(component.kind), " has no ", what, " layer to paste into");
    }
    if (Result<void> ok = validateCurve(clipboard.curve, "copied curve"); !ok) return ok.error();
    Component edited = component;
    switch (target.layer) {
        case Layer::Profile:
            edited.lathe.profile = clipboard.curve;
            break;
        case Layer::Central: {
            Polyline open = clipboard.curve;
            open.closed = false;
            edited.sweep.central = std::move(open);
            break;
        }
        case Layer::YOffset:
        case Layer::ZOffset: {
            Result<Polyline> f = asFunction(clipboard.curve, what);
            if (!f) return f.error();
            (target.layer == Layer::YOffset ? edited.lathe.yOffset : edited.lathe.zOffset) = std::move(*f);
            break;
        }
        case Layer::Twist:
        case Layer::Scale: {
            Result<Polyline> f = alongFromCanvas(clipboard.curve, alongSpan(component), target.layer);
            if (!f) return f.error();
            AlongParams& along =
                component.kind == ComponentKind::Lathe ? edited.lathe.along : edited.sweep.along;
            (target.layer == Layer::Twist ? along.twist : along.scale) = std::move(*f);
            break;
        }
        case Layer::Bounding:
        case Layer::CrossSection: {
            Result<Polyline> enclosed = enclosedShape(clipboard.curve, what, "the copied curve");
            if (!enclosed) return enclosed.error();
            Polyline shape = std::move(*enclosed);
            if (target.layer == Layer::Bounding) {
                edited.sweep.bounding = std::move(shape);
                break;
            }
            auto& sections = sectionsOf(edited);
            if (target.crossSection < sections.size()) {
                sections[target.crossSection].shape = std::move(shape);
            } else {
                if (!(target.position >= 0.0f && target.position <= 1.0f)) {
                    return fail("a cross section is placed at a proportion of the arc from 0 to 1, not ",
                                target.position);
                }
                if (sections.size() >= kMaxCrossSections) {
                    return fail("a component can have at most ", kMaxCrossSections, " cross sections");
                }
                sections.push_back(CrossSectionKey{target.position, std::move(shape)});
            }
            break;
        }
        case Layer::Easing: {
            auto& keys = edited.track.keys;
            if (target.key + 1 >= keys.size()) {
                return fail("key ", target.key, " starts no segment to ease (the component has ", keys.size(),
                            " keys)");
            }
            Result<Polyline> f = asFunction(clipboard.curve, what);
            if (!f) return f.error();
            Easing next{EasingKind::Drawn, std::move(*f)};
            if (Result<void> ok = validateEasing(next); !ok) return ok.error();
            keys[target.key].easing = std::move(next);
            break;
        }
    }
    if (validateComponent(component).ok()) {
        if (Result<void> ok = validateComponent(edited); !ok) return ok.error();
    }
    return edited;
}

}  // namespace sf::editor
