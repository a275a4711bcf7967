// editor/cli/sequence.hpp: the files of a frame sequence (`render` and `export` with --frames A-B), and
// which of them one run writes (--chunk I/N, --skip-existing). Shared by the OBJ, fused and PNG
// sequences, so every command names, splits and resumes its frames alike.
#pragma once

#include "cli/args.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sf::cli {

// The file --frames writes frame `frame` to, for a range whose largest |frame| is `widest`, with
// `extension` (".obj", ".png"): when `output` is an existing directory or ends in '/',
// <output>/<project stem>_<frame>.<ext>; otherwise <output without its extension>_<frame>.<ext>. The frame
// is zero-padded to 4 digits, or more when `widest` needs them.
[[nodiscard]] std::filesystem::path sequenceFramePath(const std::filesystem::path& output,
                                                      const std::filesystem::path& project, int frame,
                                                      int widest, const std::string& extension = ".obj");

// What one run of a sequence writes: `chunk`'s part of `whole` (all of it without one), less the frames
// whose file already exists when `skipExisting` (a file is complete once it has its name: each is
// renamed into place whole). `widest` comes from the whole range, so every chunk names its files alike.
struct SequencePlan {
    FrameRange part;          // this run's frames, before any is skipped
    int widest = 0;           // for sequenceFramePath
    std::vector<int> todo;    // the frames to write, in order
    std::size_t skipped = 0;  // the frames of `part` already there
};
[[nodiscard]] SequencePlan planSequence(const std::filesystem::path& output,
                                        const std::filesystem::path& project, FrameRange whole,
                                        std::optional<Chunk> chunk, bool skipExisting,
                                        const std::string& extension);

}  // namespace sf::cli
