#include "app/timeline_view.hpp"

#include <sketchform/anim/timeline.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sf::editor {

namespace {

// The layout's frame range made safe to compute with: a finite first frame and a last frame at or
// after it. Doubles, so whole frames up to kMaxFrame (and the int range of tick frames) stay exact.
struct Range {
    double first = 0.0;
    double last = 0.0;
};

Range rangeOf(const TrackLayout& layout) {
    Range range;
    range.first = std::isfinite(layout.firstFrame) ? double{layout.firstFrame} : 0.0;
    range.last = std::isfinite(layout.lastFrame) && layout.lastFrame >= range.first ? double{layout.lastFrame}
                                                                                    : range.first;
    return range;
}

double marginOf(const TrackLayout& layout) {
    return std::isfinite(layout.margin) && layout.margin > 0.0f ? double{layout.margin} : 0.0;
}

double pixelsPerFrameOf(const TrackLayout& layout) {
    const Range range = rangeOf(layout);
    double usable = double{layout.width} - 2.0 * marginOf(layout);
    if (!std::isfinite(usable) || usable < 1.0) usable = 1.0;
    const double span = std::max(range.last - range.first, 1.0);
    const double ppf = usable / span;
    // A float width over a 1-frame span cannot overflow a double, but a float of it could underflow to 0
    // for a huge span (1e7 frames over 1 pixel is 1e-7, still a normal float); keep it positive anyway.
    return std::max(ppf, double{std::numeric_limits<float>::min()});
}

}  // namespace

TrackLayout TrackLayout::of(const Timeline& timeline, float width, float margin) {
    TrackLayout layout;
    layout.width = width;
    layout.margin = margin;
    layout.firstFrame = static_cast<float>(timeline.startFrame);
    layout.lastFrame = static_cast<float>(timeline.endFrame);
    return layout;
}

float TrackLayout::pixelsPerFrame() const {
    return static_cast<float>(pixelsPerFrameOf(*this));
}

float TrackLayout::frameToPixel(float frame) const {
    const double left = marginOf(*this);
    if (!std::isfinite(frame)) return static_cast<float>(left);
    return static_cast<float>(left + (double{frame} - rangeOf(*this).first) * pixelsPerFrameOf(*this));
}

float TrackLayout::pixelToFrame(float x) const {
    const Range range = rangeOf(*this);
    if (!std::isfinite(x)) return static_cast<float>(range.first);
    return static_cast<float>(range.first + (double{x} - marginOf(*this)) / pixelsPerFrameOf(*this));
}

float TrackLayout::frameAtPixel(float x) const {
    const Range range = rangeOf(*this);
    const double lo = std::ceil(range.first);
    const double hi = std::floor(range.last);
    if (lo > hi) return static_cast<float>(std::round(range.first));
    if (!std::isfinite(x)) return static_cast<float>(lo);
    const double frame = std::round(range.first + (double{x} - marginOf(*this)) / pixelsPerFrameOf(*this));
    return static_cast<float>(std::clamp(frame, lo, hi));
}

std::optional<std::size_t> keyNear(const TrackLayout& layout, std::span<const sf::Key> keys, float x,
                                   float tolerance) {
    if (!std::isfinite(x) || !std::isfinite(tolerance) || tolerance < 0.0f) return std::nullopt;
    std::optional<std::size_t> best;
    float bestDistance = 0.0f;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const float distance = std::abs(layout.frameToPixel(keys[i].frame) - x);
        if (distance > tolerance) continue;
        if (!best || distance < bestDistance) {
            best = i;
            bestDistance = distance;
        }
    }
    return best;
}

