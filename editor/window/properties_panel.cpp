// window/properties_panel.cpp: the selected component's properties and the canvas layer picker
// (window/panels.hpp, drawPropertiesPanel).
//
// Every value is read from shownAt(component, state.keyFrame()) each frame and written back with
// applyEdit at that frame, so an animated component is keyed where it is edited (app/edit.hpp). The
// fields that are not keyed (name, constant topology) change the component itself through
// EditorSession::updateComponent, so editing them on an in-between frame does not add a key.
//
// One widget interaction is one undo step: the press opens an edit (session.begin), every change of
// the drag joins it, the release commits it (nothing is recorded when the value did not change). Some
// changes come without a press on the widget itself (the colour picker's pop-up, keyboard navigation):
// they open the edit on their first change, and the end of the panel commits whatever this panel opened
// once no widget is active any more, so an edit is never left open when its widget disappears (the
// selection changed mid-drag).
//
// A mirror (scene/document.hpp) shows its name, its appearance and a "Mirror of <source>" section (the
// axis, edited with updateComponent as one step, and "Detach", app/edit.hpp's detachMirror); its shape,
// transform, animation and layers are its source's, so those widgets are not drawn for it.
#include "window/panels.hpp"

#include "app/edit.hpp"
#include "app/gradient.hpp"
#include "app/layers.hpp"

#include <sketchform/generate/along.hpp>
#include <sketchform/render/image.hpp>

#include <imgui.h>
#include <imgui_stdlib.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <utility>

