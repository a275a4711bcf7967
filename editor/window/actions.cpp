// The action table: what each Action (app/keymap.hpp) does when a menu, a panel or a shortcut asks for
// it. A new action is a case here; a File-menu action is window/file_actions.cpp's.
#include "app/edit.hpp"
#include "window/editor_app.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sf::editor {

void App::shortcuts() {
    if (state_.keysCaptured || fileDialog_.isOpen() || askOpen_ || errorDialogOpen_) return;
    for (const Chord& chord : state_.keysPressed) {
        if (viewport_.toolRunning()) {
            viewport_.toolKey(state_, chord.key);
            continue;
        }
        if (const std::optional<Action> action = state_.keymap.actionFor(chord)) runAction(*action);
    }
}

void App::runAction(Action action) {
    EditorSession& session = state_.session;
    const Component* selected = state_.selectedComponent();
    const float frame = state_.keyFrame();
    const auto report = [&](const Result<void>& r) {
        if (!r) state_.report(r.error().message, true);
    };
    const auto select = [&](const Result<ComponentId>& made) {
        if (made) {
            state_.selected = *made;
        } else {
            state_.report(made.error().message, true);
        }
    };
    switch (action) {
        case Action::NewLathe:
        case Action::NewSweep: {
            const bool lathe = action == Action::NewLathe;
            const std::string name =
                std::string(lathe ? "Lathe " : "Sweep ") + std::to_string(session.document().size() + 1);
            // Where the viewport looks, at the size of what it shows (app/canvas_view.hpp).
            Result<ComponentId> added = session.addComponent(
                placedStarter(lathe ? starterLathe(name) : starterSweep(name), state_.scene),
                lathe ? "New lathe" : "New sweep");
            if (!added) {
                state_.report(added.error().message, true);
                break;
            }
            state_.selected = *added;
            state_.layer = LayerTarget{};
            state_.layer.layer = lathe ? Layer::Profile : Layer::Bounding;
            state_.report("Added " + name + ": draw its " + (lathe ? "profile" : "outline") +
                          " on the canvas");
            break;
        }
        case Action::ClearLayer:
            if (selected && selected->mirrorOf != kNoComponent) {
                state_.report(selected->name + " is a mirror: its curves are its source's", true);
            } else if (selected) {
                Result<Component> cleared = clearLayer(shownAt(*selected, frame), state_.layer);
                if (!cleared) {
                    state_.report(cleared.error().message, true);
                } else {
                    report(applyEdit(session, selected->id, *cleared, frame, "Clear layer"));
                }
            }
            break;
        case Action::NextLayer:
        case Action::PreviousLayer:
            if (selected) {
                state_.layer = stepLayer(selected->kind, state_.layer, action == Action::NextLayer ? 1 : -1);
                state_.report(std::string("Drawing into the ") + toString(state_.layer.layer) + " layer");
            }
            break;
        case Action::CopyCurve:
            if (selected) {
                Result<CurveClipboard> copied = copyCurve(shownAt(*selected, frame), state_.layer);
                if (!copied) {
                    state_.report(copied.error().message, true);
                } else {
                    state_.clipboard = std::move(*copied);
                    state_.report(std::string("Copied the ") + toString(state_.layer.layer) + " of " +
                                  selected->name);
                }
            }
            break;
        case Action::PasteCurve:
            if (!state_.clipboard) {
                state_.report("nothing to paste: Ctrl+C copies the active layer's curve", true);
            } else if (selected && selected->mirrorOf != kNoComponent) {
                state_.report(selected->name + " is a mirror: its curves are its source's", true);
            } else if (selected) {
                Result<Component> pasted =
                    pasteCurve(shownAt(*selected, frame), state_.layer, *state_.clipboard);
                const std::string label = std::string("Paste ") + toString(state_.layer.layer);
                if (!pasted) {
                    state_.report(pasted.error().message, true);
                } else if (state_.layer.layer == Layer::Easing) {
                    // The easing lives in the track, not in the keyed inputs (as commitStroke does it).
                    Component next = *selected;
                    next.track = pasted->track;
                    report(session.updateComponent(selected->id, std::move(next), label));
                } else {
                    report(applyEdit(session, selected->id, *pasted, frame, label));
                }
            }
            break;
        case Action::Grab:
            viewport_.startTool(state_, TransformMode::Grab);
            break;
        case Action::Scale:
            viewport_.startTool(state_, TransformMode::Scale);
            break;
        case Action::Rotate:
            viewport_.startTool(state_, TransformMode::Rotate);
            break;
        case Action::Undo:
            if (viewport_.toolRunning()) {
                viewport_.toolKey(state_, Key::Escape);
            } else if (session.undo()) {
                state_.report("Undone");
            }
            break;
        case Action::Redo:
            if (session.redo()) state_.report("Redone");
            break;
        case Action::NewFile:
        case Action::Open:
        case Action::Save:
        case Action::SaveAs:
        case Action::ExportObj:
        case Action::ExportGltf:
        case Action::RenderPng:
            fileAction(action);  // window/file_actions.cpp
            break;
        case Action::Quit:
            requestQuit();
            break;
        case Action::PlayPause:
            state_.playing = !state_.playing;
            break;
        case Action::NextFrame:
        case Action::PreviousFrame: {
            const Timeline& timeline = session.document().timeline();
            state_.playing = false;
            const float step = action == Action::NextFrame ? 1.0f : -1.0f;
            state_.frame =
                std::clamp(std::round(state_.frame) + step, static_cast<float>(timeline.startFrame),
                           static_cast<float>(timeline.endFrame));
            break;
        }
        case Action::AddKey:
            if (selected) {
                report(addKeyAt(session, selected->id, frame));
            } else {
                state_.report("Add key: select a component first", true);
            }
            break;
        case Action::FrameSelected:
            viewport_.frameSelected(state_);
            break;
        case Action::ViewFront:
            viewport_.setView(ViewPreset::Front);
            break;
        case Action::ViewSide:
            viewport_.setView(ViewPreset::Side);
            break;
        case Action::ViewTop:
            viewport_.setView(ViewPreset::Top);
            break;
        case Action::Delete:
            if (selected) {
                const std::string name = selected->name;
                report(session.removeComponent(selected->id, "Delete " + name));
                state_.selected = kNoComponent;
            }
            break;
        case Action::Duplicate:
            if (selected) select(session.duplicateComponent(selected->id));
            break;
        case Action::Hide:
            if (selected) {
                Component edited = shownAt(*selected, frame);
                edited.visible = !edited.visible;
                report(applyEdit(session, selected->id, edited, frame, edited.visible ? "Show" : "Hide"));
            }
            break;
        case Action::Mirror:
            if (selected) select(mirrorComponent(session, selected->id, 0));
            break;
        case Action::Count_:
            break;
    }
}

}  // namespace sf::editor
