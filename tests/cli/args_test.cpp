#include "cli/args.hpp"
#include "cli/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace sf::cli {
namespace {

Invocation invocation(Command command, std::string file, std::string output) {
    Invocation out;
    out.command = command;
    out.file = std::move(file);
    out.output = std::move(output);
    return out;
}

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
    EXPECT_EQ(parseOk({}), invocation(Command::Open, "", ""));
}

TEST(Args, AFileAloneIsOpened) {
    EXPECT_EQ(parseOk({"scene.sketchform"}), invocation(Command::Open, "scene.sketchform", ""));
    EXPECT_EQ(parseOk({"dir/scene"}), invocation(Command::Open, "dir/scene", ""));
}

TEST(Args, InfoTakesOneFile) {
    EXPECT_EQ(parseOk({"info", "a.sketchform"}), invocation(Command::Info, "a.sketchform", ""));
}

TEST(Args, ExportAcceptsEveryOutputSpelling) {
    const Invocation expected = invocation(Command::Export, "a.sketchform", "out.obj");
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
    EXPECT_EQ(parseOk({"--", "info"}), invocation(Command::Open, "info", ""));
    EXPECT_EQ(parseOk({"--", "--help"}), invocation(Command::Open, "--help", ""));
    EXPECT_EQ(parseOk({"info", "--", "-strange.sketchform"}),
              invocation(Command::Info, "-strange.sketchform", ""));
}

TEST(Args, ALoneDashIsAFileNotAnOption) {
    EXPECT_EQ(parseOk({"info", "-"}), invocation(Command::Info, "-", ""));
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
    for (const char* word :
         {"sketchform [FILE]", "sketchform info FILE", "sketchform export FILE -o OUT.obj", "--help",
          "--version", "--output", "Exit status", "--chunk I/N", "--skip-existing", "--join OUT",
          "--animated K", "--rings R", "--points P", "--plot OUT.svg", "--csv OUT.csv", "--threads K"}) {
        EXPECT_NE(text.find(word), std::string::npos) << word;
    }
    EXPECT_EQ(text.back(), '\n');
}

TEST(Args, ExportTakesAFrameOrAFrameRange) {
    Invocation frame = parseOk({"export", "a.sketchform", "-o", "out.obj", "--frame", "12.5"});
    EXPECT_EQ(frame.frame, 12.5f);
    EXPECT_FALSE(frame.frames);
    EXPECT_EQ(parseOk({"export", "a.sketchform", "-o", "o.obj", "--frame=-3"}).frame, -3.0f);
    Invocation range = parseOk({"export", "a.sketchform", "--frames", "1-48", "-o", "o.obj"});
    EXPECT_EQ(range.frames, (FrameRange{1, 48}));
    EXPECT_FALSE(range.frame);
    EXPECT_EQ(parseOk({"export", "a", "-o", "o", "--frames=-10--2"}).frames, (FrameRange{-10, -2}));
    EXPECT_EQ(parseOk({"export", "a", "-o", "o", "--frames", "-5-5"}).frames, (FrameRange{-5, 5}));
    EXPECT_EQ(parseOk({"export", "a", "-o", "o", "--frames", "7-7"}).frames, (FrameRange{7, 7}));
}

TEST(Args, RejectsBadFrames) {
    for (auto value : {"", "x", "1x", "nan", "inf", "-inf", "1e8", "--3"}) {
        SCOPED_TRACE(value);
        const std::string message = parseError({"export", "a", "-o", "o", "--frame", value});
        EXPECT_NE(message.find("--frame"), std::string::npos) << message;
    }
    for (auto value : {"", "1", "2-1", "1-", "-1", "a-b", "1-2-3", "1.5-2", "0-20000000", "1 - 2"}) {
        SCOPED_TRACE(value);
        const std::string message = parseError({"export", "a", "-o", "o", "--frames", value});
        EXPECT_NE(message.find("--frames"), std::string::npos) << message;
    }
    EXPECT_NE(parseError({"export", "a", "-o", "o", "--frame", "1", "--frames", "1-2"}).find("not both"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a", "-o", "o", "--frame", "1", "--frame", "2"}).find("given twice"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a", "-o", "o", "--frame"}).find("needs a frame number"),
              std::string::npos);
}

