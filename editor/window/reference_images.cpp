// The reference images under the canvas (issue 17): keeping the decoded pictures in step with the
// Document's, the canvas's picture layer (composed on the CPU, copied into the window under the UI),
// File > Reference image and its window, and the key that shows or hides one. The placement logic is
// app/reference.hpp's; window/canvas.cpp frames and drags the picture.
#include "window/editor_app.hpp"
#include "window/panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace sf::editor {

namespace fs = std::filesystem;

namespace {

// For the end-to-end tests and scripts (--print-layout's stream): a view's picture is read and shown.
void announce(std::ostream& out, std::size_t view, const ReferenceShown& shown) {
    out << "reference " << toString(static_cast<ReferenceView>(view)) << ' ' << shown.path.string()
        << std::endl;
}

}  // namespace

// Every view whose picture changed (opened with a project, chosen, removed, undone) is read again. A
// picture that cannot be read is reported once and left out; the Document keeps its placement, so saving
// loses nothing and the picture shows again once it is back (the Reference image window's Reload).
void App::syncReferences() {
    const References& references = state_.session.document().references();
    for (std::size_t v = 0; v < kReferenceViewCount; ++v) {
        const fs::path& wanted = references.views[v].path;
        ReferenceShown& shown = state_.referenceShown[v];
        if (shown.path == wanted) continue;
        shown = ReferenceShown{};
        shown.path = wanted;
        referencePixels_[v].reset();
        layerKey_.reset();  // new pixels (a Reload keeps the path): compose the layer again
        if (wanted.empty()) continue;
        Result<ReferencePixels> pixels = loadReferencePixels(wanted);
        if (!pixels) {
            shown.problem = pixels.error().message;
            state_.report("Reference image (" + std::string(toString(static_cast<ReferenceView>(v))) +
                              " view) not shown: " + shown.problem,
                          true);
            continue;
        }
        shown.ready = true;
        shown.aspect = pixels->aspect();
        shown.sourceWidth = pixels->sourceWidth;
        shown.sourceHeight = pixels->sourceHeight;
        referencePixels_[v] = std::move(*pixels);
        announce(out_, v, shown);
    }
}

// After the panels (the canvas has its view for this frame): the layer under the canvas, composed again
// only when something it shows changed (the picture, its placement, the canvas's view or size), else
// the one already on the GPU. Null when the canvas shows no picture: it is then cleared to its colour.
RenderTarget* App::referenceLayer(float pixelScale) {
    const ReferenceView view = referenceViewFor(state_.selectedComponent());
    const std::size_t v = static_cast<std::size_t>(view);
    const ReferenceImage& image = state_.session.document().references()[view];
    const CanvasView& canvas = canvas_.view();
    const int width = static_cast<int>(std::lround(canvasSize_.x * pixelScale));
    const int height = static_cast<int>(std::lround(canvasSize_.y * pixelScale));
    if (!referencePixels_[v] || image.empty() || !image.visible || image.opacity <= 0.0f || width < 1 ||
        height < 1) {
        return nullptr;
    }
    LayerKey key{view, image, canvas.centre(), canvas.zoom(), width, height, pixelScale};
    if (referenceTarget_ && layerKey_ && *layerKey_ == key) return &*referenceTarget_;
    if (failedKey_ && *failedKey_ == key) return nullptr;  // said once; tried again when something changes
    layerKey_.reset();
    if (!referenceTarget_ || referenceTarget_->width() != static_cast<std::uint32_t>(width) ||
        referenceTarget_->height() != static_cast<std::uint32_t>(height)) {
        referenceTarget_.reset();
        Result<RenderTarget> target = RenderTarget::create(
            *context_,
            {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height), 1, PixelOrder::Bgra});
        if (!target) {
            state_.report("Reference image: " + target.error().message, true);
            failedKey_ = key;
            return nullptr;
        }
        referenceTarget_.emplace(std::move(*target));
    }
    const std::array<float, 3> background{kCanvasBackground[0], kCanvasBackground[1], kCanvasBackground[2]};
    ReferencePixels layer =
        composeReferenceLayer(*referencePixels_[v], image, canvas, width, height, pixelScale, background);
    RgbaImage upload;
    upload.width = static_cast<std::uint32_t>(layer.width);
    upload.height = static_cast<std::uint32_t>(layer.height);
    upload.pixels = std::move(layer.rgba);
    if (Result<void> done = referenceTarget_->upload(upload); !done) {
        state_.report("Reference image: " + done.error().message, true);
        failedKey_ = key;
        return nullptr;
    }
    layerKey_ = key;
    forcePresent_ = true;  // a new picture under an interface that may look the same (an undo)
    return &*referenceTarget_;
}

