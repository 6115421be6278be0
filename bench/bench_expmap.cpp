// The wrap projection's geometry (stitch/src/exponential_map.h): the weld, once per scene, and
// the map of one box, as the editor recomputes it on every drag. See BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include "exponential_map.h"
#include "geometry.h"
#include "synthetic.h"
#include "welded_surface.h"

using namespace texstitch;

namespace {

// The cloth (n x n quads over the unit square, one vertex per grid point once welded) and a box
// `side` wide over its middle: side 1.2 holds all of it, so n = 100 gives a region of 10,201
// vertices and n = 316 one of 100,489; side 0.32 on n = 316 holds about 10,000 of them.
struct Cloth {
    internal::Geometry geometry;
    internal::WeldedSurface surface;
    internal::BoxFrame box;
    Cloth(int n, float side) : geometry(internal::flatten_scene(bench::cloth(n, 1024))) {
        surface = internal::weld_surface(geometry.positions.data(), geometry.triangle_count);
        box = internal::make_box_frame(bench::box({0.0f, 0.0f, 0.05f}, {side, side, 0.4f}));
    }
};

void BM_WeldSurface(benchmark::State& state) {
    const Cloth c(static_cast<int>(state.range(0)), 1.2f);
    for (auto _ : state) {
        internal::WeldedSurface s =
            internal::weld_surface(c.geometry.positions.data(), c.geometry.triangle_count);
        benchmark::DoNotOptimize(s.positions.data());
    }
    state.counters["vertices"] = static_cast<double>(c.surface.vertex_count());
}
BENCHMARK(BM_WeldSurface)->Arg(100)->Arg(316)->Unit(benchmark::kMillisecond);

// range(0): n; range(1): the box's side in thousandths.
void BM_WrapMap(benchmark::State& state) {
    const Cloth c(static_cast<int>(state.range(0)), static_cast<float>(state.range(1)) / 1000.0f);
    internal::WrapMap map;
    internal::compute_wrap_map(&map, c.surface, c.box);  // warm: buffers sized
    for (auto _ : state) {
        internal::compute_wrap_map(&map, c.surface, c.box);
        benchmark::DoNotOptimize(map.vertex_xy.data());
    }
    state.counters["vertices"] = static_cast<double>(map.report.vertices_reached);
    state.counters["faces"] = static_cast<double>(map.report.faces_mapped);
}
BENCHMARK(BM_WrapMap)
    ->Args({100, 1200})
    ->Args({316, 1200})
    ->Args({316, 320})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
