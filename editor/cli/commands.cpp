// The subcommands share three steps: load (or say why not), summarise (generate every component once,
// in its local frame, and measure it in world space), export (sf::exportObj). `sketchform FILE` is
// info followed by export, so both reuse one loaded Document instead of reading the file twice.
#include "cli/commands.hpp"

#include "app/reference.hpp"
#include "cli/args.hpp"
#include "cli/fuse_export.hpp"
#include "cli/progress.hpp"
#include "cli/sequence.hpp"

#include <sketchform/anim/evaluate.hpp>

#include <sketchform/geometry/mesh.hpp>
#include <sketchform/io/gltf.hpp>
#include <sketchform/io/obj.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/scene/document.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#ifndef SKETCHFORM_SOURCE_DIR
#error "SKETCHFORM_SOURCE_DIR must name the source tree (set by editor/CMakeLists.txt)"
#endif

namespace sf::cli {
namespace fs = std::filesystem;
namespace {

// Component names come from files, so a newline or escape sequence in one must not be able to forge
// extra lines or garble the terminal: print them quoted, with control characters escaped.
std::string quotedName(const std::string& name) {
    std::string out = "\"";
    for (const char c : name) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (byte < 0x20 || byte == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned>(byte));
            out += escaped;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string formatPoint(glm::vec3 p) {
    // Values that round to zero print as 0.000, not -0.000, so a symmetric model reads symmetric.
    auto clean = [](float v) { return std::fabs(v) < 0.0005f ? 0.0 : static_cast<double>(v); };
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", clean(p.x), clean(p.y), clean(p.z));
    return text;
}

std::string formatBounds(const Bounds& bounds) {
    return bounds.empty ? std::string("empty") : formatPoint(bounds.lo) + " to " + formatPoint(bounds.hi);
}

void extend(Bounds& bounds, const Bounds& other) {
    if (other.empty) {
        return;
    }
    if (bounds.empty) {
        bounds = other;
        return;
    }
    bounds.lo = glm::min(bounds.lo, other.lo);
    bounds.hi = glm::max(bounds.hi, other.hi);
}

// World bounds from the transformed vertices, not the transformed local box: a rotated box's corners
// overstate the extent, and the figure is meant for checking where a model really is.
Bounds worldBounds(const Mesh& mesh, const glm::mat4& world) {
    Bounds bounds;
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 w(world * glm::vec4(p, 1.0f));
        if (bounds.empty) {
            bounds.lo = bounds.hi = w;
            bounds.empty = false;
        } else {
            bounds.lo = glm::min(bounds.lo, w);
            bounds.hi = glm::max(bounds.hi, w);
        }
    }
    return bounds;
}

// validateComponent() starts its message with the component's name; the row already shows it.
std::string withoutNamePrefix(const std::string& message, const std::string& name) {
    const std::string prefix = name + ": ";
    return !name.empty() && message.starts_with(prefix) ? message.substr(prefix.size()) : message;
}

// The loader and the file writer usually name the path in their own message; say it once.
std::string aboutFile(const char* action, const fs::path& file, const std::string& message) {
    const std::string name = file.string();
    return message.find(name) != std::string::npos ? message
                                                   : std::string(action) + " '" + name + "': " + message;
}

std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

Result<Document> load(const fs::path& file) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (!fs::exists(status)) {
        return fail("cannot open '", file.string(), "': no such file");
    }
    if (fs::is_directory(status)) {
        return fail("cannot open '", file.string(), "': it is a directory, not a project file");
    }
    Result<Document> document = loadProject(file);
    if (!document) {
        return Error{aboutFile("cannot load", file, document.error().message)};
    }
    return document;
}

// Prints the info table; returns how many components failed to generate.
std::size_t printSummary(const fs::path& file, const Document& document, std::ostream& out) {
    const std::vector<Component>& components = document.components();
    out << file.string() << ": " << plural(components.size(), "component", "components") << '\n';

    std::size_t failed = 0;
    std::size_t totalVertices = 0;
    std::size_t totalFaces = 0;
    Bounds total;
    Mesh mesh, subdivided;  // reused: generateComponent keeps its storage between components
    for (const Component& component : components) {
        out << "  [" << component.id << "] " << quotedName(component.name) << ' ' << toString(component.kind);
        if (component.parent != kNoComponent) {
            out << ", child of [" << component.parent << ']';
        }
        if (component.mirrorOf != kNoComponent) {
            out << ", mirror of [" << component.mirrorOf << "] across "
                << "xyz"[component.mirrorAxis % 3];
        }
        if (!component.visible) {
            out << ", hidden";
        }
        out << ": ";

        Result<void> generated = validateComponent(component);
        if (generated) {
            generated = generateComponent(component, mesh);
        }
        // At the level the component is drawn and exported at; the counts are the OBJ export's.
        if (generated && component.subdivision > 0) {
            generated = subdivide(mesh, component.subdivision, subdivided);
            if (generated) std::swap(mesh, subdivided);
        }
        if (!generated) {
            ++failed;
            out << "error: " << withoutNamePrefix(generated.error().message, component.name) << '\n';
            continue;
        }
        const Bounds bounds = worldBounds(mesh, document.worldMatrix(component.id));
        // A subdivided mesh counts its vertices as written (welded); a ring mesh its grid, as before.
        const std::size_t vertices =
            component.subdivision > 0 ? mesh.topology->weldedVertexCount() : mesh.vertexCount();
        totalVertices += vertices;
        totalFaces += mesh.faceCount();
        extend(total, bounds);
        out << vertices << " vertices, " << mesh.faceCount() << " faces";
        if (component.subdivision > 0) out << " (subdivision " << int{component.subdivision} << ')';
        out << ", bounds " << formatBounds(bounds) << '\n';
    }

    out << "total: " << plural(components.size(), "component", "components");
    if (failed > 0) {
        out << " (" << failed << " failed)";
    }
    out << ", " << totalVertices << " vertices, " << totalFaces << " faces, bounds " << formatBounds(total)
        << '\n';
    // The pictures under the canvas (issue 17): no part of the model, so one that cannot be read is said
    // and is no failure.
    std::error_code ec;
    const fs::path folder = fs::absolute(file, ec).parent_path();
    for (std::size_t v = 0; v < kReferenceViewCount; ++v) {
        const ReferenceImage& image = document.references().views[v];
        if (image.empty()) continue;
        const Result<editor::ReferenceSize> size = editor::referenceSize(image.path);
        out << "reference "
            << editor::describeReference(static_cast<ReferenceView>(v), image, folder,
                                         size ? &*size : nullptr,
                                         size ? std::string_view() : std::string_view(size.error().message))
            << '\n';
    }
    return failed;
}

int reportFailedComponents(std::size_t failed, std::size_t count, std::ostream& err) {
    if (failed == 0) {
        return kExitOk;
    }
    err << "sketchform: " << failed << " of " << plural(count, "component", "components")
        << " failed to generate (see the errors above)\n";
    return kExitFailure;
}

int exportDocument(const fs::path& input, const Document& document, const fs::path& output, std::ostream& out,
                   std::ostream& err) {
    std::error_code ec;
    // Only an existing output can be the input; this keeps `export a.sketchform -o a.sketchform` from
    // replacing a project with its OBJ.
    if (fs::equivalent(input, output, ec)) {
        err << "sketchform: refusing to write '" << output.string() << "': it is the input project\n";
        return kExitUsage;
    }
    if (fs::is_directory(output, ec)) {
        err << "sketchform: cannot write '" << output.string() << "': it is a directory\n";
        return kExitFailure;
    }
    Result<ObjExportReport> report = exportObj(document, output);
    if (!report) {
        err << "sketchform: " << aboutFile("cannot write", output, report.error().message) << '\n';
        return kExitFailure;
    }
    const std::size_t hidden =
        static_cast<std::size_t>(std::count_if(document.components().begin(), document.components().end(),
                                               [](const Component& c) { return !c.visible; }));
    out << "wrote " << output.string() << ": " << plural(report->objects, "object", "objects") << ", "
        << report->vertices << " vertices, " << report->faces << " faces";
    if (hidden > 0) {
        out << " (" << plural(hidden, "hidden component", "hidden components") << " left out)";
    }
    out << "; colours in " << report->materialLibrary.filename().string() << '\n';
    for (const std::string& error : report->errors) {
        err << "sketchform: skipped " << error << '\n';
    }
    return report->errors.empty() ? kExitOk : kExitFailure;
}

}  // namespace

