// window/file_dialog.cpp: the file dialog drawn as an ImGui modal popup over app/file_browser.hpp.
// See window/file_dialog.hpp for what it offers.
#include "window/file_dialog.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <utility>

namespace sf::editor {
namespace fs = std::filesystem;
namespace {

const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};
constexpr const char* kOverwritePopup = "Replace file?###sf-file-dialog-overwrite";

// ImGui reads "##" in a label as the start of an id; a file called "a##b" must still show whole.
std::string shown(std::string_view name) {
    std::string text;
    text.reserve(name.size());
    for (std::size_t i = 0; i < name.size(); ++i) {
        text += name[i];
        if (name[i] == '#' && i + 1 < name.size() && name[i + 1] == '#') text += ' ';
    }
    return text;
}

bool keyPressed(ImGuiKey key) {
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false);
}

bool enterPressed() {
    return keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter);
}

}  // namespace

void FileDialog::open(FileDialogMode mode, std::string title, fs::path folder, std::string extension,
                      std::string suggestedName) {
    open_ = true;
    openPopup_ = true;
    focusName_ = true;
    mode_ = mode;
    title_ = std::move(title);
    name_ = mode == FileDialogMode::Save ? std::move(suggestedName) : std::string();
    selected_ = -1;
    enterRequest_.reset();
    confirmRequest_ = false;
    overwrite_.reset();
    ListOptions options;
    options.extension = std::move(extension);
    Result<void> started = browser_.start(folder, std::move(options), homeFolder());
    error_ = started ? std::string() : started.error().message;
}

void FileDialog::close() {
    open_ = false;
    overwrite_.reset();
    ImGui::CloseCurrentPopup();
}

void FileDialog::enterFolder(const fs::path& folder) {
    Result<void> entered = browser_.enter(folder);
    error_ = entered ? std::string() : entered.error().message;
    if (entered) selected_ = -1;
}

std::optional<fs::path> FileDialog::confirm() {
    const BrowseMode mode = mode_ == FileDialogMode::Save ? BrowseMode::Save : BrowseMode::Open;
    // Nothing typed but a folder picked in the list: OK opens it, as a double click would.
    const std::vector<FileEntry>& entries = browser_.entries();
    if (name_.find_first_not_of(" \t") == std::string::npos && selected_ >= 0 &&
        selected_ < static_cast<int>(entries.size()) &&
        entries[static_cast<std::size_t>(selected_)].isFolder) {
        enterFolder(browser_.folder() / entries[static_cast<std::size_t>(selected_)].name);
        return std::nullopt;
    }
    // A typed folder is entered rather than refused: typing "~/art" and Enter goes there.
    if (Result<fs::path> typed = expandTyped(name_, browser_.folder(), browser_.home());
        typed && isFolder(*typed)) {
        enterFolder(*typed);
        if (error_.empty()) name_.clear();
        focusName_ = true;
        return std::nullopt;
    }
    Result<fs::path> chosen = browser_.choose(name_, mode);
    if (!chosen) {
        error_ = chosen.error().message;
        focusName_ = true;
        return std::nullopt;
    }
    error_.clear();
    if (mode == BrowseMode::Save && wouldOverwrite(*chosen)) {
        overwrite_ = *chosen;
        overwriteFrame_ = ImGui::GetFrameCount();
        ImGui::OpenPopup(kOverwritePopup);
        return std::nullopt;
    }
    close();
    return chosen.value();
}

void FileDialog::drawPathBar() {
    if (ImGui::Button("Up")) enterFolder(parentFolder(browser_.folder()));
    ImGui::SameLine();
    if (ImGui::Button("Home")) enterFolder(browser_.home());
    ImGui::SameLine();
    if (ImGui::Button("Refresh")) {
        Result<void> refreshed = browser_.refresh();
        error_ = refreshed ? std::string() : refreshed.error().message;
        selected_ = -1;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    const std::vector<Crumb> crumbs = breadcrumb(browser_.folder());
    for (std::size_t i = 0; i < crumbs.size(); ++i) {
        ImGui::SameLine(0.0f, i <= 1 ? ImGui::GetStyle().ItemSpacing.x : 2.0f);
        if (i > 1) {
            ImGui::TextDisabled("/");
            ImGui::SameLine(0.0f, 2.0f);
        }
        ImGui::PushID(static_cast<int>(i));
        // Wrap onto the next line rather than running off the dialog's edge.
        const float width =
            ImGui::CalcTextSize(shown(crumbs[i].label).c_str()).x + ImGui::GetStyle().FramePadding.x * 2;
        if (i > 0 && ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
        if (ImGui::Button(shown(crumbs[i].label).c_str())) enterRequest_ = crumbs[i].folder;
        ImGui::PopID();
    }
}

void FileDialog::drawEntries() {
    const std::vector<FileEntry>& entries = browser_.entries();
    // Below the list: the name row and the button row.
    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetStyle().ItemSpacing.y;
    constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                       ImGuiTableFlags_BordersOuter | ImGuiTableFlags_BordersInnerV |
                                       ImGuiTableFlags_Resizable;
    if (!ImGui::BeginTable("##entries", 3, kFlags, ImVec2(0.0f, -footer))) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("Name", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("Size", ImGuiTableColumnFlags_WidthFixed,
                            ImGui::CalcTextSize("1023 KiB").x + 8.0f);
    ImGui::TableSetupColumn("Modified", ImGuiTableColumnFlags_WidthFixed,
                            ImGui::CalcTextSize("2000-00-00 00:00").x + 8.0f);
    ImGui::TableHeadersRow();
    if (entries.empty()) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextDisabled(error_.empty() ? "(no matching files here)" : "(nothing to show)");
    }
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(entries.size()));
    while (clipper.Step()) {
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const FileEntry& entry = entries[static_cast<std::size_t>(i)];
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::PushID(i);
            const std::string label = shown(entry.name) + (entry.isFolder ? "/" : "");
            constexpr ImGuiSelectableFlags kRow =
                ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick;
            if (entry.isFolder) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.75f, 1.0f, 1.0f));
            const bool pressed = ImGui::Selectable(label.c_str(), selected_ == i, kRow);
            if (entry.isFolder) ImGui::PopStyleColor();
            if (pressed) {
                selected_ = i;
                if (!entry.isFolder) name_ = entry.name;
                if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                    if (entry.isFolder) {
                        enterRequest_ = browser_.folder() / entry.name;
                    } else {
                        confirmRequest_ = true;
                    }
                }
            }
            ImGui::TableSetColumnIndex(1);
            if (!entry.isFolder) ImGui::TextUnformatted(formatSize(entry.size).c_str());
            ImGui::TableSetColumnIndex(2);
            ImGui::TextDisabled("%s", formatModified(entry.modified).c_str());
            ImGui::PopID();
        }
    }
    ImGui::EndTable();
}

