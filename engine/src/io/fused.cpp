// The fused export (see io/fused.hpp): the document's components handed to surface/fuse.hpp, and the
// one mesh it gives written as OBJ or GLB. Kept apart from obj.cpp and gltf.cpp: a fused mesh has no
// rings, no UVs and no hierarchy, so it shares none of their layout code, only the atomic write.
#include "export_common.hpp"

#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/fused.hpp>
#include <sketchform/surface/subdivide.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <new>
#include <unordered_set>

namespace sf {
namespace {

void appendNumber(std::string& out, float value) {
    char text[32];
    out.append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

void appendNumber(std::string& out, std::size_t value) {
    char text[32];
    out.append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

// A JSON string: quotes, backslashes and control characters escaped.
void appendJsonString(std::string& out, const std::string& text) {
    out += '"';
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (byte < 0x20) {
            static const char* hex = "0123456789abcdef";
            out += "\\u00";
            out += hex[byte >> 4];
            out += hex[byte & 15];
        } else {
            out += c;
        }
    }
    out += '"';
}

template <class T>
void appendBytes(std::string& out, const T* data, std::size_t count) {
    out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

void put32(std::string& out, std::uint32_t value) {
    char bytes[4];
    std::memcpy(bytes, &value, 4);  // glb is little-endian, as is every machine this builds for
    out.append(bytes, 4);
}

}  // namespace

Result<FuseReport> fuseDocument(const Document& document, const FuseParams& params,
                                const std::vector<ComponentId>* only, FuseErrorKind* kind) {
    FuseErrorKind local = FuseErrorKind::None;
    FuseErrorKind& why = kind ? *kind : local;
    why = FuseErrorKind::NothingToFuse;
    if (document.size() == 0) return fail("there is nothing to fuse: the scene has no components");
    FuseReport report;
    std::unordered_set<ComponentId> chosen;
    if (only) chosen.insert(only->begin(), only->end());
    std::vector<Mesh> meshes;
    std::vector<const Component*> fused;
    meshes.reserve(document.size());
    for (const Component& component : document.components()) {
        if (only) {
            if (!chosen.contains(component.id)) continue;
        } else if (!component.visible) {
            ++report.hidden;
            continue;
        }
        Mesh mesh;
        if (Result<void> ok = validateComponent(component); !ok) {
            report.errors.push_back(io::reportLine(component, ok.error().message));
            continue;
        }
        if (Result<void> ok = generateComponent(component, mesh); !ok) {
            report.errors.push_back(io::reportLine(component, ok.error().message));
            continue;
        }
        if (component.subdivision > 0 && mesh.topology) {
            Mesh subdivided;
            if (Result<void> ok = subdivide(mesh, component.subdivision, subdivided); !ok) {
                report.errors.push_back(io::reportLine(component, ok.error().message));
                continue;
            }
            mesh = std::move(subdivided);
        }
        if (mesh.empty() || !mesh.topology) {
            report.errors.push_back(io::reportLine(component, "it generated an empty mesh"));
            continue;
        }
        meshes.push_back(std::move(mesh));
        fused.push_back(&component);
    }
    if (fused.empty()) {
        if (only && only->empty()) return fail("there is nothing to fuse: no component is selected");
        if (!only && report.hidden == document.size()) {
            return fail("there is nothing to fuse: all ", document.size(),
                        document.size() == 1 ? " component is hidden" : " components are hidden");
        }
        if (!report.errors.empty()) {
            return fail("there is nothing to fuse: no component could be generated (", report.errors.front(),
                        ")");
        }
        return fail("there is nothing to fuse: none of the chosen components is in the scene");
    }
    std::vector<FuseSource> sources(fused.size());
    for (std::size_t i = 0; i < fused.size(); ++i) {
        sources[i].mesh = &meshes[i];
        sources[i].world = document.worldMatrix(fused[i]->id);
        sources[i].colour = fused[i]->colour;
    }
    Result<FusedMesh> mesh = fuse(sources, params, &why);
    if (!mesh) return mesh.error();
    report.mesh = std::move(*mesh);
    report.components = fused.size();
    return report;
}

std::string writeFusedObj(const FusedMesh& mesh) {
    std::string out = "# Sketchform fused OBJ export: one closed mesh, vertex colours as linear RGB\n";
    appendNumber(out, mesh.positions.size());
    out += " vertices, ";
    appendNumber(out, mesh.quadCount());
    out += " quads, ";
    appendNumber(out, mesh.triangleCount());
    out += " triangles; voxel size ";
    appendNumber(out, mesh.voxelSize);
    out += "\no Fused\n";
    out.reserve(out.size() + mesh.positions.size() * 120 + mesh.faceCount() * 40);
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        out += 'v';
        const glm::vec3 p = mesh.positions[k];
        const glm::vec3 c = k < mesh.colours.size() ? mesh.colours[k] : glm::vec3(0.8f);
        for (const float value : {p.x, p.y, p.z, c.r, c.g, c.b}) {
            out += ' ';
            appendNumber(out, value);
        }
        out += '\n';
    }
    for (std::size_t k = 0; k < mesh.normals.size(); ++k) {
        out += "vn";
        for (const float value : {mesh.normals[k].x, mesh.normals[k].y, mesh.normals[k].z}) {
            out += ' ';
            appendNumber(out, value);
        }
        out += '\n';
    }
    auto faces = [&](const std::vector<std::uint32_t>& indices, std::size_t size) {
        for (std::size_t f = 0; f + size <= indices.size(); f += size) {
            out += 'f';
            for (std::size_t c = 0; c < size; ++c) {
                const std::size_t v = std::size_t{indices[f + c]} + 1;
                out += ' ';
                appendNumber(out, v);
                out += "//";
                appendNumber(out, v);
            }
            out += '\n';
        }
    };
    faces(mesh.quads, 4);
    faces(mesh.triangles, 3);
    return out;
}

std::string writeFusedGlb(const FusedMesh& mesh, const std::string& generator) {
    const std::size_t vertices = mesh.positions.size();
    std::vector<std::uint32_t> indices;
    indices.reserve(mesh.quadCount() * 6 + mesh.triangles.size());
    for (std::size_t q = 0; q + 4 <= mesh.quads.size(); q += 4) {
        const std::uint32_t* f = &mesh.quads[q];
        indices.insert(indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    }
    indices.insert(indices.end(), mesh.triangles.begin(), mesh.triangles.end());
    const bool wide = vertices > 65535;

    // The binary chunk: positions, normals, colours, then indices; each view starts on 4 bytes.
    std::vector<glm::vec3> colours = mesh.colours;
    colours.resize(vertices, glm::vec3(0.8f));
    std::string bin;
    appendBytes(bin, mesh.positions.data(), vertices);
    appendBytes(bin, mesh.normals.data(), std::min(vertices, mesh.normals.size()));
    appendBytes(bin, colours.data(), vertices);
    const std::size_t indexOffset = bin.size();
    if (wide) {
        appendBytes(bin, indices.data(), indices.size());
    } else {
        std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
        appendBytes(bin, narrow.data(), narrow.size());
    }
    const std::size_t indexBytes = bin.size() - indexOffset;
    while (bin.size() % 4 != 0) bin += '\0';

    glm::vec3 lo(0.0f), hi(0.0f);
    if (vertices > 0) {
        lo = hi = mesh.positions[0];
        for (const glm::vec3& p : mesh.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    const std::size_t stream = vertices * sizeof(glm::vec3);
    std::string json = R"({"asset":{"version":"2.0","generator":)";
    appendJsonString(json, generator);
    json += R"(},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"Fused","mesh":0}],)";
    json += R"("meshes":[{"name":"Fused","primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"COLOR_0":2},)";
    json += R"("indices":3,"material":0,"mode":4}]}],)";
    json += R"("materials":[{"name":"Fused","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,1],)";
    json += R"("metallicFactor":0,"roughnessFactor":0.6}}],)";
    json += R"("buffers":[{"byteLength":)";
    appendNumber(json, bin.size());
    json += R"(}],"bufferViews":[)";
    for (std::size_t k = 0; k < 3; ++k) {
        json += R"({"buffer":0,"byteOffset":)";
        appendNumber(json, k * stream);
        json += R"(,"byteLength":)";
        appendNumber(json, stream);
        json += R"(,"target":34962},)";
    }
    json += R"({"buffer":0,"byteOffset":)";
    appendNumber(json, indexOffset);
    json += R"(,"byteLength":)";
    appendNumber(json, indexBytes);
    json += R"(,"target":34963}],"accessors":[)";
    auto vec3 = [&](std::size_t view, bool bounds) {
        json += R"({"bufferView":)";
        appendNumber(json, view);
        json += R"(,"componentType":5126,"count":)";
        appendNumber(json, vertices);
        json += R"(,"type":"VEC3")";
        if (bounds) {
            json += R"(,"min":[)";
            for (int a = 0; a < 3; ++a) {
                if (a > 0) json += ',';
                appendNumber(json, lo[a]);
            }
            json += R"(],"max":[)";
            for (int a = 0; a < 3; ++a) {
                if (a > 0) json += ',';
                appendNumber(json, hi[a]);
            }
            json += ']';
        }
        json += "},";
    };
    vec3(0, true);
    vec3(1, false);
    vec3(2, false);
    json += R"({"bufferView":3,"componentType":)";
    json += wide ? "5125" : "5123";
    json += R"(,"count":)";
    appendNumber(json, indices.size());
    json += R"(,"type":"SCALAR"}]})";
    while (json.size() % 4 != 0) json += ' ';

