#include "view/shedding.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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

float PressureInput::recentMedian(std::size_t n) const {
    std::array<float, kPressureWindow> last{};
    for (std::size_t k = 0; k < n; ++k) last[k] = window_[(next_ + window_.size() - 1 - k) % window_.size()];
    return medianOf(std::span<float>(last.data(), n));
}

std::optional<float> PressureInput::told(float frameMs, float budgetMs, bool newTarget, std::uint8_t level) {
    if (level != level_) {
        if (level > level_) {  // risen through by the last raising answers (one level each)
            for (int k = level_; k < level && risen_ < rises_.size(); ++k) {
                rises_[risen_++] = {raisedBy_, std::numeric_limits<float>::quiet_NaN()};
            }
        } else {  // fallen: by relax(), or by updatePressure's own calm rule
            risen_ -= std::min<std::size_t>(risen_, static_cast<std::size_t>(level_ - level));
        }
        level_ = level;
        count_ = 0;
    }
    if (newTarget) {
        count_ = 0;
        return std::nullopt;
    }
    window_[next_] = frameMs;
    next_ = (next_ + 1) % window_.size();
    count_ = std::min(count_ + 1, window_.size());
    if (risen_ > 0 && std::isnan(rises_[risen_ - 1].at) && count_ >= kPressureMinFrames) {
        rises_[risen_ - 1].at = recentMedian(count_);  // what this level first cost
    }
    if (!(frameMs > budgetMs)) return frameMs;  // within budget, or NaN (updatePressure: calm)
    const float median = count_ >= kPressureMinFrames ? recentMedian(count_) : 0.0f;
    const bool slow = median > budgetMs ||
                      (count_ >= kPressureFastFrames && recentMedian(kPressureFastFrames) > 2.0f * budgetMs);
    if (!slow) return budgetMs;
    raisedBy_ = std::max(median, recentMedian(std::min(count_, kPressureFastFrames)));
    count_ = 0;  // it rises: the next level's frames decide the next rise
    return frameMs;
}

bool PressureInput::relax(float budgetMs, std::uint8_t level) const {
    if (level != level_ || level == 0 || risen_ == 0 || count_ < kPressureWindow) return false;
    const Rise& rise = rises_[risen_ - 1];
    if (!(rise.at > 0.0f) || !(rise.below > 0.0f)) return false;  // not measured (or NaN)
    const float predicted = rise.below * recentMedian(count_) / rise.at;
    return predicted < kRelaxHeadroom * budgetMs;
}

std::uint8_t geometryPressure(std::uint32_t chosen, bool allowed, std::uint8_t pressure) {
    const bool samplesToShed = allowed && chosen > 1;
    return samplesToShed && pressure > 0 ? static_cast<std::uint8_t>(pressure - 1) : pressure;
}

}  // namespace sf
