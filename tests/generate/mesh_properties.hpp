// Shared mesh property checks (STYLE.md: libigl-style checks over many inputs rather than exact
// numbers). Every generator's output, and every scene in assets/, must pass them.
#pragma once

#include <sketchform/geometry/mesh.hpp>

#include <gtest/gtest.h>

namespace sf::test {

struct MeshExpectations {
    std::size_t rings = 0;  // 0: do not check counts or caps
    std::size_t pointsPerRing = 0;
    bool capStart = false;  // asked for; an end that is a pole has no cap whatever was asked
    bool capEnd = false;
};

// The mesh as a ring grid: counts equal rings x points-per-ring (+ fans at poles, + caps); indices in
// range; no NaN; unit normals; UVs in 0..1; a pole ring's points all at one position with the axis
// normal, and no other end ring collapsed to a point (an unwelded pole); vertex normals on the side the
// faces wind towards; positive signed volume when closed. Then checkSurface.
::testing::AssertionResult checkMeshProperties(const Mesh& mesh, const MeshExpectations& expect = {});

// The surface the faces make, read through MeshTopology::weld: every directed edge used once
// (consistent winding), no edge of three or more faces, no two of its vertices within 1e-6 of the
// mesh's extent of each other, no face of (near) zero area, and either closed (no boundary edge) when
// both ends are capped or poles or the profile is closed, or exactly one boundary loop per open end.
::testing::AssertionResult checkSurface(const Mesh& mesh);

// Signed volume of the closed surface (quads + fans + caps, as triangles). Meaningful only for closed
// meshes.
double signedVolume(const Mesh& mesh);

// Whether the topology is a closed surface: both ends capped or poles, or a closed profile.
bool closedSurface(const MeshTopology& t);

}  // namespace sf::test
