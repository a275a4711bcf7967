// The GPU vertex pass (render/ring_expander.hpp): one compute dispatch per RingSet.
//
// Why one dispatch and not two (positions, then normals from them): each invocation recomputes the four
// neighbour points its normal needs from the rings, which costs a few dozen multiplies but saves a
// barrier and a second pass over the output; the recomputed points are bit-identical to the written
// ones because the shader's arithmetic is `precise`.
//
// Synchronisation (barriers.hpp): ring data is written by the host into coherent memory before the
// submit (the submit orders host writes). Before the dispatch, earlier reads of the output streams (vertex
// input by draws, copies) must be done: an execution dependency, since reads leave nothing to make
// available, and the rewrite after an earlier dispatch's writes is ordered through those reads. After
// it, the written streams are made visible to vertex input and to copies.
#include <sketchform/render/ring_expander.hpp>

#include <sketchform/generate/params.hpp>

#include <embedded.hpp>

#include "barriers.hpp"
#include "mesh_layout.hpp"
#include "ring_expander_impl.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace sf {
namespace render {

// layout(push_constant, std430) uniform Params {
//     uint ringCount; uint pointsPerRing; uint flags; float sinStep;
//     uint vertexCount; uint pad0; uint pad1; uint pad2;
// } params;
struct ExpandConstants {
    std::uint32_t ringCount = 0;
    std::uint32_t pointsPerRing = 0;
    std::uint32_t flags = 0;
    float sinStep = 0;
    std::uint32_t vertexCount = 0;
    std::uint32_t pad[3]{};
};
static_assert(sizeof(ExpandConstants) == 32);
inline constexpr std::uint32_t kFlipWinding = 1;
inline constexpr std::uint32_t kCoaxialCircles = 2;
inline constexpr std::uint32_t kWriteUvs = 4;  // the renderer draws no UVs: its dispatches leave them out
inline constexpr std::uint32_t kPoleStart = 8;
inline constexpr std::uint32_t kPoleEnd = 16;
inline constexpr std::uint32_t kWrap = 32;

// RingFrame is read as the std430 struct beside its declaration (generate/rings.hpp).
static_assert(offsetof(RingFrame, u) == 12 && offsetof(RingFrame, axisA) == 16 &&
              offsetof(RingFrame, sectionBlend) == 28 && offsetof(RingFrame, axisB) == 32 &&
              offsetof(RingFrame, sectionA) == 44 && offsetof(RingFrame, tangent) == 48 &&
              offsetof(RingFrame, sectionB) == 60);
static_assert(sizeof(glm::vec2) == 8 && sizeof(glm::vec3) == 12);
// Every ring set a generator makes fits every device: the generators' vertex budget keeps a stream
// within the smallest maxStorageBufferRange Vulkan allows (2^27 bytes), so check() refuses only hand-made
// sets, or devices below the spec's minimum.
static_assert(kMaxVerticesPerComponent * 12 <= (std::size_t{1} << 27));

constexpr std::uint32_t kBindings = 5;  // rings, sections, positions, normals, uvs

// Where one expansion's data sits.
struct ExpandLayout {
    std::uint32_t vertices = 0;
    VkDeviceSize ringBytes = 0;
    VkDeviceSize sectionsOffset = 0;  // in the upload buffer, after the rings
    VkDeviceSize sectionBytes = 0;
    VkDeviceSize uploadSize = 0;
    render::MeshLayout mesh;  // positions | normals (no indices: the topology's are the renderer's)
    VkDeviceSize uvBytes = 0;
};

ExpandLayout layoutFor(const RingSet& set, VkDeviceSize offsetAlignment) {
    ExpandLayout l;
    l.vertices = static_cast<std::uint32_t>(set.rings.size() * set.sections.pointsPerRing);
    l.ringBytes = set.rings.size() * sizeof(RingFrame);
    l.sectionsOffset = render::alignUp(l.ringBytes, offsetAlignment);
    l.sectionBytes = set.sections.points.size() * sizeof(glm::vec2);
    l.uploadSize = l.sectionsOffset + l.sectionBytes;
    l.mesh = render::meshLayout(l.vertices, 0);
    l.uvBytes = VkDeviceSize{l.vertices} * sizeof(glm::vec2);
    return l;
}

ExpandConstants constantsFor(const RingSet& set, std::uint32_t vertices, bool writeUvs) {
    ExpandConstants constants;
    constants.ringCount = static_cast<std::uint32_t>(set.rings.size());
    constants.pointsPerRing = set.sections.pointsPerRing;
    constants.flags = (set.flipWinding ? kFlipWinding : 0u) | (set.coaxialCircles ? kCoaxialCircles : 0u) |
                      (writeUvs ? kWriteUvs : 0u) | (set.poleStart ? kPoleStart : 0u) |
                      (set.poleEnd ? kPoleEnd : 0u) | (set.wrap && set.rings.size() >= 3 ? kWrap : 0u);
    // Exactly rings.cpp's expression, so the coaxial collapse test sees the same number.
    constants.sinStep = std::sin(2.0f * glm::pi<float>() / static_cast<float>(set.sections.pointsPerRing));
    constants.vertexCount = vertices;
    return constants;
}

}  // namespace render

