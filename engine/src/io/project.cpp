// .sketchform project files: cereal's JSON archives over Debian's rapidjson 1.1.0.
//
// Reading untrusted JSON with that stack needs care, and the choices below each answer a way it fails:
// - rapidjson's default parser recurses once per nesting level, so "[[[[..." overflows the stack. The
//   iterative parser (kParseIterativeFlag) keeps its stack on the heap; a depth limit in the pre-pass
//   turns absurd nesting into a message rather than a large allocation.
// - cereal's archive parses in its constructor and ignores the parse result; the next access then
//   trips a rapidjson assertion with no position. So the text is first checked by a SAX pass (no DOM,
//   same flags) that reports line and column, and the archive only ever sees valid JSON.
// - cereal defines RAPIDJSON_ASSERT to throw cereal::RapidJSONException, which is how a wrong type
//   (a string where a number belongs) surfaces. Every read below is wrapped so that exception becomes
//   "<path>: expected a number", and nothing leaves this file as an exception.
// - cereal enables NaN/Infinity literals by default; they are not JSON, and no valid project holds
//   them, so the parse flags below leave them out. kParseFullPrecisionFlag makes number parsing
//   correctly rounded, which exact float round trips depend on. Strings must be valid UTF-8: names
//   end up in the editor's UI and in other exporters' files.
// - some numbers ("0e300", a 66-digit integer with e308) send rapidjson 1.1.0's strtod into undefined
//   behaviour; a lexical scan refuses them before either parser runs (checkNumbers).
//
//
// RAPIDJSON_ASSERT is defined here, before any include, rather than left to cereal's json.hpp: its
// definition only applies if no rapidjson header came first, and clang-format once sorted rapidjson's
// headers above cereal's. rapidjson then fell back to assert(), which aborts in debug builds and checks
// nothing in release ones, so reading a string from `true` dereferenced a null pointer (the fuzzer
// found it). The definition is cereal's own; should a rapidjson header that uses it be included before
// cereal's, ::cereal::RapidJSONException is not declared yet and the build fails, not the program.
#define RAPIDJSON_ASSERT(x)                                                              \
    if (!(x)) {                                                                          \
        throw ::cereal::RapidJSONException("rapidjson internal assertion failure: " #x); \
    }
#define RAPIDJSON_PARSE_DEFAULT_FLAGS \
    kParseIterativeFlag | kParseFullPrecisionFlag | kParseValidateEncodingFlag

#include <cereal/archives/json.hpp>

#include <rapidjson/error/en.h>
#include <rapidjson/memorystream.h>
#include <rapidjson/reader.h>

#include <sketchform/anim/easing.hpp>
#include <sketchform/anim/keyframes.hpp>
#include <sketchform/anim/timeline.hpp>
#include <sketchform/core/utf8.hpp>
#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/project.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <sstream>
#include <streambuf>
#include <unordered_map>

namespace sf {
namespace {

constexpr const char* kFormatName = "sketchform";

// The deepest valid project nests 13 levels (root, components, a component, track, keys, a key, inputs,
// lathe, crossSections, a section, shape, points, a point); anything far deeper is not a project.
constexpr int kMaxNesting = 32;

// ---------------------------------------------------------------------------------------------------
// Writing

// Floats are stored as the double that is closest to their shortest decimal form (0.1f is written as
// 0.1, not 0.10000000149011612), when that double converts back to the same float; otherwise as the
// float's exact double value. Either way, reading (correctly rounded parse, then a cast to float)
// gives back the same bits.
double storedValue(float value) {
    char text[32];
    const auto printed = std::to_chars(text, text + sizeof text, value);
    double shortest = 0.0;
    const auto parsed = std::from_chars(text, printed.ptr, shortest);
    if (printed.ec == std::errc{} && parsed.ec == std::errc{} && static_cast<float>(shortest) == value &&
        std::signbit(shortest) == std::signbit(value)) {
        return shortest;
    }
    return static_cast<double>(value);
}

using Out = cereal::JSONOutputArchive;

void writeNumbers(Out& ar, const char* name, std::initializer_list<float> values) {
    ar.setNextName(name);
    ar.startNode();
    ar.makeArray();
    for (float v : values) ar(storedValue(v));
    ar.finishNode();
}

void writeVec3(Out& ar, const char* name, const glm::vec3& v) {
    writeNumbers(ar, name, {v.x, v.y, v.z});
}

void writePolyline(Out& ar, const char* name, const Polyline& line) {
    ar.setNextName(name);
    ar.startNode();
    ar.setNextName("points");
    ar.startNode();
    ar.makeArray();
    for (const glm::vec2& p : line.points) writeNumbers(ar, nullptr, {p.x, p.y});
    ar.finishNode();
    ar(cereal::make_nvp("closed", line.closed));
    ar.finishNode();
}

void writeCrossSections(Out& ar, const std::vector<CrossSectionKey>& keys) {
    ar.setNextName("crossSections");
    ar.startNode();
    ar.makeArray();
    for (const CrossSectionKey& key : keys) {
        ar.startNode();
        ar(cereal::make_nvp("position", storedValue(key.position)));
        writePolyline(ar, "shape", key.shape);
        ar.finishNode();
    }
    ar.finishNode();
}

// Left out when empty, and each function and the gradient only when present, so files without them are
// written exactly as before (and as version 1: see serialize).
void writeAlong(Out& ar, const AlongParams& along) {
    if (along.empty()) return;
    ar.setNextName("along");
    ar.startNode();
    if (!along.twist.empty()) writePolyline(ar, "twist", along.twist);
    if (!along.scale.empty()) writePolyline(ar, "scale", along.scale);
    if (!along.colours.empty()) {
        ar.setNextName("colours");
        ar.startNode();
        ar.makeArray();
        for (const ColourStop& stop : along.colours) {
            ar.startNode();
            ar(cereal::make_nvp("position", storedValue(stop.position)));
            writeVec3(ar, "colour", stop.colour);
            ar.finishNode();
        }
        ar.finishNode();
    }
    ar.finishNode();
}

void writeLathe(Out& ar, const LatheParams& p) {
    ar.setNextName("lathe");
    ar.startNode();
    writePolyline(ar, "profile", p.profile);
    ar(cereal::make_nvp("sampleLength", storedValue(p.sampleLength)));
    ar(cereal::make_nvp("pointsPerRing", p.pointsPerRing));
    writePolyline(ar, "yOffset", p.yOffset);
    writePolyline(ar, "zOffset", p.zOffset);
    ar(cereal::make_nvp("lean", storedValue(p.lean)));
    ar(cereal::make_nvp("capStart", p.capStart));
    ar(cereal::make_nvp("capEnd", p.capEnd));
    writeCrossSections(ar, p.crossSections);
    writeAlong(ar, p.along);
    ar.finishNode();
}

void writeSweep(Out& ar, const SweepParams& p) {
    ar.setNextName("sweep");
    ar.startNode();
    writePolyline(ar, "bounding", p.bounding);
    writePolyline(ar, "central", p.central);
    ar(cereal::make_nvp("sampleLength", storedValue(p.sampleLength)));
    ar(cereal::make_nvp("pointsPerRing", p.pointsPerRing));
    ar(cereal::make_nvp("capStart", p.capStart));
    ar(cereal::make_nvp("capEnd", p.capEnd));
    writeCrossSections(ar, p.crossSections);
    writeAlong(ar, p.along);
    ar.finishNode();
}

const char* kindName(ComponentKind kind) {
    return kind == ComponentKind::Sweep ? "sweep" : "lathe";
}

// The fields that a Component and a key's ComponentInputs share, under the same names, so a key's
// "inputs" reads like a component without its identity. T is Component or ComponentInputs.
template <class T>
void writeInputFields(Out& ar, ComponentKind kind, const T& c) {
    ar(cereal::make_nvp("visible", c.visible));
    writeVec3(ar, "colour", c.colour);
    ar.setNextName("transform");
    ar.startNode();
    writeVec3(ar, "translate", c.transform.translate);
    writeVec3(ar, "rotateDegrees", c.transform.rotateDegrees);
    writeVec3(ar, "scale", c.transform.scale);
    ar.finishNode();
    // The inactive kind's parameters are kept when they hold anything, so switching a component's kind
    // in the editor and back survives a save; untouched defaults are left out to keep files readable.
    if (kind == ComponentKind::Lathe || c.lathe != LatheParams{}) writeLathe(ar, c.lathe);
    if (kind == ComponentKind::Sweep || c.sweep != SweepParams{}) writeSweep(ar, c.sweep);
}

void writeKey(Out& ar, ComponentKind kind, const Key& key) {
    ar.startNode();
    ar(cereal::make_nvp("frame", storedValue(key.frame)));
    ar.setNextName("easing");
    ar.startNode();
    ar(cereal::make_nvp("kind", std::string(toString(key.easing.kind))));
    // Kept for every kind (switching back to Drawn restores it), left out while never drawn.
    if (key.easing.drawn != Polyline{}) writePolyline(ar, "drawn", key.easing.drawn);
    ar.finishNode();
    ar.setNextName("inputs");
    ar.startNode();
    writeInputFields(ar, kind, key.inputs);
    ar.finishNode();
    ar.finishNode();
}

void writeComponent(Out& ar, const Component& c) {
    ar.startNode();
    ar(cereal::make_nvp("id", static_cast<std::uint64_t>(c.id)));
    ar(cereal::make_nvp("name", c.name));
    ar(cereal::make_nvp("kind", std::string(kindName(c.kind))));
    ar(cereal::make_nvp("parent", static_cast<std::uint64_t>(c.parent)));
    // Only mirrors carry these, so files without mirrors are written exactly as before.
    if (c.mirrorOf != kNoComponent) {
        ar(cereal::make_nvp("mirrorOf", static_cast<std::uint64_t>(c.mirrorOf)));
        ar(cereal::make_nvp("mirrorAxis", std::string(c.mirrorAxis == 1   ? "y"
                                                      : c.mirrorAxis == 2 ? "z"
                                                                          : "x")));
    }
    // Only subdivided components carry it, so older files (which load as level 0) save unchanged.
    if (c.subdivision != 0) ar(cereal::make_nvp("subdivision", static_cast<int>(c.subdivision)));
    writeInputFields(ar, c.kind, c);
    // Static components are written without a track, so files from before animation existed (and the
    // committed assets) stay byte-identical when saved again.
    if (c.track != Track{}) {
        ar.setNextName("track");
        ar.startNode();
        ar.setNextName("keys");
        ar.startNode();
        ar.makeArray();
        for (const Key& key : c.track.keys) writeKey(ar, c.kind, key);
        ar.finishNode();
        ar(cereal::make_nvp("constantTopology", c.track.constantTopology));
        ar.finishNode();
    }
    ar.finishNode();
}

bool usesAlong(const Component& c) {
    if (!c.lathe.along.empty() || !c.sweep.along.empty()) return true;
    return std::any_of(c.track.keys.begin(), c.track.keys.end(), [](const Key& key) {
        return !key.inputs.lathe.along.empty() || !key.inputs.sweep.along.empty();
    });
}

bool usesAlong(const Document& document) {
    return std::any_of(document.components().begin(), document.components().end(),
                       [](const Component& c) { return usesAlong(c); });
}

// A reference image's path as the file keeps it: relative to the project's folder `base` when there is
// one (so a project and its pictures move together), else as it is; '/' separated either way.
std::string storedPath(const std::filesystem::path& path, const std::filesystem::path& base) {
    if (base.empty() || path.is_relative()) return path.generic_string();
    return path.lexically_normal().lexically_proximate(base.lexically_normal()).generic_string();
}

void writeReferences(Out& ar, const References& references, const std::filesystem::path& base) {
    ar.setNextName("references");
    ar.startNode();
    for (std::size_t v = 0; v < kReferenceViewCount; ++v) {
        const ReferenceImage& image = references.views[v];
        if (image.empty()) continue;
        ar.setNextName(toString(static_cast<ReferenceView>(v)));
        ar.startNode();
        ar(cereal::make_nvp("path", storedPath(image.path, base)));
        writeNumbers(ar, "centre", {image.centre.x, image.centre.y});
        ar(cereal::make_nvp("height", storedValue(image.height)));
        ar(cereal::make_nvp("rotation", storedValue(image.rotation)));
        ar(cereal::make_nvp("opacity", storedValue(image.opacity)));
        ar(cereal::make_nvp("visible", image.visible));
        ar.finishNode();
    }
    ar.finishNode();
}

std::string serialize(const Document& document, const std::filesystem::path& base) {
    std::ostringstream stream;
    {
        // The archive writes its closing brace when destroyed, hence the scope. Decimal places must not
        // be limited: rapidjson truncates beyond the limit (1e-20 would become 0.0). Indent 2 keeps curves
        // (four lines per point) from drifting far to the right.
        constexpr int kAllDecimals = rapidjson::Writer<rapidjson::OStreamWrapper>::kDefaultMaxDecimalPlaces;
        Out ar(stream, Out::Options(kAllDecimals, Out::Options::IndentChar::space, 2));
        ar(cereal::make_nvp("format", std::string(kFormatName)));
        // Version 2 added "along"; a document that uses none is written as version 1, byte for byte as
        // before, so older Sketchforms still open it. One that does is refused by them (a newer version)
        // instead of opening with its twist, scale and gradients silently dropped.
        ar(cereal::make_nvp("version", usesAlong(document) ? kProjectVersion : 1));
        ar.setNextName("components");
        ar.startNode();
        ar.makeArray();
        for (const Component& c : document.components()) writeComponent(ar, c);
        ar.finishNode();
        // Left out at its default, like a static component's track (see writeComponent).
        if (const Timeline& t = document.timeline(); t != Timeline{}) {
            ar.setNextName("timeline");
            ar.startNode();
            ar(cereal::make_nvp("framesPerSecond", storedValue(t.framesPerSecond)));
            ar(cereal::make_nvp("startFrame", t.startFrame));
            ar(cereal::make_nvp("endFrame", t.endFrame));
            ar(cereal::make_nvp("loop", t.loop));
            ar.finishNode();
        }
        // Left out when there are none. Not a reason for a new version: an older Sketchform ignores the
        // member (the pictures are an aid to drawing, not part of the model).
        if (!document.references().empty()) writeReferences(ar, document.references(), base);
    }
    stream << '\n';
    return std::move(stream).str();
}

// ---------------------------------------------------------------------------------------------------
// Reading

// A shortened, printable quote of a string from the file, so a megabyte-long "kind" does not become a
// megabyte-long message.
std::string quotedExcerpt(std::string_view text) {
    constexpr std::size_t kShown = 40;
    std::string out = "\"";
    for (char c : text.substr(0, kShown)) out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
    out += text.size() > kShown ? "...\"" : "\"";
    return out;
}

std::string numberText(double value) {
    char text[32];
    const auto printed = std::to_chars(text, text + sizeof text, value);
    return std::string(text, printed.ptr);
}

// Thrown inside this file only: `where` is the JSON path ("components[3].lathe.profile"), empty for
// problems with the file as a whole, in which case `what` continues the sentence "<source> ...".
struct LoadError {
    std::string where;
    std::string what;
};

// The SAX pre-pass: validates the syntax (with position) and limits nesting before any DOM exists.
struct PrePass : rapidjson::BaseReaderHandler<rapidjson::UTF8<>, PrePass> {
    int depth = 0;
    bool tooDeep = false;
    bool sawRoot = false;
    bool rootIsObject = false;

    void noteRoot(bool isObject) {
        if (!sawRoot) rootIsObject = isObject;
        sawRoot = true;
    }
    bool open(bool isObject) {
        noteRoot(isObject);
        if (++depth > kMaxNesting) tooDeep = true;
        return !tooDeep;
    }
    bool Default() {
        noteRoot(false);
        return true;
    }
    bool StartObject() { return open(true); }
    bool StartArray() { return open(false); }
    bool EndObject(rapidjson::SizeType) {
        --depth;
        return true;
    }
    bool EndArray(rapidjson::SizeType) {
        --depth;
        return true;
    }
};

std::string lineAndColumn(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    const std::string_view before = text.substr(0, offset);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t lastNewline = before.rfind('\n');
    const std::size_t column = lastNewline == std::string_view::npos ? offset + 1 : offset - lastNewline;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Numbers that Debian's rapidjson 1.1.0 cannot parse safely, refused before it sees them. Each rule
// answers an input the fuzzer found (see tests/fuzz/regressions):
// - a zero written with a large exponent or many decimal places ("0e300", "-0.000...0") reaches
//   StrtodDiyFp with a zero significand, whose Normalize() calls __builtin_clzll(0): undefined
//   behaviour. Only decimal exponents beyond +-22 leave rapidjson's fast path, and each fraction digit
//   lowers the exponent by one, so the (conservative) rule is |exponent| + fraction digits > 22.
// - a number whose magnitude is outside a double's range: ParseNumber compares only the written
//   exponent with its limits, not the digits around the decimal point, so "666...6e308" (66 digits)
//   and "0.000...1" (329 leading zeros) reach StrtodDiyFp with a decimal exponent beyond its table of
//   cached powers of ten, which it indexes out of bounds (or, below, after a signed overflow). Numbers
//   of order 10^309 or more cannot be a double; those of order 10^-325 or less are below half the
//   smallest denormal (~4.9e-324) and would read as 0, so refusing them loses nothing that a double can
//   hold. With the leading digit's order in -324..308, rapidjson's exponent stays inside the table.
// - digits that begin with 18446744073709551615 (2^64 - 1) and go on: StrtodDiyFp reads 20 digits into
//   a uint64, then rounds up on the 21st, which wraps the significand to zero and reaches the same
//   __builtin_clzll(0). No double needs those digits (it has 17 significant ones), so they are refused.
// - very long numbers: the exponent arithmetic in ParseNumber (exp + expFrac) is a plain int, which a
//   number with hundreds of millions of fraction digits would overflow. No real number needs more
//   than a few dozen characters.
constexpr std::size_t kMaxNumberLength = 1000;
constexpr long kMaxDecimalOrder = 308;
constexpr long kMinDecimalOrder = -324;

// The end of the number starting at `start`, read the way rapidjson's ParseNumber reads it: a minus,
// "0" or digits, an optional fraction, an optional exponent. What follows is the next token, which
// rapidjson either parses as one (and this scan checks it too) or rejects before reading further.
std::size_t numberEnd(std::string_view text, std::size_t start) {
    std::size_t at = start;
    auto isDigit = [&text](std::size_t i) { return i < text.size() && text[i] >= '0' && text[i] <= '9'; };
    auto digits = [&] {
        while (isDigit(at)) ++at;
    };
    if (at < text.size() && text[at] == '-') ++at;
    if (at < text.size() && text[at] == '0') {
        ++at;
    } else {
        digits();
    }
    if (at < text.size() && text[at] == '.') {
        ++at;
        digits();
    }
    if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
        ++at;
        if (at < text.size() && (text[at] == '+' || text[at] == '-')) ++at;
        digits();
    }
    return at;
}

void checkNumber(std::string_view text, std::size_t start, std::string_view token) {
    auto refuse = [&](const std::string& why) {
        throw LoadError{
            "", "has a number Sketchform cannot read at " + lineAndColumn(text, start) + " (" + why + ")"};
    };
    if (token.size() > kMaxNumberLength) {
        refuse("it is " + std::to_string(token.size()) + " characters long, more than " +
               std::to_string(kMaxNumberLength));
    }
    const std::size_t e = std::min(token.find_first_of("eE"), token.size());
    const std::string_view mantissa = token.substr(0, e);
    long exponent = 0;  // clamped: anything beyond the limits is refused whatever its exact value
    bool negativeExponent = false;
    for (char c : token.substr(std::min(e + 1, token.size()))) {
        if (c == '-') negativeExponent = true;
        if (c >= '0' && c <= '9') exponent = std::min<long>(exponent * 10 + (c - '0'), 100000);
    }
    if (negativeExponent) exponent = -exponent;

    const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
    const std::size_t firstDigit = mantissa.find_first_not_of("-0.");
    if (firstDigit == std::string_view::npos) {
        const long fractionDigits = static_cast<long>(mantissa.size() - std::min(point + 1, mantissa.size()));
        if (std::labs(exponent) + fractionDigits > 22) {
            refuse("a zero with a large exponent or many decimal places; write it as 0");
        }
        return;
    }
    std::string significant;
    for (char c : mantissa.substr(firstDigit)) {
        if (c >= '0' && c <= '9') significant += c;
    }
    significant.erase(significant.find_last_not_of('0') + 1);
    if (significant.size() > 20 && significant.starts_with("18446744073709551615")) {
        refuse("its digits start with 18446744073709551615 and go on; round it to 17 significant digits");
    }
    // The power of ten of the leading digit: 123.4 -> 2, 0.05 -> -2, then the exponent on top.
    const long order = firstDigit < point ? static_cast<long>(point - firstDigit) - 1 + exponent
                                          : -static_cast<long>(firstDigit - point) + exponent;
    if (order > kMaxDecimalOrder) refuse("it is too large for a 64-bit float");
    if (order < kMinDecimalOrder) refuse("it is too small for a 64-bit float; write it as 0");
}

void checkNumbers(std::string_view text) {
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                inString = false;
            }
            continue;
        }
        if (c == '"') {
            inString = true;
            continue;
        }
        if (c != '-' && (c < '0' || c > '9')) continue;
        const std::size_t end = numberEnd(text, i);
        checkNumber(text, i, text.substr(i, end - i));
        i = end - 1;
    }
}