TEST(Args, ExportTakesAToleranceInModelUnitsOrAsAPercentage) {
    const Invocation units = parseOk({"export", "a", "-o", "o.glb", "--tolerance", "0.002"});
    EXPECT_EQ(units.tolerance, 0.002f);
    EXPECT_FALSE(units.toleranceRelative);
    const Invocation percent = parseOk({"export", "a", "-o", "o.glb", "--tolerance=0.5%"});
    EXPECT_FLOAT_EQ(*percent.tolerance, 0.005f);
    EXPECT_TRUE(percent.toleranceRelative);
    EXPECT_FALSE(parseOk({"export", "a", "-o", "o.glb"}).tolerance);
    for (auto value : {"", "0", "-1", "abc", "nan", "inf", "1e9", "0%", "101%", "%", "1%%", "0.1 %"}) {
        SCOPED_TRACE(value);
        const std::string message = parseError({"export", "a", "-o", "o.glb", "--tolerance", value});
        EXPECT_NE(message.find("--tolerance"), std::string::npos) << message;
    }
    EXPECT_NE(parseError({"render", "a", "-o", "o.png", "--tolerance", "1"}).find("only for export"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--tolerance", "1"}).find("only for export"), std::string::npos);
}

TEST(Args, ExportAndBenchTakeASubdivisionLevel) {
    EXPECT_EQ(parseOk({"export", "a", "-o", "o.obj", "--subdivide", "2"}).subdivide, 2);
    EXPECT_EQ(parseOk({"bench", "--synthetic", "21", "--subdivide=3"}).subdivide, 3);
    EXPECT_FALSE(parseOk({"export", "a", "-o", "o.obj"}).subdivide);
    for (auto value : {"", "4", "-1", "1.5", "two", "99999999999999999999"}) {
        SCOPED_TRACE(value);
        const std::string message = parseError({"export", "a", "-o", "o.obj", "--subdivide", value});
        EXPECT_NE(message.find("--subdivide"), std::string::npos) << message;
    }
    EXPECT_NE(
        parseError({"render", "a", "-o", "o.png", "--subdivide", "1"}).find("only for export and bench"),
        std::string::npos);
}

TEST(Args, BenchTakesAFileOrASyntheticScene) {
    Invocation file = parseOk({"bench", "scene.sketchform"});
    EXPECT_EQ(file.command, Command::Bench);
    EXPECT_EQ(file.file, "scene.sketchform");
    EXPECT_FALSE(file.synthetic || file.benchFrames || file.threads || file.json);
    Invocation synthetic =
        parseOk({"bench", "--synthetic", "1000", "--frames", "100", "--threads=2", "--json"});
    EXPECT_EQ(synthetic.command, Command::Bench);
    EXPECT_TRUE(synthetic.file.empty());
    EXPECT_EQ(synthetic.synthetic, 1000);
    EXPECT_EQ(synthetic.benchFrames, 100);
    EXPECT_EQ(synthetic.threads, 2);
    EXPECT_TRUE(synthetic.json);
}

TEST(Args, RejectsBadBenchArguments) {
    EXPECT_NE(parseError({"bench"}).find("FILE or --synthetic"), std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--synthetic", "2"}).find("not both"), std::string::npos);
    for (auto value : {"0", "-1", "x", "100001", "1.5", ""}) {
        SCOPED_TRACE(value);
        EXPECT_NE(parseError({"bench", "--synthetic", value}).find("--synthetic"), std::string::npos);
    }
    for (auto value : {"0", "1025", "two"}) {
        EXPECT_NE(parseError({"bench", "a", "--threads", value}).find("--threads"), std::string::npos);
    }
    for (auto value : {"0", "1-5", "1000001"}) {
        EXPECT_NE(parseError({"bench", "a", "--frames", value}).find("--frames"), std::string::npos);
    }
}

TEST(Args, OptionsOfOneCommandAreRejectedForAnother) {
    EXPECT_NE(parseError({"info", "a", "--json"}).find("only for bench"), std::string::npos);
    EXPECT_NE(parseError({"info", "a", "--threads", "2"}).find("only for bench, render and export"),
              std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "--synthetic", "2"}).find("only for bench"), std::string::npos);
    EXPECT_NE(parseError({"info", "a", "--frame", "2"}).find("only for export"), std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--frame", "2"}).find("only for export"), std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "-o", "x"}).find("only for export"), std::string::npos);
    EXPECT_NE(parseError({"info", "a", "--frames", "2"}).find("only for export"), std::string::npos);
    EXPECT_NE(parseError({"export", "a", "-o", "x", "--json"}).find("only for bench"), std::string::npos);
}

TEST(ProgressBar, RendersTheFractionDone) {
    EXPECT_EQ(ProgressBar::render("bench", 0, 4), "bench [..............................] 0% 0/4");
    EXPECT_EQ(ProgressBar::render("bench", 2, 4), "bench [###############...............] 50% 2/4");
    EXPECT_EQ(ProgressBar::render("x", 9, 4), "x [##############################] 100% 4/4");
    EXPECT_EQ(ProgressBar::render("x", 0, 0), "x [##############################] 100% 0/0");
}

TEST(ProgressBar, DrawsOnlyWhenEnabledAndErasesItself) {
    std::ostringstream quiet;
    {
        ProgressBar bar(quiet, false, "run", 3, std::chrono::milliseconds(0));
        for (std::size_t k = 1; k <= 3; ++k) bar.update(k);
    }
    EXPECT_TRUE(quiet.str().empty());

    std::ostringstream shown;
    {
        ProgressBar bar(shown, true, "run", 3, std::chrono::milliseconds(0));
        bar.update(1);
        bar.update(2);  // within 100 ms of the last draw: skipped
        bar.update(3);  // the last step is always drawn
    }
    const std::string text = shown.str();
    EXPECT_NE(text.find("\rrun [##########....................] 33% 1/3"), std::string::npos) << text;
    EXPECT_EQ(text.find("2/3"), std::string::npos) << text;
    EXPECT_NE(text.find("100% 3/3"), std::string::npos) << text;
    std::string erase(1, '\r');  // appended: see quoted() in args.cpp (GCC bug 105651)
    erase.append(ProgressBar::render("run", 3, 3).size(), ' ');
    erase += '\r';
    EXPECT_TRUE(text.ends_with(erase)) << "the bar is erased when done";

    std::ostringstream delayed;
    {
        ProgressBar bar(delayed, true, "run", 3, std::chrono::hours(1));
        bar.update(3);
    }
    EXPECT_TRUE(delayed.str().empty()) << "short runs show no bar";
}

TEST(Args, RenderTakesSizeCameraDeviceAndFrames) {
    Invocation render = parseOk({"render", "a.sketchform", "-o", "a.png", "--size", "640x480", "--camera",
                                 "orbit:-45.5", "--device", "llvm", "--frame", "3"});
    EXPECT_EQ(render.command, Command::Render);
    EXPECT_EQ(render.output, "a.png");
    EXPECT_EQ(render.width, 640u);
    EXPECT_EQ(render.height, 480u);
    EXPECT_EQ(render.camera, (CameraChoice{CameraView::Orbit, -45.5f}));
    EXPECT_EQ(render.device, "llvm");
    EXPECT_EQ(render.frame, 3.0f);
    EXPECT_EQ(parseOk({"render", "a", "-o", "d/", "--frames", "1-9", "--camera=top"}).camera.view,
              CameraView::Top);
    EXPECT_EQ(parseOk({"render", "a", "-o", "x.png", "--camera", "front"}).camera.view, CameraView::Front);
    EXPECT_EQ(parseOk({"render", "a", "-o", "x.png", "--size", "1X2"}).height, 2u);
    EXPECT_EQ(parseOk({"--list-devices"}).command, Command::ListDevices);
    Invocation bench = parseOk({"bench", "--synthetic", "3", "--render", "--readback", "--size", "64x64"});
    EXPECT_TRUE(bench.render && bench.readback);
    EXPECT_FALSE(bench.detail) << "absent: bench's default (screen)";
    EXPECT_EQ(parseOk({"bench", "a", "--render", "--preview"}).detail, DetailMode::Preview);
    EXPECT_EQ(bench.width, 64u);
}

TEST(Args, RejectsBadRenderArguments) {
    EXPECT_NE(parseError({"render", "a"}).find("render needs an output file"), std::string::npos);
    for (auto size : {"0x5", "5x0", "5", "x5", "5x", "16385x2", "-1x4", "4x4x4"}) {
        SCOPED_TRACE(size);
        EXPECT_NE(parseError({"render", "a", "-o", "a.png", "--size", size}).find("--size"),
                  std::string::npos);
    }
    for (auto camera : {"diagonal", "orbit", "orbit:", "orbit:x", "orbit:inf", "Front"}) {
        SCOPED_TRACE(camera);
        EXPECT_NE(parseError({"render", "a", "-o", "a.png", "--camera", camera}).find("--camera"),
                  std::string::npos);
    }
    EXPECT_NE(parseError({"bench", "a", "--readback"}).find("needs --render"), std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--preview"}).find("needs --render"), std::string::npos);
    EXPECT_NE(parseError({"render", "a", "-o", "a.png", "--preview"}).find("only for bench"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--camera", "top"}).find("only for render"), std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--size", "4x4"}).find("only for the editor, render"),
              std::string::npos);
    EXPECT_NE(parseError({"info", "a", "--render"}).find("only for bench"), std::string::npos);
    EXPECT_NE(parseError({"--list-devices", "a"}).find("no other arguments"), std::string::npos);
}

TEST(Args, TheEditorTakesItsWindowSizeDevicePlaybackAndBenchmarkOptions) {
    const Invocation editor = parseOk({"crab.sketchform", "--size", "1600x900", "--device", "llvm", "--play",
                                       "--benchmark", "300", "--draw", "--print-layout"});
    EXPECT_EQ(editor.command, Command::Open);
    EXPECT_EQ(editor.file, "crab.sketchform");
    EXPECT_EQ(editor.width, 1600u);
    EXPECT_EQ(editor.height, 900u);
    EXPECT_EQ(editor.device, "llvm");
    EXPECT_TRUE(editor.play);
    EXPECT_EQ(editor.editorBenchmark, 300);
    EXPECT_TRUE(editor.editorDraws);
    EXPECT_TRUE(editor.printLayout);
    EXPECT_FALSE(editor.frame.has_value());
    EXPECT_EQ(parseOk({"crab.sketchform", "--frame", "7"}).frame, 7.0f) << "the frame it opens at";
    EXPECT_NE(parseError({"crab.sketchform", "--frame", "x"}).find("--frame"), std::string::npos);
    const Invocation plain = parseOk({});
    EXPECT_FALSE(plain.play);
    EXPECT_FALSE(plain.editorBenchmark.has_value());
    EXPECT_FALSE(plain.editorDraws);
    EXPECT_FALSE(plain.printLayout);
}

TEST(Args, EditorOptionsAreRefusedWhereTheyMeanNothing) {
    EXPECT_NE(parseError({"a.sketchform", "--benchmark", "0"}).find("--benchmark"), std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "--benchmark", "x"}).find("--benchmark"), std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "--benchmark"}).find("needs a number of frames"),
              std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "--draw"}).find("needs --benchmark"), std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "--size", "0x9"}).find("--size"), std::string::npos);
    EXPECT_NE(parseError({"info", "a", "--play"}).find("only for the editor"), std::string::npos);
    EXPECT_NE(parseError({"bench", "a", "--benchmark", "3"}).find("only for the editor"), std::string::npos);
    EXPECT_NE(parseError({"render", "a", "-o", "a.png", "--print-layout"}).find("only for the editor"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a", "-o", "a.obj", "--draw"}).find("only for the editor"),
              std::string::npos);
}

