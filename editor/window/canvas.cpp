#include "window/canvas.hpp"

#include "app/edit.hpp"
#include "app/reference.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace sf::editor {
namespace {

// Colours: the active layer bright, other layers the same hue faint, onion skins in two tints that
// read as "before" (warm) and "after" (cool), as in 2D animation packages.
constexpr ImU32 kGridMinor = IM_COL32(255, 255, 255, 16);
constexpr ImU32 kGridMajor = IM_COL32(255, 255, 255, 38);
constexpr ImU32 kAxisY = IM_COL32(120, 130, 150, 110);     // x = 0
constexpr ImU32 kLatheAxis = IM_COL32(230, 150, 70, 200);  // y = 0 as the axis of revolution
constexpr ImU32 kFunctionAxis = IM_COL32(120, 200, 230, 170);
constexpr ImU32 kPreviousSkin = IM_COL32(255, 110, 100, 120);
constexpr ImU32 kNextSkin = IM_COL32(100, 220, 150, 120);
constexpr ImU32 kPreviousSkinFaint = IM_COL32(255, 110, 100, 55);  // the other layers' skins
constexpr ImU32 kNextSkinFaint = IM_COL32(100, 220, 150, 55);
constexpr ImU32 kStroke = IM_COL32(255, 235, 90, 255);
constexpr ImU32 kText = IM_COL32(235, 235, 235, 255);
constexpr ImU32 kHintText = IM_COL32(235, 235, 235, 150);
constexpr ImU32 kAnchor = IM_COL32(255, 170, 60, 230);

// One wheel notch while adjusting the reference image.
constexpr float kReferenceWheelScale = 1.1f;
constexpr float kReferenceWheelDegrees = 5.0f;

constexpr float kBoldWidth = 2.5f;
constexpr float kFaintWidth = 1.25f;
constexpr float kSkinWidth = 1.5f;

ImU32 layerColour(Layer layer, bool active) {
    int r = 200, g = 200, b = 200;
    switch (layer) {
        case Layer::Profile:
        case Layer::Bounding:
            r = 235, g = 240, b = 255;
            break;
        case Layer::YOffset:
            r = 120, g = 230, b = 120;
            break;
        case Layer::ZOffset:
            r = 120, g = 170, b = 255;
            break;
        case Layer::Central:
            r = 240, g = 200, b = 120;
            break;
        case Layer::Twist:
            r = 255, g = 110, b = 150;
            break;
        case Layer::Scale:
            r = 110, g = 230, b = 230;
            break;
        case Layer::CrossSection:
            r = 255, g = 160, b = 80;
            break;
        case Layer::Easing:
            r = 230, g = 130, b = 230;
            break;
    }
    return IM_COL32(r, g, b, active ? 255 : 80);
}

// Maps canvas units to absolute screen pixels (the view works relative to the region).
struct ToPixels {
    const CanvasView& view;
    glm::vec2 origin;
    ImVec2 operator()(glm::vec2 canvas) const {
        const glm::vec2 s = view.toScreen(canvas) + origin;
        return {s.x, s.y};
    }
};

// ImDrawList uses 16-bit indices in Debian's build: one AddPolyline of more than ~16k points (four
// vertices a point when anti-aliased) would overflow them, so long curves go in chunks that share
// their end points. Points less than half a pixel from the last one drawn add nothing visible and are
// skipped, which keeps a million-sample stroke cheap at any zoom.
void drawCurve(ImDrawList* list, const ToPixels& map, const std::vector<glm::vec2>& points, bool closed,
               ImU32 colour, float thickness) {
    std::vector<ImVec2> pixels;
    pixels.reserve(points.size() + 1);
    for (glm::vec2 p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        const ImVec2 s = map(p);
        if (!pixels.empty()) {
            const float dx = s.x - pixels.back().x;
            const float dy = s.y - pixels.back().y;
            if (dx * dx + dy * dy < 0.25f) continue;
        }
        pixels.push_back(s);
    }
    if (pixels.size() == 1) {
        list->AddCircleFilled(pixels[0], thickness * 1.5f, colour);
        return;
    }
    if (pixels.size() < 2) return;
    if (closed && pixels.size() > 2) pixels.push_back(pixels.front());
    constexpr std::size_t kChunk = 4000;
    for (std::size_t start = 0; start + 1 < pixels.size(); start += kChunk - 1) {
        const std::size_t count = std::min(kChunk, pixels.size() - start);
        list->AddPolyline(&pixels[start], static_cast<int>(count), colour, 0, thickness);
    }
}

void drawCurve(ImDrawList* list, const ToPixels& map, const Polyline& curve, ImU32 colour, float thickness) {
    drawCurve(list, map, curve.points, curve.closed, colour, thickness);
}

std::size_t crossSectionCount(const Component& c) {
    return c.kind == ComponentKind::Lathe ? c.lathe.crossSections.size() : c.sweep.crossSections.size();
}

// Every curve the canvas shows for `shown`: its layers, each cross section, and the drawn easing of
// the active segment while the Easing layer is active (easing curves are drawn anywhere and would
// clutter the other layers).
struct ShownCurve {
    const Polyline* curve = nullptr;
    LayerTarget target;
    bool active = false;
    std::shared_ptr<const Polyline>
        owned;  // a twist or scale function mapped onto the canvas (curve points here)
};
std::vector<ShownCurve> shownCurves(const Component& shown, const LayerTarget& active) {
    std::vector<ShownCurve> out;
    for (Layer layer : layersFor(shown.kind)) {
        LayerTarget target;
        target.layer = layer;
        if (layer == Layer::CrossSection) {
            for (std::size_t i = 0; i < crossSectionCount(shown); ++i) {
                target.crossSection = i;
                const bool isActive = active.layer == Layer::CrossSection && active.crossSection == i;
                if (const Polyline* curve = layerCurve(shown, target))
                    out.push_back({curve, target, isActive, nullptr});
            }
        } else if (layer == Layer::Twist || layer == Layer::Scale) {
            if (std::optional<Polyline> along = alongCurve(shown, layer)) {
                auto owned = std::make_shared<const Polyline>(std::move(*along));
                out.push_back({owned.get(), target, active.layer == layer, owned});
            }
        } else if (layer == Layer::Easing) {
            if (active.layer != Layer::Easing) continue;
            target.key = active.key;
            if (const Polyline* curve = layerCurve(shown, target))
                out.push_back({curve, target, true, nullptr});
        } else if (const Polyline* curve = layerCurve(shown, target)) {
            out.push_back({curve, target, active.layer == layer, nullptr});
        }
    }
    return out;
}

void drawAxes(ImDrawList* list, const ToPixels& map, glm::vec2 origin, glm::vec2 size, const Component* shown,
              Layer active) {
    const ImVec2 zero = map({0.0f, 0.0f});
    const float right = origin.x + size.x;
    const float bottom = origin.y + size.y;
    if (zero.x >= origin.x && zero.x <= right) {
        list->AddLine({zero.x, origin.y}, {zero.x, bottom}, kAxisY, 1.0f);
    }
    if (shown && (active == Layer::Twist || active == Layer::Scale)) {
        // The along layers: t = 0 and t = 1 at the curve's ends, and the value's reference lines (twist 0;
        // scale 1 and 0).
        const AlongSpan span = alongSpan(*shown);
        for (const float x : {span.x0, span.x1}) {
            const float px = map({x, 0.0f}).x;
            list->AddLine({px, origin.y}, {px, bottom}, kFunctionAxis, 1.0f);
        }
        // Below the legend line, each label on the side of its line that has room.
        const float labelY = origin.y + 2.0f * ImGui::GetTextLineHeightWithSpacing();
        for (const auto& [x, text] :
             {std::pair{span.x0, "start (t = 0)"}, std::pair{span.x1, "end (t = 1)"}}) {
            const float px = map({x, 0.0f}).x;
            const float width = ImGui::CalcTextSize(text).x;
            const float left = px + 4.0f + width > right ? px - 4.0f - width : px + 4.0f;
            list->AddText({left, labelY}, kFunctionAxis, text);
        }
        const bool twist = active == Layer::Twist;
        const std::pair<float, const char*> lines[] = {
            {0.0f, twist ? "twist 0 (one unit up: a full turn)" : "scale 0"}, {1.0f, twist ? "" : "scale 1"}};
        for (const auto& [value, text] : lines) {
            if (*text == '\0') continue;
            const float y = map({0.0f, value}).y;
            if (y < origin.y || y > bottom) continue;
            list->AddLine({origin.x, y}, {right, y}, kFunctionAxis, 1.5f);
            const ImVec2 textSize = ImGui::CalcTextSize(text);
            list->AddText({right - textSize.x - 8.0f, y - textSize.y - 2.0f}, kFunctionAxis, text);
        }
        return;
    }
    if (zero.y < origin.y || zero.y > bottom) return;
    const bool function = active == Layer::YOffset || active == Layer::ZOffset || active == Layer::Easing;
    const bool lathe = !shown || shown->kind == ComponentKind::Lathe;  // a new stroke makes a lathe
    ImU32 colour = kAxisY;
    const char* label = nullptr;
    if (function) {
        colour = kFunctionAxis;
        label = active == Layer::Easing ? "easing: read between the curve's ends" : "f(x) = 0";
    } else if (lathe) {
        colour = kLatheAxis;
        label = "axis of revolution (x)";
    }
    list->AddLine({origin.x, zero.y}, {right, zero.y}, colour, function || lathe ? 1.5f : 1.0f);
    if (label) {
        const ImVec2 textSize = ImGui::CalcTextSize(label);
        list->AddText({right - textSize.x - 8.0f, zero.y - textSize.y - 2.0f}, colour, label);
    }
}

void drawGrid(ImDrawList* list, const CanvasView& view, const ToPixels& map, glm::vec2 origin,
              glm::vec2 size) {
    const GridLines grid = gridLines(view);
    for (const GridLine& line : grid.vertical) {
        const float x = map({line.at, 0.0f}).x;
        list->AddLine({x, origin.y}, {x, origin.y + size.y}, line.major ? kGridMajor : kGridMinor, 1.0f);
    }
    for (const GridLine& line : grid.horizontal) {
        const float y = map({0.0f, line.at}).y;
        list->AddLine({origin.x, y}, {origin.x + size.x, y}, line.major ? kGridMajor : kGridMinor, 1.0f);
    }
    // The scale bar: one grid step long, labelled with its length in model units.
    char scale[64];
    std::snprintf(scale, sizeof scale, "%g unit%s (grid)", static_cast<double>(grid.spacing.spacing),
                  grid.spacing.spacing == 1.0f ? "" : "s");
    const float lineHeight = ImGui::GetTextLineHeight();
    const float barY = origin.y + size.y - 0.5f * lineHeight - 6.0f;
    const float barX = origin.x + 8.0f;
    const float barLength = grid.spacing.spacing * view.zoom();
    list->AddLine({barX, barY}, {barX + barLength, barY}, kHintText, 2.0f);
    for (const float x : {barX, barX + barLength})
        list->AddLine({x, barY - 4.0f}, {x, barY + 4.0f}, kHintText, 2.0f);
    list->AddText({barX + barLength + 8.0f, origin.y + size.y - lineHeight - 6.0f}, kHintText, scale);
}

// The canvas view's reference image when it is shown and its pixels are ready; else null.
const ReferenceImage* shownReference(const EditorState& state) {
    const ReferenceView view = referenceViewFor(state.selectedComponent());
    const ReferenceImage& image = state.session.document().references()[view];
    const ReferenceShown& shown = state.referenceShown[static_cast<std::size_t>(view)];
    if (image.empty() || !image.visible || !shown.ready || shown.path != image.path) return nullptr;
    return &image;
}

// The picture itself is the app's layer under the canvas (App::referenceLayer, composed on the CPU);
// the canvas marks its outline while it is being adjusted.
void drawReferenceOutline(ImDrawList* list, const ToPixels& map, const EditorState& state) {
    const ReferenceImage* image = shownReference(state);
    if (!image || !state.adjustReference) return;
    const ReferenceShown& shown =
        state.referenceShown[static_cast<std::size_t>(referenceViewFor(state.selectedComponent()))];
    const std::array<glm::vec2, 4> corners = referenceCorners(*image, shown.aspect);
    std::array<ImVec2, 4> outline{};
    for (std::size_t i = 0; i < 4; ++i) outline[i] = map(corners[i]);
    list->AddPolyline(outline.data(), 4, kAnchor, ImDrawFlags_Closed, 1.5f);
}

}  // namespace

