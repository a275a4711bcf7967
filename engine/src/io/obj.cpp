// Wavefront OBJ export (see io/obj.hpp for what is written). Numbers go through std::to_chars, which
// prints the shortest text that reads back as the same float: exact, and several times faster than
// iostreams or printf for meshes of millions of vertices.
#include "export_common.hpp"

#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/obj.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <new>

namespace sf {
namespace {

// Each line is formatted into a stack buffer and appended once: appending character by character to
// the (large) output string costs more than the number formatting itself.
class Line {
public:
    explicit Line(const char* tag) {
        while (*tag != '\0') put(*tag++);
    }
    Line& number(float value) {
        put(' ');
        end_ = std::to_chars(end_, text_ + kCapacity, value).ptr;
        return *this;
    }
    // One face corner, " v/vt/vn".
    Line& corner(std::size_t v, std::size_t vt, std::size_t vn) {
        put(' ');
        end_ = std::to_chars(end_, text_ + kCapacity, v).ptr;
        put('/');
        end_ = std::to_chars(end_, text_ + kCapacity, vt).ptr;
        put('/');
        end_ = std::to_chars(end_, text_ + kCapacity, vn).ptr;
        return *this;
    }
    void appendTo(std::string& out) {
        put('\n');
        out.append(text_, end_);
    }

private:
    // A float needs at most 15 characters and an index 20, so a line of 3 floats or 4 corners never
    // reaches the end; the check only keeps a mistake from writing past it.
    void put(char c) {
        if (end_ != text_ + kCapacity) *end_++ = c;
    }
    static constexpr std::size_t kCapacity = 256;
    char text_[kCapacity];
    char* end_ = text_;
};

void appendLine(std::string& out, const char* tag, float a, float b) {
    Line(tag).number(a).number(b).appendTo(out);
}

void appendLine(std::string& out, const char* tag, const glm::vec3& v) {
    Line(tag).number(v.x).number(v.y).number(v.z).appendTo(out);
}

// A `v` line; with the mesh's colour gradient (Mesh::colours), the common `v x y z r g b` extension that
// Blender, MeshLab and others read, its colour times the component's (the colour Sketchform draws).
void appendVertex(std::string& out, const glm::vec3& p, const Mesh& mesh, std::size_t k,
                  const glm::vec3& tint) {
    Line line("v");
    line.number(p.x).number(p.y).number(p.z);
    if (mesh.colours.size() == mesh.positions.size()) {
        const glm::vec3 c = mesh.colours[k] * tint;
        line.number(c.r).number(c.g).number(c.b);
    }
    line.appendTo(out);
}

// OBJ statements end at a newline and names end at whitespace, and '#' starts a comment, so those
// bytes become '_' (Blender would otherwise cut the name or misread the next line). Other bytes,
// UTF-8 included, pass through.
std::string objectName(const Component& component);

// One material per component, named after it and made unique by its id, holding its colour.
std::string materialName(const Component& component) {
    return objectName(component) + "_" + std::to_string(component.id);
}

std::string objectName(const Component& component) {
    std::string name = component.name;
    for (char& c : name) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte <= 0x20 || byte == 0x7f || c == '#') c = '_';
    }
    if (name.empty()) name = "component_" + std::to_string(component.id);
    return name;
}

struct Offsets {
    std::size_t v = 1;  // OBJ indices are 1-based and global across objects
    std::size_t vt = 1;
    std::size_t vn = 1;
};

// The `o` line, and the `usemtl` line when the file has materials.
void appendObjectHeader(std::string& out, const Component& component, bool withMaterial) {
    out += "o ";
    out += objectName(component);
    if (withMaterial) {
        out += "\nusemtl ";
        out += materialName(component);
    }
    out += '\n';
}

