// The scene pass: per-component mesh buffers with revision-based uploads, frustum culling, Phong meshes,
// grid and axes (render/scene_renderer.hpp). One graphics queue. Uploads either write a buffer's mapped
// memory directly (unified memory), alternating between two buffers per changing component so the host
// never writes what a frame in flight reads, or go through a per-frame staging buffer and vkCmdCopyBuffer
// recorded at the start of the frame, where a barrier orders the rewrite behind the previous frame's reads.
#include <sketchform/render/scene_renderer.hpp>

#include <embedded.hpp>

#include "barriers.hpp"
#include "gpu_types.hpp"
#include "mesh_layout.hpp"
#include "ring_expander_impl.hpp"
#include "vk_target.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace sf {
namespace {

using render::vkFail;

using render::MeshLayout;

// The vertices an item draws: its rings' grid when the GPU expands them, else its mesh's.
std::size_t vertexCount(const DrawItem& item) {
    return item.rings ? item.rings->rings.size() * item.rings->sections.pointsPerRing
                      : item.mesh->positions.size();
}

std::size_t indexCount(const Mesh& mesh) {
    return mesh.topology->triangles.size() + mesh.capTriangles.size();
}

// GPU mesh layout: render/mesh_layout.hpp.
// Whether the item has a colour gradient to draw: per vertex on the CPU path, per ring on the GPU path.
bool coloured(const DrawItem& item) {
    return item.rings
               ? !item.rings->ringColours.empty() &&
                     item.rings->ringColours.size() == item.rings->rings.size()
               : !item.mesh->colours.empty() && item.mesh->colours.size() == item.mesh->positions.size();
}

MeshLayout layoutOf(const DrawItem& item) {
    return render::meshLayout(static_cast<std::uint32_t>(vertexCount(item)),
                              static_cast<std::uint32_t>(indexCount(*item.mesh)), coloured(item));
}

// The faces a mesh buffer's indices were written from, so they are rewritten only when they change (on
// both vertex paths: an animated mesh keeps its faces): the shared topology (compared by pointer: topologies
// are shared and immutable) and the caps.
struct IndexState {
    std::shared_ptr<const MeshTopology> topology;
    std::vector<std::uint32_t> caps;
    [[nodiscard]] bool holds(const Mesh& m) const { return topology == m.topology && caps == m.capTriangles; }
    void assign(const Mesh& m) {
        topology = m.topology;
        caps = m.capTriangles;
    }
};

// What a drawn component looks like in a frame: equal keys in consecutive frames of the same view draw
// the same pixels (the static layer, render/scene_renderer.hpp).
struct DrawKey {
    std::uint64_t revision = 0;
    std::size_t vertices = 0;
    std::size_t indices = 0;
    glm::mat4 world{1.0f};
    glm::vec3 colour{0.0f};
    bool selected = false;
    Culling culling = Culling::Auto;
    bool rings = false;
    bool coloured = false;
    bool operator==(const DrawKey&) const = default;
};

DrawKey keyOf(const DrawItem& item) {
    return {item.meshRevision, vertexCount(item), indexCount(*item.mesh), item.world,    item.colour,
            item.selected,     item.culling,      item.rings != nullptr,  coloured(item)};
}

// The view a frame is drawn in, as far as the static layer's pixels depend on it (the lights follow the
// camera; the grid and axes are drawn after the layer every frame).
struct LayerView {
    std::uint64_t target = 0;  // RenderTarget::Impl::serial
    Camera camera;
    glm::vec3 background{0.0f};
    bool frustumCulling = true;
    bool operator==(const LayerView&) const = default;
};

// The static layer: the frame's drawn colour samples and depth after drawing only its components.
struct LayerState {
    render::Image colour;          // the format and samples of the target's drawnColour()
    render::Image depth;           // the target's depth format and samples
    std::uint64_t imagesFor = 0;   // the target serial whose size and samples the images have (0: none)
    std::uint64_t failedFor = 0;   // a target for which the images could not be made: not tried again
    std::uint64_t generation = 0;  // GpuMesh::layer of its components; 0: it holds nothing
    LayerView view;
    std::size_t components = 0;
    std::uint64_t triangles = 0;
};

struct GpuMesh {
    render::Buffer buffer;        // what this frame draws from; null until the component is first in view
    render::Buffer spare;         // direct writes only: the other of the two buffers (same layout)
    std::uint64_t bufferUse = 0;  // serial of the last frame that drew from `buffer` (0: none)
    std::uint64_t spareUse = 0;   // and from `spare`
    MeshLayout layout;            // of `buffer` (and `spare`)
    std::uint64_t revision = 0;   // the mesh revision `buffer` holds
    IndexState indices, spareIndices;  // what `buffer`'s and `spare`'s index sections hold
    // Local bounds of the mesh of revision boundsRevision with boundsVertices vertices (the same safety
    // net on counts as uploads).
    Bounds bounds;
    std::uint64_t boundsRevision = 0;
    std::size_t boundsVertices = 0;
    bool hasBounds = false;
    DrawKey key;                       // as drawn in render() call keyCall
    std::uint64_t keyCall = 0;         // the call that last drew it (0: never)
    std::uint64_t unchangedCalls = 0;  // consecutive calls up to keyCall that drew it with that key
    std::uint64_t layer = 0;           // the StaticLayer::generation it was drawn into (0: none)
};

constexpr std::size_t kInitialDraws = 2 * render::kDrawWindow;  // draw records a frame slot starts with
// The most meshes one frame draws: 2 GiB of records, so every window's dynamic offset fits in 32 bits.
constexpr std::size_t kMaxDraws = std::size_t{1} << 24;
// One window of records (shaders/common.glsl, Draws): a multiple of every minUniformBufferOffsetAlignment
// (at most 256) and within every maxUniformBufferRange (at least 16384).
constexpr VkDeviceSize kDrawWindowBytes = render::kDrawWindow * sizeof(render::DrawRecord);
static_assert(kDrawWindowBytes == 16384);

constexpr VkBufferUsageFlags kMeshUsage =
    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

struct PerFrame {
    render::Buffer uniforms;  // FrameUniforms, host-visible, mapped
    render::Buffer draws;     // DrawRecord[drawCapacity], host-visible, mapped: binding 1, a window at a time
    std::size_t drawCapacity = 0;
    render::Buffer staging;  // grows to the largest upload of a frame
    VkDescriptorSet set = VK_NULL_HANDLE;
};

struct Pipelines {
    render::UniquePipeline mesh;
    render::UniquePipeline meshColoured;  // with mesh.vert's colour stream (a colour gradient)
    render::UniquePipeline lines;
};

// Grid and axes vertex ranges in one buffer.
struct LineRanges {
    std::uint32_t gridFirst = 0, gridCount = 0;      // every grid line except the two through the origin
    std::uint32_t centreFirst = 0, centreCount = 0;  // the grid's x = 0 and z = 0 lines, grey
    std::uint32_t axesFirst = 0, axesCount = 0;      // x, y, z axes in colour
};

std::vector<render::LineVertex> buildLines(LineRanges& ranges) {
    constexpr int kHalf = 10;
    const glm::vec3 grid(0.22f, 0.23f, 0.26f);
    std::vector<render::LineVertex> v;
    const auto extent = static_cast<float>(kHalf);
    for (int i = -kHalf; i <= kHalf; ++i) {
        if (i == 0) continue;
        const auto f = static_cast<float>(i);
        v.push_back({{f, 0, -extent}, grid});
        v.push_back({{f, 0, extent}, grid});
        v.push_back({{-extent, 0, f}, grid});
        v.push_back({{extent, 0, f}, grid});
    }
    ranges.gridCount = static_cast<std::uint32_t>(v.size());
    ranges.centreFirst = ranges.gridCount;
    v.push_back({{0, 0, -extent}, grid});
    v.push_back({{0, 0, extent}, grid});
    v.push_back({{-extent, 0, 0}, grid});
    v.push_back({{extent, 0, 0}, grid});
    ranges.centreCount = 4;
    ranges.axesFirst = ranges.centreFirst + ranges.centreCount;
    v.push_back({{-extent, 0, 0}, {0.75f, 0.08f, 0.08f}});
    v.push_back({{extent, 0, 0}, {0.75f, 0.08f, 0.08f}});
    v.push_back({{0, 0, 0}, {0.10f, 0.60f, 0.10f}});
    v.push_back({{0, 2, 0}, {0.10f, 0.60f, 0.10f}});
    v.push_back({{0, 0, -extent}, {0.10f, 0.20f, 0.85f}});
    v.push_back({{0, 0, extent}, {0.10f, 0.20f, 0.85f}});
    ranges.axesCount = 6;
    return v;
}

// facesChecked: its faces were checked against this vertex count before (they are what its buffer holds,
// and the counts match), so the scan of every index is skipped: an animated mesh keeps its faces.
Result<void> checkMesh(const DrawItem& item, const RingExpander::Impl* expander, bool facesChecked) {
    const Mesh& m = *item.mesh;
    if (!m.topology) return fail("component ", item.id, ": its mesh has positions but no faces");
    if (item.rings) {
        if (!expander) {
            return fail("component ", item.id, ": it is drawn from rings, but this renderer has no GPU ",
                        "vertex pass (SceneRendererInfo::gpuVertexPass)");
        }
        if (Result<void> ok = expander->check(*item.rings); !ok) {
            return fail("component ", item.id, ": ", ok.error().message);
        }
        if (m.topology->rings != item.rings->rings.size() ||
            m.topology->pointsPerRing != item.rings->sections.pointsPerRing) {
            return fail("component ", item.id, ": its faces are for ", m.topology->rings, " rings of ",
                        m.topology->pointsPerRing, " points, its ring set has ", item.rings->rings.size(),
                        " of ", item.rings->sections.pointsPerRing);
        }
    } else if (m.normals.size() != m.positions.size()) {
        return fail("component ", item.id, ": its mesh has ", m.normals.size(), " normals for ",
                    m.positions.size(), " positions");
    }
    if (vertexCount(item) > std::size_t{0xFFFFFFFFu} / 24) {
        return fail("component ", item.id, ": its mesh has too many vertices to draw");
    }
    if (facesChecked) return {};
    const auto count = static_cast<std::uint32_t>(vertexCount(item));
    const auto bad = [count](std::uint32_t i) { return i >= count; };
    if (std::any_of(m.topology->triangles.begin(), m.topology->triangles.end(), bad) ||
        std::any_of(m.capTriangles.begin(), m.capTriangles.end(), bad) ||
        (m.topology->triangles.size() + m.capTriangles.size()) % 3 != 0) {
        return fail("component ", item.id, ": its mesh has a triangle index beyond its ", count, " vertices");
    }
    return {};
}

}  // namespace

