#include <sketchform/generate/topology.hpp>

#include <gtest/gtest.h>

#include <set>
#include <thread>

namespace sf {
namespace {

TEST(Topology, QuadsJoinNeighbouringRingsAndWrapAround) {
    auto t = buildTopology({3, 4, false, false, false});
    ASSERT_EQ(t->quadCount(), 8u);
    EXPECT_EQ(std::vector<std::uint32_t>(t->quads.begin(), t->quads.begin() + 4),
              (std::vector<std::uint32_t>{0, 4, 5, 1}));
    // The last quad of a ring wraps from point 3 back to point 0.
    EXPECT_EQ(std::vector<std::uint32_t>(t->quads.begin() + 12, t->quads.begin() + 16),
              (std::vector<std::uint32_t>{3, 7, 4, 0}));
    EXPECT_TRUE(t->capStartLoop.empty());
    EXPECT_EQ(t->triangles.size(), 8u * 6u);
}

TEST(Topology, FlippedWindingReversesEveryFaceAndCap) {
    auto plain = buildTopology({2, 5, false, true, true});
    auto flipped = buildTopology({2, 5, true, true, true});
    EXPECT_EQ(std::vector<std::uint32_t>(flipped->quads.begin(), flipped->quads.begin() + 4),
              (std::vector<std::uint32_t>{0, 1, 6, 5}));
    EXPECT_EQ(plain->capStartLoop, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
    EXPECT_EQ(flipped->capStartLoop, (std::vector<std::uint32_t>{0, 4, 3, 2, 1}));
    EXPECT_EQ(plain->capEndLoop, (std::vector<std::uint32_t>{5, 9, 8, 7, 6}));
    EXPECT_EQ(plain->faceCount(), 7u);
}

TEST(Topology, SharedTopologyIsBuiltOnceAndSharedAcrossThreads) {
    const TopologyKey key{17, 33, true, true, false};
    std::vector<std::shared_ptr<const MeshTopology>> got(8);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < got.size(); ++i)
        threads.emplace_back([&, i] { got[i] = sharedTopology(key); });
    for (auto& t : threads) t.join();
    std::set<const MeshTopology*> distinct;
    for (const auto& g : got) distinct.insert(g.get());
    EXPECT_EQ(distinct.size(), 1u);
    EXPECT_EQ(got[0]->quads, buildTopology(key)->quads);
    EXPECT_NE(sharedTopology({17, 33, false, true, false}).get(), got[0].get());
}

}  // namespace
}  // namespace sf
