// engine/src/render/gpu_types.hpp: the C++ twins of the blocks in shaders/common.glsl and of the line
// vertex format. Change both together; the static_asserts catch a size drift.
#pragma once

#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sf::render {

// layout(set = 0, binding = 0, std140) uniform Frame {
//     mat4 viewProj; vec4 eye; vec4 keyDirection; vec4 fillDirection; vec4 rimColour;
//     vec4 skyColour; vec4 groundColour; vec4 selectionColour;
// } frame;
struct FrameUniforms {
    glm::mat4 viewProj;
    glm::vec4 eye;
    glm::vec4 keyDirection;
    glm::vec4 fillDirection;
    glm::vec4 rimColour;
    glm::vec4 skyColour;
    glm::vec4 groundColour;
    glm::vec4 selectionColour;
};
static_assert(sizeof(FrameUniforms) == 176);

// struct DrawRecord (std140), one per mesh drawn, in the frame's `Draws` uniform block (binding 1), bound
// kDrawWindow records at a time.
inline constexpr std::size_t kDrawWindow = 128;  // const int kDrawWindow
struct DrawRecord {
    glm::mat4 model;
    glm::vec4 normalColumn0;
    glm::vec4 normalColumn1;
    glm::vec4 normalColumn2;
    glm::vec4 colour;
};
static_assert(sizeof(DrawRecord) == 128);

// line.vert: layout(location = 0) in vec3 inPosition; layout(location = 1) in vec3 inColour;
struct LineVertex {
    glm::vec3 position;
    glm::vec3 colour;
};
static_assert(sizeof(LineVertex) == 24);

}  // namespace sf::render
