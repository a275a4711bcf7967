// The parser is a single left-to-right pass that sorts arguments into options and positionals, then a
// check of the positionals and options against the chosen command. Keeping the two apart is what lets
// --help win over a missing FILE while an unknown option is still reported in order. Option values are
// kept as text in the first pass, because `--frames` means a range for export and a count for bench.
#include "cli/args.hpp"

#include <sketchform/generate/params.hpp>
#include <sketchform/surface/fuse.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace sf::cli {
namespace {

bool looksLikeCommandName(std::string_view word) {
    return !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
               c == '_';
    });
}

// Built by appending: g++ 12 at -O3 reports a false -Wrestrict overlap for "'" + std::string(text)
// (GCC bug 105651).
std::string quoted(std::string_view text) {
    std::string out(1, '\'');
    out.append(text);
    out += '\'';
    return out;
}

// Options that take a value, with what the value is (for messages).
enum class ValueOption : std::uint8_t {
    Output,
    Frame,
    Frames,
    Threads,
    Synthetic,
    Size,
    Camera,
    Device,
    Benchmark,
    Tolerance,
    Regen,
    Subdivide,
    Save,
    Chunk,
    Join,
    Animated,
    Rings,
    Points,
    Plot,
    Csv,
    Detail,
    Samples,
    Voxel,
    Smooth,
    StaticLayer,
    Orbit,
    kCount
};
struct ValueOptionSpec {
    std::string_view name;   // the long spelling
    std::string_view value;  // what to give, for "needs ..."
};
constexpr std::array<ValueOptionSpec, static_cast<std::size_t>(ValueOption::kCount)> kValueOptions{{
    {"--output", "a file name (the OBJ file to write)"},
    {"--frame", "a frame number"},
    {"--frames", "a frame range A-B (export) or a frame count (bench)"},
    {"--threads", "a number of threads"},
    {"--synthetic", "a number of components"},
    {"--size", "an image size WxH, such as 1280x720"},
    {"--camera", "a view: front, side, top or orbit:DEG"},
    {"--device", "a device name (see --list-devices)"},
    {"--benchmark", "a number of frames"},
    {"--tolerance", "a distance in model units or a percentage, such as 0.1%"},
    {"--regen", "a vertex pass: cpu, gpu or auto"},
    {"--subdivide", "a subdivision level from 0 to 3"},
    {"--save", "a project file to write"},
    {"--chunk", "a part I/N of the frame range, such as 2/4"},
    {"--join", "a video file to write (.mp4 or .gif)"},
    {"--animated", "a number of animated components"},
    {"--rings", "a number of rings per lathe"},
    {"--points", "a number of points per ring"},
    {"--plot", "an SVG file to write"},
    {"--csv", "a CSV file to write"},
    {"--detail", "a level of detail: full, screen or preview"},
    {"--samples", "a sample count: 1 or 4"},
    {"--voxel", "a voxel size in model units, such as 0.02"},
    {"--smooth", "a number of smoothing iterations"},
    {"--static-layer", "auto or off"},
    {"--orbit", "degrees a frame, such as 1"},
}};

// A whole decimal number, all of `text`, in [lo, hi].
std::optional<long long> parseInteger(std::string_view text, long long lo, long long hi) {
    long long value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || value < lo || value > hi) return std::nullopt;
    return value;
}

Result<int> countOption(std::string_view spelling, std::string_view text, int lo, int hi, const char* what) {
    std::optional<long long> value = parseInteger(text, lo, hi);
    if (!value) {
        return fail("option ", spelling, " needs a whole number of ", what, " from ", lo, " to ", hi,
                    " (got ", quoted(text), ")");
    }
    return static_cast<int>(*value);
}

Result<float> frameOption(std::string_view text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value) || std::abs(value) > kMaxFrameArgument) {
        return fail("option --frame needs a frame number between ", -kMaxFrameArgument, " and ",
                    kMaxFrameArgument, " (got ", quoted(text), ")");
    }
    return static_cast<float>(value);
}

// A-B: two whole frames, each possibly negative ("-10-5" is -10 to 5), A <= B.
Result<FrameRange> rangeOption(std::string_view text) {
    auto bad = [&] {
        return fail("option --frames needs a range of whole frames A-B with A <= B, such as 1-48 (got ",
                    quoted(text), ")");
    };
    const std::size_t dash = text.find('-', 1);  // the first '-' that is not A's sign
    if (dash == std::string_view::npos) return bad();
    const auto limit = static_cast<long long>(kMaxFrameArgument);
    std::optional<long long> a = parseInteger(text.substr(0, dash), -limit, limit);
    std::optional<long long> b = parseInteger(text.substr(dash + 1), -limit, limit);
    if (!a || !b || *a > *b) return bad();
    return FrameRange{static_cast<int>(*a), static_cast<int>(*b)};
}

