// sketchform/eval/synthetic_scene.hpp: generated animated scenes for benchmarks (`sketchform bench
// --synthetic N`, tests/bench), so large scenes can be measured without hand-made files.
//
// Who may include: eval and the modules above it (cli, bench, render benchmarks).
#pragma once

#include <sketchform/scene/document.hpp>

namespace sf {

struct SyntheticSceneInfo {
    int components = 21;      // >= 0
    int profilePoints = 200;  // points of each drawn profile, and rings of each lathe; >= 2
    int pointsPerRing = 64;   // kMinPointsPerRing..kMaxPointsPerRing
    int animated = -1;        // how many components (the first ones) are animated; < 0: all of them
    bool offsets = false;     // give every lathe a drawn y offset and lean (the general shading path)
};

// `components` lathes on a square grid in the xz plane (3 units apart, their axes along x), each with a
// wavy profile made from its index. An animated one has two keys, at the timeline's start frame (1) and
// end frame (48), whose profiles differ, with sine easing and constant topology: every frame strictly
// between the keys regenerates it with exactly profilePoints x pointsPerRing vertices, and so do the
// key frames after any other frame. The default timeline loops. Deterministic: the same info gives the
// same document. Returns an empty document for invalid counts.
[[nodiscard]] Document syntheticScene(const SyntheticSceneInfo& info = {});

}  // namespace sf