void checkSyntax(std::string_view text) {
    // rapidjson treats a NUL byte as the end of input, so "{...}\0junk" would pass as one document.
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        throw LoadError{"", "is not a text file (it holds a NUL byte at " + lineAndColumn(text, nul) + ")"};
    }
    checkNumbers(text);
    PrePass handler;
    rapidjson::MemoryStream stream(text.data(), text.size());
    rapidjson::Reader reader;
    const rapidjson::ParseResult result = reader.Parse<rapidjson::kParseDefaultFlags>(stream, handler);
    if (handler.tooDeep) {
        throw LoadError{"", "is not a Sketchform project (it nests more than " + std::to_string(kMaxNesting) +
                                " levels deep at " + lineAndColumn(text, result.Offset()) + ")"};
    }
    if (result.IsError()) {
        throw LoadError{"", std::string("is not valid JSON (") + lineAndColumn(text, result.Offset()) + ": " +
                                rapidjson::GetParseError_En(result.Code()) + ")"};
    }
    if (!handler.rootIsObject) {
        throw LoadError{"", "is not a Sketchform project (its top level is not a JSON object)"};
    }
}

// An istream over the caller's text without copying it (a project can be hundreds of megabytes). The
// get area is never written to: std::streambuf only writes through it on putback, which rapidjson's
// stream wrapper does not use.
class ViewBuffer : public std::streambuf {
public:
    explicit ViewBuffer(std::string_view text) {
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

using In = cereal::JSONInputArchive;

// Walks the archive by name, keeping the JSON path of the value being read for error messages.
// Optional members that are absent leave the destination untouched, so it keeps the default from the
// parameter struct: older and hand-written files load with sensible values.
class Reader {
public:
    explicit Reader(In& archive) : ar_(archive) {}

    // Appends ".name" (or "[index]") to the path for its lifetime.
    class Scope {
    public:
        Scope(Reader& reader, const char* name) : reader_(reader), size_(reader.path_.size()) {
            if (!reader_.path_.empty()) reader_.path_ += '.';
            reader_.path_ += name;
        }
        Scope(Reader& reader, std::size_t index) : reader_(reader), size_(reader.path_.size()) {
            reader_.path_ += '[' + std::to_string(index) + ']';
        }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;
        ~Scope() { reader_.path_.resize(size_); }

    private:
        Reader& reader_;
        std::size_t size_;
    };

    [[noreturn]] void error(std::string what) const { throw LoadError{path_, std::move(what)}; }

    // Enters the member `name` (nullptr: the current array element) as an object or an array. Returns
    // false when it is absent and not required. The caller's Scope names it.
    bool enter(const char* name, bool array, bool required) {
        ar_.setNextName(name);
        try {
            ar_.startNode();
        } catch (const cereal::RapidJSONException&) {
            error(array ? "expected an array" : "expected an object");
        } catch (const cereal::Exception&) {
            if (required) error("is missing");
            return false;
        }
        if (isArray() != array) error(array ? "expected an array" : "expected an object");
        return true;
    }
    void leave() { ar_.finishNode(); }

    // Number of elements of the array just entered.
    std::size_t arraySize(std::size_t limit, const char* what) {
        cereal::size_type size = 0;
        ar_.loadSize(size);
        if (size > limit) {
            error("has " + std::to_string(size) + " " + what + ", more than the limit of " +
                  std::to_string(limit));
        }
        return static_cast<std::size_t>(size);
    }

    // Reads a member (or, with a null name, the current array element) of type bool, std::string,
    // double, std::int64_t or std::uint64_t. Returns false when it is absent and not required.
    template <class T>
    bool value(const char* name, T& out, bool required = false) {
        ar_.setNextName(name);
        try {
            ar_.loadValue(out);
        } catch (const cereal::RapidJSONException&) {
            error(expected<T>());
        } catch (const cereal::Exception&) {
            if (required) error("is missing");
            return false;
        }
        return true;
    }

    // A number stored in a float: anything a float cannot hold is refused here rather than becoming
    // infinity (or undefined behaviour) in the cast.
    float toFloat(double number) const {
        if (!(std::fabs(number) <= static_cast<double>(std::numeric_limits<float>::max()))) {
            error(numberText(number) + " is too large for a 32-bit float");
        }
        return static_cast<float>(number);
    }

    void field(const char* name, float& out) {
        Scope scope(*this, name);
        double number = 0.0;
        if (value(name, number)) out = toFloat(number);
    }
    void field(const char* name, bool& out) {
        Scope scope(*this, name);
        value(name, out);
    }
    void field(const char* name, int& out) {
        Scope scope(*this, name);
        std::int64_t number = 0;
        if (!value(name, number)) return;
        if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max()) {
            error(std::to_string(number) + " is out of range");
        }
        out = static_cast<int>(number);
    }

    // The elements of the array just entered, which must be exactly N numbers: a point [x, y], a vector
    // [x, y, z]. `maxMagnitude` > 0 limits each coordinate (curves use kMaxCoordinate).
    template <std::size_t N>
    std::array<float, N> numbers(float maxMagnitude) {
        std::array<float, N> out{};
        if (arraySize(std::numeric_limits<std::size_t>::max(), "numbers") != N) {
            error(N == 2 ? "expected [x, y], an array of 2 numbers"
                         : "expected [x, y, z], an array of 3 numbers");
        }
        for (std::size_t k = 0; k < N; ++k) {
            Scope scope(*this, k);
            double number = 0.0;
            value(nullptr, number, true);
            out[k] = toFloat(number);
            if (maxMagnitude > 0.0f && std::fabs(out[k]) > maxMagnitude) {
                error(numberText(number) + " is beyond the coordinate limit of " + numberText(maxMagnitude));
            }
        }
        leave();
        return out;
    }

    void field(const char* name, glm::vec3& out) {
        Scope scope(*this, name);
        if (!enter(name, true, false)) return;
        const auto v = numbers<3>(0.0f);
        out = glm::vec3(v[0], v[1], v[2]);
    }

    void field(const char* name, Polyline& out) {
        Scope scope(*this, name);
        if (!enter(name, false, false)) return;
        {
            Scope points(*this, "points");
            if (enter("points", true, false)) {
                out.points.resize(arraySize(kMaxCurvePoints, "points"));
                for (std::size_t i = 0; i < out.points.size(); ++i) {
                    Scope element(*this, i);
                    enter(nullptr, true, true);
                    const auto p = numbers<2>(kMaxCoordinate);
                    out.points[i] = glm::vec2(p[0], p[1]);
                }
                leave();
            }
        }
        field("closed", out.closed);
        leave();
    }

    void field(const char* name, std::vector<CrossSectionKey>& out) {
        Scope scope(*this, name);
        if (!enter(name, true, false)) return;
        // No more keys than a curve has points: each key is a drawn curve, and the limit only has to stop
        // absurd files before they allocate.
        out.resize(arraySize(kMaxCrossSections, "cross sections"));
        for (std::size_t i = 0; i < out.size(); ++i) {
            Scope element(*this, i);
            enter(nullptr, false, true);
            field("position", out[i].position);
            field("shape", out[i].shape);
            leave();
        }
        leave();
    }

    void field(const char* name, AlongParams& out) {
        Scope scope(*this, name);
        if (!enter(name, false, false)) return;
        field("twist", out.twist);
        field("scale", out.scale);
        {
            Scope colours(*this, "colours");
            if (enter("colours", true, false)) {
                out.colours.resize(arraySize(kMaxColourStops, "colour stops"));
                for (std::size_t i = 0; i < out.colours.size(); ++i) {
                    Scope element(*this, i);
                    enter(nullptr, false, true);
                    field("position", out.colours[i].position);
                    field("colour", out.colours[i].colour);
                    leave();
                }
                leave();
            }
        }
        leave();
    }

    [[nodiscard]] const std::string& path() const { return path_; }

private:
    template <class T>
    static const char* expected() {
        if constexpr (std::is_same_v<T, bool>) return "expected true or false";
        if constexpr (std::is_same_v<T, std::string>) return "expected a string";
        if constexpr (std::is_same_v<T, std::uint64_t>) return "expected a whole number >= 0";
        if constexpr (std::is_same_v<T, std::int64_t>) return "expected a whole number";
        return "expected a number";
    }

    // After startNode(): whether the node just entered is an array. A non-empty object has a named first
    // member; an array or an empty object has none, and only an array has a size.
    bool isArray() {
        if (ar_.getNodeName() != nullptr) return false;
        try {
            cereal::size_type size = 0;
            ar_.loadSize(size);
            return true;
        } catch (const cereal::RapidJSONException&) {
            return false;
        }
    }

    In& ar_;
    std::string path_;
};

void readLathe(Reader& r, LatheParams& p) {
    Reader::Scope scope(r, "lathe");
    if (!r.enter("lathe", false, false)) return;
    r.field("profile", p.profile);
    r.field("sampleLength", p.sampleLength);
    r.field("pointsPerRing", p.pointsPerRing);
    r.field("yOffset", p.yOffset);
    r.field("zOffset", p.zOffset);
    r.field("lean", p.lean);
    r.field("capStart", p.capStart);
    r.field("capEnd", p.capEnd);
    r.field("crossSections", p.crossSections);
    r.field("along", p.along);
    r.leave();
}

void readSweep(Reader& r, SweepParams& p) {
    Reader::Scope scope(r, "sweep");
    if (!r.enter("sweep", false, false)) return;
    r.field("bounding", p.bounding);
    r.field("central", p.central);
    r.field("sampleLength", p.sampleLength);
    r.field("pointsPerRing", p.pointsPerRing);
    r.field("capStart", p.capStart);
    r.field("capEnd", p.capEnd);
    r.field("crossSections", p.crossSections);
    r.field("along", p.along);
    r.leave();
}

// The fields a Component shares with a key's inputs (see writeInputFields). T is Component or
// ComponentInputs.
template <class T>
void readInputFields(Reader& r, T& c) {
    r.field("visible", c.visible);
    r.field("colour", c.colour);
    {
        Reader::Scope scope(r, "transform");
        if (r.enter("transform", false, false)) {
            r.field("translate", c.transform.translate);
            r.field("rotateDegrees", c.transform.rotateDegrees);
            r.field("scale", c.transform.scale);
            r.leave();
        }
    }
    readLathe(r, c.lathe);
    readSweep(r, c.sweep);
}

EasingKind readEasingKind(Reader& r) {
    Reader::Scope scope(r, "kind");
    std::string name;
    if (!r.value("kind", name)) return EasingKind{};
    constexpr std::array kKinds = {EasingKind::Linear, EasingKind::Sine, EasingKind::Elastic,
                                   EasingKind::Stepped, EasingKind::Drawn};
    for (EasingKind kind : kKinds) {
        if (name == toString(kind)) return kind;
    }
    r.error("unknown easing kind " + quotedExcerpt(name) +
            " (expected \"linear\", \"sine\", \"elastic\", \"stepped\" or \"drawn\")");
}

void readKey(Reader& r, Key& key) {
    r.enter(nullptr, false, true);
    {
        // Required: a key without a frame would silently land on frame 0.
        Reader::Scope scope(r, "frame");
        double frame = 0.0;
        r.value("frame", frame, true);
        key.frame = r.toFloat(frame);
    }
    {
        Reader::Scope scope(r, "easing");
        if (r.enter("easing", false, false)) {
            key.easing.kind = readEasingKind(r);
            r.field("drawn", key.easing.drawn);
            r.leave();
        }
    }
    {
        Reader::Scope scope(r, "inputs");
        if (r.enter("inputs", false, false)) {
            readInputFields(r, key.inputs);
            r.leave();
        }
    }
    r.leave();
}

// Structure only; the keys are checked against their component by checkTrack.
void readTrack(Reader& r, Track& track) {
    Reader::Scope scope(r, "track");
    if (!r.enter("track", false, false)) return;
    {
        Reader::Scope keys(r, "keys");
        if (r.enter("keys", true, false)) {
            track.keys.resize(r.arraySize(kMaxKeys, "keys"));
            for (std::size_t i = 0; i < track.keys.size(); ++i) {
                Reader::Scope element(r, i);
                readKey(r, track.keys[i]);
            }
            r.leave();
        }
    }
    r.field("constantTopology", track.constantTopology);
    r.leave();
}

Component readComponent(Reader& r) {
    Component c;
    r.enter(nullptr, false, true);
    {
        Reader::Scope scope(r, "id");
        r.value("id", c.id, true);
        if (c.id == kNoComponent) r.error("0 is not a valid id (ids start at 1)");
    }
    {
        Reader::Scope scope(r, "name");
        r.value("name", c.name);
        // The text is checked as UTF-8 before parsing, but a \u escape can still spell a lone surrogate
        // (\udc00), which rapidjson 1.1.0 decodes into bytes that are not UTF-8. Such a name could not
        // be saved and opened again (the libFuzzer round trip found it).
        if (!isValidUtf8(c.name)) r.error("is not valid UTF-8 (a \\u escape of a lone surrogate?)");
    }
    {
        Reader::Scope scope(r, "kind");
        std::string kind;
        r.value("kind", kind, true);
        if (kind == "lathe") {
            c.kind = ComponentKind::Lathe;
        } else if (kind == "sweep") {
            c.kind = ComponentKind::Sweep;
        } else {
            r.error("unknown kind " + quotedExcerpt(kind) + " (expected \"lathe\" or \"sweep\")");
        }
    }
    {
        Reader::Scope scope(r, "parent");
        r.value("parent", c.parent);
    }
    {
        Reader::Scope scope(r, "mirrorOf");
        r.value("mirrorOf", c.mirrorOf);
    }
    {
        Reader::Scope scope(r, "mirrorAxis");
        std::string axis;
        if (r.value("mirrorAxis", axis)) {
            if (axis == "x") {
                c.mirrorAxis = 0;
            } else if (axis == "y") {
                c.mirrorAxis = 1;
            } else if (axis == "z") {
                c.mirrorAxis = 2;
            } else {
                r.error("unknown axis " + quotedExcerpt(axis) + " (expected \"x\", \"y\" or \"z\")");
            }
        }
    }
    {
        // Topology, not an input of the keys (scene/document.hpp); absent in older files: level 0.
        Reader::Scope scope(r, "subdivision");
        std::int64_t level = 0;
        if (r.value("subdivision", level)) {
            if (level < 0 || level > kMaxSubdivisionLevel) {
                r.error(std::to_string(level) +
                        " is not a subdivision level (expected a whole number from 0 to " +
                        std::to_string(kMaxSubdivisionLevel) + ")");
            }
            c.subdivision = static_cast<std::uint8_t>(level);
        }
    }
    readInputFields(r, c);
    readTrack(r, c.track);
    r.leave();
    return c;
}

// Where a track that validateTrack refused goes wrong, for the message's path: the first key whose
// frame fails validateKeyOrder against its predecessor's, else the first whose easing or inputs fail,
// which is the order validateTrack checks in (so the place matches its message). Only frames are
// copied into the probes, so this stays O(keys) plus the checks validateTrack made. Empty when the
// problem belongs to the track as a whole.
std::string placeOfTrackError(const Component& component) {
    const std::vector<Key>& keys = component.track.keys;
    const auto key = [](std::size_t i) { return "keys[" + std::to_string(i) + "]"; };
    Track probe;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        probe.keys.resize(i > 0 ? 2 : 1);
        if (i > 0) probe.keys.front().frame = keys[i - 1].frame;
        probe.keys.back().frame = keys[i].frame;
        if (!validateKeyOrder(probe)) return key(i) + ".frame";
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!validateEasing(keys[i].easing)) return key(i) + ".easing";
        if (!validateComponent(withInputs(component, keys[i].inputs))) return key(i) + ".inputs";
    }
    return {};
}

