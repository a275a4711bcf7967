#include "cli/sequence.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace sf::cli {

namespace fs = std::filesystem;

fs::path sequenceFramePath(const fs::path& output, const fs::path& project, int frame, int widest,
                           const std::string& extension) {
    const int digits = std::max<int>(4, static_cast<int>(std::to_string(widest).size()));
    char number[32];
    std::snprintf(number, sizeof number, "%0*d", digits + (frame < 0 ? 1 : 0), frame);
    const std::string text = output.string();
    std::error_code ec;
    if (text.ends_with('/') || fs::is_directory(output, ec)) {
        return output / (project.stem().string() + "_" + number + extension);
    }
    fs::path base = output;
    base.replace_extension();
    return base.string() + "_" + number + extension;
}

SequencePlan planSequence(const fs::path& output, const fs::path& project, FrameRange whole,
                          std::optional<Chunk> chunk, bool skipExisting, const std::string& extension) {
    SequencePlan plan;
    plan.part = chunk ? chunkOf(whole, *chunk) : whole;
    plan.widest = std::max(std::abs(whole.first), std::abs(whole.last));
    std::error_code ec;
    for (long long f = plan.part.first; f <= plan.part.last; ++f) {
        const int frame = static_cast<int>(f);
        if (skipExisting &&
            fs::is_regular_file(sequenceFramePath(output, project, frame, plan.widest, extension), ec)) {
            ++plan.skipped;
            continue;
        }
        plan.todo.push_back(frame);
    }
    return plan;
}

}  // namespace sf::cli
