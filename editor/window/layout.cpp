// The editor window's layout: where the panels go, the menu bar and the status bar. The File menu is
// window/file_actions.cpp's.
#include "app/appearance.hpp"
#include "window/editor_app.hpp"
#include "window/panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace sf::editor {

namespace fs = std::filesystem;

void App::layoutPanels() {
    const ImGuiViewport* screen = ImGui::GetMainViewport();
    const float scale = state_.preferences.uiScale;
    const float top = screen->WorkPos.y;
    const float statusHeight = ImGui::GetFrameHeight();
    const float width = screen->WorkSize.x;
    const float height = screen->WorkSize.y - statusHeight;
    const float leftWidth = std::min(320.0f * scale, width * 0.3f);
    const float timelineHeight = std::min(170.0f * scale, height * 0.35f);
    const float centreWidth = width - leftWidth;
    const float centreHeight = height - timelineHeight;
    // No window backgrounds: the frame is cleared to the window colour before ImGui draws (presentRecorded),
    // so the panels sit on it as if they had one. On lavapipe, a blended background quad per panel is
    // a second full-window pass of fragments, the largest single cost of a frame.
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;
    const auto place = [&](float x, float y, float w, float h) {
        ImGui::SetNextWindowPos({screen->WorkPos.x + x, top + y});
        ImGui::SetNextWindowSize({std::max(w, 1.0f), std::max(h, 1.0f)});
    };
    const float listHeight = std::floor(centreHeight * 0.42f);
    place(0.0f, 0.0f, leftWidth, listHeight);
    if (ImGui::Begin("Components", nullptr, fixed)) drawComponentsPanel(state_);
    ImGui::End();
    place(0.0f, listHeight, leftWidth, centreHeight - listHeight);
    if (ImGui::Begin("Properties", nullptr, fixed)) drawPropertiesPanel(state_);
    ImGui::End();

    const float half = std::floor(centreWidth * 0.5f);
    place(leftWidth, 0.0f, half, centreHeight);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0.0f, 0.0f});
    if (ImGui::Begin("Canvas", nullptr,
                     fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        canvasMin_ = {at.x, at.y};
        canvasSize_ = {avail.x, avail.y};
        const Camera& camera = viewport_.camera;
        state_.scene = sceneScale(camera.target, camera.distance, camera.fovYDegrees);
        canvas_.draw(state_);
    }
    ImGui::End();
    place(leftWidth + half, 0.0f, centreWidth - half, centreHeight);
    if (ImGui::Begin("Viewport", nullptr,
                     fixed | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoScrollbar |
                         ImGuiWindowFlags_NoScrollWithMouse)) {
        viewport_.draw(state_);
    }
    ImGui::End();
    ImGui::PopStyleVar();

    place(leftWidth, centreHeight, centreWidth, timelineHeight);
    if (ImGui::Begin("Timeline", nullptr, fixed)) drawTimelinePanel(state_);
    ImGui::End();
    // The timeline's row under the lists: a key legend for beginners.
    place(0.0f, centreHeight, leftWidth, timelineHeight);
    if (ImGui::Begin("Keys", nullptr, fixed)) {
        const Action tips[] = {Action::NewLathe,  Action::Undo,   Action::Redo, Action::Save,
                               Action::PlayPause, Action::AddKey, Action::Grab, Action::FrameSelected};
        for (Action a : tips) {
            ImGui::TextDisabled("%-10s", shortcut(a).c_str());
            ImGui::SameLine(110.0f * scale);
            ImGui::TextUnformatted(actionLabel(a));
        }
    }
    ImGui::End();
}

std::string App::shortcut(Action action) const {
    const std::optional<Chord> chord = state_.keymap.chordFor(action);
    return chord ? toString(*chord) : std::string();
}

