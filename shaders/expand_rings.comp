#version 450
// shaders/expand_rings.comp: the per-vertex pass of engine/src/generate/rings.cpp (expandRings) on the
// GPU. One invocation per vertex (i, j) = (ring, point), in a grid-stride loop so a ring set of any size
// runs with at most maxComputeWorkGroupCount[0] groups. Every invocation recomputes the four neighbour
// positions its central-difference normal needs instead of reading them back from the positions it
// writes: five points are a few dozen multiplies, and a second dispatch with a barrier between costs
// more than that on every device.
//
// The arithmetic follows rings.cpp operation by operation and is `precise` (no fused multiply-adds), so
// positions are bit-identical to the CPU's (which does not contract either) and normals differ only by
// the rounding of sqrt and the division. The C++ twins of the blocks are in
// engine/src/render/ring_expander.cpp (static_asserts on their sizes) and RingFrame in
// sketchform/generate/rings.hpp.

layout(local_size_x = 64) in;  // C++: kExpandWorkgroupSize

// C++: sf::RingFrame (64 bytes, std430: each vec3 packs with the scalar after it).
struct RingFrame {
    vec3 centre;
    float u;
    vec3 axisA;
    float sectionBlend;
    vec3 axisB;
    uint sectionA;
    vec3 tangent;
    uint sectionB;
};

layout(set = 0, binding = 0, std430) readonly buffer Rings { RingFrame rings[]; };
// SectionTable::points: shape k, point j at k * pointsPerRing + j.
layout(set = 0, binding = 1, std430) readonly buffer Sections { vec2 sectionPoints[]; };
// Tightly packed xyz triples, the renderer's vertex streams (scene_renderer.cpp, "GPU mesh layout").
layout(set = 0, binding = 2, std430) writeonly buffer Positions { float positions[]; };
layout(set = 0, binding = 3, std430) writeonly buffer Normals { float normals[]; };
layout(set = 0, binding = 4, std430) writeonly buffer Uvs { vec2 uvs[]; };

// C++: sf::render::ExpandConstants (32 bytes).
layout(push_constant, std430) uniform Params {
    uint ringCount;      // >= 2
    uint pointsPerRing;  // >= 3
    uint flags;          // kFlipWinding | kCoaxialCircles | kWriteUvs | kPoleStart | kPoleEnd | kWrap
    float sinStep;       // sin(2 pi / pointsPerRing) in float, computed as rings.cpp does
    uint vertexCount;    // ringCount * pointsPerRing
    uint pad0;
    uint pad1;
    uint pad2;
} params;

const uint kFlipWinding = 1u;
const uint kCoaxialCircles = 2u;
const uint kWriteUvs = 4u;
const uint kPoleStart = 8u;  // RingSet::poleStart: only the UVs differ, the normals follow from the rings
const uint kPoleEnd = 16u;
const uint kWrap = 32u;  // RingSet::wrap (with >= 3 rings): differences across rings wrap round
// rings.cpp kCollapsedNormal2: below this squared length a cross product is rounding noise.
const float kCollapsedNormal2 = 1e-24;

// rings.cpp ringPositions / ringPositionsCoaxial: centre + axisA * s.x + axisB * s.y, s blended between
// the ring's two sections (the coaxial case reads section 0, the circle, with no blend).
vec3 ringPoint(uint i, uint j) {
    const uint n = params.pointsPerRing;
    const vec3 c = rings[i].centre;
    const vec3 a = rings[i].axisA;
    const vec3 b = rings[i].axisB;
    precise float sx;
    precise float sy;
    if ((params.flags & kCoaxialCircles) != 0u) {
        sx = sectionPoints[j].x;
        sy = sectionPoints[j].y;
    } else {
        const vec2 sa = sectionPoints[rings[i].sectionA * n + j];
        const vec2 sb = sectionPoints[rings[i].sectionB * n + j];
        const float t = rings[i].sectionBlend;
        sx = sa.x + (sb.x - sa.x) * t;
        sy = sa.y + (sb.y - sa.y) * t;
    }
    precise vec3 p;
    p.x = c.x + a.x * sx + b.x * sy;
    p.y = c.y + a.y * sx + b.y * sy;
    p.z = c.z + a.z * sx + b.z * sy;
    return p;
}

// rings.cpp collapsedNormal: back along the advance direction at the first ring, forward elsewhere
// (and at the first ring of a wrapped set, which is also its last).
vec3 collapsedNormal(uint i) {
    const vec3 t = rings[i].tangent;
    return i == 0u && (params.flags & kWrap) == 0u ? -t : t;
}

