// sketchform/render/ring_expander.hpp: the per-vertex pass of generate/rings (expandRings) as a Vulkan
// compute shader (shaders/expand_rings.comp). Only the RingSet (ring frames and section points) goes to
// the GPU; positions, normals and UVs of every vertex are written there.
//
// Who may include: render, editor, cli and their tests. Vulkan-free (see context.hpp).
//
// Output: the positions and normals streams of a mesh buffer laid out as SceneRenderer's
// (engine/src/render/mesh_layout.hpp: positions | normals | indices, tightly packed vec3 streams), and
// the UVs ((u, v) pairs) in a buffer of their own, since the renderer's mesh buffer has none.
//
// Same results as expandRings (the CPU reference): positions bit-identical (the shader keeps rings.cpp's
// operation order and forbids fused multiply-adds), normals within the rounding of one square root and
// one division (well under 1e-4 radians), UVs within 2.5 ulp of j / pointsPerRing. Collapsed rings, the
// grid's ends, flipWinding and the coaxialCircles fast case are handled as rings.cpp handles them.
// Topology and cap triangles are not the GPU's: they are the CPU's shared topology, as before.
//
// Limits: a ring set is refused by check() (and expand*) with a message naming the limit when it has
// fewer than 2 rings or 3 points a ring, a section index beyond its table, or a stream larger than the
// device's maxStorageBufferRange (or RingExpanderInfo::maxStorageRange) or maxBufferSize. create() fails
// when the device cannot run the shader at all (its queue has no compute, or a workgroup of
// kWorkgroupSize invocations exceeds maxComputeWorkGroupSize or maxComputeWorkGroupInvocations).
//
// Threads: one thread at a time, like the Context. Lifetime: destroy before its Context.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/generate/rings.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/render/context.hpp>

#include <cstdint>
#include <memory>
#include <optional>

namespace sf {

struct RingExpanderInfo {
    // Time each dispatch with timestamp queries, where the queue supports them (timestampValidBits > 0).
    bool timestamps = true;
    // The largest storage-buffer range used, in bytes; 0 or above the device's maxStorageBufferRange: that
    // limit. Lower it to see how a smaller device refuses a ring set.
    std::uint64_t maxStorageRange = 0;
};

// What one expansion did.
struct RingExpansionStats {
    std::uint32_t vertices = 0;
    std::uint64_t bytesUploaded = 0;        // ring frames and section points: all that crossed to the GPU
    std::uint32_t workgroups = 0;           // of kWorkgroupSize invocations
    std::optional<double> gpuMilliseconds;  // the dispatch, from timestamps; empty when not measured
};

class RingExpander {
public:
    static constexpr std::uint32_t kWorkgroupSize = 64;  // expand_rings.comp local_size_x

    [[nodiscard]] static Result<RingExpander> create(Context& context, const RingExpanderInfo& info = {});

    // Whether the device can run the GPU vertex pass at all (what create() checks before it builds
    // anything): compute on the graphics queue, maintenance4, workgroups of kWorkgroupSize, push
    // constants, five storage buffers, a storage-buffer offset alignment the mesh layout meets. The
    // error says which is missing.
    [[nodiscard]] static Result<void> supports(Context& context);

    RingExpander(RingExpander&&) noexcept;
    RingExpander& operator=(RingExpander&&) noexcept;
    ~RingExpander();

    // Whether this device can expand `set` (see Limits above). Cost: O(rings).
    [[nodiscard]] Result<void> check(const RingSet& set) const;

    // Expands `set` on the GPU into a mesh buffer and a UV buffer (see Output above), waits for the GPU
    // and reads the three streams back into out.positions, out.normals and out.uvs (resized to
    // rings x pointsPerRing; out.topology and out.capTriangles are left as they are). For tests and for
    // callers that need CPU vertices made by the GPU path. Fails as check() does, or on a Vulkan error,
    // leaving `out` unchanged. Precondition: no frame is being recorded on the Context.
    [[nodiscard]] Result<RingExpansionStats> expandAndRead(const RingSet& set, Mesh& out);

    // The device's limit that check() applies to each stream, after RingExpanderInfo::maxStorageRange.
    [[nodiscard]] std::uint64_t storageRange() const;

    struct Impl;
    [[nodiscard]] Impl& impl() { return *impl_; }  // the renderer's side (engine/src/render)

private:
    explicit RingExpander(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf
