// engine/src/render/ring_expander_impl.hpp: the inside of RingExpander (render/ring_expander.hpp), for the
// scene renderer, which records the GPU vertex pass into its own frames (scene_renderer.cpp). Private to
// engine/src/render.
//
// Per frame: prepareFrame() writes every job's rings and sections into the frame slot's upload buffer
// and makes its descriptor sets; recordFrame() records the dispatches between two timestamps. Barriers
// are the caller's: it orders the dispatches after earlier reads of the streams and before its draws,
// together with its own copies.
#pragma once

#include <sketchform/render/ring_expander.hpp>

#include "mesh_layout.hpp"
#include "vk_context.hpp"

#include <array>
#include <span>
#include <vector>

namespace sf {
namespace render {

using UniqueQueryPool = Unique<VkQueryPool, vkDestroyQueryPool>;

struct ExpandLayout;  // ring_expander.cpp

// One component's expansion in a frame: its rings into the position and normal streams of `mesh`, a
// buffer laid out as `layout` (mesh_layout.hpp) with storage-buffer usage.
struct ExpandJob {
    const RingSet* set = nullptr;
    VkBuffer mesh = VK_NULL_HANDLE;
    MeshLayout layout;
};

}  // namespace render

struct RingExpander::Impl {
    explicit Impl(Context::Impl& c) : context(&c) { ++context->liveChildren; }
    ~Impl() {
        // Members hold handles whose destruction is deferred on the context; they queue before it dies.
        --context->liveChildren;
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    Context::Impl* context;
    RingExpanderInfo options;
    VkDeviceSize storageRange = 0;
    VkDeviceSize maxBufferSize = 0;
    VkDeviceSize offsetAlignment = render::kSectionAlignment;
    std::uint32_t maxGroups = 0;
    double timestampPeriodNs = 0;  // 0: no timestamps
    std::uint64_t timestampMask = 0;

    render::UniqueDescriptorSetLayout setLayout;
    render::UniquePipelineLayout pipelineLayout;
    render::UniquePipeline pipeline;
    render::UniqueDescriptorPool descriptorPool;
    render::UniqueQueryPool queries;
    // expandAndRead's buffers, kept between calls and grown as needed.
    render::Buffer upload;    // rings | sections, host-written
    render::Buffer mesh;      // positions | normals
    render::Buffer uvs;       // (u, v) pairs
    render::Buffer readback;  // positions | normals | uvs, tightly packed

    // The scene renderer's dispatches, one set of these per frame slot.
    struct Frame {
        render::Buffer upload;  // every job's rings | sections, host-written, grown as needed
        render::UniqueDescriptorPool pool;
        std::uint32_t poolSets = 0;  // the pool's capacity, in sets
        std::vector<VkDescriptorSet> sets;
        bool timed = false;        // frameQueries 2 slot and 2 slot + 1 hold this slot's last batch, unread
        std::uint64_t serial = 0;  // the frame that batch belongs to
    };
    std::array<Frame, render::kFramesInFlight> frames;
    render::UniqueQueryPool frameQueries;  // two per frame slot
    render::Buffer noUvs;                  // binding 4 of the frame dispatches, which write no UVs
                                           // (a slice each)
    std::vector<double> dispatchTimes;     // GPU milliseconds of completed batches, not yet taken

    Result<void> init();
    Result<void> check(const RingSet& set) const;
    // Records the dispatch that expands `set` (already in `upload`, laid out as `l`) into the streams.
    void record(VkCommandBuffer cmd, VkDescriptorSet descriptors, const RingSet& set,
                const render::ExpandLayout& l, VkBuffer meshBuffer, VkBuffer uvBuffer,
                std::uint32_t groups) const;

    // Uploads the jobs' ring data into slot's buffer and writes their descriptor sets; returns the bytes
    // written. Precondition: the slot's previous frame has finished (Context::beginFrame gave the slot),
    // and every job's set passed check().
    Result<VkDeviceSize> prepareFrame(std::uint32_t slot, std::span<const render::ExpandJob> jobs);
    // Records the jobs' dispatches, timed when the queue has timestamps. No barriers (see above).
    void recordFrame(VkCommandBuffer cmd, std::uint32_t slot, std::span<const render::ExpandJob> jobs);
    // Moves the time of every unread batch of a finished frame (serial <= Context's completed) into
    // dispatchTimes, oldest first. Asks the driver only about finished frames, so it never waits (a
    // query of a frame in flight may block until the queue drains, as lavapipe's does).
    void collectTimes();
};

}  // namespace sf