using render::kBindings;
using render::vkFail;

namespace {

// What the GPU vertex pass needs of a device, checked before anything is created.
Result<void> deviceSupport(Context::Impl& context) {
    const VkPhysicalDeviceLimits& limits = context.properties.limits;
    const std::string& name = context.info.name;
    std::uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context.physical, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(context.physical, &familyCount, families.data());
    if (context.queueFamily >= families.size() ||
        !(families[context.queueFamily].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
        return fail("the GPU vertex pass needs compute on the graphics queue, which device \"", name,
                    "\" does not offer");
    }
    if (!context.maintenance4) {
        return fail("the GPU vertex pass needs the maintenance4 feature (its shader's workgroup size is a ",
                    "LocalSizeId), which device \"", name, "\" does not offer");
    }
    if (limits.maxComputeWorkGroupSize[0] < RingExpander::kWorkgroupSize ||
        limits.maxComputeWorkGroupInvocations < RingExpander::kWorkgroupSize) {
        return fail("the GPU vertex pass needs compute workgroups of ", RingExpander::kWorkgroupSize,
                    " invocations; device \"", name, "\" allows ", limits.maxComputeWorkGroupSize[0],
                    " in x and ", limits.maxComputeWorkGroupInvocations, " in all");
    }
    if (limits.maxPushConstantsSize < sizeof(render::ExpandConstants)) {
        return fail("device \"", name, "\" has only ", limits.maxPushConstantsSize,
                    " bytes of push constants");
    }
    // The renderer binds a mesh buffer's normal stream at its section offset (mesh_layout.hpp).
    if (limits.minStorageBufferOffsetAlignment > render::kSectionAlignment) {
        return fail("device \"", name, "\" aligns storage buffers to ",
                    limits.minStorageBufferOffsetAlignment, " bytes, more than the ",
                    render::kSectionAlignment, " the mesh buffers are laid out for");
    }
    if (limits.maxBoundDescriptorSets < 1 || limits.maxPerStageDescriptorStorageBuffers < kBindings) {
        return fail("the GPU vertex pass needs ", kBindings, " storage buffers in one shader; device \"",
                    name, "\" allows ", limits.maxPerStageDescriptorStorageBuffers);
    }
    return {};
}

}  // namespace

Result<void> RingExpander::Impl::init() {
    VkDevice device = context->device;
    const VkPhysicalDeviceLimits& limits = context->properties.limits;
    if (Result<void> ok = deviceSupport(*context); !ok) return ok.error();
    std::uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context->physical, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(context->physical, &familyCount, families.data());
    const VkQueueFamilyProperties& family = families.at(context->queueFamily);
    maxGroups = limits.maxComputeWorkGroupCount[0];
    offsetAlignment = std::max<VkDeviceSize>(limits.minStorageBufferOffsetAlignment, 1);
    storageRange = limits.maxStorageBufferRange;
    if (options.maxStorageRange != 0)
        storageRange = std::min<VkDeviceSize>(storageRange, options.maxStorageRange);

    VkPhysicalDeviceVulkan13Properties props13{};
    props13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES;
    VkPhysicalDeviceProperties2 props{};
    props.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    props.pNext = &props13;
    vkGetPhysicalDeviceProperties2(context->physical, &props);
    maxBufferSize = props13.maxBufferSize;

    if (options.timestamps && family.timestampValidBits > 0 && limits.timestampPeriod > 0.0f) {
        timestampPeriodNs = limits.timestampPeriod;
        timestampMask = family.timestampValidBits >= 64 ? ~std::uint64_t{0}
                                                        : (std::uint64_t{1} << family.timestampValidBits) - 1;
        VkQueryPoolCreateInfo queryInfo{};
        queryInfo.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
        queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
        queryInfo.queryCount = 2;
        VkQueryPool pool = VK_NULL_HANDLE;
        VkResult r = vkCreateQueryPool(device, &queryInfo, nullptr, &pool);
        if (r != VK_SUCCESS) return vkFail("vkCreateQueryPool", r);
        queries = render::UniqueQueryPool(*context, pool);
        queryInfo.queryCount = 2 * render::kFramesInFlight;
        r = vkCreateQueryPool(device, &queryInfo, nullptr, &pool);
        if (r != VK_SUCCESS) return vkFail("vkCreateQueryPool", r);
        frameQueries = render::UniqueQueryPool(*context, pool);
    }

    VkDescriptorSetLayoutBinding bindings[kBindings]{};
    for (std::uint32_t b = 0; b < kBindings; ++b) {
        bindings[b].binding = b;
        bindings[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[b].descriptorCount = 1;
        bindings[b].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo setInfo{};
    setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    setInfo.bindingCount = kBindings;
    setInfo.pBindings = bindings;
    VkDescriptorSetLayout set = VK_NULL_HANDLE;
    VkResult r = vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &set);
    if (r != VK_SUCCESS) return vkFail("vkCreateDescriptorSetLayout", r);
    setLayout = render::UniqueDescriptorSetLayout(*context, set);

    VkPushConstantRange push{};
    push.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    push.size = sizeof(render::ExpandConstants);
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &set;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    r = vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout);
    if (r != VK_SUCCESS) return vkFail("vkCreatePipelineLayout", r);
    pipelineLayout = render::UniquePipelineLayout(*context, layout);

    // One set: expandAndRead waits for the GPU, so the set is free again at the next call (the pool is
    // reset there). The renderer's per-frame dispatches have a pool per frame slot (prepareFrame).
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kBindings};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    r = vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool);
    if (r != VK_SUCCESS) return vkFail("vkCreateDescriptorPool", r);
    descriptorPool = render::UniqueDescriptorPool(*context, pool);

    // The module is only needed until the pipeline exists.
    Result<render::UniqueShaderModule> moduleOwner =
        render::createShaderModule(*context, shaders::expandRingsComp());
    if (!moduleOwner) return moduleOwner.error();
    const VkShaderModule module = moduleOwner->get();

    VkComputePipelineCreateInfo pipelineInfo{};
    pipelineInfo.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    pipelineInfo.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.layout = layout;
    VkPipeline created = VK_NULL_HANDLE;
    r = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &created);
    if (r != VK_SUCCESS) return vkFail("vkCreateComputePipelines (expand_rings.comp)", r);
    pipeline = render::UniquePipeline(*context, created);
    return {};
}

