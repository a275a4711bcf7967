#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sf::detail {

Result<void> validateCommon(float sampleLength, int pointsPerRing,
                            const std::vector<CrossSectionKey>& crossSections) {
    if (!std::isfinite(sampleLength) || !(sampleLength > 0.0f)) {
        return fail("sample length must be a positive number (it is ", sampleLength, ")");
    }
    if (pointsPerRing < kMinPointsPerRing || pointsPerRing > kMaxPointsPerRing) {
        return fail("points per ring must be between ", kMinPointsPerRing, " and ", kMaxPointsPerRing,
                    " (it is ", pointsPerRing, ")");
    }
    if (crossSections.size() > kMaxCrossSections) {
        return fail(crossSections.size(), " cross sections are keyed; a component may have at most ",
                    kMaxCrossSections);
    }
    for (std::size_t k = 0; k < crossSections.size(); ++k) {
        const CrossSectionKey& key = crossSections[k];
        if (!std::isfinite(key.position) || key.position < 0.0f || key.position > 1.0f) {
            return fail("cross section ", k, " is keyed at ", key.position,
                        "; positions run from 0 (start) to 1 (end)");
        }
        SectionTable probe{3, {}};
        if (Result<void> ok = appendDrawnSection(probe, key.shape); !ok) {
            return fail("cross section ", k, ": ", ok.error().message);
        }
    }
    return {};
}

Result<void> checkVertexBudget(std::size_t rings, int pointsPerRing, const char* curve, float sampleLength) {
    const double vertices = static_cast<double>(rings) * pointsPerRing;
    if (vertices > static_cast<double>(kMaxVerticesPerComponent)) {
        return fail("sample length ", sampleLength, " along the ", curve, " would make ", rings, " rings of ",
                    pointsPerRing, " points (", static_cast<long long>(vertices),
                    " vertices), more than the ", kMaxVerticesPerComponent,
                    " a component may have; increase the sample length");
    }
    return {};
}

Result<void> buildSections(RingSet& set, int pointsPerRing, const std::vector<CrossSectionKey>& crossSections,
                           bool ringsAssigned) {
    set.sections.pointsPerRing = static_cast<std::uint32_t>(pointsPerRing);
    set.sections.points.clear();
    if (crossSections.empty()) {
        appendCircleSection(set.sections);
        if (!ringsAssigned) {
            for (RingFrame& r : set.rings) r.sectionA = r.sectionB = 0, r.sectionBlend = 0.0f;
        }
        return {};
    }
    // Keys may arrive in drawing order; the blend needs them by position (stable: equal positions keep
    // their order and make a hard switch).
    std::vector<std::size_t> order(crossSections.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return crossSections[a].position < crossSections[b].position;
    });
    std::vector<float> positions;
    positions.reserve(order.size());
    for (std::size_t k : order) {
        if (Result<void> ok = appendDrawnSection(set.sections, crossSections[k].shape); !ok) {
            return fail("cross section ", k, ": ", ok.error().message);
        }
        positions.push_back(crossSections[k].position);
    }
    for (RingFrame& r : set.rings) assignSections(r, positions, 0);
    if (set.wrap && set.rings.size() >= 2) {
        // A closed profile has no ends: past the last key the shape blends on round to the first key
        // (one turn later), so the repeated last ring is the first ring's shape and the tube closes.
        const std::uint32_t last = static_cast<std::uint32_t>(positions.size() - 1);
        const float span = positions.front() + 1.0f - positions.back();
        for (RingFrame& r : set.rings) {
            const bool after = r.u > positions.back();
            const bool before = r.u < positions.front();
            if (last == 0 || !(after || before)) continue;
            const float past = (after ? r.u : r.u + 1.0f) - positions.back();
            r.sectionA = last;
            r.sectionB = 0;
            r.sectionBlend = span > 0.0f ? std::clamp(past / span, 0.0f, 1.0f) : 0.0f;
        }
        const RingFrame first = set.rings.front();
        RingFrame& end = set.rings.back();
        end.sectionA = first.sectionA;
        end.sectionB = first.sectionB;
        end.sectionBlend = first.sectionBlend;
    }
    return {};
}

}  // namespace sf::detail

namespace sf {
namespace {

template <class Params>
Params coarsenedParams(const Params& params, const DetailLevel& level) {
    const int along = std::clamp<int>(level.along, 0, kMaxScreenDetailLevel);
    const int around = std::clamp<int>(level.around, 0, kMaxScreenDetailLevel);
    Params out = params;
    // A non-finite or non-positive spacing stays as it is, so the generator reports it as the user set it.
    if (along > 0 && std::isfinite(params.sampleLength) && params.sampleLength > 0.0f)
        out.sampleLength = params.sampleLength * static_cast<float>(1 << along);
    // Invalid values are kept likewise; valid ones halve down to the floor.
    if (around > 0 && params.pointsPerRing >= kMinPointsPerRing &&
        params.pointsPerRing <= kMaxPointsPerRing) {
        const int floor = std::min<int>(params.pointsPerRing, level.minPointsPerRing);
        out.pointsPerRing = std::max({params.pointsPerRing >> around, floor, kMinPointsPerRing});
    }
    return out;
}

}  // namespace

DetailLevel previewDetail(int level) {
    const auto l = static_cast<std::uint8_t>(std::clamp(level, 0, kMaxDetailLevel));
    return DetailLevel{l, l, static_cast<std::uint8_t>(kMinPreviewPointsPerRing)};
}

LatheParams coarsened(const LatheParams& params, int level) {
    return coarsenedParams(params, previewDetail(level));
}

SweepParams coarsened(const SweepParams& params, int level) {
    return coarsenedParams(params, previewDetail(level));
}

LatheParams coarsened(const LatheParams& params, const DetailLevel& level) {
    return coarsenedParams(params, level);
}

SweepParams coarsened(const SweepParams& params, const DetailLevel& level) {
    return coarsenedParams(params, level);
}

}  // namespace sf
