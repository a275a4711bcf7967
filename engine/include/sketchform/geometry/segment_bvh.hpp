// sketchform/geometry/segment_bvh.hpp: ray queries against a polyline, for the side-view sweep.
//
// A bounding volume hierarchy over the polyline's segments (axis-aligned boxes, median split on the
// longer axis, at most 4 segments a leaf). Building costs O(n log n); a ray query visits O(log n) nodes
// for rays that cross the curve a bounded number of times, so a sweep of R rings against a curve of n
// segments costs about R log n instead of R n.
#pragma once

#include <sketchform/geometry/polyline.hpp>

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace sf {

struct RayHit {
    float distance = 0;         // along the (unit) ray direction, >= 0
    glm::vec2 point{0};         // origin + distance * direction
    std::uint32_t segment = 0;  // index of the segment hit (segment i joins points i and i+1, wrapping)
};

class SegmentBvh {
public:
    SegmentBvh() = default;
    // Copies the polyline's segments (the line need not outlive the BVH). Zero-length segments are
    // skipped. Any number of points is fine; fewer than 2 gives a BVH that nothing hits.
    explicit SegmentBvh(const Polyline& line);

    // Nearest intersection with distance in [0, maxDistance] of the ray origin + s * direction.
    // `direction` must be unit length. Rays that run along a segment (parallel and touching) do not hit it.
    [[nodiscard]] std::optional<RayHit> raycast(glm::vec2 origin, glm::vec2 direction,
                                                float maxDistance = 3.0e38f) const;

    // Both nearest hits of the line origin + s * direction at once: `forward` for s >= 0 (as raycast
    // would give) and `backward` for s <= 0 (distance measured along -direction). One traversal serves
    // both, which is what the sweep asks at every sample; a box is skipped once it lies beyond both
    // current bests.
    struct LineHits {
        std::optional<RayHit> forward;
        std::optional<RayHit> backward;
    };
    [[nodiscard]] LineHits linecast(glm::vec2 origin, glm::vec2 direction) const;

    // Reference answer by testing every segment, O(n): for tests and benchmarks.
    [[nodiscard]] std::optional<RayHit> raycastBruteForce(glm::vec2 origin, glm::vec2 direction,
                                                          float maxDistance = 3.0e38f) const;

    [[nodiscard]] std::size_t segmentCount() const { return segments_.size(); }
    [[nodiscard]] std::size_t nodeCount() const { return nodes_.size(); }

private:
    struct Segment {
        glm::vec2 a, b;
        std::uint32_t index;
    };
    struct Node {
        glm::vec2 lo, hi;
        std::uint32_t first;  // leaf: first segment; inner: index of the left child (right = first + 1)
        std::uint32_t count;  // leaf: segment count (> 0); inner: 0
    };
    void build(std::uint32_t node, std::uint32_t first, std::uint32_t count);

    std::vector<Segment> segments_;
    std::vector<Node> nodes_;
};

}  // namespace sf