Result<void> RingExpander::Impl::check(const RingSet& set) const {
    const std::uint32_t n = set.sections.pointsPerRing;
    if (set.rings.size() < 2)
        return fail("GPU vertex pass: a ring set needs at least 2 rings, this has ", set.rings.size());
    if (n < 3) return fail("GPU vertex pass: rings need at least 3 points, these have ", n);
    const std::uint32_t shapes = set.sections.count();
    if (shapes == 0 || set.sections.points.size() != std::size_t{shapes} * n) {
        return fail("GPU vertex pass: the section table holds ", set.sections.points.size(),
                    " points, not a whole number of ", n, "-point shapes");
    }
    // The shader reads the table without bounds checks (no robustness feature is asked for).
    for (std::size_t i = 0; i < set.rings.size(); ++i) {
        const RingFrame& r = set.rings[i];
        if (r.sectionA >= shapes || r.sectionB >= shapes) {
            return fail("GPU vertex pass: ring ", i, " names section ", std::max(r.sectionA, r.sectionB),
                        " of a table of ", shapes);
        }
    }
    const std::uint64_t vertices = std::uint64_t{set.rings.size()} * n;
    const std::string& device = context->info.name;
    // Stream indices are 3 * vertex in 32 bits in the shader.
    if (vertices > 0xFFFFFFFFull / 3) {
        return fail("GPU vertex pass: the ring set makes ", vertices,
                    " vertices, more than a shader's 32-bit ", "indices reach");
    }
    const std::uint64_t streamBytes = vertices * 12;
    auto tooLarge = [&](const char* what, std::uint64_t bytes) {
        return fail("GPU vertex pass: the ring set's ", what, " (", vertices, " vertices, ", bytes,
                    " bytes) exceed the largest storage buffer range of device \"", device, "\" (",
                    storageRange, " bytes)");
    };
    if (streamBytes > storageRange) return tooLarge("positions", streamBytes);
    if (set.rings.size() * sizeof(RingFrame) > storageRange) {
        return tooLarge("ring frames", set.rings.size() * sizeof(RingFrame));
    }
    if (set.sections.points.size() * sizeof(glm::vec2) > storageRange) {
        return tooLarge("section points", set.sections.points.size() * sizeof(glm::vec2));
    }
    const render::MeshLayout meshSpan = render::meshLayout(static_cast<std::uint32_t>(vertices), 0);
    if (maxBufferSize != 0 && meshSpan.size > maxBufferSize) {
        return fail("GPU vertex pass: the ring set's mesh buffer (", meshSpan.size,
                    " bytes) exceeds the largest ", "buffer of device \"", device, "\" (", maxBufferSize,
                    " bytes)");
    }
    return {};
}