void Canvas::frameShown(const EditorState& state) {
    std::vector<const Polyline*> curves;
    Component shown;
    // Kept until the framing is done: a twist or scale curve is owned by its ShownCurve.
    std::vector<ShownCurve> shownList;
    if (const Component* selected = state.selectedComponent()) {
        shown = shownAt(*selected, state.keyFrame());
        shownList = shownCurves(shown, state.layer);
        for (const ShownCurve& c : shownList) curves.push_back(c.curve);
    }
    // The picture being traced is framed with the curves (alone when there are none).
    Polyline outline;
    if (const ReferenceImage* image = shownReference(state)) {
        outline = referenceOutline(
            *image,
            state.referenceShown[static_cast<std::size_t>(referenceViewFor(state.selectedComponent()))]
                .aspect);
        curves.push_back(&outline);
    }
    if (curves.empty()) {
        view_.setView({0.0f, 0.0f}, canvasZoomForScene(state.scene, view_.viewport().y));
        return;
    }
    view_.frame(curves);
}

namespace {

// A mirror's shape is its source's (scene/document.hpp): a stroke on it would be lost, so it is refused
// with the place to draw instead. True when the selection is a mirror (and the report was made).
bool refuseMirror(EditorState& state) {
    const Document& doc = state.session.document();
    const Component* selected = doc.find(state.selected);
    if (!selected || selected->mirrorOf == kNoComponent) return false;
    const Component* source = doc.find(selected->mirrorOf);
    const std::string sourceName = source ? source->name : std::string("its source");
    state.report(selected->name + " mirrors " + sourceName + ": draw on " + sourceName, true);
    return true;
}

}  // namespace

