// Documents and helpers shared by the io tests: small scenes that exercise every saved field, and a
// scratch directory per test.
#pragma once

#include <sketchform/scene/document.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace sf::test {

inline Polyline line(std::initializer_list<glm::vec2> points, bool closed = false) {
    Polyline out;
    out.points = points;
    out.closed = closed;
    return out;
}

// A closed, counter-clockwise polygon of `n` points on a circle (a cross section shape).
inline Polyline circle(std::size_t n, float radius = 1.0f) {
    Polyline out;
    out.closed = true;
    for (std::size_t i = 0; i < n; ++i) {
        const float t = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
        out.points.emplace_back(radius * std::cos(t), radius * std::sin(t));
    }
    return out;
}

// A capped lathe along x from 0 to 2 with radius 0.5..1.
inline Component cappedLathe(std::string name = "Vase", int pointsPerRing = 8) {
    Component c;
    c.name = std::move(name);
    c.kind = ComponentKind::Lathe;
    c.lathe.profile = line({{0.0f, 0.5f}, {1.0f, 1.0f}, {2.0f, 0.75f}});
    c.lathe.sampleLength = 0.25f;
    c.lathe.pointsPerRing = pointsPerRing;
    c.lathe.capStart = true;
    c.lathe.capEnd = true;
    return c;
}

// A document using every field the file stores: a lathe with offsets, lean, caps and cross sections;
// a sweep child with its own transform, colour and a hidden flag; names that need escaping.
inline Document richDocument() {
    Document doc;
    Component lathe = cappedLathe("Vase \"blue\" \xC3\xA9\\ tab\t");
    lathe.lathe.yOffset = line({{0.0f, 0.0f}, {1.0f, 0.1f}, {2.0f, -0.05f}});
    lathe.lathe.zOffset = line({{0.0f, 0.02f}, {2.0f, 0.3f}});
    lathe.lathe.lean = 0.75f;
    lathe.lathe.crossSections = {{0.0f, circle(6)}, {0.6f, circle(9, 2.5f)}};
    lathe.transform.translate = {1.5f, -2.0f, 0.1f};
    lathe.transform.rotateDegrees = {10.0f, 20.0f, 30.0f};
    lathe.transform.scale = {1.0f, 2.0f, 0.5f};
    lathe.colour = {0.1f, 0.2f, 0.3f};
    const ComponentId parent = doc.add(lathe).value();

    Component sweep;
    sweep.name = "Fin";
    sweep.kind = ComponentKind::Sweep;
    sweep.sweep.bounding = line({{0.0f, 0.0f}, {2.0f, -0.5f}, {4.0f, 0.0f}, {2.0f, 0.5f}}, true);
    sweep.sweep.central = line({{0.0f, 0.0f}, {4.0f, 0.0f}});
    sweep.sweep.sampleLength = 0.3f;
    sweep.sweep.pointsPerRing = 12;
    sweep.sweep.capEnd = true;
    sweep.sweep.crossSections = {{0.5f, circle(5)}};
    sweep.parent = parent;
    sweep.visible = false;
    sweep.colour = {1.0f, 0.5f, 0.0f};
    sweep.transform.translate = {0.0f, 3.0f, 0.0f};
    // A sweep that keeps lathe parameters from before its kind was switched.
    sweep.lathe.profile = line({{0.0f, 1.0f}, {1.0f, 1.0f}});
    (void)doc.add(sweep).value();
    return doc;
}

// A document with every animation field the file stores: a lathe keyed three times (drawn easing, then
// stepped) with constant topology, a sweep keyed twice with elastic easing and a kept but unused drawn
// curve, and a timeline that differs from the default in every field.
inline Document animatedDocument() {
    Document doc;
    Component lathe = cappedLathe("Pulse");
    Key first;
    first.frame = 1.0f;
    first.inputs.lathe = lathe.lathe;
    first.inputs.colour = {0.1f, 0.2f, 0.3f};
    first.easing.kind = EasingKind::Drawn;
    first.easing.drawn = line({{0.0f, 0.0f}, {0.3f, 1.4f}, {0.7f, 0.9f}, {1.0f, 1.0f}});
    Key second = first;
    second.frame = 12.5f;
    second.inputs.lathe.profile = line({{0.0f, 0.7f}, {1.0f, 1.3f}, {2.0f, 0.6f}});
    second.inputs.transform.rotateDegrees = {0.0f, 90.0f, 0.0f};
    second.easing = Easing{.kind = EasingKind::Stepped, .drawn = {}};
    Key third = second;
    third.frame = 24.0f;
    third.inputs.visible = false;
    third.inputs.transform.scale = {1.0f, 1.0f / 3.0f, 2.0f};
    lathe.track.keys = {first, second, third};
    lathe.track.constantTopology = true;
    const ComponentId parent = doc.add(lathe).value();

    Component sweep;
    sweep.name = "Tail";
    sweep.kind = ComponentKind::Sweep;
    sweep.sweep.bounding = line({{0.0f, 0.0f}, {2.0f, -0.5f}, {4.0f, 0.0f}, {2.0f, 0.5f}}, true);
    sweep.sweep.sampleLength = 0.3f;
    sweep.parent = parent;
    Key start;
    start.frame = -4.0f;
    start.inputs.sweep = sweep.sweep;
    start.easing.kind = EasingKind::Elastic;
    start.easing.drawn = line({{5.0f, 2.0f}, {9.0f, 7.0f}});  // kept for switching back to Drawn
    Key end = start;
    end.frame = 30.25f;
    end.inputs.sweep.bounding = line({{0.0f, 0.0f}, {3.0f, -0.8f}, {6.0f, 0.0f}, {3.0f, 0.8f}}, true);
    end.inputs.sweep.crossSections = {{0.5f, circle(7)}};
    end.inputs.transform.translate = {0.1f, -2.0f, 1e-7f};
    end.easing.kind = EasingKind::Sine;
    sweep.track.keys = {start, end};
    (void)doc.add(sweep).value();

    Timeline timeline;
    timeline.framesPerSecond = 29.97f;
    timeline.startFrame = -10;
    timeline.endFrame = 240;
    timeline.loop = false;
    doc.setTimeline(timeline);
    return doc;
}

// The saved part of a component: everything but the revision, which counts edits in one session.
inline Component withoutRevision(Component c) {
    c.revision = 0;
    return c;
}

inline void expectSameComponents(const Document& a, const Document& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(withoutRevision(a.components()[i]), withoutRevision(b.components()[i]))
            << "component " << i;
    }
}

// A fresh, empty directory for one test, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("sketchform-io-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                     std::filesystem::perm_options::add, ec);
        std::filesystem::remove_all(path_, ec);
    }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

    // Names of the entries in the directory, sorted.
    [[nodiscard]] std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(path_)) {
            names.push_back(entry.path().filename().string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void spit(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

}  // namespace sf::test