void RingExpander::Impl::record(VkCommandBuffer cmd, VkDescriptorSet descriptors, const RingSet& set,
                                const render::ExpandLayout& l, VkBuffer meshBuffer, VkBuffer uvBuffer,
                                std::uint32_t groups) const {
    using namespace render;
    const Use readers = combined(use::kVertexInput.stagesOnly(), use::kCopyRead.stagesOnly());
    const VkBufferMemoryBarrier2 before[2] = {bufferBarrier(meshBuffer, readers, use::kComputeWrite),
                                              bufferBarrier(uvBuffer, readers, use::kComputeWrite)};
    recordBarriers(cmd, {}, before);

    if (queries) {
        vkCmdResetQueryPool(cmd, queries.get(), 0, 2);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries.get(), 0);
    }
    const ExpandConstants constants = constantsFor(set, l.vertices, true);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout.get(), 0, 1, &descriptors, 0,
                            nullptr);
    vkCmdPushConstants(cmd, pipelineLayout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants),
                       &constants);
    vkCmdDispatch(cmd, groups, 1, 1);
    if (queries) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, queries.get(), 1);

    const Use consumers = combined(use::kVertexInput, use::kCopyRead);
    const VkBufferMemoryBarrier2 after[2] = {bufferBarrier(meshBuffer, use::kComputeWrite, consumers),
                                             bufferBarrier(uvBuffer, use::kComputeWrite, consumers)};
    recordBarriers(cmd, {}, after);
}

Result<RingExpander> RingExpander::create(Context& context, const RingExpanderInfo& info) {
    auto impl = std::make_unique<Impl>(context.impl());
    impl->options = info;
    if (Result<void> r = impl->init(); !r) return r.error();
    return RingExpander(std::move(impl));
}