// A subdivided mesh (surface/subdivide.hpp): all quads, each corner its own UV, one `v` and `vn` per
// welded vertex (topology.welds), in order of their first corner.
bool appendSubdividedObject(std::string& out, const Mesh& mesh, const glm::mat4& world, const glm::vec3& tint,
                            Offsets& offsets, std::string& error, std::size_t& vertices) {
    const MeshTopology& topology = *mesh.topology;
    const std::size_t count = mesh.positions.size();
    if (topology.welds.size() != count || mesh.normals.size() != count || mesh.uvs.size() != count ||
        topology.quads.size() % 4 != 0) {
        error = "its subdivided mesh does not have one weld, normal and UV per corner";
        return false;
    }
    for (std::uint32_t index : topology.quads) {
        if (index >= count || topology.welds[index] >= count) {
            error = "its mesh has a face index out of range";
            return false;
        }
    }
    const glm::mat3 linear(world);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const bool mirrored = glm::determinant(linear) < 0.0f;
    std::vector<std::uint32_t> index(count, 0);
    std::size_t written = 0;
    for (std::size_t k = 0; k < count; ++k) {
        if (topology.welds[k] != k) continue;
        index[k] = static_cast<std::uint32_t>(written++);
        appendVertex(out, glm::vec3(world * glm::vec4(mesh.positions[k], 1.0f)), mesh, k, tint);
    }
    for (std::size_t k = 0; k < count; ++k) appendLine(out, "vt", mesh.uvs[k].x, mesh.uvs[k].y);
    for (std::size_t k = 0; k < count; ++k) {
        if (topology.welds[k] != k) continue;
        glm::vec3 n = normalMatrix * mesh.normals[k];
        const float length = glm::length(n);
        if (length > 0.0f) n /= length;
        appendLine(out, "vn", n);
    }
    for (std::size_t f = 0; f < topology.quads.size(); f += 4) {
        Line face("f");
        for (std::size_t c = 0; c < 4; ++c) {
            const std::uint32_t corner = topology.quads[f + (mirrored ? 3 - c : c)];
            const std::size_t vertex = index[topology.welds[corner]];
            face.corner(offsets.v + vertex, offsets.vt + corner, offsets.vn + vertex);
        }
        face.appendTo(out);
    }
    offsets.v += written;
    offsets.vt += count;
    offsets.vn += written;
    vertices = written;
    return true;
}

