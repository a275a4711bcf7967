// sketchform/pick/embree_mesh.hpp: one mesh's triangles in an Intel Embree scene, the Picker's
// acceleration structure. Who may include: pick (and its tests); Embree's own types stay in the .cpp. Chosen
// over our own MeshBvh (geometry/mesh_bvh.hpp) because tests/bench/pick_bench measured Embree several times
// faster both to build and to query on the same scene and rays; MeshBvh stays as the reference the tests
// check hits against.
//
// Same answers as MeshBvh::raycast: the nearest hit with t in [tMin, tMax] on either side of a
// triangle, its triangle number (quads' triangles, then caps), barycentrics, position and outward face
// normal (counter-clockwise side). Triangles with an index out of range or a non-finite vertex are left
// out before Embree sees them; zero-area ones are never hit. Ties between triangles at the same t may
// resolve differently from MeshBvh.
#pragma once

#include <sketchform/geometry/mesh.hpp>
#include <sketchform/geometry/mesh_bvh.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace sf::detail {

class EmbreeMesh {
public:
    EmbreeMesh() = default;
    explicit EmbreeMesh(const Mesh& mesh);
    ~EmbreeMesh();
    EmbreeMesh(EmbreeMesh&& other) noexcept;
    EmbreeMesh& operator=(EmbreeMesh&& other) noexcept;
    EmbreeMesh(const EmbreeMesh&) = delete;
    EmbreeMesh& operator=(const EmbreeMesh&) = delete;

    [[nodiscard]] std::optional<MeshHit> raycast(const Ray& ray, float tMin = 0.0f,
                                                 float tMax = std::numeric_limits<float>::infinity()) const;
    [[nodiscard]] Bounds bounds() const { return bounds_; }
    [[nodiscard]] std::size_t triangleCount() const { return triangles_.size() / 3; }

private:
    void* scene_ = nullptr;             // RTCScene, kept out of this header
    std::vector<glm::vec3> positions_;  // one vec3 of padding at the end: Embree reads 16 bytes at a time
    std::vector<std::uint32_t> triangles_;
    std::vector<std::uint32_t> numbers_;  // the mesh's triangle number of each stored triangle
    Bounds bounds_;
};

}  // namespace sf::detail