std::optional<fs::path> FileDialog::drawOverwriteQuestion() {
    if (!ImGui::BeginPopupModal(kOverwritePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        // Closed some other way than our buttons: treat as Cancel.
        if (overwrite_ && !ImGui::IsPopupOpen(kOverwritePopup)) overwrite_.reset();
        return std::nullopt;
    }
    std::optional<fs::path> chosen;
    if (overwrite_) {
        ImGui::Text("%s already exists.", overwrite_->string().c_str());
        ImGui::TextUnformatted("Replace it? (Enter replaces, Escape goes back)");
        ImGui::Spacing();
        const bool answerKeys = ImGui::GetFrameCount() > overwriteFrame_;
        if (ImGui::Button("Replace") || (answerKeys && enterPressed())) {
            chosen = *overwrite_;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || (answerKeys && keyPressed(ImGuiKey_Escape))) {
            overwrite_.reset();
            focusName_ = true;
            ImGui::CloseCurrentPopup();
        }
    } else {
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return chosen;
}

std::optional<fs::path> FileDialog::draw() {
    if (!open_) return std::nullopt;
    const std::string popup = title_ + "###sf-file-dialog";
    if (openPopup_) {
        ImGui::OpenPopup(popup.c_str());
        openPopup_ = false;
    }
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->GetWorkCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(
        ImVec2(std::min(760.0f, viewport->WorkSize.x * 0.95f), std::min(520.0f, viewport->WorkSize.y * 0.9f)),
        ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(popup.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        // Something else closed the popup (another modal replaced it): the dialog is cancelled.
        open_ = false;
        return std::nullopt;
    }

    drawPathBar();
    std::string extensions;  // "*.png, *.jpg" from ".png .jpg"
    for (char c : browser_.options().extension) {
        if (c == ' ') {
            extensions += ", ";
        } else {
            if (extensions.empty() || extensions.back() == ' ') extensions += '*';
            extensions += c;
        }
    }
    ImGui::TextDisabled("%s", extensions.empty() ? "Showing folders and all files"
                                                 : ("Showing folders and " + extensions + " files").c_str());
    ImGui::SameLine();
    bool hidden = browser_.options().showHidden;
    if (ImGui::Checkbox("Hidden", &hidden)) {
        Result<void> shownAgain = browser_.setShowHidden(hidden);
        error_ = shownAgain ? std::string() : shownAgain.error().message;
        selected_ = -1;
    }
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    }

    drawEntries();

    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(mode_ == FileDialogMode::Save ? "File name" : "File");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    if (focusName_ && !overwrite_) ImGui::SetKeyboardFocusHere();
    const bool typedEnter = ImGui::InputText(
        "##name", &name_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (ImGui::IsItemActive()) focusName_ = false;

    const bool confirmKey =
        !overwrite_ && (typedEnter || (enterPressed() && !ImGui::IsAnyItemActive() &&
                                       ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)));
    const bool okClicked =
        ImGui::Button(mode_ == FileDialogMode::Save ? "Save" : "Open", ImVec2(100.0f, 0.0f));
    ImGui::SameLine();
    const bool cancelClicked = ImGui::Button("Cancel", ImVec2(100.0f, 0.0f));

    std::optional<fs::path> chosen;
    if (enterRequest_) {
        enterFolder(*enterRequest_);
        enterRequest_.reset();
    }
    if (cancelClicked || (!overwrite_ && keyPressed(ImGuiKey_Escape))) {
        close();
    } else if (okClicked || confirmKey || confirmRequest_) {
        chosen = confirm();
    }
    confirmRequest_ = false;

    if (open_) {
        if (std::optional<fs::path> replaced = drawOverwriteQuestion()) {
            chosen = std::move(replaced);
            close();
        }
    }
    ImGui::EndPopup();
    return chosen;
}

}  // namespace sf::editor
