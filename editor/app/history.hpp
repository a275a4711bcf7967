// app/history.hpp: the editor's one place for Document edits, with undo, redo and the unsaved-changes
// flag (issue 5, "Never lose work").
//
// Who may include: editor/ only (the window and its tests). No ImGui, GLFW or Vulkan here: this is the
// editor's logic, tested without a window.
//
// Model: EditorSession owns the Document and hands out only a const reference; every change goes
// through a session method. Each change is one undo step ("Add lathe", "Draw profile", "Delete key") unless
// it happens inside an open edit (begin ... commit), where all changes coalesce into one step: a slider
// drag calls begin("Sample length") on press, updateComponent(...) on every frame and commit() on release.
// A stroke is one call (one step). A change that leaves the Document's content as it was records nothing.
//
// Undo is snapshot based: every step stores the Document's state after it, as a list of shared, immutable
// components. A component that a step did not change is the same object as in the step before, so a
// step costs the bytes of the components it changed, not a copy of the scene. (Commands would need an
// inverse for every kind of edit, including ones the Document does itself, such as re-parenting the
// children of a deleted component; a snapshot cannot get an inverse wrong.) Memory is bounded by
// HistoryLimits: the oldest steps are forgotten when there are more than maxSteps or their components
// take more than maxBytes. The current state is never forgotten, however large.
//
// Undo and redo restore a state through the Document's own methods (update, remove, setTimeline), so
// revisions keep increasing and every cache keyed by revision sees the change. A state that needs a
// deleted component back with its old id (undoing a delete, redoing an add) rebuilds the Document with
// Document::fromComponents, which restarts the document's revision count: derived data must compare
// inputs (as the Evaluator does) or watch changeCount() below, not remember document revisions across
// an undo. Ids: undoing an add may let the next add reuse that id; a selection should be checked with
// document().find() after undo and redo.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/animation.hpp>
#include <sketchform/scene/document.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sf::editor {

struct HistoryLimits {
    std::size_t maxSteps = 500;                     // undo steps kept, >= 1 (issue 5 asks for >= 100)
    std::size_t maxBytes = std::size_t{256} << 20;  // approximate bytes of the components held by steps
};

// The approximate heap and inline bytes of one component (its strings, curves, cross sections, keys).
// What HistoryLimits::maxBytes counts.
[[nodiscard]] std::size_t approximateBytes(const Component& component);

class EditorSession {
public:
    // Starts a history whose only state is `document`, which counts as saved (as a freshly opened file).
    explicit EditorSession(Document document = {}, HistoryLimits limits = {});

    // Opens a project file (io/project.hpp's loadProject) as a new session. On failure the error says why
    // and nothing else changes: the caller's current session is untouched, as the issue asks of a file
    // that fails to load. Recovered: a recovery autosave, whose content is not in any file the user
    // saved, so the new session starts dirty (quitting asks, the title shows the mark).
    enum class OpenAs : std::uint8_t { Saved, Recovered };
    [[nodiscard]] static Result<EditorSession> open(const std::filesystem::path& path,
                                                    OpenAs as = OpenAs::Saved, HistoryLimits limits = {});

    [[nodiscard]] const Document& document() const { return document_; }

    // --- Edits. Each is one undo step outside an open edit, and part of the open edit inside one. On
    // failure nothing changes and the error says why. An edit never turns a component that passes
    // validateComponent and validateTrack into one that fails them (a slider cannot push the vertex count
    // past the limit, a drag cannot write NaN); a component that already fails (one just being drawn) may be
    // edited.
    Result<ComponentId> addComponent(Component component, std::string label = "Add component");
    Result<void> updateComponent(ComponentId id, Component component, std::string label = "Edit component");
    // Removes a component (its children move to its parent, as Document::remove does).
    Result<void> removeComponent(ComponentId id, std::string label = "Delete component");
    // Adds a copy of a component (name + " copy", same parent, same keys) and returns its id.
    Result<ComponentId> duplicateComponent(ComponentId id, std::string label = "Duplicate component");
    Result<void> setParent(ComponentId child, ComponentId parent, std::string label = "Set parent");
    // Fails for a timeline that does not pass validateTimeline.
    Result<void> setTimeline(const Timeline& timeline, std::string label = "Edit timeline");
    // The reference images under the canvas (scene/reference.hpp). Fails for placements that do not pass
    // validateReferences. Which picture a path holds is not checked here (app/reference.hpp loads it).
    Result<void> setReferences(const References& references, std::string label = "Edit reference image");

