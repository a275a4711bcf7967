// sketchform/render/scene_renderer.hpp: draws components' meshes (Phong, per-component colour, selection
// highlight), a ground grid and axes into a RenderTarget, keeping one GPU buffer per component and
// uploading only what changed (README, "How it works: the renderer").
//
// Who may include: render, editor, cli and their tests. Vulkan-free (see context.hpp).
//
// Input: each render() call gets the whole list of what to draw this frame; an id drawn before and
// missing now has its buffer released. `mesh` is read only during render() and may change afterwards.
//
// Uploads (STYLE.md, "Change tracking by revision"): a mesh is copied to the GPU when its id is new, or
// when DrawItem::meshRevision or its vertex or index count differ from those its buffer was filled from.
// Otherwise nothing is copied, whatever `mesh` points to: the caller must change meshRevision whenever
// the mesh's contents change. World matrix, colour and selection are per-draw constants, so a component
// that only moves uploads nothing. A component culled this frame is not uploaded until it is in view.
// Uploads never wait for the GPU; on host-writable memory (DeviceKind::Cpu and Integrated) a component
// that is rewritten keeps a second buffer of the same size for that.
//
// Culling: frustum culling (ViewOptions::frustumCulling) is conservative: a component straddling the
// frustum's edge is drawn. Culling::Auto culls back faces of closed meshes (both ends capped); a world
// matrix with a negative determinant (a mirror) flips the front face.
//
// GPU vertex pass (SceneRendererInfo::gpuVertexPass; README, "How it works: the two vertex passes"): an
// item with `rings` has its positions and normals written by a compute dispatch (render/ring_expander.hpp)
// straight into its mesh buffer; only the ring data crosses to the GPU, and the indices when its faces
// change. `mesh` then gives the faces (topology, capTriangles) and its vertex streams are not read. The
// same revision rule holds: an unchanged revision dispatches nothing. A buffer a frame in flight may still
// read is never rewritten: the component takes its second buffer. Bounds for culling come from the
// rings (ringBounds). Items without `rings` are uploaded from their mesh as above, in the same frame.
//
// Static layer (ViewOptions::staticLayer; README, "How it works: the renderer"): while the view stays
// still, the components that have not changed for kLayerSettleFrames frames in a row are drawn once into
// a layer (a copy of the frame's colour samples and depth after drawing only them), and later frames
// start from a copy of it instead of a clear, drawing over it only the other components, then the grid
// and axes. A component is unchanged when its mesh revision and counts, world matrix, colour, selection,
// culling and vertex path are those of the frame before; the view when the target, camera, background
// and culling option are. The layer is dropped as soon as one of its components changes, leaves or is
// culled, or the view moves, and built again from the components that are still settled. It is rebuilt
// (the frame draws its components, copies the attachments into the layer, then draws the rest) when
// settled components outside it would pay for that: their triangles times kLayerPaybackFrames at least
// the layer's. Every frame that has a layer draws its components first (in the items' order), then the
// others, so the picture is the one drawing every component gives, except where two components'
// surfaces coincide exactly in depth (a duplicate not yet moved): there the one drawn later wins, so the
// one shown may change when the layer is built or dropped. A playing scene whose camera rests (the 9,900
// static lathes of 10,000) then costs one copy of the attachments and the animated components; an orbit
// costs a compare per component and nothing else. The layer's memory is a second copy of the target's
// colour samples and depth (about 30 MB for 1280 x 720 at 4 samples).
//
// Errors: an item with a null or empty mesh is skipped (a component that never generated); a mesh whose
// normals do not match its positions, has no topology, or an index beyond its vertices, and a duplicate
// id, make render() fail before anything is submitted, naming the component; so do an item with `rings` on a
// renderer without the GPU vertex pass, a ring set the device cannot hold (RingExpander::check), and
// faces made for other counts than the rings'. render() also fails for a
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
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

enum class Culling : std::uint8_t { Auto, Back, None };

struct RingSet;  // generate/rings.hpp

struct DrawItem {
    ComponentId id = kNoComponent;  // any value, unique within one render() call
    const Mesh* mesh = nullptr;     // the component's local frame (see geometry/mesh.hpp)
    std::uint64_t meshRevision = 0;
    glm::mat4 world{1.0f};               // local -> world (y up)
    glm::vec3 colour{0.8f, 0.8f, 0.8f};  // linear RGB, 0..1
    bool selected = false;
    Culling culling = Culling::Auto;
    const RingSet* rings = nullptr;  // set: the GPU expands these into the vertices (see above)
};

// When the renderer keeps a static layer (see above).
enum class StaticLayer : std::uint8_t {
    Auto,    // when its components hold at least kLayerMinTriangles triangles (a copy costs about a clear)
    Always,  // whenever a component has settled (what the tests compare against Off)
    Off,     // never: every frame draws every component (its memory, if any, is released)
};
inline constexpr std::uint64_t kLayerMinTriangles = 16384;
inline constexpr std::uint64_t kLayerPaybackFrames = 30;
inline constexpr std::uint64_t kLayerSettleFrames = 2;  // unchanged frames in a row before a component joins

