// sketchform/io/gltf.hpp: glTF 2.0 export, binary (.glb) or JSON with a .bin beside it (.gltf), of a
// document and, when it is animated, its timeline as glTF animation.
//
// Who may include: io and the modules above it (editor, cli).
//
// What is written (units: model units; glTF's +y up is Sketchform's +y up, so no axis is converted):
// - One node per component, named after it, in the Document's hierarchy, with the component's own
//   transform as TRS. A mirror is a root node whose TRS is its reflected world matrix (one negative
//   scale), drawing its source's accessors with its own material; glTF clients flip the winding of
//   nodes with a negative determinant, so the faces stay counter-clockwise from outside.
// - One mesh per component: the triangles the renderer draws (quads split, caps ear-clipped), with
//   POSITION, NORMAL, TEXCOORD_0 and 16-bit indices when the mesh has at most 65,535 vertices (32-bit
//   otherwise). Each ring gets one more vertex at v = 1 (the UV seam) and each cap its own vertices with
//   the cap's flat normal, as in the OBJ export. One metallic-roughness material per component: its
//   colour (linear RGB) as the base colour, double-sided unless both ends are capped. A component with a
//   colour gradient (generate/params.hpp, AlongParams::colours) also has COLOR_0 (float RGB, its
//   Mesh::colours), which glTF multiplies by the base colour, as Sketchform draws it.
// - Animated (more than one frame): whole frames sampled from the Evaluator, the evaluation the renderer
//   draws. Frame f is at time (f - first) / framesPerSecond seconds.
//   - A transform that changes gets translation / rotation / scale channels (LINEAR, one key a frame);
//     a static component has no channels at all.
//   - Shape: a stretch of frames with one topology is one mesh with morph targets and a weights channel.
//     Linear blending between consecutive key frames reproduces every frame's positions within the
//     tolerance (in the component's own frame); the first key is the base mesh, each later key one
//     target (none when it equals the base or the key before it). A component that only moves has none.
//   - Visibility, and a topology that changes between stretches: each stretch is then a child node
//     ("<name> [frames A-B]") whose scale switches between 1 and 0 (STEP, half a frame before the
//     frame that switches, so a player sampling at the frame's time never lands on the wrong side).
//   - Colour is the first frame's (core glTF cannot animate it); so is a gradient's COLOR_0 within each
//     stretch (morph targets move positions and normals only).
// - A component that fails to generate (or evaluate) at a frame shows its last good mesh there, as the
//   renderer does; one that never generates is a node without a mesh. Each failure is one line in the
//   report's errors ("frame F: name: message"). Hidden components' visible children still show.
//
// Memory: the output buffer plus, per animated component, the frames since its last key (capped at
// kMaxPendingFrameBytes in all; a stretch that reaches the cap gets a key there). Never all frames.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sf {

// Whole frames first..last, both included.
struct GltfFrameRange {
    int first = 0;
    int last = 0;
};

// The morph-fitting tolerance: `value` model units (in the component's own frame), or with `relative`
// that fraction of each component's largest extent (the largest side of the local bounds of the first
// frame of each stretch of one topology). Must be finite and positive (relative: at most 1).
struct GltfTolerance {
    float value = 0.001f;  // the default: 0.1 % of each component's largest extent
    bool relative = true;
};

struct GltfOptions {
    // What to write: the still at `frame`; else the frames of `frames` (inside the timeline); else,
    // for an animated document, the whole timeline; else the saved scene. A range of one frame is a still.
    std::optional<float> frame;
    std::optional<GltfFrameRange> frames;
    GltfTolerance tolerance;
    unsigned threads = 1;                    // Evaluator threads; the output does not depend on them
    std::string generator = "Sketchform";    // asset.generator
    std::string animationName = "timeline";  // the glTF animation's name (the CLI: the project's name)
};

inline constexpr std::size_t kMaxPendingFrameBytes = std::size_t{256} << 20;
// The most frames one file animates (float seconds stay well apart at 24 frames/s up to here).
inline constexpr std::size_t kMaxGltfFrames = 1'000'000;

struct GltfExportReport {
    std::size_t nodes = 0;
    std::size_t meshes = 0;
    std::size_t vertices = 0;   // of every mesh, in the glTF layout (seam and cap vertices included)
    std::size_t triangles = 0;  // of every mesh
    std::size_t morphTargets = 0;
    std::size_t channels = 0;           // animation channels
    std::size_t frames = 1;             // frames sampled
    std::size_t bytes = 0;              // the file's size (.glb), or the .gltf's and the .bin's together
    std::size_t peakPendingBytes = 0;   // the most bytes of frames held for morph fitting at once
    std::vector<std::string> errors;    // components left out (in part): "frame F: name: message"
    std::vector<std::string> warnings;  // written, but not exactly (a sheared mirror)
    std::filesystem::path binary;       // the .bin written beside a .gltf; empty for .glb
};

// The options' own errors (tolerance, a range outside the timeline or backwards), checked before
// anything is evaluated; the message names the option.
[[nodiscard]] Result<void> validateGltfOptions(const Document& document, const GltfOptions& options);

// Writes `document` to `path`: binary glTF when it ends in .glb, JSON glTF plus <stem>.bin beside it when
// it ends in .gltf (case-insensitive); any other extension is an error. Written atomically: for .gltf both
// files are written and flushed under staging names before the .bin and then the .gltf replace what was
// there, so a failed export leaves the previous files (or nothing) behind. Fails for bad options, more than
// kMaxGltfFrames frames, an unwritable path or running out of memory; components that fail to generate are
// listed in the report's errors and the file is still written.
[[nodiscard]] Result<GltfExportReport> exportGltf(const Document& document, const std::filesystem::path& path,
                                                  const GltfOptions& options = {});

}  // namespace sf