void App::menuItem(Action action, bool enabled, const char* label) {
    const std::string keys = shortcut(action);
    if (ImGui::MenuItem(label ? label : actionLabel(action), keys.empty() ? nullptr : keys.c_str(), false,
                        enabled)) {
        state_.request(action);
    }
}

void App::menuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    fileMenu();
    if (ImGui::BeginMenu("Edit")) {
        const std::string undo = state_.session.undoLabel(), redo = state_.session.redoLabel();
        const std::string undoText = undo.empty() ? "Undo" : "Undo " + undo;
        const std::string redoText = redo.empty() ? "Redo" : "Redo " + redo;
        menuItem(Action::Undo, state_.session.canUndo(), undoText.c_str());
        menuItem(Action::Redo, state_.session.canRedo(), redoText.c_str());
        ImGui::Separator();
        const bool selected = state_.selectedComponent() != nullptr;
        menuItem(Action::Duplicate, selected);
        menuItem(Action::Mirror, selected && state_.selectedComponent()->mirrorOf == kNoComponent);
        menuItem(Action::Delete, selected);
        menuItem(Action::Hide, selected);
        menuItem(Action::ClearLayer, selected);
        // Fuse (window/fuse_action.cpp): the selection and its visible children, or every visible
        // component; no Action (and so no key binding) of its own.
        if (ImGui::MenuItem(selected ? "Fuse selection..." : "Fuse visible...", nullptr, false,
                            state_.session.document().size() > 0)) {
            state_.fuseRequested = true;
        }
        ImGui::Separator();
        menuItem(Action::Grab, selected);
        menuItem(Action::Scale, selected);
        menuItem(Action::Rotate, selected);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Add")) {
        menuItem(Action::NewLathe);
        menuItem(Action::NewSweep);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        menuItem(Action::FrameSelected);
        menuItem(Action::ViewFront);
        menuItem(Action::ViewSide);
        menuItem(Action::ViewTop);
        bool perspective = viewport_.camera.projection == ProjectionKind::Perspective;
        if (ImGui::MenuItem("Perspective", nullptr, &perspective)) {
            viewport_.camera.projection =
                perspective ? ProjectionKind::Perspective : ProjectionKind::Orthographic;
        }
        ImGui::MenuItem("Grid and axes", nullptr, &state_.preferences.showGrid);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Timeline")) {
        menuItem(Action::PlayPause, true, state_.playing ? "Pause" : "Play");
        menuItem(Action::NextFrame);
        menuItem(Action::PreviousFrame);
        menuItem(Action::AddKey, state_.selectedComponent() != nullptr);
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void App::statusBar() {
    const ImGuiViewport* screen = ImGui::GetMainViewport();
    const float h = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos({screen->WorkPos.x, screen->WorkPos.y + screen->WorkSize.y - h});
    ImGui::SetNextWindowSize({screen->WorkSize.x, h});
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f, 2.0f});
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("##status", nullptr, flags)) {
        char right[160];
        std::snprintf(right, sizeof right, "frame %.1f   %zu components   %zu regenerated   %.1f ms",
                      static_cast<double>(state_.frame), state_.session.document().size(),
                      state_.times.regen.regenerated, state_.times.totalMs);
        const float rightX = std::max(ImGui::GetWindowWidth() - ImGui::CalcTextSize(right).x - 12.0f, 0.0f);
        // The message stops short of the figures (a long one at 2x would run under them): cut with "..."
        // and shown whole in a tooltip.
        const float room = rightX - ImGui::GetCursorPosX() - ImGui::CalcTextSize("   ").x;
        const std::string shown = fitText(state_.status, room, [](std::string_view t) {
            return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
        });
        if (state_.statusIsError) {
            ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "%s", shown.c_str());
        } else {
            ImGui::TextUnformatted(shown.c_str());
        }
        if (shown != state_.status && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state_.status.c_str());
        ImGui::SameLine(rightX);
        ImGui::TextDisabled("%s", right);
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

}  // namespace sf::editor
