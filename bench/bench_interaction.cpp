// The interaction pass as the case grows, free of the noise of whole runs on a shared machine:
// pass/RUN is one interaction pass (the solver's load() and compute()) over the particles of a
// run directory sorted as a step sorts them; fluid/RUN the loop alone (load() done before)
// over the fluid targets. Several run directories are measured in one process, so with
// --benchmark_enable_random_interleaving=true and repetitions a slow spell of the machine falls
// on every size alike: compare medians. Counters: ns per particle and per pair within the
// support (pairs counted by the loop), pairs per particle.
// Usage: bench_interaction RUNDIR [RUNDIR ...] [--threads N] [Google Benchmark flags]

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "case/case_reader.hpp"
#include "io/particle_file.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/physics/hot_particles.hpp"
#include "solver/physics/interactor.hpp"
#include "solver/state/particle_state.hpp"

using namespace sph;
using namespace sph::solver;

namespace {

/// A run directory's particles sorted by a cell list as a step sorts them, the loop's arena,
/// the interactor and the derivatives; made once per run directory.
struct Pass {
  ParticleState s;
  CellList cells;
  ScratchArena arena;
  std::unique_ptr<Interactor> interactor;
  Derivatives out;
};

Pass& pass(const std::string& rundir) {
  static std::map<std::string, std::unique_ptr<Pass>> made;
  auto& p = made[rundir];
  if (p) return *p;
  const std::filesystem::path dir(rundir);
  const CaseDef c = read_case_file((dir / "case.xml").string());
  FluidExtent extent{true, 0, 0};
  const ResolvedConstants k = resolve_constants(c, extent);
  p = std::make_unique<Pass>();
  p->s = state_from_arrays(read_particle_file((dir / "initial.h5").string()));
  p->cells.build(interaction_grid(c, k), p->s.pos, p->s.id);
  p->s.permute(p->cells.order());
  p->interactor = make_interactor(c, k);
  p->interactor->share_scratch(p->arena);
  p->arena.reserve(HotParticles::scratch_bytes(p->s.size(), false));
  p->out.begin_pass(p->s.owned);
  return *p;
}

void per_pair(benchmark::State& state, const InteractionCount& count) {
  state.counters["ns/pair"] =
      benchmark::Counter(static_cast<double>(count.pairs) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void whole_pass(benchmark::State& state, const std::string& rundir) {
  Pass& p = pass(rundir);
  InteractionCount count;
  for (auto _ : state) {
    p.interactor->compute(p.s, p.cells, p.out, &count);
    p.interactor->release();
  }
  const double passes = static_cast<double>(state.iterations());
  const double n = static_cast<double>(p.s.size());
  state.counters["particles"] = n;
  state.counters["pairs/particle"] = static_cast<double>(count.pairs) / (passes * n);
  state.counters["ns/particle"] = benchmark::Counter(
      passes * n * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  per_pair(state, count);
}

/// A fluid target's pairs run the whole body (continuity, diffusion, pressure, viscosity), a
/// boundary target's only continuity: the cost per pair of the fluid alone does not depend
/// on the mix of the two, which changes with dp.
void fluid_targets(benchmark::State& state, const std::string& rundir) {
  Pass& p = pass(rundir);
  std::vector<std::uint32_t> targets;
  for (std::uint32_t k = 0; k < p.s.size(); ++k)
    if (p.s.type[k] == static_cast<std::uint8_t>(ParticleType::kFluid)) targets.push_back(k);
  InteractionCount count;
  p.out.begin_pass(p.s.owned);
  p.interactor->load(p.s, p.cells, {});
  for (auto _ : state) p.interactor->compute(p.cells, PassRows{{}, targets}, p.out, &count);
  p.interactor->release();
  state.counters["targets"] = static_cast<double>(targets.size());
  state.counters["pairs/target"] =
      static_cast<double>(count.pairs) /
      (static_cast<double>(state.iterations()) * static_cast<double>(targets.size()));
  per_pair(state, count);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> rundirs;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      omp_set_num_threads(std::atoi(argv[++i]));
    } else if (argv[i][0] == '-') {
      rest.push_back(argv[i]);
    } else {
      rundirs.emplace_back(argv[i]);
    }
  }
  if (rundirs.empty()) {
    std::fprintf(stderr,
                 "usage: bench_interaction RUNDIR [RUNDIR ...] [--threads N] [benchmark flags]\n");
    return 2;
  }
  for (const std::string& dir : rundirs) {
    benchmark::RegisterBenchmark(("pass/" + dir).c_str(), whole_pass, dir)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(2.0);
    benchmark::RegisterBenchmark(("fluid/" + dir).c_str(), fluid_targets, dir)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(2.0);
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
