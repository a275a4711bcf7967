// sketchform/render/scene_renderer.hpp: draws components' meshes (Phong, per-component colour, selection
// highlight), a ground grid and axes into a RenderTarget, keeping one GPU buffer per component and
// uploading only what changed.
//
// Who may include: render, editor, cli and their tests. Vulkan-free (see context.hpp).
//
// Immediate-mode input: each render() call gets the whole list of what to draw this frame. A component
// id that was drawn before and is missing now has its buffer released (freed once the frames using it
// finish): deleting a component needs nothing more than leaving it out.
//
// Upload rule (STYLE.md, "Change tracking by revision"): a component's mesh is copied to the GPU when
// its id is new, or when DrawItem::meshRevision differs from the one its buffer was last filled from,
// or when its vertex or index count differs from that buffer's (a safety net, not a substitute for the
// revision). Otherwise nothing is copied, whatever `mesh` points to: the caller must change meshRevision
// whenever the mesh's contents change (a counter bumped on each regeneration works; the eval module's
// Evaluator rewrites meshes in place, so the pointer alone says nothing). World matrix, colour and
// selection are per-draw constants, sent every frame at no upload cost: a component that only moves
// uploads 0 mesh bytes. A re-upload with the same counts rewrites the existing buffer or its spare (see
// below; buffersReused); different counts create a new one. `mesh` is read only during render() and may
// change afterwards. A component culled this frame (see below) is not uploaded until it is in view.
//
// How bytes reach the GPU (SceneRendererInfo::upload):
//   - direct writes, where the mesh buffer's memory is host-visible and coherent (lavapipe, integrated
//     GPUs: DeviceKind::Cpu and Integrated): the mesh is copied straight into the buffer's mapping during
//     render(), with no staging buffer and no copy command. A buffer that a frame still in flight may
//     read is never written: each component that is rewritten gets a second buffer of the same size
//     (its spare, made on its first rewrite) and alternates between the two, writing the one no
//     unfinished frame draws from. With two frames in flight that one always exists, so a direct write
//     never waits for the GPU; the price is twice the memory for components that change (kept until
//     their counts change or they are left out). Waiting on the in-flight frame's fence instead would
//     save that memory but serialise the CPU (regenerating the next frame) with lavapipe (drawing this
//     one), which is most of the frame rate on a 2-core machine.
//   - staging, everywhere else (device-local memory that the host cannot map): the bytes go into a
//     per-frame host-visible staging buffer and are copied by vkCmdCopyBuffer at the start of the
//     frame, after a barrier that orders the copy behind earlier frames' reads of the same buffer.
// Either way the counters are the same (bytesUploaded, meshBytesUploaded); meshesWrittenDirectly and
// meshesStaged say which path each took.
//
// Frustum culling (ViewOptions::frustumCulling): a component whose world bounds (computeBounds of its
// mesh, cached per revision, transformed by `world`: render/frustum.hpp) lie wholly outside the camera's
// frustum is not drawn (RenderStats::culled), and its mesh is not uploaded either while it stays out of
// view: a changed revision is uploaded when it comes back into view. Its buffer is kept (it is in the
// list, so not released). The test is conservative: a component straddling the frustum's edge is drawn.
//
// Mesh buffers: one VkBuffer per component from the sub-allocated memory (render/sub_allocator.hpp),
// usable as vertex, index and storage buffer (a compute shader will write rings into it): positions
// (tightly packed vec3), then normals (vec3), then the uint32 triangle indices (topology->triangles, then
// capTriangles), each section starting at a multiple of 256 bytes.
//
// Culling: Culling::Auto culls back faces of closed meshes, which here means both ends capped
// (topology->capStart && capEnd); open meshes (a vase's mouth) are drawn two-sided with the inside lit
// as facing the viewer. A world matrix with a negative determinant (a mirror) flips the winding, and the
// front face follows it.
//
// Errors: an item with a null or empty mesh is skipped (a component that never generated); a mesh whose
// normals do not match its positions, has no topology, or an index beyond its vertices, and a duplicate
// id, make render() fail before anything is submitted, naming the component. render() also fails for a
// target from another Context.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/geometry/mesh.hpp>
#include <sketchform/render/camera.hpp>
#include <sketchform/render/context.hpp>
#include <sketchform/render/frustum.hpp>
#include <sketchform/render/render_target.hpp>
#include <sketchform/scene/document.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <span>