// A picture chosen in the file dialog: read at once (a file that is not a picture is refused here, and
// the view keeps what it had), then placed in the middle of what the canvas shows, at most of its height.
void App::chooseReference(const fs::path& path) {
    Result<ReferencePixels> pixels = loadReferencePixels(path);
    if (!pixels) {
        state_.report("Could not use the picture: " + pixels.error().message, true);
        return;
    }
    const ReferenceView view = referenceViewFor(state_.selectedComponent());
    References references = state_.session.document().references();
    const CanvasView& canvas = canvas_.view();
    std::error_code ec;
    fs::path chosen = fs::absolute(path, ec);
    if (ec) chosen = path;  // no working folder to resolve it against: keep it as typed
    ReferenceImage placed = placedReference(chosen.lexically_normal(), canvas.centre(),
                                            canvas.viewport().y * canvas.unitsPerPixel());
    if (!references[view].empty()) {  // a new picture where the old one was, at its height
        placed.centre = references[view].centre;
        placed.height = references[view].height;
        placed.rotation = references[view].rotation;
        placed.opacity = references[view].opacity;
    }
    references[view] = placed;
    if (Result<void> set = state_.session.setReferences(references, "Set reference image"); !set) {
        state_.report("Could not use the picture: " + set.error().message, true);
        return;
    }
    // Decoded once: syncReferences finds these already read.
    const std::size_t v = static_cast<std::size_t>(view);
    ReferenceShown& shown = state_.referenceShown[v];
    shown = ReferenceShown{};
    shown.path = placed.path;
    shown.ready = true;
    shown.aspect = pixels->aspect();
    shown.sourceWidth = pixels->sourceWidth;
    shown.sourceHeight = pixels->sourceHeight;
    referencePixels_[v] = std::move(*pixels);
    layerKey_.reset();
    announce(out_, v, shown);
    state_.showReferenceWindow = true;
    state_.report("Reference image for the " + std::string(toString(view)) +
                  " view: " + path.filename().string() + " (" + std::to_string(shown.sourceWidth) + " x " +
                  std::to_string(shown.sourceHeight) + ")");
}

void App::toggleReference() {
    const ReferenceView view = referenceViewFor(state_.selectedComponent());
    References references = state_.session.document().references();
    ReferenceImage& image = references[view];
    if (image.empty()) {
        state_.report("The " + std::string(toString(view)) +
                      " view has no reference image: File > Reference image chooses one");
        return;
    }
    image.visible = !image.visible;
    const char* label = image.visible ? "Show reference image" : "Hide reference image";
    if (Result<void> set = state_.session.setReferences(references, label); !set) {
        state_.report(set.error().message, true);
        return;
    }
    state_.report(label);
}

namespace {

PanelEdit g_referenceEdit;  // the window's drag in progress

}  // namespace

