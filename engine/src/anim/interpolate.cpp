// Interpolation of component inputs between keys, and constant topology. See interpolate.hpp for the
// rules; the comments here say why they are what they are.
#include <sketchform/anim/interpolate.hpp>
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/geometry/function.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sf {

namespace {

float lerp(float a, float b, float t) {
    return (1.0f - t) * a + t * b;
}
glm::vec3 lerp(const glm::vec3& a, const glm::vec3& b, float t) {
    return (1.0f - t) * a + t * b;
}

template <class T>
const T& pick(const T& a, const T& b, float t) {
    return t >= 0.5f ? b : a;
}

Polyline lerpCurve(const Polyline& a, const Polyline& b, float t, std::size_t count) {
    // sf::interpolate needs two non-empty curves of the same closedness; anything else has no point-by-
    // point correspondence, so it switches halfway like a flag.
    if (a.empty() || b.empty() || a.closed != b.closed) return pick(a, b, t);
    return interpolate(a, b, t, count);
}

// The function a stroke defines, as a left-to-right polyline. A stroke that is not a function is kept as
// drawn: the interpolated result then fails validation with the function's own message.
Polyline functionPoints(const Polyline& stroke) {
    Result<PiecewiseFunction> f = PiecewiseFunction::create(stroke);
    if (!f) return stroke;
    return Polyline{f->points(), false};
}

Polyline lerpOffset(const Polyline& a, const Polyline& b, float t, std::size_t count) {
    if (a.empty() && b.empty()) return {};
    if (a.empty() || b.empty()) {
        // Against "no offset" the partner is f = 0 sampled at the same x, so only y scales: the offset
        // grows in from flat. Interpolating by arc length against a flat segment instead would also
        // slide the samples in x, and would not be a scaling of the drawn shape.
        Polyline out = functionPoints(a.empty() ? b : a);
        const float weight = a.empty() ? t : 1.0f - t;
        for (glm::vec2& p : out.points) p.y *= weight;
        return out;
    }
    return lerpCurve(functionPoints(a), functionPoints(b), t, count);
}

std::optional<Polyline> openCentral(const SweepParams& sweep) {
    Polyline central = sweep.central;
    if (central.empty()) {
        Result<Polyline> automatic = autoCentralCurve(sweep.bounding);
        if (!automatic) return std::nullopt;
        central = std::move(*automatic);
    }
    central.closed = false;
    return central;
}

Polyline lerpCentral(const SweepParams& a, const SweepParams& b, float t, std::size_t count) {
    if (a.central.empty() && b.central.empty()) return {};
    std::optional<Polyline> ca = openCentral(a), cb = openCentral(b);
    if (!ca || !cb) return pick(a.central, b.central, t);
    return lerpCurve(*ca, *cb, t, count);
}

std::vector<CrossSectionKey> lerpSections(const std::vector<CrossSectionKey>& a,
                                          const std::vector<CrossSectionKey>& b, float t, std::size_t count) {
    if (a.size() != b.size()) return pick(a, b, t);
    std::vector<CrossSectionKey> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        out[i].position = std::clamp(lerp(a[i].position, b[i].position, t), 0.0f, 1.0f);
        out[i].shape = lerpCurve(a[i].shape, b[i].shape, t, count);
    }
    return out;
}

// A twist or scale function. Against none, the partner is the function's identity (twist 0, scale 1) at
// the same t samples, so only the values move towards it, as offsets grow in from flat.
Polyline lerpAlongFunction(const Polyline& a, const Polyline& b, float t, std::size_t count, float identity) {
    if (a.empty() && b.empty()) return {};
    if (a.empty() || b.empty()) {
        Polyline out = a.empty() ? b : a;
        const float weight = a.empty() ? t : 1.0f - t;
        for (glm::vec2& p : out.points) p.y = identity + (p.y - identity) * weight;
        return out;
    }
    return lerpCurve(a, b, t, count);
}

// Gradients: stop by stop when both have as many; otherwise both evaluated at every position either has
// (their union, in order), so each keeps its look at its own key. Against none, a's or b's colours fade
// to and from white, the colour a component without a gradient is multiplied by.
std::vector<ColourStop> lerpGradient(const std::vector<ColourStop>& a, const std::vector<ColourStop>& b,
                                     float t) {
    if (a.empty() && b.empty()) return {};
    const std::vector<ColourStop> white = {{0.0f, glm::vec3(1.0f)}, {1.0f, glm::vec3(1.0f)}};
    const std::vector<ColourStop>& from = a.size() >= 2 ? a : white;
    const std::vector<ColourStop>& to = b.size() >= 2 ? b : white;
    std::vector<ColourStop> out;
    if (from.size() == to.size()) {
        out.resize(from.size());
        for (std::size_t i = 0; i < from.size(); ++i) {
            out[i].position = std::clamp(lerp(from[i].position, to[i].position, t), 0.0f, 1.0f);
            out[i].colour = lerp(from[i].colour, to[i].colour, t);
        }
    } else {
        std::vector<float> positions;
        for (const ColourStop& s : from) positions.push_back(s.position);
        for (const ColourStop& s : to) positions.push_back(s.position);
        std::sort(positions.begin(), positions.end());
        positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
        for (const float x : positions) {
            out.push_back({x, lerp(gradientColour(from, x), gradientColour(to, x), t)});
        }
    }
    // An overshooting easing stays within 0..1; std::clamp keeps a NaN, so it still fails validation.
    for (ColourStop& s : out) {
        for (int c = 0; c < 3; ++c) s.colour[c] = std::clamp(s.colour[c], 0.0f, 1.0f);
    }
    // Positions stay in order: two increasing lists lerp to an increasing list (clamped or not).
    return out;
}

// An overshooting easing extrapolates, which can take t out of 0..1, out of order, or a scale below 0:
// t is clamped and kept in order, values kept in their ranges (an overshoot pinches a scale to 0 rather
// than turning the ring inside out). std::clamp and std::max keep a NaN, so it still fails validation.
void keepInRange(Polyline& f, float lo, float hi) {
    for (std::size_t i = 0; i < f.size(); ++i) {
        glm::vec2& p = f.points[i];
        p.x = std::clamp(p.x, 0.0f, 1.0f);
        if (i > 0) p.x = std::max(p.x, f.points[i - 1].x);
        p.y = std::clamp(p.y, lo, hi);
    }
}

AlongParams lerpAlong(const AlongParams& a, const AlongParams& b, float t, const TopologyLock* lock) {
    AlongParams out;
    out.twist = lerpAlongFunction(a.twist, b.twist, t, lock ? lock->twistPoints : 0, 0.0f);
    out.scale = lerpAlongFunction(a.scale, b.scale, t, lock ? lock->scalePoints : 0, 1.0f);
    keepInRange(out.twist, -kMaxTwistDegrees, kMaxTwistDegrees);
    keepInRange(out.scale, 0.0f, kMaxScale);
    out.colours = lerpGradient(a.colours, b.colours, t);
    return out;
}

// Resolution inputs never extrapolate: see interpolate.hpp.
float lerpSampleLength(float a, float b, float t) {
    return lerp(a, b, std::clamp(t, 0.0f, 1.0f));
}
int lerpPointsPerRing(int a, int b, float t) {
    const double u = std::clamp(static_cast<double>(t), 0.0, 1.0);
    return static_cast<int>(std::lround((1.0 - u) * a + u * b));
}

// Equal keys interpolate to themselves, exactly: resampling a curve against itself gives it back only up
// to rounding, and the evaluator's dirty check compares inputs exactly, so a key pair that only moves or
// recolours a component would otherwise regenerate it every frame. Under a topology lock the curves
// must still be resampled; t = 0 makes that result the same at every frame of the segment.
LatheParams lerpLathe(const LatheParams& a, const LatheParams& b, float t, const TopologyLock* lock) {
    if (a == b) {
        if (!lock) return a;
        t = 0.0f;
    }
    LatheParams out;
    out.profile = lerpCurve(a.profile, b.profile, t, lock ? lock->profilePoints : 0);
    out.sampleLength = lerpSampleLength(a.sampleLength, b.sampleLength, t);
    out.pointsPerRing = lerpPointsPerRing(a.pointsPerRing, b.pointsPerRing, t);
    out.yOffset = lerpOffset(a.yOffset, b.yOffset, t, lock ? lock->yOffsetPoints : 0);
    out.zOffset = lerpOffset(a.zOffset, b.zOffset, t, lock ? lock->zOffsetPoints : 0);
    out.lean = lerp(a.lean, b.lean, t);
    out.capStart = pick(a.capStart, b.capStart, t);
    out.capEnd = pick(a.capEnd, b.capEnd, t);
    out.crossSections =
        lerpSections(a.crossSections, b.crossSections, t, lock ? lock->sectionShapePoints : 0);
    out.along = lerpAlong(a.along, b.along, t, lock);
    return out;
}

SweepParams lerpSweep(const SweepParams& a, const SweepParams& b, float t, const TopologyLock* lock) {
    if (a == b) {  // see lerpLathe
        if (!lock) return a;
        t = 0.0f;
    }
    SweepParams out;
    out.bounding = lerpCurve(a.bounding, b.bounding, t, lock ? lock->boundingPoints : 0);
    out.central = lerpCentral(a, b, t, lock ? lock->centralPoints : 0);
    out.sampleLength = lerpSampleLength(a.sampleLength, b.sampleLength, t);
    out.pointsPerRing = lerpPointsPerRing(a.pointsPerRing, b.pointsPerRing, t);
    out.capStart = pick(a.capStart, b.capStart, t);
    out.capEnd = pick(a.capEnd, b.capEnd, t);
    out.crossSections =
        lerpSections(a.crossSections, b.crossSections, t, lock ? lock->sectionShapePoints : 0);
    out.along = lerpAlong(a.along, b.along, t, lock);
    return out;
}

// resampleToCount's preconditions are a non-empty curve and a count its closedness allows; a curve that
// cannot be resampled is left for validation to reject.
void resampleTo(Polyline& curve, std::size_t count) {
    if (count == 0 || curve.empty() || curve.size() == count) return;
    if (count < (curve.closed ? 3u : 2u)) return;
    curve = resampleToCount(curve, count);
}

// The sample length that divides `curve` into `segments` equal parts, or `fallback` when it cannot.
float spacingFor(const Polyline& curve, std::size_t segments, float fallback) {
    if (segments == 0 || curve.size() < 2) return fallback;
    return static_cast<float>(static_cast<double>(arcLength(curve)) / static_cast<double>(segments));
}

bool measurable(float sampleLength) {
    return std::isfinite(sampleLength) && sampleLength > 0.0f;
}

}  // namespace

