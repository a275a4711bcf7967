#include <sketchform/geometry/polyline.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sf {

std::size_t segmentCount(const Polyline& line) {
    const std::size_t n = line.size();
    if (n < 2) return 0;
    return line.closed ? n : n - 1;
}

std::vector<double> cumulativeLengths(const Polyline& line) {
    std::vector<double> out;
    cumulativeLengths(line, out);
    return out;
}

void cumulativeLengths(const Polyline& line, std::vector<double>& out) {
    const std::size_t n = line.size();
    out.clear();
    if (n == 0) return;
    out.reserve(n + 1);
    out.push_back(0.0);
    double total = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        total += static_cast<double>(glm::distance(line.points[i - 1], line.points[i]));
        out.push_back(total);
    }
    if (line.closed && n >= 2) {
        total += static_cast<double>(glm::distance(line.points[n - 1], line.points[0]));
        out.push_back(total);
    }
}

float arcLength(const Polyline& line) {
    // The same sums as cumulativeLengths(), in the same order (so the two agree to the bit), without
    // allocating: validation and budget checks call this on every regeneration.
    const std::size_t n = line.size();
    double total = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        total += static_cast<double>(glm::distance(line.points[i - 1], line.points[i]));
    }
    if (line.closed && n >= 2)
        total += static_cast<double>(glm::distance(line.points[n - 1], line.points[0]));
    return static_cast<float>(total);
}

Result<void> validateCurve(const Polyline& line, const char* what, std::size_t minPoints) {
    if (line.size() < minPoints) {
        return fail(what, " has ", line.size(), " point", line.size() == 1 ? "" : "s", "; it needs at least ",
                    minPoints);
    }
    if (line.size() > kMaxCurvePoints) {
        return fail(what, " has ", line.size(), " points, more than the limit of ", kMaxCurvePoints);
    }
    // One branch-free pass (NaN fails every comparison, infinity the bound) that the compiler can
    // vectorise; only a curve that fails is walked again to name its first bad point.
    bool inRange = true;
    for (const glm::vec2& p : line.points) {
        inRange &= std::abs(p.x) <= kMaxCoordinate;
        inRange &= std::abs(p.y) <= kMaxCoordinate;
    }
    for (std::size_t i = 0; !inRange && i < line.size(); ++i) {
        const glm::vec2 p = line.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
            return fail(what, " point ", i, " is not a finite number");
        }
        if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate) {
            return fail(what, " point ", i, " is farther than ", static_cast<long>(kMaxCoordinate),
                        " units from the origin");
        }
    }
    // arcLength(line) > 0 exactly when some segment's squared length is above zero (the square root of a
    // positive float is positive, and a sum of those is too): the first such segment ends the search,
    // with no square root, where validation used to measure the whole curve on every regeneration.
    bool length = false;
    for (std::size_t i = 1; i < line.size() && !length; ++i) {
        const glm::vec2 d = line.points[i] - line.points[i - 1];
        length = glm::dot(d, d) > 0.0f;
    }
    if (!length && line.closed && line.size() >= 2) {
        const glm::vec2 d = line.points.front() - line.points.back();
        length = glm::dot(d, d) > 0.0f;
    }
    if (!length) return fail(what, " has zero length (all its points are the same)");
    return {};
}

glm::vec2 pointAtProportion(const Polyline& line, std::span<const double> cumulative, double proportion) {
    const std::size_t n = line.size();
    if (n == 1 || cumulative.back() <= 0.0) return line.points.front();
    const double target = std::clamp(proportion, 0.0, 1.0) * cumulative.back();
    // First vertex whose cumulative length exceeds the target; the point lies on the segment before it.
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    std::size_t hi = static_cast<std::size_t>(it - cumulative.begin());
    if (hi >= cumulative.size()) hi = cumulative.size() - 1;
    if (hi == 0) hi = 1;
    const std::size_t lo = hi - 1;
    const double span = cumulative[hi] - cumulative[lo];
    const float f = span > 0.0 ? static_cast<float>((target - cumulative[lo]) / span) : 0.0f;
    const glm::vec2 a = line.points[lo % n];
    const glm::vec2 b = line.points[hi % n];
    return a + (b - a) * f;
}

