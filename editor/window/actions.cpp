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
    // Runs `edit` for every selected component (the active one first) as one undo step, `label`; the
    // first failure is reported and undoes the others (nothing is half done).
    const auto forEachSelected = [&](const std::string& label, const auto& edit) {
        const std::vector<ComponentId> members = state_.selection();
        if (members.size() == 1) {
            report(edit(members.front()));
            return;
        }
        if (Result<void> begun = session.begin(label); !begun) {
            state_.report(begun.error().message, true);
            return;
        }
        for (const ComponentId id : members) {
            if (Result<void> done = edit(id); !done) {
                session.cancel();
                state_.report(done.error().message, true);
                return;
            }
        }
        session.commit();
    };
    switch (action) {
        case Action::ReferenceImage: {
            // The canvas view's picture: its window, and the file dialog when it has none yet.
            state_.showReferenceWindow = true;
            const ReferenceView view = referenceViewFor(state_.selectedComponent());
            if (state_.session.document().references()[view].empty()) state_.referenceRequested = true;
            break;
        }
        case Action::ToggleReference:
            toggleReference();
            break;
        case Action::AdjustReference:
            // The mouse moves, scales and turns the picture until pressed again (or the window closes).
            state_.adjustReference = !state_.adjustReference;
            if (state_.adjustReference) state_.showReferenceWindow = true;
            state_.report(
                state_.adjustReference
                    ? "Adjusting the reference image: drag moves it, the wheel scales it, Shift + wheel "
                      "turns it (Ctrl+Shift+R again to draw)"
                    : "Drawing again");
            break;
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
            // Mid-gesture, Undo takes back the gesture, not the edit before it.
            if (viewport_.toolRunning()) {
                viewport_.toolKey(state_, Key::Escape);
            } else if (canvas_.drawing()) {
                canvas_.cancelStroke(state_);
            } else if (session.undo()) {
                state_.report("Undone");
            }
            break;
        case Action::Redo:
            if (canvas_.drawing() || viewport_.toolRunning()) {
                state_.report("Redo waits for the stroke or tool to finish");
            } else if (session.redo()) {
                state_.report("Redone");
            }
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
                forEachSelected("Add key", [&](ComponentId id) { return addKeyAt(session, id, frame); });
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
                const std::string label =
                    state_.selection().size() > 1
                        ? "Delete " + std::to_string(state_.selection().size()) + " components"
                        : "Delete " + selected->name;
                forEachSelected(label, [&](ComponentId id) -> Result<void> {
                    if (!session.document().find(id)) return {};  // a mirror removed with its source
                    return session.removeComponent(id, label);
                });
                state_.select(kNoComponent, false);
            }
            break;
        case Action::Duplicate:
        case Action::Mirror:
            if (selected) {
                // Each copy (or mirror) is made; the copies become the selection, as Blender does.
                const bool mirror = action == Action::Mirror;
                std::vector<ComponentId> made;
                forEachSelected(mirror ? "Mirror" : "Duplicate", [&](ComponentId id) -> Result<void> {
                    Result<ComponentId> copy =
                        mirror ? mirrorComponent(session, id, 0) : session.duplicateComponent(id);
                    if (!copy) return copy.error();
                    made.push_back(*copy);
                    return {};
                });
                for (std::size_t i = 0; i < made.size(); ++i) state_.select(made[i], i > 0);
            }
            break;
        case Action::Hide:
            if (selected) {
                // All take the active one's new state, so a mixed selection is hidden (or shown) as one.
                const bool show = !shownAt(*selected, frame).visible;
                forEachSelected(show ? "Show" : "Hide", [&](ComponentId id) -> Result<void> {
                    const Component* c = session.document().find(id);
                    if (!c) return {};
                    Component edited = shownAt(*c, frame);
                    if (edited.visible == show) return {};
                    edited.visible = show;
                    return applyEdit(session, id, edited, frame, show ? "Show" : "Hide");
                });
            }
            break;
        case Action::Count_:
            break;
    }
}

}  // namespace sf::editor