struct ViewOptions {
    bool grid = true;                           // 20 x 20 units on the y = 0 plane, a line per unit
    bool axes = true;                           // x red, y green, z blue, through the origin
    glm::vec3 background{0.40f, 0.43f, 0.48f};  // linear RGB
    bool frustumCulling = true;                 // skip components wholly outside the view (see above)
    StaticLayer staticLayer = StaticLayer::Auto;
};

enum class UploadPath : std::uint8_t {
    Auto,     // direct writes where the mesh memory is host-visible and coherent, else staging
    Staging,  // always staging and vkCmdCopyBuffer (what a discrete GPU does; tests compare the two)
};

struct SceneRendererInfo {
    UploadPath upload = UploadPath::Auto;
    // Expand items' rings on the GPU (see above). create() fails, saying why, on a device that cannot
    // (RingExpander::supports).
    bool gpuVertexPass = false;
};

// Counters of one render() call.
struct RenderStats {
    std::uint64_t bytesUploaded = 0;          // everything copied to the GPU: meshes, grid (first frame)
    std::uint64_t meshBytesUploaded = 0;      // mesh positions, normals and indices only (GPU path: indices)
    std::uint32_t meshesUploaded = 0;         // components whose mesh was copied (CPU vertices)
    std::uint32_t meshesExpanded = 0;         // components whose vertices a GPU dispatch wrote
    std::uint64_t ringBytesUploaded = 0;      // of bytesUploaded: ring frames and sections for those
    std::uint32_t meshesUnchanged = 0;        // components drawn from their existing buffer as is
    std::uint32_t buffersCreated = 0;         // new mesh buffers (new component or new counts)
    std::uint32_t buffersReused = 0;          // re-uploads with unchanged counts (buffer or its spare)
    std::uint32_t buffersReleased = 0;        // components left out (or whose counts changed)
    std::uint32_t spareBuffersCreated = 0;    // direct writes, GPU path: second buffers for rewrites
    std::uint32_t meshesWrittenDirectly = 0;  // of meshesUploaded: written into mapped memory
    std::uint32_t meshesStaged = 0;           // of meshesUploaded: staging buffer + vkCmdCopyBuffer
    std::uint64_t stagingBytes = 0;           // of bytesUploaded: what went through a staging buffer
    std::uint32_t skipped = 0;                // items with no mesh
    std::uint32_t culled = 0;                 // items outside the view frustum: neither drawn nor uploaded
    std::uint32_t draws = 0;                  // mesh draw calls (components drawn this frame)
    std::uint64_t triangles = 0;              // mesh triangles drawn this frame
    std::uint32_t fromLayer = 0;              // components not drawn: the static layer holds their pixels
    std::uint64_t layerTriangles = 0;         // their triangles (drawn when the layer was built)
    bool layerBuilt = false;                  // this frame drew the static layer's components and kept them
};

// Which vertex pass to run (`--regen`, the editor's preference).
enum class VertexPassChoice : std::uint8_t { Auto, Cpu, Gpu };
[[nodiscard]] const char* toString(VertexPassChoice choice);  // "auto", "cpu", "gpu"
// The inverse of toString; nullopt for any other text.
[[nodiscard]] std::optional<VertexPassChoice> parseVertexPassChoice(std::string_view text);

struct VertexPassDecision {
    bool gpu = false;
    std::string reason;  // one line: why this path (for Auto, also why not the other)
    // Auto on a GPU that cannot run the GPU pass: a fallback the user should be told of (lavapipe
    // taking the CPU path is the plan, not a fallback).
    bool fellBack = false;
};

// Decides the vertex pass for a device: Cpu always; Gpu where RingExpander::supports the device, else an
// error saying why; Auto takes the GPU path on a discrete, integrated or virtual GPU that supports it and
// the CPU path on a CPU rasteriser (lavapipe), where the GPU path was measured slower (README, "The two
// vertex passes"): there the "GPU" is the same cores running the shader through an emulated pipeline,
// plus a dispatch per component, while the CPU path writes the same vertices at memory speed. A GPU
// device that cannot run the pass falls back to the CPU path, the reason saying why.
[[nodiscard]] Result<VertexPassDecision> chooseVertexPass(Context& context, VertexPassChoice choice);
// The rule itself, for a device of `kind` named `device` whose support check gave `support`.
[[nodiscard]] Result<VertexPassDecision> decideVertexPass(VertexPassChoice choice, DeviceKind kind,
                                                          const std::string& device,
                                                          const Result<void>& support);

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
    // Whether items' rings are expanded on the GPU (SceneRendererInfo::gpuVertexPass).
    [[nodiscard]] bool gpuVertexPass() const;
    // The GPU time of each finished frame's vertex-pass dispatches, in milliseconds from timestamp
    // queries, oldest first, since the last call: one per frame that dispatched, once the GPU has finished
    // it (after Context::waitIdle, all of them). Empty without the GPU vertex pass or timestamps.
    [[nodiscard]] std::vector<double> takeDispatchTimes();

    struct Impl;

private:
    explicit SceneRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sf
