// sketchform/io/project.hpp: .sketchform project files.
//
// Format: JSON written by cereal, an object with "format": "sketchform", a "version" (kProjectVersion)
// and the document's components with all their generator inputs. Loading accepts any version up to
// kProjectVersion. Loading a file that is not JSON, is truncated, has wrong types, absurd sizes or
// numbers, or comes from a newer version returns an error naming what is wrong (and where, when the
// parser can say); it never crashes, and it never touches a Document the caller already has: the
// result is a new Document or an error.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace sf {

inline constexpr int kProjectVersion = 1;
inline constexpr std::size_t kMaxProjectBytes = std::size_t{256} << 20;  // 256 MiB
inline constexpr std::size_t kMaxComponents = 100000;

// Serialises to the JSON text of a project file.
[[nodiscard]] std::string serializeProject(const Document& document);

// Parses JSON text. `source` names the text in error messages (a path, or "input").
[[nodiscard]] Result<Document> parseProject(std::string_view text, std::string_view source = "input");

// Saves atomically, keeping the previous file as `path`.bak. Fails (and writes nothing) for a document
// that does not validate.
[[nodiscard]] Result<void> saveProject(const Document& document, const std::filesystem::path& path);

[[nodiscard]] Result<Document> loadProject(const std::filesystem::path& path);

}  // namespace sf
