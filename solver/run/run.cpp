#include "solver/run/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>

#include "case/case_reader.hpp"
#include "core/error.hpp"
#include "io/io_comm.hpp"
#include "io/particle_file.hpp"
#include "solver/integrate/integrators.hpp"
#include "solver/output/run_output.hpp"
#include "solver/parallel/load_balancer.hpp"
#include "solver/run/run_io.hpp"

namespace sph::solver {

std::string format_text(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

double DtRule::compute(const Derivatives& d, bool* clamped) const {
  *clamped = false;
  if (dt_fixed > 0) return dt_fixed;
  const double dt_f = d.max_ace > 0 ? std::sqrt(h / d.max_ace) : 1e300;
  const double dt_cv = h / (cs0 + h * d.max_visc);
  double dt = cfl * std::min(dt_f, dt_cv);
  if (!(dt >= dt_min)) {  // also catches NaN
    *clamped = true;
    dt = dt_min;
  }
  return dt;
}

Run::Run(const RunOptions& o) : options(o), comm((ensure_mpi(), o.comm)), peers(Ranks::over(comm)) {
  rank = peers.rank();
  ranks = peers.size();
  figures.rank = rank;
  const std::filesystem::path dir(options.rundir);
  case_path = (dir / "case.xml").string();
  initial_path = (dir / "initial.h5").string();
}

Run::~Run() = default;

void load_case(Run& run) {
  if (!std::filesystem::exists(run.case_path)) {
    throw IoError(run.case_path,
                  "no case.xml in the run directory; make it with gencase "
                  "CASE_Def.xml " +
                      run.options.rundir);
  }
  run.case_def = read_case_file(run.case_path);
  run.header = read_particle_header(run.initial_path, run.peers.io());
  run.initial_fluid = run.header.counts[3];
  if (run.initial_fluid == 0) throw IoError(run.initial_path, "holds no fluid particles");
  // The resolved case gives every constant; the particle file's extent does not change them.
  FluidExtent extent{true, 0, 0};
  run.constants = resolve_constants(run.case_def, extent);
  if (std::abs(run.constants.h - run.header.h) > 1e-12 * run.header.h ||
      run.constants.dim != run.header.dim) {
    throw IoError(run.initial_path,
                  "does not match case.xml (h or dimension differ); run gencase again");
  }
  const Parameters& p = run.case_def.parameters;
  run.time_max = run.options.tmax.value_or(p.time_max);
  run.time_out = run.options.tout.value_or(p.time_out);
  run.interactor = make_interactor(run.case_def, run.constants);
  run.interactor->share_scratch(run.scratch);
  const PhysicsConstants& pc = run.interactor->constants();
  run.dt_rule.cfl = run.case_def.constants.cflnumber;
  run.dt_rule.h = run.constants.h;
  run.dt_rule.cs0 = pc.cs0;
  run.dt_rule.dt_fixed = p.dt_fixed;
  run.dt_rule.dt_min = p.dt_min > 0 ? p.dt_min : p.coef_dt_min * run.constants.h / pc.cs0;
  run.grid = interaction_grid(run.case_def, run.constants);
  run.derivatives.track_cost = run.options.balance_by_cost && run.ranks > 1;
}

std::optional<Checkpoint> load_particles(Run& run) {
  // Each rank reads one slab of rows; the particles then move to the ranks owning their blocks.
  const IoComm io = run.peers.io();
  if (!run.options.restart) {
    run.state = state_from_arrays(read_particle_rows(
        run.initial_path, even_slab(run.header.total(), run.rank, run.ranks), io));
    return std::nullopt;
  }
  Checkpoint c = read_checkpoint(run.options.rundir, nullptr, io);
  ParticleState& s = run.state;
  s = std::move(c.state);
  run.time = c.time;
  run.step = c.step;
  run.next_part = c.next_part;
  run.next_output_time = c.next_output_time;
  run.verlet_counter = c.verlet_counter;
  run.dt_previous = c.dt_previous;
  run.dt_clamped = c.dt_clamped;
  const bool symplectic = run.symplectic();
  s.set_has(Field::pos_prev, symplectic);
  s.set_has(Field::vel_prev, true);
  s.set_has(Field::rho_prev, true);
  if (s.vel_prev.size() != 3 * s.owned || s.rho_prev.size() != s.owned) {
    s.vel_prev = s.vel;
    s.rho_prev = s.rho;
  }
  if (symplectic && s.pos_prev.size() != 3 * s.owned) s.pos_prev = s.pos;
  if (!symplectic) s.pos_prev.clear();
  return c;
}

void set_up_decomposition(Run& run, double reach) {
  // Blocks of whole cells at least 2h wide, so that one block layer is a complete halo, and
  // wide enough for what the modules read beyond (mDBC: 2h + |normal|).
  const int block_cells = std::max(
      run.grid.span,
      static_cast<int>(std::ceil((2.0 * run.constants.h + reach) / run.grid.cell_size - 1e-9)));
  run.decomposition = std::make_unique<Decomposition>(run.comm, run.grid, block_cells);
  if (run.ranks > 1) run.halo = std::make_unique<Halo>(run.comm);
  run.passes = std::make_unique<PassExecutor>(run.grid, run.halo.get(), run.scratch, run.figures);
  std::uint64_t id_end = run.id_end;
  for (std::uint64_t id : run.state.id) id_end = std::max(id_end, id + 1);
  run.id_end = run.peers.max(id_end);
  const RunOptions& o = run.options;
  run.balancer = std::make_unique<LoadBalancer>(run.comm, o.balance_tolerance, o.balance_interval,
                                                o.balance_by_cost);
  run.balancer->partition(run.state, run.derivatives.candidates, *run.decomposition);
  require_same_fields(run.state, run.comm);
  run.figures.migrated_out += migrate(run.state, *run.decomposition, run.comm).sent;
  if (!o.restart) allocate_history(run.state, run.case_def.parameters.step_algorithm);
}

void write_part(Run& run, Modules modules) {
  for (const auto& m : modules) m->at_output(run);
  PartWriter& parts = *run.parts;
  ParticleState& s = run.state;
  if (run.ranks == 1) {
    // The state itself, put in id order (the next step's sort by (cell, id) does not depend on
    // the order it finds): no copy of the particles at output.
    s.put_in_id_order(run.id_end, run.scratch);
    const LentArrays lent(s);
    parts.write_rows(run.next_part, run.time, run.step, lent.rows(), 0, part_columns(s));
  } else {
    std::uint64_t offset = 0;
    ParticleState slab = redistribute_by_id(s, run.id_end, run.comm, &offset, kPart);
    const std::vector<ExtraColumn> extra = part_columns(slab);  // the arrays take_arrays leaves
    parts.write_rows(run.next_part, run.time, run.step, take_arrays(std::move(slab)), offset,
                     extra);
  }
  ++run.next_part;
}

void write_checkpoint(Run& run, Modules modules) {
  Checkpoint c;
  c.time = run.time;
  c.step = run.step;
  c.next_part = run.next_part;
  c.next_output_time = run.next_output_time;
  c.verlet_counter = run.verlet_counter;
  c.dt_previous = run.dt_previous;
  c.dt_clamped = run.dt_clamped;
  for (const auto& m : modules) m->save(run, c);
  const IoComm io = IoComm::over(run.comm);
  if (run.ranks > 1) {
    std::uint64_t offset = 0;
    c.state = redistribute_by_id(run.state, run.id_end, run.comm, &offset);
    write_checkpoint(run.options.rundir, run.header, c, offset, io);
    return;
  }
  // As write_part: the state in id order is lent to the writer, which leaves it as it was.
  run.state.put_in_id_order(run.id_end, run.scratch);
  c.state = std::move(run.state);
  try {
    write_checkpoint(run.options.rundir, run.header, c, 0, io);
  } catch (...) {
    run.state = std::move(c.state);
    throw;
  }
  run.state = std::move(c.state);
}

}  // namespace sph::solver
