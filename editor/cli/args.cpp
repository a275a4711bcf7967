// The parser is a single left-to-right pass that sorts arguments into options and positionals, then a
// check of the positionals and options against the chosen command. Keeping the two apart is what lets
// --help win over a missing FILE while an unknown option is still reported in order. Option values are
// kept as text in the first pass, because `--frames` means a range for export and a count for bench.
#include "cli/args.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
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
enum class ValueOption : std::uint8_t { Output, Frame, Frames, Threads, Synthetic, kCount };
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

Invocation only(Command command) {
    Invocation invocation;
    invocation.command = command;
    return invocation;
}

const char* commandName(Command command) {
    switch (command) {
        case Command::Info:
            return "info";
        case Command::Export:
            return "export";
        case Command::Bench:
            return "bench";
        default:
            return nullptr;
    }
}

}  // namespace

Result<Invocation> parseArguments(std::span<const std::string_view> args) {
    bool help = false;
    bool version = false;
    bool json = false;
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
        if (arg == "--json") {
            json = true;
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
        } else if (looksLikeCommandName(word)) {
            return fail("unknown subcommand ", quoted(word), " (subcommands: info, export, bench; to open a ",
                        "file with no extension, write ./", word, ")");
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
                    invocation.command == Command::Export ? " -o OUT.obj)" : ")");
    }

    // Each option against the command it belongs to.
    auto onlyFor = [](std::string_view option, const char* command, const char* usage) {
        return fail("option ", option, " is only for ", command, " (", usage, ")");
    };
    constexpr const char* kExportUsage = "sketchform export FILE -o OUT.obj [--frame N | --frames A-B]";
    constexpr const char* kBenchUsage = "sketchform bench FILE [--frames N] [--threads K] [--json]";
    if (invocation.command == Command::Export) {
        if (!value(ValueOption::Output)) return fail("export needs an output file: ", kExportUsage);
        invocation.output = std::string(*value(ValueOption::Output));
        if (value(ValueOption::Frame) && value(ValueOption::Frames)) {
            return fail("export takes --frame N or --frames A-B, not both");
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
    } else {
        if (value(ValueOption::Output)) return onlyFor("-o", "export", kExportUsage);
        if (value(ValueOption::Frame)) return onlyFor("--frame", "export", kExportUsage);
        if (value(ValueOption::Frames) && !bench) {
            return fail("option --frames is only for export (--frames A-B) and bench (--frames N)");
        }
    }
    if (bench) {
        if (auto text = value(ValueOption::Frames)) {
            Result<int> count = countOption("--frames", *text, 1, kMaxBenchFrames, "frames");
            if (!count) return count.error();
            invocation.benchFrames = *count;
        }
        if (auto text = value(ValueOption::Threads)) {
            Result<int> count = countOption("--threads", *text, 1, kMaxThreads, "threads");
            if (!count) return count.error();
            invocation.threads = *count;
        }
        if (auto text = value(ValueOption::Synthetic)) {
            Result<int> count = countOption("--synthetic", *text, 1, kMaxSyntheticComponents, "components");
            if (!count) return count.error();
            invocation.synthetic = *count;
        }
        invocation.json = json;
    } else {
        if (value(ValueOption::Threads)) return onlyFor("--threads", "bench", kBenchUsage);
        if (value(ValueOption::Synthetic)) return onlyFor("--synthetic", "bench", kBenchUsage);
        if (json) return onlyFor("--json", "bench", kBenchUsage);
    }
    return invocation;
}

std::string usageText(std::string_view program) {
    const std::string p(program);
    return "Usage:\n"
           "  " +
           p +
           " [FILE]\n"
           "      Open a project (.sketchform). Until the editor exists: print its summary and export it\n"
           "      to <stem>.obj in the current directory. Without FILE: the default scene from assets/.\n"
           "  " +
           p +
           " info FILE\n"
           "      List FILE's components: kind, vertex and face counts, world bounds, and any generation\n"
           "      error.\n"
           "  " +
           p +
           " export FILE -o OUT.obj [--frame N | --frames A-B]\n"
           "      Write FILE's visible components to a Wavefront OBJ file (and OUT.mtl with their\n"
           "      colours). --frame N exports the animation at frame N; --frames A-B writes one file per\n"
           "      frame, OUT_0001.obj and so on (or into OUT when it is a directory or ends in '/').\n"
           "  " +
           p +
           " bench (FILE | --synthetic N) [--frames N] [--threads K] [--json]\n"
           "      Play the animation without a display and report the time to evaluate and regenerate\n"
           "      each frame (min, median, max), components regenerated per frame, vertices per second\n"
           "      and peak memory. --synthetic N benchmarks N lathes of 200 x 64, all animated.\n"
           "  " +
           p +
           " --help | --version\n"
           "\n"
           "Options:\n"
           "  -o, --output OUT   the OBJ file (or, with --frames, the folder or name pattern) export writes\n"
           "      --frame N      export: the frame to export (may be fractional)\n"
           "      --frames A-B   export: write whole frames A to B, one numbered OBJ each\n"
           "      --frames N     bench: play N frames (default: the timeline, start to end)\n"
           "      --threads K    bench: worker threads (default: the machine's cores)\n"
           "      --synthetic N  bench: a generated scene of N animated lathes instead of FILE\n"
           "      --json         bench: print the results as one JSON object\n"
           "  -h, --help         show this help\n"
           "      --version      show the version\n"
           "  --                 end of options; the next argument is a FILE even if it reads like a "
           "command\n"
           "\n"
           "Exit status: 0 on success; 1 when a file cannot be read or written or a component fails to\n"
           "generate (the other components are still listed and exported); 2 for a wrong command line.\n";
}

}  // namespace sf::cli