namespace {

// Samples at proportions i * step for i in [0, count), walking the segments once (O(n + count)) instead
// of a binary search per sample.
void sampleEvenly(const Polyline& line, std::span<const double> cumulative, std::size_t count, double step,
                  std::vector<glm::vec2>& out) {
    const std::size_t n = line.size();
    const double total = cumulative.back();
    out.resize(count);
    if (total <= 0.0) {
        std::fill(out.begin(), out.end(), line.points.front());
        return;
    }
    std::size_t seg = 1;
    for (std::size_t i = 0; i < count; ++i) {
        const double target = std::min(static_cast<double>(i) * step, 1.0) * total;
        while (seg + 1 < cumulative.size() && cumulative[seg] < target) ++seg;
        const double span = cumulative[seg] - cumulative[seg - 1];
        const float f = span > 0.0 ? static_cast<float>((target - cumulative[seg - 1]) / span) : 0.0f;
        // Only a closed line's last segment wraps (to point 0); a branch is far cheaper than a modulo.
        const glm::vec2 a = line.points[seg - 1];
        const glm::vec2 b = line.points[seg < n ? seg : 0];
        out[i] = a + (b - a) * std::clamp(f, 0.0f, 1.0f);
    }
}

void resampleWithLengths(const Polyline& line, std::span<const double> cumulative, std::size_t count,
                         std::vector<glm::vec2>& out) {
    if (line.closed) {
        sampleEvenly(line, cumulative, count, 1.0 / static_cast<double>(count), out);
    } else {
        const double step = count > 1 ? 1.0 / static_cast<double>(count - 1) : 0.0;
        sampleEvenly(line, cumulative, count, step, out);
        if (count > 1) out.back() = line.points.back();  // exact end, free of rounding
    }
}

}  // namespace

Polyline resampleToCount(const Polyline& line, std::size_t count) {
    Polyline out;
    out.closed = line.closed;
    if (line.empty() || count == 0) return out;
    resampleWithLengths(line, cumulativeLengths(line), count, out.points);
    return out;
}

namespace {

std::size_t sampleCountForLength(const Polyline& line, float length32, float spacing) {
    const double length = static_cast<double>(length32);
    const double steps = std::round(length / static_cast<double>(spacing));
    // Saturate instead of overflowing: callers compare the result against a vertex budget.
    const double limit = static_cast<double>(std::numeric_limits<std::uint32_t>::max());
    const std::size_t n = static_cast<std::size_t>(std::min(steps, limit));
    return line.closed ? std::max<std::size_t>(n, 3) : std::max<std::size_t>(n + 1, 2);
}

}  // namespace

std::size_t sampleCountForSpacing(const Polyline& line, float spacing) {
    return sampleCountForLength(line, arcLength(line), spacing);
}

Polyline resampleBySpacing(const Polyline& line, float spacing) {
    // One pass over the segments serves both the count and the samples: the cumulative total is the
    // same sum as arcLength(), to the bit.
    if (line.empty()) return Polyline{{}, line.closed};
    const std::vector<double> cumulative = cumulativeLengths(line);
    return resampleBySpacing(line, cumulative, spacing);
}

std::size_t sampleCountForSpacing(const Polyline& line, std::span<const double> cumulative, float spacing) {
    return sampleCountForLength(line, cumulative.empty() ? 0.0f : static_cast<float>(cumulative.back()),
                                spacing);
}

Polyline resampleBySpacing(const Polyline& line, std::span<const double> cumulative, float spacing) {
    Polyline out;
    resampleBySpacing(line, cumulative, spacing, out);
    return out;
}

void resampleBySpacing(const Polyline& line, std::span<const double> cumulative, float spacing,
                       Polyline& out) {
    out.closed = line.closed;
    out.points.clear();
    if (line.empty() || cumulative.empty()) return;
    const std::size_t count = sampleCountForLength(line, static_cast<float>(cumulative.back()), spacing);
    resampleWithLengths(line, cumulative, count, out.points);
}

double signedArea(const Polyline& line) {
    const std::size_t n = line.size();
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2 a = line.points[i];
        const glm::dvec2 b = line.points[(i + 1) % n];
        area += a.x * b.y - b.x * a.y;
    }
    return 0.5 * area;
}

