// sketchform/anim/timeline.hpp: the timeline, which maps playback time to frames.
//
// Frames are whole numbers from startFrame to endFrame inclusive; playback shows frame
// startFrame + floor(seconds * framesPerSecond), as a film does (no frame is shown before its time).
// Keys (keyframes.hpp) may sit outside the timeline and at fractional frames; the timeline only decides
// which frames are played.
//
// Who may include: anim and the modules above it. Plain data, stored in the Document and project file.
#pragma once

#include <sketchform/core/result.hpp>
#include <sketchform/scene/animation.hpp>

#include <cstdint>

namespace sf {

// Timeline (the data) is in scene/animation.hpp.

// Checks a timeline from a user or a file: finite frame rate in (0, kMaxFramesPerSecond], frames within
// kMaxTimelineFrame, endFrame >= startFrame. The message names the field and its value.
[[nodiscard]] Result<void> validateTimeline(const Timeline& timeline);

// endFrame - startFrame + 1. Precondition: validated.
[[nodiscard]] std::int64_t frameCount(const Timeline& timeline);

// The frame shown `seconds` after playback started at startFrame. Without looping, times past the end
// show endFrame; with looping, the frames repeat with a period of frameCount frames. Negative or
// non-finite seconds show startFrame. Precondition: validated.
[[nodiscard]] int frameAtTime(const Timeline& timeline, double seconds);

// The time at which `frame` starts showing: (frame - startFrame) / framesPerSecond, in seconds; negative
// before startFrame. Precondition: validated.
[[nodiscard]] double timeOfFrame(const Timeline& timeline, int frame);

}  // namespace sf
