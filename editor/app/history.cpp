#include "app/history.hpp"

#include <sketchform/anim/keyframes.hpp>
#include <sketchform/anim/timeline.hpp>
#include <sketchform/io/project.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace sf::editor {
namespace {

std::size_t curveBytes(const Polyline& line) {
    return line.points.size() * sizeof(glm::vec2);
}

std::size_t sectionBytes(const std::vector<CrossSectionKey>& sections) {
    std::size_t bytes = sections.size() * sizeof(CrossSectionKey);
    for (const CrossSectionKey& s : sections) bytes += curveBytes(s.shape);
    return bytes;
}

std::size_t inputBytes(const LatheParams& lathe, const SweepParams& sweep) {
    return curveBytes(lathe.profile) + curveBytes(lathe.yOffset) + curveBytes(lathe.zOffset) +
           sectionBytes(lathe.crossSections) + curveBytes(sweep.bounding) + curveBytes(sweep.central) +
           sectionBytes(sweep.crossSections);
}

// Everything but the revision, which the Document assigns: two components with the same content
// but different revisions are the same state for undo. Lists every field of Component; a field added
// there must be added here, or an edit of only that field would not be recorded (the history tests
// edit each field).
bool sameContent(const Component& a, const Component& b) {
    return a.id == b.id && a.name == b.name && a.kind == b.kind && a.lathe == b.lathe && a.sweep == b.sweep &&
           a.transform == b.transform && a.parent == b.parent && a.colour == b.colour &&
           a.visible == b.visible && a.mirrorOf == b.mirrorOf && a.mirrorAxis == b.mirrorAxis &&
           a.subdivision == b.subdivision && a.track == b.track;
}

bool valid(const Component& c) {
    return validateComponent(c).ok() && validateTrack(c, c.track).ok();
}

// Keeps a name within kMaxNameLength bytes without cutting a UTF-8 sequence in two (the project file
// refuses invalid UTF-8).
std::string copyName(const std::string& name) {
    constexpr std::string_view suffix = " copy";
    constexpr std::size_t limit = kMaxNameLength - suffix.size();
    std::string base = name;
    if (base.size() > limit) {
        base.resize(limit);
        // Find where the last character starts; drop it if resize cut it short.
        std::size_t lead = base.size();
        while (lead > 0 && (static_cast<unsigned char>(base[lead - 1]) & 0xC0u) == 0x80u) --lead;
        if (lead > 0) {
            const auto first = static_cast<unsigned char>(base[lead - 1]);
            const std::size_t length = first >= 0xF0u ? 4 : first >= 0xE0u ? 3 : first >= 0xC0u ? 2 : 1;
            if (base.size() - (lead - 1) < length) base.resize(lead - 1);
        }
    }
    return base + std::string(suffix);
}

}  // namespace

std::size_t approximateBytes(const Component& c) {
    std::size_t bytes = sizeof(Component) + c.name.size() + inputBytes(c.lathe, c.sweep);
    bytes += c.track.keys.size() * sizeof(Key);
    for (const Key& k : c.track.keys) {
        bytes += inputBytes(k.inputs.lathe, k.inputs.sweep) + curveBytes(k.easing.drawn);
    }
    return bytes;
}

EditorSession::EditorSession(Document document, HistoryLimits limits)
    : document_(std::move(document)), limits_(limits) {
    limits_.maxSteps = std::max<std::size_t>(limits_.maxSteps, 1);
    states_.push_back(snapshot(nullptr));
    heldBytes_ = states_.front().bytes;
    saved_ = 0;
}

Result<EditorSession> EditorSession::open(const std::filesystem::path& path, OpenAs as,
                                          HistoryLimits limits) {
    Result<Document> loaded = loadProject(path);
    if (!loaded) return loaded.error();
    EditorSession session(std::move(loaded).value(), limits);
    if (as == OpenAs::Recovered) session.saved_.reset();
    return session;
}

std::string windowTitle(const std::filesystem::path& document, bool unsavedChanges) {
    const std::string name = document.empty() ? std::string("untitled") : document.filename().string();
    return (unsavedChanges ? "* " : "") + ("Sketchform - " + name);
}

EditorSession::State EditorSession::snapshot(const State* previous) const {
    std::unordered_map<ComponentId, const std::shared_ptr<const Component>*> before;
    if (previous) {
        before.reserve(previous->components.size());
        for (const auto& c : previous->components) before.emplace(c->id, &c);
    }
    State state;
    state.timeline = document_.timeline();
    state.references = document_.references();
    state.components.reserve(document_.size());
    for (const Component& c : document_.components()) {
        const auto it = before.find(c.id);
        if (it != before.end() && sameContent(**it->second, c)) {
            state.components.push_back(*it->second);
        } else {
            state.components.push_back(std::make_shared<const Component>(c));
            state.bytes += approximateBytes(c);
        }
    }
    return state;
}