namespace sf::editor {
namespace {

// Ranges of the drags: wide enough for any model, narrow enough that a drag stays controllable. The
// session refuses what would not validate inside them (a sample length whose mesh passes the vertex
// limit, a zero scale), keeping the last good value.
constexpr float kMinSampleLength = 0.001f;
constexpr float kMaxSampleLength = 10.0f;
constexpr float kMaxLean = 5.0f;
constexpr float kMaxTranslate = 1.0e6f;  // validateComponent's limits
constexpr float kMaxRotate = 1.0e5f;
constexpr float kMaxScale = 1.0e3f;

PanelEdit g_edit;  // this panel's drag in progress

// Records a widget's change of the component (see the top of the file) for the widget just drawn.
void editWidget(EditorState& state, ComponentId id, const Component& edited, bool changed,
                const char* label) {
    if (ImGui::IsItemActivated()) g_edit.begin(state, label);
    if (changed) {
        g_edit.begin(state, label);
        if (Result<void> done = applyEdit(state.session, id, edited, state.keyFrame(), label); !done) {
            state.report(done.error().message, true);
        }
    }
    if (ImGui::IsItemDeactivated()) g_edit.end(state);
}

// The same for a field that is not keyed: `edited` is the component itself (not its pose).
void editBase(EditorState& state, ComponentId id, Component edited, bool changed, const char* label) {
    if (ImGui::IsItemActivated()) g_edit.begin(state, label);
    if (changed) {
        g_edit.begin(state, label);
        if (Result<void> done = state.session.updateComponent(id, std::move(edited), label); !done) {
            state.report(done.error().message, true);
        }
    }
    if (ImGui::IsItemDeactivated()) g_edit.end(state);
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A number typed into a drag (Ctrl+click) can be "nan"; ImGui's clamp lets NaN through.
bool refuseNonFinite(EditorState& state, bool changed, bool ok, const char* what) {
    if (changed && !ok) {
        state.report(std::string{what} + " must be a finite number; the last good value is kept", true);
        return false;
    }
    return changed;
}

void drawNothingSelected(EditorState& state) {
    ImGui::TextDisabled("Nothing selected.");
    ImGui::TextWrapped("Select a component in the list or the viewport, or make one:");
    if (ImGui::Button("New lathe")) state.request(Action::NewLathe);
    ImGui::SameLine();
    if (ImGui::Button("New sweep")) state.request(Action::NewSweep);
}

// The name field keeps its text while it is being typed in; otherwise it shows the component's name.
struct NameField {
    ComponentId id = kNoComponent;
    std::string text;
    bool active = false;  // the field was active last frame
};
NameField g_name;

void drawName(EditorState& state, const Component& shown) {
    if (g_name.id != shown.id || !g_name.active) g_name = NameField{shown.id, shown.name, false};
    ImGui::InputText("Name", &g_name.text);
    g_name.active = ImGui::IsItemActive();
    if (!ImGui::IsItemDeactivatedAfterEdit()) return;
    const Component* base = state.session.document().find(shown.id);
    if (!base) return;
    if (g_name.text.empty()) {
        state.report("a component needs a name; '" + base->name + "' kept its name", true);
    } else if (g_name.text != base->name) {
        Component renamed = *base;
        renamed.name = g_name.text;
        if (Result<void> done = state.session.updateComponent(shown.id, std::move(renamed), "Rename");
            !done) {
            state.report(done.error().message, true);
        }
    }
}

void drawAppearance(EditorState& state, const Component& shown) {
    const ComponentId id = shown.id;
    {
        Component edited = shown;
        bool changed = ImGui::ColorEdit3("Colour", &edited.colour.x, ImGuiColorEditFlags_Float);
        changed = refuseNonFinite(state, changed, finite(edited.colour), "a colour");
        edited.colour = glm::clamp(edited.colour, glm::vec3{0.0f}, glm::vec3{1.0f});
        editWidget(state, id, edited, changed, "Colour");
    }
    {
        Component edited = shown;
        const bool changed = ImGui::Checkbox("Visible", &edited.visible);
        editWidget(state, id, edited, changed, edited.visible ? "Show" : "Hide");
    }
}

// The colour gradient along the length (generate/params.hpp, AlongParams::colours; app/gradient.hpp):
// a strip showing it, a marker under each stop. Clicking the strip away from a marker adds a stop there
// (of the colour already there), dragging a marker moves its stop (never past its neighbours); the
// selected stop's colour and position are edited below the strip. Keyed like every input.
struct GradientSelection {
    ComponentId id = kNoComponent;
    std::size_t stop = 0;
};
GradientSelection g_stop;

ImU32 displayColour(const glm::vec3& c) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(encodeSrgb(c.r), encodeSrgb(c.g), encodeSrgb(c.b), 1.0f));
}

void drawGradient(EditorState& state, const Component& shown) {
    const ComponentId id = shown.id;
    const bool isLathe = shown.kind == ComponentKind::Lathe;
    const std::vector<ColourStop>& stops = isLathe ? shown.lathe.along.colours : shown.sweep.along.colours;
    auto withStops = [&](std::vector<ColourStop> next) {
        Component edited = shown;
        (isLathe ? edited.lathe.along.colours : edited.sweep.along.colours) = std::move(next);
        return edited;
    };
    if (stops.empty()) {
        Component edited = withStops(startGradient(shown.colour));
        edited.colour = glm::vec3(1.0f);  // the gradient multiplies it: its stops now hold the colour
        const bool changed = ImGui::Button("Add a colour gradient");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("Colours along the length of the %s (drawn, exported as vertex colours)",
                              isLathe ? "profile" : "central curve");
        }
        editWidget(state, id, edited, changed, "Colour gradient");
        return;
    }
    if (g_stop.id != id || g_stop.stop >= stops.size()) g_stop = {id, 0};

