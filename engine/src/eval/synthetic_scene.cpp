// The benchmark scene. Profiles are sums of two sines with parameters drawn from a small integer hash
// of the component's index, so the scene is the same on every machine and compiler (no <random>
// distributions, whose output the standard leaves to the library).
#include <sketchform/anim/keyframes.hpp>
#include <sketchform/eval/synthetic_scene.hpp>
#include <sketchform/generate/params.hpp>

#include <cmath>
#include <cstdint>
#include <string>

namespace sf {
namespace {

// A value in [lo, hi) from (seed, slot): splitmix64's finaliser.
float hashed(std::uint64_t seed, std::uint64_t slot, float lo, float hi) {
    std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + slot * 0xBF58476D1CE4E5B9ull + 1;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const float unit = static_cast<float>(z >> 40) / static_cast<float>(1ull << 24);
    return lo + (hi - lo) * unit;
}

Polyline wavyProfile(std::uint64_t seed, int points) {
    constexpr float kLength = 4.0f;
    const float a1 = hashed(seed, 0, 0.05f, 0.4f), f1 = hashed(seed, 1, 0.5f, 3.0f),
                p1 = hashed(seed, 2, 0.0f, 6.28f), a2 = hashed(seed, 3, 0.05f, 0.4f),
                f2 = hashed(seed, 4, 0.5f, 3.0f), p2 = hashed(seed, 5, 0.0f, 6.28f);
    Polyline line;
    line.points.reserve(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i) {
        const float x = kLength * static_cast<float>(i) / static_cast<float>(points - 1);
        line.points.emplace_back(x, 1.0f + a1 * std::sin(f1 * x + p1) + a2 * std::sin(f2 * x + p2));
    }
    return line;
}

Polyline gentleOffset(std::uint64_t seed) {
    const float a = hashed(seed, 6, 0.05f, 0.3f), f = hashed(seed, 7, 0.2f, 0.9f),
                p = hashed(seed, 8, 0.0f, 6.28f);
    Polyline line;
    for (int i = 0; i <= 50; ++i) {
        const float x = 4.0f * static_cast<float>(i) / 50.0f;
        line.points.emplace_back(x, a * std::sin(f * x + p));
    }
    return line;
}

// The spacing that makes exactly `points` rings: sampleCountForSpacing is round(length / s) + 1.
float spacingFor(const Polyline& profile, int points) {
    return arcLength(profile) / static_cast<float>(points - 1);
}

}  // namespace

Document syntheticScene(const SyntheticSceneInfo& info) {
    Document doc;
    if (info.components < 0 || info.profilePoints < 2 || info.pointsPerRing < kMinPointsPerRing ||
        info.pointsPerRing > kMaxPointsPerRing) {
        return doc;
    }
    const Timeline timeline = doc.timeline();
    const int animated = info.animated < 0 ? info.components : info.animated;
    const int columns =
        std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(info.components)))));
    for (int k = 0; k < info.components; ++k) {
        const auto seed = static_cast<std::uint64_t>(k);
        Component c;
        c.name = "lathe " + std::to_string(k);
        c.lathe.profile = wavyProfile(seed, info.profilePoints);
        c.lathe.sampleLength = spacingFor(c.lathe.profile, info.profilePoints);
        c.lathe.pointsPerRing = info.pointsPerRing;
        c.lathe.capStart = c.lathe.capEnd = true;
        if (info.offsets) {
            c.lathe.yOffset = gentleOffset(seed);
            c.lathe.lean = 0.5f;
        }
        c.transform.translate = {static_cast<float>(k % columns) * 3.0f, 0.0f,
                                 static_cast<float>(k / columns) * 3.0f};
        c.colour = {hashed(seed, 9, 0.3f, 0.9f), hashed(seed, 10, 0.3f, 0.9f), hashed(seed, 11, 0.3f, 0.9f)};
        if (k < animated) {
            Key first{static_cast<float>(timeline.startFrame), inputsOf(c), Easing{EasingKind::Sine, {}}};
            Key second = first;
            second.frame = static_cast<float>(timeline.endFrame);
            second.inputs.lathe.profile = wavyProfile(seed + 1'000'000, info.profilePoints);
            second.inputs.lathe.sampleLength = spacingFor(second.inputs.lathe.profile, info.profilePoints);
            c.track.keys = {first, second};
            c.track.constantTopology = true;
        }
        if (!doc.add(std::move(c))) return Document{};
    }
    return doc;
}

}  // namespace sf
