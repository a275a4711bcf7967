// editor/cli/progress.hpp: a one-line progress bar for long headless runs (bench, export --frames).
//
// Drawn on `out` (standard error) only when `enabled`, which main() sets when standard error is a
// terminal and TERM is not "dumb", so pipes, logs and tests never see control characters. It appears
// only once a run has lasted `delay` (short runs stay quiet), redraws at most every 100 ms so it costs
// nothing measurable, and finish() erases it, leaving the terminal as it was.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace sf::cli {

class ProgressBar {
public:
    ProgressBar(std::ostream& out, bool enabled, std::string label, std::size_t total,
                std::chrono::milliseconds delay = std::chrono::milliseconds(500));
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // `done` of `total` steps are complete.
    void update(std::size_t done);
    // Erases the bar (if it was drawn). Called by the destructor too.
    void finish();

    // The text of the bar for `done` of `total`, without control characters: "label [#####.....] 50%
    // 24/48". Public for tests.
    [[nodiscard]] static std::string render(const std::string& label, std::size_t done, std::size_t total);

private:
    using Clock = std::chrono::steady_clock;
    std::ostream& out_;
    bool enabled_;
    std::string label_;
    std::size_t total_;
    Clock::time_point start_;
    Clock::time_point lastDraw_{};
    std::chrono::milliseconds delay_;
    bool drawn_ = false;
    std::size_t width_ = 0;  // characters of the last drawn line, to erase it
};

// Whether a progress bar should be drawn on standard error (a terminal, TERM not "dumb").
[[nodiscard]] bool stderrIsInteractive();

}  // namespace sf::cli