struct SceneRenderer::Impl {
    explicit Impl(Context::Impl& c) : context(&c) { ++context->liveChildren; }
    ~Impl() {
        // Members hold handles whose destruction is deferred on the context; they queue before it dies.
        --context->liveChildren;
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    Context::Impl* context;
    render::UniqueDescriptorSetLayout setLayout;
    render::UniquePipelineLayout pipelineLayout;
    render::UniqueDescriptorPool descriptorPool;
    render::UniqueShaderModule meshVert, meshColouredVert, meshFrag, meshColouredFrag, lineVert, lineFrag;
    // Built on first use of each sample count and drawn colour format (RenderTarget's pixel order).
    std::map<std::pair<VkSampleCountFlagBits, VkFormat>, Pipelines> pipelines;
    std::array<PerFrame, render::kFramesInFlight> frames;
    render::Buffer lines;
    std::vector<render::LineVertex> lineVertices;
    LineRanges lineRanges;
    bool linesUploaded = false;
    bool direct = false;  // UploadPath::Auto and the mesh memory is host-writable
    SceneRendererInfo options;
    std::unordered_map<ComponentId, GpuMesh> meshes;
    std::optional<RingExpander> expander;  // SceneRendererInfo::gpuVertexPass
    std::uint64_t calls = 0;               // render() calls that got as far as choosing what to draw
    std::optional<LayerView> lastView;     // the view of the last of them
    LayerState layer;
    std::uint64_t layerGenerations = 0;

    // Makes layer's images fit target t (a no-op when they do). False, leaving no images, when they
    // cannot be made: the frame then draws everything.
    bool fitLayer(const RenderTarget::Impl& t);

    Result<void> init();
    // Makes frame.draws hold at least `count` records (binding 1 of frame.set). Only while no submitted
    // frame reads frame.set: at init, or after beginFrame waited for the slot.
    Result<void> reserveDraws(PerFrame& frame, std::size_t count);
    Result<Pipelines*> pipelinesFor(VkSampleCountFlagBits samples, VkFormat colourFormat);
    Result<render::UniquePipeline> buildPipeline(VkSampleCountFlagBits samples, VkFormat colourFormat,
                                                 bool lines, bool colours);
};

Result<void> SceneRenderer::Impl::init() {
    VkDevice device = context->device;
    VkDescriptorSetLayoutBinding bindings[2]{};
    bindings[0].binding = 0;
    bindings[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    bindings[0].descriptorCount = 1;
    bindings[0].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    bindings[1].binding = 1;
    bindings[1].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    bindings[1].descriptorCount = 1;
    bindings[1].stageFlags = VK_SHADER_STAGE_VERTEX_BIT;
    VkDescriptorSetLayoutCreateInfo setInfo{};
    setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    setInfo.bindingCount = 2;
    setInfo.pBindings = bindings;
    VkDescriptorSetLayout set = VK_NULL_HANDLE;
    VkResult r = vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &set);
    if (r != VK_SUCCESS) return vkFail("vkCreateDescriptorSetLayout", r);
    setLayout = render::UniqueDescriptorSetLayout(*context, set);

    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &set;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    r = vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout);
    if (r != VK_SUCCESS) return vkFail("vkCreatePipelineLayout", r);
    pipelineLayout = render::UniquePipelineLayout(*context, layout);

