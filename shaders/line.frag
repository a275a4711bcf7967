#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 colour;
layout(location = 0) out vec4 outColour;

void main() {
    outColour = attachmentColour(colour);
}
