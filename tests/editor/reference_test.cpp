// Reference images without a window (app/reference.hpp): reading pictures, refusing what is not one,
// where a picture lies on the canvas, and moving, scaling and turning it; and the session's undo of them.
#include "app/reference.hpp"
#include "app/canvas_view.hpp"
#include "app/history.hpp"

#include "temp_dir.hpp"

#include <sketchform/io/atomic_file.hpp>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace sf::editor {
namespace {

namespace fs = std::filesystem;

// A w x h picture: red growing to the right, green downwards, opaque.
std::vector<std::uint8_t> gradient(int w, int h) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
            p[0] = static_cast<std::uint8_t>(255 * x / std::max(1, w - 1));
            p[1] = static_cast<std::uint8_t>(255 * y / std::max(1, h - 1));
            p[2] = 40;
            p[3] = 255;
        }
    }
    return rgba;
}

void appendTo(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
}

std::string png(int w, int h) {
    std::string bytes;
    const std::vector<std::uint8_t> rgba = gradient(w, h);
    EXPECT_TRUE(stbi_write_png_to_func(appendTo, &bytes, w, h, 4, rgba.data(), w * 4));
    return bytes;
}

std::string jpeg(int w, int h) {
    std::string bytes;
    const std::vector<std::uint8_t> rgba = gradient(w, h);
    EXPECT_TRUE(stbi_write_jpg_to_func(appendTo, &bytes, w, h, 4, rgba.data(), 90));
    return bytes;
}

std::span<const std::uint8_t> bytesOf(const std::string& s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

void write(const fs::path& path, const std::string& bytes) {
    ASSERT_TRUE(writeFileAtomically(path, bytes).ok());
}

void expectNear(glm::vec2 a, glm::vec2 b, float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
}

TEST(ReferencePixels, APngIsReadAsItsRgbaRows) {
    Result<ReferencePixels> pixels = decodeReferencePixels(bytesOf(png(6, 4)), "p.png");
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    EXPECT_EQ(pixels->width, 6);
    EXPECT_EQ(pixels->height, 4);
    EXPECT_EQ(pixels->sourceWidth, 6);
    EXPECT_EQ(pixels->rgba, gradient(6, 4));
    EXPECT_FLOAT_EQ(pixels->aspect(), 1.5f);
}

TEST(ReferencePixels, AJpegIsReadToo) {
    Result<ReferencePixels> pixels = decodeReferencePixels(bytesOf(jpeg(64, 32)), "p.jpg");
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    EXPECT_EQ(pixels->width, 64);
    EXPECT_EQ(pixels->height, 32);
    // Lossy, but the gradient's ends are where they were: dark red at the left, bright at the right.
    const auto red = [&](int x, int y) { return pixels->rgba[(static_cast<std::size_t>(y) * 64 + x) * 4]; };
    EXPECT_LT(red(1, 16), 40);
    EXPECT_GT(red(62, 16), 215);
}

TEST(ReferencePixels, ALargePictureIsKeptDownscaledToTheDisplaySide) {
    Result<ReferencePixels> pixels = decodeReferencePixels(bytesOf(png(400, 100)), "wide.png", 100);
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    EXPECT_EQ(pixels->width, 100);
    EXPECT_EQ(pixels->height, 25);
    EXPECT_EQ(pixels->sourceWidth, 400);
    EXPECT_EQ(pixels->sourceHeight, 100);
    EXPECT_EQ(pixels->rgba.size(), 100u * 25u * 4u);
    // The gradient survives the filter: left dark, right bright.
    EXPECT_LT(pixels->rgba[(12 * 100 + 0) * 4], 10);
    EXPECT_GT(pixels->rgba[(12 * 100 + 99) * 4], 245);
}

TEST(ReferencePixels, WhatIsNotAPictureIsRefusedWithASentence) {
    const std::string text = "this is a project file, not a picture";
    Result<ReferencePixels> notPicture = decodeReferencePixels(bytesOf(text), "notes.png");
    ASSERT_FALSE(notPicture.ok());
    EXPECT_EQ(
        notPicture.error().message.rfind("notes.png is not a picture Sketchform can read (PNG or JPEG)", 0),
        0u)
        << notPicture.error().message;
    Result<ReferencePixels> empty = decodeReferencePixels({}, "empty.png");
    ASSERT_FALSE(empty.ok());
    EXPECT_EQ(empty.error().message, "empty.png is empty, not a picture");
    // A PNG cut short after its header: the header reads, the pixels do not.
    const std::string whole = png(32, 32);
    Result<ReferencePixels> cut = decodeReferencePixels(bytesOf(whole.substr(0, 60)), "cut.png");
    ASSERT_FALSE(cut.ok());
    EXPECT_NE(cut.error().message.find("cut.png"), std::string::npos) << cut.error().message;
}

TEST(ReferencePixels, AHugePictureIsRefusedFromItsHeaderBeforeDecoding) {
    // A real PNG header claiming 9000 x 20 pixels, with no pixel data at all: refused for its size
    // (stb_image would fail on the missing data, so the size message proves the header was read first).
    std::string bytes = png(20, 20);
    // IHDR's width is the 4 bytes at offset 16 (big-endian); 9000 = 0x2328. Its CRC is not checked by
    // stb_image's header pass.
    bytes[16] = 0, bytes[17] = 0, bytes[18] = 0x23, bytes[19] = 0x28;
    bytes.resize(33);
    Result<ReferencePixels> huge = decodeReferencePixels(bytesOf(bytes), "huge.png");
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(huge.error().message,
              "huge.png is 9000 x 20 pixels; a reference image may be at most 8192 pixels on each side");
}

TEST(ReferencePixels, FilesAreReadAndAMissingOneSaysSo) {
    test::TempDir dir("reference");
    write(dir.path() / "a.png", png(8, 8));
    Result<ReferencePixels> read = loadReferencePixels(dir.path() / "a.png");
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->width, 8);
    Result<ReferenceSize> size = referenceSize(dir.path() / "a.png");
    ASSERT_TRUE(size.ok());
    EXPECT_EQ(size->width, 8);
    Result<ReferencePixels> missing = loadReferencePixels(dir.path() / "gone.png");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("gone.png"), std::string::npos) << missing.error().message;
    EXPECT_FALSE(referenceSize(dir.path() / "gone.png").ok());
    write(dir.path() / "text.png", "hello");
    Result<ReferenceSize> text = referenceSize(dir.path() / "text.png");
    ASSERT_FALSE(text.ok());
    EXPECT_NE(text.error().message.find("is not a picture"), std::string::npos);
}