// After validateComponent: the track's keys apply to the component as it was read.
void checkTrack(Reader& r, const Component& component) {
    if (component.track.keys.empty()) return;
    const Result<void> valid = validateTrack(component, component.track);
    if (valid) return;
    Reader::Scope scope(r, "track");
    const std::string place = placeOfTrackError(component);
    if (place.empty()) r.error(valid.error().message);
    Reader::Scope at(r, place.c_str());
    r.error(valid.error().message);
}

Timeline readTimeline(Reader& r) {
    Timeline t;
    Reader::Scope scope(r, "timeline");
    if (!r.enter("timeline", false, false)) return t;
    r.field("framesPerSecond", t.framesPerSecond);
    r.field("startFrame", t.startFrame);
    r.field("endFrame", t.endFrame);
    r.field("loop", t.loop);
    r.leave();
    const Result<void> valid = validateTimeline(t);
    if (valid) return t;
    // The field to blame, found with validateTimeline itself (which checks the rate, then the start,
    // then the end): a rate that fails alone, else a start that fails alone, else the end.
    Timeline rate;
    rate.framesPerSecond = t.framesPerSecond;
    Timeline start;
    start.startFrame = start.endFrame = t.startFrame;
    const char* field = !validateTimeline(rate)    ? "framesPerSecond"
                        : !validateTimeline(start) ? "startFrame"
                                                   : "endFrame";
    Reader::Scope at(r, field);
    r.error(valid.error().message);
}

