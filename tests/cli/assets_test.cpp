// The example projects in assets/: they load, every component generates, each scene is the kind of
// model its name promises, and they are exactly what assets/make_assets.cpp writes.
#include "run_process.hpp"

#include <sketchform/io/project.hpp>
#include <sketchform/scene/document.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#ifndef SKETCHFORM_MAKE_ASSETS_EXE
#error "SKETCHFORM_MAKE_ASSETS_EXE must be the path of sketchform_make_assets (tests/cli/CMakeLists.txt)"
#endif

namespace sf {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(SKETCHFORM_SOURCE_DIR) / "assets";
// Every project make_assets writes: the single-feature examples, the default scene, and the paper's gallery
// (assets/gallery/; tests/gallery checks those in depth, at several frames).
const char* const kRequired[] = {
    "vase.sketchform",      "lean_bottle.sketchform",    "fish.sketchform",       "default.sketchform",
    "snail.sketchform",     "pumpkin.sketchform",        "gourd.sketchform",      "pot.sketchform",
    "leg.sketchform",       "biped.sketchform",          "crab.sketchform",       "porpoise.sketchform",
    "run_cycle.sketchform", "drill_and_horn.sketchform", "traced_vase.sketchform"};

std::vector<fs::path> assetFiles(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() == ".sketchform") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

Document load(const fs::path& file) {
    Result<Document> doc = loadProject(file);
    EXPECT_TRUE(doc.ok()) << file << ": " << doc.error().message;
    return doc.ok() ? std::move(doc).value() : Document{};
}

// Every curve a component holds, with a name for messages.
std::vector<std::pair<std::string, const Polyline*>> curvesOf(const Component& c) {
    std::vector<std::pair<std::string, const Polyline*>> curves;
    if (c.kind == ComponentKind::Lathe) {
        curves.emplace_back("profile", &c.lathe.profile);
        curves.emplace_back("y offset", &c.lathe.yOffset);
        curves.emplace_back("z offset", &c.lathe.zOffset);
        for (const CrossSectionKey& key : c.lathe.crossSections) {
            curves.emplace_back("cross section", &key.shape);
        }
    } else {
        curves.emplace_back("bounding", &c.sweep.bounding);
        curves.emplace_back("central", &c.sweep.central);
        for (const CrossSectionKey& key : c.sweep.crossSections) {
            curves.emplace_back("cross section", &key.shape);
        }
    }
    return curves;
}

TEST(Assets, TheRequiredScenesExist) {
    for (const char* name : kRequired) {
        EXPECT_TRUE(fs::exists(kAssets / name)) << name;
    }
}

TEST(Assets, EveryComponentGeneratesAndEveryAssetHasAFewThousandVertices) {
    // Per component: enough rings to read as a shape (a pupil or the coarse pot are small); per scene:
    // enough to be worth opening and few enough to play smoothly.
    for (const fs::path& file : assetFiles(kAssets)) {
        SCOPED_TRACE(file.string());
        const Document doc = load(file);
        ASSERT_GT(doc.size(), 0u);
        std::size_t total = 0;
        for (const Component& component : doc.components()) {
            SCOPED_TRACE(component.name);
            EXPECT_FALSE(component.name.empty());
            Result<void> valid = validateComponent(component);
            EXPECT_TRUE(valid.ok()) << valid.error().message;
            Mesh mesh;
            Result<void> generated = generateComponent(component, mesh);
            ASSERT_TRUE(generated.ok()) << generated.error().message;
            EXPECT_GE(mesh.vertexCount(), 100u);
            EXPECT_LE(mesh.vertexCount(), 25000u);
            EXPECT_GT(mesh.faceCount(), 0u);
            total += mesh.vertexCount();
        }
        EXPECT_GE(total, 1000u);
        EXPECT_LE(total, 100000u);
    }
}

TEST(Assets, CurvesAreDrawnWithAReasonableNumberOfPoints) {
    for (const fs::path& file : assetFiles(kAssets)) {
        const Document doc = load(file);
        for (const Component& component : doc.components()) {
            for (const auto& [what, curve] : curvesOf(component)) {
                if (!curve->empty()) {
                    EXPECT_GE(curve->size(), 40u) << file << " " << component.name << " " << what;
                    EXPECT_LE(curve->size(), 200u) << file << " " << component.name << " " << what;
                }
            }
        }
    }
}

TEST(Assets, VaseIsAPlainLatheCappedAtTheBottom) {
    const Document doc = load(kAssets / "vase.sketchform");
    ASSERT_EQ(doc.size(), 1u);
    const Component& vase = doc.components().front();
    EXPECT_EQ(vase.kind, ComponentKind::Lathe);
    EXPECT_TRUE(vase.lathe.capStart);
    EXPECT_FALSE(vase.lathe.capEnd);
    EXPECT_TRUE(vase.lathe.yOffset.empty());
    EXPECT_TRUE(vase.lathe.zOffset.empty());
    EXPECT_TRUE(vase.lathe.crossSections.empty());
}

TEST(Assets, LeanBottleHasOffsetsLeanAndSeveralCrossSections) {
    const Document doc = load(kAssets / "lean_bottle.sketchform");
    ASSERT_EQ(doc.size(), 1u);
    const Component& bottle = doc.components().front();
    EXPECT_EQ(bottle.kind, ComponentKind::Lathe);
    EXPECT_FALSE(bottle.lathe.yOffset.empty());
    EXPECT_FALSE(bottle.lathe.zOffset.empty());
    EXPECT_NE(bottle.lathe.lean, 0.0f);
    ASSERT_GE(bottle.lathe.crossSections.size(), 3u);
    for (std::size_t i = 1; i < bottle.lathe.crossSections.size(); ++i) {
        EXPECT_LT(bottle.lathe.crossSections[i - 1].position, bottle.lathe.crossSections[i].position);
    }
}

TEST(Assets, FishIsASweepWithAnAutomaticCentralCurve) {
    const Document doc = load(kAssets / "fish.sketchform");
    ASSERT_EQ(doc.size(), 1u);
    const Component& fish = doc.components().front();
    EXPECT_EQ(fish.kind, ComponentKind::Sweep);
    EXPECT_TRUE(fish.sweep.bounding.closed);
    EXPECT_TRUE(fish.sweep.central.empty());
}

TEST(Assets, DefaultSceneMixesLathesAndASweepWithAParentLink) {
    const Document doc = load(kAssets / "default.sketchform");
    const auto& all = doc.components();
    const auto count = [&all](auto predicate) { return std::count_if(all.begin(), all.end(), predicate); };
    EXPECT_GE(count([](const Component& c) { return c.kind == ComponentKind::Lathe; }), 2);
    EXPECT_GE(count([](const Component& c) { return c.kind == ComponentKind::Sweep; }), 1);
    EXPECT_GE(count([](const Component& c) { return c.parent != kNoComponent; }), 1);
    EXPECT_GE(count([](const Component& c) { return c.transform != Transform{}; }), 2);
    EXPECT_GE(count([&all](const Component& c) { return c.colour != all.front().colour; }), 1);
}

TEST(Assets, AreExactlyWhatMakeAssetsWrites) {
    // Catches a hand edit of a committed file, or make_assets.cpp changed without re-running it.
    const test::ScratchDir scratch;
    const test::ProcessResult made = test::runProcess(SKETCHFORM_MAKE_ASSETS_EXE, {scratch.path().string()});
    ASSERT_EQ(made.exitCode, 0) << made.err;
    for (const char* name : kRequired) {
        SCOPED_TRACE(name);
        EXPECT_FALSE(fs::exists(scratch.path() / (std::string(name) + ".bak")));
        const Document fresh = load(scratch.path() / name);
        const Document committed = load(kAssets / name);
        ASSERT_EQ(fresh.size(), committed.size());
        for (std::size_t i = 0; i < fresh.size(); ++i) {
            Component a = fresh.components()[i];
            Component b = committed.components()[i];
            a.revision = b.revision = 0;  // edit counters, not content
            EXPECT_TRUE(a == b) << "component " << a.name
                                << " differs: re-run sketchform_make_assets (assets/README.md)";
        }
        // Reference images: the same placements, the pictures at the same place beside each project.
        for (std::size_t v = 0; v < kReferenceViewCount; ++v) {
            ReferenceImage a = fresh.references().views[v];
            ReferenceImage b = committed.references().views[v];
            EXPECT_EQ(a.empty(), b.empty());
            if (a.empty() || b.empty()) continue;
            EXPECT_EQ(a.path.lexically_relative(scratch.path()), b.path.lexically_relative(kAssets));
            EXPECT_TRUE(fs::exists(b.path)) << b.path << " is not committed";
            EXPECT_EQ(test::readText(a.path), test::readText(b.path))
                << b.path << " differs: re-run sketchform_make_assets (assets/README.md)";
            a.path = b.path = fs::path();
            EXPECT_TRUE(a == b) << "the reference image's placement differs";
        }
    }
}

TEST(Assets, TheTracedVaseTracesItsDrawingTurnedAQuarterOntoTheAxis) {
    const Document doc = load(kAssets / "traced_vase.sketchform");
    const ReferenceImage& image = doc.references()[ReferenceView::Lathe];
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(image.path, kAssets / "references" / "traced_vase.png");
    EXPECT_FLOAT_EQ(image.rotation, -90.0f);
    EXPECT_FLOAT_EQ(image.centre.y, 0.0f) << "the drawing's axis on the canvas's axis of revolution";
    ASSERT_EQ(doc.size(), 1u);
    EXPECT_EQ(doc.components().front().track.keys.size(), 3u) << "keyed, so its onion skins show";
}

}  // namespace
}  // namespace sf