void Canvas::finishStroke(EditorState& state, glm::vec2 mouse) {
    StrokeEnd end = recorder_.release(view_, mouse, ImGui::GetTime());
    if (end.event != StrokeEvent::Finished) return;  // a click: nothing to draw
    if (refuseMirror(state)) return;                 // the selection became a mirror mid-stroke (an undo)
    const StrokeSnap snap{ImGui::GetIO().KeyCtrl, gridLines(view_).spacing.spacing};
    Result<StrokeCommit> done = commitStroke(state.session, state.selected, state.layer, state.keyFrame(),
                                             end.samples, view_.unitsPerPixel(), snap, state.scene.target);
    if (!done) {
        state.report(done.error().message, true);
        return;
    }
    state.selected = done->component;
    framedFor_ = done->component;  // the lathe was drawn where the artist is looking: keep the view
    const Component* c = state.session.document().find(done->component);
    const std::string name = c ? c->name : std::string("the component");
    std::string snapped;
    if (done->grid) snapped += ", on the grid";
    if (done->axis.start && done->axis.end) {
        snapped += ", both ends on the axis (closed at poles)";
    } else if (done->axis.start || done->axis.end) {
        snapped +=
            std::string(", its ") + (done->axis.start ? "start" : "end") + " on the axis (closed at a pole)";
    }
    if (done->created) {
        state.report("Drew a profile" + snapped + ": made " + name);
    } else {
        state.report(std::string("Drew the ") + toString(state.layer.layer) + " of " + name + snapped);
    }
}