namespace sf {

enum class Culling : std::uint8_t { Auto, Back, None };

struct DrawItem {
    ComponentId id = kNoComponent;  // any value, unique within one render() call
    const Mesh* mesh = nullptr;     // the component's local frame (see geometry/mesh.hpp)
    std::uint64_t meshRevision = 0;
    glm::mat4 world{1.0f};               // local -> world (y up)
    glm::vec3 colour{0.8f, 0.8f, 0.8f};  // linear RGB, 0..1
    bool selected = false;
    Culling culling = Culling::Auto;
};

struct ViewOptions {
    bool grid = true;                           // 20 x 20 units on the y = 0 plane, a line per unit
    bool axes = true;                           // x red, y green, z blue, through the origin
    glm::vec3 background{0.40f, 0.43f, 0.48f};  // linear RGB
    bool frustumCulling = true;                 // skip components wholly outside the view (see above)
};

enum class UploadPath : std::uint8_t {
    Auto,     // direct writes where the mesh memory is host-visible and coherent, else staging
    Staging,  // always staging and vkCmdCopyBuffer (what a discrete GPU does; tests compare the two)
};

struct SceneRendererInfo {
    UploadPath upload = UploadPath::Auto;
};

// Counters of one render() call.
struct RenderStats {
    std::uint64_t bytesUploaded = 0;          // everything copied to the GPU: meshes, grid (first frame)
    std::uint64_t meshBytesUploaded = 0;      // mesh positions, normals and indices only
    std::uint32_t meshesUploaded = 0;         // components whose mesh was copied
    std::uint32_t meshesUnchanged = 0;        // components drawn from their existing buffer as is
    std::uint32_t buffersCreated = 0;         // new mesh buffers (new component or new counts)
    std::uint32_t buffersReused = 0;          // re-uploads with unchanged counts (buffer or its spare)
    std::uint32_t buffersReleased = 0;        // components left out (or whose counts changed)
    std::uint32_t spareBuffersCreated = 0;    // direct writes: second buffers for components rewritten
    std::uint32_t meshesWrittenDirectly = 0;  // of meshesUploaded: written into mapped memory
    std::uint32_t meshesStaged = 0;           // of meshesUploaded: staging buffer + vkCmdCopyBuffer
    std::uint64_t stagingBytes = 0;           // of bytesUploaded: what went through a staging buffer
    std::uint32_t skipped = 0;                // items with no mesh
    std::uint32_t culled = 0;                 // items outside the view frustum: neither drawn nor uploaded
    std::uint32_t draws = 0;                  // mesh draw calls (components drawn)
    std::uint64_t triangles = 0;              // mesh triangles drawn
};

class SceneRenderer {
public:
    [[nodiscard]] static Result<SceneRenderer> create(Context& context, const SceneRendererInfo& info = {});

    SceneRenderer(SceneRenderer&&) noexcept;
    SceneRenderer& operator=(SceneRenderer&&) noexcept;
    ~SceneRenderer();

    // Records and submits one frame into `target` (see above); returns without waiting for the GPU, which
    // may still be drawing up to two frames. Read the picture with target.readback().
    [[nodiscard]] Result<RenderStats> render(RenderTarget& target, const Camera& camera,
                                             std::span<const DrawItem> items, const ViewOptions& view = {});

    [[nodiscard]] std::size_t cachedMeshes() const;    // components with a GPU buffer
    [[nodiscard]] std::uint64_t gpuMeshBytes() const;  // total size of those buffers, spares included
    // Whether mesh uploads write mapped memory directly: UploadPath::Auto on a device whose mesh memory
    // is host-visible and coherent (decided in create()).
    [[nodiscard]] bool writesDirectly() const;

    struct Impl;

private:
    explicit SceneRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf
