// editor/cli/plot.hpp: `bench --plot` and `--csv`: the per-frame figures of a benchmark run as an SVG
// plot a person can look at, and as CSV rows a spreadsheet or a script can read.
//
// The plot has two panels over the same x axis (the measured frames, in playback order): above, the
// milliseconds each frame took to evaluate (and, with --render, to render, and both together); below,
// how many components each frame regenerated. Each panel's y axis starts at 0 and ends at the first
// round number above its largest value, with 5 to 10 labelled ticks; a dashed line marks each series'
// median. The SVG is self-contained (no fonts or scripts to fetch; text in the generic sans-serif
// family), so a browser, GitHub's README view and rsvg-convert show it alike.
#pragma once

#include <sketchform/core/result.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sf::cli {

// The per-frame figures of one run, one entry per measured frame (the warm-up frame is not one).
struct BenchRows {
    std::vector<float> frames;       // the timeline frame each measured frame evaluated
    std::vector<double> evaluateMs;  // Evaluator::evaluate() wall time
    std::vector<double> generateMs;  // of which the generators' (summed over threads)
    std::vector<double> renderMs;    // empty without --render; else one per frame
    std::vector<std::size_t> regenerated;
    std::vector<std::size_t> vertices;  // generated in the frame
};

// The rows as CSV: a header line "index,frame,evaluate_ms,generate_ms,render_ms,regenerated,vertices"
// (render_ms empty without --render), then one line per frame, numbers in C locale. Fails when the
// rows' lengths disagree.
[[nodiscard]] Result<std::string> benchCsv(const BenchRows& rows);

// The plot as an SVG document of width x height pixels (each clamped to 320..4096), titled `title`
// (escaped for XML). Fails when there are no frames or the rows' lengths disagree.
[[nodiscard]] Result<std::string> benchPlotSvg(const BenchRows& rows, std::string_view title, int width = 960,
                                               int height = 540);

// The round axis end and tick step for values up to `largest` (>= 0): the smallest step of 1, 2 or 5
// times a power of ten whose first multiple above `largest` is at most 10 steps, and that multiple as
// the axis end, so the largest value is never on the panel's edge (1 and 0.2 when largest is 0).
// Exposed for its tests.
struct AxisScale {
    double end = 1.0;
    double step = 0.2;
};
[[nodiscard]] AxisScale axisScale(double largest);

}  // namespace sf::cli
