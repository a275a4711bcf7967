// Evaluation of a track at a frame. See evaluate.hpp for the contract.
#include <sketchform/anim/easing.hpp>
#include <sketchform/anim/evaluate.hpp>
#include <sketchform/anim/interpolate.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_set>

namespace sf {

Result<Component> evaluateAt(const Component& base, const Track& track, float frame) {
    if (!std::isfinite(frame)) return fail("frame ", frame, ": the frame to evaluate is not a finite number");
    if (track.keys.empty()) return base;
    if (Result<void> ok = validateKeyOrder(track); !ok)
        return fail("frame ", frame, ": ", ok.error().message);

    std::optional<TopologyLock> lock;
    if (track.constantTopology) lock = topologyLock(base.kind, track);
    const TopologyLock* locked = lock ? &*lock : nullptr;

    const std::vector<Key>& keys = track.keys;
    // First key whose frame is after `frame`: the segment is the one that ends there.
    const auto after =
        std::upper_bound(keys.begin(), keys.end(), frame, [](float f, const Key& k) { return f < k.frame; });
    ComponentInputs inputs;
    if (after == keys.begin() || after == keys.end()) {
        // Outside the keys (or on the last one) the nearest key holds. Going through interpolateInputs
        // at t = 0 applies the lock the same way as everywhere else.
        const Key& nearest = after == keys.begin() ? keys.front() : keys.back();
        inputs = interpolateInputs(base.kind, nearest.inputs, nearest.inputs, 0.0f, locked);
    } else {
        const Key& a = *(after - 1);
        const Key& b = *after;
        float t = 0.0f;  // on key a itself: its inputs exactly, whatever its easing
        if (frame != a.frame) {
            if (Result<void> ok = validateEasing(a.easing); !ok) {
                return fail("frame ", frame, ": key at frame ", a.frame, ": ", ok.error().message);
            }
            // In double: two large, close key frames would lose the fraction in float.
            const double u =
                (static_cast<double>(frame) - a.frame) / (static_cast<double>(b.frame) - a.frame);
            t = ease(a.easing, static_cast<float>(u));
        }
        inputs = interpolateInputs(base.kind, a.inputs, b.inputs, t, locked);
    }
    Component out = withInputs(base, inputs);
    if (Result<void> ok = validateComponent(out); !ok) return fail("frame ", frame, ": ", ok.error().message);
    return out;
}

Result<PosedDocument> poseAt(const Document& doc, float frame) {
    PosedDocument posed;
    std::vector<Component> components;
    components.reserve(doc.size());
    std::unordered_set<ComponentId> failed;  // ids whose evaluation failed
    for (const Component& c : doc.components()) {
        Result<Component> evaluated = evaluateAt(c, c.track, frame);
        if (evaluated) {
            components.push_back(std::move(*evaluated));
        } else {
            posed.errors.push_back((c.name.empty() ? std::string("component") : c.name) + ": " +
                                   evaluated.error().message);
            components.push_back(c);
            components.back().visible = false;
            failed.insert(c.id);
        }
        components.back().track = {};
    }
    // A mirror shows its source's shape, so a source that failed leaves nothing sound to show.
    for (Component& c : components) {
        if (c.mirrorOf == kNoComponent || !failed.contains(c.mirrorOf)) continue;
        c.visible = false;
        const Component* source = doc.find(c.mirrorOf);
        posed.errors.push_back((c.name.empty() ? std::string("component") : c.name) + ": its source '" +
                               (source ? source->name : std::string()) +
                               "' could not be evaluated at this frame");
    }
    Result<Document> document = Document::fromComponents(std::move(components), doc.timeline());
    if (!document) return fail("frame ", frame, ": ", document.error().message);
    posed.document = std::move(*document);
    return posed;
}

}  // namespace sf
