// sketchform/io/project.hpp: .sketchform project files.
//
// Format: JSON written by cereal, an object with "format": "sketchform", a "version" (kProjectVersion),
// the document's components with all their generator inputs and, for animated documents, each
// component's "track" and the document's "timeline". Loading accepts any version up to
// kProjectVersion. Loading a file that is not JSON, is truncated, has wrong types, absurd sizes or
// numbers, or comes from a newer version returns an error naming what is wrong (and where, when the
// parser can say); it never crashes, and it never touches a Document the caller already has: the
// result is a new Document or an error.
//
// Fields: "format" and "version" are required, and each component needs "id" (>= 1) and "kind"
// ("lathe" or "sweep"); every other field may be left out and gets its default from the parameter
// structs. Unknown members are ignored. Floats round-trip bit-exactly (saved as the shortest decimal
// that reads back to the same float). Component revisions are not saved: loaded components start a new
// edit history.
//
// Animation (scene/animation.hpp): a component's "track" is {"keys": [...], "constantTopology": bool};
// a key is {"frame": number (required), "easing": {"kind": "linear" | "sine" | "elastic" | "stepped" |
// "drawn", "drawn": polyline}, "inputs": {...}}, where "inputs" holds the same members, with the same
// rules and defaults, as a component's "visible", "colour", "transform", "lathe" and "sweep". The
// document's "timeline" is {"framesPerSecond", "startFrame", "endFrame", "loop"}. Both are optional and
// are written only when they differ from their defaults (no keys; Timeline{}), so a static document
// is saved exactly as before they existed. That is why kProjectVersion is still 1: older files load
// with no keys and the default timeline, and older readers, which ignore unknown members, load a newer
// file's static scene. Loading checks every track with validateTrack and the timeline with
// validateTimeline, naming the place: "components[2].track.keys[1].frame: two keys are at frame 5...",
// "components[0].track.keys[0].easing: ...", "components[0].track.keys[3].inputs: ...",
// "timeline.framesPerSecond: ...". An unknown easing kind is an error naming it, and a track with more
// than kMaxKeys keys is refused before its keys are allocated.
//
// Mirrors (scene/document.hpp): a mirror has "mirrorOf" (its source's id) and "mirrorAxis" ("x", "y" or
// "z"); both are written only for mirrors, so a file without mirrors is saved exactly as before, and
// kProjectVersion stays 1 for the same reason as for animation: older files load with no mirrors, and an
// older reader, ignoring the members, loads each mirror as the ordinary component its own copied shape
// makes. Loading refuses, naming the field: "components[2].mirrorOf: 9 is not the id of any component",
// a mirror of itself, a mirror of a mirror, "components[2].mirrorAxis: unknown axis \"w\" ...", and a
// mirror with a parent (".parent"), keys (".track") or a kind other than its source's (".kind").
//
// Loading also refuses: text that is not UTF-8 or holds a NUL byte, NaN/Infinity (not JSON), nesting
// deeper than 32 levels, numbers over 1000 characters or a zero with a large exponent (both would
// reach undefined behaviour in rapidjson 1.1.0), more than kMaxComponents components or
// kMaxCurvePoints points per curve or cross sections per list, curve coordinates beyond kMaxCoordinate,
// duplicate ids, unknown parents, parent cycles, and components that fail validateComponent. Messages
// read "<source>: components[3].lathe.profile.points[2][0]: expected a number", or for the file as a
// whole "<source> is not valid JSON (line 4, column 2: ...)".
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/document.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace sf {

inline constexpr int kProjectVersion = 1;
// rapidjson's in-memory tree takes several times the text's size, so the cap on the text is what bounds
// a load's memory. 64 MiB holds about a million curve points, far more than any drawn scene.
inline constexpr std::size_t kMaxProjectBytes = std::size_t{64} << 20;  // 64 MiB
inline constexpr std::size_t kMaxComponents = 100000;

// Serialises to the JSON text of a project file. Returns an empty string only if memory runs out.
[[nodiscard]] std::string serializeProject(const Document& document);

// Parses JSON text. `source` names the text in error messages (a path, or "input").
[[nodiscard]] Result<Document> parseProject(std::string_view text, std::string_view source = "input");

// Saves atomically, keeping the previous file as `path`.bak. Fails (and writes nothing) for a document
// that does not validate (validateComponent, validateTrack, validateTimeline), or with a component name that
// is not valid UTF-8 (it could not be loaded).
[[nodiscard]] Result<void> saveProject(const Document& document, const std::filesystem::path& path);

// readFile (at most kMaxProjectBytes), then parseProject with the path as the source.
[[nodiscard]] Result<Document> loadProject(const std::filesystem::path& path);

}  // namespace sf
