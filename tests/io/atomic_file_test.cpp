#include <sketchform/io/atomic_file.hpp>

#include "io/io_fixtures.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

namespace sf {
namespace {

using test::ScratchDir;
using test::slurp;
using test::spit;
namespace fs = std::filesystem;

TEST(AtomicFile, WritesANewFileAndLeavesNothingElse) {
    ScratchDir dir;
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "hello").ok());
    EXPECT_EQ(slurp(dir / "a.txt"), "hello");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, ReplacesTheTargetAndKeepsTheOldOneAsBackup) {
    ScratchDir dir;
    spit(dir / "a.txt", "old");
    spit(dir / "a.txt.bak", "older");
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "new", true).ok());
    EXPECT_EQ(slurp(dir / "a.txt"), "new");
    EXPECT_EQ(slurp(dir / "a.txt.bak"), "old");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.txt", "a.txt.bak"}));

    // The backup is a separate file, not the new one under another name.
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "newest", true).ok());
    EXPECT_EQ(slurp(dir / "a.txt"), "newest");
    EXPECT_EQ(slurp(dir / "a.txt.bak"), "new");
}

TEST(AtomicFile, MakesNoBackupUnlessAsked) {
    ScratchDir dir;
    spit(dir / "a.txt", "old");
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "new").ok());
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, WritesEmptyAndBinaryContents) {
    ScratchDir dir;
    ASSERT_TRUE(writeFileAtomically(dir / "empty", "").ok());
    EXPECT_EQ(fs::file_size(dir / "empty"), 0u);
    const std::string binary("a\0b\xff\n", 5);
    ASSERT_TRUE(writeFileAtomically(dir / "binary", binary).ok());
    EXPECT_EQ(slurp(dir / "binary"), binary);
}

TEST(AtomicFile, KeepsTheTargetsPermissions) {
    ScratchDir dir;
    spit(dir / "a.txt", "old");
    fs::permissions(dir / "a.txt", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "new", true).ok());
    EXPECT_EQ(fs::status(dir / "a.txt").permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(AtomicFile, WritesThroughASymbolicLink) {
    ScratchDir dir;
    spit(dir / "real.txt", "old");
    fs::create_symlink("real.txt", dir / "link.txt");
    ASSERT_TRUE(writeFileAtomically(dir / "link.txt", "new", true).ok());
    EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
    EXPECT_EQ(slurp(dir / "real.txt"), "new");
    EXPECT_EQ(slurp(dir / "real.txt.bak"), "old");
}

TEST(AtomicFile, FailsInAMissingDirectoryAndNamesThePath) {
    ScratchDir dir;
    const fs::path target = dir / "missing" / "a.txt";
    const auto result = writeFileAtomically(target, "x");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find(target.string()), std::string::npos) << result.error().message;
    EXPECT_NE(result.error().message.find("No such file or directory"), std::string::npos)
        << result.error().message;
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, RefusesToReplaceADirectory) {
    ScratchDir dir;
    fs::create_directory(dir / "sub");
    const auto result = writeFileAtomically(dir / "sub", "x");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("is a directory"), std::string::npos) << result.error().message;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
}

// A write that fails half way (here: the file size limit, which applies to root too, unlike
// permissions) must leave the old file as it was and remove the partial temporary.
TEST(AtomicFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
    ScratchDir dir;
    spit(dir / "a.txt", "old contents");

    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    auto* previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const auto result = writeFileAtomically(dir / "a.txt", std::string(100000, 'x'), true);
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previousHandler);

    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("File too large"), std::string::npos) << result.error().message;
    EXPECT_EQ(slurp(dir / "a.txt"), "old contents");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, FailedBackupLeavesTheOldFileAndNoTemporary) {
    ScratchDir dir;
    spit(dir / "a.txt", "old contents");
    fs::create_directory(dir / "a.txt.bak");  // a backup cannot replace a directory
    spit(dir / "a.txt.bak" / "keep", "k");
    const auto result = writeFileAtomically(dir / "a.txt", "new", true);
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("backup"), std::string::npos) << result.error().message;
    EXPECT_EQ(slurp(dir / "a.txt"), "old contents");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.txt", "a.txt.bak"}));
}

TEST(AtomicFile, FailsInAReadOnlyDirectoryAndLeavesTheOldFile) {
    if (::geteuid() == 0) GTEST_SKIP() << "running as root, which may write to read-only directories";
    ScratchDir dir;
    spit(dir / "a.txt", "old");
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    const auto result = writeFileAtomically(dir / "a.txt", "new", true);
    fs::permissions(dir.path(), fs::perms::owner_all);
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("Permission denied"), std::string::npos) << result.error().message;
    EXPECT_EQ(slurp(dir / "a.txt"), "old");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(ReadFile, ReadsTheWholeFile) {
    ScratchDir dir;
    const std::string text(200000, 'q');
    spit(dir / "a.txt", text);
    const auto result = readFile(dir / "a.txt", text.size());
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(*result, text);
}

TEST(ReadFile, RefusesFilesOverTheLimit) {
    ScratchDir dir;
    spit(dir / "a.txt", "12345");
    const auto result = readFile(dir / "a.txt", 4);
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("5 bytes, more than the limit of 4"), std::string::npos)
        << result.error().message;
}

TEST(ReadFile, NamesAMissingFile) {
    ScratchDir dir;
    const auto result = readFile(dir / "nope.sketchform", 100);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().message,
              "cannot open " + (dir / "nope.sketchform").string() + ": No such file or directory");
}

TEST(ReadFile, RefusesADirectory) {
    ScratchDir dir;
    const auto result = readFile(dir.path(), 100);
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("is a directory"), std::string::npos) << result.error().message;
}

}  // namespace
}  // namespace sf
