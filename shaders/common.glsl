// shaders/common.glsl: the blocks every shader shares. Their C++ twins, with static_asserts on the
// sizes, are in engine/src/render/gpu_types.hpp; change both together.

// std140. C++: sf::render::FrameUniforms (176 bytes).
layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 viewProj;        // world -> Vulkan clip space (y down, depth 0..1)
    vec4 eye;             // xyz: camera position in world space
    vec4 keyDirection;    // xyz: unit vector towards the key light, world space; w: intensity
    vec4 fillDirection;   // xyz: towards the fill light; w: intensity
    vec4 rimColour;       // rgb: rim light colour (linear); w: rim exponent
    vec4 skyColour;       // rgb: hemisphere ambient from above (linear)
    vec4 groundColour;    // rgb: hemisphere ambient from below (linear)
    vec4 selectionColour; // rgb: tint of the selected component (linear); w: tint amount 0..1
} frame;

// C++: sf::render::DrawConstants (128 bytes, the minimum maxPushConstantsSize).
layout(push_constant, std430) uniform Draw {
    mat4 model;          // local -> world
    vec4 normalColumn0;  // columns of the normal matrix (inverse transpose of model's 3x3)
    vec4 normalColumn1;
    vec4 normalColumn2;
    vec4 colour;         // rgb: base colour (linear); a: 1 when selected, else 0
} draw;
