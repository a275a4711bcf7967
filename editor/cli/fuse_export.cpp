// export --fuse: see fuse_export.hpp. The frame loop follows runExport's OBJ frames (same names, same
// --chunk and --skip-existing rules), with a fuse in place of the OBJ writer.
#include "cli/fuse_export.hpp"

#include "cli/progress.hpp"
#include "cli/sequence.hpp"

#include <sketchform/anim/evaluate.hpp>
#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/fused.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace sf::cli {
namespace fs = std::filesystem;
namespace {

std::string lowerExtension(const fs::path& path) {
    std::string e = path.extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

bool isFolder(const fs::path& output) {
    std::error_code ec;
    return output.string().ends_with('/') || fs::is_directory(output, ec);
}

// ".obj" or ".glb": what the files get (a folder or no extension: OBJ).
std::string fusedExtension(const fs::path& output) {
    if (isFolder(output)) return ".obj";
    const std::string e = lowerExtension(output);
    return e.empty() ? ".obj" : e;
}

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", s);
    return text;
}

// One fuse and one file. Returns the exit code; prints the "wrote" line when `say` is set.
// `wrote` says whether the file was written (components that failed to generate still let it be).
int fuseOne(const ExportOptions& options, const Document& document, const fs::path& path, bool say,
            std::ostream& out, std::ostream& err, bool& wrote, const std::string& where = {}) {
    wrote = false;
    FuseParams params;
    params.voxelSize = options.voxel.value_or(0.0f);
    params.smoothIterations = options.smooth.value_or(0);
    params.threads = options.threads ? static_cast<unsigned>(*options.threads) : 0u;
    const auto start = std::chrono::steady_clock::now();
    FuseErrorKind kind = FuseErrorKind::None;
    Result<FuseReport> report = fuseDocument(document, params, nullptr, &kind);
    if (!report) {
        err << "sketchform: " << where << report.error().message << '\n';
        // A voxel that does not suit the model is the command line's fault only when it was given.
        return kind == FuseErrorKind::Parameters && options.voxel ? kExitUsage : kExitFailure;
    }
    const FusedMesh& mesh = report->mesh;
    const std::string bytes = fusedExtension(options.output) == ".glb"
                                  ? writeFusedGlb(mesh, options.generator)
                                  : writeFusedObj(mesh);
    if (Result<void> written = writeFileAtomically(path, bytes); !written) {
        err << "sketchform: " << where << "cannot write '" << path.string()
            << "': " << written.error().message << '\n';
        return kExitFailure;
    }
    wrote = true;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const std::string& error : report->errors)
        err << "sketchform: " << where << "skipped " << error << '\n';
    if (say) {
        const std::size_t faces = mesh.faceCount();
        const double quadShare =
            faces > 0 ? 100.0 * static_cast<double>(mesh.quadCount()) / static_cast<double>(faces) : 0.0;
        char share[32];
        std::snprintf(share, sizeof share, "%.1f%%", quadShare);
        out << "wrote " << path.string() << ": " << report->components
            << (report->components == 1 ? " component" : " components") << " fused into one mesh of "
            << mesh.positions.size() << " vertices, " << mesh.quadCount() << " quads (" << share << " of "
            << faces << " faces), " << mesh.triangleCount() << " triangles; voxel size " << mesh.voxelSize
            << (options.voxel ? "" : " (default)");
        if (mesh.shells > 0) out << "; " << mesh.shells << " open as shells";
        if (report->hidden > 0) out << "; " << report->hidden << " hidden left out";
        out << "; " << seconds(elapsed) << '\n';
    }
    return report->errors.empty() ? kExitOk : kExitFailure;
}

}  // namespace

