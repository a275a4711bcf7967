// engine/src/render/mesh_layout.hpp: where a component's vertex streams and indices sit in its GPU mesh
// buffer. Private to engine/src/render; shared by the scene renderer (which draws from it and uploads
// CPU meshes into it) and the GPU vertex pass (render/ring_expander.hpp, which writes the streams).
//
// Layout: positions | normals | [colours] | indices. Positions and normals are tightly packed vec3 streams
// (12 bytes a vertex, mesh.vert's two bindings); colours, only for a mesh with a colour gradient
// (Mesh::colours, or a ring set's ringColours on the GPU path), a third such stream (linear RGB, the
// coloured mesh.vert's binding 2); indices are uint32 triangles, the topology's then the caps'.
// Each section starts on a multiple of kSectionAlignment, so each can also be bound as a storage buffer.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace sf::render {

inline constexpr VkDeviceSize kSectionAlignment = 256;  // >= every device's minStorageBufferOffsetAlignment

[[nodiscard]] constexpr VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) {
    return (v + a - 1) / a * a;
}

struct MeshLayout {
    std::uint32_t vertices = 0;
    std::uint32_t indices = 0;
    bool coloured = false;
    VkDeviceSize normalsOffset = 0;
    VkDeviceSize coloursOffset = 0;  // == normals' end when not coloured
    VkDeviceSize indicesOffset = 0;
    VkDeviceSize size = 0;
    [[nodiscard]] VkDeviceSize streamBytes() const { return VkDeviceSize{vertices} * 12; }  // one stream
    [[nodiscard]] VkDeviceSize uploadBytes() const {
        return VkDeviceSize{vertices} * (coloured ? 36 : 24) + VkDeviceSize{indices} * 4;
    }
    // Whether a buffer of this layout holds a mesh of `other`'s.
    [[nodiscard]] bool sameShape(const MeshLayout& other) const {
        return vertices == other.vertices && indices == other.indices && coloured == other.coloured;
    }
};

[[nodiscard]] constexpr MeshLayout meshLayout(std::uint32_t vertices, std::uint32_t indices,
                                              bool coloured = false) {
    MeshLayout l;
    l.vertices = vertices;
    l.indices = indices;
    l.coloured = coloured;
    l.normalsOffset = alignUp(VkDeviceSize{vertices} * 12, kSectionAlignment);
    l.coloursOffset = alignUp(l.normalsOffset + VkDeviceSize{vertices} * 12, kSectionAlignment);
    l.indicesOffset =
        alignUp(l.coloursOffset + (coloured ? VkDeviceSize{vertices} * 12 : 0), kSectionAlignment);
    l.size = l.indicesOffset + VkDeviceSize{indices} * 4;
    return l;
}

}  // namespace sf::render