glm::vec2 centroid(const Polyline& line) {
    const std::size_t n = line.size();
    if (n == 0) return glm::vec2(0.0f);
    glm::dvec2 mean(0.0);
    for (const glm::vec2& p : line.points) mean += glm::dvec2(p);
    mean /= static_cast<double>(n);
    // Relative to the mean, so large canvas offsets do not cost precision.
    double area2 = 0.0;
    glm::dvec2 sum(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2 a = glm::dvec2(line.points[i]) - mean;
        const glm::dvec2 b = glm::dvec2(line.points[(i + 1) % n]) - mean;
        const double cross = a.x * b.y - b.x * a.y;
        area2 += cross;
        sum += (a + b) * cross;
    }
    double scale = 0.0;
    for (const glm::vec2& p : line.points) scale = std::max(scale, glm::length(glm::dvec2(p) - mean));
    if (std::abs(area2) <= 1e-12 * scale * scale) return glm::vec2(mean);
    return glm::vec2(mean + sum / (3.0 * area2));
}

Polyline canonicalizeClosed(const Polyline& line) {
    Polyline ccw = line;
    ccw.closed = true;
    if (signedArea(ccw) < 0.0) std::reverse(ccw.points.begin(), ccw.points.end());
    const std::size_t n = ccw.size();
    const glm::vec2 c = centroid(ccw);

    // Outermost crossing of the ray c + s * (1, 0), s >= 0. Starting there (rather than at whatever
    // vertex the pen first touched) makes two drawings of similar shapes line up point by point, so an
    // interpolation between them morphs instead of twisting.
    float bestS = -1.0f;
    std::size_t bestSeg = 0;
    float bestF = 0.0f;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec2 a = ccw.points[i] - c;
        const glm::vec2 b = ccw.points[(i + 1) % n] - c;
        if ((a.y > 0.0f) == (b.y > 0.0f)) continue;  // does not cross the line y = 0
        const float f = a.y / (a.y - b.y);
        const float x = a.x + (b.x - a.x) * f;
        if (x >= 0.0f && x > bestS) {
            bestS = x;
            bestSeg = i;
            bestF = f;
        }
    }
    Polyline out;
    out.closed = true;
    out.points.reserve(n + 1);
    if (bestS < 0.0f) {
        std::size_t start = 0;
        for (std::size_t i = 1; i < n; ++i) {
            if (ccw.points[i].x > ccw.points[start].x) start = i;
        }
        for (std::size_t k = 0; k < n; ++k) out.points.push_back(ccw.points[(start + k) % n]);
        return out;
    }
    const glm::vec2 a = ccw.points[bestSeg];
    const glm::vec2 b = ccw.points[(bestSeg + 1) % n];
    const glm::vec2 start = a + (b - a) * bestF;
    out.points.push_back(start);
    for (std::size_t k = 1; k <= n; ++k) {
        const glm::vec2 p = ccw.points[(bestSeg + k) % n];
        if (k == 1 && glm::distance(p, start) <= 1e-7f * (1.0f + std::abs(bestS)))
            continue;  // start on a vertex
        if (k == n && glm::distance(p, start) <= 1e-7f * (1.0f + std::abs(bestS))) continue;
        out.points.push_back(p);
    }
    return out;
}

Polyline interpolate(const Polyline& a, const Polyline& b, float t, std::size_t count) {
    if (count == 0) count = std::max(a.size(), b.size());
    const bool closed = a.closed && b.closed;
    Polyline ra, rb;
    if (closed) {
        count = std::max<std::size_t>(count, 3);
        ra = resampleToCount(a.size() >= 3 ? canonicalizeClosed(a) : a, count);
        rb = resampleToCount(b.size() >= 3 ? canonicalizeClosed(b) : b, count);
    } else {
        count = std::max<std::size_t>(count, a.size() == 1 && b.size() == 1 ? 1 : 2);
        ra = resampleToCount(a, count);
        rb = resampleToCount(b, count);
    }
    Polyline out;
    out.closed = closed;
    out.points.resize(count);
    for (std::size_t i = 0; i < count; ++i) out.points[i] = ra.points[i] * (1.0f - t) + rb.points[i] * t;
    return out;
}

}  // namespace sf
