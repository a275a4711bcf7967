#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdlib>
#include <ostream>
#include <string_view>

namespace sf::cli {

ProgressBar::ProgressBar(std::ostream& out, bool enabled, std::string label, std::size_t total,
                         std::chrono::milliseconds delay)
    : out_(out),
      enabled_(enabled),
      label_(std::move(label)),
      total_(total),
      start_(Clock::now()),
      delay_(delay) {}

ProgressBar::~ProgressBar() {
    finish();
}

std::string ProgressBar::render(const std::string& label, std::size_t done, std::size_t total) {
    constexpr std::size_t kCells = 30;
    if (done > total) done = total;
    const std::size_t filled = total == 0 ? kCells : done * kCells / total;
    const std::size_t percent = total == 0 ? 100 : done * 100 / total;
    std::string line = label + " [";
    line.append(filled, '#');
    line.append(kCells - filled, '.');
    line += "] " + std::to_string(percent) + "% " + std::to_string(done) + "/" + std::to_string(total);
    return line;
}

void ProgressBar::update(std::size_t done) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (now - start_ < delay_) return;
    if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100) && done < total_) return;
    const std::string line = render(label_, done, total_);
    out_ << '\r' << line;
    if (line.size() < width_) out_ << std::string(width_ - line.size(), ' ');
    out_.flush();
    width_ = line.size();
    drawn_ = true;
    lastDraw_ = now;
}

void ProgressBar::finish() {
    if (!drawn_) return;
    out_ << '\r' << std::string(width_, ' ') << '\r';
    out_.flush();
    drawn_ = false;
}

bool stderrIsInteractive() {
    const char* term = std::getenv("TERM");
    return isatty(STDERR_FILENO) == 1 && !(term && std::string_view(term) == "dumb");
}

}  // namespace sf::cli