// "references": {"lathe": {...}, "sweep": {...}}, each view optional; a relative path is resolved against
// the project's folder `base` (when known).
References readReferences(Reader& r, const std::filesystem::path& base) {
    References references;
    Reader::Scope scope(r, "references");
    if (!r.enter("references", false, false)) return references;
    for (std::size_t v = 0; v < kReferenceViewCount; ++v) {
        const char* name = toString(static_cast<ReferenceView>(v));
        Reader::Scope view(r, name);
        if (!r.enter(name, false, false)) continue;
        ReferenceImage& image = references.views[v];
        {
            Reader::Scope at(r, "path");
            std::string path;
            r.value("path", path, true);
            if (path.empty()) r.error("is empty");
            if (path.size() > kMaxReferencePathBytes) {
                r.error("is longer than " + std::to_string(kMaxReferencePathBytes) + " bytes");
            }
            image.path = std::filesystem::path(path);
            if (image.path.is_relative() && !base.empty())
                image.path = (base / image.path).lexically_normal();
        }
        {
            Reader::Scope at(r, "centre");
            if (r.enter("centre", true, false)) {
                const auto c = r.numbers<2>(kMaxReferenceExtent);
                image.centre = glm::vec2(c[0], c[1]);
            }
        }
        r.field("height", image.height);
        r.field("rotation", image.rotation);
        r.field("opacity", image.opacity);
        r.field("visible", image.visible);
        r.leave();
        // The placement only: the stored path's length was checked above, and a picture whose full path
        // the system cannot open is the editor's to report, not a reason to refuse the model.
        if (Result<void> valid = validateReferencePlacement(image); !valid) r.error(valid.error().message);
    }
    r.leave();
    return references;
}

