// window/timeline_panel.cpp: the timeline (window/panels.hpp, drawTimelinePanel).
//
// The window-free parts (frame <-> pixel, key hits, where a dragged key lands, tick spacing, playback)
// are app/timeline_view.hpp's and tested there; this file draws them with the window's draw list and
// turns mouse input into session edits. Playback advances here, once per frame by ImGui's DeltaTime,
// while state.playing is set.
//
// View state kept here (not the Document): the selected key (component id and frame: keys are found by
// their exact frame, as EditorSession compares them), a key drag or scrub in progress, and whether this
// panel opened the session's current edit. A drag of a key, or of a frame-range field, is one undo step
// (begin on the press, commit on the release); the end of the panel commits what it opened once no
// widget is active, so an edit is never left open.
#include "window/panels.hpp"

#include "app/edit.hpp"
#include "app/timeline_view.hpp"

#include <sketchform/anim/easing.hpp>
#include <sketchform/anim/timeline.hpp>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>

namespace sf::editor {
namespace {

constexpr float kTrackMargin = 14.0f;  // pixels at each end of the track, room for a diamond and a label
constexpr float kKeyRadius = 5.0f;     // half the diagonal of a key's diamond, pixels
constexpr float kKeyHitSlop = 3.0f;    // extra pixels around a diamond that still hit it

struct SelectedKey {
    ComponentId id = kNoComponent;
    float frame = 0.0f;
};
std::optional<SelectedKey> g_key;

struct KeyDrag {
    ComponentId id = kNoComponent;
    float frame = 0.0f;  // where the dragged key is now
    bool began = false;  // this drag opened the session's edit
};
std::optional<KeyDrag> g_drag;
bool g_scrubbing = false;
float g_menuFrame = 0.0f;  // the key the right-click menu is for
PanelEdit g_edit;          // this panel's drag in progress (a frame-range drag)

std::optional<std::size_t> indexOfFrame(std::span<const sf::Key> keys, float frame) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (keys[i].frame == frame) return i;
    }
    return std::nullopt;
}

// The selected key of the selected component, if both still exist (an undo may remove either).
std::optional<std::size_t> selectedKeyIndex(const Component* selected) {
    if (!selected || !g_key || g_key->id != selected->id) return std::nullopt;
    return indexOfFrame(selected->track.keys, g_key->frame);
}

// A timeline field's change for the widget just drawn: one undo step per press (see the top).
void editTimeline(EditorState& state, const Timeline& edited, bool changed, const char* label) {
    if (ImGui::IsItemActivated()) g_edit.begin(state, label);
    if (changed) {
        if (Result<void> ok = validateTimeline(edited); !ok) {
            state.report(ok.error().message, true);
        } else {
            g_edit.begin(state, label);
            if (Result<void> done = state.session.setTimeline(edited, label); !done) {
                state.report(done.error().message, true);
            }
        }
    }
    if (ImGui::IsItemDeactivated()) g_edit.end(state);
}

void stepFrame(EditorState& state, const Timeline& timeline, int by) {
    const float whole =
        std::isfinite(state.frame) ? std::round(state.frame) : static_cast<float>(timeline.startFrame);
    state.frame = std::clamp(whole + static_cast<float>(by), static_cast<float>(timeline.startFrame),
                             static_cast<float>(timeline.endFrame));
    state.playing = false;
}

