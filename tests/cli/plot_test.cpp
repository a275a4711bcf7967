// bench --plot and --csv (issue 16): the axis rule, the CSV rows, the SVG's geometry, the SVG drawn by
// a real renderer (rsvg-convert, librsvg2-bin from the install script), and the command writing both.
#include "cli/plot.hpp"
#include "run_process.hpp"

#include <sketchform/render/png.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace sf::cli {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::readText;

BenchRows rowsOf(std::vector<double> evaluate, std::vector<double> render,
                 std::vector<std::size_t> regenerated) {
    BenchRows rows;
    rows.evaluateMs = std::move(evaluate);
    rows.renderMs = std::move(render);
    rows.regenerated = std::move(regenerated);
    for (std::size_t i = 0; i < rows.evaluateMs.size(); ++i) {
        rows.frames.push_back(static_cast<float>(i + 2));
        rows.generateMs.push_back(rows.evaluateMs[i] / 2.0);
        rows.vertices.push_back(rows.regenerated[i] * 100);
    }
    return rows;
}

TEST(BenchPlot, AxesEndAtTheFirstRoundNumberAboveTheDataWithFiveToTenTicks) {
    struct Case {
        double largest, end, step;
    };
    for (const Case c :
         {Case{0.0, 1.0, 0.2}, Case{7.3, 8.0, 1.0}, Case{9.99, 10.0, 1.0}, Case{10.0, 12.0, 2.0},
          Case{10.5, 12.0, 2.0}, Case{100.0, 120.0, 20.0}, Case{1.01, 1.2, 0.2}, Case{0.093, 0.1, 0.01},
          Case{523.0, 600.0, 100.0}, Case{21.0, 25.0, 5.0}}) {
        const AxisScale scale = axisScale(c.largest);
        EXPECT_NEAR(scale.end, c.end, 1e-9 * c.end) << c.largest;
        EXPECT_NEAR(scale.step, c.step, 1e-9 * c.step) << c.largest;
    }
    for (double v = 1e-4; v < 1e7; v *= 1.37) {
        const AxisScale scale = axisScale(v);
        const double ticks = scale.end / scale.step;
        EXPECT_NEAR(ticks, std::round(ticks), 1e-6) << v;
        EXPECT_GE(std::round(ticks), 5.0) << v;
        EXPECT_LE(std::round(ticks), 10.0) << v;
        EXPECT_GT(scale.end, v) << v << ": the largest value is below the panel's top edge";
        EXPECT_LE(scale.end - scale.step, v * (1 + 1e-9))
            << v << ": the axis ends at the first tick above the data";
    }
    EXPECT_EQ(axisScale(std::nan("")).end, 1.0);
}

TEST(BenchPlot, CsvHasAHeaderAndOneRowPerFrame) {
    Result<std::string> csv = benchCsv(rowsOf({1.5, 2.25}, {}, {3, 0}));
    ASSERT_TRUE(csv.ok()) << csv.error().message;
    EXPECT_EQ(*csv,
              "index,frame,evaluate_ms,generate_ms,render_ms,regenerated,vertices\n"
              "1,2.00,1.5000,0.7500,,3,300\n"
              "2,3.00,2.2500,1.1250,,0,0\n");
    Result<std::string> rendered = benchCsv(rowsOf({1.0}, {4.125}, {1}));
    ASSERT_TRUE(rendered.ok());
    EXPECT_TRUE(contains(*rendered, "\n1,2.00,1.0000,0.5000,4.1250,1,100\n")) << *rendered;
    BenchRows bad = rowsOf({1.0, 2.0}, {}, {1, 1});
    bad.vertices.pop_back();
    EXPECT_FALSE(benchCsv(bad).ok());
}

// The `points` attribute of the polyline whose data-name is `name`, as (x, y) pairs.
std::vector<std::pair<double, double>> polyline(const std::string& svg, const std::string& name) {
    const std::size_t at = svg.find("data-name=\"" + name + "\"");
    if (at == std::string::npos) return {};
    const std::size_t begin = svg.find("points=\"", at) + 8;
    std::istringstream in(svg.substr(begin, svg.find('"', begin) - begin));
    std::vector<std::pair<double, double>> points;
    std::string pair;
    while (in >> pair) {
        const std::size_t comma = pair.find(',');
        points.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
    }
    return points;
}

