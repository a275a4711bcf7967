// app/gradient.hpp: editing a component's colour gradient (generate/params.hpp, AlongParams::colours) as
// the properties panel's strip does: start one, add, move, recolour and remove stops. Window-free.
//
// Every function takes a valid gradient (validateAlong) and returns a valid one: stops stay in order of
// position within 0..1 and there are always at least 2 (removing one of the last two clears the whole
// gradient instead, which the caller does with an empty list), at most kMaxColourStops.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/params.hpp>

#include <cstddef>
#include <vector>

namespace sf::editor {

// A first gradient for a component of `colour`: that colour at the start, white at the end. The
// gradient multiplies the component's colour when drawn, so the caller sets the component's colour to
// white alongside (startGradient's stops hold the colour the artist had).
[[nodiscard]] std::vector<ColourStop> startGradient(const glm::vec3& colour);

// A new stop at `position` (clamped to 0..1) of the colour the gradient has there, so adding one changes
// nothing until it is moved or recoloured. Fails past kMaxColourStops. `added` (when given) is set to the
// new stop's index.
[[nodiscard]] Result<std::vector<ColourStop>> addStop(const std::vector<ColourStop>& stops, float position,
                                                      std::size_t* added = nullptr);

// Stop `index` moved to `position`, clamped between its neighbours (a stop never passes another, so
// indices stay put while dragging) and to 0..1. A NaN position leaves it where it is.
[[nodiscard]] std::vector<ColourStop> moveStop(const std::vector<ColourStop>& stops, std::size_t index,
                                               float position);

// Stop `index` without it: fails for the last two stops (clear the gradient instead) or a bad index.
[[nodiscard]] Result<std::vector<ColourStop>> removeStop(const std::vector<ColourStop>& stops,
                                                         std::size_t index);

}  // namespace sf::editor