int checkFusedExport(const ExportOptions& options, std::ostream& err) {
    if (isFolder(options.output) && !options.frames) {
        err << "sketchform: cannot write the fused mesh to the folder '" << options.output.string()
            << "' without --frames; name a file (OUT.obj or OUT.glb)\n";
        return kExitUsage;
    }
    const std::string e = fusedExtension(options.output);
    if (e != ".obj" && e != ".glb") {
        err << "sketchform: cannot write a fused mesh to '" << options.output.string()
            << "': --fuse writes .obj (Wavefront OBJ with vertex colours) or .glb (binary glTF)\n";
        return kExitUsage;
    }
    return kExitOk;
}

int runFusedExport(const ExportOptions& options, const Document& document, std::ostream& out,
                   std::ostream& err) {
    std::error_code ec;
    const std::string extension = fusedExtension(options.output);
    if (!options.frames) {
        bool wrote = false;
        if (!options.frame) return fuseOne(options, document, options.output, true, out, err, wrote);
        Result<PosedDocument> posed = poseAt(document, *options.frame);
        if (!posed) {
            err << "sketchform: " << posed.error().message << '\n';
            return kExitFailure;
        }
        int code = kExitOk;
        for (const std::string& error : posed->errors) {
            err << "sketchform: skipped " << error << '\n';
            code = kExitFailure;
        }
        return std::max(code, fuseOne(options, posed->document, options.output, true, out, err, wrote));
    }

    if (options.output.string().ends_with('/') && !fs::is_directory(options.output, ec)) {
        fs::create_directories(options.output, ec);
        if (ec) {
            err << "sketchform: cannot create the folder '" << options.output.string()
                << "': " << ec.message() << '\n';
            return kExitFailure;
        }
    }
    const SequencePlan plan = planSequence(options.output, options.file, *options.frames, options.chunk,
                                           options.skipExisting, extension);
    const FrameRange range = plan.part;
    const int widest = plan.widest;
    const std::vector<int>& todo = plan.todo;
    const std::size_t skipped = plan.skipped;
    int code = kExitOk;
    std::size_t written = 0;
    const auto start = std::chrono::steady_clock::now();
    {
        ProgressBar bar(err, options.progress, "fuse", todo.size());
        for (const int frame : todo) {
            const fs::path path = sequenceFramePath(options.output, options.file, frame, widest, extension);
            if (fs::equivalent(options.file, path, ec)) {
                bar.finish();
                err << "sketchform: refusing to write '" << path.string() << "': it is the input project\n";
                return kExitUsage;
            }
            const std::string where = "frame " + std::to_string(frame) + ": ";
            Result<PosedDocument> posed = poseAt(document, static_cast<float>(frame));
            if (!posed) {
                bar.finish();
                err << "sketchform: " << where << posed.error().message << '\n';
                return kExitFailure;
            }
            if (!posed->errors.empty()) bar.finish();
            for (const std::string& error : posed->errors) {
                err << "sketchform: " << where << "skipped " << error << '\n';
                code = kExitFailure;
            }
            bool wrote = false;
            const int one = fuseOne(options, posed->document, path, false, out, err, wrote, where);
            if (!wrote) {
                bar.finish();
                err << "sketchform: stopped at frame " << frame << " (" << written
                    << " earlier frames were written)\n";
                return one;
            }
            code = std::max(code, one);
            ++written;
            bar.update(written);
        }
    }
    if (written == 0) {
        out << "wrote no frames: all " << skipped << " frames of " << range.first << "-" << range.last
            << " already exist\n";
        return code;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out << "wrote " << written << (written == 1 ? " fused frame: " : " fused frames: ")
        << sequenceFramePath(options.output, options.file, todo.front(), widest, extension).string();
    if (written > 1)
        out << " to "
            << sequenceFramePath(options.output, options.file, todo.back(), widest, extension).string();
    if (options.chunk) out << ", part " << options.chunk->index << " of " << options.chunk->count;
    if (skipped > 0) out << ", " << skipped << " already there";
    out << "; " << seconds(elapsed) << '\n';
    return code;
}

}  // namespace sf::cli