TEST(ReferencePlacement, CornersFollowCentreHeightAspectAndRotation) {
    ReferenceImage image;
    image.centre = {1.0f, 2.0f};
    image.height = 2.0f;
    const auto upright = referenceCorners(image, 1.5f);
    expectNear(upright[0], {-0.5f, 3.0f});  // top left
    expectNear(upright[1], {2.5f, 3.0f});
    expectNear(upright[2], {2.5f, 1.0f});
    expectNear(upright[3], {-0.5f, 1.0f});
    // A quarter turn clockwise: the picture's top now points along +x.
    image.rotation = -90.0f;
    const auto turned = referenceCorners(image, 1.5f);
    expectNear(turned[0], {2.0f, 3.5f});
    expectNear(turned[1], {2.0f, 0.5f});
    expectNear(turned[2], {0.0f, 0.5f});
    expectNear(turned[3], {0.0f, 3.5f});
    EXPECT_TRUE(referenceContains(image, 1.5f, {1.9f, 3.4f}));
    EXPECT_FALSE(referenceContains(image, 1.5f, {2.1f, 2.0f}));  // inside the upright box only
    EXPECT_FALSE(referenceContains(image, 1.5f, {std::nanf(""), 2.0f}));
    const Polyline outline = referenceOutline(image, 1.5f);
    EXPECT_TRUE(outline.closed);
    ASSERT_EQ(outline.points.size(), 4u);
    // A bad aspect ratio counts as square rather than collapsing the picture.
    expectNear(referenceCorners(ReferenceImage{}, 0.0f)[1], {1.0f, 1.0f});
}

