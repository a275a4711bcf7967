// app/timeline_view.hpp: the timeline panel's track widget without a window (issue 5, "Timeline"): where
// frames and keys sit on a track of some width, which key a click hits, where a dragged key lands, how
// far apart the labelled ticks are, and how playback advances the current frame.
//
// Who may include: editor/ only. No ImGui, GLFW or Vulkan: window/timeline_panel.cpp draws with these,
// tests/editor/timeline_view_test.cpp checks them headless.
//
// Spaces: pixels are measured from the track's left edge, +x right (the panel adds the widget's screen
// position). Frames are timeline frames (anim/timeline.hpp); keys may sit at fractional frames and
// outside the timeline, but the track shows the timeline's range and a drag lands on whole frames inside
// it. Every function takes non-finite input (a NaN mouse position, a NaN frame) without crashing and says
// below what it returns for it.
#pragma once

#include <sketchform/scene/animation.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace sf::editor {

// A track `width` pixels wide showing frames firstFrame..lastFrame between a margin at each end (so the
// first and last frames' key diamonds and labels are not cut off).
struct TrackLayout {
    float width = 0.0f;       // pixels, the whole widget
    float margin = 12.0f;     // pixels left free at each end, >= 0
    float firstFrame = 1.0f;  // the frame at x = margin
    float lastFrame = 48.0f;  // the frame at x = width - margin

    // The layout of a timeline's frames on a track (startFrame..endFrame).
    [[nodiscard]] static TrackLayout of(const Timeline& timeline, float width, float margin = 12.0f);

    // Pixels per frame: (width - 2 margin) / (lastFrame - firstFrame). Degenerate layouts still map
    // sensibly: a usable width under 1 pixel (or a non-finite one) counts as 1 pixel, and a range under one
    // frame (a one-frame timeline, or lastFrame < firstFrame, or a non-finite end) counts as one frame
    // starting at firstFrame (0 and 1 when firstFrame is not finite either). Always finite and > 0.
    [[nodiscard]] float pixelsPerFrame() const;
    // The x of `frame`, linear in the frame; frames outside the range map outside the margins. A
    // non-finite frame maps to the left margin.
    [[nodiscard]] float frameToPixel(float frame) const;
    // The inverse of frameToPixel (not rounded, not clamped). A non-finite x gives firstFrame.
    [[nodiscard]] float pixelToFrame(float x) const;
    // pixelToFrame rounded to a whole frame and clamped to the whole frames of the range
    // (ceil(firstFrame)..floor(lastFrame), or round(firstFrame) when there are none): what a click on the
    // track scrubs to. A non-finite x gives the first whole frame.
    [[nodiscard]] float frameAtPixel(float x) const;
};

// The index of the key whose diamond is nearest to `x`, if it is within `tolerance` pixels (inclusive);
// on a tie the earlier key. None for a non-finite x or tolerance, a negative tolerance, or no keys.
// `keys` in track order (strictly increasing frames, as a Track holds them).
[[nodiscard]] std::optional<std::size_t> keyNear(const TrackLayout& layout, std::span<const sf::Key> keys,
                                                 float x, float tolerance);

// Where the key keys[dragged] lands when its drag is released at `x`: frameAtPixel(x) (a whole frame in
// the range), except that it never lands on another key's frame: from an occupied frame it steps back
// towards the key's own frame one whole frame at a time to the first free one, and stays where it was
// (returns its own frame) when there is none before it gets there. A non-finite x gives the key's own
// frame. None when `dragged` is not an index of `keys`.
[[nodiscard]] std::optional<float> dragTarget(const TrackLayout& layout, std::span<const sf::Key> keys,
                                              std::size_t dragged, float x);

// The step between labelled ticks, in whole frames: the smallest of 1, 2, 5, 10, 20, 50, ... whose
// spacing on the track (step * pixelsPerFrame) is at least `minLabelSpacing` pixels, the width of the
// widest label plus a gap. A non-finite or non-positive spacing gives 1; the step never exceeds 2e9,
// whatever the zoom.
[[nodiscard]] int tickStep(const TrackLayout& layout, float minLabelSpacing);

// The labelled frames: the multiples of `step` from the first at or after firstFrame to the last at or
// before lastFrame, in order. At most kMaxTicks of them (the first ones) however small the step; empty
// for step < 1 or a range without a whole frame in it.
inline constexpr std::size_t kMaxTicks = 10000;
[[nodiscard]] std::vector<int> tickFrames(const TrackLayout& layout, int step);

// The current frame and whether it still plays.
struct Playback {
    float frame = 1.0f;
    bool playing = false;
};

// The frame pressing play starts from: `frame` when it lies in the played range, else startFrame. The
// played range is startFrame <= frame < endFrame + 1 when looping, startFrame <= frame < endFrame when
// not (play at the end of a timeline that does not loop plays it again from the start). A non-finite
// frame, or a timeline that fails validateTimeline, gives startFrame.
[[nodiscard]] float playbackStart(const Timeline& timeline, float frame);

// The frame `elapsedSeconds` after `frame` while playing: frame + elapsed * framesPerSecond, continuous
// (floor of it is the frame anim/timeline.hpp's frameAtTime shows). Looping, frames run over
// [startFrame, endFrame + 1) and wrap to startFrame by the period frameCount (however long the elapsed
// time, a stalled frame included). Not looping, the frame stops at endFrame exactly and playing becomes
// false. A frame outside the played range (see playbackStart) first jumps to startFrame. Negative or
// non-finite elapsed time counts as 0. A timeline that fails validateTimeline stops playback, keeping
// the frame (startFrame for a non-finite frame).
[[nodiscard]] Playback advancePlayback(const Timeline& timeline, float frame, double elapsedSeconds);

}  // namespace sf::editor
