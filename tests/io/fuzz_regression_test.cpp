// Replays the fuzzer's seed corpus and every crash input it has found (tests/fuzz) through the loader,
// in the ordinary builds: the sanitizer preset catches a regression here without a fuzzing run.
#include <sketchform/io/project.hpp>

#include "io/io_fixtures.hpp"

#include <gtest/gtest.h>

namespace sf {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesIn(const fs::path& directory) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(directory)) {
        if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

const fs::path kFuzzDir = fs::path(SKETCHFORM_SOURCE_DIR) / "tests" / "fuzz";

// Seeds named valid-* are real projects and must load; the others are near misses and must not.
TEST(FuzzCorpus, SeedsLoadOrFailAsTheirNamesSay) {
    const auto files = filesIn(kFuzzDir / "corpus");
    ASSERT_GE(files.size(), 5u) << "the seed corpus is missing from " << (kFuzzDir / "corpus");
    for (const fs::path& file : files) {
        const auto result = parseProject(test::slurp(file), file.filename().string());
        if (file.filename().string().starts_with("valid-")) {
            EXPECT_TRUE(result.ok()) << result.error().message;
        } else {
            EXPECT_FALSE(result.ok()) << file.filename() << " loaded";
        }
    }
}

// Inputs that once crashed or hung the loader. None is a valid project; each must give an error.
TEST(FuzzRegressions, CrashInputsNowGiveErrors) {
    const auto files = filesIn(kFuzzDir / "regressions");
    ASSERT_FALSE(files.empty()) << "no regression inputs in " << (kFuzzDir / "regressions");
    for (const fs::path& file : files) {
        const auto result = parseProject(test::slurp(file), file.filename().string());
        ASSERT_FALSE(result.ok()) << file.filename() << " loaded";
        EXPECT_EQ(result.error().message.rfind(file.filename().string(), 0), 0u) << result.error().message;
    }
}

}  // namespace
}  // namespace sf