    const VkDescriptorPoolSize sizes[2] = {
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, render::kFramesInFlight},
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, render::kFramesInFlight}};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = render::kFramesInFlight;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    r = vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool);
    if (r != VK_SUCCESS) return vkFail("vkCreateDescriptorPool", r);
    descriptorPool = render::UniqueDescriptorPool(*context, pool);

    for (PerFrame& frame : frames) {
        Result<render::Buffer> uniforms = context->createBuffer(
            sizeof(render::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, render::MemoryUse::Upload);
        if (!uniforms) return uniforms.error();
        frame.uniforms = std::move(*uniforms);
        VkDescriptorSetAllocateInfo alloc{};
        alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
        alloc.descriptorPool = pool;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &set;
        r = vkAllocateDescriptorSets(device, &alloc, &frame.set);
        if (r != VK_SUCCESS) return vkFail("vkAllocateDescriptorSets", r);
        VkDescriptorBufferInfo bufferInfo{frame.uniforms.get(), 0, sizeof(render::FrameUniforms)};
        VkWriteDescriptorSet write{};
        write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        write.dstSet = frame.set;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        write.pBufferInfo = &bufferInfo;
        vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
        if (Result<void> draws = reserveDraws(frame, kInitialDraws); !draws) return draws.error();
    }

    for (auto [module, code] :
         {std::pair{&meshVert, shaders::meshVert()},
          std::pair{&meshColouredVert, shaders::meshColouredVert()},
          std::pair{&meshFrag, shaders::meshFrag()},
          std::pair{&meshColouredFrag, shaders::meshColouredFrag()},
          std::pair{&lineVert, shaders::lineVert()}, std::pair{&lineFrag, shaders::lineFrag()}}) {
        Result<render::UniqueShaderModule> m = render::createShaderModule(*context, code);
        if (!m) return m.error();
        *module = std::move(*m);
    }

    lineVertices = buildLines(lineRanges);
    const VkDeviceSize lineBytes = lineVertices.size() * sizeof(render::LineVertex);
    // Made like a mesh buffer, so it also tells whether mesh memory is host-writable on this device.
    Result<render::Buffer> lineBuffer =
        context->createBuffer(lineBytes, kMeshUsage, render::MemoryUse::DeviceLocalHostWritable);
    if (!lineBuffer) return lineBuffer.error();
    lines = std::move(*lineBuffer);
    direct = options.upload == UploadPath::Auto && lines.writable();
    return {};
}

bool SceneRenderer::Impl::fitLayer(const RenderTarget::Impl& t) {
    if (layer.imagesFor == t.serial) return true;
    if (layer.failedFor == t.serial) return false;
    layer = {};  // the old images are destroyed after the frames in flight that read them
    render::ImageInfo colour;
    colour.width = t.width;
    colour.height = t.height;
    colour.format = t.drawnFormat();
    colour.samples = t.samples;
    // An attachment usage too: the sample counts a device allows are those of its attachments.
    colour.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                   VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    render::ImageInfo depth = colour;
    depth.format = context->depthFormat;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                  VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    Result<render::Image> c = context->createImage(colour);
    Result<render::Image> d = c ? context->createImage(depth) : c.error();
    if (!c || !d) {
        layer.failedFor = t.serial;  // out of memory, most likely: an optimisation, so do without
        return false;
    }
    layer.colour = std::move(*c);
    layer.depth = std::move(*d);
    layer.imagesFor = t.serial;
    return true;
}

Result<void> SceneRenderer::Impl::reserveDraws(PerFrame& frame, std::size_t count) {
    if (count <= frame.drawCapacity) return {};
    if (count > kMaxDraws) {
        return fail(count, " meshes in view are more than one frame can draw (", kMaxDraws, ")");
    }
    // Whole windows, so the last window's range lies inside the buffer.
    const std::size_t wanted = std::min(kMaxDraws, std::max(count, frame.drawCapacity * 2));
    const std::size_t capacity =
        (wanted + render::kDrawWindow - 1) / render::kDrawWindow * render::kDrawWindow;
    Result<render::Buffer> draws =
        context->createBuffer(VkDeviceSize{capacity} * sizeof(render::DrawRecord),
                              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, render::MemoryUse::Upload);
    if (!draws) return draws.error();
    if (!draws->writable()) return fail("no host-coherent memory for the frame's draw records");
    VkDescriptorBufferInfo bufferInfo{draws->get(), 0, kDrawWindowBytes};
    VkWriteDescriptorSet write{};
    write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    write.dstSet = frame.set;
    write.dstBinding = 1;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(context->device, 1, &write, 0, nullptr);
    frame.draws = std::move(*draws);  // the old one is freed after the frames that used it
    frame.drawCapacity = capacity;
    return {};
}

Result<render::UniquePipeline> SceneRenderer::Impl::buildPipeline(VkSampleCountFlagBits samples,
                                                                  VkFormat colourFormat, bool linePipeline,
                                                                  bool colours) {
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = linePipeline ? lineVert.get() : colours ? meshColouredVert.get() : meshVert.get();
    stages[0].pName = "main";
    stages[1] = stages[0];
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = linePipeline ? lineFrag.get() : colours ? meshColouredFrag.get() : meshFrag.get();
    // kEncodeSrgb (shaders/common.glsl): multisampled frames draw encoded colour into UNORM samples.
    const VkBool32 encode = samples > 1 ? VK_TRUE : VK_FALSE;
    const VkSpecializationMapEntry entry{0, 0, sizeof encode};
    VkSpecializationInfo specialization{};
    specialization.mapEntryCount = 1;
    specialization.pMapEntries = &entry;
    specialization.dataSize = sizeof encode;
    specialization.pData = &encode;
    stages[1].pSpecializationInfo = &specialization;

    // Meshes: positions (binding 0) and normals (binding 1) as separate tightly packed vec3 streams.
    // Lines: one interleaved LineVertex stream.
    // Coloured meshes: a third vec3 stream (binding 2), their colours.
    VkVertexInputBindingDescription bindings[3]{};
    VkVertexInputAttributeDescription attributes[3]{};
    std::uint32_t bindingCount = 0;
    if (linePipeline) {
        bindings[0] = {0, sizeof(render::LineVertex), VK_VERTEX_INPUT_RATE_VERTEX};
        attributes[0] = {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(render::LineVertex, position)};
        attributes[1] = {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(render::LineVertex, colour)};
        bindingCount = 1;
    } else {
        bindings[0] = {0, 12, VK_VERTEX_INPUT_RATE_VERTEX};
        bindings[1] = {1, 12, VK_VERTEX_INPUT_RATE_VERTEX};
        attributes[0] = {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0};
        attributes[1] = {1, 1, VK_FORMAT_R32G32B32_SFLOAT, 0};
        bindingCount = 2;
        if (colours) {
            bindings[2] = {2, 12, VK_VERTEX_INPUT_RATE_VERTEX};
            attributes[2] = {2, 2, VK_FORMAT_R32G32B32_SFLOAT, 0};
            bindingCount = 3;
        }
    }
    VkPipelineVertexInputStateCreateInfo vertexInput{};
    vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
    vertexInput.vertexBindingDescriptionCount = bindingCount;
    vertexInput.pVertexBindingDescriptions = bindings;
    vertexInput.vertexAttributeDescriptionCount = linePipeline ? 2 : bindingCount;
    vertexInput.pVertexAttributeDescriptions = attributes;

    VkPipelineInputAssemblyStateCreateInfo assembly{};
    assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
    assembly.topology = linePipeline ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

    VkPipelineViewportStateCreateInfo viewport{};
    viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;

    VkPipelineRasterizationStateCreateInfo raster{};
    raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;  // meshes: dynamic, per draw
    // Meshes wind counter-clockwise seen from outside (geometry/mesh.hpp). The projection flips y for
    // Vulkan, which keeps that counter-clockwise in framebuffer coordinates.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;

    VkPipelineMultisampleStateCreateInfo multisample{};
    multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
    multisample.rasterizationSamples = samples;

    VkPipelineDepthStencilStateCreateInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;

    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                     VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{};
    blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;

    const VkDynamicState meshStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                         VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE};
    VkPipelineDynamicStateCreateInfo dynamic{};
    dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
    dynamic.dynamicStateCount = linePipeline ? 2 : 4;
    dynamic.pDynamicStates = meshStates;

    VkPipelineRenderingCreateInfo rendering{};
    rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &colourFormat;
    rendering.depthAttachmentFormat = context->depthFormat;

    VkGraphicsPipelineCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
    create.pNext = &rendering;
    create.stageCount = 2;
    create.pStages = stages;
    create.pVertexInputState = &vertexInput;
    create.pInputAssemblyState = &assembly;
    create.pViewportState = &viewport;
    create.pRasterizationState = &raster;
    create.pMultisampleState = &multisample;
    create.pDepthStencilState = &depth;
    create.pColorBlendState = &blend;
    create.pDynamicState = &dynamic;
    create.layout = pipelineLayout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r =
        vkCreateGraphicsPipelines(context->device, VK_NULL_HANDLE, 1, &create, nullptr, &pipeline);
    if (r != VK_SUCCESS) return vkFail("vkCreateGraphicsPipelines", r);
    return render::UniquePipeline(*context, pipeline);
}