void drawTransport(EditorState& state, const Timeline& timeline) {
    if (ImGui::ArrowButton("##back", ImGuiDir_Left)) stepFrame(state, timeline, -1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Previous frame");
    ImGui::SameLine();
    if (ImGui::Button(state.playing ? "Pause" : "Play", ImVec2(ImGui::GetFontSize() * 4.0f, 0.0f))) {
        if (state.playing) {
            state.playing = false;
            state.frame = std::floor(state.frame);  // the frame that was showing (anim/timeline.hpp)
        } else {
            state.frame = playbackStart(timeline, state.frame);
            state.playing = true;
        }
    }
    ImGui::SameLine();
    if (ImGui::ArrowButton("##forward", ImGuiDir_Right)) stepFrame(state, timeline, 1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Next frame");
    ImGui::SameLine();
    {
        Timeline edited = timeline;
        const bool changed = ImGui::Checkbox("Loop", &edited.loop);
        editTimeline(state, edited, changed, edited.loop ? "Loop" : "Play once");
    }
    ImGui::SameLine();
    {
        int frame =
            std::isfinite(state.frame) ? static_cast<int>(std::floor(state.frame)) : timeline.startFrame;
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
        if (ImGui::DragInt("Frame", &frame, 0.25f, timeline.startFrame, timeline.endFrame, "%d",
                           ImGuiSliderFlags_AlwaysClamp)) {
            state.frame = static_cast<float>(std::clamp(frame, timeline.startFrame, timeline.endFrame));
            state.playing = false;
        }
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    {
        Timeline edited = timeline;
        const bool changed = ImGui::DragInt("Start", &edited.startFrame, 0.25f, -kMaxTimelineFrame,
                                            timeline.endFrame, "%d", ImGuiSliderFlags_AlwaysClamp);
        editTimeline(state, edited, changed, "Start frame");
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    {
        Timeline edited = timeline;
        const bool changed = ImGui::DragInt("End", &edited.endFrame, 0.25f, timeline.startFrame,
                                            kMaxTimelineFrame, "%d", ImGuiSliderFlags_AlwaysClamp);
        editTimeline(state, edited, changed, "End frame");
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    {
        Timeline edited = timeline;
        bool changed = ImGui::DragFloat("FPS", &edited.framesPerSecond, 0.1f, 1.0f, kMaxFramesPerSecond,
                                        "%.2f", ImGuiSliderFlags_AlwaysClamp);
        if (changed && !std::isfinite(edited.framesPerSecond)) {
            state.report(
                "frames per second must be a finite number; kept " + std::to_string(timeline.framesPerSecond),
                true);
            changed = false;
        }
        editTimeline(state, edited, changed, "Frames per second");
    }
}

void drawDiamond(ImDrawList* draw, ImVec2 centre, float radius, ImU32 fill, ImU32 outline) {
    const ImVec2 top{centre.x, centre.y - radius};
    const ImVec2 right{centre.x + radius, centre.y};
    const ImVec2 bottom{centre.x, centre.y + radius};
    const ImVec2 left{centre.x - radius, centre.y};
    draw->AddQuadFilled(top, right, bottom, left, fill);
    draw->AddQuad(top, right, bottom, left, outline);
}

// Mouse input on the track: press on a key's diamond selects it and starts a drag, press elsewhere
// (the tick row above the keys included) scrubs. `mouse` is relative to the track's top left; `keyRowY`
// is the keys' centre line there.
void trackInput(EditorState& state, const TrackLayout& layout, ImVec2 mouse, float keyRowY) {
    const float mouseX = mouse.x;
    const bool onKeyRow = std::abs(mouse.y - keyRowY) <= kKeyRadius + kKeyHitSlop;
    const Component* selected = state.selectedComponent();
    const std::span<const sf::Key> keys =
        selected ? std::span<const sf::Key>{selected->track.keys} : std::span<const sf::Key>{};
    const bool active = ImGui::IsItemActive();

    if (ImGui::IsItemActivated()) {
        const std::optional<std::size_t> hit =
            onKeyRow ? keyNear(layout, keys, mouseX, kKeyRadius + kKeyHitSlop) : std::nullopt;
        if (hit) {
            g_key = SelectedKey{selected->id, keys[*hit].frame};
            g_drag = KeyDrag{selected->id, keys[*hit].frame, false};
        } else {
            g_scrubbing = true;
        }
    }
    if (active && g_drag) {
        const std::optional<std::size_t> index =
            selected && selected->id == g_drag->id ? indexOfFrame(keys, g_drag->frame) : std::nullopt;
        if (!index) {
            g_drag.reset();  // the key went (an undo in the middle of the drag)
        } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
            const std::optional<float> target = dragTarget(layout, keys, *index, mouseX);
            if (target && *target != g_drag->frame) {
                if (!g_drag->began && !state.session.editing())
                    g_drag->began = state.session.begin("Move key").ok();
                const ComponentId id = g_drag->id;
                if (Result<void> moved = state.session.moveKey(id, g_drag->frame, *target, "Move key");
                    !moved) {
                    state.report(moved.error().message, true);
                } else {
                    g_drag->frame = *target;
                    g_key = SelectedKey{id, *target};
                }
            }
        }
    } else if (active && g_scrubbing) {
        state.frame = layout.frameAtPixel(mouseX);
        state.playing = false;
    }
    if (!active) {
        if (g_drag && g_drag->began) state.session.commit();
        g_drag.reset();
        g_scrubbing = false;
    }

    if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && selected && onKeyRow) {
        if (const std::optional<std::size_t> hit = keyNear(layout, keys, mouseX, kKeyRadius + kKeyHitSlop)) {
            g_key = SelectedKey{selected->id, keys[*hit].frame};
            g_menuFrame = keys[*hit].frame;
            ImGui::OpenPopup("##keymenu");
        }
    }
    if (ImGui::BeginPopup("##keymenu")) {
        ImGui::TextDisabled("sf::Key at frame %g", static_cast<double>(g_menuFrame));
        if (ImGui::MenuItem("Delete key")) {
            if (const Component* c = state.selectedComponent()) {
                if (Result<void> done = state.session.deleteKey(c->id, g_menuFrame); !done) {
                    state.report(done.error().message, true);
                } else {
                    g_key.reset();
                }
            }
        }
        ImGui::EndPopup();
    }
}

void drawTrack(EditorState& state, const Timeline& timeline) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = std::max(ImGui::GetContentRegionAvail().x, 4.0f * kTrackMargin);
    const float height = ImGui::GetTextLineHeight() * 2.0f + 3.0f * kKeyRadius + 12.0f;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##track", ImVec2(width, height));
    const TrackLayout layout = TrackLayout::of(timeline, width, kTrackMargin);
    const float keyRowY = height - kKeyRadius * 2.0f - 2.0f;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    trackInput(state, layout, ImVec2(mouse.x - origin.x, mouse.y - origin.y), keyRowY);

    // Drawn after the input, from the Document as it is now (a moved or deleted key included).
    const Component* selected = state.selectedComponent();
    const std::optional<std::size_t> selectedKey = selectedKeyIndex(selected);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end{origin.x + width, origin.y + height};
    draw->PushClipRect(origin, end, true);
    draw->AddRectFilled(origin, end, ImGui::GetColorU32(ImGuiCol_FrameBg), style.FrameRounding);

    const ImU32 tickColour = ImGui::GetColorU32(ImGuiCol_TextDisabled);
    const ImU32 textColour = ImGui::GetColorU32(ImGuiCol_Text);
    char label[32];
    // Labels are spaced by the widest one (the range's ends have the most digits) plus a gap.
    std::snprintf(label, sizeof label, "%d", timeline.startFrame);
    float widest = ImGui::CalcTextSize(label).x;
    std::snprintf(label, sizeof label, "%d", timeline.endFrame);
    widest = std::max(widest, ImGui::CalcTextSize(label).x);
    const int step = tickStep(layout, widest + 2.0f * ImGui::GetFontSize());
    if (step > 1 && layout.pixelsPerFrame() >= 5.0f) {
        for (const int frame : tickFrames(layout, 1)) {
            const float x = origin.x + layout.frameToPixel(static_cast<float>(frame));
            draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + 3.0f), tickColour);
        }
    }
    for (const int frame : tickFrames(layout, step)) {
        const float x = origin.x + layout.frameToPixel(static_cast<float>(frame));
        draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + 7.0f), tickColour);
        std::snprintf(label, sizeof label, "%d", frame);
        const float labelWidth = ImGui::CalcTextSize(label).x;
        draw->AddText(ImVec2(x - labelWidth * 0.5f, origin.y + 8.0f), textColour, label);
    }

    const float keyY = origin.y + keyRowY;
    std::size_t outside = 0;
    if (selected) {
        const auto& keys = selected->track.keys;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const float frame = keys[i].frame;
            if (frame < layout.firstFrame - 0.5f || frame > layout.lastFrame + 0.5f) {
                ++outside;
                continue;
            }
            const bool isSelected = selectedKey && *selectedKey == i;
            const ImU32 fill = isSelected ? IM_COL32(255, 200, 60, 255) : IM_COL32(200, 200, 210, 255);
            drawDiamond(draw, ImVec2(origin.x + layout.frameToPixel(frame), keyY),
                        isSelected ? kKeyRadius + 1.5f : kKeyRadius, fill, IM_COL32(20, 20, 20, 255));
        }
    }

    if (std::isfinite(state.frame)) {
        const float x = origin.x + layout.frameToPixel(state.frame);
        draw->AddLine(ImVec2(x, origin.y), ImVec2(x, end.y), IM_COL32(240, 80, 70, 255), 2.0f);
    }
    draw->PopClipRect();

    if (ImGui::IsItemHovered() && !g_drag && !g_scrubbing) {
        ImGui::SetTooltip("Click or drag to scrub; drag a key to move it; right-click a key to delete it");
    }
    if (outside > 0) {
        ImGui::TextDisabled("%zu key%s outside the frame range (not shown on the track)", outside,
                            outside == 1 ? "" : "s");
    }
}