// Ids and parents are checked here, with paths, although Document::fromComponents checks them too:
// "components[7].parent: 12 is not the id of any component" is what someone fixing a file needs.
void checkHierarchy(const std::vector<Component>& components) {
    std::unordered_map<ComponentId, std::size_t> indexOf;
    indexOf.reserve(components.size());
    for (std::size_t i = 0; i < components.size(); ++i) {
        const auto [it, inserted] = indexOf.emplace(components[i].id, i);
        if (!inserted) {
            throw LoadError{"components[" + std::to_string(i) + "].id",
                            "id " + std::to_string(components[i].id) + " is also used by components[" +
                                std::to_string(it->second) + "]"};
        }
    }
    for (std::size_t i = 0; i < components.size(); ++i) {
        const ComponentId parent = components[i].parent;
        if (parent != kNoComponent && !indexOf.contains(parent)) {
            throw LoadError{"components[" + std::to_string(i) + "].parent",
                            std::to_string(parent) + " is not the id of any component"};
        }
    }
    // Mirrors (scene/document.hpp), with the same rules Document::fromComponents checks.
    for (std::size_t i = 0; i < components.size(); ++i) {
        const Component& c = components[i];
        if (c.mirrorOf == kNoComponent) continue;
        const std::string at = "components[" + std::to_string(i) + "]";
        auto source = indexOf.find(c.mirrorOf);
        if (source == indexOf.end()) {
            throw LoadError{at + ".mirrorOf", std::to_string(c.mirrorOf) + " is not the id of any component"};
        }
        if (c.mirrorOf == c.id) throw LoadError{at + ".mirrorOf", "a component cannot be a mirror of itself"};
        const Component& s = components[source->second];
        if (s.mirrorOf != kNoComponent) {
            throw LoadError{at + ".mirrorOf", std::to_string(c.mirrorOf) +
                                                  " is itself a mirror (a mirror cannot mirror a mirror)"};
        }
        if (c.parent != kNoComponent) throw LoadError{at + ".parent", "a mirror cannot have a parent"};
        if (!c.track.keys.empty()) {
            throw LoadError{at + ".track", "a mirror cannot have keys (it follows its source's animation)"};
        }
        if (c.kind != s.kind) {
            throw LoadError{at + ".kind", std::string("a mirror must have its source's kind (\"") +
                                              kindName(s.kind) + "\")"};
        }
    }
    // Colouring walk: each component is visited once, so a long chain costs O(n), not O(n * depth). A
    // mirror's link is its source (it has no parent): a source that descends from its mirror is a loop.
    enum class Mark : std::uint8_t { Unvisited, OnPath, Done };
    std::vector<Mark> marks(components.size(), Mark::Unvisited);
    std::vector<std::size_t> chain;
    for (std::size_t start = 0; start < components.size(); ++start) {
        chain.clear();
        std::size_t at = start;
        for (;;) {
            if (marks[at] == Mark::Done) break;
            const bool mirror = components[at].mirrorOf != kNoComponent;
            if (marks[at] == Mark::OnPath) {
                throw LoadError{"components[" + std::to_string(at) + (mirror ? "].mirrorOf" : "].parent"),
                                mirror ? "its source descends from it (the parent and mirror links form a "
                                         "cycle)"
                                       : "the parent links form a cycle (a component would be its own "
                                         "ancestor)"};
            }
            marks[at] = Mark::OnPath;
            chain.push_back(at);
            const ComponentId up = mirror ? components[at].mirrorOf : components[at].parent;
            if (up == kNoComponent) break;
            at = indexOf.at(up);
        }
        for (std::size_t visited : chain) marks[visited] = Mark::Done;
    }
}

