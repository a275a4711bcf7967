#include <sketchform/generate/rings.hpp>

#include "generate/shapes.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace sf {
namespace {

TEST(Sections, DrawnSectionIsCentredScaledAndCounterClockwise) {
    SectionTable table{32, {}};
    ASSERT_TRUE(appendDrawnSection(table, test::blob(5, {40, -7}, 12.0f, 50, {1, 1}, true)));
    ASSERT_EQ(table.count(), 1u);
    Polyline shape{table.points, true};
    EXPECT_GT(signedArea(shape), 0.0);
    float maxRadius = 0.0f;
    for (const glm::vec2& p : table.points) maxRadius = std::max(maxRadius, glm::length(p));
    EXPECT_NEAR(maxRadius, 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(centroid(shape)), 0.0f, 0.02f);
    // Canonical start: on the +x side of the centre.
    EXPECT_GT(table.points[0].x, 0.5f);
    EXPECT_NEAR(table.points[0].y, 0.0f, 0.05f);
}

TEST(Sections, CircleStartsOnTheFirstAxis) {
    SectionTable table{4, {}};
    appendCircleSection(table);
    ASSERT_EQ(table.points.size(), 4u);
    EXPECT_NEAR(table.points[0].x, 1.0f, 1e-6f);
    EXPECT_NEAR(table.points[1].y, 1.0f, 1e-6f);
}

TEST(Sections, RingsBlendTheirNeighbouringKeys) {
    const std::vector<float> positions{0.2f, 0.6f, 0.6f, 0.9f};
    RingFrame r;
    r.u = 0.1f;
    assignSections(r, positions, 1);
    EXPECT_EQ(r.sectionA, 1u);
    EXPECT_EQ(r.sectionB, 1u);
    r.u = 0.4f;
    assignSections(r, positions, 1);
    EXPECT_EQ(r.sectionA, 1u);
    EXPECT_EQ(r.sectionB, 2u);
    EXPECT_NEAR(r.sectionBlend, 0.5f, 1e-6f);
    r.u = 0.75f;  // after two keys at the same position, the later one applies
    assignSections(r, positions, 1);
    EXPECT_EQ(r.sectionA, 3u);
    EXPECT_EQ(r.sectionB, 4u);
    EXPECT_NEAR(r.sectionBlend, 0.5f, 1e-6f);
    r.u = 1.0f;
    assignSections(r, positions, 1);
    EXPECT_EQ(r.sectionA, 4u);
    EXPECT_EQ(r.sectionBlend, 0.0f);
}

TEST(ExpandRings, PositionsAreCentrePlusAxesTimesSection) {
    RingSet set;
    set.sections.pointsPerRing = 4;
    appendCircleSection(set.sections);
    for (int i = 0; i < 3; ++i) {
        RingFrame r;
        r.centre = glm::vec3(static_cast<float>(i), 1.0f, 2.0f);
        r.axisA = glm::vec3(0, 2, 0);
        r.axisB = glm::vec3(0, 0, 3);
        r.u = static_cast<float>(i) / 2.0f;
        set.rings.push_back(r);
    }
    set.flipWinding = true;
    Mesh mesh;
    expandRings(set, mesh);
    ASSERT_EQ(mesh.positions.size(), 12u);
    EXPECT_NEAR(glm::distance(mesh.positions[4 + 1], glm::vec3(1, 1, 5)), 0.0f, 1e-5f);   // B axis
    EXPECT_NEAR(glm::distance(mesh.positions[8 + 2], glm::vec3(2, -1, 2)), 0.0f, 1e-5f);  // -A axis
    EXPECT_NEAR(glm::distance(mesh.normals[4], glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(mesh.uvs[9].x, 1.0f);
    EXPECT_FLOAT_EQ(mesh.uvs[9].y, 0.25f);
}

}  // namespace
}  // namespace sf
