// engine/src/io/export_common.hpp (private to sf_io): what the OBJ and glTF exporters share.
#pragma once

#include <sketchform/scene/document.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sf::io {

// "name: message" for a report, without naming the component twice: generateComponent's and
// validateComponent's messages may already start with its name. An unnamed component is "component <id>".
inline std::string reportLine(const Component& component, const std::string& message) {
    if (!component.name.empty() && message.starts_with(component.name + ":")) return message;
    const std::string name =
        component.name.empty() ? "component " + std::to_string(component.id) : component.name;
    return name + ": " + message;
}

// The normal of the polygon positions[loop[0]], positions[loop[1]], ... by Newell's method, not
// normalised (zero for a degenerate polygon). Well defined for the non-planar rings a lean or a drawn
// cross section makes; it points to the side from which the loop runs counter-clockwise.
inline glm::vec3 newellNormal(const std::vector<glm::vec3>& positions,
                              const std::vector<std::uint32_t>& loop) {
    glm::vec3 n{0.0f};
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const glm::vec3& a = positions[loop[i]];
        const glm::vec3& b = positions[loop[(i + 1) % loop.size()]];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

}  // namespace sf::io
