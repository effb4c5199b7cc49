// Lattice drawing throughput: nodes classified per second for a box, a sphere and a cylinder.

#include <benchmark/benchmark.h>

#include "gencase/shapes.hpp"

namespace {

using namespace sph;
using namespace sph::gencase;

NodeGrid make_grid(double dp) {
  LatticeDefinition def;
  def.dp = dp;
  def.pointmin = def.pointref = {0, 0, 0};
  def.pointmax = {1, 1, 1};
  return NodeGrid(def, "bench");
}

Pen fluid_pen() {
  Pen p;
  p.kind = PenKind::kFluid;
  p.code = 1;
  return p;
}

void BM_SolidBox(benchmark::State& state) {
  NodeGrid grid = make_grid(1.0 / static_cast<double>(state.range(0)));
  const Pen pen = fluid_pen();
  for (auto _ : state) {
    const DrawResult r = draw_box(grid, pen, {{0, 0, 0}, {1, 1, 1}, true, 0});
    benchmark::DoNotOptimize(r.nodes);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.node_count()));
}

void BM_SolidSphere(benchmark::State& state) {
  NodeGrid grid = make_grid(1.0 / static_cast<double>(state.range(0)));
  const Pen pen = fluid_pen();
  for (auto _ : state) {
    const DrawResult r = draw_sphere(grid, pen, {{0.5, 0.5, 0.5}, 0.5});
    benchmark::DoNotOptimize(r.nodes);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.node_count()));
}

void BM_SolidCylinder(benchmark::State& state) {
  NodeGrid grid = make_grid(1.0 / static_cast<double>(state.range(0)));
  const Pen pen = fluid_pen();
  for (auto _ : state) {
    const DrawResult r =
        draw_cylinder(grid, pen, {{0.5, 0.5, 0}, {0.5, 0.5, 1}, 0.5, false, false});
    benchmark::DoNotOptimize(r.nodes);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.node_count()));
}

BENCHMARK(BM_SolidBox)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidSphere)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolidCylinder)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
