// The generated headers (build tree, spv/) each define one `const uint32_t sf_spv_<name>_<stage>[]`.
#include "embedded.hpp"

#include <cstdint>

namespace {
#include "expand_rings.comp.h"
#include "line.frag.h"
#include "line.vert.h"
#include "mesh.frag.h"
#include "mesh.vert.h"
#include "mesh_coloured.frag.h"
#include "mesh_coloured.vert.h"
}  // namespace

namespace sf::shaders {

std::span<const std::uint32_t> meshVert() {
    return sf_spv_mesh_vert;
}
std::span<const std::uint32_t> meshColouredVert() {
    return sf_spv_mesh_coloured_vert;
}
std::span<const std::uint32_t> meshFrag() {
    return sf_spv_mesh_frag;
}
std::span<const std::uint32_t> meshColouredFrag() {
    return sf_spv_mesh_coloured_frag;
}
std::span<const std::uint32_t> lineVert() {
    return sf_spv_line_vert;
}
std::span<const std::uint32_t> lineFrag() {
    return sf_spv_line_frag;
}
std::span<const std::uint32_t> expandRingsComp() {
    return sf_spv_expand_rings_comp;
}

}  // namespace sf::shaders
