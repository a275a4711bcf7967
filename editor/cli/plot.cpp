// The SVG is written by hand: a line plot of a few series needs rectangles, polylines and text, and no
// Debian library for plotting from C++ is lighter than these hundred lines.
#include "cli/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf::cli {
namespace {

std::string number(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

// Decimals enough to tell ticks `step` apart (0 for whole steps).
int decimalsFor(double step) {
    int decimals = 0;
    while (decimals < 6 &&
           std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
               1e-6 * std::pow(10.0, decimals)) {
        ++decimals;
    }
    return decimals;
}

std::string escaped(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                // Control characters are not allowed in XML 1.0 text.
                out += static_cast<unsigned char>(c) < 0x20 && c != '\t' ? ' ' : c;
        }
    }
    return out;
}

template <class T>
double median(std::vector<T> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? static_cast<double>(values[n / 2])
                 : (static_cast<double>(values[n / 2 - 1]) + static_cast<double>(values[n / 2])) / 2.0;
}

bool consistent(const BenchRows& rows) {
    const std::size_t n = rows.evaluateMs.size();
    return rows.frames.size() == n && rows.generateMs.size() == n && rows.regenerated.size() == n &&
           rows.vertices.size() == n && (rows.renderMs.empty() || rows.renderMs.size() == n);
}

struct Series {
    const char* name;
    const char* colour;
    std::vector<double> values;
};

// One panel: a frame, its y axis ticks and grid, its series as polylines with their medians, and a
// legend, inside the box (x, y, w, h) in SVG pixels.
void drawPanel(std::string& svg, double x, double y, double w, double h, const std::string& yLabel,
               const std::vector<Series>& series, int medianDecimals) {
    double largest = 0.0;
    std::size_t count = 0;
    for (const Series& s : series) {
        count = std::max(count, s.values.size());
        for (const double v : s.values) largest = std::max(largest, v);
    }
    const AxisScale scale = axisScale(largest);
    const int decimals = decimalsFor(scale.step);
    auto px = [&](std::size_t i) {
        return x + (count > 1 ? w * static_cast<double>(i) / static_cast<double>(count - 1) : w / 2.0);
    };
    auto py = [&](double v) { return y + h - h * std::clamp(v / scale.end, 0.0, 1.0); };

    svg += "<rect x=\"" + number(x, 1) + "\" y=\"" + number(y, 1) + "\" width=\"" + number(w, 1) +
           "\" height=\"" + number(h, 1) + "\" fill=\"#ffffff\" stroke=\"#888888\"/>\n";
    const auto ticks = static_cast<int>(std::lround(scale.end / scale.step));
    for (int t = 0; t <= ticks; ++t) {
        const double v = scale.step * t;
        const std::string ty = number(py(v), 1);
        if (t > 0 && t < ticks) {
            svg += "<line x1=\"" + number(x, 1) + "\" y1=\"" + ty + "\" x2=\"" + number(x + w, 1) +
                   "\" y2=\"" + ty + "\" stroke=\"#e4e4e4\"/>\n";
        }
        svg += "<text x=\"" + number(x - 6, 1) + "\" y=\"" + number(py(v) + 4, 1) +
               "\" text-anchor=\"end\" class=\"tick\">" + number(v, decimals) + "</text>\n";
    }
    svg += "<text x=\"" + number(x - 52, 1) + "\" y=\"" + number(y + h / 2, 1) +
           "\" transform=\"rotate(-90 " + number(x - 52, 1) + " " + number(y + h / 2, 1) +
           ")\" text-anchor=\"middle\" class=\"label\">" + escaped(yLabel) + "</text>\n";
    double legendX = x + 8;
    for (const Series& s : series) {
        svg += std::string("<polyline class=\"series\" data-name=\"") + s.name +
               "\" fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"1.5\" points=\"";
        for (std::size_t i = 0; i < s.values.size(); ++i) {
            if (i > 0) svg += ' ';
            svg += number(px(i), 2) + "," + number(py(s.values[i]), 2);
        }
        svg += "\"/>\n";
        const double m = median(s.values);
        const std::string my = number(py(m), 2);
        svg += std::string("<line class=\"median\" x1=\"") + number(x, 1) + "\" y1=\"" + my + "\" x2=\"" +
               number(x + w, 1) + "\" y2=\"" + my + "\" stroke=\"" + s.colour +
               "\" stroke-width=\"1\" stroke-dasharray=\"6 4\" opacity=\"0.8\"/>\n";
        const std::string label = std::string(s.name) + " (median " + number(m, medianDecimals) + ")";
        svg += std::string("<rect x=\"") + number(legendX, 1) + "\" y=\"" + number(y + 8, 1) +
               "\" width=\"14\" height=\"4\" fill=\"" + s.colour + "\"/>\n";
        svg += "<text x=\"" + number(legendX + 18, 1) + "\" y=\"" + number(y + 14, 1) +
               "\" class=\"legend\">" + escaped(label) + "</text>\n";
        legendX += 30.0 + 6.5 * static_cast<double>(label.size());
    }
}

}  // namespace

