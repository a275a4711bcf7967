// sketchform/io/fused.hpp: a document's visible components fused into one closed mesh
// (surface/fuse.hpp) and written as Wavefront OBJ or binary glTF (issue 15, `export --fuse`).
//
// Who may include: io and the modules above it (editor, cli).
//
// What is fused: every visible component (hidden ones are left out; their visible children stay, as in
// the OBJ export), generated at its own subdivision level, with its world transform; or, given `only`,
// just those components (the editor's selection), visible or not. A component that fails to generate
// is left out and named in the report's errors (the rest is still fused). A document with no component,
// or none visible, or none that generates, is an error that says which.
//
// What is written, in world space and model units, one object:
// - OBJ: `o Fused`, one `v x y z r g b` per vertex (its position and its colour as linear RGB 0..1, the
//   numbers the Document and glTF's COLOR_0 hold; Blender 3.4+ imports them as a colour attribute),
//   one `vn` per vertex, then one `f v//vn ...` per quad and per triangle, counter-clockwise from
//   outside, 1-based. No texture coordinates and no material library: the colours are per vertex.
// - glTF (.glb only): one node "Fused", one mesh of triangles (each quad split along its 0-2 diagonal)
//   with POSITION, NORMAL and COLOR_0 (float VEC3, linear RGB) and 16-bit indices up to 65,535 vertices
//   (32-bit beyond), one single-sided material of white base colour (so COLOR_0 is the colour),
//   metallic 0, roughness 0.6 as the component export's. It passes the Khronos glTF validator.
// Both are written atomically (io/atomic_file.hpp): a failed export leaves what was there.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>
#include <sketchform/surface/fuse.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sf {

struct FuseReport {
    FusedMesh mesh;
    std::size_t components = 0;       // fused
    std::size_t hidden = 0;           // left out for being hidden (none when `only` is given)
    std::vector<std::string> errors;  // "name: message" for each component that failed to generate
};

// Fuses `document` (see the top of this file). `only`, when not null, names the components to fuse.
// `kind`, when given, says why it failed (surface/fuse.hpp; NothingToFuse for an empty scene, all hidden,
// or none generating).
[[nodiscard]] Result<FuseReport> fuseDocument(const Document& document, const FuseParams& params = {},
                                              const std::vector<ComponentId>* only = nullptr,
                                              FuseErrorKind* kind = nullptr);

// The OBJ text, and the binary glTF bytes, of a fused mesh (see above).
[[nodiscard]] std::string writeFusedObj(const FusedMesh& mesh);
[[nodiscard]] std::string writeFusedGlb(const FusedMesh& mesh, const std::string& generator = "Sketchform");

// Whether `path` ends in an extension the fused export writes: .obj or .glb (any case).
[[nodiscard]] bool fusedExtensionSupported(const std::filesystem::path& path);

// writeFusedObj or writeFusedGlb by `path`'s extension (.obj or .glb, any case; anything else is an
// error naming both), atomically.
[[nodiscard]] Result<void> writeFused(const FusedMesh& mesh, const std::filesystem::path& path,
                                      const std::string& generator = "Sketchform");

}  // namespace sf