    ImGui::TextUnformatted("Colour along the length");
    const float width = std::max(ImGui::CalcItemWidth(), 40.0f);
    const float height = ImGui::GetFrameHeight();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* list = ImGui::GetWindowDrawList();
    auto xOf = [&](float t) { return at.x + t * width; };
    // Flat before the first stop and after the last, linear between.
    list->AddRectFilled(at, {xOf(stops.front().position), at.y + height},
                        displayColour(stops.front().colour));
    for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
        // Subdivided so the sRGB display of a linear blend reads as it renders.
        constexpr int kSteps = 8;
        for (int k = 0; k < kSteps; ++k) {
            const float span = stops[i + 1].position - stops[i].position;
            const float a = stops[i].position + span * static_cast<float>(k) / kSteps;
            const float b = stops[i].position + span * static_cast<float>(k + 1) / kSteps;
            const ImU32 ca = displayColour(gradientColour(stops, a)),
                        cb = displayColour(gradientColour(stops, b));
            list->AddRectFilledMultiColor({xOf(a), at.y}, {xOf(b), at.y + height}, ca, cb, cb, ca);
        }
    }
    list->AddRectFilled({xOf(stops.back().position), at.y}, {at.x + width, at.y + height},
                        displayColour(stops.back().colour));
    for (std::size_t i = 0; i < stops.size(); ++i) {
        const float x = xOf(stops[i].position);
        const ImU32 marker = i == g_stop.stop ? IM_COL32(255, 170, 60, 255) : IM_COL32(230, 230, 230, 255);
        list->AddTriangleFilled({x, at.y + height}, {x - 6.0f, at.y + height + 9.0f},
                                {x + 6.0f, at.y + height + 9.0f}, marker);
    }
    ImGui::InvisibleButton("gradient strip", {width, height + 10.0f});
    const float mouseT = std::clamp((ImGui::GetIO().MousePos.x - at.x) / width, 0.0f, 1.0f);
    {
        std::vector<ColourStop> next = stops;
        bool changed = false;
        if (ImGui::IsItemActivated()) {
            // The nearest marker within a few pixels is picked up; anywhere else adds a stop.
            std::size_t nearest = stops.size();
            float best = 7.0f;
            for (std::size_t i = 0; i < stops.size(); ++i) {
                const float d = std::abs(xOf(stops[i].position) - ImGui::GetIO().MousePos.x);
                if (d < best) best = d, nearest = i;
            }
            if (nearest < stops.size()) {
                g_stop.stop = nearest;
            } else if (Result<std::vector<ColourStop>> added = addStop(stops, mouseT, &g_stop.stop); added) {
                next = std::move(*added);
                changed = true;
            } else {
                state.report(added.error().message, true);
            }
        } else if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
            next = moveStop(stops, g_stop.stop, mouseT);
            changed = next != stops;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Click to add a stop, drag a marker to move it");
        editWidget(state, id, withStops(std::move(next)), changed, "Gradient stop");
    }
    if (g_stop.stop >= stops.size()) return;  // a stop was just added: its widgets come next frame
    {
        std::vector<ColourStop> next = stops;
        bool changed =
            ImGui::ColorEdit3("Stop colour", &next[g_stop.stop].colour.x, ImGuiColorEditFlags_Float);
        changed = refuseNonFinite(state, changed, finite(next[g_stop.stop].colour), "a colour");
        next[g_stop.stop].colour = glm::clamp(next[g_stop.stop].colour, glm::vec3{0.0f}, glm::vec3{1.0f});
        editWidget(state, id, withStops(std::move(next)), changed, "Gradient stop colour");
    }
    {
        float position = stops[g_stop.stop].position;
        bool changed = ImGui::DragFloat("Stop position", &position, 0.002f, 0.0f, 1.0f, "%.3f",
                                        ImGuiSliderFlags_AlwaysClamp);
        changed = refuseNonFinite(state, changed, std::isfinite(position), "a stop's position");
        editWidget(state, id, withStops(moveStop(stops, g_stop.stop, position)), changed, "Gradient stop");
    }
    {
        Result<std::vector<ColourStop>> removed = removeStop(stops, g_stop.stop);
        ImGui::BeginDisabled(!removed);
        const bool changed = ImGui::Button("Remove stop");
        ImGui::EndDisabled();
        if (changed && removed) g_stop.stop = g_stop.stop == 0 ? 0 : g_stop.stop - 1;
        editWidget(state, id, withStops(removed ? std::move(*removed) : stops), changed && removed.ok(),
                   "Remove gradient stop");
    }
    ImGui::SameLine();
    {
        const bool changed = ImGui::Button("Clear gradient");
        editWidget(state, id, withStops({}), changed, "Clear colour gradient");
    }
}

