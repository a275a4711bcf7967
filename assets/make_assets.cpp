// Writes the example projects in assets/ through the public C++ API, so every curve in them comes from
// a formula here instead of hand-edited JSON, and re-running this after a format change remakes them.
//
//   sketchform_make_assets [OUTPUT_DIR]     (default: <source dir>/assets)
//
// Curves are centripetal Catmull-Rom splines through a few control points, or closed-form shapes. The
// centripetal form (Barry and Goldman's pyramid with knots spaced by the square root of the chord) is
// used because uniform Catmull-Rom makes cusps and little loops where control points are unevenly
// spaced, and those would show up as kinks in a lathe's silhouette. Sample lengths are derived from a
// target ring count, so each component has a few thousand vertices whatever the curve's length. The
// helpers are in gallery/shapes.hpp; the projects recreating the paper's Results are in gallery/*.cpp,
// the older single-feature examples and the default scene below.
#include "gallery/gallery.hpp"
#include "gallery/shapes.hpp"

#include <sketchform/generate/sweep.hpp>
#include <sketchform/io/atomic_file.hpp>
#include <sketchform/io/project.hpp>
#include <sketchform/scene/document.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <stb_image_write.h>

namespace sf {
namespace {

using namespace assets;  // the curve toolkit: gallery/shapes.hpp

Result<Document> vase() {
    Component c = lathe("Vase",
                        openSpline({{0.0, 1.1},
                                    {0.5, 1.5},
                                    {1.5, 1.95},
                                    {2.7, 1.85},
                                    {3.7, 1.25},
                                    {4.5, 0.78},
                                    {5.2, 0.74},
                                    {5.8, 0.95},
                                    {6.2, 1.22}},
                                   14),
                        72, 48, {0.16f, 0.42f, 0.58f});
    c.lathe.capStart = true;  // the foot; the mouth stays open
    c.transform.rotateDegrees = kStandUp;
    Document doc;
    if (auto id = doc.add(std::move(c)); !id) return id.error();
    return doc;
}

Result<Document> leanBottle() {
    constexpr double kLength = 8.0;
    Component c = lathe("Lean bottle",
                        openSpline({{0.0, 1.3},
                                    {0.5, 1.5},
                                    {2.0, 1.55},
                                    {3.6, 1.45},
                                    {4.6, 1.15},
                                    {5.4, 0.62},
                                    {6.4, 0.45},
                                    {7.4, 0.45},
                                    {7.75, 0.58},
                                    {kLength, 0.5}},
                                   12),
                        64, 64, {0.30f, 0.62f, 0.38f});
    // The neck bends over in y and wobbles in z; the strokes run a little past both ends of the profile
    // so no ring sits on the flat extension. lean = 1 keeps each ring square to the bent axis.
    c.lathe.yOffset = functionStroke(-0.2, kLength + 0.2, 90, [](double x) {
        const double t = std::clamp(x / kLength, 0.0, 1.0);
        return 1.4 * t * t * t;
    });
    // sin squared: the wobble leaves the foot and reaches the lip with zero slope, so the foot ring
    // stays level and the bottle stands.
    c.lathe.zOffset = functionStroke(-0.2, kLength + 0.2, 90, [](double x) {
        const double s = std::sin(kPi * std::clamp(x / kLength, 0.0, 1.0));
        return 0.5 * s * s;
    });
    c.lathe.lean = 1.0f;
    c.lathe.capStart = true;
    c.lathe.crossSections = {
        {0.1f, circle(96)},
        {0.5f, roundedSquare(128)},
        {0.9f, lobes(160, 5, 0.22)},
    };
    c.transform.rotateDegrees = kStandUp;
    Document doc;
    if (auto id = doc.add(std::move(c)); !id) return id.error();
    return doc;
}

// A side-view fish outline drawn counter-clockwise from the nose: belly to the tail, up the tail's
// trailing edge, back along the top. Starting at the nose puts the fold that makes the automatic
// central curve near the middle of the tail (sweep.hpp).
Polyline fishOutline() {
    return closedSpline({{0.0, 0.0},
                         {0.45, -0.55},
                         {1.3, -0.98},
                         {2.5, -1.1},
                         {3.7, -0.85},
                         {4.7, -0.42},
                         {5.45, -0.24},
                         {6.15, -0.62},
                         {6.85, -1.12},
                         {6.9, 0.0},
                         {6.85, 1.12},
                         {6.15, 0.62},
                         {5.45, 0.24},
                         {4.7, 0.5},
                         {3.6, 1.02},
                         {2.4, 1.24},
                         {1.25, 1.05},
                         {0.45, 0.58}},
                        8);
}

Result<Document> fish() {
    Component c;
    c.name = "Fish";
    c.kind = ComponentKind::Sweep;
    c.sweep.bounding = fishOutline();
    // The central curve stays empty so the generator folds the outline; it is only built here to pick
    // a sample length that gives the ring count wanted.
    Result<Polyline> central = autoCentralCurve(c.sweep.bounding);
    if (!central) return central.error();
    c.sweep.sampleLength = spacingFor(*central, 120);
    c.sweep.pointsPerRing = 40;
    c.sweep.capStart = true;
    c.sweep.capEnd = true;
    c.sweep.crossSections = {{0.5f, ellipse(96, 0.45)}};  // a fish is narrower than it is tall
    c.colour = {0.95f, 0.52f, 0.16f};
    Document doc;
    if (auto id = doc.add(std::move(c)); !id) return id.error();
    return doc;
}

// A mushroom cap's profile along the stem axis: from the gills near the stem out to the rim (moving
// backwards in x, which lathes allow), round the rim and over the dome to a point on the axis.
Polyline capProfile() {
    return openSpline({{0.18, 0.34},
                       {0.02, 0.9},
                       {-0.1, 1.5},
                       {0.0, 1.74},
                       {0.25, 1.8},
                       {0.6, 1.6},
                       {0.95, 1.12},
                       {1.16, 0.56},
                       {1.22, 0.0}},
                      10);
}

Polyline stemProfile() {
    return openSpline({{0.0, 0.5}, {0.3, 0.56}, {0.9, 0.47}, {1.6, 0.4}, {2.2, 0.38}}, 12);
}

Result<Document> defaultScene() {
    Document doc;

    // A low quarter ellipse from the rim (x = 0, radius 4) up to the top, ending on the axis so the
    // mound has no hole.
    Component ground = lathe("Mossy mound",
                             openCurve(64,
                                       [](double t) {
                                           const double phi = t * kPi / 2.0;
                                           return glm::dvec2(0.45 * std::sin(phi), 4.0 * std::cos(phi));
                                       }),
                             40, 64, {0.32f, 0.50f, 0.22f});
    ground.lathe.capStart = true;
    ground.transform.rotateDegrees = kStandUp;
    if (auto id = doc.add(std::move(ground)); !id) return id.error();

    Component stem = lathe("Stem", stemProfile(), 48, 40, {0.93f, 0.88f, 0.76f});
    stem.lathe.capStart = true;
    stem.lathe.capEnd = true;
    stem.transform.translate = {0.3f, 0.3f, 0.0f};
    stem.transform.rotateDegrees = kStandUp;
    Result<ComponentId> stemId = doc.add(std::move(stem));
    if (!stemId) return stemId.error();

    // The cap is the stem's child: in the stem's frame x runs up the stem, so moving it 2 units along x
    // seats it on top, and it follows the stem wherever the stem is moved.
    Component cap = lathe("Cap", capProfile(), 64, 64, {0.80f, 0.13f, 0.10f});
    cap.lathe.capStart = true;
    cap.transform.translate = {2.0f, 0.0f, 0.0f};
    cap.transform.rotateDegrees = {0.0f, 0.0f, -6.0f};
    cap.parent = *stemId;
    if (auto id = doc.add(std::move(cap)); !id) return id.error();

    Component smallStem = lathe("Little stem", stemProfile(), 48, 40, {0.93f, 0.88f, 0.76f});
    smallStem.lathe.capStart = true;
    smallStem.lathe.capEnd = true;
    smallStem.transform.translate = {-1.7f, 0.3f, 1.1f};
    smallStem.transform.rotateDegrees = {0.0f, 0.0f, 102.0f};  // leaning away from the big one
    smallStem.transform.scale = glm::vec3(0.55f);
    Result<ComponentId> smallStemId = doc.add(std::move(smallStem));
    if (!smallStemId) return smallStemId.error();

    Component smallCap = lathe("Little cap", capProfile(), 64, 64, {0.86f, 0.46f, 0.16f});
    smallCap.lathe.capStart = true;
    smallCap.transform.translate = {2.0f, 0.0f, 0.0f};
    smallCap.parent = *smallStemId;
    if (auto id = doc.add(std::move(smallCap)); !id) return id.error();

    Component leaf;
    leaf.name = "Leaf";
    leaf.kind = ComponentKind::Sweep;
    {
        // Drawn from the tip at the origin: lower edge out to the other tip, upper edge back.
        Points outline;
        constexpr int kHalf = 10;
        for (int i = 0; i < kHalf; ++i) {
            const double t = static_cast<double>(i) / kHalf;
            outline.push_back({2.4 * t, -0.55 * std::pow(std::sin(kPi * t), 0.9)});
        }
        for (int i = 0; i < kHalf; ++i) {
            const double t = 1.0 - static_cast<double>(i) / kHalf;
            outline.push_back({2.4 * t, 0.5 * std::pow(std::sin(kPi * t), 0.9)});
        }
        leaf.sweep.bounding = closedSpline(outline, 6);
    }
    Result<Polyline> leafCentral = autoCentralCurve(leaf.sweep.bounding);
    if (!leafCentral) return leafCentral.error();
    leaf.sweep.sampleLength = spacingFor(*leafCentral, 80);
    leaf.sweep.pointsPerRing = 32;
    leaf.sweep.capStart = true;
    leaf.sweep.capEnd = true;
    leaf.sweep.crossSections = {{0.5f, ellipse(64, 0.12)}};
    leaf.colour = {0.62f, 0.80f, 0.20f};  // a fresh leaf, lighter than the moss it lies on
    // Rotating the side view's y onto -z lays the leaf on the ground, its thin depth pointing up.
    // The last few degrees about z dip its far tip to follow the mound's slope.
    leaf.transform.translate = {1.0f, 0.47f, 1.3f};
    leaf.transform.rotateDegrees = {-90.0f, 35.0f, -5.0f};
    leaf.transform.scale = glm::vec3(1.3f);
    if (auto id = doc.add(std::move(leaf)); !id) return id.error();

    return doc;
}

struct Asset {
    const char* file;
    Result<Document> (*make)();
};

}  // namespace
}  // namespace sf

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        std::fprintf(stderr, "usage: sketchform_make_assets [OUTPUT_DIR]   (default: %s/assets)\n",
                     SKETCHFORM_SOURCE_DIR);
        return 2;
    }
    const fs::path dir = argc == 2 ? fs::path(argv[1]) : fs::path(SKETCHFORM_SOURCE_DIR) / "assets";
    std::error_code ec;
    fs::create_directories(dir, ec);

    const sf::Asset assets[] = {
        {"vase.sketchform", sf::vase},
        {"lean_bottle.sketchform", sf::leanBottle},
        {"fish.sketchform", sf::fish},
        {"default.sketchform", sf::defaultScene},
        // The paper's gallery (gallery/*.cpp).
        {"snail.sketchform", sf::assets::snail},
        {"pumpkin.sketchform", sf::assets::pumpkin},
        {"gourd.sketchform", sf::assets::gourd},
        {"pot.sketchform", sf::assets::pot},
        {"leg.sketchform", sf::assets::leg},
        {"biped.sketchform", sf::assets::biped},
        {"crab.sketchform", sf::assets::crab},
        {"porpoise.sketchform", sf::assets::porpoise},
        {"run_cycle.sketchform", sf::assets::runCycle},
        {"drill_and_horn.sketchform", sf::assets::drillAndHorn},
        {"traced_vase.sketchform", sf::assets::tracedVase},
    };
    int code = 0;
    // The traced vase's picture, where its reference image points (relative to the project).
    {
        const fs::path picture = dir / sf::assets::tracedVaseReference().path;
        fs::create_directories(picture.parent_path(), ec);
        const sf::assets::PictureSize size = sf::assets::kTracedVasePicture;
        const std::vector<std::uint8_t> rgba = sf::assets::tracedVasePicture();
        std::string bytes;
        const auto append = [](void* context, void* data, int length) {
            static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                       static_cast<std::size_t>(length));
        };
        if (!stbi_write_png_to_func(append, &bytes, size.width, size.height, 4, rgba.data(),
                                    size.width * 4)) {
            std::fprintf(stderr, "sketchform_make_assets: could not encode %s\n", picture.string().c_str());
            code = 1;
        } else if (sf::Result<void> written = sf::writeFileAtomically(picture, bytes); !written) {
            std::fprintf(stderr, "sketchform_make_assets: %s\n", written.error().message.c_str());
            code = 1;
        } else {
            std::printf("wrote %s (%d x %d)\n", picture.string().c_str(), size.width, size.height);
        }
    }
    for (const sf::Asset& asset : assets) {
        const fs::path path = dir / asset.file;
        sf::Result<sf::Document> doc = asset.make();
        if (!doc) {
            std::fprintf(stderr, "sketchform_make_assets: %s: %s\n", asset.file, doc.error().message.c_str());
            code = 1;
            continue;
        }
        if (sf::Result<void> saved = sf::saveProject(*doc, path); !saved) {
            std::fprintf(stderr, "sketchform_make_assets: %s\n", saved.error().message.c_str());
            code = 1;
            continue;
        }
        // saveProject keeps the previous file as a backup for users; for generated assets the source of
        // truth is this program, and a stray .bak would only end up committed.
        fs::remove(fs::path(path.string() + ".bak"), ec);
        std::printf("wrote %s (%zu component%s)\n", path.string().c_str(), doc->size(),
                    doc->size() == 1 ? "" : "s");
    }
    return code;
}