void drawEasing(EditorState& state, const Component& selected, std::size_t index) {
    const auto& keys = selected.track.keys;
    const sf::Key& key = keys[index];
    if (index + 1 >= keys.size()) {
        ImGui::TextDisabled("the last key: no segment after it to ease");
        return;
    }
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
    std::optional<EasingKind> chosen;
    if (ImGui::BeginCombo("Easing", toString(key.easing.kind))) {
        for (const EasingKind kind : {EasingKind::Linear, EasingKind::Sine, EasingKind::Elastic,
                                      EasingKind::Stepped, EasingKind::Drawn}) {
            if (ImGui::Selectable(toString(kind), key.easing.kind == kind)) chosen = kind;
        }
        ImGui::EndCombo();
    }
    Easing drawn;
    drawn.kind = EasingKind::Drawn;
    drawn.drawn = key.easing.drawn;
    const bool hasDrawnCurve = validateEasing(drawn).ok();
    const bool drawingThis = state.layer.layer == Layer::Easing && state.layer.key == index;
    char segment[96];
    std::snprintf(segment, sizeof segment, "frames %g to %g", static_cast<double>(key.frame),
                  static_cast<double>(keys[index + 1].frame));

    const ComponentId id = selected.id;
    if (chosen) {
        if (*chosen == EasingKind::Drawn) {
            // The canvas draws the curve (app/layers.hpp sets the kind to Drawn when a stroke lands); a
            // kept, valid curve is used at once.
            state.layer.layer = Layer::Easing;
            state.layer.key = index;
            if (hasDrawnCurve && key.easing.kind != EasingKind::Drawn) {
                sf::Key edited = key;
                edited.easing.kind = EasingKind::Drawn;
                if (Result<void> done = state.session.setKey(id, std::move(edited), "Easing"); !done) {
                    state.report(done.error().message, true);
                }
            } else if (!hasDrawnCurve) {
                state.report(std::string{"draw the easing of "} + segment + " on the canvas");
            }
        } else if (*chosen != key.easing.kind) {
            sf::Key edited = key;
            edited.easing.kind = *chosen;
            if (Result<void> done = state.session.setKey(id, std::move(edited), "Easing"); !done) {
                state.report(done.error().message, true);
            }
        }
    }
    // `key` may dangle after the edits above; only copies are used below.
    ImGui::SameLine();
    ImGui::TextDisabled("of %s", segment);
    if (drawingThis && !hasDrawnCurve) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "needs a drawn curve: draw it on the canvas");
    } else if (hasDrawnCurve && !drawingThis) {
        ImGui::SameLine();
        if (ImGui::SmallButton("Redraw on canvas")) {
            state.layer.layer = Layer::Easing;
            state.layer.key = index;
        }
    }
}

