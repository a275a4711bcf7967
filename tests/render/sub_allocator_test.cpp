#include <sketchform/render/sub_allocator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <vector>

namespace sf {
namespace {

SubAllocator::AddBlock always() {
    return [](std::uint32_t, std::uint64_t) { return true; };
}

TEST(RangeAllocator, AllocatesFromTheStartAndKeepsAlignment) {
    RangeAllocator a(1024);
    EXPECT_EQ(a.allocate(10, 1), 0u);
    EXPECT_EQ(a.allocate(16, 64), 64u);  // 10..64 stays free
    EXPECT_EQ(a.allocate(20, 4), 12u);   // first fit finds the padding left by the alignment
    EXPECT_EQ(a.usedBytes(), 46u);
}

TEST(RangeAllocator, RejectsZeroSizeAndWhatDoesNotFit) {
    RangeAllocator a(100);
    EXPECT_FALSE(a.allocate(0, 1));
    EXPECT_FALSE(a.allocate(101, 1));
    EXPECT_EQ(a.allocate(100, 1), 0u);
    EXPECT_FALSE(a.allocate(1, 1));
}

TEST(RangeAllocator, CoalescesOnFreeInAnyOrder) {
    RangeAllocator a(300);
    const std::uint64_t x = *a.allocate(100, 1);
    const std::uint64_t y = *a.allocate(100, 1);
    const std::uint64_t z = *a.allocate(100, 1);
    a.free(x, 100);
    a.free(z, 100);
    EXPECT_EQ(a.freeRangeCount(), 2u);
    EXPECT_EQ(a.largestFreeRange(), 100u);
    EXPECT_FALSE(a.allocate(150, 1));  // fragmented: no single range fits
    a.free(y, 100);
    EXPECT_EQ(a.freeRangeCount(), 1u);
    EXPECT_EQ(a.largestFreeRange(), 300u);
    EXPECT_TRUE(a.empty());
    EXPECT_EQ(a.allocate(300, 1), 0u);
}

TEST(RangeAllocator, FreeingEverythingReturnsToOneRange) {
    RangeAllocator a(4096);
    std::vector<std::pair<std::uint64_t, std::uint64_t>> live;
    for (std::uint64_t i = 1; i <= 40; ++i) {
        const std::uint64_t size = i * 7;
        if (std::optional<std::uint64_t> offset = a.allocate(size, 16)) live.emplace_back(*offset, size);
    }
    for (std::size_t i = 0; i < live.size(); i += 2) a.free(live[i].first, live[i].second);
    for (std::size_t i = 1; i < live.size(); i += 2) a.free(live[i].first, live[i].second);
    EXPECT_TRUE(a.empty());
    EXPECT_EQ(a.freeRangeCount(), 1u);
    EXPECT_EQ(a.largestFreeRange(), 4096u);
}

TEST(SubAllocator, OpensANewBlockWhenTheFirstIsFull) {
    std::vector<std::uint64_t> added;
    SubAllocator a(
        [&](std::uint32_t block, std::uint64_t size) {
            EXPECT_EQ(block, added.size());
            added.push_back(size);
            return true;
        },
        1000);
    const SubAllocation x = a.allocate(600, 8);
    const SubAllocation y = a.allocate(600, 8);
    const SubAllocation z = a.allocate(300, 8);
    EXPECT_EQ(x.block, 0u);
    EXPECT_EQ(y.block, 1u);
    EXPECT_EQ(z.block, 0u);  // first fit goes back to block 0's room
    EXPECT_EQ(z.offset, 600u);
    EXPECT_EQ(added, (std::vector<std::uint64_t>{1000, 1000}));
}

TEST(SubAllocator, GivesAnOversizedRequestABlockOfItsOwnSize) {
    std::vector<std::uint64_t> added;
    SubAllocator a(
        [&](std::uint32_t, std::uint64_t size) {
            added.push_back(size);
            return true;
        },
        1000);
    const SubAllocation big = a.allocate(5000, 256);
    ASSERT_TRUE(big.valid());
    EXPECT_EQ(big.offset, 0u);
    EXPECT_EQ(added, (std::vector<std::uint64_t>{5000}));
}

TEST(SubAllocator, ReportsExhaustionWhenNoBlockCanBeBacked) {
    int allowed = 1;
    SubAllocator a([&](std::uint32_t, std::uint64_t) { return allowed-- > 0; }, 100);
    EXPECT_TRUE(a.allocate(80, 1).valid());
    EXPECT_FALSE(a.allocate(80, 1).valid());  // the device refused a second block
    EXPECT_EQ(a.blockCount(), 1u);
    EXPECT_TRUE(a.allocate(20, 1).valid());  // what still fits in block 0 works
    EXPECT_FALSE(a.allocate(0, 1).valid());
}

TEST(SubAllocator, ReusesAnEmptiedBlock) {
    SubAllocator a(always(), 100);
    const SubAllocation x = a.allocate(100, 1);
    a.free(x);
    EXPECT_EQ(a.usedBytes(), 0u);
    const SubAllocation y = a.allocate(100, 1);
    EXPECT_EQ(y.block, 0u);
    EXPECT_EQ(a.blockCount(), 1u);
}

// Brute force: a byte map per block, first fit by scanning every aligned offset.
struct Model {
    std::uint64_t blockSize;
    std::vector<std::vector<bool>> used;
    SubAllocation allocate(std::uint64_t size, std::uint64_t alignment) {
        for (std::size_t b = 0; b < used.size(); ++b) {
            for (std::uint64_t o = 0; o + size <= used[b].size(); o += alignment) {
                if (std::none_of(used[b].begin() + static_cast<long>(o),
                                 used[b].begin() + static_cast<long>(o + size), [](bool u) { return u; })) {
                    std::fill(used[b].begin() + static_cast<long>(o),
                              used[b].begin() + static_cast<long>(o + size), true);
                    return {static_cast<std::uint32_t>(b), o, size};
                }
            }
        }
        used.emplace_back(std::max(size, blockSize), false);
        std::fill(used.back().begin(), used.back().begin() + static_cast<long>(size), true);
        return {static_cast<std::uint32_t>(used.size() - 1), 0, size};
    }
    void free(const SubAllocation& a) {
        std::fill(used[a.block].begin() + static_cast<long>(a.offset),
                  used[a.block].begin() + static_cast<long>(a.offset + a.size), false);
    }
};

TEST(SubAllocator, RandomAllocAndFreeMatchesABruteForceFirstFit) {
    std::mt19937 random(1234);
    SubAllocator a(always(), 2048);
    Model model{2048, {}};
    std::vector<SubAllocation> live;
    for (int step = 0; step < 4000; ++step) {
        const bool allocate = live.empty() || random() % 100 < 55;
        if (allocate) {
            const std::uint64_t size = 1 + random() % (random() % 10 == 0 ? 3000 : 300);
            const std::uint64_t alignment = std::uint64_t{1} << (random() % 8);
            const SubAllocation got = a.allocate(size, alignment);
            const SubAllocation want = model.allocate(size, alignment);
            ASSERT_TRUE(got.valid());
            ASSERT_EQ(got.block, want.block) << "step " << step;
            ASSERT_EQ(got.offset, want.offset) << "step " << step;
            ASSERT_EQ(got.offset % alignment, 0u);
            live.push_back(got);
        } else {
            const std::size_t i = random() % live.size();
            a.free(live[i]);
            model.free(live[i]);
            live[i] = live.back();
            live.pop_back();
        }
    }
    ASSERT_EQ(a.blockCount(), model.used.size());
    for (const SubAllocation& s : live) a.free(s);
    EXPECT_EQ(a.usedBytes(), 0u);
    for (std::size_t b = 0; b < a.blockCount(); ++b) {
        EXPECT_EQ(a.block(b).freeRangeCount(), 1u) << "block " << b;
        EXPECT_EQ(a.block(b).largestFreeRange(), a.block(b).capacity());
    }
}

}  // namespace
}  // namespace sf