// Appends one component's object; false (with `error` set) if its mesh is not in the documented layout.
// `vertices` is set to the number of `v` lines written.
bool appendObject(std::string& out, const Component& component, const Mesh& mesh, const glm::mat4& world,
                  bool withMaterial, Offsets& offsets, std::string& error, std::size_t& vertices) {
    const MeshTopology& topology = *mesh.topology;
    if (!topology.welds.empty()) {
        appendObjectHeader(out, component, withMaterial);
        return appendSubdividedObject(out, mesh, world, component.colour, offsets, error, vertices);
    }
    const std::size_t perRing = topology.pointsPerRing;
    const std::size_t rings = topology.rings;
    const std::size_t count = rings * perRing;
    if (perRing < 3 || rings < 2 || mesh.positions.size() != count || mesh.normals.size() != count ||
        mesh.uvs.size() != count || topology.quads.size() % 4 != 0 || topology.fans.size() % 3 != 0) {
        error = "its mesh does not have rings x points-per-ring vertices with normals and UVs";
        return false;
    }
    for (const std::vector<std::uint32_t>* faces :
         {&topology.quads, &topology.fans, &topology.capStartLoop, &topology.capEndLoop}) {
        for (std::uint32_t index : *faces) {
            if (index >= count) {
                error = "its mesh has a face index out of range";
                return false;
            }
        }
    }
    const glm::mat3 linear(world);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
    // A mirroring transform (an odd number of negative scales) turns counter-clockwise faces clockwise;
    // reversing them keeps the outside outside.
    const bool mirrored = glm::determinant(linear) < 0.0f;
    appendObjectHeader(out, component, withMaterial);
    // Welded vertices only (geometry/mesh.hpp): a pole is one `v`, and a closed profile's repeated ring
    // is the first ring's, so the object is a closed surface wherever the component is. `index[k]` is
    // grid vertex k's 0-based number among them, for the welded ones.
    std::vector<std::uint32_t> index(count, 0);
    std::vector<glm::vec3> worldPositions(count);
    std::size_t written = 0;
    for (std::size_t k = 0; k < count; ++k) {
        if (topology.weld(static_cast<std::uint32_t>(k)) != k) continue;
        index[k] = static_cast<std::uint32_t>(written++);
        worldPositions[k] = glm::vec3(world * glm::vec4(mesh.positions[k], 1.0f));
        appendVertex(out, worldPositions[k], mesh, k, component.colour);
    }
    // One extra column per ring at v = 1: the mesh shares its seam vertices, but a texture must not wrap
    // from v = 1 back to 0 across the last quad of each ring. Texture coordinates stay per corner, so a
    // pole's fan triangles and a closed profile's last ring keep their own.
    for (std::size_t i = 0; i < rings; ++i) {
        const float u = mesh.uvs[i * perRing].x;
        for (std::size_t j = 0; j < perRing; ++j) appendLine(out, "vt", u, mesh.uvs[i * perRing + j].y);
        appendLine(out, "vt", u, 1.0f);
    }
    for (std::size_t k = 0; k < count; ++k) {
        if (topology.weld(static_cast<std::uint32_t>(k)) != k) continue;
        glm::vec3 n = normalMatrix * mesh.normals[k];
        const float length = glm::length(n);
        if (length > 0.0f) n /= length;
        appendLine(out, "vn", n);
    }
    auto texCoordOf = [perRing](std::size_t vertex, bool seam) {
        const std::size_t ring = vertex / perRing;
        const std::size_t j = vertex % perRing;
        return ring * (perRing + 1) + (seam && j == 0 ? perRing : j);
    };
    // Quads, then the poles' triangles, each corner as welded vertex / its own texture coordinate /
    // welded vertex's normal.
    auto appendFaces = [&](const std::vector<std::uint32_t>& faces, std::size_t size) {
        for (std::size_t f = 0; f < faces.size(); f += size) {
            bool hasLast = false;
            bool hasFirst = false;
            for (std::size_t c = 0; c < size; ++c) {
                hasLast = hasLast || faces[f + c] % perRing == perRing - 1;
                hasFirst = hasFirst || faces[f + c] % perRing == 0;
            }
            const bool seam = hasLast && hasFirst;  // the face that closes the ring (j = n-1 to j = 0)
            Line face("f");
            for (std::size_t c = 0; c < size; ++c) {
                const std::uint32_t corner = faces[f + (mirrored ? size - 1 - c : c)];
                const std::size_t vertex = index[topology.weld(corner)];
                face.corner(offsets.v + vertex, offsets.vt + texCoordOf(corner, seam), offsets.vn + vertex);
            }
            face.appendTo(out);
        }
    };
    appendFaces(topology.quads, 4);
    appendFaces(topology.fans, 3);
    // Caps get one flat normal each: the ring's smooth normals point sideways, along the side surface, and
    // would shade a flat cap like a dome.
    std::size_t capNormals = 0;
    for (const std::vector<std::uint32_t>* loop : {&topology.capStartLoop, &topology.capEndLoop}) {
        if (loop->empty()) continue;
        std::vector<std::uint32_t> order(loop->begin(), loop->end());
        if (mirrored) std::reverse(order.begin(), order.end());
        const glm::vec3 newell = io::newellNormal(worldPositions, order);
        const float length = glm::length(newell);
        const glm::vec3 n = length > 0.0f ? newell / length : newell;
        appendLine(out, "vn", n);
        // A cap has pointsPerRing corners, too many for one Line.
        out += 'f';
        for (std::uint32_t vertex : order) {
            out += ' ';
            const std::size_t corner[3] = {offsets.v + index[topology.weld(vertex)],
                                           offsets.vt + texCoordOf(vertex, false),
                                           offsets.vn + written + capNormals};
            for (std::size_t part = 0; part < 3; ++part) {
                if (part > 0) out += '/';
                char digits[24];
                out.append(digits, std::to_chars(digits, digits + sizeof digits, corner[part]).ptr);
            }
        }
        out += '\n';
        ++capNormals;
    }
    offsets.v += written;
    offsets.vt += rings * (perRing + 1);
    offsets.vn += written + capNormals;
    vertices = written;
    return true;
}

}  // namespace