// T (model units) or T% (of each component's largest extent): finite, positive, a percentage <= 100.
Result<std::pair<float, bool>> toleranceOption(std::string_view text) {
    const bool percent = text.ends_with('%');
    const std::string_view digits = percent ? text.substr(0, text.size() - 1) : text;
    double value = 0.0;
    const char* end = digits.data() + digits.size();
    auto [ptr, ec] = std::from_chars(digits.data(), end, value);
    if (digits.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value <= 0.0 ||
        (percent && value > 100.0) || (!percent && value > 1e6)) {
        return fail(
            "option --tolerance needs a positive distance in model units (such as 0.002) or a "
            "percentage of each component's size up to 100% (such as 0.1%) (got ",
            quoted(text), ")");
    }
    return std::pair{static_cast<float>(percent ? value / 100.0 : value), percent};
}

// --voxel SIZE: model units, finite and positive (at most 1e6, far beyond any model).
Result<float> voxelOption(std::string_view text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value <= 0.0 ||
        value > 1e6 || static_cast<float>(value) <= 0.0f) {
        return fail("option --voxel needs a positive voxel size in model units, such as 0.02 (got ",
                    quoted(text), ")");
    }
    return static_cast<float>(value);
}

// I/N: whole numbers, 1 <= I <= N <= the range's frame count.
Result<Chunk> chunkOption(std::string_view text, const FrameRange& range) {
    const std::size_t slash = text.find('/');
    const long long frames = range.count();
    constexpr long long kLargestCount = 2'147'483'647;  // ranges are checked below, each with its message
    std::optional<long long> index = slash == std::string_view::npos
                                         ? std::nullopt
                                         : parseInteger(text.substr(0, slash), 0, kLargestCount);
    std::optional<long long> count = slash == std::string_view::npos
                                         ? std::nullopt
                                         : parseInteger(text.substr(slash + 1), 0, kLargestCount);
    if (!index || !count) {
        return fail("option --chunk needs I/N, part I of N parts of the frame range, such as 2/4 (got ",
                    quoted(text), ")");
    }
    if (*count < 1) return fail("option --chunk ", text, ": the number of parts must be at least 1");
    if (*index < 1 || *index > *count) {
        return fail("option --chunk ", text, ": part ", *index, " is not one of 1 to ", *count);
    }
    if (*count > frames) {
        return fail("option --chunk ", text, ": ", *count, " parts of the ", frames,
                    frames == 1 ? " frame " : " frames ", range.first, "-", range.last,
                    " would leave some empty (at most ", frames, ")");
    }
    return Chunk{static_cast<int>(*index), static_cast<int>(*count)};
}

Invocation only(Command command) {
    Invocation invocation;
    invocation.command = command;
    return invocation;
}

Result<std::pair<std::uint32_t, std::uint32_t>> sizeOption(std::string_view text) {
    auto bad = [&] {
        return fail("option --size needs WIDTHxHEIGHT in pixels, each 1 to ", kMaxImageSide,
                    ", such as 1280x720 (got ", quoted(text), ")");
    };
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) return bad();
    std::optional<long long> w = parseInteger(text.substr(0, x), 1, kMaxImageSide);
    std::optional<long long> h = parseInteger(text.substr(x + 1), 1, kMaxImageSide);
    if (!w || !h) return bad();
    return std::pair{static_cast<std::uint32_t>(*w), static_cast<std::uint32_t>(*h)};
}

Result<CameraChoice> cameraOption(std::string_view text) {
    CameraChoice choice;
    if (text == "front") {
        choice.view = CameraView::Front;
    } else if (text == "side") {
        choice.view = CameraView::Side;
    } else if (text == "top") {
        choice.view = CameraView::Top;
    } else if (text.starts_with("orbit:")) {
        const std::string_view degrees = text.substr(6);
        double value = 0.0;
        auto [ptr, ec] = std::from_chars(degrees.data(), degrees.data() + degrees.size(), value);
        if (degrees.empty() || ec != std::errc() || ptr != degrees.data() + degrees.size() ||
            !std::isfinite(value) || std::abs(value) > 1e6) {
            return fail("option --camera orbit:DEG needs a number of degrees (got ", quoted(text), ")");
        }
        choice.yawDegrees = static_cast<float>(value);
    } else {
        return fail("option --camera needs front, side, top or orbit:DEG (got ", quoted(text), ")");
    }
    return choice;
}

const char* commandName(Command command) {
    switch (command) {
        case Command::Info:
            return "info";
        case Command::Export:
            return "export";
        case Command::Bench:
            return "bench";
        case Command::Render:
            return "render";
        default:
            return nullptr;
    }
}

}  // namespace