TEST(Args, RegenChoosesTheVertexPassForRenderBenchAndTheEditor) {
    EXPECT_EQ(parseOk({"render", "a.sketchform", "-o", "a.png", "--regen", "gpu"}).regen, RegenMode::Gpu);
    EXPECT_EQ(parseOk({"render", "a.sketchform", "-o", "a.png", "--regen=cpu"}).regen, RegenMode::Cpu);
    EXPECT_EQ(parseOk({"bench", "--synthetic", "21", "--render", "--regen", "auto"}).regen, RegenMode::Auto);
    EXPECT_EQ(parseOk({"crab.sketchform", "--regen", "gpu"}).regen, RegenMode::Gpu);
    EXPECT_FALSE(parseOk({"render", "a.sketchform", "-o", "a.png"}).regen.has_value()) << "absent: auto";
    EXPECT_NE(
        parseError({"render", "a.sketchform", "-o", "a.png", "--regen", "GPU"}).find("cpu, gpu or auto"),
        std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--regen", ""}).find("needs"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--regen", "gpu"}).find("--regen is only for"),
              std::string::npos)
        << "bench without --render draws nothing";
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", "a.obj", "--regen", "cpu"}).find("only for"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--regen", "cpu", "--regen", "gpu"})
                  .find("given twice"),
              std::string::npos);
}