void drawKeys(EditorState& state) {
    const Component* selected = state.selectedComponent();
    if (!selected) {
        ImGui::TextDisabled("Select a component to see and edit its keys.");
        return;
    }
    const ComponentId id = selected->id;
    if (ImGui::Button("Add key")) {
        const float frame = state.keyFrame();
        if (Result<void> done = addKeyAt(state.session, id, frame); !done) {
            state.report(done.error().message, true);
        } else {
            g_key = SelectedKey{id, frame};
        }
        selected = state.selectedComponent();
        if (!selected) return;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("sf::Key the component's pose at the current frame");
    std::optional<std::size_t> index = selectedKeyIndex(selected);
    ImGui::SameLine();
    ImGui::BeginDisabled(!index);
    if (ImGui::Button("Delete key") && index) {
        const float frame = selected->track.keys[*index].frame;
        if (Result<void> done = state.session.deleteKey(id, frame); !done) {
            state.report(done.error().message, true);
        } else {
            g_key.reset();
        }
        selected = state.selectedComponent();
        index.reset();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (!selected) return;
    if (selected->track.keys.empty()) {
        ImGui::TextDisabled("'%s' is static: add a key to animate it", selected->name.c_str());
        return;
    }
    if (!index) {
        ImGui::TextDisabled("%zu key%s: click one on the track", selected->track.keys.size(),
                            selected->track.keys.size() == 1 ? "" : "s");
        return;
    }
    ImGui::Text("sf::Key at frame %g", static_cast<double>(selected->track.keys[*index].frame));
    ImGui::SameLine();
    drawEasing(state, *selected, *index);
}

void drawTimes(const EditorState& state) {
    const FrameTimes& t = state.times;
    ImGui::TextDisabled("frame %.1f ms (UI %.1f, regen %.1f, draw %.1f, present %.1f) - %zu regenerated",
                        t.totalMs, t.uiMs, t.regenMs, t.drawMs, t.presentMs, t.regen.regenerated);
    ImGui::SameLine();
    if (t.totalMs > 0.0 && std::isfinite(t.totalMs)) {
        ImGui::TextDisabled("| %.0f fps", 1000.0 / t.totalMs);
    } else {
        ImGui::TextDisabled("| -- fps");
    }
    if (t.detailPressure > 0) {
        ImGui::SameLine();
        ImGui::TextDisabled("| preview detail %d", t.detailPressure);
    }
}

}  // namespace

void drawTimelinePanel(EditorState& state) {
    const Timeline timeline = state.session.document().timeline();  // a copy: edits replace it
    if (state.playing) {
        const Playback next = advancePlayback(timeline, state.frame, ImGui::GetIO().DeltaTime);
        state.frame = next.frame;
        state.playing = next.playing;
    }

    ImGui::PushID("timeline");
    drawTransport(state, timeline);
    drawTrack(state, state.session.document().timeline());
    drawKeys(state);
    drawTimes(state);
    ImGui::PopID();

    if (g_edit.open && !ImGui::IsAnyItemActive()) g_edit.end(state);
}

}  // namespace sf::editor