// Topology, not keyed (scene/document.hpp): edits the component itself, whatever the frame.
void drawSubdivision(EditorState& state, const Component& shown) {
    const Component* base = state.session.document().find(shown.id);
    if (!base) return;
    Component edited = *base;
    int level = edited.subdivision;
    const bool changed =
        ImGui::SliderInt("Subdivision", &level, 0, kMaxSubdivisionLevel, "%d", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "Catmull-Clark levels, as Blender's Subdivision Surface: each level is four times the faces "
            "(drawn, exported; not keyed)");
    }
    const bool valid = level >= 0 && level <= kMaxSubdivisionLevel;
    if (valid) edited.subdivision = static_cast<std::uint8_t>(level);
    editBase(state, shown.id, std::move(edited), changed && valid, "Subdivision");
}

void drawShape(EditorState& state, const Component& shown) {
    const ComponentId id = shown.id;
    const bool isLathe = shown.kind == ComponentKind::Lathe;
    {
        Component edited = shown;
        float& length = isLathe ? edited.lathe.sampleLength : edited.sweep.sampleLength;
        bool changed = ImGui::DragFloat("Sample length", &length, 0.0005f, kMinSampleLength, kMaxSampleLength,
                                        "%.4f", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
        changed = refuseNonFinite(state, changed, std::isfinite(length), "the sample length");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Distance between rings along the curve: smaller is finer");
        editWidget(state, id, edited, changed, "Sample length");
    }
    {
        Component edited = shown;
        int& points = isLathe ? edited.lathe.pointsPerRing : edited.sweep.pointsPerRing;
        const bool changed =
            ImGui::SliderInt("Points per ring", &points, kMinPointsPerRing, kMaxPointsPerRing, "%d",
                             ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
        points = std::clamp(points, kMinPointsPerRing, kMaxPointsPerRing);
        editWidget(state, id, edited, changed, "Points per ring");
    }
    if (isLathe) {
        Component edited = shown;
        bool changed = ImGui::DragFloat("Lean", &edited.lathe.lean, 0.01f, -kMaxLean, kMaxLean, "%.2f",
                                        ImGuiSliderFlags_AlwaysClamp);
        changed = refuseNonFinite(state, changed, std::isfinite(edited.lathe.lean), "the lean");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("How far rings tilt with the offset curves' slope (1: square to them)");
        }
        editWidget(state, id, edited, changed, "Lean");
    }
    {
        Component edited = shown;
        bool& cap = isLathe ? edited.lathe.capStart : edited.sweep.capStart;
        const bool changed = ImGui::Checkbox("Cap start", &cap);
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip(
                "Close the first ring with one face (an end on the axis or a tip is closed "
                "by a pole and needs none)");
        }
        editWidget(state, id, edited, changed, "Cap start");
    }
    ImGui::SameLine();
    {
        Component edited = shown;
        bool& cap = isLathe ? edited.lathe.capEnd : edited.sweep.capEnd;
        const bool changed = ImGui::Checkbox("Cap end", &cap);
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip(
                "Close the last ring with one face (an end on the axis or a tip is closed "
                "by a pole and needs none)");
        }
        editWidget(state, id, edited, changed, "Cap end");
    }
    drawSubdivision(state, shown);
}