FrameRange chunkOf(FrameRange range, Chunk chunk) {
    const long long frames = range.count();
    const long long begin = (chunk.index - 1) * frames / chunk.count;
    const long long end = chunk.index * frames / chunk.count;  // one past
    return FrameRange{static_cast<int>(range.first + begin), static_cast<int>(range.first + end - 1)};
}

Result<Invocation> parseArguments(std::span<const std::string_view> args) {
    bool help = false;
    bool version = false;
    bool json = false;
    bool render = false;
    bool readback = false;
    bool preview = false;
    bool listDevices = false;
    bool play = false;
    bool printLayout = false;
    bool draw = false;
    bool skipExisting = false;
    bool fuse = false;
    bool optionsEnded = false;
    // Whether the first positional came after `--`: then it is a FILE even if it reads like a command.
    bool firstPositionalIsFile = false;
    std::array<std::optional<std::string_view>, kValueOptions.size()> values;
    std::vector<std::string_view> positionals;

    auto setValue = [&values](ValueOption option, std::string_view value,
                              std::string_view spelling) -> Result<void> {
        const ValueOptionSpec& spec = kValueOptions[static_cast<std::size_t>(option)];
        if (value.empty()) return fail("option ", quoted(spelling), " needs ", spec.value);
        std::optional<std::string_view>& slot = values[static_cast<std::size_t>(option)];
        if (slot) {
            return fail("option ", spec.name, " is given twice (", quoted(*slot), " and ", quoted(value),
                        ")");
        }
        slot = value;
        return {};
    };

    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (!optionsEnded && arg == "--") {
            optionsEnded = true;
            continue;
        }
        // A lone "-" is a positional by convention (it would name standard input); it then fails to load
        // as a file, with a message naming it, rather than as an unknown option.
        if (optionsEnded || arg.size() < 2 || arg[0] != '-') {
            if (positionals.empty() && optionsEnded) firstPositionalIsFile = true;
            positionals.push_back(arg);
            continue;
        }
        if (arg == "-h" || arg == "--help") {
            help = true;
            continue;
        }
        if (arg == "--version") {
            version = true;
            continue;
        }
        if (bool* flag = arg == "--json"            ? &json
                         : arg == "--render"        ? &render
                         : arg == "--readback"      ? &readback
                         : arg == "--preview"       ? &preview
                         : arg == "--list-devices"  ? &listDevices
                         : arg == "--play"          ? &play
                         : arg == "--print-layout"  ? &printLayout
                         : arg == "--draw"          ? &draw
                         : arg == "--skip-existing" ? &skipExisting
                         : arg == "--fuse"          ? &fuse
                                                    : nullptr) {
            *flag = true;
            continue;
        }
        // -o OUT, -oOUT, and the value options' `--name VALUE` and `--name=VALUE`.
        std::optional<ValueOption> option;
        std::optional<std::string_view> inlineValue;
        std::string_view spelling = arg;  // the option's name as written, for messages
        if (arg == "-o") {
            option = ValueOption::Output;
        } else if (arg.starts_with("-o") && !arg.starts_with("--")) {
            option = ValueOption::Output;
            inlineValue = arg.substr(2);
            spelling = "-o";
        } else {
            for (std::size_t k = 0; k < kValueOptions.size(); ++k) {
                const std::string_view name = kValueOptions[k].name;
                if (arg == name) {
                    option = static_cast<ValueOption>(k);
                } else if (arg.size() > name.size() && arg.starts_with(name) && arg[name.size()] == '=') {
                    option = static_cast<ValueOption>(k);
                    inlineValue = arg.substr(name.size() + 1);
                    spelling = name;
                }
            }
        }
        if (!option) return fail("unknown option ", quoted(arg));
        if (!inlineValue) {
            if (i + 1 >= args.size()) {
                return fail("option ", quoted(arg), " needs ",
                            kValueOptions[static_cast<std::size_t>(*option)].value);
            }
            inlineValue = args[++i];
        }
        if (Result<void> set = setValue(*option, *inlineValue, spelling); !set) return set.error();
    }

    if (help) return only(Command::Help);
    if (version) return only(Command::Version);
    if (listDevices) {
        if (!positionals.empty()) {
            return fail("--list-devices takes no other arguments (got ", quoted(positionals.front()), ")");
        }
        return only(Command::ListDevices);
    }

    Invocation invocation;
    std::size_t firstFile = 0;  // index in `positionals` of the FILE argument
    if (!positionals.empty() && !firstPositionalIsFile) {
        const std::string_view word = positionals.front();
        if (word == "info") {
            invocation.command = Command::Info;
            firstFile = 1;
        } else if (word == "export") {
            invocation.command = Command::Export;
            firstFile = 1;
        } else if (word == "bench") {
            invocation.command = Command::Bench;
            firstFile = 1;
        } else if (word == "render") {
            invocation.command = Command::Render;
            firstFile = 1;
        } else if (looksLikeCommandName(word)) {
            return fail("unknown subcommand ", quoted(word),
                        " (subcommands: info, export, bench, render; to ",
                        "open a file with no extension, write ./", word, ")");
        }
    }

    auto value = [&values](ValueOption option) { return values[static_cast<std::size_t>(option)]; };
    const char* name = commandName(invocation.command);
    const bool bench = invocation.command == Command::Bench;
    const bool synthetic = bench && value(ValueOption::Synthetic).has_value();
    if (positionals.size() > firstFile + 1) {
        std::string hint = name ? name : "sketchform";
        hint += name ? " takes one FILE" : " opens one FILE";
        return fail("unexpected argument ", quoted(positionals[firstFile + 1]), " (", hint, ")");
    }
    if (positionals.size() == firstFile + 1) {
        if (positionals[firstFile].empty()) return fail("the FILE argument is empty");
        if (synthetic) {
            return fail("bench takes a FILE or --synthetic N, not both (got ", quoted(positionals[firstFile]),
                        " and --synthetic)");
        }
        invocation.file = std::string(positionals[firstFile]);
    } else if (bench && !synthetic) {
        return fail("bench needs a project FILE or --synthetic N (sketchform bench FILE)");
    } else if (name && !bench) {
        return fail(name, " needs a project FILE (sketchform ", name, " FILE",
                    invocation.command == Command::Export   ? " -o OUT.obj)"
                    : invocation.command == Command::Render ? " -o OUT.png)"
                                                            : ")");
    }

    // Each option against the command it belongs to.
    const Command command = invocation.command;
    const bool exportOrRender = command == Command::Export || command == Command::Render;
    const bool editor = command == Command::Open;
    const bool renders = command == Command::Render || (bench && render) || editor;
    auto onlyFor = [](std::string_view option, const char* commands) {
        return fail("option ", option, " is only for ", commands, " (see --help)");
    };
    if (exportOrRender) {
        const char* usage =
            command == Command::Export
                ? "sketchform export FILE -o OUT.obj|OUT.glb|OUT.gltf [--frame N | --frames A-B]"
                : "sketchform render FILE -o OUT.png [--frame N | --frames A-B]";
        if (!value(ValueOption::Output)) return fail(name, " needs an output file: ", usage);
        invocation.output = std::string(*value(ValueOption::Output));
        if (value(ValueOption::Frame) && value(ValueOption::Frames)) {
            return fail(name, " takes --frame N or --frames A-B, not both");
        }
        if (auto text = value(ValueOption::Frame)) {
            Result<float> frame = frameOption(*text);
            if (!frame) return frame.error();
            invocation.frame = *frame;
        }
        if (auto text = value(ValueOption::Frames)) {
            Result<FrameRange> range = rangeOption(*text);
            if (!range) return range.error();
            invocation.frames = *range;
        }
        if (auto text = value(ValueOption::Chunk)) {
            if (!invocation.frames) {
                return fail("option --chunk needs --frames A-B, the range to split (", name,
                            " FILE --frames 1-48 --chunk 2/4 -o DIR/)");
            }
            Result<Chunk> chunk = chunkOption(*text, *invocation.frames);
            if (!chunk) return chunk.error();
            invocation.chunk = *chunk;
        }
        if (skipExisting && !invocation.frames) {
            return fail(
                "option --skip-existing needs --frames A-B (it skips the frames of the range whose "
                "file exists)");
        }
        invocation.skipExisting = skipExisting;
        if (auto text = value(ValueOption::Join)) {
            if (command != Command::Render) return onlyFor("--join", "render");
            if (!invocation.frames) {
                return fail(
                    "option --join needs --frames A-B, the frames to join (render FILE --frames "
                    "1-48 -o DIR/ --join OUT.mp4)");
            }
            if (invocation.chunk) return fail("option --join joins the whole range; it takes no --chunk");
            if (skipExisting) return fail("option --join renders nothing; it takes no --skip-existing");
            invocation.join = std::string(*text);
        }
        if (auto text = value(ValueOption::Tolerance)) {
            if (command != Command::Export) return onlyFor("--tolerance", "export to glTF");
            Result<std::pair<float, bool>> tolerance = toleranceOption(*text);
            if (!tolerance) return tolerance.error();
            invocation.tolerance = tolerance->first;
            invocation.toleranceRelative = tolerance->second;
        }
        if (command == Command::Export && fuse) {
            if (invocation.tolerance) {
                return fail("option --tolerance is for glTF morph targets; a fused export has none (--fuse)");
            }
            invocation.fuse = true;
            if (auto text = value(ValueOption::Voxel)) {
                Result<float> voxel = voxelOption(*text);
                if (!voxel) return voxel.error();
                invocation.voxel = *voxel;
            }
            if (auto text = value(ValueOption::Smooth)) {
                Result<int> passes =
                    countOption("--smooth", *text, 0, kMaxFuseSmoothIterations, "iterations");
                if (!passes) return passes.error();
                invocation.smooth = *passes;
            }
        }
    } else {
        if (value(ValueOption::Chunk)) return onlyFor("--chunk", "export and render");
        if (skipExisting) return onlyFor("--skip-existing", "export and render");
        if (value(ValueOption::Join)) return onlyFor("--join", "render");
        if (value(ValueOption::Tolerance)) return onlyFor("--tolerance", "export to glTF");
        if (value(ValueOption::Output)) return onlyFor("-o", "export and render");
        if (value(ValueOption::Frame) && !editor) return onlyFor("--frame", "export, render and the editor");
        if (value(ValueOption::Frames) && !bench) {
            return fail(
                "option --frames is only for export and render (--frames A-B) and bench (--frames N)");
        }
    }
    if (!invocation.fuse) {
        if (fuse) return onlyFor("--fuse", "export");
        if (value(ValueOption::Voxel))
            return fail("option --voxel needs --fuse (export FILE --fuse -o OUT.obj --voxel SIZE)");
        if (value(ValueOption::Smooth))
            return fail("option --smooth needs --fuse (export FILE --fuse -o OUT.obj --smooth ITER)");
    }
    if (renders) {
        if (auto text = value(ValueOption::Size)) {
            Result<std::pair<std::uint32_t, std::uint32_t>> size = sizeOption(*text);
            if (!size) return size.error();
            invocation.width = size->first;
            invocation.height = size->second;
        }
        if (auto text = value(ValueOption::Device)) invocation.device = std::string(*text);
        if (auto text = value(ValueOption::Regen)) {
            if (*text == "auto") {
                invocation.regen = RegenMode::Auto;
            } else if (*text == "cpu") {
                invocation.regen = RegenMode::Cpu;
            } else if (*text == "gpu") {
                invocation.regen = RegenMode::Gpu;
            } else {
                return fail("option --regen takes cpu, gpu or auto, not ", quoted(*text));
            }
        }
        if (command == Command::Open) {
            // The editor's viewport has its own level of detail (screen detail, with the preview's rule
            // under frame-time pressure) and multisampling.
            if (value(ValueOption::Detail)) return onlyFor("--detail", "render and bench --render");
            if (value(ValueOption::Samples)) return onlyFor("--samples", "render and bench --render");
        } else {
            if (auto text = value(ValueOption::Detail)) {
                if (*text == "full") {
                    invocation.detail = DetailMode::Full;
                } else if (*text == "screen") {
                    invocation.detail = DetailMode::Screen;
                } else if (*text == "preview") {
                    invocation.detail = DetailMode::Preview;
                } else {
                    return fail("option --detail takes full, screen or preview, not ", quoted(*text));
                }
            }
            if (preview && bench) {
                if (invocation.detail && *invocation.detail != DetailMode::Preview) {
                    return fail("option --preview is --detail preview; it cannot go with --detail ",
                                *value(ValueOption::Detail));
                }
                invocation.detail = DetailMode::Preview;
            }
            if (auto text = value(ValueOption::Samples)) {
                if (*text != "1" && *text != "4")
                    return fail("option --samples takes 1 or 4, not ", quoted(*text));
                invocation.samples = *text == "1" ? 1 : 4;
            }
        }
    } else {
        if (value(ValueOption::Size)) return onlyFor("--size", "the editor, render and bench --render");
        if (value(ValueOption::Device)) return onlyFor("--device", "the editor, render and bench --render");
        if (value(ValueOption::Regen)) return onlyFor("--regen", "the editor, render and bench --render");
        if (value(ValueOption::Detail)) return onlyFor("--detail", "render and bench --render");
        if (value(ValueOption::Samples)) return onlyFor("--samples", "render and bench --render");
    }
    if (command == Command::Render) {
        if (auto text = value(ValueOption::Camera)) {
            Result<CameraChoice> camera = cameraOption(*text);
            if (!camera) return camera.error();
            invocation.camera = *camera;
        }
    } else if (value(ValueOption::Camera)) {
        return onlyFor("--camera", "render");
    }
    // --subdivide N: every component at level N, for export and bench (the scene as saved otherwise).
    if (command == Command::Export || bench) {
        if (auto text = value(ValueOption::Subdivide)) {
            Result<int> level = countOption("--subdivide", *text, 0, kMaxSubdivisionLevel, "levels");
            if (!level) return level.error();
            invocation.subdivide = *level;
        }
    } else if (value(ValueOption::Subdivide)) {
        return onlyFor("--subdivide", "export and bench");
    }
    if (bench) {
        if (auto text = value(ValueOption::Frames)) {
            Result<int> count = countOption("--frames", *text, 1, kMaxBenchFrames, "frames");
            if (!count) return count.error();
            invocation.benchFrames = *count;
        }
        if (auto text = value(ValueOption::Synthetic)) {
            Result<int> count = countOption("--synthetic", *text, 1, kMaxSyntheticComponents, "components");
            if (!count) return count.error();
            invocation.synthetic = *count;
        }
        // The synthetic scene's shape: only with --synthetic.
        struct SyntheticOption {
            ValueOption option;
            const char* spelling;
            int lo, hi;
            const char* what;
            std::optional<int>* into;
        };
        const int components = invocation.synthetic.value_or(0);
        for (const SyntheticOption& o :
             {SyntheticOption{ValueOption::Animated, "--animated", 0, components, "animated components",
                              &invocation.animated},
              SyntheticOption{ValueOption::Rings, "--rings", 2, kMaxSyntheticRings, "rings",
                              &invocation.rings},
              SyntheticOption{ValueOption::Points, "--points", kMinPointsPerRing, kMaxPointsPerRing,
                              "points per ring", &invocation.points}}) {
            auto text = value(o.option);
            if (!text) continue;
            if (!invocation.synthetic) {
                return fail("option ", o.spelling, " shapes the synthetic scene: it needs --synthetic N");
            }
            Result<int> count = countOption(o.spelling, *text, o.lo, o.hi, o.what);
            if (!count) return count.error();
            *o.into = *count;
        }
        if (invocation.synthetic) {
            const long long total = static_cast<long long>(*invocation.synthetic) *
                                    invocation.rings.value_or(200) * invocation.points.value_or(64);
            if (total > kMaxSyntheticVertices) {
                return fail("bench --synthetic ", *invocation.synthetic, " lathes of ",
                            invocation.rings.value_or(200), " x ", invocation.points.value_or(64),
                            " would be ", total, " vertices, more than the ", kMaxSyntheticVertices,
                            " a benchmark may make (32 GB of vertex streams)");
            }
        }
        if (auto text = value(ValueOption::Save)) invocation.save = std::string(*text);
        if (auto text = value(ValueOption::Plot)) invocation.plot = std::string(*text);
        if (auto text = value(ValueOption::Csv)) invocation.csv = std::string(*text);
        if (readback && !render) {
            return fail("option --readback needs --render (bench FILE --render --readback)");
        }
        if (preview && !render)
            return fail("option --preview needs --render (bench FILE --render --preview)");
        if (auto text = value(ValueOption::StaticLayer)) {
            if (!render) {
                return fail("option --static-layer needs --render (bench FILE --render --static-layer off)");
            }
            if (*text != "auto" && *text != "off") {
                return fail("option --static-layer takes auto or off, not ", quoted(*text));
            }
            invocation.staticLayer = *text == "auto";
        }
        if (auto text = value(ValueOption::Orbit)) {
            if (!render) return fail("option --orbit needs --render (bench FILE --render --orbit 1)");
            double degrees = 0.0;
            auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), degrees);
            if (ec != std::errc() || ptr != text->data() + text->size() || !std::isfinite(degrees) ||
                std::abs(degrees) > 360.0) {
                return fail("option --orbit takes degrees a frame from -360 to 360, such as 1 (got ",
                            quoted(*text), ")");
            }
            invocation.orbitDegrees = static_cast<float>(degrees);
        }
        invocation.json = json;
        invocation.render = render;
        invocation.readback = readback;
    } else {
        if (value(ValueOption::Synthetic)) return onlyFor("--synthetic", "bench");
        if (value(ValueOption::Animated)) return onlyFor("--animated", "bench --synthetic N");
        if (value(ValueOption::Rings)) return onlyFor("--rings", "bench --synthetic N");
        if (value(ValueOption::Points)) return onlyFor("--points", "bench --synthetic N");
        if (value(ValueOption::Plot)) return onlyFor("--plot", "bench");
        if (value(ValueOption::Csv)) return onlyFor("--csv", "bench");
        if (value(ValueOption::StaticLayer)) return onlyFor("--static-layer", "bench --render");
        if (value(ValueOption::Orbit)) return onlyFor("--orbit", "bench --render");
        if (value(ValueOption::Save)) return onlyFor("--save", "bench");
        if (json) return onlyFor("--json", "bench");
        if (render) return onlyFor("--render", "bench");
        if (readback) return onlyFor("--readback", "bench --render");
        if (preview) return onlyFor("--preview", "bench --render");
    }
    if (bench || exportOrRender) {
        if (auto text = value(ValueOption::Threads)) {
            Result<int> count = countOption("--threads", *text, 1, kMaxThreads, "threads");
            if (!count) return count.error();
            invocation.threads = *count;
        }
    } else if (value(ValueOption::Threads)) {
        return onlyFor("--threads", "bench, render and export");
    }
    if (editor) {
        if (auto text = value(ValueOption::Benchmark)) {
            Result<int> count = countOption("--benchmark", *text, 1, kMaxBenchFrames, "frames");
            if (!count) return count.error();
            invocation.editorBenchmark = *count;
        }
        if (draw && !invocation.editorBenchmark) {
            return fail("option --draw needs --benchmark N (sketchform FILE --benchmark N --draw)");
        }
        if (auto text = value(ValueOption::Frame)) {  // the frame the editor opens at
            Result<float> frame = frameOption(*text);
            if (!frame) return frame.error();
            invocation.frame = *frame;
        }
        invocation.play = play;
        invocation.printLayout = printLayout;
        invocation.editorDraws = draw;
    } else {
        if (value(ValueOption::Benchmark)) return onlyFor("--benchmark", "the editor (sketchform FILE)");
        if (play) return onlyFor("--play", "the editor (sketchform FILE)");
        if (printLayout) return onlyFor("--print-layout", "the editor (sketchform FILE)");
        if (draw) return onlyFor("--draw", "the editor's --benchmark");
    }
    return invocation;
}

