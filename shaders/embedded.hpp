// shaders/embedded.hpp: the SPIR-V of every shader in shaders/, compiled at build time by
// glslangValidator (--target-env vulkan1.3) and linked into sf_shaders.
//
// Who may include: engine/src/render only (the module that creates Vulkan shader modules).
// Contract: each span is a whole SPIR-V module (words, host endianness), valid for the program's life.
#pragma once

#include <cstdint>
#include <span>

namespace sf::shaders {

[[nodiscard]] std::span<const std::uint32_t> meshVert();
// mesh.vert built with VERTEX_COLOUR: a third stream, one linear RGB colour a vertex (binding 2).
[[nodiscard]] std::span<const std::uint32_t> meshColouredVert();
[[nodiscard]] std::span<const std::uint32_t> meshFrag();
// mesh.frag built with VERTEX_COLOUR: reads meshColouredVert's colour varying.
[[nodiscard]] std::span<const std::uint32_t> meshColouredFrag();
[[nodiscard]] std::span<const std::uint32_t> lineVert();
[[nodiscard]] std::span<const std::uint32_t> lineFrag();
// The per-vertex pass of generate/rings as a compute shader (render/ring_expander.hpp).
[[nodiscard]] std::span<const std::uint32_t> expandRingsComp();

}  // namespace sf::shaders