TEST(ReferencePlacement, ANewPictureFillsMostOfTheCanvasHeightAtItsCentre) {
    const ReferenceImage image = placedReference("/p/a.png", {3.0f, -1.0f}, 10.0f);
    EXPECT_EQ(image.path, fs::path("/p/a.png"));
    expectNear(image.centre, {3.0f, -1.0f});
    EXPECT_FLOAT_EQ(image.height, 8.0f);
    EXPECT_FLOAT_EQ(image.opacity, kNewReferenceOpacity);
    EXPECT_FLOAT_EQ(image.rotation, 0.0f);
    EXPECT_TRUE(image.visible);
    EXPECT_TRUE(validateReference(image).ok());
    const ReferenceImage odd = placedReference("a.png", {std::nanf(""), 1e9f}, -1.0f);
    EXPECT_TRUE(validateReference(odd).ok()) << "bad input still places a valid picture";
    EXPECT_FLOAT_EQ(odd.height, ReferenceImage{}.height);
}

TEST(ReferencePlacement, MovingScalingAndTurningStayWithinTheLimits) {
    ReferenceImage image;
    image.centre = {1.0f, 1.0f};
    image.height = 2.0f;
    expectNear(movedReference(image, {0.5f, -2.0f}).centre, {1.5f, -1.0f});
    EXPECT_FLOAT_EQ(movedReference(image, {1e9f, 0.0f}).centre.x, kMaxReferenceExtent);
    EXPECT_EQ(movedReference(image, {std::nanf(""), 0.0f}), image);

    // Scaling about a point keeps that point where it is on the picture.
    const glm::vec2 about{2.0f, 0.0f};
    const ReferenceImage scaled = scaledReference(image, about, 2.0f);
    EXPECT_FLOAT_EQ(scaled.height, 4.0f);
    expectNear(scaled.centre, {0.0f, 2.0f});
    const ReferenceImage tiny = scaledReference(image, about, 1e-9f);
    EXPECT_FLOAT_EQ(tiny.height, kMinReferenceHeight);
    EXPECT_TRUE(validateReference(tiny).ok());
    EXPECT_EQ(scaledReference(image, about, 0.0f), image);
    EXPECT_EQ(scaledReference(image, about, std::numeric_limits<float>::infinity()), image);

    // Turning about a point moves the centre round it; the angle wraps into -180..180.
    const ReferenceImage turned = rotatedReference(image, {0.0f, 0.0f}, 90.0f);
    expectNear(turned.centre, {-1.0f, 1.0f});
    EXPECT_FLOAT_EQ(turned.rotation, 90.0f);
    ReferenceImage spun = image;
    for (int i = 0; i < 100; ++i) spun = rotatedReference(spun, spun.centre, 45.0f);
    EXPECT_LE(std::abs(spun.rotation), 180.0f);
    EXPECT_TRUE(validateReference(spun).ok());
    EXPECT_EQ(rotatedReference(image, {0.0f, 0.0f}, std::nanf("")), image);
}

TEST(ReferencePlacement, TheViewFollowsTheShownComponentsKind) {
    Component sweep;
    sweep.kind = ComponentKind::Sweep;
    Component lathe;
    EXPECT_EQ(referenceViewFor(&sweep), ReferenceView::Sweep);
    EXPECT_EQ(referenceViewFor(&lathe), ReferenceView::Lathe);
    EXPECT_EQ(referenceViewFor(nullptr), ReferenceView::Lathe) << "a stroke on an empty canvas makes a lathe";
}

TEST(ReferencePlacement, DescribedForInfoRelativeToTheProject) {
    ReferenceImage image;
    image.path = "/work/proj/refs/vase.png";
    image.centre = {1.5f, 0.0f};
    image.height = 4.0f;
    image.rotation = -90.0f;
    image.opacity = 0.6f;
    const ReferenceSize size{480, 800};
    EXPECT_EQ(
        describeReference(ReferenceView::Lathe, image, "/work/proj", &size),
        "lathe view: refs/vase.png (480 x 800), centre (1.5, 0), height 4, rotation -90, opacity 0.6, shown");
    image.visible = false;
    EXPECT_EQ(
        describeReference(ReferenceView::Sweep, image, {}, nullptr, "no such file"),
        "sweep view: /work/proj/refs/vase.png (cannot be read: no such file), centre (1.5, 0), height 4, "
        "rotation -90, opacity 0.6, hidden");
}

