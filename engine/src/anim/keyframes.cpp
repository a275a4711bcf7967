// Key snapshots and track validation. See keyframes.hpp for the contract.
#include <sketchform/anim/keyframes.hpp>

#include <algorithm>
#include <cmath>

namespace sf {

ComponentInputs inputsOf(const Component& component) {
    return {component.lathe, component.sweep, component.transform, component.colour, component.visible};
}

Component withInputs(const Component& base, const ComponentInputs& inputs) {
    Component out = base;
    out.lathe = inputs.lathe;
    out.sweep = inputs.sweep;
    out.transform = inputs.transform;
    out.colour = inputs.colour;
    out.visible = inputs.visible;
    return out;
}

namespace {

Result<void> validateFrame(float frame, const char* what) {
    if (!std::isfinite(frame)) return fail(what, " frame is not a finite number (it is ", frame, ")");
    if (std::abs(frame) > kMaxFrame) {
        return fail(what, " frame ", frame, " is outside the range -", kMaxFrame, " to ", kMaxFrame);
    }
    return {};
}

}  // namespace

Result<void> validateKeyOrder(const Track& track) {
    if (track.keys.size() > kMaxKeys) {
        return fail("track has ", track.keys.size(), " keys; at most ", kMaxKeys, " are allowed");
    }
    for (std::size_t i = 0; i < track.keys.size(); ++i) {
        if (Result<void> ok = validateFrame(track.keys[i].frame, "key"); !ok) {
            return fail("key ", i, ": ", ok.error().message);
        }
        if (i == 0) continue;
        const float previous = track.keys[i - 1].frame, frame = track.keys[i].frame;
        if (frame == previous) return fail("two keys are at frame ", frame, "; a frame can hold one key");
        if (frame < previous) {
            return fail("key at frame ", frame, " comes after the key at frame ", previous,
                        "; keys must be in increasing frame order");
        }
    }
    return {};
}

Result<void> validateTrack(const Component& base, const Track& track) {
    if (Result<void> ok = validateKeyOrder(track); !ok) return ok;
    for (const Key& key : track.keys) {
        if (Result<void> ok = validateEasing(key.easing); !ok) {
            return fail("key at frame ", key.frame, ": ", ok.error().message);
        }
        if (Result<void> ok = validateComponent(withInputs(base, key.inputs)); !ok) {
            return fail("key at frame ", key.frame, ": ", ok.error().message);
        }
    }
    return {};
}

Result<void> setKey(Track& track, Key key) {
    if (Result<void> ok = validateFrame(key.frame, "key"); !ok) return ok;
    auto it = std::lower_bound(track.keys.begin(), track.keys.end(), key.frame,
                               [](const Key& k, float frame) { return k.frame < frame; });
    if (it != track.keys.end() && it->frame == key.frame) {
        *it = std::move(key);
        return {};
    }
    if (track.keys.size() >= kMaxKeys) {
        return fail("track already has ", kMaxKeys, " keys; remove one before adding another");
    }
    track.keys.insert(it, std::move(key));
    return {};
}

}  // namespace sf
