// sketchform/io/obj.hpp: Wavefront OBJ export.
//
// One `o` object per visible component (named after it), with world transforms applied (normals by the
// inverse transpose), quads and n-gon caps kept as they are (not triangulated), normals and UVs. Each
// ring writes pointsPerRing + 1 texture coordinates so the UV seam at v = 1 is not folded back to 0.
// Components whose generation fails are skipped and reported in `ObjExportReport::errors`. Written
// atomically (io/atomic_file.hpp).
//
// Details an importer or a test can rely on:
// - Hidden components (visible == false) are left out; their visible children are still written.
// - Object names are the component's name with whitespace, control characters and '#' replaced by
//   '_' ("component_<id>" for an empty name); names are not made unique.
// - Per object: one `v` and one `vn` line per welded vertex (geometry/mesh.hpp: a pole is one vertex,
//   a closed profile's repeated ring is its first; MeshTopology::weldedVertexCount of them, in grid
//   order), then one more `vn` per cap (its flat, outward normal), rings * (pointsPerRing + 1) `vt`
//   lines (per corner: a pole's fan triangles and the seams keep their own), and one `f` line per
//   quad, per pole triangle and per cap as `f v/vt/vn ...` with 1-based indices counted across the
//   whole file. A component closed at both ends (caps or poles) or a closed profile is a closed
//   2-manifold: no boundary edge, no two `v` at one position.
// - A component with a colour gradient (generate/params.hpp, AlongParams::colours) writes each `v` as
//   `v x y z r g b`: its vertex colour (Mesh::colours) times the component's colour, linear RGB 0..1,
//   the colour Sketchform draws. Others write plain `v x y z`.
// - Faces are counter-clockwise seen from outside, also under a mirroring (negative-scale) transform.
// - A component with a subdivision level (scene/document.hpp; a mirror takes its source's) is written
//   subdivided (surface/subdivide.hpp): quads only, one `v` and `vn` per vertex, one `vt` per distinct
//   UV corner (the seams and poles split), no caps of their own.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sf {

struct ObjExportReport {
    std::size_t objects = 0;
    std::size_t vertices = 0;
    std::size_t faces = 0;
    std::vector<std::string> errors;        // "name: message" for each component that could not be generated
    std::filesystem::path materialLibrary;  // the .mtl file exportObj wrote beside the OBJ
};

// The OBJ text for a document. `report`, when given, is overwritten with what was written and with the
// components that failed. Numbers are written in the shortest form that reads back as the same float.
// With a `materialLibrary` file name, the text starts with `mtllib` and each object names its material
// (`usemtl <object name>_<id>`), as written by writeMtl.
[[nodiscard]] std::string writeObj(const Document& document, ObjExportReport* report = nullptr,
                                   const std::string& materialLibrary = {});

// The MTL text: one material per visible component, its colour as the diffuse colour (Kd).
[[nodiscard]] std::string writeMtl(const Document& document);

// writeMtl to `path` with the extension .mtl, then writeObj (naming that library) to `path`, both
// atomically without a backup. Fails only when the file cannot be written;
// components that could not be generated are listed in the report's errors.

[[nodiscard]] Result<ObjExportReport> exportObj(const Document& document, const std::filesystem::path& path);

}  // namespace sf
