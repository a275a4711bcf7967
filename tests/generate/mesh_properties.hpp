// Shared mesh property checks (STYLE.md: libigl-style checks over many inputs rather than exact
// numbers). Every generator's output, and every scene in assets/, must pass them.
#pragma once

#include <sketchform/geometry/mesh.hpp>

#include <gtest/gtest.h>

namespace sf::test {

struct MeshExpectations {
    std::size_t rings = 0;  // 0: do not check counts
    std::size_t pointsPerRing = 0;
    bool capStart = false;
    bool capEnd = false;
};

// Counts equal rings x points-per-ring (+ caps); indices in range; no NaN; unit normals; every directed
// edge used once (consistent winding); closed (every edge shared by exactly two faces) and positive
// signed volume when both ends are capped; vertex normals on the side the faces wind towards.
::testing::AssertionResult checkMeshProperties(const Mesh& mesh, const MeshExpectations& expect = {});

// Signed volume of the closed surface (quads + caps, as triangles). Meaningful only for closed meshes.
double signedVolume(const Mesh& mesh);

}  // namespace sf::test
