// sketchform/generate/topology.hpp: the faces of a ring mesh, which depend only on the ring count,
// points per ring, winding and caps.
//
// Faces are built once per distinct key and shared (immutable, by shared_ptr) by every mesh of that
// shape: regenerating an animated component each frame rewrites positions and normals but not its
// indices. The cache holds the most recently used shapes (a small LRU); it is thread-safe.
#pragma once

#include <sketchform/geometry/mesh.hpp>

#include <cstdint>
#include <memory>

namespace sf {

struct TopologyKey {
    std::uint32_t rings = 0;
    std::uint32_t pointsPerRing = 0;
    bool flipWinding = false;
    bool capStart = false;
    bool capEnd = false;
    bool poleStart = false;  // see MeshTopology: a pole end has a fan and no cap
    bool poleEnd = false;
    bool wrap = false;
    bool operator==(const TopologyKey&) const = default;
};

// Builds the faces without caching. Preconditions: rings >= 2, pointsPerRing >= 3; a pole end is not
// capped, a wrapped topology has neither poles nor caps, and two poles need rings >= 3.
[[nodiscard]] std::shared_ptr<const MeshTopology> buildTopology(const TopologyKey& key);

// Returns the shared faces for `key`, building them on first use.
[[nodiscard]] std::shared_ptr<const MeshTopology> sharedTopology(const TopologyKey& key);

}  // namespace sf