void Canvas::cancelStroke(EditorState& state) {
    if (!recorder_.active()) return;
    recorder_.cancel();
    drawing_ = false;
    state.report("Stroke cancelled");
}

void Canvas::handleInput(EditorState& state, glm::vec2 mouse, bool mouseValid, bool hovered) {
    ImGuiIO& io = ImGui::GetIO();
    const double now = ImGui::GetTime();

    // Cancelling comes first, so a second button pressed mid-stroke never reaches the release below.
    if (recorder_.active()) {
        const bool otherButton = io.MouseClicked[1] || io.MouseClicked[2];
        const bool focusLost =
            io.AppFocusLost || !ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
        const bool escape = ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false);
        if (otherButton || focusLost || escape) {
            recorder_.cancel();
            if (escape || otherButton) state.report("Stroke cancelled");
        }
    }

    // Adjusting the reference image (EditorState::adjustReference): a left drag moves it instead of
    // drawing, as one undo step; Escape puts it back.
    const bool adjustable = state.adjustReference && shownReference(state) != nullptr;
    const ReferenceView referenceView = referenceViewFor(state.selectedComponent());
    const auto setReference = [&](const ReferenceImage& image, const char* label) {
        References references = state.session.document().references();
        references[referenceView] = image;
        if (Result<void> set = state.session.setReferences(references, label); !set) {
            state.report(set.error().message, true);
        }
    };
    if (adjusting_) {
        const ReferenceImage* image = shownReference(state);
        if (!state.session.editing()) {
            adjusting_ = false;  // an undo during the drag cancelled its edit: the drag is over
        } else if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
            state.session.cancel();
            adjusting_ = false;
        } else if (!io.MouseDown[0] || !image) {
            state.session.commit();  // released, or the picture hidden or removed meanwhile (kept so)
            adjusting_ = false;
        } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            const glm::vec2 delta{io.MouseDelta.x * view_.unitsPerPixel(),
                                  -io.MouseDelta.y * view_.unitsPerPixel()};
            setReference(movedReference(*image, delta), "Move reference image");
        }
    }

    // Starting: a left press draws, unless Alt turns it into a pan (or the reference image is being
    // adjusted); a middle press pans.
    if (hovered && mouseValid && !recorder_.active() && !panning_ && !adjusting_) {
        if (io.MouseClicked[0] && io.KeyAlt) {
            panning_ = true;
        } else if (io.MouseClicked[0] && adjustable) {
            adjusting_ = state.session.begin("Move reference image").ok();
        } else if (io.MouseClicked[0]) {
            if (!refuseMirror(state)) recorder_.press(view_, mouse, now);
        } else if (io.MouseClicked[2]) {
            panning_ = true;
        }
    }
    if (hovered && io.MouseDoubleClicked[2]) frameRequest_ = true;

    if (panning_) {
        if (io.MouseDown[0] || io.MouseDown[2]) {
            view_.pan({io.MouseDelta.x, io.MouseDelta.y});
        } else {
            panning_ = false;
        }
    }

    if (recorder_.active()) {
        // A release may come with a last movement; the release position ends the stroke either way.
        if (io.MouseReleased[0] || !io.MouseDown[0]) {
            finishStroke(state, mouseValid ? mouse : glm::vec2(std::nanf("")));
        } else if (mouseValid) {
            recorder_.move(view_, mouse, now);
        }
    }

    if (hovered && mouseValid && io.MouseWheel != 0.0f) {
        const ReferenceImage* wheeled = adjustable && !adjusting_ ? shownReference(state) : nullptr;
        if (wheeled) {
            // The wheel scales the picture about the pointer (Shift: turns it) instead of zooming.
            const glm::vec2 about = view_.toCanvas(mouse);
            const ReferenceImage image = *wheeled;
            if (io.KeyShift) {
                setReference(rotatedReference(image, about, kReferenceWheelDegrees * io.MouseWheel),
                             "Rotate reference image");
            } else {
                setReference(scaledReference(image, about, std::pow(kReferenceWheelScale, io.MouseWheel)),
                             "Scale reference image");
            }
        } else {
            view_.zoomWheel(mouse, io.MouseWheel);
        }
    }

    const bool canvasHasKeys =
        (hovered || ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) && !io.WantTextInput;
    if (canvasHasKeys && ImGui::IsKeyPressed(GLFW_KEY_HOME, false)) frameRequest_ = true;

    drawing_ = recorder_.active();
}

