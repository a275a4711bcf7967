#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

// tests/render/srgb_encode_test.cpp: encodeSrgb (shaders/common.glsl, what multisampled frames write) of
// linear values i / (count - 1), one invocation each, run on the device so that the test sees what
// llvmpipe's code for the shaders' function computes.
layout(local_size_x = 64) in;
layout(set = 0, binding = 2, std430) writeonly buffer Probe {
    float encoded[];
} probe;
layout(push_constant) uniform Count {
    uint count;
} inputs;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= inputs.count) return;
    probe.encoded[i] = encodeSrgb(vec3(float(i) / float(inputs.count - 1u))).g;
}
