// editor/cli/bench.hpp: `sketchform bench`, the headless benchmark of per-frame evaluation.
//
// Plays the animation without a display: one warm-up frame at the timeline's start (every mesh is built
// and allocated; reported on its own as the first frame), then `frames` frames in playback order from
// startFrame + 1, wrapping from endFrame back to startFrame as looping playback does. Each frame is one
// Evaluator::evaluate() call (eval/evaluator.hpp): evaluation of every component at that frame, the dirty
// check, and regeneration of what changed, on `threads` workers. Reported: the frame time (min, median,
// max, mean), components regenerated per frame (min, median, max), vertices generated per frame (median)
// and per second (all vertices over all frame time), and the process's peak resident memory.
#pragma once

#include "cli/args.hpp"

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace sf::cli {

struct BenchOptions {
    std::filesystem::path file;    // the project to play; ignored when `synthetic` is set
    std::optional<int> synthetic;  // N: syntheticScene(N lathes, of `rings` x `points`, `animated` of them)
                                   // instead of a file
    std::optional<int> animated;   // of the synthetic lathes, how many are animated (absent: all)
    std::optional<int> rings;      // rings of each synthetic lathe (absent: 200)
    std::optional<int> points;     // points per ring (absent: 64)
    // --plot OUT.svg: the per-frame evaluation and render times and regenerated counts, drawn;
    // --csv OUT.csv: the same rows as text. Written atomically after the run.
    std::filesystem::path plot;
    std::filesystem::path csv;
    std::optional<int> frames;   // frames to measure; absent: the timeline's frame count
    std::optional<int> threads;  // absent: std::thread::hardware_concurrency() (at least 1)
    bool json = false;           // one JSON object on `out` instead of the text report
    bool progress = false;       // draw a progress bar on `err` (a terminal)
    // --render: after each frame's evaluation, draw it (upload what changed, draw every visible
    // component, into an offscreen target of width x height, at `detail`) and, with `readback`, copy
    // the picture back. The render time is the SceneRenderer::render() call (plus the readback): with two
    // frames in flight it includes waiting for the GPU once it is the bottleneck, so over many frames
    // it measures the renderer's throughput.
    bool render = false;
    bool readback = false;
    // --detail (with render): screen (the default: each component as coarse as the screen cannot tell,
    // render/detail.hpp, ScreenDetail), preview (the editor's playback rule: levels from each component's
    // size on screen and the frame-time pressure) or full. Out-of-view components are deferred at screen
    // and preview detail. --samples: 1 or 4 (multisampling).
    DetailMode detail = DetailMode::Screen;
    std::uint32_t samples = 4;
    // --static-layer: whether the renderer keeps its static layer (StaticLayer::Auto) or not (Off).
    bool staticLayer = true;
    // --orbit: degrees the camera turns round the scene every frame (0: it rests).
    float orbitDegrees = 0.0f;
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::string device;
    RegenMode regen = RegenMode::Auto;  // --regen (with render): where vertices are made
    // --subdivide N: every component at subdivision level N (the first frame builds the refinement,
    // reported apart as first_frame_ms; the frames after only re-evaluate it).
    std::optional<int> subdivide;
    std::filesystem::path save;  // --save OUT: the scene (after --subdivide) written as a project first
};

// Exit code: kExitOk; kExitFailure when the file cannot be loaded (nothing is measured) or when a
// component failed at any frame (the figures are still printed, and the failures named on `err`).
int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err);

}  // namespace sf::cli
