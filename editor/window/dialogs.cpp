// The dialogs of "Never lose work" (issue 5): unsaved changes before anything that would drop them, a
// file that failed to open (the current work stays), crash recovery at start; and the Preferences window.
#include "window/editor_app.hpp"

#include <imgui.h>

#include <optional>
#include <string>

namespace sf::editor {

namespace fs = std::filesystem;

void App::dialogs() {
    unsavedChangesDialog();
    openFailedDialog();
    recoveryDialog();
    // The file dialog.
    if (std::optional<fs::path> chosen = fileDialog_.draw()) {
        fileChosen(*chosen);
    } else if (!fileDialog_.isOpen() && dialogPurpose_ == DialogPurpose::SaveAs &&
               pending_ != Pending::None && !askOpen_) {
        pending_ = Pending::None;  // Save As was cancelled: stay (afterSave(false))
    }
    preferencesWindow();
    referenceWindow();
}

// Unsaved changes: save, discard or cancel before quitting, a new file or opening another.
void App::unsavedChangesDialog() {
    if (askOpen_) ImGui::OpenPopup("Unsaved changes");
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string name = state_.path.empty() ? "untitled" : state_.path.filename().string();
        ImGui::Text("Save the changes to %s first?", name.c_str());
        std::optional<QuitAnswer> answer;
        if (ImGui::Button("Save")) answer = QuitAnswer::Save;
        ImGui::SameLine();
        if (ImGui::Button("Discard")) answer = QuitAnswer::Discard;
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            answer = QuitAnswer::Cancel;
        }
        if (answer) {
            askOpen_ = false;
            ImGui::CloseCurrentPopup();
            switch (answerQuit(*answer)) {
                case QuitStep::Save:
                    if (state_.path.empty()) {
                        openDialog(DialogPurpose::SaveAs);  // continues after the dialog
                    } else if (afterSave(saveTo(state_.path)) == QuitStep::Exit) {
                        continuePending();
                    } else {
                        pending_ = Pending::None;
                    }
                    break;
                case QuitStep::Exit:
                    continuePending();
                    break;
                default:
                    pending_ = Pending::None;
                    break;
            }
        }
        ImGui::EndPopup();
    }
}

