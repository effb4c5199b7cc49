// solver: runs a case's run directory (made by gencase) to TimeMax, on one process or on the
// ranks of `mpirun -np N solver RUNDIR` (OpenMP threads inside each rank).

#if __has_include(<malloc.h>)
#include <malloc.h>  // mallopt (glibc)
#endif

#include <CLI/CLI.hpp>
#include <cstdio>

#include "core/error.hpp"
#include "core/version.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/run/simulation.hpp"

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Arrays of a megabyte or more come from mmap and go back to the system when freed, so what
  // the load and the output free does not stay resident as heap slack (about 25 bytes per
  // particle otherwise). The step itself allocates nothing that large: its scratch lives in
  // one arena held from step to step (ScratchArena), so no step pays for fresh pages.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
  CLI::App app{
      "solver: weakly compressible SPH (DualSPHysics formulation) on the run directory made by "
      "gencase; writes parts/part_NNNN.h5, parts.xdmf, run.log, run.json and checkpoint.h5. "
      "Under mpirun each rank runs one subdomain (Zoltan HSFC); the results are the same for any "
      "number of ranks and threads."};
  sph::solver::RunOptions o;
  double tmax = -1, tout = -1;
  app.add_option("RUNDIR", o.rundir, "run directory (case.xml + initial.h5)")->required();
  app.add_option("--tmax", tmax, "simulated time to reach, s (default: TimeMax of the case)");
  app.add_option("--tout", tout, "time between part files, s (default: TimeOut of the case)");
  app.add_option("--threads", o.threads, "OpenMP threads per rank; 0 = all cores")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--steps", o.max_steps, "stop after this many steps (benchmarks)")
      ->check(CLI::PositiveNumber);
  app.add_option("--balance-tolerance", o.balance_tolerance,
                 "repartition when max/mean particles per rank passes this (default 1.2)")
      ->check(CLI::Range(1.0, 100.0));
  app.add_option("--balance-interval", o.balance_interval,
                 "at least this many steps between repartitions (default 10)")
      ->check(CLI::PositiveNumber);
  std::string weight = "particles";
  app.add_option("--balance-weight", weight,
                 "what the partition balances: particles (count per block) or cost (the last "
                 "pass's work per block, measured: neighbours within the support plus an eighth "
                 "of the candidates examined)")
      ->check(CLI::IsMember({"particles", "cost"}));
  app.add_option("--floating-dt", o.floating_dt,
                 "also a row of each floating body's floating/mkMK.csv every this many seconds "
                 "of simulated time (default: at the outputs only)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--restart", o.restart, "continue from RUNDIR/checkpoint.h5 (any number of ranks)");
  app.add_flag("-q,--quiet", o.quiet, "no progress line and no log echo");
  app.set_version_flag("--version", std::string("solver (Breakwater) ") + sph::kVersion);
  CLI11_PARSE(app, argc, argv);
  if (tmax >= 0) o.tmax = tmax;
  if (tout > 0) o.tout = tout;
  o.balance_by_cost = weight == "cost";

  sph::solver::start_mpi(&argc, &argv);
  o.comm = MPI_COMM_WORLD;
  const sph::solver::Ranks world = sph::solver::Ranks::over(o.comm);
  const int rank = world.rank(), size = world.size();
  // With several ranks a failure on one rank stops the whole job (MPI_Abort: the others may
  // be waiting in a collective call, and must not hang); the message names the rank.
  const std::string tool =
      size > 1 ? "solver (rank " + std::to_string(rank) + " of " + std::to_string(size) + ")"
               : std::string("solver");
  const int code = sph::run_guarded(tool.c_str(), [&]() {
    sph::solver::Simulation sim(o);
    const sph::solver::RunResult r = sim.run();
    return r.exit_reason == "finished" || r.exit_reason == "step limit" ? sph::kExitOk
                                                                        : sph::kExitStopped;
  });
  if (size > 1 && code != sph::kExitOk && code != sph::kExitStopped) {
    std::fflush(stderr);
    sph::solver::abort_all_ranks(code);
  }
  sph::solver::finish_mpi();
  return code;
}