TEST(ReferenceSession, SettingOneIsAnUndoStepAndInvalidOnesAreRefused) {
    EditorSession session;
    References references;
    references[ReferenceView::Lathe] = placedReference("/p/a.png", {0.0f, 0.0f}, 5.0f);
    ASSERT_TRUE(session.setReferences(references, "Set reference image").ok());
    EXPECT_EQ(session.document().references(), references);
    EXPECT_TRUE(session.dirty());
    EXPECT_EQ(session.undoLabel(), "Set reference image");

    // A drag coalesces into one step.
    ASSERT_TRUE(session.begin("Move reference image").ok());
    for (int i = 0; i < 5; ++i) {
        references[ReferenceView::Lathe] = movedReference(references[ReferenceView::Lathe], {0.1f, 0.0f});
        ASSERT_TRUE(session.setReferences(references).ok());
    }
    EXPECT_TRUE(session.commit());
    EXPECT_EQ(session.undoSteps(), 2u);

    References bad = references;
    bad[ReferenceView::Sweep].path = "/p/b.png";
    bad[ReferenceView::Sweep].height = -1.0f;
    const Result<void> refused = session.setReferences(bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().message,
              "sweep view: the reference image's height must be 0.0001 to 100000 units");
    EXPECT_EQ(session.document().references(), references) << "a refused edit changes nothing";

    ASSERT_TRUE(session.undo());
    EXPECT_NEAR(session.document().references()[ReferenceView::Lathe].centre.x, 0.0f, 1e-6f);
    ASSERT_TRUE(session.undo());
    EXPECT_TRUE(session.document().references().empty());
    EXPECT_FALSE(session.dirty());
    ASSERT_TRUE(session.redo());
    EXPECT_FALSE(session.document().references().empty());
}

TEST(ReferenceSession, UndoingADeleteKeepsThePictures) {
    // Undoing a delete rebuilds the Document (app/history.hpp): the pictures must come back with it.
    EditorSession session;
    Component lathe;
    lathe.name = "Pot";
    lathe.lathe.profile.points = {{0.0f, 0.5f}, {1.0f, 1.0f}, {2.0f, 0.5f}};
    Result<ComponentId> id = session.addComponent(lathe);
    ASSERT_TRUE(id.ok()) << id.error().message;
    References references;
    references[ReferenceView::Lathe] = placedReference("/p/a.png", {0.0f, 0.0f}, 5.0f);
    ASSERT_TRUE(session.setReferences(references).ok());
    ASSERT_TRUE(session.removeComponent(*id).ok());
    ASSERT_TRUE(session.undo());
    ASSERT_NE(session.document().find(*id), nullptr);
    EXPECT_EQ(session.document().references(), references);
}

}  // namespace
}  // namespace sf::editor

namespace sf::editor {
namespace {

// The canvas's picture layer (composeReferenceLayer), checked against sRGB's own formulas.
double toLinear(int srgb) {
    const double c = srgb / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
int toSrgb(double linear) {
    const double c = linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(c * 255.0));
}

// A picture whose left half is one colour and right half another, opaque.
ReferencePixels halves(int w, int h, std::array<std::uint8_t, 3> left, std::array<std::uint8_t, 3> right) {
    ReferencePixels p;
    p.width = w;
    p.height = h;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const auto& c = x < w / 2 ? left : right;
            p.rgba.insert(p.rgba.end(), {c[0], c[1], c[2], 255});
        }
    }
    return p;
}

const std::array<float, 3> kBackground{28.0f / 255.0f, 30.0f / 255.0f, 34.0f / 255.0f};

std::array<int, 3> at(const ReferencePixels& layer, int x, int y) {
    const std::uint8_t* p = &layer.rgba[(static_cast<std::size_t>(y) * layer.width + x) * 4];
    return {p[0], p[1], p[2]};
}