// rings.cpp previousRing / nextRing: the neighbours across rings, the ends clamped to the ring itself
// or, for a wrapped set, wrapped past the repeated last ring.
uint previousRing(uint i) {
    if (i != 0u) return i - 1u;
    return (params.flags & kWrap) != 0u ? params.ringCount - 2u : 0u;
}

uint nextRing(uint i) {
    if (i + 1u < params.ringCount) return i + 1u;
    return (params.flags & kWrap) != 0u ? 1u : params.ringCount - 1u;
}

// rings.cpp ringNormals: (next ring - previous ring) x (point j+1 - point j-1), normalised as
// c / sqrt(|c|^2 + 1e-36).
vec3 generalNormal(uint i, uint j, float sign) {
    const uint n = params.pointsPerRing;
    const uint prev = previousRing(i);
    const uint next = nextRing(i);
    const uint jPrev = j == 0u ? n - 1u : j - 1u;
    const uint jNext = j + 1u == n ? 0u : j + 1u;
    const vec3 pn = ringPoint(next, j);
    const vec3 pp = ringPoint(prev, j);
    const vec3 hn = ringPoint(i, jNext);
    const vec3 hp = ringPoint(i, jPrev);
    precise vec3 di;
    di.x = pn.x - pp.x;
    di.y = pn.y - pp.y;
    di.z = pn.z - pp.z;
    precise vec3 dj;
    dj.x = hn.x - hp.x;
    dj.y = hn.y - hp.y;
    dj.z = hn.z - hp.z;
    precise vec3 c;
    c.x = (di.y * dj.z - di.z * dj.y) * sign;
    c.y = (di.z * dj.x - di.x * dj.z) * sign;
    c.z = (di.x * dj.y - di.y * dj.x) * sign;
    precise float len2 = c.x * c.x + c.y * c.y + c.z * c.z;
    if (len2 <= kCollapsedNormal2) return collapsedNormal(i);
    return c * (1.0 / sqrt(len2 + 1e-36));
}

// rings.cpp ringNormalsCoaxialRing: with positions (x, r cos, r sin) the cross product is
// 2 r sin(2 pi / n) (dr, -dx cos, -dx sin), so the normal is (a, b cos, b sin) with one length per ring.
vec3 coaxialNormal(uint i, uint j, float sign) {
    const uint prev = previousRing(i);
    const uint next = nextRing(i);
    precise float dx = rings[next].centre.x - rings[prev].centre.x;
    precise float dr = rings[next].axisA.y - rings[prev].axisA.y;
    precise float length2 = dx * dx + dr * dr;
    precise float around = 2.0 * rings[i].axisA.y * params.sinStep;
    precise float collapse = around * around * length2;
    if (collapse <= kCollapsedNormal2) return collapsedNormal(i);
    const float inv = sign / sqrt(length2);
    precise float a = dr * inv;
    precise float b = -dx * inv;
    const vec2 circle = sectionPoints[j];
    precise vec3 nrm;
    nrm.x = a;
    nrm.y = b * circle.x;
    nrm.z = b * circle.y;
    return nrm;
}

void main() {
    const uint n = params.pointsPerRing;
    const float sign = (params.flags & kFlipWinding) != 0u ? -1.0 : 1.0;
    const bool coaxial = (params.flags & kCoaxialCircles) != 0u;
    const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint v = gl_GlobalInvocationID.x; v < params.vertexCount; v += stride) {
        const uint i = v / n;
        const uint j = v - i * n;
        const vec3 p = ringPoint(i, j);
        const vec3 nrm = coaxial ? coaxialNormal(i, j, sign) : generalNormal(i, j, sign);
        positions[3u * v] = p.x;
        positions[3u * v + 1u] = p.y;
        positions[3u * v + 2u] = p.z;
        normals[3u * v] = nrm.x;
        normals[3u * v + 1u] = nrm.y;
        normals[3u * v + 2u] = nrm.z;
        // rings.cpp ringUvs: (u, j / n), and (u, (j + 0.5) / n) on a pole ring. The renderer draws no
        // UVs and binds a stand-in buffer here.
        if ((params.flags & kWriteUvs) != 0u) {
            const bool pole = (i == 0u && (params.flags & kPoleStart) != 0u) ||
                              (i + 1u == params.ringCount && (params.flags & kPoleEnd) != 0u);
            uvs[v] = vec2(rings[i].u, (float(j) + (pole ? 0.5 : 0.0)) / float(n));
        }
    }
}