fs::path defaultScenePath() {
    const fs::path fromSource = fs::path(SKETCHFORM_SOURCE_DIR) / "assets" / "default.sketchform";
    const fs::path fromWorkingDir = fs::path("assets") / "default.sketchform";
    std::error_code ec;
    if (fs::exists(fromSource, ec)) {
        return fromSource;
    }
    if (fs::exists(fromWorkingDir, ec)) {
        return fromWorkingDir;
    }
    return fromSource;
}

int runInfo(const fs::path& file, std::ostream& out, std::ostream& err) {
    Result<Document> document = load(file);
    if (!document) {
        err << "sketchform: " << document.error().message << '\n';
        return kExitFailure;
    }
    const std::size_t failed = printSummary(file, *document, out);
    return reportFailedComponents(failed, document->size(), err);
}

namespace {

std::string lowerExtension(const fs::path& path) {
    std::string e = path.extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

int exportGltfFile(const ExportOptions& options, const Document& document, std::ostream& out,
                   std::ostream& err) {
    GltfOptions gltf;
    gltf.frame = options.frame;
    if (options.frames) gltf.frames = GltfFrameRange{options.frames->first, options.frames->last};
    if (options.tolerance) gltf.tolerance = {*options.tolerance, options.toleranceRelative};
    gltf.threads = options.threads ? static_cast<unsigned>(*options.threads)
                                   : std::max(1u, std::thread::hardware_concurrency());
    gltf.generator = options.generator;
    gltf.animationName = options.file.stem().string();
    Result<GltfExportReport> report = exportGltf(document, options.output, gltf);
    if (!report) {
        err << "sketchform: " << report.error().message << '\n';
        return kExitFailure;
    }
    out << "wrote " << options.output.string() << ": " << plural(report->nodes, "node", "nodes") << ", "
        << plural(report->meshes, "mesh", "meshes") << ", " << report->vertices << " vertices, "
        << report->triangles << " triangles";
    if (report->frames > 1) {
        out << "; " << plural(report->frames, "frame", "frames") << " as "
            << plural(report->channels, "animation channel", "animation channels") << " and "
            << plural(report->morphTargets, "morph target", "morph targets");
    }
    out << "; " << report->bytes << " bytes";
    if (!report->binary.empty()) out << " with " << report->binary.filename().string();
    out << '\n';
    for (const std::string& error : report->errors) err << "sketchform: skipped " << error << '\n';
    for (const std::string& warning : report->warnings) err << "sketchform: warning: " << warning << '\n';
    return report->errors.empty() ? kExitOk : kExitFailure;
}

}  // namespace

int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err) {
    const std::string extension = lowerExtension(options.output);
    const bool gltf = extension == ".glb" || extension == ".gltf";
    std::error_code ec;
    // Only an existing output can be the input; said before anything else about the output.
    if (fs::equivalent(options.file, options.output, ec)) {
        err << "sketchform: refusing to write '" << options.output.string() << "': it is the input project\n";
        return kExitUsage;
    }
    if (options.fuse) {
        if (const int code = checkFusedExport(options, err); code != kExitOk) return code;
        Result<Document> document = load(options.file);
        if (!document) {
            err << "sketchform: " << document.error().message << '\n';
            return kExitFailure;
        }
        if (options.subdivide) setSubdivisionEverywhere(*document, *options.subdivide);
        return runFusedExport(options, *document, out, err);
    }
    const bool folder = options.output.string().ends_with('/') || fs::is_directory(options.output, ec);
    // No extension is an OBJ (as it always was, and the OUT_0001 names of --frames); another one is a
    // format export does not know.
    if (!gltf && !folder && !extension.empty() && extension != ".obj") {
        err << "sketchform: cannot tell what to write to '" << options.output.string()
            << "': export writes .obj (Wavefront OBJ), .glb or .gltf (glTF 2.0)\n";
        return kExitUsage;
    }
    if (!gltf && options.tolerance) {
        err << "sketchform: option --tolerance is only for glTF export (-o OUT.glb or OUT.gltf)\n";
        return kExitUsage;
    }
    if (gltf && (options.chunk || options.skipExisting)) {
        err << "sketchform: a glTF file holds the whole animation, so it cannot be made in parts; --chunk "
               "and --skip-existing are for numbered OBJ frames (-o DIR/ or OUT.obj)\n";
        return kExitUsage;
    }
    Result<Document> document = load(options.file);
    if (document && options.subdivide) setSubdivisionEverywhere(*document, *options.subdivide);
    if (document && gltf) return exportGltfFile(options, *document, out, err);
    if (!document) {
        err << "sketchform: " << document.error().message << '\n';
        return kExitFailure;
    }
    // Poses the document at a frame; evaluation errors are reported like generation errors.
    // `bar`, when drawn, is erased before a message so the two do not share a line.
    auto pose = [&](float frame, int& code, ProgressBar* bar = nullptr) -> std::optional<Document> {
        Result<PosedDocument> posed = poseAt(*document, frame);
        if (bar && (!posed || !posed->errors.empty())) bar->finish();
        if (!posed) {
            err << "sketchform: " << posed.error().message << '\n';
            code = kExitFailure;
            return std::nullopt;
        }
        for (const std::string& error : posed->errors) {
            err << "sketchform: skipped " << error << '\n';
            code = kExitFailure;
        }
        return std::move(posed->document);
    };

    if (!options.frames) {
        int code = kExitOk;
        if (!options.frame) return exportDocument(options.file, *document, options.output, out, err);
        std::optional<Document> posed = pose(*options.frame, code);
        if (!posed) return code;
        return std::max(code, exportDocument(options.file, *posed, options.output, out, err));
    }

    if (options.output.string().ends_with('/') && !fs::is_directory(options.output, ec)) {
        fs::create_directories(options.output, ec);
        if (ec) {
            err << "sketchform: cannot create the folder '" << options.output.string()
                << "': " << ec.message() << '\n';
            return kExitFailure;
        }
    }
    // --skip-existing: an .obj is complete once it exists (its .mtl is written first, and each file is
    // renamed into place whole), so a resumed run only makes the missing ones.
    const SequencePlan plan = planSequence(options.output, options.file, *options.frames, options.chunk,
                                           options.skipExisting, ".obj");
    const FrameRange range = plan.part;
    const int widest = plan.widest;
    const std::vector<int>& todo = plan.todo;
    const std::size_t skipped = plan.skipped;
    int code = kExitOk;
    std::size_t written = 0;
    ObjExportReport last;
    {
        ProgressBar bar(err, options.progress, "export", todo.size());
        for (const int frame : todo) {
            const fs::path path = sequenceFramePath(options.output, options.file, frame, widest);
            if (fs::equivalent(options.file, path, ec)) {
                err << "sketchform: refusing to write '" << path.string() << "': it is the input project\n";
                return kExitUsage;
            }
            std::optional<Document> posed = pose(static_cast<float>(frame), code, &bar);
            if (!posed) return code;
            Result<ObjExportReport> report = exportObj(*posed, path);
            if (!report) {
                bar.finish();
                err << "sketchform: frame " << frame << ": "
                    << aboutFile("cannot write", path, report.error().message) << " (" << written
                    << " earlier frames were written)\n";
                return kExitFailure;
            }
            if (!report->errors.empty()) bar.finish();
            for (const std::string& error : report->errors) {
                err << "sketchform: frame " << frame << ": skipped " << error << '\n';
                code = kExitFailure;
            }
            last = std::move(*report);
            ++written;
            bar.update(written);
        }
    }
    if (written == 0) {
        out << "wrote no frames: all " << plural(skipped, "frame", "frames") << " of " << range.first << "-"
            << range.last << " already exist in "
            << sequenceFramePath(options.output, options.file, range.first, widest).parent_path().string()
            << '\n';
        return code;
    }
    out << "wrote " << plural(written, "frame", "frames") << ": "
        << sequenceFramePath(options.output, options.file, todo.front(), widest).string();
    if (written > 1)
        out << " to " << sequenceFramePath(options.output, options.file, todo.back(), widest).string();
    out << " (each with its .mtl)";
    if (options.chunk) out << ", part " << options.chunk->index << " of " << options.chunk->count;
    if (skipped > 0) out << ", " << skipped << " already there";
    out << "; frame " << todo.back() << ": " << plural(last.objects, "object", "objects") << ", "
        << last.vertices << " vertices, " << last.faces << " faces\n";
    return code;
}

}  // namespace sf::cli