// The Reference image window: the canvas view's picture, its placement typed or dragged (each drag one
// undo step), shown or hidden, adjusted on the canvas with the mouse, replaced or removed.
void App::referenceWindow() {
    if (state_.referenceRequested) {
        state_.referenceRequested = false;
        openDialog(DialogPurpose::ReferenceImage);
    }
    if (!state_.showReferenceWindow) {
        state_.adjustReference = false;
        return;
    }
    // Over the top right of the window (the viewport's corner), clear of the canvas being traced on.
    const ImGuiViewport* main = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({main->WorkPos.x + main->WorkSize.x - 16.0f, main->WorkPos.y + 40.0f},
                            ImGuiCond_FirstUseEver, {1.0f, 0.0f});
    if (!ImGui::Begin("Reference image", &state_.showReferenceWindow, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    const ReferenceView view = referenceViewFor(state_.selectedComponent());
    const std::size_t v = static_cast<std::size_t>(view);
    References references = state_.session.document().references();
    ReferenceImage& image = references[view];
    const ReferenceShown& shown = state_.referenceShown[v];
    ImGui::Text("The %s view (the canvas of %s)", toString(view),
                view == ReferenceView::Lathe ? "lathes and new strokes" : "sweeps");
    if (image.empty()) {
        ImGui::TextWrapped("No picture yet. Choose a PNG or JPEG to trace over.");
        if (ImGui::Button("Choose...")) openDialog(DialogPurpose::ReferenceImage);
        ImGui::End();
        state_.adjustReference = false;
        return;
    }
    std::error_code ec;
    const fs::path folder = state_.path.empty() ? fs::path() : fs::absolute(state_.path, ec).parent_path();
    const fs::path relative =
        folder.empty() ? image.path : image.path.lexically_normal().lexically_proximate(folder);
    ImGui::TextWrapped("%s", relative.generic_string().c_str());
    if (shown.ready) {
        ImGui::TextDisabled("%d x %d pixels", shown.sourceWidth, shown.sourceHeight);
    } else {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("Not shown: %s", shown.problem.c_str());
        ImGui::PopStyleColor();
    }

    bool changed = false;
    const char* label = "Edit reference image";
    const auto track = [&](bool edited, const char* what) {
        if (ImGui::IsItemActivated()) g_referenceEdit.begin(state_, what);
        if (edited) {
            changed = true;
            label = what;
        }
    };
    if (ImGui::Checkbox("Shown (Shift+R)", &image.visible)) {  // one step of its own, never a drag's
        const char* what = image.visible ? "Show reference image" : "Hide reference image";
        if (Result<void> set = state_.session.setReferences(references, what); !set) {
            state_.report(set.error().message, true);
        }
    }
    track(ImGui::DragFloat2("Centre", &image.centre.x, 0.01f, -kMaxReferenceExtent, kMaxReferenceExtent,
                            "%.3f"),
          "Move reference image");
    const bool centreDone = ImGui::IsItemDeactivated();
    track(ImGui::DragFloat("Height (scale)", &image.height, 0.01f, kMinReferenceHeight, kMaxReferenceExtent,
                           "%.3f", ImGuiSliderFlags_Logarithmic),
          "Scale reference image");
    const bool heightDone = ImGui::IsItemDeactivated();
    track(ImGui::DragFloat("Rotation (degrees)", &image.rotation, 0.25f, -180.0f, 180.0f, "%.1f"),
          "Rotate reference image");
    const bool rotationDone = ImGui::IsItemDeactivated();
    track(ImGui::SliderFloat("Opacity", &image.opacity, 0.0f, 1.0f, "%.2f"), "Reference image opacity");
    const bool opacityDone = ImGui::IsItemDeactivated();
    if (changed) {
        // Typed values outside the ranges are held to them (a drag cannot leave them).
        image.height = std::clamp(image.height, kMinReferenceHeight, kMaxReferenceExtent);
        image.rotation = std::clamp(image.rotation, -kMaxReferenceRotation, kMaxReferenceRotation);
        image.opacity = std::clamp(image.opacity, 0.0f, 1.0f);
        image.centre = movedReference(image, {0.0f, 0.0f}).centre;
        if (Result<void> set = state_.session.setReferences(references, label); !set) {
            state_.report(set.error().message, true);
        }
    }
    if (centreDone || heightDone || rotationDone || opacityDone) g_referenceEdit.end(state_);

    ImGui::Checkbox("Adjust on the canvas (Ctrl+Shift+R)", &state_.adjustReference);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "Drag moves the picture, the wheel scales it about the pointer, Shift + wheel turns it");
    }
    if (ImGui::Button("Replace...")) openDialog(DialogPurpose::ReferenceImage);
    ImGui::SameLine();
    if (ImGui::Button("Reload")) state_.referenceShown[v].path.clear();  // syncReferences reads it again
    ImGui::SameLine();
    if (ImGui::Button("Remove")) {
        references[view] = ReferenceImage{};
        if (Result<void> set = state_.session.setReferences(references, "Remove reference image"); set) {
            state_.report("Removed the " + std::string(toString(view)) + " view's reference image");
            state_.adjustReference = false;
        }
    }
    ImGui::End();
}

}  // namespace sf::editor