    std::string out;
    out.reserve(12 + 8 + json.size() + 8 + bin.size());
    put32(out, 0x46546C67u);  // "glTF"
    put32(out, 2);
    put32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    put32(out, static_cast<std::uint32_t>(json.size()));
    put32(out, 0x4E4F534Au);  // "JSON"
    out += json;
    put32(out, static_cast<std::uint32_t>(bin.size()));
    put32(out, 0x004E4942u);  // "BIN\0"
    out += bin;
    return out;
}

namespace {
std::string lowerExtension(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}
}  // namespace

bool fusedExtensionSupported(const std::filesystem::path& path) {
    const std::string e = lowerExtension(path);
    return e == ".obj" || e == ".glb";
}

Result<void> writeFused(const FusedMesh& mesh, const std::filesystem::path& path,
                        const std::string& generator) {
    const std::string e = lowerExtension(path);
    if (e != ".obj" && e != ".glb") {
        return fail(
            "cannot tell what to write to '", path.string(),
            "': a fused export writes .obj (Wavefront OBJ with vertex colours) or .glb (binary glTF)");
    }
    // 4 GB is glb's own limit (32-bit lengths), and far beyond what the memory budget lets fuse make.
    std::string bytes;
    try {
        bytes = e == ".obj" ? writeFusedObj(mesh) : writeFusedGlb(mesh, generator);
    } catch (const std::bad_alloc&) {
        return fail("cannot export ", path.string(), ": out of memory");
    }
    if (e == ".glb" && bytes.size() > 0xFFFFFFF0u)
        return fail("cannot export ", path.string(), ": over 4 GB");
    return writeFileAtomically(path, bytes);
}

}  // namespace sf
