// The canvas's picture layer (issue 17, app/reference.hpp's composeReferenceLayer): what a frame costs
// while the picture or the view changes (a pan, a zoom, a drag of the picture), at the canvas size of a
// 1600 x 900 window (640 x 667), with the traced vase's 480 x 800 drawing at 1x and 2x. A still canvas
// costs only the copy of the layer into the window.
//   ./build/release/tests/bench/reference_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include "app/reference.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>

namespace sf::editor {
namespace {

ReferencePixels drawing() {
    ReferencePixels p;
    p.width = 480;
    p.height = 800;
    p.rgba.resize(480u * 800u * 4u);
    for (std::size_t i = 0; i < p.rgba.size(); ++i)
        p.rgba[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 24);
    return p;
}

void BM_ComposeReferenceLayer(benchmark::State& state) {
    const int scale = static_cast<int>(state.range(0));
    const ReferencePixels picture = drawing();
    CanvasView view;
    view.setViewport({640.0f, 667.0f});
    (void)view.setView({1.5f, 0.0f}, 130.0f);  // the vase framed as the editor frames it
    ReferenceImage image;
    image.path = "/traced_vase.png";
    image.centre = {1.5f, 0.0f};
    image.height = 4.0f;
    image.rotation = -90.0f;
    image.opacity = 0.6f;
    const std::array<float, 3> background{28.0f / 255.0f, 30.0f / 255.0f, 34.0f / 255.0f};
    for (auto _ : state) {
        ReferencePixels layer = composeReferenceLayer(picture, image, view, 640 * scale, 667 * scale,
                                                      static_cast<float>(scale), background);
        benchmark::DoNotOptimize(layer.rgba.data());
    }
    state.SetItemsProcessed(state.iterations() * 640 * 667 * scale * scale);
}
BENCHMARK(BM_ComposeReferenceLayer)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sf::editor

BENCHMARK_MAIN();
