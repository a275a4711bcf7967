// The side-view cross-section sweep (paper, Model Generation and Central Curve Auto-generation). See
// sweep.hpp for the contract.
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/sweep.hpp>
#include <sketchform/geometry/segment_bvh.hpp>

#include "common.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sf {

namespace {

// The part of `line` between proportions p0 < p1 of its arc length, with the vertices in between.
Polyline subPolyline(const Polyline& line, const std::vector<double>& cumulative, double p0, double p1) {
    Polyline out;
    const double total = cumulative.back();
    out.points.push_back(pointAtProportion(line, cumulative, p0));
    const std::size_t n = line.size();
    for (std::size_t i = 1; i + 1 < cumulative.size(); ++i) {
        const double p = cumulative[i] / total;
        if (p > p0 && p < p1) out.points.push_back(line.points[i % n]);
    }
    out.points.push_back(pointAtProportion(line, cumulative, p1));
    return out;
}

// The fold, for an outline that has passed validateCurve.
Polyline foldedCentre(const Polyline& bounding) {
    // Ray tests treat the outline as closed (sweep.hpp), and so does the fold: the two halves meet at
    // the start point and at the fold.
    Polyline outline = bounding;
    outline.closed = true;
    const std::vector<double> cumulative = cumulativeLengths(outline);
    const Polyline first = subPolyline(outline, cumulative, 0.0, 0.5);
    Polyline second = subPolyline(outline, cumulative, 0.5, 1.0);
    std::reverse(second.points.begin(), second.points.end());
    const std::size_t count = std::max<std::size_t>({first.size(), second.size(), 32});
    return interpolate(first, second, 0.5f, count);
}

}  // namespace

Result<Polyline> autoCentralCurve(const Polyline& bounding) {
    if (Result<void> ok = validateCurve(bounding, "bounding curve", 3); !ok) return ok.error();
    return foldedCentre(bounding);
}

Result<void> validateSweep(const SweepParams& params) {
    if (Result<void> ok = validateCurve(params.bounding, "bounding curve", 3); !ok) return ok;
    if (!params.central.empty()) {
        if (Result<void> ok = validateCurve(params.central, "central curve"); !ok) return ok;
    }
    if (Result<void> ok =
            detail::validateCommon(params.sampleLength, params.pointsPerRing, params.crossSections);
        !ok) {
        return ok;
    }
    if (Result<void> ok = validateAlong(params.along); !ok) return ok;
    // The budget is checked on the central curve's length, before anything is sampled. The automatic
    // curve is never longer than half the outline (it is the mean of two halves).
    const Polyline& central = params.central;
    std::size_t rings = 0;
    if (!central.empty()) {
        rings = sampleCountForSpacing(central, params.sampleLength);
    } else {
        Polyline outline = params.bounding;
        outline.closed = true;
        const double half = 0.5 * static_cast<double>(arcLength(outline));
        rings = static_cast<std::size_t>(std::min(half / params.sampleLength, 4.0e9)) + 1;
    }
    return detail::checkVertexBudget(rings, params.pointsPerRing, "central curve", params.sampleLength);
}

Result<RingSet> sweepRings(const SweepParams& params) {
    RingSet set;
    if (Result<void> ok = sweepRings(params, set); !ok) return ok.error();
    return set;
}

Result<void> sweepRings(const SweepParams& params, RingSet& set) {
    if (Result<void> ok = validateSweep(params); !ok) return ok.error();
    Polyline central = params.central.empty() ? foldedCentre(params.bounding) : params.central;
    central.closed = false;  // a centre line is a path with two ends, however it was drawn
    const Polyline samples = resampleBySpacing(central, params.sampleLength);
    Polyline outline = params.bounding;
    outline.closed = true;
    const SegmentBvh bvh(outline);

    const std::size_t count = samples.size();
    set.rings.clear();
    set.rings.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
        const glm::vec2 p = samples.points[k];
        glm::vec2 t = samples.points[std::min(k + 1, count - 1)] - samples.points[k == 0 ? 0 : k - 1];
        const float len = glm::length(t);
        if (!(len > 0.0f)) continue;  // coincident samples: no direction to cast across
        t /= len;
        const glm::vec2 left(-t.y, t.x);
        const SegmentBvh::LineHits hits = bvh.linecast(p, left);
        const std::optional<RayHit>& hitLeft = hits.forward;
        const std::optional<RayHit>& hitRight = hits.backward;
        // A sample whose rays do not both land has no width to measure: it makes no ring, and its
        // neighbours are joined (sweep.hpp). Inventing a width from neighbours would put geometry where
        // the artist drew none.
        if (!hitLeft || !hitRight) continue;
        const glm::vec2 across = hitLeft->point - hitRight->point;
        const glm::vec2 mid = 0.5f * (hitLeft->point + hitRight->point);
        RingFrame ring;
        ring.centre = glm::vec3(mid, 0.0f);
        ring.axisA = glm::vec3(0.5f * across, 0.0f);  // section +A lies on the left hit
        ring.axisB = glm::vec3(0.0f, 0.0f, 0.5f * glm::length(across));
        ring.tangent = glm::vec3(t, 0.0f);
        ring.u = count > 1 ? static_cast<float>(k) / static_cast<float>(count - 1) : 0.0f;
        set.rings.push_back(ring);
    }
    if (set.rings.size() < 2) {
        return fail("the bounding curve is not around the central curve: only ", set.rings.size(), " of ",
                    count, " samples along the central curve have the outline on both sides");
    }
    // With +A on the left of the advance direction and +B towards +z, the quad order (i, j), (i+1, j),
    // (i+1, j+1) faces inward (its normal is t x B, the right side), so the sweep always flips.
    set.flipWinding = true;
    set.coaxialCircles = false;  // a reused set may have been a lathe's
    set.capStart = params.capStart;
    set.capEnd = params.capEnd;
    set.wrap = false;
    applyAlong(set, params.along);
    // A tip, where the outline meets the central curve, is a pole: one vertex, a fan, no cap.
    markPoles(set);
    return detail::buildSections(set, params.pointsPerRing, params.crossSections);
}

Result<void> generateSweep(const SweepParams& params, Mesh& out) {
    Result<RingSet> set = sweepRings(params);
    if (!set) return set.error();
    expandRings(*set, out);
    return {};
}

Result<Mesh> generateSweep(const SweepParams& params) {
    Mesh mesh;
    if (Result<void> ok = generateSweep(params, mesh); !ok) return ok.error();
    return mesh;
}

}  // namespace sf