TopologyLock topologyLock(ComponentKind kind, const Track& track) {
    TopologyLock lock;
    if (track.keys.empty()) return lock;
    for (const Key& key : track.keys) {
        const ComponentInputs& in = key.inputs;
        lock.profilePoints = std::max(lock.profilePoints, in.lathe.profile.size());
        lock.yOffsetPoints = std::max(lock.yOffsetPoints, in.lathe.yOffset.size());
        lock.zOffsetPoints = std::max(lock.zOffsetPoints, in.lathe.zOffset.size());
        lock.boundingPoints = std::max(lock.boundingPoints, in.sweep.bounding.size());
        const auto& sections = kind == ComponentKind::Lathe ? in.lathe.crossSections : in.sweep.crossSections;
        for (const CrossSectionKey& s : sections) {
            lock.sectionShapePoints = std::max(lock.sectionShapePoints, s.shape.size());
        }
        const AlongParams& along = kind == ComponentKind::Lathe ? in.lathe.along : in.sweep.along;
        lock.twistPoints = std::max(lock.twistPoints, along.twist.size());
        lock.scalePoints = std::max(lock.scalePoints, along.scale.size());
        if (kind == ComponentKind::Sweep && !in.sweep.central.empty()) {
            lock.centralPoints = std::max(lock.centralPoints, in.sweep.central.size());
        }
    }
    // An automatic central curve stands in for an empty one when another key draws one (see
    // lerpCentral), so its size counts too; when no key draws one the curve stays automatic.
    if (kind == ComponentKind::Sweep && lock.centralPoints > 0) {
        for (const Key& key : track.keys) {
            if (!key.inputs.sweep.central.empty()) continue;
            if (std::optional<Polyline> c = openCentral(key.inputs.sweep)) {
                lock.centralPoints = std::max(lock.centralPoints, c->size());
            }
        }
    }

    const ComponentInputs& first = track.keys.front().inputs;
    if (kind == ComponentKind::Lathe) {
        const LatheParams& p = first.lathe;
        lock.pointsPerRing = p.pointsPerRing;
        lock.capStart = p.capStart;
        lock.capEnd = p.capEnd;
        lock.profileClosed = p.profile.closed;
        if (measurable(p.sampleLength) && !p.profile.empty()) {
            lock.samples = sampleCountForSpacing(p.profile, p.sampleLength);
        }
    } else {
        const SweepParams& p = first.sweep;
        lock.pointsPerRing = p.pointsPerRing;
        lock.capStart = p.capStart;
        lock.capEnd = p.capEnd;
        if (measurable(p.sampleLength)) {
            if (std::optional<Polyline> c = openCentral(p))
                lock.samples = sampleCountForSpacing(*c, p.sampleLength);
        }
    }
    return lock;
}