RingExpander::RingExpander(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RingExpander::RingExpander(RingExpander&&) noexcept = default;
RingExpander& RingExpander::operator=(RingExpander&&) noexcept = default;
RingExpander::~RingExpander() = default;

Result<void> RingExpander::check(const RingSet& set) const {
    return impl_->check(set);
}

Result<void> RingExpander::supports(Context& context) {
    return deviceSupport(context.impl());
}

std::uint64_t RingExpander::storageRange() const {
    return impl_->storageRange;
}

Result<RingExpansionStats> RingExpander::expandAndRead(const RingSet& set, Mesh& out) {
    Impl& im = *impl_;
    Context::Impl& ctx = *im.context;
    if (Result<void> ok = im.check(set); !ok) return ok.error();
    const render::ExpandLayout l = render::layoutFor(set, im.offsetAlignment);

    // Buffers grow and are kept; a replaced one is freed once the GPU is done with it (deferred).
    auto ensure = [&](render::Buffer& buffer, VkDeviceSize size, VkBufferUsageFlags usage,
                      render::MemoryUse memory) -> Result<void> {
        if (buffer && buffer.size() >= size) return {};
        Result<render::Buffer> created = ctx.createBuffer(size, usage, memory);
        if (!created) return created.error();
        buffer = std::move(*created);
        return {};
    };
    constexpr VkBufferUsageFlags kMeshUsage =
        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    const VkDeviceSize streams = l.mesh.streamBytes();
    const VkDeviceSize readbackSize = 2 * streams + l.uvBytes;
    if (Result<void> r =
            ensure(im.upload, l.uploadSize, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, render::MemoryUse::Upload);
        !r) {
        return r.error();
    }
    if (Result<void> r = ensure(im.mesh, l.mesh.size, kMeshUsage, render::MemoryUse::DeviceLocal); !r) {
        return r.error();
    }
    if (Result<void> r =
            ensure(im.uvs, l.uvBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   render::MemoryUse::DeviceLocal);
        !r) {
        return r.error();
    }
    if (Result<void> r =
            ensure(im.readback, readbackSize, VK_BUFFER_USAGE_TRANSFER_DST_BIT, render::MemoryUse::Readback);
        !r) {
        return r.error();
    }
    std::memcpy(im.upload.mapped(), set.rings.data(), l.ringBytes);
    std::memcpy(im.upload.mapped() + l.sectionsOffset, set.sections.points.data(), l.sectionBytes);

    VkResult r = vkResetDescriptorPool(ctx.device, im.descriptorPool.get(), 0);
    if (r != VK_SUCCESS) return vkFail("vkResetDescriptorPool", r);
    VkDescriptorSetLayout setLayout = im.setLayout.get();
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = im.descriptorPool.get();
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout;
    VkDescriptorSet descriptors = VK_NULL_HANDLE;
    r = vkAllocateDescriptorSets(ctx.device, &alloc, &descriptors);
    if (r != VK_SUCCESS) return vkFail("vkAllocateDescriptorSets", r);
    const VkDescriptorBufferInfo ranges[kBindings] = {
        {im.upload.get(), 0, l.ringBytes}, {im.upload.get(), l.sectionsOffset, l.sectionBytes},
        {im.mesh.get(), 0, streams},       {im.mesh.get(), l.mesh.normalsOffset, streams},
        {im.uvs.get(), 0, l.uvBytes},
    };
    VkWriteDescriptorSet writes[kBindings]{};
    for (std::uint32_t b = 0; b < kBindings; ++b) {
        writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[b].dstSet = descriptors;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[b].pBufferInfo = &ranges[b];
    }
    vkUpdateDescriptorSets(ctx.device, kBindings, writes, 0, nullptr);

    const std::uint32_t groups = std::min((l.vertices + kWorkgroupSize - 1) / kWorkgroupSize,
                                          std::max<std::uint32_t>(im.maxGroups, 1));
    Result<void> submitted = ctx.submitAndWait([&](VkCommandBuffer cmd) {
        im.record(cmd, descriptors, set, l, im.mesh.get(), im.uvs.get(), groups);
        const VkBufferCopy streamsCopy[2] = {{0, 0, streams}, {l.mesh.normalsOffset, streams, streams}};
        vkCmdCopyBuffer(cmd, im.mesh.get(), im.readback.get(), 2, streamsCopy);
        const VkBufferCopy uvCopy{0, 2 * streams, l.uvBytes};
        vkCmdCopyBuffer(cmd, im.uvs.get(), im.readback.get(), 1, &uvCopy);
        render::recordBarrier(
            cmd, render::bufferBarrier(im.readback.get(), render::use::kCopyWrite, render::use::kHostRead));
    });
    if (!submitted) return submitted.error();

    RingExpansionStats stats;
    stats.vertices = l.vertices;
    stats.bytesUploaded = l.ringBytes + l.sectionBytes;
    stats.workgroups = groups;
    if (im.queries) {
        std::uint64_t stamps[2] = {};
        r = vkGetQueryPoolResults(ctx.device, im.queries.get(), 0, 2, sizeof(stamps), stamps,
                                  sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        if (r != VK_SUCCESS) return vkFail("vkGetQueryPoolResults", r);
        const std::uint64_t ticks = (stamps[1] - stamps[0]) & im.timestampMask;
        stats.gpuMilliseconds = static_cast<double>(ticks) * im.timestampPeriodNs * 1e-6;
    }

    out.positions.resize(l.vertices);
    out.normals.resize(l.vertices);
    out.uvs.resize(l.vertices);
    const std::byte* data = im.readback.mapped();
    std::memcpy(out.positions.data(), data, streams);
    std::memcpy(out.normals.data(), data + streams, streams);
    std::memcpy(out.uvs.data(), data + 2 * streams, l.uvBytes);
    return stats;
}

Result<VkDeviceSize> RingExpander::Impl::prepareFrame(std::uint32_t slot,
                                                      std::span<const render::ExpandJob> jobs) {
    Frame& frame = frames.at(slot);
    collectTimes();  // the slot's last batch has finished: read it before this frame resets its queries
    if (jobs.empty()) return VkDeviceSize{0};

    // Ring data: every job's rings | sections, each range on the device's storage-buffer alignment.
    std::vector<render::ExpandLayout> placed;
    placed.reserve(jobs.size());
    VkDeviceSize size = 0;
    for (const render::ExpandJob& job : jobs) {
        placed.push_back(render::layoutFor(*job.set, offsetAlignment));
        size = render::alignUp(size, offsetAlignment) + placed.back().uploadSize;
    }
    if (!frame.upload || frame.upload.size() < size) {
        const VkDeviceSize grown = std::max(size, frame.upload ? frame.upload.size() * 2 : size);
        Result<render::Buffer> created =
            context->createBuffer(grown, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, render::MemoryUse::Upload);
        if (!created) return created.error();
        frame.upload = std::move(*created);  // the old one is freed after the frames that used it
    }

    // Binding 4 (UVs) gets a slice of a stand-in buffer per dispatch: the shader writes nothing there
    // (kWriteUvs is off), but the binding is a writable one, and synchronisation validation counts
    // dispatches sharing a range as writes to it without a barrier between.
    const VkDeviceSize uvSlice = std::max<VkDeviceSize>(offsetAlignment, 16);
    if (!noUvs || noUvs.size() < uvSlice * jobs.size()) {
        Result<render::Buffer> created =
            context->createBuffer(uvSlice * std::max<std::size_t>(jobs.size(), 16),
                                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, render::MemoryUse::DeviceLocal);
        if (!created) return created.error();
        noUvs = std::move(*created);
    }

    // Descriptor sets: the pool is reset (its sets' last frame has finished) or, when too small, replaced.
    const auto count = static_cast<std::uint32_t>(jobs.size());
    VkResult r = VK_SUCCESS;
    if (!frame.pool || frame.poolSets < count) {
        const std::uint32_t sets = std::max(count, 2 * frame.poolSets);
        VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets * kBindings};
        VkDescriptorPoolCreateInfo poolInfo{};
        poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
        poolInfo.maxSets = sets;
        poolInfo.poolSizeCount = 1;
        poolInfo.pPoolSizes = &poolSize;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        r = vkCreateDescriptorPool(context->device, &poolInfo, nullptr, &pool);
        if (r != VK_SUCCESS) return vkFail("vkCreateDescriptorPool", r);
        frame.pool = render::UniqueDescriptorPool(*context, pool);
        frame.poolSets = sets;
    } else {
        r = vkResetDescriptorPool(context->device, frame.pool.get(), 0);
        if (r != VK_SUCCESS) return vkFail("vkResetDescriptorPool", r);
    }
    frame.sets.assign(count, VK_NULL_HANDLE);
    const std::vector<VkDescriptorSetLayout> layouts(count, setLayout.get());
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = frame.pool.get();
    alloc.descriptorSetCount = count;
    alloc.pSetLayouts = layouts.data();
    r = vkAllocateDescriptorSets(context->device, &alloc, frame.sets.data());
    if (r != VK_SUCCESS) return vkFail("vkAllocateDescriptorSets", r);

    std::vector<VkDescriptorBufferInfo> ranges(std::size_t{count} * kBindings);
    std::vector<VkWriteDescriptorSet> writes(ranges.size());
    VkDeviceSize cursor = 0;
    for (std::uint32_t k = 0; k < count; ++k) {
        const render::ExpandJob& job = jobs[k];
        const render::ExpandLayout& l = placed[k];
        cursor = render::alignUp(cursor, offsetAlignment);
        std::memcpy(frame.upload.mapped() + cursor, job.set->rings.data(), l.ringBytes);
        std::memcpy(frame.upload.mapped() + cursor + l.sectionsOffset, job.set->sections.points.data(),
                    l.sectionBytes);
        const VkDeviceSize streams = job.layout.streamBytes();
        VkDescriptorBufferInfo* range = &ranges[std::size_t{k} * kBindings];
        range[0] = {frame.upload.get(), cursor, l.ringBytes};
        range[1] = {frame.upload.get(), cursor + l.sectionsOffset, l.sectionBytes};
        range[2] = {job.mesh, 0, streams};
        range[3] = {job.mesh, job.layout.normalsOffset, streams};
        range[4] = {noUvs.get(), uvSlice * k, uvSlice};
        for (std::uint32_t b = 0; b < kBindings; ++b) {
            VkWriteDescriptorSet& w = writes[std::size_t{k} * kBindings + b];
            w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            w.dstSet = frame.sets[k];
            w.dstBinding = b;
            w.descriptorCount = 1;
            w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            w.pBufferInfo = &range[b];
        }
        cursor += l.uploadSize;
    }
    vkUpdateDescriptorSets(context->device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0,
                           nullptr);
    return cursor;
}

void RingExpander::Impl::recordFrame(VkCommandBuffer cmd, std::uint32_t slot,
                                     std::span<const render::ExpandJob> jobs) {
    if (jobs.empty()) return;
    Frame& frame = frames.at(slot);
    if (frameQueries) {
        vkCmdResetQueryPool(cmd, frameQueries.get(), 2 * slot, 2);
        // At the compute stage, after the caller's barrier, so a GPU's figure is the dispatches' own.
        // lavapipe's stamps here do not cover llvmpipe's compute work (about 0.05 ms for the 21-lathe
        // frame, which the dispatches make 20 ms longer); there, compare whole frames (README).
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, frameQueries.get(), 2 * slot);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        const render::ExpandJob& job = jobs[k];
        const render::ExpandConstants constants = render::constantsFor(*job.set, job.layout.vertices, false);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout.get(), 0, 1,
                                &frame.sets[k], 0, nullptr);
        vkCmdPushConstants(cmd, pipelineLayout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants),
                           &constants);
        const std::uint32_t groups = std::min((job.layout.vertices + kWorkgroupSize - 1) / kWorkgroupSize,
                                              std::max<std::uint32_t>(maxGroups, 1));
        vkCmdDispatch(cmd, groups, 1, 1);
    }
    if (frameQueries) {
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, frameQueries.get(), 2 * slot + 1);
        frame.timed = true;
        frame.serial = context->useSerial();
    }
}

void RingExpander::Impl::collectTimes() {
    if (!frameQueries) return;
    // Oldest first: slots in the order of their frames.
    std::array<std::uint32_t, render::kFramesInFlight> order{};
    for (std::uint32_t k = 0; k < render::kFramesInFlight; ++k) order[k] = k;
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return frames[a].serial < frames[b].serial; });
    for (const std::uint32_t slot : order) {
        Frame& frame = frames[slot];
        if (!frame.timed || frame.serial > context->completed) continue;
        std::uint64_t stamps[2] = {};
        const VkResult r =
            vkGetQueryPoolResults(context->device, frameQueries.get(), 2 * slot, 2, sizeof(stamps), stamps,
                                  sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        frame.timed = false;
        if (r != VK_SUCCESS) continue;  // a lost device: the time is dropped, the frame's error reported
        const std::uint64_t ticks = (stamps[1] - stamps[0]) & timestampMask;
        dispatchTimes.push_back(static_cast<double>(ticks) * timestampPeriodNs * 1e-6);
    }
}

}  // namespace sf
