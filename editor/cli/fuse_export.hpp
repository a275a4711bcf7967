// editor/cli/fuse_export.hpp: `sketchform export FILE --fuse -o OUT.obj|OUT.glb` (issue 15): the visible
// components fused into one closed mesh (io/fused.hpp, surface/fuse.hpp) and written, for one pose or
// for each frame of --frames A-B. Part of runExport (cli/commands.hpp), which calls these two.
#pragma once

#include "cli/commands.hpp"

#include <sketchform/scene/document.hpp>

#include <iosfwd>

namespace sf::cli {

// What can be refused before the project is read (exit 2, nothing written): an output extension other
// than .obj or .glb (none at all is OBJ, as for export; a folder, with --frames, gets .obj files),
// .gltf included (a fused mesh is one small file: .glb).
int checkFusedExport(const ExportOptions& options, std::ostream& err);

// Fuses and writes `document` (already loaded, --subdivide applied): without --frame or --frames the
// saved scene, with --frame N the pose at N, with --frames A-B (and --chunk, --skip-existing) one file
// per frame, named as export names OBJ frames (sequenceFramePath) with the output's extension. Prints
// one line per file. Exit 2 for a bad --voxel for this model (over the memory budget) or an empty or
// fully hidden scene; 1 when a component fails to generate (the rest is fused and written), when fusing
// fails, or when a file cannot be written (frames written before stay).
int runFusedExport(const ExportOptions& options, const Document& document, std::ostream& out,
                   std::ostream& err);

}  // namespace sf::cli