std::string writeMtl(const Document& document) {
    std::string out = "# Sketchform materials: one per component, its colour as the diffuse colour\n";
    for (const Component& component : document.components()) {
        if (!component.visible) continue;
        out += "\nnewmtl ";
        out += materialName(component);
        out += '\n';
        Line("Kd")
            .number(component.colour.r)
            .number(component.colour.g)
            .number(component.colour.b)
            .appendTo(out);
        out += "Ka 0 0 0\nKs 0.2 0.2 0.2\nNs 40\nd 1\nillum 2\n";
    }
    return out;
}

std::string writeObj(const Document& document, ObjExportReport* report, const std::string& materialLibrary) {
    ObjExportReport local;
    ObjExportReport& r = report ? *report : local;
    r = ObjExportReport{};

    std::string out = "# Sketchform OBJ export\n";
    if (!materialLibrary.empty()) out += "mtllib " + materialLibrary + "\n";
    Offsets offsets;
    Mesh mesh, subdivided;
    for (const Component& component : document.components()) {
        if (!component.visible) continue;
        try {
            mesh = Mesh{};
            if (auto generated = generateComponent(component, mesh); !generated) {
                r.errors.push_back(io::reportLine(component, generated.error().message));
                continue;
            }
            // A mirror has its source's level, as its shape (scene/document.hpp).
            const int level = component.subdivision;
            if (level > 0 && mesh.topology) {
                if (auto ok = subdivide(mesh, level, subdivided); !ok) {
                    r.errors.push_back(io::reportLine(component, ok.error().message));
                    continue;
                }
                std::swap(mesh, subdivided);
            }
            if (!mesh.topology || mesh.empty()) {
                r.errors.push_back(io::reportLine(component, "it generated an empty mesh"));
                continue;
            }
            // A mesh that turns out malformed half way is cut off again, so it leaves no partial object.
            const std::size_t before = out.size();
            out.reserve(before + mesh.vertexCount() * 96);
            std::string error;
            std::size_t vertices = 0;
            if (!appendObject(out, component, mesh, document.worldMatrix(component.id),
                              !materialLibrary.empty(), offsets, error, vertices)) {
                out.resize(before);
                r.errors.push_back(io::reportLine(component, error));
                continue;
            }
            ++r.objects;
            r.vertices += vertices;
            r.faces += mesh.faceCount();
        } catch (const std::bad_alloc&) {
            r.errors.push_back(io::reportLine(component, "out of memory while exporting it"));
        }
    }
    return out;
}

Result<ObjExportReport> exportObj(const Document& document, const std::filesystem::path& path) {
    ObjExportReport report;
    std::filesystem::path mtlPath = path;
    mtlPath.replace_extension(".mtl");
    if (mtlPath == path) mtlPath += ".mtl";  // an output named "x.mtl" keeps its materials in "x.mtl.mtl"
    std::string text, materials;
    try {
        text = writeObj(document, &report, mtlPath.filename().string());
        materials = writeMtl(document);
    } catch (const std::bad_alloc&) {
        return fail("cannot export ", path.string(), ": out of memory");
    }
    // Materials first, so a written OBJ always finds its library; if the OBJ then cannot be written, a
    // library this call created is removed again, so a failed export leaves nothing behind.
    std::error_code ignored;
    const bool mtlExisted = std::filesystem::exists(mtlPath, ignored);
    if (auto written = writeFileAtomically(mtlPath, materials); !written) return written.error();
    if (auto written = writeFileAtomically(path, text); !written) {
        if (!mtlExisted) std::filesystem::remove(mtlPath, ignored);
        return written.error();
    }
    report.materialLibrary = mtlPath;
    return report;
}

}  // namespace sf
