// sketchform/io/obj.hpp: Wavefront OBJ export.
//
// One `o` object per visible component (named after it), with world transforms applied (normals by the
// inverse transpose), quads and n-gon caps kept as they are (not triangulated), normals and UVs. Each
// ring writes pointsPerRing + 1 texture coordinates so the UV seam at v = 1 is not folded back to 0.
// Components whose generation fails are skipped and reported in `ObjExportReport::errors`. Written
// atomically (io/atomic_file.hpp).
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
    std::vector<std::string> errors;  // "name: message" for each component that could not be generated
};

// The OBJ text for a document.
[[nodiscard]] std::string writeObj(const Document& document, ObjExportReport* report = nullptr);

[[nodiscard]] Result<ObjExportReport> exportObj(const Document& document, const std::filesystem::path& path);

}  // namespace sf
