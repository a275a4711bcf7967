// Timeline validation and the time -> frame mapping. See timeline.hpp for the contract.
#include <sketchform/anim/timeline.hpp>

#include <cmath>
#include <cstdlib>

namespace sf {

Result<void> validateTimeline(const Timeline& timeline) {
    const float fps = timeline.framesPerSecond;
    if (!std::isfinite(fps) || fps <= 0.0f || fps > kMaxFramesPerSecond) {
        return fail("frame rate must be more than 0 and at most ", kMaxFramesPerSecond,
                    " frames per second (it is ", fps, ")");
    }
    for (const auto& [frame, name] : {std::pair{timeline.startFrame, "start"}, {timeline.endFrame, "end"}}) {
        if (std::abs(frame) > kMaxTimelineFrame) {
            return fail(name, " frame ", frame, " is outside the range -", kMaxTimelineFrame, " to ",
                        kMaxTimelineFrame);
        }
    }
    if (timeline.endFrame < timeline.startFrame) {
        return fail("end frame ", timeline.endFrame, " is before start frame ", timeline.startFrame,
                    "; the timeline must end at or after its start");
    }
    return {};
}

std::int64_t frameCount(const Timeline& timeline) {
    return std::int64_t{timeline.endFrame} - timeline.startFrame + 1;
}

int frameAtTime(const Timeline& timeline, double seconds) {
    if (!std::isfinite(seconds) || seconds <= 0.0) return timeline.startFrame;
    // In double: seconds * fps for hours of playback stays exact to well under a frame, and the offset
    // is reduced (loop) or clamped before it comes back to int, so it cannot overflow.
    double offset = std::floor(seconds * static_cast<double>(timeline.framesPerSecond));
    const double count = static_cast<double>(frameCount(timeline));
    if (timeline.loop) {
        offset = std::fmod(offset, count);
    } else if (offset > count - 1.0) {
        offset = count - 1.0;
    }
    return timeline.startFrame + static_cast<int>(offset);
}

double timeOfFrame(const Timeline& timeline, int frame) {
    return static_cast<double>(std::int64_t{frame} - timeline.startFrame) /
           static_cast<double>(timeline.framesPerSecond);
}

}  // namespace sf
