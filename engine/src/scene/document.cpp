#include <sketchform/scene/document.hpp>

#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>

#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <unordered_set>

namespace sf {
namespace {

// Revisions are stamps drawn from one counter for the whole process, not counted per document: two
// copies of a document edited apart never give one component id the same revision with different
// content, so (id, revision) names one content wherever it is seen (the Evaluator's static check).
std::uint64_t nextRevision() {
    static std::atomic<std::uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace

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
    if (c.mirrorAxis > 2) return bad("mirror axis must be 0 (x), 1 (y) or 2 (z)");
    if (c.subdivision > kMaxSubdivisionLevel) {
        return bad("subdivision must be a whole number from 0 to " + std::to_string(kMaxSubdivisionLevel) +
                   " (it is " + std::to_string(int{c.subdivision}) + ")");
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

Result<RingSet> componentRings(const Component& component) {
    return component.kind == ComponentKind::Lathe ? latheRings(component.lathe) : sweepRings(component.sweep);
}

glm::mat4 mirrorMatrix(int axis) {
    const int k = axis >= 0 && axis <= 2 ? axis : 0;
    glm::mat4 m(1.0f);
    m[k][k] = -1.0f;
    return m;
}

Transform mirroredTransform(const Transform& t, int axis) {
    const int k = axis >= 0 && axis <= 2 ? axis : 0;
    Transform m = t;
    m.translate[k] = -m.translate[k];
    for (int a = 0; a < 3; ++a) {
        if (a != k) m.rotateDegrees[a] = -m.rotateDegrees[a];
    }
    m.scale[k] = -m.scale[k];
    return m;
}

namespace {

// The link a component's world matrix depends on: its source for a mirror (which has no parent), else
// its parent. These links form a forest, which is what the cycle checks walk.
ComponentId upLink(const Component& c) {
    return c.mirrorOf != kNoComponent ? c.mirrorOf : c.parent;
}

// The shape a mirror takes from its source (see document.hpp).
void copyShape(const Component& source, Component& mirror) {
    mirror.kind = source.kind;
    mirror.lathe = source.lathe;
    mirror.sweep = source.sweep;
    mirror.subdivision = source.subdivision;
}

std::string quotedName(const std::string& name) {
    const std::string shown = name.size() > 40 ? name.substr(0, 37) + "..." : name;
    return name.empty() ? std::string("an unnamed component") : "'" + shown + "'";
}

}  // namespace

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
        at = c ? upLink(*c) : kNoComponent;
    }
    return steps > components_.size();
}

Result<void> Document::checkMirror(const Component& c, ComponentId id) const {
    if (c.mirrorOf == kNoComponent) return {};
    const std::string who = quotedName(c.name);
    if (c.mirrorOf == id) return fail(who, " cannot be a mirror of itself");
    if (c.mirrorAxis > 2) return fail(who, " has mirror axis ", int{c.mirrorAxis}, " (expected 0, 1 or 2)");
    const Component* source = find(c.mirrorOf);
    if (!source) return fail(who, " mirrors component ", c.mirrorOf, ", which does not exist");
    if (source->mirrorOf != kNoComponent) {
        return fail(who, " cannot mirror ", quotedName(source->name), ", which is itself a mirror");
    }
    if (c.parent != kNoComponent) return fail(who, " is a mirror and cannot have a parent");
    if (!c.track.keys.empty()) {
        return fail(who, " is a mirror and cannot have keys (it follows its source's animation)");
    }
    if (c.kind != source->kind) {
        return fail(who, " is a ", toString(c.kind), " but mirrors ", quotedName(source->name), ", a ",
                    toString(source->kind));
    }
    for (const Component& other : components_) {
        if (other.mirrorOf == id && other.id != id) {
            return fail(who, " has mirrors (", quotedName(other.name), ") and cannot become a mirror itself");
        }
    }
    if (wouldCycle(id, c.mirrorOf)) return fail(who, " cannot mirror one of its own descendants");
    return {};
}

Result<ComponentId> Document::add(Component component) {
    if (component.parent != kNoComponent && !find(component.parent)) {
        return fail("cannot add '", component.name, "': its parent ", component.parent, " does not exist");
    }
    if (Result<void> ok = checkMirror(component, nextId_); !ok) {
        return fail("cannot add ", quotedName(component.name), ": ", ok.error().message);
    }
    if (component.mirrorOf != kNoComponent) copyShape(*find(component.mirrorOf), component);
    component.id = nextId_++;
    component.revision = revision_ = nextRevision();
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
    if (Result<void> ok = checkMirror(component, id); !ok) return ok;
    if (component.mirrorOf != kNoComponent) copyShape(*find(component.mirrorOf), component);
    component.id = id;
    component.revision = revision_ = nextRevision();
    *existing = std::move(component);
    const Component& source = *existing;
    for (Component& c : components_) {
        if (c.mirrorOf == id) {
            copyShape(source, c);
            c.revision = revision_;
        }
    }
    return {};
}

Result<void> Document::remove(ComponentId id) {
    Component* existing = findMutable(id);
    if (!existing) return fail("no component with id ", id);
    const ComponentId grandparent = existing->parent;
    const Transform sourceTransform = existing->transform;
    revision_ = nextRevision();
    for (Component& c : components_) {
        if (c.parent == id) {
            c.parent = grandparent;
            c.revision = revision_;
        }
        if (c.mirrorOf == id) {
            c.mirrorOf = kNoComponent;
            c.transform = mirroredTransform(sourceTransform, c.mirrorAxis);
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
    // world(c) = world(parent) * own, and world(mirror) = reflection * world(source): walking up, own
    // matrices gather on the right (below) and reflections on the left (above everything), so the
    // result is left * below.
    glm::mat4 left(1.0f);
    glm::mat4 below(1.0f);
    std::size_t steps = 0;
    for (const Component* c = find(id); c && steps <= components_.size(); ++steps) {
        if (c->mirrorOf != kNoComponent) {
            left = left * mirrorMatrix(c->mirrorAxis);
            c = find(c->mirrorOf);
        } else {
            below = c->transform.matrix() * below;
            c = find(c->parent);
        }
    }
    return left * below;
}

void Document::setTimeline(const Timeline& timeline) {
    timeline_ = timeline;
    revision_ = nextRevision();
}

void Document::setReferences(const References& references) {
    references_ = references;
    revision_ = nextRevision();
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
    for (const Component& c : doc.components_) {
        if (Result<void> ok = doc.checkMirror(c, c.id); !ok) return ok.error();
    }
    for (Component& c : doc.components_) {
        if (c.mirrorOf != kNoComponent) copyShape(*doc.find(c.mirrorOf), c);
    }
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
            const ComponentId parent = upLink(doc.components_[at]);
            if (parent == kNoComponent) break;
            at = doc.index_.at(parent);
        }
        if (state[at] == Walk::OnPath && upLink(doc.components_[at]) != kNoComponent) {
            return fail("component '", doc.components_[at].name,
                        "' is its own ancestor (a cycle of parent and mirror links)");
        }
        for (std::size_t i : path) state[i] = Walk::Rooted;
    }
    ComponentId maxId = 0;
    for (Component& c : doc.components_) {
        maxId = std::max(maxId, c.id);
        c.revision = doc.revision_ = nextRevision();
    }
    doc.nextId_ = maxId + 1;
    return doc;
}

void setSubdivisionEverywhere(Document& document, int level) {
    const auto clamped = static_cast<std::uint8_t>(std::clamp(level, 0, kMaxSubdivisionLevel));
    std::vector<ComponentId> ids;
    for (const Component& c : document.components()) ids.push_back(c.id);
    for (const ComponentId id : ids) {
        Component c = *document.find(id);
        if (c.subdivision == clamped) continue;
        c.subdivision = clamped;
        // Valid before, and the level is in range: update cannot refuse it.
        [[maybe_unused]] const Result<void> ok = document.update(id, std::move(c));
        assert(ok);
    }
}

}  // namespace sf
