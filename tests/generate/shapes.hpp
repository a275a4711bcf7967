// Curves for generator tests: smooth shapes made from a seed, so property checks run over many
// different inputs and a failure names the seed that made it.
#pragma once

#include <sketchform/geometry/polyline.hpp>

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <random>

namespace sf::test {

// A lathe profile from x = 0 to x = length with a wavy positive radius.
inline Polyline wavyProfile(std::uint32_t seed, std::size_t points = 80, float length = 4.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> amp(0.05f, 0.4f), freq(0.5f, 3.0f), phase(0.0f, 6.28f);
    const float a1 = amp(rng), f1 = freq(rng), p1 = phase(rng), a2 = amp(rng), f2 = freq(rng),
                p2 = phase(rng);
    Polyline line;
    for (std::size_t i = 0; i < points; ++i) {
        const float x = length * static_cast<float>(i) / static_cast<float>(points - 1);
        line.points.emplace_back(x, 1.0f + a1 * std::sin(f1 * x + p1) + a2 * std::sin(f2 * x + p2));
    }
    return line;
}

// A gentle offset function over x = 0..length: slope and curvature small enough that rings of radius
// up to 1.5 never cut through their neighbours, so property checks see valid surfaces.
inline Polyline gentleOffset(std::uint32_t seed, float length = 4.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> amp(0.05f, 0.3f), freq(0.2f, 0.9f), phase(0.0f, 6.28f);
    const float a = amp(rng), f = freq(rng), p = phase(rng);
    Polyline line;
    for (int i = 0; i <= 50; ++i) {
        const float x = length * static_cast<float>(i) / 50.0f;
        line.points.emplace_back(x, a * std::sin(f * x + p));
    }
    return line;
}

// A closed, star-shaped blob around `centre` (radius varies with angle), counter-clockwise unless
// `clockwise`.
inline Polyline blob(std::uint32_t seed, glm::vec2 centre = glm::vec2(0.0f), float radius = 1.0f,
                     std::size_t points = 64, glm::vec2 stretch = glm::vec2(1.0f), bool clockwise = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> amp(0.0f, 0.25f), phase(0.0f, 6.28f);
    const float a2 = amp(rng), p2 = phase(rng), a3 = amp(rng), p3 = phase(rng);
    Polyline line;
    line.closed = true;
    for (std::size_t i = 0; i < points; ++i) {
        float t = 2.0f * glm::pi<float>() * static_cast<float>(i) / static_cast<float>(points);
        if (clockwise) t = -t;
        const float r = radius * (1.0f + a2 * std::sin(2.0f * t + p2) + a3 * std::sin(3.0f * t + p3));
        line.points.push_back(centre + stretch * glm::vec2(std::cos(t), std::sin(t)) * r);
    }
    return line;
}

// A closed star with `arms` lobes (not convex).
inline Polyline star(int arms, float inner = 0.6f, std::size_t points = 120) {
    Polyline line;
    line.closed = true;
    for (std::size_t i = 0; i < points; ++i) {
        const float t = 2.0f * glm::pi<float>() * static_cast<float>(i) / static_cast<float>(points);
        const float r = inner + (1.0f - inner) * 0.5f * (1.0f + std::cos(static_cast<float>(arms) * t));
        line.points.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    return line;
}

// A fish-like side-view outline: closed, drawn starting at the nose (x = 0), elongated along x.
inline Polyline fishOutline(std::uint32_t seed = 1, std::size_t points = 200) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> thick(0.5f, 1.2f), bend(-0.3f, 0.3f);
    const float h = thick(rng), b = bend(rng);
    Polyline line;
    line.closed = true;
    for (std::size_t i = 0; i < points; ++i) {
        const float t = 2.0f * glm::pi<float>() * static_cast<float>(i) / static_cast<float>(points);
        const float x = 3.0f * (1.0f - std::cos(t));  // 0 at the nose, 6 at the tail
        const float y = h * std::sin(t) * (1.0f - 0.3f * std::cos(t)) + b * std::sin(x * 0.5f);
        line.points.emplace_back(x, y);
    }
    return line;
}

}  // namespace sf::test
