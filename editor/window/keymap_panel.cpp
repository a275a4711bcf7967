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

void KeymapEditor::stop() {
    listening_.reset();
    conflict_.reset();
}

bool KeymapEditor::offer(EditorState& state, Action action, Chord chord) {
    const std::optional<Action> owner = state.keymap.actionFor(chord);
    if (owner && *owner != action) {
        conflict_ = Conflict{action, chord, *owner};
        note_.clear();
        return false;
    }
    if (state.keymap.chordFor(action) == chord) {
        note_ = std::string(actionLabel(action)) + " already has " + toString(chord);
        return false;
    }
    Result<void> bound = state.keymap.bind(action, chord);
    note_ = bound ? std::string(actionLabel(action)) + " is now " + toString(chord) : bound.error().message;
    return bound.ok();
}

bool KeymapEditor::takeKeys(EditorState& state) {
    if (!listening_ && !conflict_) return false;
    // Keys pressed while listening or asking are answers, not shortcuts.
    state.keysCaptured = true;
    for (const Chord& chord : state.keysPressed) {
        const bool escape = chord.key == Key::Escape && chord.modifiers == 0;
        if (conflict_) {
            if (!escape) continue;
            conflict_.reset();
            return false;
        }
        if (escape) {
            listening_.reset();
            note_.clear();
            return false;
        }
        const Action action = *listening_;
        listening_.reset();
        return offer(state, action, chord);
    }
    return false;
}

bool KeymapEditor::draw(EditorState& state, bool* open) {
    if (open != nullptr && !*open) {
        stop();
        return false;
    }
    ImGui::SetNextWindowSize(ImVec2(620.0f, 560.0f), ImGuiCond_FirstUseEver);
    const bool visible = ImGui::Begin("Key bindings", open);
    if (!visible || (open != nullptr && !*open)) {
        // Collapsed or just closed: a hidden editor must not keep swallowing keys.
        stop();
        ImGui::End();
        return false;
    }

    bool changed = takeKeys(state);

    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - 190.0f, 120.0f));
    ImGui::InputTextWithHint("##filter", "Filter by action or key", &filter_);
    ImGui::SameLine();
    const bool isDefault = state.keymap == defaultKeymap();
    ImGui::BeginDisabled(isDefault);
    if (ImGui::Button("Reset all to defaults")) {
        stop();
        state.keymap = defaultKeymap();
        note_ = "Every action has its default key again";
        changed = true;
    }
    ImGui::EndDisabled();

    if (listening_) {
        ImGui::TextColored(kListeningColour, "Press the new keys for %s (Escape cancels)",
                           actionLabel(*listening_));
    } else if (conflict_) {
        const Conflict question = *conflict_;
        ImGui::TextColored(kQuestionColour, "%s is bound to %s", toString(question.chord).c_str(),
                           actionLabel(question.owner));
        ImGui::SameLine();
        if (ImGui::Button("Replace")) {
            const std::optional<Action> lost = state.keymap.bindReplacing(question.action, question.chord);
            note_ = std::string(actionLabel(question.action)) + " is now " + toString(question.chord);
            if (lost) note_ += "; " + std::string(actionLabel(*lost)) + " is unbound";
            conflict_.reset();
            changed = true;
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) conflict_.reset();
    } else if (!note_.empty()) {
        ImGui::TextDisabled("%s", note_.c_str());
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
            const bool listeningHere = listening_ == action;
            if (listeningHere) {
                ImGui::TextColored(kListeningColour, "press keys...");
            } else if (chord) {
                ImGui::TextUnformatted(chordText.c_str());
            } else {
                ImGui::TextDisabled("none");
            }
            ImGui::TableSetColumnIndex(2);
            if (listeningHere) {
                if (ImGui::SmallButton("Cancel")) listening_.reset();
            } else if (ImGui::SmallButton("Change")) {
                // Keys are read from the next frame on: this frame's presses came before the click.
                listening_ = action;
                conflict_.reset();
                note_.clear();
            }
            ImGui::SameLine();
            ImGui::BeginDisabled(!chord.has_value());
            if (ImGui::SmallButton("Clear")) {
                stop();
                state.keymap.unbind(action);
                note_ = std::string(actionLabel(action)) + " is unbound";
                changed = true;
            }
            ImGui::EndDisabled();
            ImGui::SameLine();
            const std::optional<Chord> defaultChord = defaultKeymap().chordFor(action);
            ImGui::BeginDisabled(!defaultChord || chord == defaultChord);
            if (ImGui::SmallButton("Default") && defaultChord) {
                stop();
                changed = offer(state, action, *defaultChord) || changed;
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
