// The lathe (paper, Model Generation): rings from a revolved profile, moved and tilted by drawn offset
// functions. See lathe.hpp for the contract.
#include <sketchform/generate/along.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/geometry/function.hpp>

#include "common.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>

namespace sf {

namespace {

// validateLathe's checks but the vertex budget, which needs the profile's length: latheRings measures
// that once, for the budget and the resampling both.
Result<void> validateLatheInputs(const LatheParams& params) {
    if (Result<void> ok = validateCurve(params.profile, "profile"); !ok) return ok;
    if (Result<void> ok =
            detail::validateCommon(params.sampleLength, params.pointsPerRing, params.crossSections);
        !ok) {
        return ok;
    }
    if (!std::isfinite(params.lean) || std::abs(params.lean) > 1000.0f) {
        return fail("lean must be a finite number between -1000 and 1000 (it is ", params.lean, ")");
    }
    for (const auto& [curve, name] :
         {std::pair{&params.yOffset, "y offset"}, {&params.zOffset, "z offset"}}) {
        if (curve->empty()) continue;
        if (Result<PiecewiseFunction> f = PiecewiseFunction::create(*curve); !f) {
            return fail(name, ": ", f.error().message);
        }
    }
    return validateAlong(params.along);
}

Result<void> checkLatheBudget(const LatheParams& params, std::size_t samples) {
    // A closed profile repeats its first ring at the end (see latheRings).
    const std::size_t rings = samples + (params.profile.closed ? 1 : 0);
    return detail::checkVertexBudget(rings, params.pointsPerRing, "profile", params.sampleLength);
}

}  // namespace

Result<void> validateLathe(const LatheParams& params) {
    if (Result<void> ok = validateLatheInputs(params); !ok) return ok;
    return checkLatheBudget(params, sampleCountForSpacing(params.profile, params.sampleLength));
}

Result<RingSet> latheRings(const LatheParams& params) {
    RingSet set;
    if (Result<void> ok = latheRings(params, set); !ok) return ok.error();
    return set;
}

Result<void> latheRings(const LatheParams& params, RingSet& set) {
    if (Result<void> ok = validateLatheInputs(params); !ok) return ok.error();
    // Scratch per thread (the Evaluator runs components in parallel): the ring pass allocates nothing in
    // steady state.
    thread_local std::vector<double> cumulative;
    thread_local Polyline samples;
    cumulativeLengths(params.profile, cumulative);
    if (Result<void> ok =
            checkLatheBudget(params, sampleCountForSpacing(params.profile, cumulative, params.sampleLength));
        !ok) {
        return ok.error();
    }
    std::optional<PiecewiseFunction> fy, fz;
    if (!params.yOffset.empty()) fy = std::move(PiecewiseFunction::create(params.yOffset).value());
    if (!params.zOffset.empty()) fz = std::move(PiecewiseFunction::create(params.zOffset).value());

    resampleBySpacing(params.profile, cumulative, params.sampleLength, samples);
    // A closed profile (a torus) repeats its first sample at the end so the tube closes on itself: the
    // repeated ring carries u = 1 for the UV seam and the faces weld it to the first (RingSet::wrap);
    // caps make no sense there.
    const bool closedProfile = params.profile.closed;
    if (closedProfile) samples.points.push_back(samples.points.front());
    const std::size_t count = samples.size();

    // Every field of every ring is written below (the sections by buildSections), so a reused set of the
    // same size is not cleared first.
    set.rings.resize(count);
    const float lastIndex = count > 1 ? static_cast<float>(count - 1) : 1.0f;
    // The no-offset pass measures what markPoles needs and, without cross sections, assigns the circle
    // section as it goes: one walk over the rings instead of three.
    std::optional<RingExtent> extent;
    const bool circles = params.crossSections.empty();
    if (!fy && !fz) {
        // No offsets, the common case: ring i is the circle of radius |y_i| about (x_i, 0, 0) in the y-z
        // plane, and the rings advance along +x or -x exactly (where the neighbours coincide, the axial
        // direction +x stays, as below). One pass that writes each ring once: no libm call, no square
        // root, no second walk over the rings for the tangents.
        const glm::vec2* p = samples.points.data();
        float largest = 0.0f, lo = count > 0 ? p[0].x : 0.0f, hi = lo;
        for (std::size_t i = 0; i < count; ++i) {
            const float r = std::abs(p[i].y);
            const float dx = p[std::min(i + 1, count - 1)].x - p[i == 0 ? 0 : i - 1].x;
            RingFrame& ring = set.rings[i];
            ring.centre = glm::vec3(p[i].x, 0.0f, 0.0f);
            ring.u = count > 1 ? static_cast<float>(i) / lastIndex : 0.0f;
            ring.axisA = glm::vec3(0.0f, r, 0.0f);
            ring.axisB = glm::vec3(0.0f, 0.0f, r);
            ring.tangent = glm::vec3(dx < 0.0f ? -1.0f : 1.0f, 0.0f, 0.0f);
            if (circles) ring.sectionA = ring.sectionB = 0, ring.sectionBlend = 0.0f;
            largest = std::max(largest, r);
            lo = std::min(lo, p[i].x);
            hi = std::max(hi, p[i].x);
        }
        // Both axes have length r: the largest squared axis is the largest r squared, the same float.
        extent = RingExtent{largest * largest, glm::vec3(lo, 0.0f, 0.0f), glm::vec3(hi, 0.0f, 0.0f)};
    } else {
        for (std::size_t i = 0; i < count; ++i) {
            const glm::vec2 s = samples.points[i];
            const float r = std::abs(s.y);
            const float x = s.x;
            // The tilt angles: see lathe.hpp for why atan(lean * slope). Without an offset the angle is 0:
            // skip the libm calls, the ring pass's main cost per ring.
            const float alpha = fy ? std::atan(params.lean * fy->slope(x)) : 0.0f;
            const float beta = fz ? std::atan(params.lean * fz->slope(x)) : 0.0f;
            const float ca = fy ? std::cos(alpha) : 1.0f, sa = fy ? std::sin(alpha) : 0.0f;
            const float cb = fz ? std::cos(beta) : 1.0f, sb = fz ? std::sin(beta) : 0.0f;
            // Ring basis M = Rz(alpha) * Ry(-beta) applied to the unrotated ring's (y, z) axes: the ring's
            // axial direction (1, 0, 0) goes to (cb ca, cb sa, sb), tilting towards +y with a rising y
            // offset and towards +z with a rising z offset.
            RingFrame& ring = set.rings[i];
            ring.centre = glm::vec3(x, fy ? fy->evaluate(x) : 0.0f, fz ? fz->evaluate(x) : 0.0f);
            ring.axisA = r * glm::vec3(-sa, ca, 0.0f);
            ring.axisB = r * glm::vec3(-sb * ca, -sb * sa, cb);
            ring.tangent = glm::vec3(cb * ca, cb * sa, sb);  // replaced below by the direction rings advance
            ring.u = count > 1 ? static_cast<float>(i) / lastIndex : 0.0f;
        }
        for (std::size_t i = 0; i < count; ++i) {
            const glm::vec3 d =
                set.rings[std::min(i + 1, count - 1)].centre - set.rings[i == 0 ? 0 : i - 1].centre;
            const float len = glm::length(d);
            if (len > 0.0f) {
                // One division a ring, not three; a subnormal length whose reciprocal overflows divides.
                const float inverse = 1.0f / len;
                set.rings[i].tangent = std::isfinite(inverse) ? d * inverse : d / len;
            }
        }
    }

    // Winding: normals must point away from the region the profile encloses with the axis. The sign of
    // that region's area in the (x, |y|) half plane (the profile, closed back along the axis) tells
    // which way the profile runs round it; a profile running +x above the axis encloses it clockwise.
    double area = 0.0;
    auto addEdge = [&area](glm::dvec2 a, glm::dvec2 b) { area += a.x * b.y - b.x * a.y; };
    for (std::size_t i = 0; i + 1 < count; ++i) {
        addEdge({samples.points[i].x, std::abs(samples.points[i].y)},
                {samples.points[i + 1].x, std::abs(samples.points[i + 1].y)});
    }
    if (!closedProfile) {
        const glm::dvec2 last(samples.points.back().x, std::abs(samples.points.back().y));
        const glm::dvec2 first(samples.points.front().x, std::abs(samples.points.front().y));
        addEdge(last, {last.x, 0.0});
        addEdge({last.x, 0.0}, {first.x, 0.0});
        addEdge({first.x, 0.0}, first);
    }
    set.flipWinding = area < 0.0;
    set.capStart = params.capStart && !closedProfile;
    set.capEnd = params.capEnd && !closedProfile;
    set.wrap = closedProfile;
    // The repeated ring is ring 0 again, advance direction included (a collapsed ring's normal).
    if (closedProfile && count >= 2) set.rings.back().tangent = set.rings.front().tangent;
    const bool circlesAssigned = extent && circles;
    applyAlong(set, params.along);
    if (!params.along.scale.empty()) extent.reset();  // the radii changed: markPoles measures them again
    // A profile end on the axis (within rounding) is a pole: one vertex, a fan, no cap.
    if (extent && !closedProfile) {
        markPoles(set, *extent);
    } else {
        markPoles(set);
    }
    // No offsets: every ring is (x, 0, 0) + |y| (0, cos, sin), the case the per-vertex pass can shade
    // without a square root per vertex (rings.hpp). Cross sections change the shape, so they do not.
    // A twist turns the circle's axes away from (0, r, 0), (0, 0, r), so it is not that case either.
    set.coaxialCircles = !fy && !fz && params.crossSections.empty() && params.along.twist.empty();

    return detail::buildSections(set, params.pointsPerRing, params.crossSections, circlesAssigned);
}

Result<void> generateLathe(const LatheParams& params, Mesh& out) {
    Result<RingSet> set = latheRings(params);
    if (!set) return set.error();
    expandRings(*set, out);
    return {};
}

Result<Mesh> generateLathe(const LatheParams& params) {
    Mesh mesh;
    if (Result<void> ok = generateLathe(params, mesh); !ok) return ok.error();
    return mesh;
}

}  // namespace sf
