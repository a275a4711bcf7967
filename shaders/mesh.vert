#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// Positions and normals are separate streams (tightly packed vec3, 12 bytes), as a compute shader will
// write them (engine/src/render/scene_renderer.cpp, "GPU mesh layout").
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
#ifdef VERTEX_COLOUR
// Built a second time with -DVERTEX_COLOUR (shaders/CMakeLists.txt) for meshes with a colour gradient:
// a third stream of linear RGB, multiplied by the component's colour in mesh.frag.
layout(location = 2) in vec3 inColour;
#endif

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 3) flat out vec4 drawColour;  // the record's colour, for mesh.frag
#ifdef VERTEX_COLOUR
layout(location = 2) out vec3 vertexColour;
#endif

void main() {
    DrawRecord draw = draws.records[gl_InstanceIndex];
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = mat3(draw.normalColumn0.xyz, draw.normalColumn1.xyz, draw.normalColumn2.xyz) * inNormal;
    gl_Position = frame.viewProj * world;
    drawColour = draw.colour;
#ifdef VERTEX_COLOUR
    vertexColour = inColour;
#endif
}