struct Project {
    std::vector<Component> components;
    Timeline timeline;
    References references;
};

Project readProject(std::string_view text, const std::filesystem::path& base) {
    checkSyntax(text);
    ViewBuffer buffer(text);
    std::istream stream(&buffer);
    In archive(stream);
    Reader r(archive);

    std::string format;
    {
        Reader::Scope scope(r, "format");
        if (!r.value("format", format)) {
            throw LoadError{"", "is not a Sketchform project (it has no \"format\" field)"};
        }
    }
    if (format != kFormatName) {
        throw LoadError{"", "is not a Sketchform project (its format is " + quotedExcerpt(format) + ")"};
    }
    std::int64_t version = 0;
    {
        Reader::Scope scope(r, "version");
        if (!r.value("version", version)) {
            throw LoadError{"", "is not a Sketchform project (it has no \"version\" field)"};
        }
        if (version < 1) r.error(std::to_string(version) + " is not a valid format version");
    }
    if (version > kProjectVersion) {
        throw LoadError{"", "was written by a newer Sketchform (format version " + std::to_string(version) +
                                "; this build reads up to " + std::to_string(kProjectVersion) + ")"};
    }

    Project project;
    std::vector<Component>& components = project.components;
    {
        Reader::Scope scope(r, "components");
        if (r.enter("components", true, false)) {
            components.resize(r.arraySize(kMaxComponents, "components"));
            for (std::size_t i = 0; i < components.size(); ++i) {
                Reader::Scope element(r, i);
                components[i] = readComponent(r);
                if (auto valid = validateComponent(components[i]); !valid) r.error(valid.error().message);
                checkTrack(r, components[i]);
            }
            r.leave();
        }
    }
    checkHierarchy(components);
    project.timeline = readTimeline(r);
    project.references = readReferences(r, base);
    return project;
}