void Canvas::draw(EditorState& state) {
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    // InvisibleButton asserts on a zero size (a collapsed or minimised window): keep one pixel.
    const ImVec2 regionSize{std::max(avail.x, 1.0f), std::max(avail.y, 1.0f)};
    const glm::vec2 origin{cursor.x, cursor.y};
    const glm::vec2 size{regionSize.x, regionSize.y};
    view_.setViewport(size);

    ImGui::InvisibleButton("##canvas", regionSize,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();

    const ImGuiIO& io = ImGui::GetIO();
    const bool mouseValid = ImGui::IsMousePosValid();
    const glm::vec2 mouse = glm::vec2(io.MousePos.x, io.MousePos.y) - origin;
    handleInput(state, mouse, mouseValid, hovered);

    // Selecting a component in another panel brings it into view (it may be anywhere on the canvas).
    const Component* selected = state.selectedComponent();
    if (selected && selected->id != framedFor_) {
        frameRequest_ = true;
        framedFor_ = selected->id;
    }
    // With nothing selected (at the start, or after a deselect) the canvas shows the scene's scale: a
    // stroke across a third of it makes something a third of the viewport's height, at its target.
    if (!selected && (framedFor_ != kNoComponent || !framedScene_)) {
        frameRequest_ = true;
        framedFor_ = kNoComponent;
        framedScene_ = true;
    }
    if (frameRequest_) {
        frameShown(state);
        frameRequest_ = false;
    }

    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 end{cursor.x + regionSize.x, cursor.y + regionSize.y};
    list->PushClipRect(cursor, end, true);
    // No background quad and no picture: the app clears the canvas's rectangle to kCanvasBackground, or
    // copies the picture layer (with that background) into it (canvas.hpp).
    const ToPixels map{view_, origin};
    drawReferenceOutline(list, map, state);

    drawGrid(list, view_, map, origin, size);

    Component shown;
    if (selected) shown = shownAt(*selected, state.keyFrame());
    drawAxes(list, map, origin, size, selected ? &shown : nullptr, state.layer.layer);

    if (selected) {
        if (state.preferences.onionSkins && !selected->track.keys.empty()) {
            // Every layer's skins faintly (the preference limits them to the active one), the active
            // layer's over them at full strength.
            const std::vector<LayerSkins> layers = allOnionSkins(*selected, state.layer, state.keyFrame());
            for (const bool activePass : {false, true}) {
                for (const LayerSkins& l : layers) {
                    if (l.active != activePass || (!l.active && !state.preferences.onionSkinsAllLayers))
                        continue;
                    const float width = l.active ? kSkinWidth : kFaintWidth;
                    const ImU32 previous = l.active ? kPreviousSkin : kPreviousSkinFaint;
                    const ImU32 next = l.active ? kNextSkin : kNextSkinFaint;
                    if (l.skins.previous) drawCurve(list, map, *l.skins.previous, previous, width);
                    if (l.skins.next) drawCurve(list, map, *l.skins.next, next, width);
                }
            }
        }
        // Faint layers first so the active one is drawn over them.
        const std::vector<ShownCurve> curves = shownCurves(shown, state.layer);
        for (const ShownCurve& c : curves) {
            if (!c.active) drawCurve(list, map, *c.curve, layerColour(c.target.layer, false), kFaintWidth);
        }
        for (const ShownCurve& c : curves) {
            if (c.active) drawCurve(list, map, *c.curve, layerColour(c.target.layer, true), kBoldWidth);
        }
        // Where each cross section is keyed along the generating curve, numbered as the layer list
        // counts them.
        const std::vector<glm::vec2> anchors = crossSectionAnchors(shown);
        for (std::size_t i = 0; i < anchors.size(); ++i) {
            const ImVec2 at = map(anchors[i]);
            const bool isActive = state.layer.layer == Layer::CrossSection && state.layer.crossSection == i;
            list->AddCircle(at, isActive ? 6.0f : 4.0f, kAnchor, 0, isActive ? 2.0f : 1.0f);
            char number[24];
            std::snprintf(number, sizeof number, "%zu", i + 1);
            list->AddText({at.x + 6.0f, at.y - 18.0f}, kAnchor, number);
        }
    }

    if (recorder_.active() && recorder_.moved()) {
        const std::vector<StrokeSample>& samples = recorder_.samples();
        std::vector<glm::vec2> points;
        points.reserve(samples.size());
        for (const StrokeSample& s : samples) points.push_back(s.position);
        drawCurve(list, map, points, false, kStroke, 2.0f);
    }

    // The legend and the hint, top left.
    const std::string legend = canvasLegend(selected, state.layer);
    std::string hint = canvasHint(selected, state.layer);
    if (recorder_.active() && hint.empty()) {
        // While drawing: what the stroke snaps to where the pen is (the axis, the grid).
        const glm::vec2 pen = view_.toCanvas(glm::vec2(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y) -
                                             glm::vec2(cursor.x, cursor.y));
        hint = strokeSnapHint(state.layer, pen, view_.unitsPerPixel(),
                              StrokeSnap{ImGui::GetIO().KeyCtrl, gridLines(view_).spacing.spacing});
    }
    if (state.adjustReference && hint.empty()) {
        hint = shownReference(state) ? "Adjusting the picture: drag moves, wheel scales, Shift+wheel turns"
                                     : "Adjusting the picture: this view has none shown (Shift+R shows it)";
    }
    const ImVec2 legendAt{cursor.x + 8.0f, cursor.y + 6.0f};
    list->AddText(legendAt, kText, legend.c_str());
    if (!hint.empty()) {
        list->AddText({legendAt.x, legendAt.y + ImGui::GetTextLineHeightWithSpacing()}, kHintText,
                      hint.c_str());
    }
    list->PopClipRect();
}

}  // namespace sf::editor
