// Internal to sf_generate: checks and steps the lathe and the sweep share.
#pragma once

#include <sketchform/generate/params.hpp>
#include <sketchform/generate/rings.hpp>

#include <vector>

namespace sf::detail {

// sampleLength > 0 and finite; pointsPerRing within its limits; every cross-section key valid.
[[nodiscard]] Result<void> validateCommon(float sampleLength, int pointsPerRing,
                                          const std::vector<CrossSectionKey>& crossSections);

// rings x pointsPerRing within kMaxVerticesPerComponent; `curve` names the sampled curve.
[[nodiscard]] Result<void> checkVertexBudget(std::size_t rings, int pointsPerRing, const char* curve,
                                             float sampleLength);

// Fills set.sections (a circle, or the drawn keys sorted by position) and assigns each ring's sections
// from its u. Preconditions: validateCommon passed; set.rings has its u values. `ringsAssigned`: the
// caller's own pass already gave every ring section 0 with blend 0, which is all a circle needs.
[[nodiscard]] Result<void> buildSections(RingSet& set, int pointsPerRing,
                                         const std::vector<CrossSectionKey>& crossSections,
                                         bool ringsAssigned = false);

}  // namespace sf::detail