std::string describe(std::string_view source, const LoadError& e) {
    std::string message(source);
    message += e.where.empty() ? " " : ": " + e.where + ": ";
    message += e.what;
    return message;
}

}  // namespace

std::string serializeProject(const Document& document, const std::filesystem::path& baseDirectory) {
    try {
        return serialize(document, baseDirectory);
    } catch (...) {
        // Only allocation can fail here; an empty text is refused by saveProject and by parseProject.
        return {};
    }
}

Result<Document> parseProject(std::string_view text, std::string_view source,
                              const std::filesystem::path& baseDirectory) {
    try {
        Project project = readProject(text, baseDirectory);
        auto document = Document::fromComponents(std::move(project.components), project.timeline);
        if (!document) return fail(source, ": ", document.error().message);
        if (!project.references.empty()) document->setReferences(project.references);
        return std::move(document).value();
    } catch (const LoadError& e) {
        return Error{describe(source, e)};
    } catch (const std::bad_alloc&) {
        return fail(source, " is too large to load (out of memory)");
    } catch (const std::exception& e) {
        // Not expected: the pre-pass and the Reader turn every known failure into a LoadError. This keeps
        // the promise that no exception leaves the module if cereal finds a new way to fail.
        return fail(source, " could not be read: ", e.what());
    } catch (...) {
        return fail(source, " could not be read");
    }
}