void drawTransform(EditorState& state, const Component& shown) {
    const ComponentId id = shown.id;
    {
        Component edited = shown;
        bool changed = ImGui::DragFloat3("Translate", &edited.transform.translate.x, 0.01f, -kMaxTranslate,
                                         kMaxTranslate, "%.3f", ImGuiSliderFlags_AlwaysClamp);
        changed = refuseNonFinite(state, changed, finite(edited.transform.translate), "a translation");
        editWidget(state, id, edited, changed, "Translate");
    }
    {
        Component edited = shown;
        bool changed = ImGui::DragFloat3("Rotate (deg)", &edited.transform.rotateDegrees.x, 0.5f, -kMaxRotate,
                                         kMaxRotate, "%.1f", ImGuiSliderFlags_AlwaysClamp);
        changed = refuseNonFinite(state, changed, finite(edited.transform.rotateDegrees), "a rotation");
        editWidget(state, id, edited, changed, "Rotate");
    }
    {
        Component edited = shown;
        bool changed = ImGui::DragFloat3("Scale", &edited.transform.scale.x, 0.01f, -kMaxScale, kMaxScale,
                                         "%.3f", ImGuiSliderFlags_AlwaysClamp);
        changed = refuseNonFinite(state, changed, finite(edited.transform.scale), "a scale");
        editWidget(state, id, edited, changed, "Scale");
    }
}

void drawAnimation(EditorState& state, const Component& shown) {
    const Component* base = state.session.document().find(shown.id);
    if (!base) return;
    Component edited = *base;
    const bool changed = ImGui::Checkbox("Constant topology", &edited.track.constantTopology);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "Keep the first key's vertex count and layout at every frame (for morph-target export)");
    }
    editBase(state, shown.id, std::move(edited), changed, "Constant topology");
}

void drawMirror(EditorState& state, const Component& shown) {
    const Document& doc = state.session.document();
    const Component* base = doc.find(shown.id);
    const Component* source = doc.find(shown.mirrorOf);
    if (!base || !source) return;
    ImGui::Text("Mirror of %s", source->name.c_str());
    ImGui::TextDisabled("its shape and animation follow '%s'", source->name.c_str());
    Component edited = *base;
    int axis = edited.mirrorAxis;
    const bool changed =
        ImGui::Combo("Mirror axis", &axis,
                     "x (across the y-z plane)\0y (across the x-z plane)\0z (across the x-y plane)\0");
    if (changed && axis >= 0 && axis <= 2) edited.mirrorAxis = static_cast<std::uint8_t>(axis);
    editBase(state, shown.id, std::move(edited), changed && axis >= 0 && axis <= 2, "Mirror axis");
    if (ImGui::Button("Detach")) {
        if (Result<void> done = detachMirror(state.session, shown.id); !done) {
            state.report(done.error().message, true);
        }
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Make it an ordinary component with the source's current shape, where it is now");
    }
}