std::string usageText(std::string_view program) {
    std::string text = R"(Usage:
  {p} [FILE] [--size WxH] [--device NAME] [--frame N] [--play] [--benchmark N [--draw]] [--print-layout]
      Open the editor on FILE (.sketchform; a file that does not exist yet is a new project
      that Save writes there). Without FILE: an untitled copy of the default scene. Needs a
      display. --frame N opens it at frame N; --play starts playing the timeline; --benchmark N draws N frames as fast as
      possible and prints the frame time split (UI, regeneration, drawing, presenting), with
      --draw while strokes are drawn on the canvas;
      --print-layout prints where the canvas and viewport are, for scripts driving the window.
  {p} info FILE
      List FILE's components: kind, vertex and face counts, world bounds, and any generation
      error.
  {p} export FILE -o OUT.obj [--frame N | --frames A-B] [--subdivide N]
      Write FILE's visible components to a Wavefront OBJ file (and OUT.mtl with their
      colours). --frame N exports the animation at frame N; --frames A-B writes one file per
      frame, OUT_0001.obj and so on (or into OUT when it is a directory or ends in '/').
      Each component is subdivided at its own level, or at --subdivide N (0 to 3).
      --frames A-B with --chunk I/N writes only part I of N of the range (for a cluster's job
      array), --skip-existing only the frames whose file is missing.
  {p} export FILE -o OUT.glb|OUT.gltf [--frame N | --frames A-B] [--tolerance T] [--subdivide N]
      Write FILE as glTF 2.0 (.glb binary, or .gltf with OUT.bin beside it): the hierarchy,
      meshes and materials, and for an animated project its timeline as glTF animation
      (transforms, visibility, and shapes as morph targets within --tolerance: model units,
      or a percentage of each component's size; default 0.1%). --frame N writes the pose at
      N as a still; --frames A-B animates only those frames.
  {p} export FILE --fuse -o OUT.obj|OUT.glb [--voxel SIZE] [--smooth ITER] [--frame N | --frames A-B]
      Write FILE's visible components as ONE closed mesh (OpenVDB: each component to a signed
      distance field, their union, meshed back to quads): OBJ with vertex colours, or .glb with
      COLOR_0. --voxel SIZE in model units (default: the longest side / 256), --smooth ITER rounds
      the creases where components meet (default 0). --frames A-B fuses each frame into its own
      file, named as for the OBJ frames.
  {p} render FILE -o OUT.png [--frame N | --frames A-B] [--size WxH] [--camera VIEW] [--regen MODE]
        [--detail MODE] [--samples N]
      Draw FILE with the Vulkan renderer, without a window. --frames A-B writes numbered PNGs
      (OUT_0001.png..., or into OUT/), or a video when OUT ends in .mp4 or .gif (needs ffmpeg);
      a video or OUT/ without --frames is the whole timeline. --chunk I/N and --skip-existing
      split and resume a range of PNG frames, as for export; every frame's file is the same
      in any part.
  {p} render FILE --frames A-B -o DIR/ --join OUT.mp4|OUT.gif
      Encode the range's frames, already rendered into DIR/, into one video (the one a single
      render -o OUT.mp4 writes). Missing frames are named and nothing is written.
  {p} bench (FILE | --synthetic N [--animated K] [--rings R] [--points P]) [--frames N]
        [--threads K] [--json] [--plot OUT.svg] [--csv OUT.csv] [--render] [--subdivide N]
        [--save OUT.sketchform]
      Play the animation without a display and report the time to evaluate and regenerate
      each frame (min, median, max), components regenerated per frame, vertices per second
      and peak memory. --synthetic N benchmarks N lathes of R x P (default 200 x 64), K of
      them animated (default all). --render also draws every frame (and --readback copies it
      back), timed apart. --plot draws the per-frame times as an SVG, --csv writes them.
  {p} --list-devices
      List the Vulkan devices and which one the renderer would choose.
  {p} --help | --version