TEST(Args, ChunksSplitARangeIntoContiguousNearEqualParts) {
    // Every (F, N): the parts follow one another, cover the range once and differ by at most a frame.
    for (const FrameRange range :
         {FrameRange{1, 48}, FrameRange{-10, 5}, FrameRange{7, 7}, FrameRange{0, 99}}) {
        for (int n = 1; n <= range.count() && n <= 17; ++n) {
            long long next = range.first, shortest = range.count(), longest = 0;
            for (int i = 1; i <= n; ++i) {
                const FrameRange part = chunkOf(range, Chunk{i, n});
                EXPECT_EQ(part.first, next) << i << "/" << n;
                EXPECT_LE(part.first, part.last) << "no part is empty";
                shortest = std::min(shortest, part.count());
                longest = std::max(longest, part.count());
                next = static_cast<long long>(part.last) + 1;
            }
            EXPECT_EQ(next, static_cast<long long>(range.last) + 1) << n << " parts end where the range does";
            EXPECT_LE(longest - shortest, 1) << n << " parts";
        }
    }
    EXPECT_EQ(chunkOf({1, 48}, {2, 4}), (FrameRange{13, 24}));
    EXPECT_EQ(chunkOf({1, 10}, {3, 3}), (FrameRange{7, 10}));
}

