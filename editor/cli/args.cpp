// The parser is a single left-to-right pass that sorts arguments into options and positionals, then a
// check of the positionals against the chosen command. Keeping the two apart is what lets --help win
// over a missing FILE while an unknown option is still reported in order.
#include "cli/args.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace sf::cli {
namespace {

constexpr std::string_view kOutputPrefix = "--output=";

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

}  // namespace

Result<Invocation> parseArguments(std::span<const std::string_view> args) {
    bool help = false;
    bool version = false;
    bool optionsEnded = false;
    // Whether the first positional came after `--`: then it is a FILE even if it reads like a command.
    bool firstPositionalIsFile = false;
    std::optional<std::string> output;
    std::vector<std::string_view> positionals;

    auto setOutput = [&output](std::string_view value, std::string_view spelling) -> Result<void> {
        if (value.empty()) {
            return fail("option ", quoted(spelling), " needs a file name (the OBJ file to write)");
        }
        if (output) {
            return fail("the output file is given twice (", quoted(*output), " and ", quoted(value), ")");
        }
        output = std::string(value);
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
            if (positionals.empty() && optionsEnded) {
                firstPositionalIsFile = true;
            }
            positionals.push_back(arg);
            continue;
        }
        if (arg == "-h" || arg == "--help") {
            help = true;
        } else if (arg == "--version") {
            version = true;
        } else if (arg == "-o" || arg == "--output") {
            if (i + 1 >= args.size()) {
                return fail("option ", quoted(arg), " needs a file name (the OBJ file to write)");
            }
            if (auto set = setOutput(args[++i], arg); !set) {
                return set.error();
            }
        } else if (arg.starts_with(kOutputPrefix)) {
            if (auto set = setOutput(arg.substr(kOutputPrefix.size()), "--output"); !set) {
                return set.error();
            }
        } else if (arg.starts_with("-o") && !arg.starts_with("--")) {
            if (auto set = setOutput(arg.substr(2), "-o"); !set) {
                return set.error();
            }
        } else {
            return fail("unknown option ", quoted(arg));
        }
    }

    if (help) {
        return Invocation{Command::Help, {}, {}};
    }
    if (version) {
        return Invocation{Command::Version, {}, {}};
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
        } else if (looksLikeCommandName(word)) {
            return fail("unknown subcommand ", quoted(word),
                        " (subcommands: info, export; to open a file with no extension, write ./", word, ")");
        }
    }

    const char* commandName = invocation.command == Command::Info     ? "info"
                              : invocation.command == Command::Export ? "export"
                                                                      : nullptr;
    if (positionals.size() > firstFile + 1) {
        std::string hint = commandName ? commandName : "sketchform";
        hint += commandName ? " takes one FILE" : " opens one FILE";
        return fail("unexpected argument ", quoted(positionals[firstFile + 1]), " (", hint, ")");
    }
    if (positionals.size() == firstFile + 1) {
        if (positionals[firstFile].empty()) {
            return fail("the FILE argument is empty");
        }
        invocation.file = std::string(positionals[firstFile]);
    } else if (commandName) {
        return fail(commandName, " needs a project FILE (sketchform ", commandName, " FILE",
                    invocation.command == Command::Export ? " -o OUT.obj)" : ")");
    }

    if (invocation.command == Command::Export) {
        if (!output) {
            return fail("export needs an output file: sketchform export FILE -o OUT.obj");
        }
        invocation.output = std::move(*output);
    } else if (output) {
        return fail("option -o is only for export (sketchform export FILE -o OUT.obj)");
    }
    return invocation;
}

std::string usageText(std::string_view program) {
    const std::string p(program);
    return "Usage:\n"
           "  " +
           p +
           " [FILE]                  open a project (.sketchform). Until the editor exists: print\n"
           "                                      its summary and export it to <stem>.obj in the current\n"
           "                                      directory. Without FILE: the default scene from assets/.\n"
           "  " +
           p +
           " info FILE               list FILE's components: kind, vertex and face counts, world\n"
           "                                      bounds, and any generation error\n"
           "  " +
           p +
           " export FILE -o OUT.obj  write FILE's visible components to a Wavefront OBJ file\n"
           "  " +
           p +
           " --help | --version\n"
           "\n"
           "Options:\n"
           "  -o, --output OUT   the OBJ file that export writes\n"
           "  -h, --help         show this help\n"
           "      --version      show the version\n"
           "  --                 end of options; the next argument is a FILE even if it reads like a "
           "command\n"
           "\n"
           "Exit status: 0 on success; 1 when a file cannot be read or written or a component fails to\n"
           "generate (the other components are still listed and exported); 2 for a wrong command line.\n";
}

}  // namespace sf::cli
