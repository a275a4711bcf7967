#include <sketchform/render/deferred.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace sf {
namespace {

TEST(DeferredDeleter, RunsOnlyWhatItsFramesHaveFinished) {
    DeferredDeleter d;
    std::vector<int> ran;
    d.defer(1, [&] { ran.push_back(1); });
    d.defer(2, [&] { ran.push_back(2); });
    d.defer(2, [&] { ran.push_back(3); });
    EXPECT_EQ(d.collect(0), 0u);
    EXPECT_EQ(d.collect(1), 1u);
    EXPECT_EQ(ran, (std::vector<int>{1}));
    EXPECT_EQ(d.pending(), 2u);
    EXPECT_EQ(d.collect(5), 2u);
    EXPECT_EQ(ran, (std::vector<int>{1, 2, 3}));
}

TEST(DeferredDeleter, FlushAllRunsEverythingInOrder) {
    DeferredDeleter d;
    std::vector<int> ran;
    d.defer(7, [&] { ran.push_back(7); });
    d.defer(9, [&] { ran.push_back(9); });
    EXPECT_EQ(d.flushAll(), 2u);
    EXPECT_EQ(ran, (std::vector<int>{7, 9}));
    EXPECT_EQ(d.pending(), 0u);
}

TEST(DeferredDeleter, ACallbackMayQueueMore) {
    DeferredDeleter d;
    int ran = 0;
    d.defer(1, [&] {
        ++ran;
        d.defer(3, [&] { ++ran; });
    });
    EXPECT_EQ(d.collect(2), 1u);
    EXPECT_EQ(d.pending(), 1u);
    EXPECT_EQ(d.collect(3), 1u);
    EXPECT_EQ(ran, 2);
}

}  // namespace
}  // namespace sf
