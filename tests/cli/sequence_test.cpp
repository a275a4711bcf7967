// cli/sequence.hpp: which files a --frames sequence writes, and which of them one run of it makes.
#include "cli/sequence.hpp"

#include "run_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace sf::cli {
namespace {

namespace fs = std::filesystem;

TEST(Sequence, FramePathsArePaddedFromTheWholeRange) {
    EXPECT_EQ(sequenceFramePath("out/", "scenes/crab.sketchform", 7, 48), fs::path("out/crab_0007.obj"));
    EXPECT_EQ(sequenceFramePath("shots/take.png", "crab.sketchform", 12, 48, ".png"),
              fs::path("shots/take_0012.png"));
    EXPECT_EQ(sequenceFramePath("out/", "crab.sketchform", -3, 48), fs::path("out/crab_-0003.obj"));
    EXPECT_EQ(sequenceFramePath("out/", "crab.sketchform", 5, 123456), fs::path("out/crab_000005.obj"));
}

TEST(Sequence, AChunkIsItsPartAndSkippingLeavesTheFramesThere) {
    const test::ScratchDir scratch;
    const fs::path out = scratch.path().string() + "/";
    const SequencePlan all = planSequence(out, "crab.sketchform", {1, 48}, std::nullopt, false, ".png");
    EXPECT_EQ(all.part, (FrameRange{1, 48}));
    EXPECT_EQ(all.todo.size(), 48u);
    EXPECT_EQ(all.widest, 48);

    const SequencePlan second = planSequence(out, "crab.sketchform", {1, 48}, Chunk{2, 4}, true, ".png");
    EXPECT_EQ(second.part, (FrameRange{13, 24}));
    ASSERT_EQ(second.todo.size(), 12u);
    EXPECT_EQ(second.todo.front(), 13);
    EXPECT_EQ(second.todo.back(), 24);
    EXPECT_EQ(second.widest, 48) << "named from the whole range, as every other chunk names its files";

    // Frames 14 and 20 are there already: --skip-existing leaves them; without it they are made again.
    for (int frame : {14, 20})
        std::ofstream(sequenceFramePath(out, "crab.sketchform", frame, 48, ".png")) << "x";
    const SequencePlan resumed = planSequence(out, "crab.sketchform", {1, 48}, Chunk{2, 4}, true, ".png");
    EXPECT_EQ(resumed.skipped, 2u);
    EXPECT_EQ(resumed.todo.size(), 10u);
    EXPECT_EQ(std::count(resumed.todo.begin(), resumed.todo.end(), 14), 0);
    EXPECT_EQ(planSequence(out, "crab.sketchform", {1, 48}, Chunk{2, 4}, false, ".png").todo.size(), 12u);
    EXPECT_EQ(planSequence(out, "crab.sketchform", {1, 48}, Chunk{2, 4}, true, ".obj").skipped, 0u)
        << "another extension's files are not this sequence's";
}

}  // namespace
}  // namespace sf::cli
