// editor/cli/args.hpp: the command line of the `sketchform` executable, parsed by hand (no dependency)
// into a plain Invocation that main() dispatches on.
//
// Grammar:
//   sketchform [FILE]                    open FILE, or the default scene when FILE is absent
//   sketchform info FILE
//   sketchform export FILE -o (OUT.obj | OUT.glb | OUT.gltf) [--frame N | --frames A-B] [--tolerance T]
//                     [--chunk I/N] [--skip-existing] [--threads K]
//   sketchform export FILE --fuse -o (OUT.obj | OUT.glb) [--voxel SIZE] [--smooth ITER] [--frame N |
//                     --frames A-B] [--chunk I/N] [--skip-existing] [--threads K]
//   sketchform bench (FILE | --synthetic N [--animated K] [--rings R] [--points P]) [--frames N]
//                    [--threads K] [--json] [--plot OUT.svg] [--csv OUT.csv]
//                    [--render [--size WxH] [--readback] [--detail MODE | --preview] [--samples N]
//                              [--device NAME] [--regen MODE]]
//   sketchform render FILE -o OUT.png [--frame N] [--size WxH] [--camera VIEW] [--device NAME]
//                     [--regen MODE] [--threads K] [--detail MODE] [--samples N]
//   sketchform render FILE --frames A-B -o (DIR/ | NAME.png | OUT.mp4 | OUT.gif) [--chunk I/N]
//                     [--skip-existing] [...]
//   sketchform render FILE --frames A-B -o (DIR/ | NAME.png) --join (OUT.mp4 | OUT.gif)
//   sketchform --list-devices
//   sketchform --help | -h | --version
// Options may appear anywhere after the program name. `--` ends the options: every later argument is
// positional, and a first positional after `--` is always a FILE, never a subcommand (the way to open a
// file literally named "info"). Every option with a value also takes the `--name=value` spelling; -o
// takes `-oOUT` as well.
//
// Telling a FILE from a mistyped subcommand: without `--`, a first positional made only of letters,
// digits, '-' and '_' (no '.', no '/') is read as a subcommand name, so `sketchform inof x` is reported
// as an unknown subcommand instead of a missing file "inof". A project file always has an extension or
// a directory part; one that has neither can be named as ./name.
//
// --help and --version win over a missing or extra positional (`sketchform export --help` shows the
// help), but not over an unknown option, which is reported where it appears. An option given to a
// command it does not belong to (--json for export) is an error naming the command it is for.
#pragma once

#include <sketchform/core/result.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace sf::cli {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // a file could not be read or written, a component failed
inline constexpr int kExitUsage = 2;    // the command line itself is wrong

// Limits of the numbers the command line accepts (larger values are reported, not clamped).
inline constexpr double kMaxFrameArgument = 10'000'000.0;  // |frame|: the engine's kMaxFrame
inline constexpr int kMaxBenchFrames = 1'000'000;
inline constexpr int kMaxSyntheticComponents = 100'000;
inline constexpr int kMaxThreads = 1024;
inline constexpr int kMaxImageSide = 16384;      // --size; the device may allow less (render says so)
inline constexpr int kMaxSyntheticRings = 4096;  // bench --rings
// bench --synthetic N --rings R --points P: N * R * P vertices at most (32 GB of vertex streams).
inline constexpr long long kMaxSyntheticVertices = 1'000'000'000;

enum class Command : std::uint8_t {
    Open,         // no subcommand: `sketchform [FILE]`
    Info,         // `sketchform info FILE`
    Export,       // `sketchform export FILE -o OUT`
    Bench,        // `sketchform bench FILE` or `sketchform bench --synthetic N`
    Render,       // `sketchform render FILE -o OUT`
    ListDevices,  // --list-devices
    Help,         // --help / -h
    Version,      // --version
};

// --camera: front, side, top (the renderer's view presets) or orbit:DEG (yaw DEG around the vertical
// axis, looking slightly down, as the editor starts). Every view is framed on the scene's bounds.
enum class CameraView : std::uint8_t { Orbit, Front, Side, Top };

// --regen: where the per-vertex pass runs (render/scene_renderer.hpp, chooseVertexPass).
enum class RegenMode : std::uint8_t { Auto, Cpu, Gpu };

// --detail: how coarse components are drawn (render/detail.hpp): full (their own settings), screen (as
// coarse as the screen cannot tell: within half a pixel of full) or preview (the editor's playback rule
// under a 16 ms frame budget).
enum class DetailMode : std::uint8_t { Full, Screen, Preview };
struct CameraChoice {
    CameraView view = CameraView::Orbit;
    float yawDegrees = 30.0f;  // Orbit only; any finite value
    bool operator==(const CameraChoice&) const = default;
};

// Whole frames first..last, both included; first <= last.
struct FrameRange {
    int first = 0;
    int last = 0;
    [[nodiscard]] long long count() const { return static_cast<long long>(last) - first + 1; }
    bool operator==(const FrameRange&) const = default;
};

// --chunk I/N: the I-th (1-based, as $SLURM_ARRAY_TASK_ID) of N contiguous parts of a frame range;
// 1 <= index <= count <= the range's frame count.
struct Chunk {
    int index = 1;
    int count = 1;
    bool operator==(const Chunk&) const = default;
};

