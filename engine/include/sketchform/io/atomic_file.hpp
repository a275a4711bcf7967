// sketchform/io/atomic_file.hpp: writing files so that a crash, a full disk or a kill never leaves a
// half-written one (DESIGN.md: saving).
//
// writeFileAtomically(path, bytes): writes a temporary file beside `path` (same directory, so the rename
// cannot cross file systems), flushes it to disk (fsync), then renames it over `path`. With
// keepBackup, the file previously at `path` stays at `path` + ".bak" (replacing an older backup).
// On any failure the target is untouched, the temporary file is removed and the error names the path and
// the system's reason.
#pragma once

#include <sketchform/core/result.hpp>

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace sf {

[[nodiscard]] Result<void> writeFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                                               bool keepBackup = false);
// The same with the file's bytes given as consecutive pieces (a header and a large buffer, say), so a
// caller need not copy them into one string first.
[[nodiscard]] Result<void> writeFileAtomically(const std::filesystem::path& path,
                                               std::span<const std::string_view> pieces,
                                               bool keepBackup = false);

// Reads a whole file, refusing files larger than maxBytes (so a wrong path to a huge file is an error,
// not an out-of-memory).
[[nodiscard]] Result<std::string> readFile(const std::filesystem::path& path, std::size_t maxBytes);

}  // namespace sf
