// The File menu and what it does with files: new, open, save, save as, export OBJ and glTF, render PNG, and
// the file dialog each of them opens. Another export is a menu item, a DialogPurpose, its kDialogActions row,
// its openDialog and fileChosen cases and its function here (its Action goes to fileAction in
// window/actions.cpp).
#include "app/paths.hpp"
#include "view/scene_view.hpp"
#include "window/editor_app.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/io/gltf.hpp>
#include <sketchform/io/obj.hpp>
#include <sketchform/render/png.hpp>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <utility>

#ifndef SKETCHFORM_VERSION
#error "SKETCHFORM_VERSION must be the CMake project version (set by editor/CMakeLists.txt)"
#endif

namespace sf::editor {

namespace fs = std::filesystem;

void App::fileMenu() {
    if (ImGui::BeginMenu("File")) {
        menuItem(Action::NewFile);
        menuItem(Action::Open, true, "Open...");
        if (ImGui::BeginMenu("Open recent", !state_.recent.items().empty())) {
            for (const fs::path& path : state_.recent.items()) {
                if (ImGui::MenuItem(path.filename().string().c_str(), path.parent_path().string().c_str())) {
                    state_.openRequest = path;
                }
            }
            ImGui::Separator();
            if (ImGui::MenuItem("Clear the list")) {
                state_.recent.clear();
                if (configDir_) (void)saveRecentFiles(state_.recent, recentFilesFile(*configDir_));
            }
            ImGui::EndMenu();
        }
        menuItem(Action::Save);
        menuItem(Action::SaveAs, true, "Save as...");
        ImGui::Separator();
        menuItem(Action::ExportObj, true, "Export OBJ...");
        menuItem(Action::ExportGltf, true, "Export glTF...");
        menuItem(Action::RenderPng, true, "Render PNG...");
        ImGui::Separator();
        menuItem(Action::ReferenceImage, true, "Reference image...");
        menuItem(Action::ToggleReference, true, "Show / hide reference image");
        ImGui::Separator();
        if (ImGui::MenuItem("Preferences...")) showPreferences_ = true;
        if (ImGui::MenuItem("Key bindings...")) showKeymap_ = true;
        ImGui::Separator();
        menuItem(Action::Quit);
        ImGui::EndMenu();
    }
}

namespace {

// The File menu's actions that open the file dialog, and what for.
constexpr std::pair<Action, DialogPurpose> kDialogActions[] = {
    {Action::Open, DialogPurpose::Open},           {Action::SaveAs, DialogPurpose::SaveAs},
    {Action::ExportObj, DialogPurpose::ExportObj}, {Action::ExportGltf, DialogPurpose::ExportGltf},
    {Action::RenderPng, DialogPurpose::RenderPng},
};

}  // namespace

// What runAction hands here: the File menu's actions.
void App::fileAction(Action action) {
    if (action == Action::NewFile) {
        if (state_.session.dirty()) {
            ask(Pending::NewFile);
        } else {
            newFile();
        }
    } else if (action == Action::Save) {
        save();
    }
    for (const auto& [dialogAction, purpose] : kDialogActions) {
        if (dialogAction == action) openDialog(purpose);
    }
}

void App::openDialog(DialogPurpose purpose) {
    dialogPurpose_ = purpose;
    const std::string stem = state_.path.empty() ? "untitled" : state_.path.stem().string();
    switch (purpose) {
        case DialogPurpose::Open:
            fileDialog_.open(FileDialogMode::Open, "Open project", dialogFolder(), ".sketchform");
            break;
        case DialogPurpose::SaveAs:
            fileDialog_.open(FileDialogMode::Save, "Save project as", dialogFolder(), ".sketchform",
                             stem + ".sketchform");
            break;
        case DialogPurpose::ExportObj:
            fileDialog_.open(FileDialogMode::Save, "Export OBJ", dialogFolder(), ".obj", stem + ".obj");
            break;
        case DialogPurpose::ExportGltf:
            fileDialog_.open(FileDialogMode::Save, "Export glTF (.glb, or .gltf with a .bin)", dialogFolder(),
                             ".glb", stem + ".glb");
            break;
        case DialogPurpose::RenderPng:
            fileDialog_.open(FileDialogMode::Save, "Render PNG", dialogFolder(), ".png", stem + ".png");
            break;
        case DialogPurpose::ReferenceImage:
            fileDialog_.open(FileDialogMode::Open, "Reference image (PNG or JPEG)", dialogFolder(),
                             ".png .jpg .jpeg");
            break;
        case DialogPurpose::ExportFused:
            // No extension filter: the name chooses .obj or .glb (none: .obj, see fuse_action.cpp).
            fileDialog_.open(FileDialogMode::Save, "Export fused mesh (.obj or .glb)", dialogFolder(), "",
                             stem + "_fused.obj");
            break;
    }
}

fs::path App::dialogFolder() const {
    if (!state_.path.empty()) return state_.path.parent_path();
    std::error_code ec;
    return fs::current_path(ec);
}

// The file dialog's choice, for what it was opened for.
void App::fileChosen(const fs::path& path) {
    switch (dialogPurpose_) {
        case DialogPurpose::Open:
            state_.openRequest = path;
            break;
        case DialogPurpose::SaveAs:
            if (saveTo(path)) {
                continuePending();
            } else {
                pending_ = Pending::None;
            }
            break;
        case DialogPurpose::ExportObj:
            exportObj(path);
            break;
        case DialogPurpose::ExportGltf:
            exportGltf(path);
            break;
        case DialogPurpose::RenderPng:
            renderPng(path);
            break;
        case DialogPurpose::ExportFused:
            exportFused(path);
            break;
        case DialogPurpose::ReferenceImage:
            chooseReference(path);
            break;
    }
}

bool App::saveTo(const fs::path& path) {
    if (viewport_.toolRunning()) viewport_.toolKey(state_, Key::Escape);
    state_.session.commit();  // a slider still held: keep what it shows
    Result<void> saved = state_.session.save(path);
    if (!saved) {
        state_.report("Could not save: " + saved.error().message, true);
        return false;
    }
    std::error_code ec;
    state_.path = fs::absolute(path, ec);
    state_.recent.add(state_.path);
    if (configDir_) (void)saveRecentFiles(state_.recent, recentFilesFile(*configDir_));
    if (autosaver_) (void)autosaver_->setDocumentPath(state_.path);
    state_.report("Saved " + state_.path.string());
    if (options_.printLayout) out_ << "saved " << state_.path.string() << std::endl;
    return true;
}

void App::save() {
    if (state_.path.empty()) {
        openDialog(DialogPurpose::SaveAs);
    } else {
        (void)saveTo(state_.path);
    }
}

void App::openPath(const fs::path& path) {
    Result<EditorSession> opened = EditorSession::open(path);
    if (!opened) {
        errorDialog_ = opened.error().message;
        errorDialogOpen_ = true;
        if (options_.printLayout) out_ << "error " << errorDialog_ << std::endl;
        state_.recent.remove(path);
        return;
    }
    state_.session = std::move(*opened);
    std::error_code ec;
    state_.path = fs::absolute(path, ec);
    const Document& doc = state_.session.document();
    state_.selected = doc.components().empty() ? kNoComponent : doc.components().front().id;
    state_.layer = LayerTarget{};
    state_.frame = static_cast<float>(doc.timeline().startFrame);
    state_.playing = false;
    evaluator_.clear();
    viewport_.reframe();
    state_.recent.add(state_.path);
    if (configDir_) (void)saveRecentFiles(state_.recent, recentFilesFile(*configDir_));
    if (autosaver_) (void)autosaver_->setDocumentPath(state_.path);
    state_.report("Opened " + state_.path.string());
}

void App::newFile() {
    state_.session = EditorSession();
    state_.path.clear();
    state_.selected = kNoComponent;
    state_.layer = LayerTarget{};
    state_.frame = static_cast<float>(state_.session.document().timeline().startFrame);
    state_.playing = false;
    evaluator_.clear();
    viewport_.reframe();
    if (autosaver_) (void)autosaver_->setDocumentPath({});
    state_.report("New project: draw a profile on the canvas to make a lathe");
}

void App::exportObj(const fs::path& path) {
    Result<PosedDocument> posed = poseAt(state_.session.document(), state_.keyFrame());
    if (!posed) {
        state_.report("Export failed: " + posed.error().message, true);
        return;
    }
    Result<ObjExportReport> written = sf::exportObj(posed->document, path);
    if (!written) {
        state_.report("Export failed: " + written.error().message, true);
        return;
    }
    state_.report("Exported " + std::to_string(written->objects) + " objects, " +
                  std::to_string(written->faces) + " faces to " + path.string());
}

// The whole timeline of an animated project (as `sketchform export -o OUT.glb` does), else the scene
// as it stands; the default tolerance.
void App::exportGltf(const fs::path& path) {
    GltfOptions options;
    options.threads = std::max(1u, std::thread::hardware_concurrency());
    options.generator = std::string("Sketchform ") + SKETCHFORM_VERSION;
    options.animationName = state_.path.empty() ? "untitled" : state_.path.stem().string();
    Result<GltfExportReport> written = sf::exportGltf(state_.session.document(), path, options);
    if (!written) {
        state_.report("Export failed: " + written.error().message, true);
        return;
    }
    std::string summary = "Exported " + std::to_string(written->nodes) + " nodes";
    if (written->frames > 1) {
        summary += ", " + std::to_string(written->frames) + " frames with " +
                   std::to_string(written->morphTargets) + " morph targets";
    }
    summary += " to " + path.string();
    if (!written->errors.empty()) {
        summary +=
            " (left out " + written->errors.front() +
            (written->errors.size() > 1 ? " and " + std::to_string(written->errors.size() - 1) + " more)"
                                        : ")");
    }
    state_.report(summary, !written->errors.empty());
    if (options_.printLayout) out_ << "exported " << path.string() << std::endl;
}

void App::renderPng(const fs::path& path) {
    // Full detail at the current frame, from a fresh Evaluator and renderer so the viewport's caches
    // (which may hold preview meshes) are untouched.
    Evaluator full;
    (void)full.evaluate(state_.session.document(), state_.frame,
                        std::max(1u, std::thread::hardware_concurrency()));
    const glm::uvec2 size = viewport_.pixelSize();
    const float aspect = size.y > 0 ? static_cast<float>(size.x) / static_cast<float>(size.y) : 16.0f / 9.0f;
    const std::uint32_t height = 1080;
    const auto width = static_cast<std::uint32_t>(std::clamp(std::lround(1080.0f * aspect), 1L, 16384L));
    Result<RenderTarget> target = RenderTarget::create(*context_, {width, height, 4});
    Result<SceneRenderer> renderer = SceneRenderer::create(*context_);
    if (!target || !renderer) {
        state_.report("Render failed: " + (target ? renderer.error().message : target.error().message), true);
        return;
    }
    std::vector<DrawItem> items = drawItems(state_.session.document(), full);
    ViewOptions view;
    view.grid = view.axes = state_.preferences.showGrid;
    Result<RenderStats> drawn = renderer->render(*target, viewport_.camera, items, view);
    Result<RgbaImage> image = drawn ? target->readback() : Result<RgbaImage>(drawn.error());
    Result<void> written = image ? writePng(path, *image) : Result<void>(image.error());
    if (!written) {
        state_.report("Render failed: " + written.error().message, true);
        return;
    }
    state_.report("Rendered " + std::to_string(width) + "x" + std::to_string(height) + " to " +
                  path.string());
}

}  // namespace sf::editor