// The frames of `chunk`: part I of N covers [first + floor((I-1) F / N), first + floor(I F / N) - 1]
// of a range of F frames, so the parts are contiguous, in order, cover the range exactly once, and
// differ in length by at most one frame. `chunk.count` must be at most range.count().
[[nodiscard]] FrameRange chunkOf(FrameRange range, Chunk chunk);

struct Invocation {
    Command command = Command::Open;
    std::string file;    // Open: empty means "the default scene"; Info, Export: never empty; Bench: empty
                         // exactly when `synthetic` is set
    std::string output;  // Export: never empty; empty for every other command
    // Export: the frame to export (--frame N, finite, |N| <= kMaxFrameArgument), or a numbered sequence
    // (--frames A-B); neither means the saved scene as it is, without animation. Never both.
    std::optional<float> frame;
    std::optional<FrameRange> frames;
    // Export and render with --frames: only the --chunk I/N part of the range; --skip-existing leaves
    // frames whose file exists alone. Render: --join OUT.mp4|OUT.gif encodes the range's frames (already
    // written to -o) into a video instead of rendering.
    std::optional<Chunk> chunk;
    bool skipExisting = false;
    std::string join;
    // Export to glTF: the morph-target tolerance (--tolerance T in model units, or T% of each
    // component's largest extent; finite and positive, a percentage at most 100). Absent: 0.1%.
    std::optional<float> tolerance;
    bool toleranceRelative = false;  // tolerance is a fraction (T% / 100) of each component's extent
    // Export and bench: --subdivide N (0..kMaxSubdivisionLevel) sets every component's subdivision
    // level; absent, each component's own applies.
    std::optional<int> subdivide;
    // Export: --fuse writes the visible components as one closed mesh (surface/fuse.hpp) at --voxel
    // SIZE (model units, finite, > 0, at most 1e6; absent: the default) with --smooth ITER crease
    // smoothing passes (0..kMaxFuseSmoothIterations; absent: 0). --voxel and --smooth need --fuse.
    bool fuse = false;
    std::optional<float> voxel;
    std::optional<int> smooth;
    std::string save;  // bench --save OUT: the benchmarked scene written as a project (empty: none)
    // Bench: frames to play (--frames N, 1..kMaxBenchFrames; absent: the timeline's length), JSON output,
    // and the synthetic scene used in place of FILE: --synthetic N lathes (1..kMaxSyntheticComponents),
    // --animated K of them (0..N; absent: all), of --rings R (2..kMaxSyntheticRings) by --points P
    // (kMinPointsPerRing..kMaxPointsPerRing; absent: 200 x 64). --plot OUT.svg and --csv OUT.csv write
    // the per-frame times. Bench, render and export: worker threads (--threads K, 1..kMaxThreads;
    // absent: the machine's cores).
    std::optional<int> benchFrames;
    std::optional<int> threads;
    bool json = false;
    std::optional<int> synthetic;
    std::optional<int> animated;
    std::optional<int> rings;
    std::optional<int> points;
    std::string plot;
    std::string csv;
    // Render and bench --render: image size (--size WxH, each 1..kMaxImageSide; absent: 1280x720), the
    // view, and the device (--device NAME, a case-insensitive part of its name; absent: the renderer's
    // choice or SKETCHFORM_DEVICE). Render takes --frame N or --frames A-B as export does.
    std::optional<std::uint32_t> width;
    std::optional<std::uint32_t> height;
    CameraChoice camera;
    std::string device;
    // Render, bench --render and the editor: --regen cpu|gpu|auto. Absent: auto (the editor: its
    // saved preference).
    std::optional<RegenMode> regen;
    // Bench: also render every frame (--render), and read each picture back to the CPU (--readback).
    bool render = false;
    bool readback = false;
    // Render and bench --render: --detail full|screen|preview (bench's --preview is --detail preview).
    // Absent: render full, bench screen. --samples 1|4: multisampling (absent: 4).
    std::optional<DetailMode> detail;
    std::optional<int> samples;
    // Bench --render: --static-layer auto|off (the renderer's static layer, render/scene_renderer.hpp).
    bool staticLayer = true;
    // Bench --render: --orbit DEG, the camera's turn every frame (0: it rests).
    float orbitDegrees = 0.0f;
    // Open (the editor): --play starts playback, --benchmark N draws N frames and reports their times,
    // --print-layout prints the panels' positions for scripts. --size is the window and --device the
    // Vulkan device, as for render.
    bool play = false;
    std::optional<int> editorBenchmark;
    bool editorDraws = false;  // --draw, only with --benchmark
    bool printLayout = false;
    bool operator==(const Invocation&) const = default;
};

// Parses argv[1..argc) (the program name excluded). The error is one sentence naming the offending
// argument; the caller prints it with a pointer to --help and exits with kExitUsage. Never throws for
// any input, including empty strings and arguments that are only dashes.
[[nodiscard]] Result<Invocation> parseArguments(std::span<const std::string_view> args);

// The --help text, ending in a newline. `program` is the name to show (normally "sketchform").
[[nodiscard]] std::string usageText(std::string_view program);

}  // namespace sf::cli
