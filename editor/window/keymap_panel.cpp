// window/keymap_panel.cpp: the "Key bindings" window. See window/keymap_panel.hpp. Every rule about
// chords (one action per chord, bindReplacing naming who lost it) is app/keymap.hpp's; this file only
// asks the user and calls it.
#include "window/keymap_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <string_view>

namespace sf::editor {
namespace {

const ImVec4 kListeningColour{1.0f, 0.85f, 0.3f, 1.0f};
const ImVec4 kQuestionColour{1.0f, 0.6f, 0.35f, 1.0f};

bool containsIgnoringCase(std::string_view text, std::string_view part) {
    if (part.empty()) return true;
    const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
    return std::search(text.begin(), text.end(), part.begin(), part.end(),
                       [&lower](char a, char b) { return lower(a) == lower(b); }) != text.end();
}

const Keymap& defaultKeymap() {
    static const Keymap defaults = Keymap::defaults();
    return defaults;
}

}  // namespace

bool KeymapEditor::draw(EditorState& state, bool* open) {
    if (open != nullptr && !*open) {
        editing_.stop();
        return false;
    }
    ImGui::SetNextWindowSize(ImVec2(620.0f, 560.0f), ImGuiCond_FirstUseEver);
    const bool visible = ImGui::Begin("Key bindings", open);
    if (!visible || (open != nullptr && !*open)) {
        // Collapsed or just closed: a hidden editor must not keep swallowing keys.
        editing_.stop();
        ImGui::End();
        return false;
    }

    // Keys pressed while listening or asking are answers, not shortcuts.
    if (editing_.capturing()) state.keysCaptured = true;
    bool changed = editing_.takeKeys(state.keymap, state.keysPressed);

    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - 190.0f, 120.0f));
    ImGui::InputTextWithHint("##filter", "Filter by action or key", &filter_);
    ImGui::SameLine();
    const bool isDefault = state.keymap == defaultKeymap();
    ImGui::BeginDisabled(isDefault);
    if (ImGui::Button("Reset all to defaults")) changed = editing_.resetAll(state.keymap) || changed;
    ImGui::EndDisabled();

    if (editing_.listening()) {
        ImGui::TextColored(kListeningColour, "Press the new keys for %s (Escape cancels)",
                           actionLabel(*editing_.listening()));
    } else if (editing_.conflict()) {
        const KeymapEditing::Conflict question = *editing_.conflict();
        ImGui::TextColored(kQuestionColour, "%s is bound to %s", toString(question.chord).c_str(),
                           actionLabel(question.owner));
        ImGui::SameLine();
        if (ImGui::Button("Replace")) changed = editing_.replace(state.keymap) || changed;
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) editing_.cancel();
    } else if (!editing_.note().empty()) {
        ImGui::TextDisabled("%s", editing_.note().c_str());
    } else {
        ImGui::TextDisabled("Change a binding, then press the keys you want.");
    }

    constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                       ImGuiTableFlags_BordersOuter | ImGuiTableFlags_BordersInnerV;
    if (ImGui::BeginTable("##bindings", 3, kFlags, ImVec2(0.0f, 0.0f))) {
        ImGui::TableSetupScrollFreeze(0, 1);
        ImGui::TableSetupColumn("Action", ImGuiTableColumnFlags_WidthStretch);
        ImGui::TableSetupColumn("Keys", ImGuiTableColumnFlags_WidthFixed,
                                ImGui::CalcTextSize("Ctrl+Shift+Alt+PageDown").x);
        ImGui::TableSetupColumn("##buttons", ImGuiTableColumnFlags_WidthFixed,
                                ImGui::CalcTextSize("Change Clear Default").x +
                                    ImGui::GetStyle().FramePadding.x * 6 +
                                    ImGui::GetStyle().ItemSpacing.x * 2);
        ImGui::TableHeadersRow();
        for (std::size_t a = 0; a < kActionCount; ++a) {
            const auto action = static_cast<Action>(a);
            const std::optional<Chord> chord = state.keymap.chordFor(action);
            const std::string chordText = chord ? toString(*chord) : std::string("none");
            if (!containsIgnoringCase(actionLabel(action), filter_) &&
                !containsIgnoringCase(actionName(action), filter_) &&
                !containsIgnoringCase(chordText, filter_)) {
                continue;
            }
            ImGui::PushID(static_cast<int>(a));
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::AlignTextToFramePadding();
            ImGui::TextUnformatted(actionLabel(action));
            ImGui::TableSetColumnIndex(1);
            const bool listeningHere = editing_.listening() == action;
            if (listeningHere) {
                ImGui::TextColored(kListeningColour, "press keys...");
            } else if (chord) {
                ImGui::TextUnformatted(chordText.c_str());
            } else {
                ImGui::TextDisabled("none");
            }
            ImGui::TableSetColumnIndex(2);
            if (listeningHere) {
                if (ImGui::SmallButton("Cancel")) editing_.stop();
            } else if (ImGui::SmallButton("Change")) {
                // Keys are read from the next frame on: this frame's presses came before the click.
                editing_.listen(action);
            }
            ImGui::SameLine();
            ImGui::BeginDisabled(!chord.has_value());
            if (ImGui::SmallButton("Clear")) changed = editing_.clear(state.keymap, action) || changed;
            ImGui::EndDisabled();
            ImGui::SameLine();
            const std::optional<Chord> defaultChord = defaultKeymap().chordFor(action);
            ImGui::BeginDisabled(!defaultChord || chord == defaultChord);
            if (ImGui::SmallButton("Default") && defaultChord) {
                changed = editing_.restoreDefault(state.keymap, action) || changed;
            }
            ImGui::EndDisabled();
            ImGui::PopID();
        }
        ImGui::EndTable();
    }
    ImGui::End();
    return changed;
}

}  // namespace sf::editor