void EditorSession::restore(const State& state) {
    // In place first, through the Document's methods, so revisions keep increasing (see the header).
    bool inPlace = true;
    std::unordered_set<ComponentId> wanted;
    wanted.reserve(state.components.size());
    for (const auto& c : state.components) {
        wanted.insert(c->id);
        if (!document_.find(c->id)) inPlace = false;  // needs its old id back: only a rebuild can
    }
    if (inPlace) {
        std::vector<ComponentId> extra;
        for (const Component& c : document_.components()) {
            if (!wanted.count(c.id)) extra.push_back(c.id);
        }
        for (ComponentId id : extra) inPlace = inPlace && document_.remove(id).ok();
        for (const auto& c : state.components) {
            if (!inPlace) break;
            const Component* now = document_.find(c->id);
            // A temporary parent cycle (two components swapping parent and child) fails here and falls
            // back to the rebuild, which checks the final state only.
            if (now && !sameContent(*now, *c)) inPlace = document_.update(c->id, *c).ok();
        }
        if (inPlace) {
            const auto& now = document_.components();
            inPlace = now.size() == state.components.size() &&
                      std::equal(now.begin(), now.end(), state.components.begin(),
                                 [](const Component& a, const auto& b) { return a.id == b->id; });
        }
    }
    if (inPlace) {
        if (!(document_.timeline() == state.timeline)) document_.setTimeline(state.timeline);
        if (!(document_.references() == state.references)) document_.setReferences(state.references);
        return;
    }
    std::vector<Component> components;
    components.reserve(state.components.size());
    for (const auto& c : state.components) components.push_back(*c);
    Result<Document> rebuilt = Document::fromComponents(std::move(components), state.timeline);
    // Every state was a valid Document when it was recorded, so this cannot fail.
    assert(rebuilt.ok());
    if (rebuilt.ok()) {
        document_ = std::move(rebuilt).value();
        document_.setReferences(state.references);
    }
}

bool EditorSession::dirty() const {
    if (open_ && open_->changed) return true;
    return !saved_ || *saved_ != current_;
}

void EditorSession::markSaved() {
    saved_ = current_;
}

Result<void> EditorSession::save(const std::filesystem::path& path) {
    if (open_) return fail("cannot save while '", open_->label, "' is still in progress");
    Result<void> saved = saveProject(document_, path);
    if (!saved) return saved;
    markSaved();
    return {};
}

std::string EditorSession::undoLabel() const {
    if (open_ && open_->changed) return open_->label;
    return current_ > 0 ? states_[current_].label : std::string();
}

std::string EditorSession::redoLabel() const {
    return canRedo() ? states_[current_ + 1].label : std::string();
}

bool EditorSession::recordStep(std::string label) {
    State next = snapshot(&states_[current_]);
    const State& now = states_[current_];
    const bool unchanged = next.timeline == now.timeline && next.references == now.references &&
                           next.components == now.components;
    if (unchanged) return false;
    next.label = std::move(label);
    for (std::size_t i = current_ + 1; i < states_.size(); ++i) heldBytes_ -= states_[i].bytes;
    states_.resize(current_ + 1);
    if (saved_ && *saved_ > current_) saved_.reset();  // the saved state was on the redo branch
    heldBytes_ += next.bytes;
    states_.push_back(std::move(next));
    ++current_;
    enforceLimits();
    return true;
}

void EditorSession::enforceLimits() {
    while (current_ > 0 && (states_.size() - 1 > limits_.maxSteps || heldBytes_ > limits_.maxBytes)) {
        heldBytes_ -= states_[0].bytes;
        // The new first state now owns the components it shared with the dropped one.
        std::size_t full = 0;
        for (const auto& c : states_[1].components) full += approximateBytes(*c);
        heldBytes_ += full - states_[1].bytes;
        states_[1].bytes = full;
        states_.erase(states_.begin());
        --current_;
        if (saved_) saved_ = *saved_ == 0 ? std::nullopt : std::optional<std::size_t>(*saved_ - 1);
    }
}

template <class Change>
Result<void> EditorSession::apply(std::string label, Change&& change) {
    Result<void> done = change(document_);
    if (!done) return done;
    ++changeCount_;
    if (open_) {
        open_->changed = true;
    } else {
        recordStep(std::move(label));
    }
    return {};
}

Result<void> EditorSession::checkStaysValid(const Component* before, const Component& after) const {
    if (before && !valid(*before)) return {};
    Result<void> ok = validateComponent(after);
    if (!ok) return ok;
    return validateTrack(after, after.track);
}

Result<ComponentId> EditorSession::addComponent(Component component, std::string label) {
    ComponentId added = kNoComponent;
    Result<void> done = apply(std::move(label), [&](Document& doc) -> Result<void> {
        Result<ComponentId> id = doc.add(std::move(component));
        if (!id) return id.error();
        added = *id;
        return {};
    });
    if (!done) return done.error();
    return added;
}

