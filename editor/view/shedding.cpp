#include "view/shedding.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace sf {

ViewportPixels ViewportShedding::next(std::uint32_t chosen, bool allowed, std::uint8_t pressure,
                                      bool moving) {
    ViewportPixels pixels;
    pixels.samples = std::max<std::uint32_t>(chosen, 1);
    if (!allowed || !moving) {
        shed_ = false;
        return pixels;
    }
    if (pressure >= 1) shed_ = true;
    if (shed_) pixels.samples = 1;
    if (pressure >= 3) pixels.resolution = 0.5f;
    return pixels;
}

namespace {

// The median (the lower one of an even count: half the frames slow is not most) of `values`, a NaN
// among them as the fastest (it is calm).
float medianOf(std::span<float> values) {
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
    std::nth_element(values.begin(), mid, values.end(),
                     [](float a, float b) { return (std::isnan(a) && !std::isnan(b)) || a < b; });
    return *mid;
}

}  // namespace

std::optional<float> PressureInput::told(float frameMs, float budgetMs, bool newTarget) {
    if (newTarget) {
        count_ = 0;
        return std::nullopt;
    }
    window_[next_] = frameMs;
    next_ = (next_ + 1) % window_.size();
    count_ = std::min(count_ + 1, window_.size());
    if (!(frameMs > budgetMs)) return frameMs;  // within budget, or NaN (updatePressure: calm)
    // The last n frames, newest first.
    std::array<float, kPressureWindow> last{};
    const auto recent = [&](std::size_t n) {
        for (std::size_t k = 0; k < n; ++k)
            last[k] = window_[(next_ + window_.size() - 1 - k) % window_.size()];
        return std::span<float>(last.data(), n);
    };
    const bool slow =
        (count_ >= kPressureMinFrames && medianOf(recent(count_)) > budgetMs) ||
        (count_ >= kPressureFastFrames && medianOf(recent(kPressureFastFrames)) > 2.0f * budgetMs);
    if (!slow) return budgetMs;
    count_ = 0;  // it rises: the next level's frames decide the next rise
    return frameMs;
}

std::uint8_t geometryPressure(std::uint32_t chosen, bool allowed, std::uint8_t pressure) {
    const bool samplesToShed = allowed && chosen > 1;
    return samplesToShed && pressure > 0 ? static_cast<std::uint8_t>(pressure - 1) : pressure;
}

}  // namespace sf