void drawCrossSectionTarget(LayerTarget& target, std::span<const CrossSectionKey> sections) {
    char preview[64];
    const bool existing = target.crossSection < sections.size();
    if (existing) {
        std::snprintf(preview, sizeof preview, "Section %zu at %.2f", target.crossSection + 1,
                      static_cast<double>(sections[target.crossSection].position));
    } else {
        std::snprintf(preview, sizeof preview, "New at position");
    }
    if (ImGui::BeginCombo("Cross section", preview)) {
        for (std::size_t i = 0; i < sections.size(); ++i) {
            char item[64];
            std::snprintf(item, sizeof item, "Section %zu at %.2f##%zu", i + 1,
                          static_cast<double>(sections[i].position), i);
            if (ImGui::Selectable(item, target.crossSection == i)) target.crossSection = i;
        }
        if (ImGui::Selectable("New at position", !existing)) target.crossSection = kNewCrossSection;
        ImGui::EndCombo();
    }
    if (!(target.crossSection < sections.size())) {
        ImGui::SliderFloat("Position", &target.position, 0.0f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        if (!std::isfinite(target.position)) target.position = 0.5f;
        target.position = std::clamp(target.position, 0.0f, 1.0f);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Where along the curve's length the new section goes (0..1)");
    }
}

void drawEasingTarget(LayerTarget& target, const Track& track) {
    if (track.keys.size() < 2) {
        ImGui::TextDisabled("A drawn easing needs two keys: add them on the timeline.");
        return;
    }
    const std::size_t segments = track.keys.size() - 1;
    if (target.key >= segments) target.key = segments - 1;
    char preview[96];
    std::snprintf(preview, sizeof preview, "Frames %g to %g",
                  static_cast<double>(track.keys[target.key].frame),
                  static_cast<double>(track.keys[target.key + 1].frame));
    if (ImGui::BeginCombo("Segment", preview)) {
        for (std::size_t i = 0; i < segments; ++i) {
            char item[96];
            std::snprintf(item, sizeof item, "Frames %g to %g (key %zu)##%zu",
                          static_cast<double>(track.keys[i].frame),
                          static_cast<double>(track.keys[i + 1].frame), i, i);
            if (ImGui::Selectable(item, target.key == i)) target.key = i;
        }
        ImGui::EndCombo();
    }
}

void drawLayerPicker(EditorState& state, const Component& shown) {
    LayerTarget& target = state.layer;
    const std::span<const Layer> layers = layersFor(shown.kind);
    if (!hasLayer(shown.kind, target.layer) && !layers.empty()) target.layer = layers.front();
    ImGui::TextUnformatted("Draw on the canvas into:");
    for (const Layer layer : layers) {
        ImGui::PushID(static_cast<int>(layer));
        if (ImGui::RadioButton(toString(layer), target.layer == layer)) target.layer = layer;
        ImGui::PopID();
    }
    const bool isLathe = shown.kind == ComponentKind::Lathe;
    if (target.layer == Layer::CrossSection) {
        drawCrossSectionTarget(target, isLathe ? shown.lathe.crossSections : shown.sweep.crossSections);
    } else if (target.layer == Layer::Easing) {
        drawEasingTarget(target, shown.track);
    }
    if (ImGui::Button("Clear layer")) state.request(Action::ClearLayer);
}

}  // namespace

void drawPropertiesPanel(EditorState& state) {
    const Component* selected = state.selectedComponent();
    if (!selected) {
        drawNothingSelected(state);
        if (g_edit.open && !ImGui::IsAnyItemActive()) g_edit.end(state);
        return;
    }
    // A copy: any edit below replaces the Document's component, and `selected` would dangle.
    const float frame = state.keyFrame();
    const Component shown = shownAt(*selected, frame);

    const bool mirror = shown.mirrorOf != kNoComponent;
    ImGui::Text("%s", toString(shown.kind));
    ImGui::SameLine();
    if (mirror) {
        ImGui::TextDisabled("mirror: draw on its source to change it");
    } else if (shown.track.keys.empty()) {
        ImGui::TextDisabled("static: edits change it at every frame");
    } else {
        ImGui::TextDisabled("animated, %zu keys: edits key frame %g", shown.track.keys.size(),
                            static_cast<double>(frame));
    }
    if (state.evaluator) {
        if (const std::string* error = state.evaluator->error(shown.id)) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
            ImGui::TextWrapped("%s", error->c_str());
            ImGui::PopStyleColor();
        }
    }

    ImGui::PushID("properties");
    // Widgets take what the labels leave: the column is narrow, and "Points per ring" must show whole.
    ImGui::PushItemWidth(-ImGui::CalcTextSize("Points per ring ").x);
    drawName(state, shown);
    drawAppearance(state, shown);
    ImGui::Separator();
    if (mirror) {
        drawMirror(state, shown);
    } else {
        drawShape(state, shown);
        ImGui::Separator();
        drawGradient(state, shown);
        ImGui::Separator();
        drawTransform(state, shown);
        ImGui::Separator();
        drawAnimation(state, shown);
        ImGui::Separator();
        drawLayerPicker(state, shown);
    }
    ImGui::PopItemWidth();
    ImGui::PopID();

    if (g_edit.open && !ImGui::IsAnyItemActive()) g_edit.end(state);
}

}  // namespace sf::editor
