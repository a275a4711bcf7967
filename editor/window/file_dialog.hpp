// window/file_dialog.hpp: an ImGui file browser for Open, Save As, Export and Render (issue 5: a file
// dialog that works on a plain Linux desktop without extra services).
//
// Who may include: editor/window only.
//
// Keyboard alone: the name field has the focus when the dialog opens (its text selected, so typing
// replaces a suggested name); typing a path (absolute, relative to the folder shown, or from "~") and
// pressing Enter chooses it, or enters it when it names a folder. Escape cancels. In Save mode an
// existing file is replaced only after "Replace" (or Enter) in a second, nested confirmation. Errors
// (a folder that cannot be read, a name into a missing folder) show in red inside the dialog. The
// logic is app/file_browser.hpp's; this file only draws it.
#pragma once

#include "app/file_browser.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace sf::editor {

enum class FileDialogMode : unsigned char { Open, Save };

class FileDialog {
public:
    // Shows the dialog from the next draw(): `title` as its heading, files ending in `extension`
    // (".sketchform", ".obj", ".png"), starting in `folder` (a missing one falls back to its nearest
    // existing parent, then the home folder). Save mode offers `suggestedName` and adds the extension
    // when the typed name lacks it.
    void open(FileDialogMode mode, std::string title, std::filesystem::path folder, std::string extension,
              std::string suggestedName = {});
    [[nodiscard]] bool isOpen() const { return open_; }
    // Draws the dialog while open. Returns the chosen file once, on the frame the user confirms (Save:
    // after confirming an overwrite); Cancel or Escape closes it and returns nothing.
    std::optional<std::filesystem::path> draw();

private:
    void enterFolder(const std::filesystem::path& folder);
    // Tries to finish with what the name field holds: chooses it, enters it when it is a folder, asks
    // before overwriting, or shows why not. Returns the file when the dialog is done.
    std::optional<std::filesystem::path> confirm();
    void drawPathBar();
    void drawEntries();
    std::optional<std::filesystem::path> drawOverwriteQuestion();
    void close();

    bool open_ = false;
    bool openPopup_ = false;  // open() was called: OpenPopup on the next draw()
    bool focusName_ = false;  // give the name field the keyboard focus until it has it
    FileDialogMode mode_ = FileDialogMode::Open;
    std::string title_;
    FolderBrowser browser_;
    std::string name_;   // the name field
    std::string error_;  // shown in red; cleared by the next successful step
    int selected_ = -1;  // index into browser_.entries(), -1: none
    // Set while drawing the list (inside its child window) and acted on afterwards at the popup's
    // top level, where the nested overwrite popup's id must be opened.
    std::optional<std::filesystem::path> enterRequest_;
    bool confirmRequest_ = false;
    std::optional<std::filesystem::path> overwrite_;  // the file the overwrite question is about
    int overwriteFrame_ = 0;  // the frame it was asked: the Enter that asked does not also answer
};

}  // namespace sf::editor
