// editor/cli/commands.hpp: the headless subcommands of `sketchform`. They read and write files and
// print text; they never touch GLFW, Vulkan or a display, so they run on machines without one.
//
// Every function prints results to `out` and problems to `err` (each problem one line starting with
// "sketchform: "), and returns the process exit code (kExitOk, kExitFailure or kExitUsage, see
// args.hpp). None throws for bad files, unwritable paths or components that fail to generate.
#pragma once

#include "cli/args.hpp"
#include "cli/sequence.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace sf::cli {

// `sketchform info FILE`: one line per component (id, quoted name, kind, parent, visibility, vertex
// and face counts, world-space bounds, or the generation error), then a total line. Exit 1 when the file
// cannot be loaded or any component fails to generate.
int runInfo(const std::filesystem::path& file, std::ostream& out, std::ostream& err);

struct ExportOptions {
    std::filesystem::path file;
    std::filesystem::path output;
    std::optional<float> frame;        // --frame N: the scene posed at frame N (anim/evaluate.hpp, poseAt)
    std::optional<FrameRange> frames;  // --frames A-B: one file per whole frame (glTF: one animated file)
    std::optional<Chunk> chunk;        // OBJ frames: only this part of `frames` (file names as for all)
    bool skipExisting = false;         // OBJ frames: leave the frames whose .obj exists
    std::optional<int> threads;        // glTF: sampling workers; absent: the machine's cores
    bool progress = false;             // draw a progress bar on `err` (a terminal)
    std::optional<float> tolerance;    // glTF only: --tolerance, model units or (relative) a fraction
    bool toleranceRelative = false;
    std::string generator = "Sketchform";  // glTF asset.generator ("Sketchform <version>")
    std::optional<int> subdivide;          // --subdivide N: every component at subdivision level N
    bool fuse = false;                     // --fuse: one closed mesh (cli/fuse_export.hpp)
    std::optional<float> voxel;            // --voxel SIZE (with fuse)
    std::optional<int> smooth;             // --smooth ITER (with fuse)
};

// `sketchform export FILE -o OUT`: writes the visible components as OBJ (sf::exportObj, atomic) and
// prints what was written. Components that fail to generate (or to evaluate at the frame) are skipped,
// named on `err`, and make the exit code 1 although the file is written. Nothing is written when FILE
// cannot be loaded. Refuses (exit 2) an output path that is the input file.
//
// With --frames A-B, frame f goes to <dir>/<name>_<f>.obj (and its .mtl), f zero-padded to 4 digits (or
// more when the range needs them): when OUT is an existing directory or ends in '/' (created if
// missing), <dir> is OUT and <name> the project's stem; otherwise <dir>/<name> is OUT without its
// extension. Each file is written atomically, in frame order; on a write error the export stops there,
// keeping the files already written, and says which frame failed.
//
// OUT ending in .glb or .gltf (any case) writes glTF instead (sf::exportGltf): without --frame or
// --frames an animated project's whole timeline, with --frames A-B those frames (inside the timeline)
// in one animated file, with --frame N the pose at N. An extension other than .obj, .glb and .gltf is
// refused (exit 2; none at all is OBJ), as is --tolerance for OBJ; a bad --frames range for glTF and an
// unwritable path are exit 1 with nothing written.
//
// With --fuse, runFusedExport (cli/fuse_export.hpp) writes the one fused mesh instead.
int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err);

// The default scene: <source dir>/assets/default.sketchform when that exists (the source dir is baked in
// at build time), else ./assets/default.sketchform (a copied build run from a checkout). Returns the
// first candidate that exists, or the source-dir one when neither does, so the error names it.
[[nodiscard]] std::filesystem::path defaultScenePath();

}  // namespace sf::cli
