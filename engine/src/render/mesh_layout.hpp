// engine/src/render/mesh_layout.hpp: where a component's vertex streams and indices sit in its GPU mesh
// buffer. Private to engine/src/render; shared by the scene renderer (which draws from it and uploads
// CPU meshes into it) and the GPU vertex pass (render/ring_expander.hpp, which writes the streams).
//
// Layout: positions | normals | [colours] | indices. Positions and normals are tightly packed vec3 streams
// (12 bytes a vertex, mesh.vert's two bindings); colours, only for a mesh with a colour gradient
// (Mesh::colours, or a ring set's ringColours on the GPU path), a third such stream (linear RGB, the
// coloured mesh.vert's binding 2); indices are triangles, the topology's then the caps', 16-bit for a mesh
// of at most 65,536 vertices (a 200 x 64 lathe has 12,800) and 32-bit above.
// Each section starts on a multiple of kSectionAlignment, so each can also be bound as a storage buffer.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace sf::render {

inline constexpr VkDeviceSize kSectionAlignment = 256;  // >= every device's minStorageBufferOffsetAlignment

[[nodiscard]] constexpr VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) {
    return (v + a - 1) / a * a;
}

// The largest vertex count whose indices fit 16 bits.
inline constexpr std::uint32_t kMaxShortIndexVertices = 65536;

struct MeshLayout {
    std::uint32_t vertices = 0;
    std::uint32_t indices = 0;
    bool coloured = false;
    bool shortIndices = false;  // uint16 indices (vertices <= kMaxShortIndexVertices), else uint32
    VkDeviceSize normalsOffset = 0;
    VkDeviceSize coloursOffset = 0;  // == normals' end when not coloured
    VkDeviceSize indicesOffset = 0;
    VkDeviceSize size = 0;
    [[nodiscard]] VkDeviceSize streamBytes() const { return VkDeviceSize{vertices} * 12; }  // one stream
    [[nodiscard]] constexpr VkDeviceSize indexSize() const { return shortIndices ? 2 : 4; }
    [[nodiscard]] constexpr VkDeviceSize indexBytes() const { return VkDeviceSize{indices} * indexSize(); }
    [[nodiscard]] VkIndexType indexType() const {
        return shortIndices ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32;
    }
    // The vertex streams a CPU mesh uploads (positions, normals, colours when coloured).
    [[nodiscard]] VkDeviceSize vertexBytes() const { return VkDeviceSize{vertices} * (coloured ? 36 : 24); }
    [[nodiscard]] VkDeviceSize uploadBytes() const { return vertexBytes() + indexBytes(); }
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
    l.shortIndices = vertices <= kMaxShortIndexVertices;
    l.normalsOffset = alignUp(VkDeviceSize{vertices} * 12, kSectionAlignment);
    l.coloursOffset = alignUp(l.normalsOffset + VkDeviceSize{vertices} * 12, kSectionAlignment);
    l.indicesOffset =
        alignUp(l.coloursOffset + (coloured ? VkDeviceSize{vertices} * 12 : 0), kSectionAlignment);
    l.size = l.indicesOffset + l.indexBytes();
    return l;
}

}  // namespace sf::render