TEST(BenchPlot, EachSeriesIsAPolylineOfOnePointPerFrameScaledToItsPanel) {
    const BenchRows rows = rowsOf({1.0, 4.0, 2.0, 8.0}, {2.0, 2.0, 2.0, 2.0}, {5, 1, 0, 5});
    Result<std::string> svg = benchPlotSvg(rows, "a <title> & more");
    ASSERT_TRUE(svg.ok()) << svg.error().message;
    EXPECT_TRUE(contains(*svg, "a &lt;title&gt; &amp; more")) << "escaped";
    EXPECT_FALSE(contains(*svg, "<title>"));
    const auto evaluate = polyline(*svg, "evaluate");
    const auto render = polyline(*svg, "render");
    const auto total = polyline(*svg, "evaluate + render");
    const auto regenerated = polyline(*svg, "regenerated");
    ASSERT_EQ(evaluate.size(), 4u);
    ASSERT_EQ(render.size(), 4u);
    ASSERT_EQ(total.size(), 4u);
    ASSERT_EQ(regenerated.size(), 4u);
    // x: the same frames, left to right, evenly spaced, in both panels.
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(evaluate[i].first, regenerated[i].first);
        if (i > 0) {
            EXPECT_NEAR(evaluate[i].first - evaluate[i - 1].first, evaluate[1].first - evaluate[0].first,
                        0.02);
        }
    }
    // y: linear in the value, larger is higher (smaller y). The largest time is 10 ms (the total of the
    // last frame), so the axis ends at 12; render's flat 2 ms is level.
    const double perMs = (evaluate[0].second - evaluate[1].second) / 3.0;  // values 1 and 4
    EXPECT_GT(perMs, 0.0);
    const double zero = evaluate[0].second + perMs;  // where 0 ms is
    EXPECT_NEAR(evaluate[3].second, zero - 8.0 * perMs, 0.02);
    EXPECT_NEAR(total[3].second, zero - 10.0 * perMs, 0.02);
    EXPECT_TRUE(contains(*svg, ">12</text>")) << "the time axis ends at 12 ms";
    EXPECT_FALSE(contains(*svg, ">14</text>"));
    for (const auto& p : render) EXPECT_NEAR(p.second, zero - 2.0 * perMs, 0.02);
    EXPECT_LT(zero, regenerated[2].second) << "the count panel is below the time panel";
    EXPECT_NEAR(regenerated[0].second, regenerated[3].second, 1e-9);
    EXPECT_LT(regenerated[0].second, regenerated[1].second);
    EXPECT_TRUE(contains(*svg, "evaluate (median 3.000)")) << "median of 1, 4, 2, 8";
    EXPECT_TRUE(contains(*svg, "regenerated (median 3)"));

    // Without --render only the evaluation is plotted.
    Result<std::string> evaluateOnly = benchPlotSvg(rowsOf({1.0}, {}, {1}), "t");
    ASSERT_TRUE(evaluateOnly.ok());
    EXPECT_EQ(polyline(*evaluateOnly, "evaluate").size(), 1u);
    EXPECT_TRUE(polyline(*evaluateOnly, "render").empty());
    // Nothing measured, or rows that disagree: an error, not an empty picture.
    EXPECT_FALSE(benchPlotSvg(BenchRows{}, "t").ok());
    BenchRows bad = rowsOf({1.0, 2.0}, {1.0, 1.0}, {1, 1});
    bad.renderMs.pop_back();
    EXPECT_FALSE(benchPlotSvg(bad, "t").ok());
}

// Pixels of `image` within 40 of (r, g, b) in every channel.
std::size_t pixelsNear(const RgbaImage& image, int r, int g, int b) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        if (std::abs(image.pixels[i] - r) < 40 && std::abs(image.pixels[i + 1] - g) < 40 &&
            std::abs(image.pixels[i + 2] - b) < 40)
            ++count;
    }
    return count;
}

TEST(BenchPlot, RsvgDrawsTheCommandsPlotWithItsSeries) {
    const test::ScratchDir scratch;
    const fs::path svg = scratch.path() / "bench.svg";
    const fs::path csv = scratch.path() / "bench.csv";
    test::ProcessResult result = test::runProcess(
        SKETCHFORM_EXE, {"bench", "--synthetic", "6", "--animated", "2", "--rings", "12", "--points", "8",
                         "--frames", "30", "--threads", "1", "--plot", svg.string(), "--csv", csv.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(contains(result.out, "6 lathes of 12 x 8, 2 animated")) << result.out;
    const std::string rows = readText(csv);
    EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 31) << "a header and 30 frames";
    EXPECT_TRUE(contains(rows, "\n1,2.00,")) << rows.substr(0, 200);
    EXPECT_TRUE(contains(rows, ",2,192\n")) << "2 lathes of 12 x 8 regenerated a frame";
    EXPECT_EQ(polyline(readText(svg), "evaluate").size(), 30u);

    // The real renderer reads it (a malformed SVG fails here) and draws the lines in their colours.
    const fs::path png = scratch.path() / "bench.png";
    result = test::runProcess("/usr/bin/rsvg-convert", {svg.string(), "-o", png.string()});
    ASSERT_EQ(result.exitCode, 0) << "rsvg-convert (librsvg2-bin, cmake/install-deps.sh): " << result.err;
    Result<RgbaImage> image = readPng(png);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->width, 960u);
    EXPECT_EQ(image->height, 540u);
    EXPECT_GT(pixelsNear(*image, 0x1f, 0x77, 0xb4), 100u) << "the evaluate line (blue)";
    EXPECT_GT(pixelsNear(*image, 0x2c, 0xa0, 0x2c), 100u) << "the regenerated line (green)";
}

TEST(BenchPlot, AnUnwritablePlotIsSaidBeforeTheRunAndNothingIsWritten) {
    const test::ScratchDir scratch;
    const fs::path missing = scratch.path() / "no" / "such" / "folder" / "p.svg";
    test::ProcessResult result = test::runProcess(
        SKETCHFORM_EXE, {"bench", "--synthetic", "2", "--frames", "3", "--plot", missing.string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "its folder does not exist")) << result.err;
    EXPECT_TRUE(result.out.empty()) << "nothing was measured: " << result.out;
    result = test::runProcess(
        SKETCHFORM_EXE, {"bench", "--synthetic", "2", "--frames", "3", "--csv", scratch.path().string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_TRUE(contains(result.err, "it is a folder")) << result.err;
    const fs::path project = scratch.path() / "p.sketchform";
    test::writeText(project, "{}");
    result = test::runProcess(SKETCHFORM_EXE, {"bench", project.string(), "--plot", project.string()});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_TRUE(contains(result.err, "it is the project benchmarked")) << result.err;
    EXPECT_EQ(readText(project), "{}");
}

}  // namespace
}  // namespace sf::cli