TEST(Args, ChunkSkipExistingAndJoinParseForRenderAndExport) {
    const Invocation render = parseOk(
        {"render", "a.sketchform", "--frames", "1-48", "--chunk", "2/4", "--skip-existing", "-o", "f/"});
    EXPECT_EQ(render.chunk, (Chunk{2, 4}));
    EXPECT_TRUE(render.skipExisting);
    const Invocation exported =
        parseOk({"export", "a.sketchform", "--frames=1-10", "--chunk=10/10", "-o", "f/", "--threads", "1"});
    EXPECT_EQ(exported.chunk, (Chunk{10, 10}));
    EXPECT_EQ(exported.threads, 1);
    const Invocation join =
        parseOk({"render", "a.sketchform", "--frames", "1-48", "-o", "f/", "--join", "v.mp4"});
    EXPECT_EQ(join.join, "v.mp4");
    EXPECT_FALSE(join.chunk);
    EXPECT_EQ(parseOk({"render", "a.sketchform", "-o", "a.png", "--threads", "3"}).threads, 3);
}

TEST(Args, BadChunksSkipsAndJoinsAreOneLineErrors) {
    auto chunk = [](std::string_view value) {
        return parseError({"render", "a.sketchform", "--frames", "1-48", "-o", "f/", "--chunk", value});
    };
    EXPECT_NE(chunk("0/4").find("part 0 is not one of 1 to 4"), std::string::npos);
    EXPECT_NE(chunk("5/4").find("part 5 is not one of 1 to 4"), std::string::npos);
    EXPECT_NE(chunk("1/0").find("at least 1"), std::string::npos);
    EXPECT_NE(chunk("1/49").find("49 parts of the 48 frames 1-48 would leave some empty"), std::string::npos);
    for (auto value : {"", "2", "a/b", "1/x", "-1/4", "1/4/2", "1.5/4", "2/ 4", "99999999999/1"}) {
        const std::string message = chunk(value);
        EXPECT_NE(message.find("--chunk"), std::string::npos) << value;
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "f/", "--chunk", "1/2"}).find("needs --frames"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", "f/", "--frame", "3", "--chunk", "1/2"})
                  .find("needs --frames"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", "f/", "--skip-existing"}).find("needs --frames"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--chunk", "1/2"}).find("only for export and render"),
              std::string::npos);
    EXPECT_NE(parseError({"info", "a", "--skip-existing"}).find("only for export and render"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "--frames", "1-4", "-o", "f/", "--join", "v.mp4"})
                  .find("only for render"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "f/", "--join", "v.mp4"}).find("needs --frames"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "--frames", "1-4", "-o", "f/", "--join", "v.mp4",
                          "--chunk", "1/2"})
                  .find("takes no --chunk"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "--frames", "1-4", "-o", "f/", "--join", "v.mp4",
                          "--skip-existing"})
                  .find("takes no --skip-existing"),
              std::string::npos);
}