Result<Pipelines*> SceneRenderer::Impl::pipelinesFor(VkSampleCountFlagBits samples, VkFormat colourFormat) {
    const std::pair key{samples, colourFormat};
    auto it = pipelines.find(key);
    if (it != pipelines.end()) return &it->second;
    Pipelines p;
    Result<render::UniquePipeline> mesh = buildPipeline(samples, colourFormat, false, false);
    if (!mesh) return mesh.error();
    Result<render::UniquePipeline> meshColoured = buildPipeline(samples, colourFormat, false, true);
    if (!meshColoured) return meshColoured.error();
    Result<render::UniquePipeline> line = buildPipeline(samples, colourFormat, true, false);
    if (!line) return line.error();
    p.mesh = std::move(*mesh);
    p.meshColoured = std::move(*meshColoured);
    p.lines = std::move(*line);
    return &pipelines.emplace(key, std::move(p)).first->second;
}

const char* toString(VertexPassChoice choice) {
    switch (choice) {
        case VertexPassChoice::Auto:
            return "auto";
        case VertexPassChoice::Cpu:
            return "cpu";
        case VertexPassChoice::Gpu:
            return "gpu";
    }
    return "?";
}

std::optional<VertexPassChoice> parseVertexPassChoice(std::string_view text) {
    for (const VertexPassChoice c : {VertexPassChoice::Auto, VertexPassChoice::Cpu, VertexPassChoice::Gpu}) {
        if (text == toString(c)) return c;
    }
    return std::nullopt;
}

Result<VertexPassDecision> chooseVertexPass(Context& context, VertexPassChoice choice) {
    const DeviceInfo& device = context.device();
    return decideVertexPass(
        choice, device.kind, device.name,
        choice == VertexPassChoice::Cpu ? Result<void>{} : RingExpander::supports(context));
}

Result<VertexPassDecision> decideVertexPass(VertexPassChoice choice, DeviceKind kind,
                                            const std::string& device, const Result<void>& support) {
    if (choice == VertexPassChoice::Cpu) return VertexPassDecision{false, "the CPU vertex pass, as asked"};
    if (choice == VertexPassChoice::Gpu) {
        if (!support) return fail("cannot run the GPU vertex pass: ", support.error().message);
        return VertexPassDecision{true, "the GPU vertex pass, as asked"};
    }
    if (kind == DeviceKind::Cpu) {
        return VertexPassDecision{false, "the CPU vertex pass: \"" + device +
                                             "\" is a CPU rasteriser, where the GPU vertex pass measured "
                                             "slower (--regen gpu runs it anyway)"};
    }
    if (!support) return VertexPassDecision{false, "the CPU vertex pass: " + support.error().message, true};
    return VertexPassDecision{true, "the GPU vertex pass: \"" + device + "\" is a " + toString(kind)};
}

Result<SceneRenderer> SceneRenderer::create(Context& context, const SceneRendererInfo& info) {
    auto impl = std::make_unique<Impl>(context.impl());
    impl->options = info;
    if (Result<void> r = impl->init(); !r) return r.error();
    if (info.gpuVertexPass) {
        // Timestamps are the renderer's own (per frame slot): expandAndRead's are not used.
        Result<RingExpander> expander = RingExpander::create(context);
        if (!expander) return expander.error();
        impl->expander.emplace(std::move(*expander));
    }
    return SceneRenderer(std::move(impl));
}

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;
SceneRenderer::~SceneRenderer() = default;

std::size_t SceneRenderer::cachedMeshes() const {
    return static_cast<std::size_t>(
        std::count_if(impl_->meshes.begin(), impl_->meshes.end(),
                      [](const auto& entry) { return bool(entry.second.buffer); }));
}

std::uint64_t SceneRenderer::gpuMeshBytes() const {
    std::uint64_t bytes = 0;
    for (const auto& [id, mesh] : impl_->meshes) {
        if (mesh.buffer) bytes += mesh.layout.size;
        if (mesh.spare) bytes += mesh.layout.size;
    }
    return bytes;
}

bool SceneRenderer::writesDirectly() const {
    return impl_->direct;
}

bool SceneRenderer::gpuVertexPass() const {
    return impl_->expander.has_value();
}

std::vector<double> SceneRenderer::takeDispatchTimes() {
    if (!impl_->expander) return {};
    RingExpander::Impl& expander = impl_->expander->impl();
    expander.collectTimes();
    return std::exchange(expander.dispatchTimes, {});
}