Options:
  -o, --output OUT   export: the .obj, .glb or .gltf file; render: the PNG, folder, .mp4 or .gif;
                     with --frames, a name (OUT_0001...) or a folder (ending in '/')
      --frame N      export, render: the frame (may be fractional)
      --frames A-B   export, render: whole frames A to B, one numbered file each (glTF: one
                     file animating them)
      --tolerance T  export to glTF: how far blended morph targets may stray from a frame's
                     true mesh: T model units, or T% of each component's size (default 0.1%)
      --subdivide N  export, bench: every component subdivided N times (0 to 3, Catmull-Clark
                     on the limit surface, as Blender's Subdivision Surface); default: each
                     component's own level
      --fuse         export: all visible components as one closed mesh (.obj or .glb)
      --voxel SIZE   export --fuse: the voxel size in model units (default: longest side / 256;
                     refused when it would need more than 4 GB)
      --smooth ITER  export --fuse: mean-curvature passes on the creases where components meet
                     (0 to 100, default 0)
      --save OUT     bench: also write the scene benchmarked (with --subdivide) as a project, to
                     open in the editor or export for another tool
      --chunk I/N    export, render with --frames: only part I of N near-equal parts of the
                     range (1-based: --chunk $SLURM_ARRAY_TASK_ID/N); file names as for all
      --skip-existing  export, render with --frames: leave frames whose file exists (files are
                     written whole and renamed into place, so an existing one is complete)
      --join OUT     render with --frames: join the frames under -o into the video OUT
      --frames N     bench: play N frames (default: the timeline, start to end)
      --size WxH     render, bench --render: image size in pixels (default 1280x720)
      --camera VIEW  render: front, side, top or orbit:DEG (default orbit:30), framed on the scene
      --device NAME  render, bench --render: the Vulkan device whose name contains NAME (also
                     SKETCHFORM_DEVICE); default: a discrete GPU, then integrated, then lavapipe
      --detail MODE  render, bench --render: full (each component's own settings), screen (as
                     coarse as the screen cannot tell: within half a pixel of full) or preview (the
                     editor's playback rule, 16 ms budget); default: full for render, screen for bench
      --samples N    render, bench --render: 1 or 4 samples a pixel (multisampling; default 4)
      --regen MODE   render, bench --render, the editor: where vertices are made each frame: cpu
                     (uploaded), gpu (a compute shader expands the rings; only they are uploaded)
                     or auto (default: gpu on a GPU, cpu on lavapipe, where it is faster)
      --threads K    bench, render, export: worker threads (default: the machine's cores); the
                     files written do not depend on it
      --synthetic N  bench: a generated scene of N lathes instead of FILE (see --animated, --rings,
                     --points; at most 1,000,000,000 vertices in all)
      --animated K   bench --synthetic: only the first K lathes animated, the others still
      --rings R      bench --synthetic: rings along each lathe (default 200)
      --points P     bench --synthetic: points around each ring (default 64)
      --plot OUT.svg bench: a plot of each frame's evaluation and render time and regenerated count
      --csv OUT.csv  bench: the same per-frame rows as CSV
      --json         bench: print the results as one JSON object
      --render       bench: also render each frame; --readback: and read it back;
                     --preview: --detail preview
      --orbit DEG    bench --render: turn the camera DEG degrees round the scene every frame (an
                     orbit: every component's detail is chosen again, nothing is static on screen)
      --static-layer MODE
                     bench --render: auto (default: while the camera rests, components that did
                     not change are drawn once and copied in) or off (every frame draws all)
  -h, --help         show this help
      --version      show the version
  --                 end of options; the next argument is a FILE even if it reads like a command

Exit status: 0 on success; 1 when a file cannot be read or written or a component fails to
generate (the other components are still listed and exported); 2 for a wrong command line.
)";
    const std::string name(program);
    for (std::size_t at = text.find("{p}"); at != std::string::npos;
         at = text.find("{p}", at + name.size())) {
        text.replace(at, 3, name);
    }
    return text;
}

}  // namespace sf::cli
