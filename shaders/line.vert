#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Ground grid and axes: world-space lines, one colour per vertex (C++: sf::render::LineVertex).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inColour;
layout(location = 0) out vec3 colour;

void main() {
    colour = inColour;
    gl_Position = frame.viewProj * vec4(inPosition, 1.0);
}