    // Keys (anim/keyframes.hpp): setKey inserts or replaces the key at key.frame. moveKey fails when
    // no key is at `from` or another key is already at `to`; deleteKey when no key is at `frame`.
    // Frames are compared exactly (they come from the timeline's keys themselves).
    Result<void> setKey(ComponentId id, Key key, std::string label = "Set key");
    Result<void> moveKey(ComponentId id, float from, float to, std::string label = "Move key");
    Result<void> deleteKey(ComponentId id, float frame, std::string label = "Delete key");

    // --- Coalescing. begin() opens an edit; the edits above then join it; commit() records it as one
    // step labelled `label` (nothing when the content did not change) and returns whether it recorded one;
    // cancel() puts the Document back as it was at begin(). begin() fails while an edit is open.
    // commit() and cancel() with no open edit do nothing (commit returns false).
    Result<void> begin(std::string label);
    bool commit();
    void cancel();
    [[nodiscard]] bool editing() const { return open_.has_value(); }

    // --- Undo and redo. Undo while an edit is open cancels it (what the user pressing Ctrl+Z in the
    // middle of a drag means) and counts as the undo. Redo while an edit is open does nothing. Both
    // return false when there is nothing to undo or redo. Any new step clears the redo steps.
    bool undo();
    bool redo();
    [[nodiscard]] bool canUndo() const { return current_ > 0 || editing(); }
    [[nodiscard]] bool canRedo() const { return !editing() && current_ + 1 < states_.size(); }
    // Labels for the menu ("Undo Draw profile"); empty when there is none.
    [[nodiscard]] std::string undoLabel() const;
    [[nodiscard]] std::string redoLabel() const;
    [[nodiscard]] std::size_t undoSteps() const { return current_; }
    [[nodiscard]] std::size_t redoSteps() const { return states_.size() - current_ - 1; }
    [[nodiscard]] std::size_t heldBytes() const { return heldBytes_; }

    // --- Unsaved changes. dirty() is true when the Document differs from the state last marked saved:
    // after an edit, false again when undo returns to the saved state, true for ever when the saved
    // state was forgotten (redo cleared past it, or it was the oldest step dropped by the limits).
    // An open edit that changed something counts as dirty.
    [[nodiscard]] bool dirty() const;
    void markSaved();
    // Saves with io/project.hpp's saveProject (atomic, with a .bak) and marks the state saved on success.
    // Fails while an edit is open (commit or cancel it first), or when saveProject fails.
    Result<void> save(const std::filesystem::path& path);

    // Increases whenever the Document may have changed (every successful edit, undo, redo, cancel of a
    // changed edit). Lets the window know when to redraw, and the autosaver when it has something new.
    [[nodiscard]] std::uint64_t changeCount() const { return changeCount_; }

private:
    struct State {
        std::vector<std::shared_ptr<const Component>> components;  // in document order
        Timeline timeline;
        References references;
        std::string label;      // of the step that led here; empty for the first state
        std::size_t bytes = 0;  // of the components not shared with the state before
    };
    struct OpenEdit {
        std::string label;
        bool changed = false;
    };

    template <class Change>
    Result<void> apply(std::string label, Change&& change);
    Result<void> checkStaysValid(const Component* before, const Component& after) const;
    State snapshot(const State* previous) const;
    void restore(const State& state);
    bool recordStep(std::string label);  // false when the content did not change
    void enforceLimits();

    Document document_;
    HistoryLimits limits_;
    std::vector<State> states_;  // states_[current_] is what the Document holds outside an open edit
    std::size_t current_ = 0;
    std::optional<std::size_t> saved_;  // the state index marked saved; none once it is forgotten
    std::optional<OpenEdit> open_;
    std::size_t heldBytes_ = 0;
    std::uint64_t changeCount_ = 0;
};

// The window title: "Sketchform - crab.sketchform", with a leading "* " when there are unsaved changes,
// and "untitled" for a document that has no file yet.
[[nodiscard]] std::string windowTitle(const std::filesystem::path& document, bool unsavedChanges);

}  // namespace sf::editor