Result<RenderStats> SceneRenderer::render(RenderTarget& target, const Camera& camera,
                                          std::span<const DrawItem> items, const ViewOptions& view) {
    Impl& s = *impl_;
    Context::Impl& ctx = *s.context;
    RenderTarget::Impl& t = target.impl();
    if (t.context != s.context) return fail("render target belongs to another Vulkan context");
    RenderStats stats;

    // Check everything before touching the GPU, so a bad item fails the frame cleanly.
    const float aspect = static_cast<float>(t.width) / static_cast<float>(t.height);
    const glm::mat4 viewProj = camera.viewProjection(aspect);
    const Frustum frustum = Frustum::fromViewProjection(viewProj);
    std::unordered_set<ComponentId> seen;
    std::vector<const DrawItem*> drawn;
    for (const DrawItem& item : items) {
        if (!seen.insert(item.id).second) return fail("component ", item.id, " appears twice in one frame");
        if (!item.mesh || (item.rings ? item.rings->rings.empty() : item.mesh->empty())) {
            ++stats.skipped;
            continue;
        }
        if (view.frustumCulling) {
            GpuMesh& gpu = s.meshes[item.id];
            if (!gpu.hasBounds || gpu.boundsRevision != item.meshRevision ||
                gpu.boundsVertices != vertexCount(item)) {
                gpu.bounds = item.rings ? ringBounds(*item.rings) : computeBounds(*item.mesh);
                gpu.boundsRevision = item.meshRevision;
                gpu.boundsVertices = vertexCount(item);
                gpu.hasBounds = true;
            }
            if (!frustum.intersects(transformBounds(gpu.bounds, item.world))) {
                ++stats.culled;
                continue;
            }
        }
        drawn.push_back(&item);
    }
    std::vector<const DrawItem*> pending;  // drawn items whose buffer must be (re)filled
    // drawn[i]'s entry, looked up once (the map's nodes stay put while entries are added).
    std::vector<GpuMesh*> gpuOf;
    gpuOf.reserve(drawn.size());
    for (const DrawItem* item : drawn) {
        GpuMesh& gpu = s.meshes[item->id];
        gpuOf.push_back(&gpu);
        const bool counts = gpu.buffer && item->mesh->topology && gpu.layout.vertices == vertexCount(*item) &&
                            gpu.layout.indices == indexCount(*item->mesh) &&
                            gpu.layout.coloured == coloured(*item);
        if (counts && gpu.revision == item->meshRevision) continue;
        const bool facesChecked = counts && gpu.indices.holds(*item->mesh);
        if (Result<void> ok = checkMesh(*item, s.expander ? &s.expander->impl() : nullptr, facesChecked);
            !ok) {
            return ok.error();
        }
        pending.push_back(item);
    }

    // The static layer (render/scene_renderer.hpp): which drawn components are unchanged since the last
    // call, whether the layer still holds what it was drawn with, and whether to draw from it, (re)build
    // it, or do without.
    ++s.calls;
    const LayerView layerView{t.serial, camera, view.background, view.frustumCulling};
    const bool still = s.lastView && *s.lastView == layerView;
    s.lastView = layerView;
    std::vector<char> settled(drawn.size(), 0), inLayer(drawn.size(), 0);
    std::uint64_t settledTriangles = 0, outsideTriangles = 0;  // of settled ones; outside: not in the layer
    std::size_t kept = 0;                                      // the layer's components still as they were
    bool layerHolds = s.layer.generation != 0 && s.layer.view == layerView;
    for (std::size_t i = 0; i < drawn.size(); ++i) {
        GpuMesh& gpu = *gpuOf[i];
        const DrawKey key = keyOf(*drawn[i]);
        const bool unchanged = gpu.keyCall + 1 == s.calls && gpu.key == key;
        gpu.unchangedCalls = unchanged ? gpu.unchangedCalls + 1 : 0;
        gpu.key = key;
        gpu.keyCall = s.calls;
        inLayer[i] = gpu.layer != 0 && gpu.layer == s.layer.generation;
        if (inLayer[i]) {  // a member must be as it was drawn into the layer
            if (still && unchanged) {
                ++kept;
            } else {
                layerHolds = false;
            }
        }
        // Joins a layer (re)built now: one that changes every other frame never does.
        settled[i] = still && gpu.unchangedCalls >= kLayerSettleFrames;
        if (!settled[i]) continue;
        settledTriangles += key.indices / 3;
        if (!inLayer[i]) outsideTriangles += key.indices / 3;
    }
    layerHolds = layerHolds && kept == s.layer.components;  // none left or was culled
    if (!layerHolds) s.layer.generation = 0;
    enum class LayerUse : std::uint8_t { None, Draw, Build } layerUse = LayerUse::None;
    if (view.staticLayer == StaticLayer::Off || !ctx.depthCopies) {
        s.layer = {};
    } else if (layerHolds) {
        const bool pays = view.staticLayer == StaticLayer::Always
                              ? outsideTriangles > 0
                              : outsideTriangles * kLayerPaybackFrames >= s.layer.triangles;
        layerUse = pays ? LayerUse::Build : LayerUse::Draw;
    } else if (settledTriangles > 0 &&
               (view.staticLayer == StaticLayer::Always || settledTriangles >= kLayerMinTriangles)) {
        layerUse = LayerUse::Build;
    }
    if (layerUse != LayerUse::None && !s.fitLayer(t)) layerUse = LayerUse::None;
    // The layer's components first, in the items' order (the layer's own, or the settled ones it is
    // rebuilt from), then the rest: the same order whether they come from the layer or are drawn.
    std::size_t layered = 0;  // drawn[0, layered) are (or become) the layer
    if (layerUse != LayerUse::None) {
        std::vector<const DrawItem*> first, rest;
        for (std::size_t i = 0; i < drawn.size(); ++i) {
            const bool in = (layerUse == LayerUse::Build ? settled[i] : inLayer[i]) != 0;
            (in ? first : rest).push_back(drawn[i]);
        }
        layered = first.size();
        first.insert(first.end(), rest.begin(), rest.end());
        drawn = std::move(first);
    }

    Pipelines* pipelines = nullptr;
    if (Result<Pipelines*> p = s.pipelinesFor(t.samples, t.drawnFormat()); !p) {
        return p.error();
    } else {
        pipelines = *p;
    }

    Result<std::uint32_t> slot = ctx.beginFrame();
    if (!slot) return slot.error();
    PerFrame& frame = s.frames[*slot];
    VkCommandBuffer cmd = ctx.frames[*slot].commands;
    const std::uint64_t serial = ctx.useSerial();  // this frame's
    // From here on a failure must still submit (or the frame slot stays open): record nothing more
    // and submit what there is.
    // Nothing pending is then marked as written: a buffer or spare swapped in for it may hold another
    // revision, so the next frame uploads (or dispatches) it again.
    auto abandon = [&](Error error) -> Result<RenderStats> {
        for (const DrawItem* item : pending) {
            if (auto it = s.meshes.find(item->id); it != s.meshes.end()) it->second.revision = 0;
        }
        if (s.expander) s.expander->impl().frames.at(*slot).timed = false;
        (void)ctx.submitFrame(*slot);
        return error;
    };

    // Components left out this frame.
    for (auto it = s.meshes.begin(); it != s.meshes.end();) {
        if (!seen.contains(it->first)) {
            if (it->second.buffer) ++stats.buffersReleased;
            it = s.meshes.erase(it);
        } else {
            ++it;
        }
    }

    // Choose every destination buffer first: whether a mesh is staged depends on the buffer it lands in,
    // and the staging buffer must be large enough before anything is written into it.
    struct Upload {
        const DrawItem* item;
        GpuMesh* gpu;
        bool direct;
        bool indices;  // the index section must be (re)written
    };
    std::vector<Upload> uploads;
    std::vector<render::ExpandJob> jobs;  // GPU path: one dispatch per component
    VkDeviceSize stagingBytes = 0;
    const bool linesDirect = s.direct && s.lines.writable();
    if (!s.linesUploaded && !linesDirect) stagingBytes += s.lines.size();
    for (const DrawItem* item : pending) {
        GpuMesh& gpu = s.meshes[item->id];
        const MeshLayout layout = layoutOf(*item);
        const bool expand = item->rings != nullptr;
        const bool sameCounts = gpu.buffer && gpu.layout.sameShape(layout);
        if (sameCounts) {
            ++stats.buffersReused;
            // Never write a buffer an unfinished frame reads: use (or make) the spare. Direct writes
            // need that (the host cannot wait on the GPU's reads); the GPU path takes it too, so its
            // dispatch does not wait behind the frame in flight. Staged CPU copies wait at a barrier.
            const bool busy = gpu.bufferUse > ctx.completed;
            if (busy && (expand || (s.direct && gpu.buffer.writable()))) {
                if (!gpu.spare || gpu.spareUse > ctx.completed) {
                    // No spare yet (or, with more than two frames in flight, a busy one): a new one.
                    Result<render::Buffer> spare =
                        ctx.createBuffer(layout.size, kMeshUsage,
                                         s.direct ? render::MemoryUse::DeviceLocalHostWritable
                                                  : render::MemoryUse::DeviceLocal);
                    if (!spare) return abandon(spare.error());
                    gpu.spare = std::move(*spare);
                    gpu.spareUse = 0;
                    gpu.spareIndices = {};
                    ++stats.spareBuffersCreated;
                }
                std::swap(gpu.buffer, gpu.spare);
                std::swap(gpu.bufferUse, gpu.spareUse);
                std::swap(gpu.indices, gpu.spareIndices);
            }
        } else {
            if (gpu.buffer) ++stats.buffersReleased;
            gpu.spare.reset();
            gpu.spareUse = 0;
            gpu.spareIndices = {};
            Result<render::Buffer> buffer = ctx.createBuffer(
                layout.size, kMeshUsage,
                s.direct ? render::MemoryUse::DeviceLocalHostWritable : render::MemoryUse::DeviceLocal);
            if (!buffer) {
                s.meshes.erase(item->id);
                return abandon(buffer.error());
            }
            gpu.buffer = std::move(*buffer);
            gpu.bufferUse = 0;
            gpu.layout = layout;
            gpu.indices = {};
            ++stats.buffersCreated;
        }
        const bool direct = s.direct && gpu.buffer.writable() && gpu.bufferUse <= ctx.completed;
        // Indices are written only when the faces changed: an animated mesh keeps its topology (and a
        // static one is not rewritten at all), so a new revision rewrites the vertex streams alone.
        const bool indices = !gpu.indices.holds(*item->mesh);
        if (!direct) {
            const VkDeviceSize colourBytes = layout.coloured ? layout.streamBytes() : 0;
            stagingBytes +=
                (indices ? layout.indexBytes() : 0) + (expand ? colourBytes : layout.vertexBytes());
        }
        uploads.push_back({item, &gpu, direct, indices});
        if (expand) jobs.push_back({item->rings, gpu.buffer.get(), gpu.layout});
    }

    if (stagingBytes > 0 && frame.staging.size() < stagingBytes) {
        const VkDeviceSize size = std::max(stagingBytes, frame.staging.size() * 2);
        Result<render::Buffer> staging =
            ctx.createBuffer(size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, render::MemoryUse::Upload);
        if (!staging) return abandon(staging.error());
        frame.staging = std::move(*staging);  // the old one is freed after the frames that used it
    }
    if (Result<void> draws = s.reserveDraws(frame, drawn.size()); !draws) return abandon(draws.error());
    // The GPU path's ring data and descriptor sets, the last step that can fail: nothing is marked as
    // written before it.
    if (s.expander) {
        Result<VkDeviceSize> ringBytes = s.expander->impl().prepareFrame(*slot, jobs);
        if (!ringBytes) return abandon(ringBytes.error());
        stats.ringBytesUploaded = *ringBytes;
        stats.bytesUploaded += *ringBytes;
    }

    // Staged copies are recorded after a barrier that waits for earlier frames' vertex and index reads
    // (the buffers being rewritten may be in use by the frame still in flight). Direct writes need no
    // barrier: their buffer is idle, and vkQueueSubmit makes host writes to coherent memory visible.
    struct Copy {
        VkBuffer dst;
        VkBufferCopy region;
    };
    std::vector<Copy> copies;
    VkDeviceSize cursor = 0;
    auto write = [&](const render::Buffer& dst, bool direct, VkDeviceSize dstOffset, const void* data,
                     VkDeviceSize bytes) {
        if (bytes == 0) return;
        if (direct) {
            std::memcpy(dst.mapped() + dstOffset, data, static_cast<std::size_t>(bytes));
        } else {
            std::memcpy(frame.staging.mapped() + cursor, data, static_cast<std::size_t>(bytes));
            copies.push_back({dst.get(), {cursor, dstOffset, bytes}});
            cursor += bytes;
            stats.stagingBytes += bytes;
        }
        stats.bytesUploaded += bytes;
    };
    if (!s.linesUploaded) {
        write(s.lines, linesDirect, 0, s.lineVertices.data(),
              s.lineVertices.size() * sizeof(render::LineVertex));
        s.linesUploaded = true;
    }
    for (const Upload& u : uploads) {
        const Mesh& m = *u.item->mesh;
        const MeshLayout& layout = u.gpu->layout;
        const render::Buffer& dst = u.gpu->buffer;
        const VkDeviceSize vertexBytes = VkDeviceSize{layout.vertices} * 12;
        const VkDeviceSize before = stats.bytesUploaded;
        const bool expand = u.item->rings != nullptr;
        if (!expand) {
            write(dst, u.direct, 0, m.positions.data(), vertexBytes);
            write(dst, u.direct, layout.normalsOffset, m.normals.data(), vertexBytes);
            if (layout.coloured) write(dst, u.direct, layout.coloursOffset, m.colours.data(), vertexBytes);
        } else if (layout.coloured) {
            // The GPU path's colours: one per ring (RingSet::ringColours), repeated round the ring here. A
            // fill of 12 bytes a vertex; the dispatch writes positions and normals only.
            thread_local std::vector<glm::vec3> ringFill;
            const RingSet& rings = *u.item->rings;
            const std::size_t n = rings.sections.pointsPerRing;
            ringFill.resize(rings.rings.size() * n);
            for (std::size_t i = 0; i < rings.rings.size(); ++i) {
                std::fill_n(ringFill.begin() + static_cast<std::ptrdiff_t>(i * n), n, rings.ringColours[i]);
            }
            write(dst, u.direct, layout.coloursOffset, ringFill.data(), vertexBytes);
        }
        if (u.indices) {
            const std::span<const std::uint32_t> faces = m.topology->triangles, caps = m.capTriangles;
            if (layout.shortIndices) {
                // Narrowed once per change of the faces (checkMesh bounds every index by the vertices).
                thread_local std::vector<std::uint16_t> narrow;
                narrow.resize(faces.size() + caps.size());
                std::copy(faces.begin(), faces.end(), narrow.begin());
                std::copy(caps.begin(), caps.end(),
                          narrow.begin() + static_cast<std::ptrdiff_t>(faces.size()));
                write(dst, u.direct, layout.indicesOffset, narrow.data(), layout.indexBytes());
            } else {
                write(dst, u.direct, layout.indicesOffset, faces.data(), faces.size_bytes());
                write(dst, u.direct, layout.indicesOffset + faces.size_bytes(), caps.data(),
                      caps.size_bytes());
            }
            u.gpu->indices.assign(m);
        }
        stats.meshBytesUploaded += stats.bytesUploaded - before;
        u.gpu->revision = u.item->meshRevision;
        if (expand) {
            ++stats.meshesExpanded;
        } else {
            ++stats.meshesUploaded;
            ++(u.direct ? stats.meshesWrittenDirectly : stats.meshesStaged);
        }
    }
    stats.meshesUnchanged = static_cast<std::uint32_t>(drawn.size() - uploads.size());
    if (!copies.empty() || !jobs.empty()) {
        // Rewrites wait for earlier frames' reads of the buffers (and, for the same ranges, earlier
        // writes); draws wait for the rewrites. The GPU path's streams are written by the dispatches,
        // its indices (when they changed) by copies or directly, like a CPU mesh.
        using namespace render;
        const Use writes = combined(use::kCopyWrite, use::kComputeWrite);
        recordMemoryBarrier(cmd, combined(use::kVertexInput.stagesOnly(), writes), writes);
        for (const Copy& c : copies) vkCmdCopyBuffer(cmd, frame.staging.get(), c.dst, 1, &c.region);
        if (!jobs.empty()) s.expander->impl().recordFrame(cmd, *slot, jobs);
        recordMemoryBarrier(cmd, writes, use::kVertexInput);
    }

    // Camera and lights. The rig is tied to the camera's basis so every view reads the same way.
    const glm::vec3 right = camera.right();
    const glm::vec3 up = camera.up();
    const glm::vec3 back = -camera.forward();
    render::FrameUniforms uniforms{};
    uniforms.viewProj = viewProj;
    uniforms.eye = glm::vec4(camera.eye(), 1.0f);
    uniforms.keyDirection = glm::vec4(glm::normalize(-0.45f * right + 0.75f * up + 0.5f * back), 0.85f);
    uniforms.fillDirection = glm::vec4(glm::normalize(0.8f * right + 0.1f * up + 0.4f * back), 0.30f);
    uniforms.rimColour = glm::vec4(0.22f, 0.24f, 0.28f, 0.0f);  // w unused: the exponent is mesh.frag's
    uniforms.skyColour = glm::vec4(0.30f, 0.32f, 0.36f, 0.0f);
    uniforms.groundColour = glm::vec4(0.14f, 0.12f, 0.10f, 0.0f);
    uniforms.selectionColour = glm::vec4(1.0f, 0.50f, 0.08f, 0.35f);
    std::memcpy(frame.uniforms.mapped(), &uniforms, sizeof uniforms);

    // Attachments: nothing is kept from the last frame (every frame clears, or copies the static layer
    // in), so every image starts from UNDEFINED. The colour image may have been sampled or copied since.
    using render::Use;
    namespace use = render::use;
    const render::Image& drawnColour = t.drawnColour();
    const VkImageLayout colourLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    const VkImageLayout depthLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    const VkImageAspectFlags colourAspect = VK_IMAGE_ASPECT_COLOR_BIT,
                             depthAspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    std::vector<VkImageMemoryBarrier2> barriers;
    auto discard = [&](VkImage image, VkImageAspectFlags part, VkImageLayout layout, Use after) {
        // Whatever the frames before did to it: drawn, resolved into, sampled, copied.
        const Use before{use::kColourAttachment.stages | use::kDepthAttachment.stages |
                             VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT};
        barriers.push_back(
            render::imageBarrier(image, VK_IMAGE_LAYOUT_UNDEFINED, layout, before, after, part));
    };
    auto move = [&](VkImage image, VkImageAspectFlags part, VkImageLayout from, VkImageLayout to, Use before,
                    Use after) {
        barriers.push_back(render::imageBarrier(image, from, to, before, after, part));
    };
    auto flush = [&] {
        render::recordBarriers(cmd, barriers);
        barriers.clear();
    };
    auto copy = [&](const render::Image& from, const render::Image& to, VkImageAspectFlags part) {
        VkImageCopy region{};
        region.srcSubresource = {part, 0, 0, 1};
        region.dstSubresource = {part, 0, 0, 1};
        region.extent = {t.width, t.height, 1};
        vkCmdCopyImage(cmd, from.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to.get(),
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    };
    if (t.multisample) discard(t.colour.get(), colourAspect, colourLayout, use::kColourAttachment);
    if (layerUse == LayerUse::Draw) {
        // The layer (TRANSFER_SRC_OPTIMAL since it was built, its copy made visible to copies then).
        discard(drawnColour.get(), colourAspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, use::kCopyWrite);
        discard(t.depth.get(), depthAspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, use::kCopyWrite);
        flush();
        copy(s.layer.colour, drawnColour, colourAspect);
        copy(s.layer.depth, t.depth, depthAspect);
        move(drawnColour.get(), colourAspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, colourLayout,
             use::kCopyWrite, use::kColourAttachment);
        move(t.depth.get(), depthAspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, depthLayout, use::kCopyWrite,
             use::kDepthAttachment);
    } else {
        discard(drawnColour.get(), colourAspect, colourLayout, use::kColourAttachment);
        discard(t.depth.get(), depthAspect, depthLayout, use::kDepthAttachment);
    }
    flush();

    // One pass, or (building the layer) two: the layer's components, stored and copied into the layer,
    // then the rest over them.
    auto beginPass = [&](bool load, bool last) {
        VkRenderingAttachmentInfo colour{};
        colour.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        colour.imageView = drawnColour.view();
        colour.imageLayout = colourLayout;
        colour.loadOp = load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
        colour.clearValue.color = {{view.background.r, view.background.g, view.background.b, 1.0f}};
        colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        if (t.multisample) {  // UNORM samples hold encoded colour (render/image.hpp, encodeSrgb)
            colour.clearValue.color = {{encodeSrgb(view.background.r), encodeSrgb(view.background.g),
                                        encodeSrgb(view.background.b), 1.0f}};
            if (last) {
                colour.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
                colour.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
                colour.resolveImageView = t.colour.alternateView();  // UNORM: the encoded bytes, unconverted
                colour.resolveImageLayout = colourLayout;
            }
        }
        VkRenderingAttachmentInfo depthAttachment{};
        depthAttachment.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        depthAttachment.imageView = t.depth.view();
        depthAttachment.imageLayout = depthLayout;
        depthAttachment.loadOp = load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
        depthAttachment.storeOp = last ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
        depthAttachment.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo rendering{};
        rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
        rendering.renderArea = {{0, 0}, {t.width, t.height}};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachments = &colour;
        rendering.pDepthAttachment = &depthAttachment;
        vkCmdBeginRendering(cmd, &rendering);
    };

    const VkViewport viewport{0.0f, 0.0f, static_cast<float>(t.width), static_cast<float>(t.height),
                              0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {t.width, t.height}};
    // Binds the frame's set with the records window that starts at record `first`.
    auto bindWindow = [&](std::size_t first) {
        const auto offset = static_cast<std::uint32_t>(first * sizeof(render::DrawRecord));
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.pipelineLayout.get(), 0, 1,
                                &frame.set, 1, &offset);
    };
    bindWindow(0);  // bindings outlive the passes: the second pass goes on in the window the first left
    // Draws drawn[first, last): records from stats.draws on.
    auto drawMeshes = [&](std::size_t first, std::size_t last) {
        if (first == last) return;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines->mesh.get());
        bool colouredBound = false;  // the pipelines share their dynamic state and layout
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        for (std::size_t i = first; i < last; ++i) {
            const DrawItem* item = drawn[i];
            GpuMesh& gpu = s.meshes.at(item->id);
            gpu.bufferUse = serial;
            const glm::mat3 linear(item->world);
            const float det = glm::determinant(linear);
            const glm::mat3 normal = std::abs(det) > 1e-30f ? glm::transpose(glm::inverse(linear)) : linear;
            const std::size_t record = stats.draws;
            const auto inWindow = static_cast<std::uint32_t>(record % render::kDrawWindow);
            if (inWindow == 0 && record > 0) bindWindow(record);
            render::DrawRecord constants{};
            constants.model = item->world;
            constants.normalColumn0 = glm::vec4(normal[0], 0.0f);
            constants.normalColumn1 = glm::vec4(normal[1], 0.0f);
            constants.normalColumn2 = glm::vec4(normal[2], 0.0f);
            constants.colour = glm::vec4(item->colour, item->selected ? 1.0f : 0.0f);
            std::memcpy(frame.draws.mapped() + record * sizeof constants, &constants, sizeof constants);
            const bool closed = item->mesh->topology->closed;
            const bool cull = item->culling == Culling::Back || (item->culling == Culling::Auto && closed);
            vkCmdSetCullMode(cmd, cull ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE);
            vkCmdSetFrontFace(cmd, det < 0.0f ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            const bool withColours = gpu.layout.coloured;
            if (withColours != colouredBound) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                                  withColours ? pipelines->meshColoured.get() : pipelines->mesh.get());
                colouredBound = withColours;
            }
            const VkBuffer buffers[3] = {gpu.buffer.get(), gpu.buffer.get(), gpu.buffer.get()};
            const VkDeviceSize offsets[3] = {0, gpu.layout.normalsOffset, gpu.layout.coloursOffset};
            vkCmdBindVertexBuffers(cmd, 0, withColours ? 3 : 2, buffers, offsets);
            vkCmdBindIndexBuffer(cmd, gpu.buffer.get(), gpu.layout.indicesOffset, gpu.layout.indexType());
            vkCmdDrawIndexed(cmd, gpu.layout.indices, 1, 0, 0, inWindow);  // gl_InstanceIndex = inWindow
            ++stats.draws;
            stats.triangles += gpu.layout.indices / 3;
        }
    };

    if (layerUse == LayerUse::Build) {
        beginPass(false, false);
        drawMeshes(0, layered);
        vkCmdEndRendering(cmd);
        move(drawnColour.get(), colourAspect, colourLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
             use::kColourWrite, use::kCopyRead);
        move(t.depth.get(), depthAspect, depthLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
             use::kDepthAttachment, use::kCopyRead);
        // The layer's images were last read by copies (or never used).
        for (auto [image, imageAspect] :
             {std::pair{s.layer.colour.get(), colourAspect}, std::pair{s.layer.depth.get(), depthAspect}}) {
            barriers.push_back(
                render::imageBarrier(image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                     use::kCopyRead.stagesOnly(), use::kCopyWrite, imageAspect));
        }
        flush();
        copy(drawnColour, s.layer.colour, colourAspect);
        copy(t.depth, s.layer.depth, depthAspect);
        move(drawnColour.get(), colourAspect, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colourLayout,
             use::kCopyRead.stagesOnly(), use::kColourAttachment);
        move(t.depth.get(), depthAspect, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depthLayout,
             use::kCopyRead.stagesOnly(), use::kDepthAttachment);
        for (auto [image, imageAspect] :
             {std::pair{s.layer.colour.get(), colourAspect}, std::pair{s.layer.depth.get(), depthAspect}}) {
            move(image, imageAspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, use::kCopyWrite, use::kCopyRead);
        }
        flush();
    }
    beginPass(layerUse != LayerUse::None, true);
    drawMeshes(layerUse == LayerUse::None ? 0 : layered, drawn.size());
    if (layerUse == LayerUse::Draw) {
        stats.fromLayer = static_cast<std::uint32_t>(layered);
        stats.layerTriangles = s.layer.triangles;
    }

    if (view.grid || view.axes) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines->lines.get());
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        const VkBuffer buffer = s.lines.get();
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
        const LineRanges& r = s.lineRanges;
        if (view.grid) vkCmdDraw(cmd, r.gridCount, 1, r.gridFirst, 0);
        if (view.axes) {
            vkCmdDraw(cmd, r.axesCount, 1, r.axesFirst, 0);
        } else {
            vkCmdDraw(cmd, r.centreCount, 1, r.centreFirst, 0);
        }
    }
    vkCmdEndRendering(cmd);

    render::recordBarrier(cmd, render::imageBarrier(t.colour.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                    render::use::kColourWrite, render::use::kSampled));

    if (layerUse == LayerUse::Build) {
        s.layer.generation = ++s.layerGenerations;
        s.layer.view = layerView;
        s.layer.components = layered;
        s.layer.triangles = 0;
        for (std::size_t i = 0; i < layered; ++i) {
            s.meshes.at(drawn[i]->id).layer = s.layer.generation;
            s.layer.triangles += indexCount(*drawn[i]->mesh) / 3;
        }
        stats.layerBuilt = true;
    }

    if (Result<void> submitted = ctx.submitFrame(*slot); !submitted) {
        s.layer.generation = 0;  // what was copied into it (or out of it) never ran
        // Its timestamps were never written: never wait for them.
        if (s.expander) s.expander->impl().frames.at(*slot).timed = false;
        // Nor were its staged copies or dispatches: what it wrote is not to be trusted, faces included.
        for (const Upload& u : uploads) {
            u.gpu->revision = 0;
            u.gpu->indices = {};
        }
        return submitted.error();
    }
    t.rendered = true;
    return stats;
}

}  // namespace sf