TEST(Args, SyntheticSceneShapeAndPlotsForBench) {
    const Invocation bench = parseOk({"bench", "--synthetic", "10000", "--animated", "100", "--rings", "50",
                                      "--points=16", "--plot", "p.svg", "--csv", "p.csv"});
    EXPECT_EQ(bench.animated, 100);
    EXPECT_EQ(bench.rings, 50);
    EXPECT_EQ(bench.points, 16);
    EXPECT_EQ(bench.plot, "p.svg");
    EXPECT_EQ(bench.csv, "p.csv");
    EXPECT_EQ(parseOk({"bench", "--synthetic", "5", "--animated", "0"}).animated, 0);
    EXPECT_EQ(parseOk({"bench", "a.sketchform", "--plot", "p.svg"}).plot, "p.svg")
        << "a file's bench plots too";

    EXPECT_NE(parseError({"bench", "--synthetic", "5", "--animated", "6"}).find("from 0 to 5"),
              std::string::npos)
        << "K above N";
    EXPECT_NE(parseError({"bench", "--synthetic", "5", "--animated", "-1"}).find("--animated"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "a.sketchform", "--animated", "1"}).find("needs --synthetic"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "5", "--rings", "1"}).find("--rings"), std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "5", "--points", "2"}).find("--points"), std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "5", "--points", "4097"}).find("--points"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--plot", "p.svg"}).find("only for bench"),
              std::string::npos);
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", "a.obj", "--rings", "4"}).find("only for bench"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "5", "--csv", ""}).find("needs"), std::string::npos);
}

