// A reference image to trace (issue 17): a pencil drawing of a vase standing up, made here for the
// project, and the lathe traced over it. The canvas draws a lathe's profile along its axis (canvas x),
// so the picture lies on the canvas turned a quarter clockwise: the vase's base at the left, its axis on
// the canvas's axis of revolution, its left outline on top where the profile runs. The traced profile is
// the very curve the drawing's outline follows. Keyed so its onion skins show: between frames 1 and 12
// the neck draws in and the belly swells, and frame 24 is frame 1 again (looping).
#include "gallery.hpp"
#include "shapes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sf::assets {

namespace {

// The drawn outline: (height along the axis, radius), the vase 3 units tall.
Polyline outline(double neck, double belly) {
    return openSpline({{0.0, 0.50},
                       {0.35, 0.78},
                       {1.0, 0.90 * belly},
                       {1.65, 0.74 * belly},
                       {2.2, 0.42 * neck},
                       {2.6, 0.34 * neck},
                       {2.86, 0.41},
                       {3.0, 0.52}},
                      10);
}

// The profile traced over it: from the axis across the base, then up the outline to the lip.
Polyline profileOf(const Polyline& traced) {
    Polyline profile;
    profile.points.push_back({0.0f, 0.0f});
    profile.points.push_back({0.0f, 0.25f});
    profile.points.insert(profile.points.end(), traced.points.begin(), traced.points.end());
    return profile;
}

// The outline's radius at height v (linear between its samples); -1 outside 0..3.
double radiusAt(const Polyline& line, double v) {
    const auto& p = line.points;
    for (std::size_t i = 1; i < p.size(); ++i) {
        if (v >= p[i - 1].x && v <= p[i].x && p[i].x > p[i - 1].x) {
            const double t = (v - p[i - 1].x) / (p[i].x - p[i - 1].x);
            return p[i - 1].y + t * (p[i].y - p[i - 1].y);
        }
    }
    return -1.0;
}

// A small deterministic hash for the pencil's broken line.
double grain(int x, int y) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return static_cast<double>((h ^ (h >> 16)) & 0xffffu) / 65535.0;
}

}  // namespace

ReferenceImage tracedVaseReference() {
    ReferenceImage image;
    image.path = "references/traced_vase.png";
    // kPictureWidth x kPictureHeight pixels at kPicturePixelsPerUnit: 4 units tall, the base 0.5 above
    // the bottom edge, so its middle is 1.5 up the axis; turned -90 degrees to lie along canvas x.
    image.height = static_cast<float>(kTracedVasePicture.height) / kTracedVasePicture.pixelsPerUnit;
    image.centre = {1.5f, 0.0f};
    image.rotation = -90.0f;
    image.opacity = 0.6f;
    return image;
}

std::vector<std::uint8_t> tracedVasePicture() {
    const int w = kTracedVasePicture.width, h = kTracedVasePicture.height;
    const double scale = kTracedVasePicture.pixelsPerUnit;
    const Polyline line = outline(1.0, 1.0);
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (int py = 0; py < h; ++py) {
        for (int px = 0; px < w; ++px) {
            // Upright: u across from the axis, v up from the vase's base.
            const double u = (px + 0.5 - 0.5 * w) / scale;
            const double v = (h - (py + 0.5)) / scale - 0.5;
            double r = 246.0, g = 241.0, b = 228.0;  // paper
            const double radius = radiusAt(line, v);
            // Distance in pixels to the outline (across), the base line and the lip line.
            double d = 1e9;
            if (radius >= 0.0) {
                d = std::abs(std::abs(u) - radius) * scale;
                if (std::abs(u) < radius) {
                    // A grey wash inside, darker to the right (light from the left).
                    const double shade = 0.5 + 0.5 * (u / radius);
                    const double wash = 0.16 + 0.16 * shade;
                    r += (150.0 - r) * wash, g += (160.0 - g) * wash, b += (178.0 - b) * wash;
                }
            }
            if (std::abs(u) <= 0.50) d = std::min(d, std::abs(v) * scale);
            if (std::abs(u) <= 0.52 && v >= 2.9 && v <= 3.1) d = std::min(d, std::abs(v - 3.0) * scale);
            // Graphite: a soft 3-pixel line, a little broken by the grain.
            const double ink = std::clamp(1.8 - d / 1.3, 0.0, 1.0) * (0.75 + 0.25 * grain(px / 3, py / 3));
            r += (58.0 - r) * ink, g += (58.0 - g) * ink, b += (68.0 - b) * ink;
            // The axis, dashed and faint.
            if (std::abs(u) * scale < 0.8 && (py / 12) % 2 == 0) {
                r -= 40.0, g -= 40.0, b -= 25.0;
            }
            std::uint8_t* out = &rgba[(static_cast<std::size_t>(py) * w + px) * 4];
            out[0] = static_cast<std::uint8_t>(std::clamp(r, 0.0, 255.0));
            out[1] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
            out[2] = static_cast<std::uint8_t>(std::clamp(b, 0.0, 255.0));
            out[3] = 255;
        }
    }
    return rgba;
}

Result<Document> tracedVase() {
    const Polyline drawn = outline(1.0, 1.0);
    Component vase = lathe("Traced vase", profileOf(drawn), 90, 64, {0.36f, 0.52f, 0.70f});
    vase.lathe.capStart = false;
    vase.transform = place({0.0f, 0.0f, 0.0f}, kStandUp);  // standing, as drawn (the canvas shows it lying)
    Component breathing = vase;
    breathing.lathe.profile = profileOf(outline(0.8, 1.08));
    Easing sine;
    sine.kind = EasingKind::Sine;
    vase.track.keys = {keyOf(vase, 1.0f, sine), keyOf(breathing, 12.0f, sine), keyOf(vase, 24.0f)};

    Builder b;
    b.add(std::move(vase));
    Timeline timeline;
    timeline.startFrame = 1;
    timeline.endFrame = 24;
    timeline.loop = true;
    Result<Document> doc = b.finish(timeline);
    if (!doc) return doc;
    References references;
    references[ReferenceView::Lathe] = tracedVaseReference();
    doc->setReferences(references);
    return doc;
}

}  // namespace sf::assets