// A file that failed to open.
void App::openFailedDialog() {
    if (errorDialogOpen_) ImGui::OpenPopup("Could not open");
    if (ImGui::BeginPopupModal("Could not open", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(560.0f);
        ImGui::TextUnformatted(errorDialog_.c_str());
        ImGui::PopTextWrapPos();
        ImGui::TextDisabled("Your current work is unchanged.");
        if (ImGui::Button("OK") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            errorDialogOpen_ = false;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

// Crash recovery, asked once at start.
void App::recoveryDialog() {
    if (offerRecovery_ && !recoveryAsked_) {
        ImGui::OpenPopup("Restore work?");
        recoveryAsked_ = true;
    }
    if (ImGui::BeginPopupModal("Restore work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const CrashedSession& crashed = *offerRecovery_;
        const std::string from = crashed.document.empty() ? "an untitled project" : crashed.document.string();
        ImGui::Text("Sketchform did not close cleanly last time.");
        ImGui::Text("Restore the autosaved work on %s?", from.c_str());
        if (ImGui::Button("Restore")) {
            Result<EditorSession> restored =
                EditorSession::open(crashed.autosave, EditorSession::OpenAs::Recovered);
            if (restored) {
                state_.session = std::move(*restored);
                state_.path = crashed.document;
                state_.selected = kNoComponent;
                evaluator_.clear();
                viewport_.reframe();
                if (autosaver_) (void)autosaver_->setDocumentPath(state_.path);
                (void)forgetCrashedSession(crashed);
                state_.report("Restored the autosaved work: save it to keep it");
            } else {
                state_.report("Could not restore: " + restored.error().message, true);
            }
            offerRecovery_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard it")) {
            (void)forgetCrashedSession(crashed);
            offerRecovery_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Ask next time")) {
            offerRecovery_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

// Preferences, saved as they change.
void App::preferencesWindow() {
    if (showPreferences_) {
        ImGui::SetNextWindowSize({420.0f, 0.0f}, ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Preferences", &showPreferences_)) {
            Preferences& p = state_.preferences;
            const Preferences before = p;
            ImGui::SliderInt("Autosave every (minutes; at next start)", &p.autosaveMinutes, 1, 60);
            ImGui::Checkbox("Grid and axes", &p.showGrid);
            ImGui::Checkbox("Screen detail (as fine as the screen shows)", &p.screenDetail);
            ImGui::Checkbox("Coarser preview while moving", &p.previewDetail);
            ImGui::SliderFloat("Frame budget (ms)", &p.frameBudgetMs, 4.0f, 100.0f, "%.0f");
            int msaa = p.msaaSamples == 1 ? 0 : p.msaaSamples == 2 ? 1 : p.msaaSamples == 4 ? 2 : 3;
            if (ImGui::Combo("Multisampling", &msaa,
                             "off\0"
                             "2x\0"
                             "4x\0"
                             "8x\0"))
                p.msaaSamples = 1 << msaa;
            ImGui::Checkbox("Onion skins", &p.onionSkins);
            ImGui::BeginDisabled(!p.onionSkins);
            ImGui::SameLine();
            ImGui::Checkbox("of every layer", &p.onionSkinsAllLayers);
            ImGui::EndDisabled();
            ImGui::SliderInt("Threads (0: all cores)", &p.threads, 0, 64);
            int pass = p.vertexPass == "cpu" ? 1 : p.vertexPass == "gpu" ? 2 : 0;
            if (ImGui::Combo("Vertex pass", &pass,
                             "auto (GPU on a GPU, CPU on lavapipe)\0"
                             "CPU (vertices uploaded)\0"
                             "GPU (compute shader)\0")) {
                p.vertexPass = pass == 1 ? "cpu" : pass == 2 ? "gpu" : "auto";
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", vertexPassReason_.c_str());
            ImGui::SliderFloat("Interface scale (at next start)", &p.uiScale, 0.5f, 3.0f, "%.2f");
            int theme = p.theme == "light" ? 1 : 0;
            if (ImGui::Combo("Theme", &theme,
                             "dark\0"
                             "light\0")) {
                p.theme = theme == 1 ? "light" : "dark";
                applyTheme(p.theme);
            }
            ImGui::Checkbox("Vsync (at next start)", &p.vsync);
            if (p.vertexPass != before.vertexPass) {
                if (Result<void> applied = applyVertexPass(); !applied) {
                    state_.report("Vertex pass: " + applied.error().message, true);
                }
            }
            if (!(p == before) && configDir_) {
                if (Result<void> saved = savePreferences(p, preferencesFile(*configDir_)); !saved) {
                    state_.report("Could not save the preferences: " + saved.error().message, true);
                }
            }
        }
        ImGui::End();
    }
}

void App::requestQuit() {
    if (options_.benchmarkFrames) {
        running_ = false;
        return;
    }
    switch (decideQuit(QuitReason::UserRequest, state_.session.dirty())) {
        case QuitStep::Exit:
            running_ = false;
            break;
        case QuitStep::Ask:
            ask(Pending::Quit);
            break;
        default:
            break;
    }
}

void App::ask(Pending then) {
    pending_ = then;
    askOpen_ = true;
}

void App::continuePending() {
    const Pending pending = pending_;
    pending_ = Pending::None;
    switch (pending) {
        case Pending::Quit:
            running_ = false;
            break;
        case Pending::NewFile:
            newFile();
            break;
        case Pending::OpenFile:
            openPath(pendingPath_);
            break;
        case Pending::None:
            break;
    }
}

}  // namespace sf::editor
