// view/shedding.hpp: what the editor's viewport sheds under frame-time pressure (issue 13, multisampling
// that adapts), and what that pressure (render/detail.hpp, updatePressure) is told of each frame.
//
// Who may include: editor/. No GLFW, ImGui or Vulkan.
//
// The ladder, pressure level by level while the view moves, with the preview preference on: 1, one
// sample a pixel (on a CPU device a pixel's samples cost more than its geometry); 2, the geometry's
// preview rule too (with screen detail, geometryPressure: the rule sees one level less, so no component
// changes its mesh while one sample a pixel keeps up); 3 and 4, half the viewport's resolution too.
// Once shed, one sample holds until the view is still; a still view is always drawn with the chosen
// samples at full resolution.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace sf {

struct ViewportPixels {
    std::uint32_t samples = 4;
    float resolution = 1.0f;
    bool operator==(const ViewportPixels&) const = default;
};

// The viewport's pixels frame by frame: `chosen` samples (>= 1; 0 counts as 1) and full resolution,
// except while the view moves with shedding allowed (the preview preference): one sample from pressure
// 1 on, kept while the view moves whatever the pressure does meanwhile (going back while it still moves
// would switch the edges between smooth and stepped each time the pressure fell and rose again), and
// half resolution at pressure 3 and above. A still view, or shedding not allowed, ends the shed.
class ViewportShedding {
public:
    [[nodiscard]] ViewportPixels next(std::uint32_t chosen, bool allowed, std::uint8_t pressure, bool moving);
    [[nodiscard]] bool shed() const { return shed_; }

private:
    bool shed_ = false;
};

// The pressure level the geometry's preview rule is given with screen detail (DetailFrame::pressure):
// one less than the frame's while the viewport has samples to shed (`chosen` > 1 and shedding allowed),
// else the frame's.
[[nodiscard]] std::uint8_t geometryPressure(std::uint32_t chosen, bool allowed, std::uint8_t pressure);

// What to tell the pressure of a moving frame, so that it rises only for frames slow for a while:
// told(frameMs, budgetMs, newTarget, level) is the time to pass to updatePressure
// (PreviewDetail::frameFinished), or nothing, for a frame not to be told at all.
// - A frame that drew into a new viewport target (samples, resolution or size changed: images
//   allocated, perhaps pipelines compiled) is not told, and the frames counted so far are forgotten.
// - A frame within budget, or NaN, is told as it is (the calm count that lowers the pressure).
// - A slow frame is told as it is when the median of the frames counted since the last rise is over
//   budget too, taken over the last kPressureWindow of them once there are kPressureMinFrames; or when
//   the median of the last kPressureFastFrames is over twice the budget. Told so, it raises the
//   pressure, and the count starts again. Otherwise it is told as exactly the budget (within budget but
//   without room: the level holds).
// Medians of an even count take the lower middle frame (half the frames slow is not most); a NaN counts
// as the fastest. `level` is the pressure before this frame is told (DetailPressure::level); a change
// of it since the last call (a rise, or a fall) also starts the count again.
//
// relax(budgetMs, level), after told(): whether the level below is predicted to fit the budget again,
// so that the caller lowers the pressure a level (PreviewDetail::relax). updatePressure lowers it only
// after 30 frames under half the budget, which a view fast enough at its level but not twice as fast
// never has, so a stretch of slow frames (a busy machine) would keep the view coarse until it stops.
// The prediction: the median frame at the level below just before the rise, scaled by how this level's
// median has changed since its first kPressureMinFrames frames (a busy machine slows both alike); it
// must be under kRelaxHeadroom of the budget, over a full window of frames at this level. False while
// `level` is not the one told() last saw, for a level told() did not see rise, or at level 0.
inline constexpr std::size_t kPressureWindow = 15;
inline constexpr std::size_t kPressureMinFrames = 9;
inline constexpr std::size_t kPressureFastFrames = 3;
inline constexpr float kRelaxHeadroom = 0.8f;
class PressureInput {
public:
    [[nodiscard]] std::optional<float> told(float frameMs, float budgetMs, bool newTarget,
                                            std::uint8_t level);
    [[nodiscard]] bool relax(float budgetMs, std::uint8_t level) const;

private:
    [[nodiscard]] float recentMedian(std::size_t n) const;  // of the last n frames (n <= count_)

    std::array<float, kPressureWindow> window_{};  // the last frames' times, a ring
    std::size_t count_ = 0;                        // of them since the last level change or new target
    std::size_t next_ = 0;                         // where the next one goes
    // The levels risen through, lowest first: the median that raised each (what the level below cost)
    // and its own first median (NaN until measured).
    struct Rise {
        float below = 0.0f;
        float at = 0.0f;
    };
    std::array<Rise, 8> rises_{};
    std::size_t risen_ = 0;   // entries of rises_ in use
    std::uint8_t level_ = 0;  // the level told() last saw
    float raisedBy_ = 0.0f;   // the median that made told()'s last raising answer
};

}  // namespace sf