void expectColour(std::array<int, 3> got, std::array<int, 3> want, int tolerance = 1) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << "channel " << c;
}

TEST(ReferenceLayer, IsTheBackgroundWhereThereIsNoPicture) {
    CanvasView view;
    view.setViewport({40.0f, 30.0f});
    const ReferencePixels picture = halves(8, 8, {250, 20, 200}, {250, 20, 200});
    ReferenceImage hidden = placedReference("/p.png", {0.0f, 0.0f}, 1.0f);
    hidden.visible = false;
    const std::array<int, 3> background{toSrgb(kBackground[0]), toSrgb(kBackground[1]),
                                        toSrgb(kBackground[2])};
    for (const ReferenceImage& image : {hidden, ReferenceImage{}}) {
        const ReferencePixels layer = composeReferenceLayer(picture, image, view, 40, 30, 1.0f, kBackground);
        ASSERT_EQ(layer.width, 40);
        ASSERT_EQ(layer.rgba.size(), 40u * 30u * 4u);
        expectColour(at(layer, 0, 0), background);
        expectColour(at(layer, 39, 29), background);
        EXPECT_EQ(layer.rgba[3], 255);
    }
    EXPECT_TRUE(composeReferenceLayer(picture, hidden, view, 0, 30, 1.0f, kBackground).rgba.empty());
    EXPECT_TRUE(composeReferenceLayer(picture, hidden, view, 10, -1, 1.0f, kBackground).rgba.empty());
}

TEST(ReferenceLayer, BlendsThePictureAtItsOpacityInLinearLight) {
    // The view shows canvas -2..2 across 40 pixels (10 a unit); the picture, 2 units tall and square,
    // covers the middle 20 x 20 pixels.
    CanvasView view;
    view.setViewport({40.0f, 40.0f});
    ASSERT_TRUE(view.setView({0.0f, 0.0f}, 10.0f));
    const ReferencePixels picture = halves(16, 16, {250, 20, 200}, {250, 20, 200});
    ReferenceImage image = placedReference("/p.png", {0.0f, 0.0f}, 2.5f);
    image.opacity = 1.0f;
    ASSERT_FLOAT_EQ(image.height, 2.0f);
    ReferencePixels layer = composeReferenceLayer(picture, image, view, 40, 40, 1.0f, kBackground);
    expectColour(at(layer, 20, 20), {250, 20, 200});
    expectColour(at(layer, 12, 12), {250, 20, 200});
    expectColour(at(layer, 5, 20), {toSrgb(kBackground[0]), toSrgb(kBackground[1]), toSrgb(kBackground[2])});

    image.opacity = 0.5f;
    layer = composeReferenceLayer(picture, image, view, 40, 40, 1.0f, kBackground);
    std::array<int, 3> half{};
    const std::array<int, 3> magenta{250, 20, 200};
    for (int c = 0; c < 3; ++c) half[c] = toSrgb(0.5 * toLinear(magenta[c]) + 0.5 * kBackground[c]);
    expectColour(at(layer, 20, 20), half);
}

TEST(ReferenceLayer, FollowsRotationAndThePixelScale) {
    CanvasView view;
    view.setViewport({40.0f, 40.0f});
    ASSERT_TRUE(view.setView({0.0f, 0.0f}, 10.0f));
    const ReferencePixels picture = halves(16, 16, {255, 0, 0}, {0, 0, 255});
    ReferenceImage image = placedReference("/p.png", {0.0f, 0.0f}, 2.5f);
    image.opacity = 1.0f;
    ReferencePixels upright = composeReferenceLayer(picture, image, view, 40, 40, 1.0f, kBackground);
    expectColour(at(upright, 14, 20), {255, 0, 0});  // left half red
    expectColour(at(upright, 26, 20), {0, 0, 255});
    // A quarter turn clockwise: the picture's left now points up (the screen's top).
    image.rotation = -90.0f;
    ReferencePixels turned = composeReferenceLayer(picture, image, view, 40, 40, 1.0f, kBackground);
    expectColour(at(turned, 20, 14), {255, 0, 0});
    expectColour(at(turned, 20, 26), {0, 0, 255});
    // Twice the framebuffer pixels a window pixel: the same picture over twice the pixels.
    ReferencePixels doubled = composeReferenceLayer(picture, image, view, 80, 80, 2.0f, kBackground);
    ASSERT_EQ(doubled.width, 80);
    expectColour(at(doubled, 40, 28), {255, 0, 0});
    expectColour(at(doubled, 40, 52), {0, 0, 255});
    expectColour(at(doubled, 10, 40),
                 {toSrgb(kBackground[0]), toSrgb(kBackground[1]), toSrgb(kBackground[2])});
}

}  // namespace
}  // namespace sf::editor

