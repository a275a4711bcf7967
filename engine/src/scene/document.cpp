#include <sketchform/scene/document.hpp>

#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>

#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace sf {

const char* toString(ComponentKind kind) {
    switch (kind) {
        case ComponentKind::Lathe:
            return "lathe";
        case ComponentKind::Sweep:
            return "sweep";
    }
    return "unknown";
}

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    m = glm::rotate(m, glm::radians(rotateDegrees.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotateDegrees.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotateDegrees.x), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

namespace {

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Result<void> validateComponent(const Component& c) {
    // A pasted novel as a name must not become a novel-sized error message.
    const std::string shown = c.name.size() > 40 ? c.name.substr(0, 37) + "..." : c.name;
    const std::string who = c.name.empty() ? std::string("unnamed component") : "component '" + shown + "'";
    auto bad = [&who](const std::string& what) { return fail(who, ": ", what); };
    if (c.name.size() > kMaxNameLength) return bad("name is longer than 256 bytes");
    const Transform& t = c.transform;
    if (!finite(t.translate) || !finite(t.rotateDegrees) || !finite(t.scale)) {
        return bad("transform has a value that is not a finite number");
    }
    constexpr float kMaxTranslate = 1.0e6f;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(t.translate[axis]) > kMaxTranslate)
            return bad("translation is farther than 1000000 units");
        if (std::abs(t.rotateDegrees[axis]) > 1.0e5f) return bad("rotation is larger than 100000 degrees");
        const float s = std::abs(t.scale[axis]);
        if (!(s >= 1.0e-6f) || s > 1.0e6f) return bad("scale must be between 0.000001 and 1000000 in size");
    }
    if (!finite(c.colour) || glm::any(glm::lessThan(c.colour, glm::vec3(0.0f))) ||
        glm::any(glm::greaterThan(c.colour, glm::vec3(1.0f)))) {
        return bad("colour components must be between 0 and 1");
    }
    Result<void> inputs = c.kind == ComponentKind::Lathe ? validateLathe(c.lathe) : validateSweep(c.sweep);
    if (!inputs) return bad(inputs.error().message);
    return {};
}

Result<void> generateComponent(const Component& component, Mesh& out) {
    return component.kind == ComponentKind::Lathe ? generateLathe(component.lathe, out)
                                                  : generateSweep(component.sweep, out);
}

Component* Document::findMutable(ComponentId id) {
    auto it = index_.find(id);
    return it == index_.end() ? nullptr : &components_[it->second];
}

const Component* Document::find(ComponentId id) const {
    auto it = index_.find(id);
    return it == index_.end() ? nullptr : &components_[it->second];
}

void Document::reindex() {
    index_.clear();
    index_.reserve(components_.size());
    for (std::size_t i = 0; i < components_.size(); ++i) index_.emplace(components_[i].id, i);
}

bool Document::wouldCycle(ComponentId child, ComponentId parent) const {
    // Walk up from the proposed parent; reaching the child means the link closes a loop. The walk is
    // bounded by the component count so a (impossible) existing loop cannot hang it.
    std::size_t steps = 0;
    for (ComponentId at = parent; at != kNoComponent && steps <= components_.size(); ++steps) {
        if (at == child) return true;
        const Component* c = find(at);
        at = c ? c->parent : kNoComponent;
    }
    return steps > components_.size();
}

Result<ComponentId> Document::add(Component component) {
    if (component.parent != kNoComponent && !find(component.parent)) {
        return fail("cannot add '", component.name, "': its parent ", component.parent, " does not exist");
    }
    component.id = nextId_++;
    component.revision = ++revision_;
    index_.emplace(component.id, components_.size());
    components_.push_back(std::move(component));
    return components_.back().id;
}

Result<void> Document::update(ComponentId id, Component component) {
    Component* existing = findMutable(id);
    if (!existing) return fail("no component with id ", id);
    if (component.parent != kNoComponent) {
        if (!find(component.parent)) return fail("parent ", component.parent, " does not exist");
        if (wouldCycle(id, component.parent)) {
            return fail("'", existing->name, "' cannot be a child of its own descendant");
        }
    }
    component.id = id;
    component.revision = ++revision_;
    *existing = std::move(component);
    return {};
}

Result<void> Document::remove(ComponentId id) {
    Component* existing = findMutable(id);
    if (!existing) return fail("no component with id ", id);
    const ComponentId grandparent = existing->parent;
    ++revision_;
    for (Component& c : components_) {
        if (c.parent == id) {
            c.parent = grandparent;
            c.revision = revision_;
        }
    }
    components_.erase(components_.begin() + (existing - components_.data()));
    reindex();
    return {};
}

Result<void> Document::setParent(ComponentId child, ComponentId parent) {
    const Component* c = find(child);
    if (!c) return fail("no component with id ", child);
    Component changed = *c;
    changed.parent = parent;
    return update(child, std::move(changed));
}

glm::mat4 Document::worldMatrix(ComponentId id) const {
    glm::mat4 m(1.0f);
    std::size_t steps = 0;
    for (const Component* c = find(id); c && steps <= components_.size(); c = find(c->parent), ++steps) {
        m = c->transform.matrix() * m;
    }
    return m;
}

void Document::setTimeline(const Timeline& timeline) {
    timeline_ = timeline;
    ++revision_;
}

Result<Document> Document::fromComponents(std::vector<Component> components, const Timeline& timeline) {
    Document doc;
    doc.timeline_ = timeline;
    std::unordered_set<ComponentId> ids;
    for (const Component& c : components) {
        if (c.id == kNoComponent) return fail("component '", c.name, "' has no id");
        if (!ids.insert(c.id).second) return fail("two components share the id ", c.id);
    }
    for (const Component& c : components) {
        if (c.parent != kNoComponent && !ids.count(c.parent)) {
            return fail("component '", c.name, "' has parent ", c.parent, ", which does not exist");
        }
    }
    doc.components_ = std::move(components);
    doc.reindex();
    // Cycle check in O(n): walk up from each component, marking the path; meeting the path again is a
    // cycle, meeting a component already known to reach the root ends the walk.
    enum class Walk : std::uint8_t { Unseen, OnPath, Rooted };
    std::vector<Walk> state(doc.components_.size(), Walk::Unseen);
    std::vector<std::size_t> path;
    for (std::size_t start = 0; start < doc.components_.size(); ++start) {
        path.clear();
        std::size_t at = start;
        while (state[at] == Walk::Unseen) {
            state[at] = Walk::OnPath;
            path.push_back(at);
            const ComponentId parent = doc.components_[at].parent;
            if (parent == kNoComponent) break;
            at = doc.index_.at(parent);
        }
        if (state[at] == Walk::OnPath && doc.components_[at].parent != kNoComponent) {
            return fail("component '", doc.components_[at].name, "' is its own ancestor (a parent cycle)");
        }
        for (std::size_t i : path) state[i] = Walk::Rooted;
    }
    ComponentId maxId = 0;
    for (Component& c : doc.components_) {
        maxId = std::max(maxId, c.id);
        c.revision = ++doc.revision_;
    }
    doc.nextId_ = maxId + 1;
    return doc;
}

}  // namespace sf
