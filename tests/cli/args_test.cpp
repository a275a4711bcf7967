#include "cli/args.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace sf::cli {
namespace {

Result<Invocation> parse(std::initializer_list<std::string_view> args) {
    const std::vector<std::string_view> list(args);
    return parseArguments(list);
}

Invocation parseOk(std::initializer_list<std::string_view> args) {
    Result<Invocation> result = parse(args);
    EXPECT_TRUE(result.ok()) << result.error().message;
    return result.ok() ? *result : Invocation{};
}

std::string parseError(std::initializer_list<std::string_view> args) {
    Result<Invocation> result = parse(args);
    EXPECT_FALSE(result.ok()) << "parsed without an error";
    return result.ok() ? std::string() : result.error().message;
}

TEST(Args, NoArgumentsOpensTheDefaultScene) {
    EXPECT_EQ(parseOk({}), (Invocation{Command::Open, "", ""}));
}

TEST(Args, AFileAloneIsOpened) {
    EXPECT_EQ(parseOk({"scene.sketchform"}), (Invocation{Command::Open, "scene.sketchform", ""}));
    EXPECT_EQ(parseOk({"dir/scene"}), (Invocation{Command::Open, "dir/scene", ""}));
}

TEST(Args, InfoTakesOneFile) {
    EXPECT_EQ(parseOk({"info", "a.sketchform"}), (Invocation{Command::Info, "a.sketchform", ""}));
}

TEST(Args, ExportAcceptsEveryOutputSpelling) {
    const Invocation expected{Command::Export, "a.sketchform", "out.obj"};
    EXPECT_EQ(parseOk({"export", "a.sketchform", "-o", "out.obj"}), expected);
    EXPECT_EQ(parseOk({"export", "-o", "out.obj", "a.sketchform"}), expected);
    EXPECT_EQ(parseOk({"export", "a.sketchform", "--output", "out.obj"}), expected);
    EXPECT_EQ(parseOk({"export", "a.sketchform", "--output=out.obj"}), expected);
    EXPECT_EQ(parseOk({"export", "a.sketchform", "-oout.obj"}), expected);
    EXPECT_EQ(parseOk({"-o", "out.obj", "export", "a.sketchform"}), expected);
}

TEST(Args, HelpAndVersionWinOverMissingArguments) {
    EXPECT_EQ(parseOk({"--help"}).command, Command::Help);
    EXPECT_EQ(parseOk({"-h"}).command, Command::Help);
    EXPECT_EQ(parseOk({"export", "--help"}).command, Command::Help);
    EXPECT_EQ(parseOk({"info", "a", "b", "-h"}).command, Command::Help);
    EXPECT_EQ(parseOk({"--version"}).command, Command::Version);
    EXPECT_EQ(parseOk({"info", "--version"}).command, Command::Version);
}

TEST(Args, DoubleDashMakesTheNextArgumentAFile) {
    EXPECT_EQ(parseOk({"--", "info"}), (Invocation{Command::Open, "info", ""}));
    EXPECT_EQ(parseOk({"--", "--help"}), (Invocation{Command::Open, "--help", ""}));
    EXPECT_EQ(parseOk({"info", "--", "-strange.sketchform"}),
              (Invocation{Command::Info, "-strange.sketchform", ""}));
}

TEST(Args, ALoneDashIsAFileNotAnOption) {
    EXPECT_EQ(parseOk({"info", "-"}), (Invocation{Command::Info, "-", ""}));
}

TEST(Args, OutputValueMayStartWithADash) {
    EXPECT_EQ(parseOk({"export", "a.sketchform", "-o", "-x.obj"}).output, "-x.obj");
}

TEST(Args, RejectsUnknownSubcommand) {
    const std::string message = parseError({"inof", "a.sketchform"});
    EXPECT_NE(message.find("unknown subcommand 'inof'"), std::string::npos) << message;
    EXPECT_NE(message.find("./inof"), std::string::npos) << message;  // says how to open such a file
}

TEST(Args, RejectsUnknownOption) {
    EXPECT_NE(parseError({"info", "--frobnicate", "a.sketchform"}).find("unknown option '--frobnicate'"),
              std::string::npos);
    EXPECT_NE(parseError({"-x"}).find("'-x'"), std::string::npos);
    // An unknown option is reported even when --help comes later: the user mistyped something.
    EXPECT_NE(parseError({"--halp", "--help"}).find("'--halp'"), std::string::npos);
}

TEST(Args, RejectsMissingFile) {
    EXPECT_NE(parseError({"info"}).find("info needs a project FILE"), std::string::npos);
    EXPECT_NE(parseError({"export", "-o", "x.obj"}).find("export needs a project FILE"), std::string::npos);
}

TEST(Args, RejectsExportWithoutOutput) {
    EXPECT_NE(parseError({"export", "a.sketchform"}).find("-o OUT.obj"), std::string::npos);
}

TEST(Args, RejectsOutputOptionWithoutValue) {
    EXPECT_NE(parseError({"export", "a.sketchform", "-o"}).find("'-o' needs a file name"), std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "--output"}).find("'--output' needs a file name"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "--output="}).find("needs a file name"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", ""}).find("needs a file name"), std::string::npos);
}

TEST(Args, RejectsOutputGivenTwice) {
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", "x.obj", "-o", "y.obj"}).find("given twice"),
              std::string::npos);
}

TEST(Args, RejectsOutputForCommandsThatWriteNone) {
    EXPECT_NE(parseError({"info", "a.sketchform", "-o", "x.obj"}).find("only for export"), std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "-o", "x.obj"}).find("only for export"), std::string::npos);
}

TEST(Args, RejectsExtraPositionals) {
    EXPECT_NE(parseError({"info", "a.sketchform", "b.sketchform"}).find("unexpected argument 'b.sketchform'"),
              std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "b.sketchform"}).find("unexpected argument 'b.sketchform'"),
              std::string::npos);
}

TEST(Args, RejectsEmptyFileName) {
    EXPECT_NE(parseError({"info", ""}).find("empty"), std::string::npos);
    EXPECT_NE(parseError({"--", ""}).find("empty"), std::string::npos);
}

TEST(Args, SurvivesEveryPrefixOfAMixedCommandLine) {
    // Every truncation of a long command line either parses or fails with a message; none may throw or
    // assert, and an error always has text.
    const std::vector<std::string_view> full = {"export", "--", "-o", "a.sketchform", "-o", "--output=", "-h",
                                                "x",      "",   "-",  "--version"};
    for (std::size_t n = 0; n <= full.size(); ++n) {
        for (std::size_t start = 0; start <= n; ++start) {
            const std::span<const std::string_view> part(full.data() + start, n - start);
            Result<Invocation> result = parseArguments(part);
            if (!result) {
                EXPECT_FALSE(result.error().message.empty());
            }
        }
    }
}

TEST(Args, UsageNamesEveryCommandAndOption) {
    const std::string text = usageText("sketchform");
    for (const char* word : {"sketchform [FILE]", "sketchform info FILE", "sketchform export FILE -o OUT.obj",
                             "--help", "--version", "--output", "Exit status"}) {
        EXPECT_NE(text.find(word), std::string::npos) << word;
    }
    EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace sf::cli
