// texstitch benchmarks (Google Benchmark). Decoding and encoding of files are excluded: images are
// made in memory. See BENCHMARKS.md for the machine, the command and the recorded numbers.
#include <benchmark/benchmark.h>

#include <cstring>

#include "naive.h"
#include "synthetic.h"
#include "texstitch/live_preview.h"
#include "texstitch/stitch.h"

using namespace texstitch;

namespace {

// One stitch of a 2048^2 detail into a 4096^2 texture on a 105,800-triangle model, covering
// 2048 x 2048 texels (1:1), occlusion, facing and 16 px padding on. The Stitcher is built once
// per model, as in the editor and in a multi-stitch bake; its one-off cost is measured below.
// The 4096^2 workload: the cloth, a 2048^2 detail, the source texture, and a box over a quarter of
// the sheet (2048 x 2048 texels at 1:1).
struct Workload4096 {
    Scene scene = bench::cloth(230, 4096);
    DetailPyramid detail;
    Image source = bench::random_rgba(4096, 4096, 2);
    StitchLayer layer;
    Workload4096() {
        prepare_detail(bench::random_rgba(2048, 2048, 1), true, &detail);
        layer.detail = &detail;
        layer.box = bench::box({0.0f, 0.0f, 0.1f}, {0.5f, 0.5f, 0.4f});
    }
};

// Times Stitcher::apply of `layer` onto a fresh copy of `source` (the copy is not timed), with
// range(0) threads, after one warm-up apply that builds the per-texture structures.
void time_apply(benchmark::State& state, const Scene& scene, const Image& source,
                const StitchLayer& layer) {
    Stitcher stitcher(scene);
    stitcher.set_threads(static_cast<int>(state.range(0)));
    std::vector<Image> images{source};
    stitcher.apply(images, {layer});  // warm: per-texture structures built
    std::size_t texels = 0;
    for (auto _ : state) {
        state.PauseTiming();
        std::memcpy(images[0].pixels.data(), source.pixels.data(), source.pixels.size());
        state.ResumeTiming();
        const StackReport r = stitcher.apply(images, {layer});
        texels = r.stitches[0].texels_written;
        benchmark::DoNotOptimize(images[0].pixels.data());
    }
    state.counters["texels"] = static_cast<double>(texels);
}

void BM_Stitch_2048Detail_4096Target_106kTris(benchmark::State& state) {
    const Workload4096 w;
    time_apply(state, w.scene, w.source, w.layer);
}
BENCHMARK(BM_Stitch_2048Detail_4096Target_106kTris)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The same stamp as a normal map: a 2048^2 tangent-space detail into a 4096^2 RGB normal map, with
// the per-texel tangent frame, the detail frame rebuilt on the surface and reoriented normal
// mapping. The tangents are generated once, with the Stitcher.
void BM_StitchNormal_2048Detail_4096Target_106kTris(benchmark::State& state) {
    Scene scene = bench::cloth(230, 4096);
    scene.materials[0].channels[static_cast<int>(Channel::Normal)] =
        scene.materials[0].channels[static_cast<int>(Channel::BaseColor)];
    scene.materials[0].channels[static_cast<int>(Channel::BaseColor)].image = -1;
    StitchLayer layer;
    layer.options.target = Channel::Normal;
    layer.box = bench::box({0.0f, 0.0f, 0.1f}, {0.5f, 0.5f, 0.4f});
    // A bumpy detail: random normals within 40 degrees of flat.
    Image detail = bench::random_rgba(2048, 2048, 4);
    for (std::size_t i = 0; i < detail.pixels.size(); i += 4) {
        detail.pixels[i] = static_cast<std::uint8_t>(96 + detail.pixels[i] / 4);
        detail.pixels[i + 1] = static_cast<std::uint8_t>(96 + detail.pixels[i + 1] / 4);
        detail.pixels[i + 2] = 230;
        detail.pixels[i + 3] = 255;
    }
    DetailPyramid pyramid;
    prepare_detail(detail, detail_prepare_for(layer.options), &pyramid);
    layer.detail = &pyramid;
    Image source;  // a flat RGB8 normal map
    source.width = source.height = 4096;
    source.channels = 3;
    source.encoding = Encoding::Linear;
    source.pixels.assign(4096ull * 4096 * 3, 0);
    for (std::size_t i = 0; i < source.pixels.size(); i += 3) {
        source.pixels[i] = 128;
        source.pixels[i + 1] = 128;
        source.pixels[i + 2] = 255;
    }
    time_apply(state, scene, source, layer);
}
BENCHMARK(BM_StitchNormal_2048Detail_4096Target_106kTris)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The one-off per-model cost: flattening the mesh and rasterising the UV coverage of a 4096^2 map.
void BM_PrepareModel_106kTris_4096Coverage(benchmark::State& state) {
    const Scene scene = bench::cloth(230, 4096);
    for (auto _ : state) {
        Stitcher stitcher(scene);
        benchmark::DoNotOptimize(stitcher.coverage(0).data());
    }
}
BENCHMARK(BM_PrepareModel_106kTris_4096Coverage)->Unit(benchmark::kMillisecond)->UseRealTime();

// What a one-stitch bake pays: the Stitcher for the model, its per-texture structures (UV
// coverage, bins, edge adjacency), and the stitch itself, on the same workload as above.
void BM_FirstStitch_2048Detail_4096Target_106kTris(benchmark::State& state) {
    const Workload4096 w;
    const Image& source = w.source;
    const StitchLayer& layer = w.layer;
    std::vector<Image> images{source};
    for (auto _ : state) {
        state.PauseTiming();
        std::memcpy(images[0].pixels.data(), source.pixels.data(), source.pixels.size());
        state.ResumeTiming();
        Stitcher stitcher(w.scene);
        stitcher.set_threads(2);
        benchmark::DoNotOptimize(stitcher.apply(images, {layer}).texels_padded);
    }
}
BENCHMARK(BM_FirstStitch_2048Detail_4096Target_106kTris)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Preparing a 2048^2 detail (decode to linear, premultiply, mip pyramid): once per detail image.
void BM_PrepareDetail_2048(benchmark::State& state) {
    const Image d = bench::random_rgba(2048, 2048, 1);
    for (auto _ : state) {
        DetailPyramid p;
        prepare_detail(d, true, &p);
        benchmark::DoNotOptimize(p.levels.data());
    }
}
BENCHMARK(BM_PrepareDetail_2048)->Unit(benchmark::kMillisecond)->UseRealTime();

// The editor's live preview: a 2048^2 target, a stitch of a 1024^2 detail covering 512 x 512
// texels, moved by a few texels every iteration. Only the texels the old and new placement touch
// (plus padding) are restored and re-stitched.
void BM_Restitch_AfterMove_2048Target(benchmark::State& state) {
    const Scene scene = bench::cloth(230, 2048);
    Stitcher stitcher(scene);
    stitcher.set_threads(static_cast<int>(state.range(0)));
    DetailPyramid detail;
    prepare_detail(bench::random_rgba(1024, 1024, 3), true, &detail);
    LivePreview preview(stitcher, {bench::random_rgba(2048, 2048, 4)});
    std::vector<StitchLayer> stack(1);
    stack[0].detail = &detail;
    stack[0].box = bench::box({0.0f, 0.0f, 0.1f}, {0.25f, 0.25f, 0.4f});
    preview.update(stack);
    int step = 0;
    for (auto _ : state) {
        stack[0].box.center.x = 0.002f * static_cast<float>(step++ % 20);  // 4 texels a step
        const StackReport& r = preview.update(stack);
        benchmark::DoNotOptimize(&r);
    }
}
BENCHMARK(BM_Restitch_AfterMove_2048Target)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The paper's loop (every texel against every selected face) and texstitch on the same, smaller
// workload: 512^2 target, 512^2 detail, the 106k-triangle cloth, a box over a quarter of it.
// (At 4096^2 the naive loop would need hours.)
void BM_Naive_512Target_106kTris(benchmark::State& state) {
    const Scene scene = bench::cloth(230, 512);
    const Image detail = bench::random_rgba(512, 512, 5);
    const Image source = bench::random_rgba(512, 512, 6);
    for (auto _ : state) {
        Image target = source;
        benchmark::DoNotOptimize(bench::naive_stitch(
            target, 0, scene, detail, bench::box({0.0f, 0.0f, 0.1f}, {0.5f, 0.5f, 0.4f}),
            Channel::BaseColor));
    }
}
BENCHMARK(BM_Naive_512Target_106kTris)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_Texstitch_512Target_106kTris(benchmark::State& state) {
    const Scene scene = bench::cloth(230, 512);
    Stitcher stitcher(scene);
    stitcher.set_threads(1);
    DetailPyramid detail;
    prepare_detail(bench::random_rgba(512, 512, 5), true, &detail);
    const Image source = bench::random_rgba(512, 512, 6);
    StitchLayer layer;
    layer.detail = &detail;
    layer.box = bench::box({0.0f, 0.0f, 0.1f}, {0.5f, 0.5f, 0.4f});
    for (auto _ : state) {
        std::vector<Image> images{source};
        benchmark::DoNotOptimize(stitcher.apply(images, {layer}).texels_padded);
    }
}
BENCHMARK(BM_Texstitch_512Target_106kTris)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