AxisScale axisScale(double largest) {
    if (!(largest > 0.0) || !std::isfinite(largest)) return {};
    const double magnitude = std::pow(10.0, std::floor(std::log10(largest / 10.0)));
    for (const double m : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
        const double step = m * magnitude;
        // The first tick above the data, so the largest value never lies on the panel's top edge.
        const double ticks = std::floor(largest / step + 1e-9) + 1.0;
        if (ticks <= 10.0) return {ticks * step, step};
    }
    return {largest, largest / 10.0};  // not reached: 100 * magnitude covers largest in one tick
}

Result<std::string> benchCsv(const BenchRows& rows) {
    if (!consistent(rows)) return fail("the benchmark's per-frame rows disagree in length");
    std::string csv = "index,frame,evaluate_ms,generate_ms,render_ms,regenerated,vertices\n";
    for (std::size_t i = 0; i < rows.evaluateMs.size(); ++i) {
        csv += std::to_string(i + 1) + "," + number(rows.frames[i], 2) + "," + number(rows.evaluateMs[i], 4) +
               "," + number(rows.generateMs[i], 4) + "," +
               (rows.renderMs.empty() ? "" : number(rows.renderMs[i], 4)) + "," +
               std::to_string(rows.regenerated[i]) + "," + std::to_string(rows.vertices[i]) + "\n";
    }
    return csv;
}

Result<std::string> benchPlotSvg(const BenchRows& rows, std::string_view title, int width, int height) {
    if (!consistent(rows)) return fail("the benchmark's per-frame rows disagree in length");
    if (rows.evaluateMs.empty()) return fail("no frames were measured, so there is nothing to plot");
    width = std::clamp(width, 320, 4096);
    height = std::clamp(height, 320, 4096);
    const double left = 78, right = 24, top = 44, gap = 46, bottom = 44;
    const double w = width - left - right;
    const double plotH = height - top - bottom - gap;
    const double timeH = plotH * 0.62, countH = plotH - timeH;

    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
           std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
           std::to_string(height) + "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
    svg +=
        "<style>.tick{font-size:11px;fill:#444}.label{font-size:12px;fill:#222}"
        ".legend{font-size:12px;fill:#222}.title{font-size:14px;font-weight:bold;fill:#111}</style>\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"#f7f7f7\"/>\n";
    svg += "<text x=\"" + number(left, 1) + "\" y=\"26\" class=\"title\">" + escaped(title) + "</text>\n";

    std::vector<Series> times;
    times.push_back({"evaluate", "#1f77b4", rows.evaluateMs});
    if (!rows.renderMs.empty()) {
        times.push_back({"render", "#d62728", rows.renderMs});
        std::vector<double> total(rows.renderMs.size());
        for (std::size_t i = 0; i < total.size(); ++i) total[i] = rows.evaluateMs[i] + rows.renderMs[i];
        times.push_back({"evaluate + render", "#555555", std::move(total)});
    }
    drawPanel(svg, left, top, w, timeH, "ms per frame", times, 3);
    std::vector<double> counts(rows.regenerated.begin(), rows.regenerated.end());
    drawPanel(svg, left, top + timeH + gap, w, countH, "regenerated", {{"regenerated", "#2ca02c", counts}},
              0);

    // The shared x axis: frame numbers in playback order, at most ~10 labels.
    const std::size_t n = rows.frames.size();
    const std::size_t every = std::max<std::size_t>(1, (n + 9) / 10);
    const double axisY = top + timeH + gap + countH;
    for (std::size_t i = 0; i < n; i += every) {
        const double x = left + (n > 1 ? w * static_cast<double>(i) / static_cast<double>(n - 1) : w / 2.0);
        svg += "<text x=\"" + number(x, 1) + "\" y=\"" + number(axisY + 16, 1) +
               "\" text-anchor=\"middle\" class=\"tick\">" + std::to_string(i + 1) + "</text>\n";
    }
    svg += "<text x=\"" + number(left + w / 2, 1) + "\" y=\"" + number(axisY + 36, 1) +
           "\" text-anchor=\"middle\" class=\"label\">measured frame (1 = the first after the warm-up, "
           "timeline frame " +
           number(rows.frames.front(), 0) + ")</text>\n";
    svg += "</svg>\n";
    return svg;
}

}  // namespace sf::cli