Result<void> saveProject(const Document& document, const std::filesystem::path& path) {
    for (const Component& c : document.components()) {
        if (auto valid = validateComponent(c); !valid) {
            return fail("cannot save ", path.string(), ": ", valid.error().message);
        }
        if (auto valid = validateTrack(c, c.track); !valid) {
            return fail("cannot save ", path.string(), ": ", c.name, ": ", valid.error().message);
        }
        // The loader refuses invalid UTF-8, so saving it would make a file that cannot be opened again.
        if (!isValidUtf8(c.name)) {
            return fail("cannot save ", path.string(), ": the name of component ", c.id,
                        " is not valid UTF-8");
        }
    }
    if (auto valid = validateTimeline(document.timeline()); !valid) {
        return fail("cannot save ", path.string(), ": timeline: ", valid.error().message);
    }
    if (auto valid = validateReferences(document.references()); !valid) {
        return fail("cannot save ", path.string(), ": ", valid.error().message);
    }
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::absolute(path, ec).parent_path();
    std::string text;
    try {
        text = serialize(document, ec ? std::filesystem::path() : base);
    } catch (...) {
        return fail("cannot save ", path.string(), ": out of memory");
    }
    return writeFileAtomically(path, text, true);
}

Result<Document> loadProject(const std::filesystem::path& path) {
    auto text = readFile(path, kMaxProjectBytes);
    if (!text) return text.error();
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::absolute(path, ec).parent_path();
    return parseProject(*text, path.string(), ec ? std::filesystem::path() : base);
}

}  // namespace sf