namespace sf::editor {
namespace {

TEST(ReferencePlacement, HomeFramesThePictureWithTheCurves) {
    // What the canvas's Home does: the picture's outline framed with the curves, every corner on screen.
    CanvasView view;
    view.setViewport({800.0f, 600.0f});
    Polyline profile;
    profile.points = {{0.0f, 0.0f}, {1.0f, 0.5f}, {2.0f, 0.2f}};
    ReferenceImage image;
    image.centre = {6.0f, 3.0f};
    image.height = 4.0f;
    image.rotation = -90.0f;
    const Polyline outline = referenceOutline(image, 0.6f);
    const std::vector<const Polyline*> curves{&profile, &outline};
    ASSERT_TRUE(view.frame(curves));
    for (const Polyline* curve : curves) {
        const std::vector<glm::vec2>* points = &curve->points;
        for (glm::vec2 p : *points) {
            const glm::vec2 s = view.toScreen(p);
            EXPECT_GE(s.x, 0.0f);
            EXPECT_LE(s.x, 800.0f);
            EXPECT_GE(s.y, 0.0f);
            EXPECT_LE(s.y, 600.0f);
        }
    }
    // The picture alone (no curves yet) is framed too.
    CanvasView alone;
    alone.setViewport({800.0f, 600.0f});
    const std::vector<const Polyline*> only{&outline};
    ASSERT_TRUE(alone.frame(only));
    const glm::vec2 centre = alone.toScreen(image.centre);
    EXPECT_NEAR(centre.x, 400.0f, 1.0f);
    EXPECT_NEAR(centre.y, 300.0f, 1.0f);
}

}  // namespace
}  // namespace sf::editor

namespace sf::editor {
namespace {

TEST(ReferenceSession, APathAProjectCouldNotKeepIsRefusedWhenChosen) {
    // Refused at once rather than accepted and then failing every save (project files are UTF-8).
    EditorSession session;
    References latin1;
    latin1[ReferenceView::Lathe] = placedReference("/pictures/caf\xe9.png", {0.0f, 0.0f}, 2.0f);
    const Result<void> refused = session.setReferences(latin1);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().message, "lathe view: the reference image's path is not valid UTF-8");
    References tooLong;
    tooLong[ReferenceView::Sweep] =
        placedReference("/" + std::string(kMaxReferencePathBytes, 'a'), {0.0f, 0.0f}, 2.0f);
    EXPECT_FALSE(session.setReferences(tooLong).ok());
    EXPECT_TRUE(session.document().references().empty());
    References fine;
    fine[ReferenceView::Lathe] = placedReference("/pictures/caf\xc3\xa9.png", {0.0f, 0.0f}, 2.0f);
    EXPECT_TRUE(session.setReferences(fine).ok()) << "UTF-8 names are fine";
    EXPECT_FALSE(validateReference(ReferenceImage{"/p/\xed\xa0\x80.png"}).ok()) << "a surrogate";
    EXPECT_FALSE(validateReference(ReferenceImage{"/p/\xc0\xaf.png"}).ok()) << "an overlong '/'";
    EXPECT_FALSE(validateReference(ReferenceImage{"/p/\xe2\x82"}).ok()) << "cut short";
    EXPECT_TRUE(validateReference(ReferenceImage{"/p/\xf0\x9f\x8e\xa8.png"}).ok()) << "four bytes";
}

}  // namespace
}  // namespace sf::editor