TEST(Args, StaticLayerForBenchRenderOnly) {
    EXPECT_TRUE(parseOk({"bench", "--synthetic", "2", "--render"}).staticLayer) << "absent: auto";
    EXPECT_TRUE(parseOk({"bench", "--synthetic", "2", "--render", "--static-layer", "auto"}).staticLayer);
    EXPECT_FALSE(parseOk({"bench", "--synthetic", "2", "--render", "--static-layer=off"}).staticLayer);
    EXPECT_NE(
        parseError({"bench", "--synthetic", "2", "--render", "--static-layer", "on"}).find("auto or off"),
        std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--static-layer", "off"}).find("needs --render"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--static-layer", "off"})
                  .find("only for bench --render"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--render", "--static-layer"}).find("auto or off"),
              std::string::npos)
        << "a missing value says what it takes";
}

TEST(Args, OrbitForBenchRenderOnly) {
    EXPECT_EQ(parseOk({"bench", "--synthetic", "2", "--render"}).orbitDegrees, 0.0f) << "absent: at rest";
    EXPECT_EQ(parseOk({"bench", "--synthetic", "2", "--render", "--orbit", "1.5"}).orbitDegrees, 1.5f);
    EXPECT_EQ(parseOk({"bench", "--synthetic", "2", "--render", "--orbit=-2"}).orbitDegrees, -2.0f);
    for (const char* bad : {"fast", "1deg", "400", "nan", "inf"}) {
        EXPECT_NE(parseError({"bench", "--synthetic", "2", "--render", "--orbit", bad}).find("-360 to 360"),
                  std::string::npos)
            << bad;
    }
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--orbit", "1"}).find("needs --render"),
              std::string::npos);
    EXPECT_NE(
        parseError({"render", "a.sketchform", "-o", "a.png", "--orbit", "1"}).find("only for bench --render"),
        std::string::npos);
}

TEST(Args, DetailAndSamplesForRenderAndBench) {
    EXPECT_EQ(parseOk({"render", "a.sketchform", "-o", "a.png", "--detail", "screen"}).detail,
              DetailMode::Screen);
    EXPECT_EQ(parseOk({"render", "a.sketchform", "-o", "a.png", "--detail=full"}).detail, DetailMode::Full);
    EXPECT_FALSE(parseOk({"render", "a.sketchform", "-o", "a.png"}).detail)
        << "absent: render's default (full)";
    EXPECT_EQ(parseOk({"bench", "--synthetic", "2", "--render", "--detail", "preview"}).detail,
              DetailMode::Preview);
    EXPECT_EQ(parseOk({"bench", "--synthetic", "2", "--render", "--detail", "preview", "--preview"}).detail,
              DetailMode::Preview);
    EXPECT_EQ(parseOk({"render", "a.sketchform", "-o", "a.png", "--samples", "1"}).samples, 1);
    EXPECT_EQ(parseOk({"bench", "--synthetic", "2", "--render", "--samples=4"}).samples, 4);

    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--detail", "medium"})
                  .find("full, screen or preview"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--samples", "2"}).find("1 or 4"),
              std::string::npos);
    EXPECT_NE(parseError({"render", "a.sketchform", "-o", "a.png", "--samples", "8"}).find("1 or 4"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--render", "--preview", "--detail", "full"})
                  .find("--preview is --detail preview"),
              std::string::npos);
    EXPECT_NE(parseError({"bench", "--synthetic", "2", "--detail", "screen"})
                  .find("only for render and bench --render"),
              std::string::npos)
        << "bench without --render draws nothing";
    EXPECT_NE(parseError({"export", "a.sketchform", "-o", "a.obj", "--samples", "1"}).find("only for"),
              std::string::npos);
    EXPECT_NE(parseError({"a.sketchform", "--detail", "full"}).find("only for render and bench --render"),
              std::string::npos)
        << "the editor has its preference";
    EXPECT_NE(
        parseError({"render", "a.sketchform", "-o", "a.png", "--preview"}).find("only for bench --render"),
        std::string::npos);
}

}  // namespace
}  // namespace sf::cli