Result<void> EditorSession::updateComponent(ComponentId id, Component component, std::string label) {
    const Component* before = document_.find(id);
    if (!before) return fail("no component with id ", id);
    component.id = id;
    Result<void> ok = checkStaysValid(before, component);
    if (!ok) return ok;
    return apply(std::move(label), [&](Document& doc) { return doc.update(id, std::move(component)); });
}

Result<void> EditorSession::removeComponent(ComponentId id, std::string label) {
    return apply(std::move(label), [&](Document& doc) { return doc.remove(id); });
}

Result<ComponentId> EditorSession::duplicateComponent(ComponentId id, std::string label) {
    const Component* source = document_.find(id);
    if (!source) return fail("no component with id ", id);
    Component copy = *source;
    copy.name = copyName(source->name);
    return addComponent(std::move(copy), std::move(label));
}

Result<void> EditorSession::setParent(ComponentId child, ComponentId parent, std::string label) {
    return apply(std::move(label), [&](Document& doc) { return doc.setParent(child, parent); });
}

Result<void> EditorSession::setTimeline(const Timeline& timeline, std::string label) {
    Result<void> ok = validateTimeline(timeline);
    if (!ok) return ok;
    return apply(std::move(label), [&](Document& doc) -> Result<void> {
        doc.setTimeline(timeline);
        return {};
    });
}

Result<void> EditorSession::setReferences(const References& references, std::string label) {
    Result<void> ok = validateReferences(references);
    if (!ok) return ok;
    return apply(std::move(label), [&](Document& doc) -> Result<void> {
        doc.setReferences(references);
        return {};
    });
}

Result<void> EditorSession::setKey(ComponentId id, Key key, std::string label) {
    const Component* before = document_.find(id);
    if (!before) return fail("no component with id ", id);
    Component edited = *before;
    Result<void> order = validateKeyOrder(edited.track);
    if (!order) return order;
    Result<void> inserted = sf::setKey(edited.track, std::move(key));
    if (!inserted) return inserted;
    return updateComponent(id, std::move(edited), std::move(label));
}

Result<void> EditorSession::moveKey(ComponentId id, float from, float to, std::string label) {
    const Component* before = document_.find(id);
    if (!before) return fail("no component with id ", id);
    if (!std::isfinite(to) || std::abs(to) > kMaxFrame) {
        return fail("cannot move a key to frame ", to, ": frames must be finite and within ", kMaxFrame);
    }
    Component edited = *before;
    auto& keys = edited.track.keys;
    const auto at = std::find_if(keys.begin(), keys.end(), [from](const Key& k) { return k.frame == from; });
    if (at == keys.end()) return fail("'", before->name, "' has no key at frame ", from);
    if (from == to) return {};
    if (std::any_of(keys.begin(), keys.end(), [to](const Key& k) { return k.frame == to; })) {
        return fail("'", before->name, "' already has a key at frame ", to);
    }
    Key moved = *at;
    keys.erase(at);
    moved.frame = to;
    Result<void> inserted = sf::setKey(edited.track, std::move(moved));
    if (!inserted) return inserted;
    return updateComponent(id, std::move(edited), std::move(label));
}

Result<void> EditorSession::deleteKey(ComponentId id, float frame, std::string label) {
    const Component* before = document_.find(id);
    if (!before) return fail("no component with id ", id);
    Component edited = *before;
    auto& keys = edited.track.keys;
    const auto at =
        std::find_if(keys.begin(), keys.end(), [frame](const Key& k) { return k.frame == frame; });
    if (at == keys.end()) return fail("'", before->name, "' has no key at frame ", frame);
    keys.erase(at);
    return updateComponent(id, std::move(edited), std::move(label));
}

Result<void> EditorSession::begin(std::string label) {
    if (open_) return fail("cannot start '", label, "' while '", open_->label, "' is still in progress");
    open_ = OpenEdit{std::move(label), false};
    return {};
}

bool EditorSession::commit() {
    if (!open_) return false;
    std::string label = std::move(open_->label);
    open_.reset();
    return recordStep(std::move(label));
}

void EditorSession::cancel() {
    if (!open_) return;
    const bool changed = open_->changed;
    open_.reset();
    if (changed) {
        restore(states_[current_]);
        ++changeCount_;
    }
}

bool EditorSession::undo() {
    if (open_) {
        const bool changed = open_->changed;
        cancel();
        if (changed) return true;
    }
    if (current_ == 0) return false;
    --current_;
    restore(states_[current_]);
    ++changeCount_;
    return true;
}

bool EditorSession::redo() {
    if (open_ || current_ + 1 >= states_.size()) return false;
    ++current_;
    restore(states_[current_]);
    ++changeCount_;
    return true;
}

}  // namespace sf::editor