std::optional<float> dragTarget(const TrackLayout& layout, std::span<const sf::Key> keys, std::size_t dragged,
                                float x) {
    if (dragged >= keys.size()) return std::nullopt;
    const float own = keys[dragged].frame;
    if (!std::isfinite(x)) return own;
    // Keys are sorted, so "is another key there" is a binary search; the walk below passes at most one
    // frame per key, so a drag onto a run of keys costs O(keys log keys) at worst.
    const auto occupied = [&](float frame) {
        const auto at = std::lower_bound(keys.begin(), keys.end(), frame,
                                         [](const sf::Key& key, float f) { return key.frame < f; });
        return at != keys.end() && at->frame == frame &&
               static_cast<std::size_t>(at - keys.begin()) != dragged;
    };
    const Range range = rangeOf(layout);
    const double lo = std::ceil(range.first);
    const double hi = std::floor(range.last);
    double target = layout.frameAtPixel(x);
    while (occupied(static_cast<float>(target))) {
        // Step back the way the drag came, so the key stops just short of the one it ran into, as a
        // dragged object stops against an obstacle, rather than jumping over it.
        const double step = double{own} > target ? 1.0 : -1.0;
        target += step;
        const bool reachedOwn = step > 0.0 ? target >= double{own} : target <= double{own};
        if (reachedOwn || target < lo || target > hi) return own;
    }
    return static_cast<float>(target);
}

int tickStep(const TrackLayout& layout, float minLabelSpacing) {
    if (!std::isfinite(minLabelSpacing) || minLabelSpacing <= 0.0f) return 1;
    const double ppf = pixelsPerFrameOf(layout);
    constexpr std::int64_t kMaxStep = 2'000'000'000;
    for (std::int64_t magnitude = 1;; magnitude *= 10) {
        for (const std::int64_t multiple : {1, 2, 5}) {
            const std::int64_t step = multiple * magnitude;
            if (step >= kMaxStep) return static_cast<int>(kMaxStep);
            if (static_cast<double>(step) * ppf >= double{minLabelSpacing}) return static_cast<int>(step);
        }
    }
}

std::vector<int> tickFrames(const TrackLayout& layout, int step) {
    std::vector<int> ticks;
    if (step < 1) return ticks;
    const Range range = rangeOf(layout);
    // Ticks are ints: clamp the range to what an int holds before computing multiples in 64 bits.
    constexpr double kLowest = std::numeric_limits<int>::min();
    constexpr double kHighest = std::numeric_limits<int>::max();
    const double first = std::clamp(range.first, kLowest, kHighest);
    const double last = std::clamp(range.last, kLowest, kHighest);
    const auto s = std::int64_t{step};
    auto frame = static_cast<std::int64_t>(std::ceil(first / static_cast<double>(s))) * s;
    if (static_cast<double>(frame) < first) frame += s;  // a rounding of the division
    for (; static_cast<double>(frame) <= last && ticks.size() < kMaxTicks; frame += s) {
        ticks.push_back(static_cast<int>(frame));
    }
    return ticks;
}

namespace {

bool inPlayedRange(const Timeline& timeline, double frame) {
    const double start = timeline.startFrame;
    const double endExclusive =
        timeline.loop ? timeline.endFrame + 1.0 : static_cast<double>(timeline.endFrame);
    return frame >= start && frame < endExclusive;
}

}  // namespace

float playbackStart(const Timeline& timeline, float frame) {
    const auto start = static_cast<float>(timeline.startFrame);
    if (!validateTimeline(timeline).ok() || !std::isfinite(frame)) return start;
    return inPlayedRange(timeline, frame) ? frame : start;
}

Playback advancePlayback(const Timeline& timeline, float frame, double elapsedSeconds) {
    const auto start = static_cast<float>(timeline.startFrame);
    if (!validateTimeline(timeline).ok()) return Playback{std::isfinite(frame) ? frame : start, false};
    const double elapsed = std::isfinite(elapsedSeconds) && elapsedSeconds > 0.0 ? elapsedSeconds : 0.0;
    const double from = playbackStart(timeline, frame);
    double next = from + elapsed * double{timeline.framesPerSecond};
    if (!timeline.loop) {
        if (next >= timeline.endFrame) return Playback{static_cast<float>(timeline.endFrame), false};
        return Playback{static_cast<float>(next), true};
    }
    const double endExclusive = timeline.endFrame + 1.0;
    if (next >= endExclusive) {
        const auto period = static_cast<double>(frameCount(timeline));
        next = timeline.startFrame + std::fmod(next - timeline.startFrame, period);
    }
    // Rounding to float can land a frame just under the end exactly on it; that instant is the start.
    const auto result = static_cast<float>(next);
    return Playback{double{result} >= endExclusive ? start : result, true};
}

}  // namespace sf::editor
