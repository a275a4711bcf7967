#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
#ifdef VERTEX_COLOUR
// Built a second time with -DVERTEX_COLOUR (shaders/CMakeLists.txt), beside mesh.vert's coloured build.
// A mesh without a gradient has no colour varying at all: lavapipe sets up and interpolates every
// varying for every triangle and pixel, so a constant white one is not free there.
layout(location = 2) in vec3 vertexColour;
#endif
layout(location = 3) flat in vec4 drawColour;  // the draw record's colour (rgb) and selection (a)
layout(location = 0) out vec4 outColour;

// Phong (Blinn's half vector) with a rig that reads well on smooth, organic shapes: a hemisphere ambient
// (sky above, warm ground below) so the shadow side keeps its form, a key light from above the camera's
// left shoulder, a dimmer fill from the right, and a rim term that outlines silhouettes against the
// background. Lights follow the camera (set per frame on the CPU) so every view is lit the same way.
void main() {
    vec3 n = normalize(worldNormal);
    // Open meshes (a vase's mouth) show their inside: light it as the surface facing the viewer.
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(frame.eye.xyz - worldPosition);
#ifdef VERTEX_COLOUR
    vec3 base = drawColour.rgb * vertexColour;
#else
    vec3 base = drawColour.rgb;
#endif

    vec3 ambient = mix(frame.groundColour.rgb, frame.skyColour.rgb, 0.5 + 0.5 * n.y);
    vec3 l = frame.keyDirection.xyz;
    float key = max(dot(n, l), 0.0) * frame.keyDirection.w;
    float fill = max(dot(n, frame.fillDirection.xyz), 0.0) * frame.fillDirection.w;
    vec3 h = normalize(l + v);
    // Whole powers by multiplying: llvmpipe makes pow() a log2 and an exp2 (two polynomials) per lane,
    // where x^48 is six multiplies and x^3 two.
    float s1 = max(dot(n, h), 0.0);
    float s2 = s1 * s1;
    float s4 = s2 * s2;
    float s8 = s4 * s4;
    float s16 = s8 * s8;
    float s48 = s16 * s16 * s16;
    float specular = key > 0.0 ? s48 * 0.3 * frame.keyDirection.w : 0.0;
    float r1 = 1.0 - max(dot(n, v), 0.0);
    float rim = r1 * r1 * r1;  // exponent 3

    vec3 colour = base * (ambient + key + fill) + vec3(specular) + rim * frame.rimColour.rgb;
    if (drawColour.a > 0.5) {
        // Selection: tint towards the highlight colour and outline the silhouette strongly.
        colour = mix(colour, frame.selectionColour.rgb, frame.selectionColour.w) +
                 2.0 * rim * frame.selectionColour.rgb;
    }
    outColour = attachmentColour(colour);
}
