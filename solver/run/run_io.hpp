#pragma once
// The parts of a run around the step: reading the case and the particles, writing parts and
// checkpoints, and the run's lines in run.log and figures in run.json (solver/run/run.hpp).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "solver/run/step_module.hpp"

namespace sph::solver {

using Modules = std::span<const std::unique_ptr<StepModule>>;

/// case.xml, the particle header, the constants, the dt rule, the interactor, the grid.
void load_case(Run& run);
/// This rank's slab of initial.h5, or of the checkpoint with the run's clock; returns the
/// checkpoint (its state moved into run.state) on a restart.
std::optional<Checkpoint> load_particles(Run& run);
/// The blocks (at least 2h plus `reach` wide), the halo, the partition, the first migration.
void set_up_decomposition(Run& run, double reach);

/// A part of the owned particles in id order (the modules' at_output first). Collective.
void write_part(Run& run, Modules modules);
/// checkpoint.h5 with the run's clock and what the modules save. Collective.
void write_checkpoint(Run& run, Modules modules);

/// The set-up lines of run.log.
void announce(const Run& run, Modules modules, int threads);
/// The closing figures (run.json, run.log). Collective.
struct RunTotals {
  std::string reason;
  std::int64_t steps = 0;
  double seconds = 0;
  std::uint64_t particle_steps = 0, particles_at_start = 0;
  int threads = 1;
};
void report(Run& run, Modules modules, const RunTotals& totals);
/// The warning of a dt raised to DtMin: at the first time, then at each doubling of the count.
void warn_dt_clamped(const Run& run, std::uint64_t& reported);

}  // namespace sph::solver
