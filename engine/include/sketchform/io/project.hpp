// sketchform/io/project.hpp: .sketchform project files.
//
// Format: JSON, an object with "format": "sketchform", a "version" (kProjectVersion) and the document's
// components with all their generator inputs; for animated documents, each component's "track" and the
// document's "timeline"; for mirrors, "mirrorOf" (the source's id) and "mirrorAxis" ("x", "y" or "z").
// Required: "format", "version", and per component "id" (>= 1) and "kind" ("lathe" or "sweep"); every
// other field may be left out and gets its default from the parameter structs. Unknown members are
// ignored. Tracks, timeline and mirror fields are written only when they differ from their defaults.
// Floats round-trip bit-exactly. Component revisions are not saved.
//
// Animation (scene/animation.hpp): "track" is {"keys": [...], "constantTopology": bool}; a key is
// {"frame": number (required), "easing": {"kind": "linear" | "sine" | "elastic" | "stepped" | "drawn",
// "drawn": polyline}, "inputs": {...}}, where "inputs" holds the same members, with the same rules and
// defaults, as a component's "visible", "colour", "transform", "lathe" and "sweep". "timeline" is
// {"framesPerSecond", "startFrame", "endFrame", "loop"}.
//
// Reference images (scene/reference.hpp): "references" is {"lathe": image, "sweep": image}, each view
// present only when it has one; an image is {"path": string (required, relative to the project file's
// folder, '/' separated), "centre": [x, y], "height", "rotation", "opacity", "visible"}. Written only when
// a view has one, and without a new version: an older Sketchform ignores the member and opens the model.
// The pictures themselves are never read here: a missing one is the editor's to report.
//
// Loading accepts any version up to kProjectVersion, returns a new Document or an error, and never
// crashes or touches a Document the caller has. It refuses, with a message naming the place
// ("<source>: components[3].lathe.profile.points[2][0]: expected a number", or for the file as a whole
// "<source> is not valid JSON (line 4, column 2: ...)"): text that is not JSON, not UTF-8 or holds a NUL
// byte; NaN/Infinity; nesting deeper than 32 levels; numbers over 1000 characters or a zero with a large
// exponent; a newer version; more than kMaxComponents components, kMaxCurvePoints points per curve or
// cross sections per list, kMaxColourStops colour stops, or kMaxKeys keys per track (before allocating them);
// curve coordinates beyond kMaxCoordinate; duplicate ids, unknown parents and parent cycles; tracks failing
// validateTrack and a timeline failing validateTimeline; unknown easing kinds; a mirror of nothing, of itself
// or of a mirror, an unknown mirror axis, a mirror with a parent, keys or another kind than its source's; and
// components that fail validateComponent.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace sf {

// Version 2 added a lathe's or sweep's "along" (generate/params.hpp, AlongParams): {"twist": polyline,
// "scale": polyline, "colours": [{"position": number, "colour": [r, g, b]}, ...]}, each member present
// only when set. A document without any is still written as version 1.
inline constexpr int kProjectVersion = 2;
// rapidjson's in-memory tree takes several times the text's size, so the cap on the text is what bounds
// a load's memory. 64 MiB holds about a million curve points, far more than any drawn scene.
inline constexpr std::size_t kMaxProjectBytes = std::size_t{64} << 20;  // 64 MiB
inline constexpr std::size_t kMaxComponents = 100000;

// Serialises to the JSON text of a project file. Returns an empty string only if memory runs out.
// Reference image paths are written relative to `baseDirectory` (the project file's folder) when it is
// given, else as they are.
[[nodiscard]] std::string serializeProject(const Document& document,
                                           const std::filesystem::path& baseDirectory = {});

// Parses JSON text. `source` names the text in error messages (a path, or "input"). Relative reference
// image paths are resolved against `baseDirectory` when it is given, else kept relative.
[[nodiscard]] Result<Document> parseProject(std::string_view text, std::string_view source = "input",
                                            const std::filesystem::path& baseDirectory = {});

// Saves atomically, keeping the previous file as `path`.bak, with reference paths relative to its folder.
// Fails (and writes nothing) for a document that does not validate (validateComponent, validateTrack,
// validateTimeline, validateReferences), or with a component name or reference path that is not valid
// UTF-8 (it could not be loaded).
[[nodiscard]] Result<void> saveProject(const Document& document, const std::filesystem::path& path);

// readFile (at most kMaxProjectBytes), then parseProject with the path as the source and its folder as
// the base of reference paths.
[[nodiscard]] Result<Document> loadProject(const std::filesystem::path& path);

}  // namespace sf
