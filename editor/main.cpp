// The one `sketchform` executable (DESIGN.md). Subcommands run headless from cli/; with no subcommand (or
// just a FILE) the editor's window opens (window/app.hpp).
#include "cli/args.hpp"
#include "cli/bench.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/render.hpp"
#include "window/app.hpp"

#include <exception>
#include <iostream>
#include <new>
#include <string_view>
#include <vector>

#ifndef SKETCHFORM_VERSION
#error "SKETCHFORM_VERSION must be the CMake project version (set by editor/CMakeLists.txt)"
#endif

namespace {

int run(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    sf::Result<sf::cli::Invocation> invocation = sf::cli::parseArguments(args);
    if (!invocation) {
        std::cerr << "sketchform: " << invocation.error().message << "\n"
                  << "Try 'sketchform --help' for the commands and options.\n";
        return sf::cli::kExitUsage;
    }
    switch (invocation->command) {
        case sf::cli::Command::Help:
            std::cout << sf::cli::usageText("sketchform");
            return sf::cli::kExitOk;
        case sf::cli::Command::Version:
            std::cout << "sketchform " << SKETCHFORM_VERSION << '\n';
            return sf::cli::kExitOk;
        case sf::cli::Command::Info:
            return sf::cli::runInfo(invocation->file, std::cout, std::cerr);
        case sf::cli::Command::Export: {
            sf::cli::ExportOptions options;
            options.file = invocation->file;
            options.output = invocation->output;
            options.frame = invocation->frame;
            options.frames = invocation->frames;
            options.chunk = invocation->chunk;
            options.skipExisting = invocation->skipExisting;
            options.threads = invocation->threads;
            options.progress = sf::cli::stderrIsInteractive();
            options.tolerance = invocation->tolerance;
            options.toleranceRelative = invocation->toleranceRelative;
            options.generator = std::string("Sketchform ") + SKETCHFORM_VERSION;
            options.subdivide = invocation->subdivide;
            options.fuse = invocation->fuse;
            options.voxel = invocation->voxel;
            options.smooth = invocation->smooth;
            return sf::cli::runExport(options, std::cout, std::cerr);
        }
        case sf::cli::Command::Render: {
            sf::cli::RenderOptions options;
            options.file = invocation->file;
            options.output = invocation->output;
            options.frame = invocation->frame;
            options.frames = invocation->frames;
            options.chunk = invocation->chunk;
            options.skipExisting = invocation->skipExisting;
            options.join = invocation->join;
            options.threads = invocation->threads;
            options.width = invocation->width.value_or(1280);
            options.height = invocation->height.value_or(720);
            options.camera = invocation->camera;
            options.device = invocation->device;
            options.progress = sf::cli::stderrIsInteractive();
            options.regen = invocation->regen.value_or(sf::cli::RegenMode::Auto);
            options.detail = invocation->detail.value_or(sf::cli::DetailMode::Full);
            options.samples = static_cast<std::uint32_t>(invocation->samples.value_or(4));
            return sf::cli::runRender(options, std::cout, std::cerr);
        }
        case sf::cli::Command::ListDevices:
            return sf::cli::runListDevices(std::cout, std::cerr);
        case sf::cli::Command::Bench: {
            sf::cli::BenchOptions options;
            options.file = invocation->file;
            options.synthetic = invocation->synthetic;
            options.animated = invocation->animated;
            options.rings = invocation->rings;
            options.points = invocation->points;
            options.frames = invocation->benchFrames;
            options.threads = invocation->threads;
            options.json = invocation->json;
            options.plot = invocation->plot;
            options.csv = invocation->csv;
            options.progress = sf::cli::stderrIsInteractive();
            options.render = invocation->render;
            options.readback = invocation->readback;
            options.staticLayer = invocation->staticLayer;
            options.orbitDegrees = invocation->orbitDegrees;
            options.detail = invocation->detail.value_or(sf::cli::DetailMode::Screen);
            options.samples = static_cast<std::uint32_t>(invocation->samples.value_or(4));
            options.width = invocation->width.value_or(1280);
            options.height = invocation->height.value_or(720);
            options.device = invocation->device;
            options.regen = invocation->regen.value_or(sf::cli::RegenMode::Auto);
            options.subdivide = invocation->subdivide;
            options.save = invocation->save;
            return sf::cli::runBench(options, std::cout, std::cerr);
        }
        case sf::cli::Command::Open: {
            sf::editor::EditorOptions options;
            options.file = invocation->file;
            options.defaultScene = sf::cli::defaultScenePath();
            options.width = invocation->width.value_or(1600);
            options.height = invocation->height.value_or(900);
            options.device = invocation->device;
            if (invocation->regen) {
                options.regen = *invocation->regen == sf::cli::RegenMode::Gpu   ? "gpu"
                                : *invocation->regen == sf::cli::RegenMode::Cpu ? "cpu"
                                                                                : "auto";
            }
            options.play = invocation->play;
            options.frame = invocation->frame;
            options.benchmarkFrames = invocation->editorBenchmark;
            options.benchmarkDraws = invocation->editorDraws;
            options.printLayout = invocation->printLayout;
            return sf::editor::runEditor(options, std::cout, std::cerr);
        }
    }
    return sf::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
    // The engine reports bad data through Result, so an exception here is out of memory or a library
    // failure; it still ends as one line and an exit code, never an abort with a trace.
    int code = sf::cli::kExitFailure;
    try {
        code = run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "sketchform: out of memory\n";
        return sf::cli::kExitFailure;
    } catch (const std::exception& e) {
        std::cerr << "sketchform: internal error: " << e.what() << '\n';
        return sf::cli::kExitFailure;
    }
    // A full disk or a closed pipe on stdout (`sketchform info x > /dev/full`) must not pass as success.
    std::cout.flush();
    if (!std::cout) {
        std::cerr << "sketchform: could not write to standard output\n";
        return sf::cli::kExitFailure;
    }
    return code;
}
