#include "app/gradient.hpp"

#include <sketchform/generate/along.hpp>

#include <algorithm>
#include <cmath>

namespace sf::editor {

std::vector<ColourStop> startGradient(const glm::vec3& colour) {
    return {{0.0f, colour}, {1.0f, glm::vec3(1.0f)}};
}

Result<std::vector<ColourStop>> addStop(const std::vector<ColourStop>& stops, float position,
                                        std::size_t* added) {
    if (stops.size() >= kMaxColourStops) {
        return fail("a colour gradient has at most ", kMaxColourStops, " stops");
    }
    if (!std::isfinite(position)) return fail("a stop's position must be a number from 0 to 1");
    position = std::clamp(position, 0.0f, 1.0f);
    const glm::vec3 colour = stops.empty() ? glm::vec3(1.0f) : gradientColour(stops, position);
    std::vector<ColourStop> out = stops;
    const auto at = std::upper_bound(out.begin(), out.end(), position,
                                     [](float p, const ColourStop& s) { return p < s.position; });
    const auto inserted = out.insert(at, ColourStop{position, colour});
    if (added) *added = static_cast<std::size_t>(inserted - out.begin());
    return out;
}

std::vector<ColourStop> moveStop(const std::vector<ColourStop>& stops, std::size_t index, float position) {
    std::vector<ColourStop> out = stops;
    if (index >= out.size() || !std::isfinite(position)) return out;
    const float lo = index == 0 ? 0.0f : out[index - 1].position;
    const float hi = index + 1 == out.size() ? 1.0f : out[index + 1].position;
    out[index].position = std::clamp(position, lo, hi);
    return out;
}

Result<std::vector<ColourStop>> removeStop(const std::vector<ColourStop>& stops, std::size_t index) {
    if (index >= stops.size()) return fail("there is no stop ", index + 1, " to remove");
    if (stops.size() <= 2) {
        return fail("a gradient needs two stops; clear the gradient to go back to one colour");
    }
    std::vector<ColourStop> out = stops;
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(index));
    return out;
}

}  // namespace sf::editor
