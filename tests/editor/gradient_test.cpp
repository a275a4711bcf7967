#include "app/gradient.hpp"

#include <sketchform/generate/along.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace sf::editor {
namespace {

bool valid(const std::vector<ColourStop>& stops) {
    return validateAlong(AlongParams{{}, {}, stops}).ok();
}

TEST(Gradient, StartsFromTheComponentsColourToWhite) {
    const std::vector<ColourStop> g = startGradient({0.2f, 0.4f, 0.6f});
    ASSERT_TRUE(valid(g));
    EXPECT_EQ(g.front().colour, glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(g.back().colour, glm::vec3(1.0f));
}

TEST(Gradient, AnAddedStopTakesTheColourThereSoNothingChanges) {
    const std::vector<ColourStop> g = {{0.0f, {0, 0, 0}}, {1.0f, {1, 1, 1}}};
    std::size_t index = 99;
    Result<std::vector<ColourStop>> added = addStop(g, 0.25f, &index);
    ASSERT_TRUE(added.ok());
    ASSERT_EQ(added->size(), 3u);
    EXPECT_EQ(index, 1u);
    EXPECT_EQ((*added)[1].colour, glm::vec3(0.25f));
    EXPECT_TRUE(valid(*added));
    for (const float t : {0.1f, 0.25f, 0.6f}) EXPECT_EQ(gradientColour(*added, t), gradientColour(g, t));
    // Clamped into 0..1; a NaN is refused.
    EXPECT_EQ((*addStop(g, 7.0f, &index))[index].position, 1.0f);
    EXPECT_FALSE(addStop(g, std::numeric_limits<float>::quiet_NaN()).ok());
    std::vector<ColourStop> full(kMaxColourStops, ColourStop{0.5f, glm::vec3(1.0f)});
    EXPECT_FALSE(addStop(full, 0.5f).ok());
}

TEST(Gradient, AMovedStopNeverPassesItsNeighbours) {
    const std::vector<ColourStop> g = {{0.0f, {1, 0, 0}}, {0.5f, {0, 1, 0}}, {0.8f, {0, 0, 1}}};
    EXPECT_FLOAT_EQ(moveStop(g, 1, 0.6f)[1].position, 0.6f);
    EXPECT_FLOAT_EQ(moveStop(g, 1, 0.95f)[1].position, 0.8f);
    EXPECT_FLOAT_EQ(moveStop(g, 1, -1.0f)[1].position, 0.0f);
    EXPECT_FLOAT_EQ(moveStop(g, 2, 3.0f)[2].position, 1.0f);
    EXPECT_EQ(moveStop(g, 1, std::numeric_limits<float>::quiet_NaN()), g);
    EXPECT_EQ(moveStop(g, 5, 0.5f), g);
    EXPECT_TRUE(valid(moveStop(g, 0, 0.7f)));
}

TEST(Gradient, RemovingKeepsTwoStops) {
    const std::vector<ColourStop> g = {{0.0f, {1, 0, 0}}, {0.5f, {0, 1, 0}}, {1.0f, {0, 0, 1}}};
    Result<std::vector<ColourStop>> removed = removeStop(g, 1);
    ASSERT_TRUE(removed.ok());
    EXPECT_EQ(removed->size(), 2u);
    EXPECT_FALSE(removeStop(*removed, 0).ok());
    EXPECT_FALSE(removeStop(g, 3).ok());
}

}  // namespace
}  // namespace sf::editor
