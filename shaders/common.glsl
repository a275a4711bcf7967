// shaders/common.glsl: the blocks every shader shares. Their C++ twins, with static_asserts on the
// sizes, are in engine/src/render/gpu_types.hpp; change both together.

// Whether the fragment shaders write sRGB-encoded colour (multisampled frames, whose samples are UNORM:
// engine/src/render/vk_target.hpp, kMultisampleFormat) rather than linear colour for an sRGB attachment.
layout(constant_id = 0) const bool kEncodeSrgb = false;

// The sRGB transfer function (IEC 61966-2-1) of a linear colour, clamped to 0..1. Its power segment,
// 1.055 c^(1/2.4) - 0.055, is a combination of c, its square, fourth and eighth roots fitted to it
// (minimax over 0.0031308..1): within 0.008 of one 8-bit level everywhere, where pow() is a log2 and an
// exp2 per channel and per pixel on llvmpipe (two polynomials each) and three square roots are three
// instructions. tests/render/srgb_encode_test.cpp checks every 8-bit level against the exact curve.
vec3 encodeSrgb(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    vec3 r2 = sqrt(c);
    vec3 r4 = sqrt(r2);
    vec3 r8 = sqrt(r4);
    vec3 curve = -0.0040678577 + 0.65398699 * r2 + 0.68870942 * r4 - 0.31847144 * r8 - 0.020188455 * c;
    return mix(12.92 * c, curve, greaterThan(c, vec3(0.0031308)));
}

// The colour a fragment shader writes: linear, or encoded for a multisampled frame.
vec4 attachmentColour(vec3 linear) {
    return vec4(kEncodeSrgb ? encodeSrgb(linear) : linear, 1.0);
}

// std140. C++: sf::render::FrameUniforms (176 bytes).
layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 viewProj;        // world -> Vulkan clip space (y down, depth 0..1)
    vec4 eye;             // xyz: camera position in world space
    vec4 keyDirection;    // xyz: unit vector towards the key light, world space; w: intensity
    vec4 fillDirection;   // xyz: towards the fill light; w: intensity
    vec4 rimColour;       // rgb: rim light colour (linear); w: unused (mesh.frag's rim exponent is 3)
    vec4 skyColour;       // rgb: hemisphere ambient from above (linear)
    vec4 groundColour;    // rgb: hemisphere ambient from below (linear)
    vec4 selectionColour; // rgb: tint of the selected component (linear); w: tint amount 0..1
} frame;

// std140. C++: sf::render::DrawRecord (128 bytes). One record per mesh drawn in a frame, written by the
// CPU before the frame is submitted. The frame's records are bound kDrawWindow at a time (a dynamic
// offset into one buffer); mesh.vert reads record gl_InstanceIndex of the window (each draw is one
// instance whose firstInstance is its place in the window).
// Why not push constants: lavapipe re-uploads and re-binds its constants for every vkCmdPushConstants,
// about 9 us a draw, so 10,000 small meshes cost 90 ms a frame in that alone. Why not a storage buffer:
// llvmpipe reads one per vertex lane, which doubled the vertex shader's cost; a uniform block is read
// as constants.
const int kDrawWindow = 128;  // records; 16 KiB, the smallest maxUniformBufferRange a device may have
struct DrawRecord {
    mat4 model;          // local -> world
    vec4 normalColumn0;  // columns of the normal matrix (inverse transpose of model's 3x3)
    vec4 normalColumn1;
    vec4 normalColumn2;
    vec4 colour;         // rgb: base colour (linear); a: 1 when selected, else 0
};
layout(set = 0, binding = 1, std140) uniform Draws {
    DrawRecord records[kDrawWindow];
} draws;
