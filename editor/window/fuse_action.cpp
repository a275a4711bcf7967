// window/fuse_action.cpp: Fuse (issue 15), from a component row's context menu or Edit > Fuse: the
// selected component and its visible descendants, or every visible component, fused into one closed
// mesh (io/fused.hpp) at the current frame and exported through the save dialog. The Document is not touched:
// the components stay editable, and the fused mesh is only the file. It runs on the UI thread like the other
// exports (a second or two for the examples at the default voxel size).
#include "window/editor_app.hpp"

#include "app/fuse_selection.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/io/fused.hpp>

#include <string>
#include <vector>

namespace sf::editor {
namespace fs = std::filesystem;

void App::startFuse() {
    fuseRoot_ = state_.selected;
    openDialog(DialogPurpose::ExportFused);
}

void App::exportFused(const fs::path& chosen) {
    fs::path path = chosen;
    if (path.extension().empty()) path += ".obj";
    if (!fusedExtensionSupported(path)) {
        state_.report("Fuse: name the file .obj or .glb (" + path.filename().string() + ")", true);
        return;
    }
    Result<PosedDocument> posed = poseAt(state_.session.document(), state_.keyFrame());
    if (!posed) {
        state_.report("Fuse failed: " + posed.error().message, true);
        return;
    }
    const Document& doc = posed->document;
    const bool selection = fuseRoot_ != kNoComponent && doc.find(fuseRoot_) != nullptr;
    const std::vector<ComponentId> components = fuseSelection(doc, fuseRoot_);
    Result<FuseReport> report = fuseDocument(doc, {}, selection ? &components : nullptr);
    if (!report) {
        state_.report("Fuse failed: " + report.error().message, true);
        return;
    }
    if (Result<void> written =
            writeFused(report->mesh, path, std::string("Sketchform ") + SKETCHFORM_VERSION);
        !written) {
        state_.report("Fuse failed: " + written.error().message, true);
        return;
    }
    std::string summary = "Fused " + std::to_string(report->components) + " components into one mesh of " +
                          std::to_string(report->mesh.faceCount()) + " faces: " + path.string();
    if (!report->errors.empty()) summary += " (skipped " + report->errors.front() + ")";
    state_.report(summary, !report->errors.empty());
}

}  // namespace sf::editor
