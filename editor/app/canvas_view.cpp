#include "app/canvas_view.hpp"

#include "app/edit.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/generate/sweep.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <utility>

namespace sf::editor {
namespace {

bool finite(glm::vec2 v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}

bool usable(glm::vec2 p) {
    return finite(p) && std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate;
}

}  // namespace

// --- CanvasView

void CanvasView::setViewport(glm::vec2 sizePixels) {
    if (!finite(sizePixels) || sizePixels.x <= 0.0f || sizePixels.y <= 0.0f) return;
    // The view is stored as its centre, so a resize keeps the middle of the drawing in the middle.
    viewport_ = sizePixels;
}

glm::vec2 CanvasView::toScreen(glm::vec2 canvas) const {
    const glm::vec2 half = 0.5f * viewport_;
    return {half.x + (canvas.x - centre_.x) * zoom_, half.y - (canvas.y - centre_.y) * zoom_};
}

glm::vec2 CanvasView::toCanvas(glm::vec2 screen) const {
    const glm::vec2 half = 0.5f * viewport_;
    return {centre_.x + (screen.x - half.x) / zoom_, centre_.y - (screen.y - half.y) / zoom_};
}

void CanvasView::clampCentre() {
    centre_ = glm::clamp(centre_, glm::vec2(-kMaxCoordinate), glm::vec2(kMaxCoordinate));
}

bool CanvasView::pan(glm::vec2 deltaPixels) {
    if (!finite(deltaPixels)) return false;
    // The content follows the mouse, so the centre moves the other way; screen y is flipped.
    centre_.x -= deltaPixels.x / zoom_;
    centre_.y += deltaPixels.y / zoom_;
    clampCentre();
    return true;
}

bool CanvasView::zoomAbout(glm::vec2 screen, float factor) {
    if (!finite(screen) || !std::isfinite(factor) || factor <= 0.0f) return false;
    const float next = std::clamp(zoom_ * factor, kMinCanvasZoom, kMaxCanvasZoom);
    if (next == zoom_) return false;
    // Solve toScreen(anchor) == screen for the centre at the new zoom.
    const glm::vec2 anchor = toCanvas(screen);
    const glm::vec2 half = 0.5f * viewport_;
    zoom_ = next;
    centre_ = {anchor.x - (screen.x - half.x) / zoom_, anchor.y + (screen.y - half.y) / zoom_};
    clampCentre();
    return true;
}

bool CanvasView::zoomWheel(glm::vec2 screen, float notches) {
    if (!std::isfinite(notches)) return false;
    // A trackpad can report a huge delta in one frame; 100 notches already span the whole zoom range
    // (1.2^76 is 1e6), and pow() of more could overflow to infinity.
    notches = std::clamp(notches, -100.0f, 100.0f);
    return zoomAbout(screen, std::pow(kWheelZoomStep, notches));
}

bool CanvasView::setView(glm::vec2 canvas, float zoom) {
    if (!usable(canvas) || !std::isfinite(zoom) || zoom <= 0.0f) return false;
    centre_ = canvas;
    zoom_ = std::clamp(zoom, kMinCanvasZoom, kMaxCanvasZoom);
    return true;
}

bool CanvasView::frame(std::span<const Polyline* const> curves, float marginPixels) {
    glm::vec2 lo(std::numeric_limits<float>::max());
    glm::vec2 hi(std::numeric_limits<float>::lowest());
    bool any = false;
    for (const Polyline* curve : curves) {
        if (!curve) continue;
        for (glm::vec2 p : curve->points) {
            if (!usable(p)) continue;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            any = true;
        }
    }
    if (!any) {
        centre_ = glm::vec2(0.0f);
        zoom_ = kDefaultCanvasZoom;
        return false;
    }
    if (!std::isfinite(marginPixels) || marginPixels < 0.0f) marginPixels = 0.0f;
    const glm::vec2 margin = glm::min(glm::vec2(marginPixels), 0.25f * viewport_);
    const glm::vec2 room = viewport_ - 2.0f * margin;
    const glm::vec2 extent = hi - lo;
    // An axis without extent puts no limit on the zoom; with neither, the zoom stays.
    float fit = std::numeric_limits<float>::max();
    if (extent.x > 0.0f) fit = std::min(fit, room.x / extent.x);
    if (extent.y > 0.0f) fit = std::min(fit, room.y / extent.y);
    if (fit != std::numeric_limits<float>::max()) zoom_ = std::clamp(fit, kMinCanvasZoom, kMaxCanvasZoom);
    centre_ = 0.5f * (lo + hi);
    return true;
}

// --- Grid

GridSpacing gridSpacing(float zoom) {
    if (!std::isfinite(zoom) || zoom <= 0.0f) zoom = kDefaultCanvasZoom;
    // Double precision so a step that lands exactly on the threshold (0.4 units at 100 px) is not
    // rejected by a rounding of 39.999998 px.
    const double target = static_cast<double>(kMinGridPixels) / static_cast<double>(zoom);
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    constexpr int kSteps[] = {1, 2, 5, 10};
    for (int step : kSteps) {
        const double spacing = step * decade;
        if (spacing * static_cast<double>(zoom) >= static_cast<double>(kMinGridPixels) * (1.0 - 1e-9)) {
            const int majorEvery = step == 2 ? 5 : step == 5 ? 2 : 10;
            return GridSpacing{static_cast<float>(spacing), majorEvery};
        }
    }
    return GridSpacing{static_cast<float>(10.0 * decade), 10};  // not reached: 10 * decade >= target
}

namespace {

std::vector<GridLine> linesBetween(double lo, double hi, const GridSpacing& grid) {
    std::vector<GridLine> lines;
    const double spacing = grid.spacing;
    const double first = std::ceil(lo / spacing);
    const double last = std::floor(hi / spacing);
    // A region is at most a few thousand pixels and lines are >= 40 px apart; more means a view the
    // clamps should have prevented, and drawing nothing beats drawing millions of lines.
    if (!(last >= first) || last - first > 10000.0) return lines;
    for (double k = first; k <= last; k += 1.0) {
        const auto index = static_cast<long long>(k);
        lines.push_back(GridLine{static_cast<float>(k * spacing), index % grid.majorEvery == 0});
    }
    return lines;
}

}  // namespace

GridLines gridLines(const CanvasView& view) {
    GridLines out;
    out.spacing = gridSpacing(view.zoom());
    const glm::vec2 topLeft = view.toCanvas({0.0f, 0.0f});
    const glm::vec2 bottomRight = view.toCanvas(view.viewport());
    out.vertical = linesBetween(topLeft.x, bottomRight.x, out.spacing);
    out.horizontal = linesBetween(bottomRight.y, topLeft.y, out.spacing);
    return out;
}

StrokeEditOptions strokeEditOptionsForPixelSize(float unitsPerPixel) {
    StrokeEditOptions options;
    if (!std::isfinite(unitsPerPixel) || unitsPerPixel <= 0.0f) return options;
    options.snap = kSnapPixels * unitsPerPixel;
    options.closeGap = kSnapPixels * unitsPerPixel;
    return options;
}

// --- StrokeRecorder

bool StrokeRecorder::add(const CanvasView& view, glm::vec2 screen, double time) {
    if (!finite(screen) || !std::isfinite(time)) return false;
    const glm::vec2 canvas = view.toCanvas(screen);
    if (!usable(canvas)) return false;
    if (!samples_.empty() && samples_.back().position == canvas) return false;
    if (samples_.size() >= kMaxStrokeSamples) return false;
    samples_.push_back(StrokeSample{canvas, time});
    if (glm::length(screen - pressScreen_) > kClickSlopPixels) moved_ = true;
    return true;
}

StrokeEvent StrokeRecorder::press(const CanvasView& view, glm::vec2 screen, double time) {
    if (active_ || !finite(screen) || !std::isfinite(time)) return StrokeEvent::Ignored;
    if (!usable(view.toCanvas(screen))) return StrokeEvent::Ignored;
    samples_.clear();
    moved_ = false;
    pressScreen_ = screen;
    active_ = true;
    add(view, screen, time);
    return StrokeEvent::Started;
}

StrokeEvent StrokeRecorder::move(const CanvasView& view, glm::vec2 screen, double time) {
    if (!active_) return StrokeEvent::Ignored;
    return add(view, screen, time) ? StrokeEvent::Extended : StrokeEvent::Ignored;
}

StrokeEnd StrokeRecorder::release(const CanvasView& view, glm::vec2 screen, double time) {
    StrokeEnd end;
    if (!active_) return end;
    // The stroke ends where the pen lifted, even when the sample budget is spent.
    if (!add(view, screen, time) && samples_.size() >= kMaxStrokeSamples && finite(screen) &&
        std::isfinite(time) && usable(view.toCanvas(screen))) {
        samples_.back() = StrokeSample{view.toCanvas(screen), time};
    }
    active_ = false;
    if (moved_ && samples_.size() >= 2) {
        end.event = StrokeEvent::Finished;
        end.samples = std::move(samples_);
    } else {
        end.event = StrokeEvent::Clicked;
    }
    samples_.clear();
    moved_ = false;
    return end;
}

StrokeEvent StrokeRecorder::cancel() {
    if (!active_) return StrokeEvent::Ignored;
    active_ = false;
    moved_ = false;
    samples_.clear();
    return StrokeEvent::Cancelled;
}

// --- Onion skins

OnionSkins onionSkins(const Component& component, const LayerTarget& target, float frame) {
    OnionSkins skins;
    const std::vector<Key>& keys = component.track.keys;
    if (keys.empty() || !std::isfinite(frame) || target.layer == Layer::Easing) return skins;
    const Key* previous = nullptr;
    const Key* next = nullptr;
    for (const Key& key : keys) {
        if (key.frame == frame) return skins;
        if (key.frame < frame && (!previous || key.frame > previous->frame)) previous = &key;
        if (key.frame > frame && (!next || key.frame < next->frame)) next = &key;
    }
    auto curveAt = [&](const Key& key) -> std::optional<Polyline> {
        const Component posed = withInputs(component, key.inputs);
        if (std::optional<Polyline> along = alongCurve(posed, target.layer)) return along;
        const Polyline* curve = layerCurve(posed, target);
        if (!curve) return std::nullopt;
        return *curve;
    };
    if (previous) {
        skins.previous = curveAt(*previous);
        skins.previousFrame = previous->frame;
    }
    if (next) {
        skins.next = curveAt(*next);
        skins.nextFrame = next->frame;
    }
    return skins;
}

std::vector<LayerSkins> allOnionSkins(const Component& component, const LayerTarget& active, float frame) {
    std::vector<LayerSkins> out;
    if (component.track.keys.empty()) return out;
    // Every key's cross sections, so one a later key adds still shows its skin.
    std::size_t sections = 0;
    for (const Key& key : component.track.keys) {
        const auto& keyed = component.kind == ComponentKind::Lathe ? key.inputs.lathe.crossSections
                                                                   : key.inputs.sweep.crossSections;
        sections = std::max(sections, keyed.size());
    }
    auto add = [&](const LayerTarget& target, bool isActive) {
        OnionSkins skins = onionSkins(component, target, frame);
        if (skins.previous || skins.next) out.push_back({target, std::move(skins), isActive});
    };
    for (const Layer layer : layersFor(component.kind)) {
        if (layer == Layer::Easing) continue;
        LayerTarget target;
        target.layer = layer;
        if (layer == Layer::CrossSection) {
            for (std::size_t i = 0; i < sections; ++i) {
                target.crossSection = i;
                add(target, active.layer == Layer::CrossSection && active.crossSection == i);
            }
        } else {
            add(target, active.layer == layer);
        }
    }
    return out;
}

// --- Legend

namespace {

std::size_t crossSectionCount(const Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.crossSections.size() : c.sweep.crossSections.size();
}

std::string layerPhrase(const Component* component, const LayerTarget& target) {
    char buffer[96];
    switch (target.layer) {
        case Layer::CrossSection:
            if (component && target.crossSection < crossSectionCount(*component)) {
                std::snprintf(buffer, sizeof buffer, "cross section %zu", target.crossSection + 1);
            } else {
                const float percent = std::isfinite(target.position) ? target.position * 100.0f : 0.0f;
                std::snprintf(buffer, sizeof buffer, "new cross section at %.0f%%",
                              static_cast<double>(percent));
            }
            return buffer;
        case Layer::Easing:
            std::snprintf(buffer, sizeof buffer, "easing from key %zu", target.key + 1);
            return buffer;
        default:
            return toString(target.layer);
    }
}

}  // namespace

std::string canvasLegend(const Component* component, const LayerTarget& target) {
    if (!component) {
        return target.layer == Layer::Profile ? "Drawing: profile of a new lathe" : "Nothing selected";
    }
    return "Drawing: " + layerPhrase(component, target) + " of " + component->name;
}

std::string canvasHint(const Component* component, const LayerTarget& target) {
    if (!component) {
        return target.layer == Layer::Profile ? "Draw a profile to make a lathe"
                                              : "Select a component, or choose the profile layer to draw a "
                                                "new lathe";
    }
    if (!hasLayer(component->kind, target.layer)) {
        return std::string("A ") + toString(component->kind) + " has no " + toString(target.layer) +
               ": choose another layer";
    }
    return {};
}

std::string uniqueComponentName(const Document& document, const std::string& base) {
    std::set<std::string> taken;
    for (const Component& c : document.components()) taken.insert(c.name);
    // At most size() names are taken, so one of the first size() + 1 numbers is free.
    for (std::size_t n = 1;; ++n) {
        std::string name = base + " " + std::to_string(n);
        if (!taken.count(name)) return name;
    }
}

// --- Committing a stroke

std::string strokeSnapHint(const LayerTarget& target, glm::vec2 pointer, float unitsPerPixel,
                           const StrokeSnap& snap) {
    std::string hint;
    if (snap.grid && std::isfinite(snap.gridSpacing) && snap.gridSpacing > 0.0f) {
        char text[64];
        std::snprintf(text, sizeof text, "Ctrl: snapping to the grid (%g)",
                      static_cast<double>(snap.gridSpacing));
        hint = text;
    }
    const bool nearAxis = std::isfinite(unitsPerPixel) && unitsPerPixel > 0.0f &&
                          std::abs(pointer.y) <= kAxisSnapPixels * unitsPerPixel;
    if (target.layer == Layer::Profile && nearAxis) {
        if (!hint.empty()) hint += "; ";
        hint += "on the axis: this end closes the lathe at a pole";
    }
    return hint;
}

namespace {
bool finite3(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

SceneScale sceneScale(const glm::vec3& target, float distance, float fovYDegrees) {
    SceneScale scene;
    scene.target = target;
    const float height = 2.0f * distance * std::tan(0.5f * fovYDegrees * std::numbers::pi_v<float> / 180.0f);
    if (std::isfinite(height) && height > 0.0f && finite3(target)) scene.viewHeight = height;
    if (!finite3(target)) scene.target = glm::vec3(0.0f);
    return scene;
}

float canvasZoomForScene(const SceneScale& scene, float canvasHeightPixels) {
    if (!(scene.viewHeight > 0.0f) || !std::isfinite(canvasHeightPixels) || canvasHeightPixels <= 0.0f) {
        return kDefaultCanvasZoom;
    }
    return std::clamp(canvasHeightPixels / scene.viewHeight, kMinCanvasZoom, kMaxCanvasZoom);
}

Component placedStarter(Component starter, const SceneScale& scene) {
    if (!(scene.viewHeight > 0.0f) || !std::isfinite(scene.viewHeight)) return starter;
    // The starters are about 2 units across (layers.hpp).
    const float s = std::clamp(kStarterViewFraction * scene.viewHeight / 2.0f, 1e-4f, 1e4f);
    for (Polyline* curve : {&starter.lathe.profile, &starter.sweep.bounding, &starter.sweep.central}) {
        for (glm::vec2& p : curve->points) p *= s;
    }
    starter.lathe.sampleLength *= s;
    starter.sweep.sampleLength *= s;
    starter.transform.translate = scene.target;
    return starter;
}

Result<StrokeCommit> commitStroke(EditorSession& session, ComponentId selected, const LayerTarget& target,
                                  float frame, std::span<const StrokeSample> samples, float unitsPerPixel,
                                  const StrokeSnap& snap, const glm::vec3& newAt) {
    if (!std::isfinite(unitsPerPixel) || unitsPerPixel <= 0.0f) {
        return fail("the canvas scale must be a positive number of units per pixel, not ", unitsPerPixel);
    }
    Result<Polyline> stroke = cleanStroke(samples, StrokeOptions::forPixelSize(unitsPerPixel));
    if (!stroke) return stroke.error();
    const StrokeEditOptions options = strokeEditOptionsForPixelSize(unitsPerPixel);
    StrokeCommit commit;
    if (snap.grid && std::isfinite(snap.gridSpacing) && snap.gridSpacing > 0.0f) {
        *stroke = snapToGrid(*stroke, snap.gridSpacing);
        if (stroke->size() < 2) {
            return fail("the stroke stays within one grid cell of ", snap.gridSpacing,
                        " (grid snapping is on): draw further, or zoom in for a finer grid");
        }
        commit.grid = true;
    }
    if (target.layer == Layer::Profile)
        commit.axis = snapEndsToAxis(*stroke, kAxisSnapPixels * unitsPerPixel);

    if (const Component* base = session.document().find(selected)) {
        const Component shown = shownAt(*base, frame);
        Result<Component> edited = applyStroke(shown, target, *stroke, options);
        if (!edited) return edited.error();
        const std::string label = std::string("Draw ") + toString(target.layer);
        if (target.layer == Layer::Easing) {
            // The easing lives in the track, not in the keyed inputs, so applyEdit (which keys inputs)
            // would drop it: the drawn segment goes straight to the component.
            Component next = *base;
            next.track = edited->track;
            Result<void> done = session.updateComponent(selected, std::move(next), label);
            if (!done) return done.error();
        } else {
            Result<void> done = applyEdit(session, selected, *edited, frame, label);
            if (!done) return done.error();
        }
        commit.component = selected;
        return commit;
    }

    if (target.layer != Layer::Profile) {
        return fail("nothing is selected to draw a ", toString(target.layer),
                    " into: select a component, or draw on the profile layer to make a new lathe");
    }
    // The starter's own profile is removed first: it is not shown on an empty canvas, so a stroke that
    // happened to start on it must not oversketch it.
    Component lathe = starterLathe(uniqueComponentName(session.document(), "Lathe"));
    lathe.lathe.profile = Polyline{};
    if (finite3(newAt)) lathe.transform.translate = newAt;
    Result<Component> drawn = applyStroke(lathe, LayerTarget{}, *stroke, options);
    if (!drawn) return drawn.error();
    // applyStroke validates only components that were valid before; this one had no profile.
    if (Result<void> ok = validateComponent(*drawn); !ok) return ok.error();
    Result<ComponentId> id = session.addComponent(std::move(*drawn), "Draw lathe");
    if (!id) return id.error();
    commit.component = *id;
    commit.created = true;
    return commit;
}

std::vector<glm::vec2> crossSectionAnchors(const Component& component) {
    const bool lathe = component.kind == ComponentKind::Lathe;
    const std::vector<CrossSectionKey>& sections =
        lathe ? component.lathe.crossSections : component.sweep.crossSections;
    std::vector<glm::vec2> anchors;
    if (sections.empty()) return anchors;
    Polyline curve;
    if (lathe) {
        curve = component.lathe.profile;
    } else if (!component.sweep.central.empty()) {
        curve = component.sweep.central;
    } else {
        Result<Polyline> folded = autoCentralCurve(component.sweep.bounding);
        if (!folded) return anchors;
        curve = std::move(*folded);
    }
    if (!validateCurve(curve, "curve").ok()) return anchors;
    const std::vector<double> cumulative = cumulativeLengths(curve);
    anchors.reserve(sections.size());
    for (const CrossSectionKey& section : sections) {
        const double position = std::isfinite(section.position) ? section.position : 0.0;
        anchors.push_back(pointAtProportion(curve, cumulative, position));
    }
    return anchors;
}

}  // namespace sf::editor