void applyTopologyLock(ComponentKind kind, const TopologyLock& lock, ComponentInputs& inputs) {
    auto& sections = kind == ComponentKind::Lathe ? inputs.lathe.crossSections : inputs.sweep.crossSections;
    for (CrossSectionKey& s : sections) resampleTo(s.shape, lock.sectionShapePoints);
    AlongParams& along = kind == ComponentKind::Lathe ? inputs.lathe.along : inputs.sweep.along;
    resampleTo(along.twist, lock.twistPoints);
    resampleTo(along.scale, lock.scalePoints);
    if (kind == ComponentKind::Lathe) {
        LatheParams& p = inputs.lathe;
        p.profile.closed = lock.profileClosed;
        resampleTo(p.profile, lock.profilePoints);
        resampleTo(p.yOffset, lock.yOffsetPoints);
        resampleTo(p.zOffset, lock.zOffsetPoints);
        p.pointsPerRing = lock.pointsPerRing;
        p.capStart = lock.capStart;
        p.capEnd = lock.capEnd;
        // An open line of n samples has n - 1 segments; a closed one has n (the last joins the first).
        const std::size_t segments = lock.samples == 0 ? 0 : lock.samples - (lock.profileClosed ? 0 : 1);
        p.sampleLength = spacingFor(p.profile, segments, p.sampleLength);
    } else {
        SweepParams& p = inputs.sweep;
        resampleTo(p.bounding, lock.boundingPoints);
        resampleTo(p.central, lock.centralPoints);
        p.pointsPerRing = lock.pointsPerRing;
        p.capStart = lock.capStart;
        p.capEnd = lock.capEnd;
        // The sweep samples its central curve as an open path (sweep.cpp), automatic or drawn.
        if (lock.samples > 0) {
            if (std::optional<Polyline> c = openCentral(p)) {
                p.sampleLength = spacingFor(*c, lock.samples - 1, p.sampleLength);
            }
        }
    }
}

