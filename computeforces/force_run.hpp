#pragma once
// computeforces: the fluid's force and moment on boundary mk, from the saved parts of a run
// directory, with the solver's own pair loop (solver/gauges/wall_loads.hpp): for each part
// the particles are read, sorted into the solver's global grid, mDBC's correction applied
// where the run applies it before a step's first pass, and one pass computed with the
// targets' particles accelerated. A part at time t is the state the step starting at t reads,
// so a <force> gauge computed at that step gives the same numbers, bit for bit.
//
// What a part does not hold refuses the run (InputError, saying to use the run-time gauge):
// laminar + SPS viscosity (the stress of the step before is not saved), and mDBC in a case
// with moving or floating boundaries (their normals turn with them and are not saved).

#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "solver/gauges/wall_loads.hpp"

namespace sph::forces {

struct ForceOptions {
  std::string rundir;
  std::string mkbound;  ///< the targets' mkbound list, "1,3-5"
  Vec3 point;           ///< moments about this point
  std::optional<long> first, last;
  std::string csv, plot;
  std::string vtk_dir;  ///< per-particle forces: DIR/forces_NNNN.vtp and DIR/forces.pvd
  int threads = 0;
  bool quiet = false;
};

struct ForceRow {
  long part = 0;
  double time = 0;
  solver::WallLoad load;
};

struct ForceSeries {
  int dim = 3;
  std::vector<int> mkbound;
  std::vector<ForceRow> rows;
};

/// The loads over the selected parts; with o.vtk_dir, each part's target particles with their
/// force m_a a_a (and pressure, mk, id) as DIR/forces_NNNN.vtp, the series as DIR/forces.pvd.
/// Throws InputError (bad mk, a case it cannot compute) or IoError (missing files).
ForceSeries compute_forces(const ForceOptions& o);

/// The series as CSV, the columns of a <force> gauge's file.
std::string force_csv(const ForceSeries& s);

}  // namespace sph::forces
