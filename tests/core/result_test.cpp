#include <sketchform/core/result.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <memory>

namespace sf {
namespace {

TEST(Result, HoldsAValueOrAnError) {
    Result<int> good = 3;
    ASSERT_TRUE(good);
    EXPECT_EQ(*good, 3);
    Result<int> bad = fail("no ", "luck");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().message, "no luck");
    Result<void> done;
    EXPECT_TRUE(done);
    Result<void> failed = fail("broken");
    EXPECT_FALSE(failed);
    EXPECT_EQ(failed.error().message, "broken");
}

TEST(Result, MovesOutMoveOnlyValues) {
    Result<std::unique_ptr<int>> r = std::make_unique<int>(5);
    std::unique_ptr<int> taken = std::move(r).value();
    EXPECT_EQ(*taken, 5);
}

TEST(Result, FailFormatsNumbersAsTheyReadBack) {
    EXPECT_EQ(fail("sample length ", 0.1f, " of ", 12, " rings").message, "sample length 0.1 of 12 rings");
    EXPECT_EQ(fail(1e-7f).message, "1e-07");
    EXPECT_EQ(fail(-2.5).message, "-2.5");
    EXPECT_EQ(fail(std::numeric_limits<float>::quiet_NaN()).message, "nan");
    EXPECT_EQ(fail(std::size_t{4194304}).message, "4194304");
}

}  // namespace
}  // namespace sf