ComponentInputs interpolateInputs(ComponentKind kind, const ComponentInputs& a, const ComponentInputs& b,
                                  float t, const TopologyLock* lock) {
    ComponentInputs out;
    if (t == 0.0f) {
        out = a;
    } else if (t == 1.0f) {
        out = b;
    } else {
        if (kind == ComponentKind::Lathe) {
            out.lathe = lerpLathe(a.lathe, b.lathe, t, lock);
            out.sweep = a.sweep;
        } else {
            out.lathe = a.lathe;
            out.sweep = lerpSweep(a.sweep, b.sweep, t, lock);
        }
        out.transform.translate = lerp(a.transform.translate, b.transform.translate, t);
        out.transform.rotateDegrees = lerp(a.transform.rotateDegrees, b.transform.rotateDegrees, t);
        out.transform.scale = lerp(a.transform.scale, b.transform.scale, t);
        // std::clamp keeps a NaN (it compares, it does not min/max), so a NaN still fails validation.
        out.colour = lerp(a.colour, b.colour, t);
        for (int c = 0; c < 3; ++c) out.colour[c] = std::clamp(out.colour[c], 0.0f, 1.0f);
        out.visible = pick(a.visible, b.visible, t);
    }
    if (lock) applyTopologyLock(kind, *lock, out);
    return out;
}

}  // namespace sf
