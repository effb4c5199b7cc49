#include "solver/run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "case/case_reader.hpp"
#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/timer.hpp"
#include "io/io_comm.hpp"
#include "io/particle_file.hpp"
#include "solver/integrate/integrators.hpp"
#include "solver/output/run_output.hpp"
#include "solver/output/run_report.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/run/exclusion.hpp"
#include "solver/state/trace_field.hpp"

namespace sph::solver {
namespace {

std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

/// The maximum and the sum of `v` over the ranks (both order-independent: v is a count, or
/// a load made of whole particles and neighbour counts).
template <class T>
std::array<T, 2> max_and_sum(T v, const Ranks& ranks) {
  return {ranks.max(v), ranks.sum(v)};
}

}  // namespace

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

Simulation::Simulation(const RunOptions& options)
    : options_(options),
      comm_((ensure_mpi(), options.comm)),
      peers_(Ranks::over(comm_)),
      balancer_(comm_, options.balance_tolerance, options.balance_interval,
                options.balance_by_cost) {
  rank_ = peers_.rank();
  ranks_ = peers_.size();
  figures_.rank = rank_;
  if (const char* fault = std::getenv("BREAKWATER_FAULT")) {
    long long r = -1, st = -1;
    if (std::sscanf(fault, "%lld:%lld", &r, &st) == 2) {
      fault_rank_ = static_cast<int>(r);
      fault_step_ = st;
    }
  }
  if (options_.threads > 0) omp_set_num_threads(options_.threads);
  derivatives_.track_cost = options_.balance_by_cost && ranks_ > 1;
  load();
}

Simulation::~Simulation() = default;

std::string Simulation::case_path() const {
  return (std::filesystem::path(options_.rundir) / "case.xml").string();
}
std::string Simulation::initial_path() const {
  return (std::filesystem::path(options_.rundir) / "initial.h5").string();
}

void Simulation::load() {
  load_case();
  load_particles();
  const double normal_max = set_up_mdbc();
  set_up_trace();
  set_up_decomposition(normal_max);
  set_up_pass_state();
  set_up_motion_and_gauges();
  require_same_fields(state_, comm_);
  balancer_.start_at(step_);
}

void Simulation::load_case() {
  namespace fs = std::filesystem;
  const std::string case_path = this->case_path(), initial_path = this->initial_path();
  if (!fs::exists(case_path)) {
    throw IoError(
        case_path,
        "no case.xml in the run directory; make it with gencase CASE_Def.xml " + options_.rundir);
  }
  case_ = read_case_file(case_path);
  header_ = read_particle_header(initial_path, peers_.io());
  initial_fluid_ = header_.counts[3];
  if (initial_fluid_ == 0) throw IoError(initial_path, "holds no fluid particles");
  // The resolved case gives every constant; the particle file's extent does not change them.
  FluidExtent extent{true, 0, 0};
  constants_ = resolve_constants(case_, extent);
  if (std::abs(constants_.h - header_.h) > 1e-12 * header_.h || constants_.dim != header_.dim) {
    throw IoError(initial_path,
                  "does not match case.xml (h or dimension differ); run gencase again");
  }
  const SimulationDomain& d = case_.domain;
  std::array<Vec3, 2>& domain = exclusion_rule_.domain;
  exclusion_rule_.rho_min = case_.parameters.rhop_out_min;
  exclusion_rule_.rho_max = case_.parameters.rhop_out_max;
  for (int a = 0; a < 3; ++a) {
    if (d.posmin[a].relative || d.posmax[a].relative) {
      throw IoError(case_path,
                    "the simulation domain is not resolved (it still says \"default\"): this "
                    "case.xml was not written by gencase");
    }
    domain[0][a] = d.posmin[a].absolute;
    domain[1][a] = d.posmax[a].absolute;
  }
  if (constants_.dim == 2) {
    domain[0].y = -1e300;  // the plane: y plays no part
    domain[1].y = 1e300;
  }
  time_max_ = options_.tmax.value_or(case_.parameters.time_max);
  time_out_ = options_.tout.value_or(case_.parameters.time_out);
  interactor_ = make_interactor(case_, constants_);
  interactor_->share_scratch(scratch_);
  const PhysicsConstants& pc = interactor_->constants();
  dt_rule_.cfl = case_.constants.cflnumber;
  dt_rule_.h = constants_.h;
  dt_rule_.cs0 = pc.cs0;
  dt_rule_.dt_fixed = case_.parameters.dt_fixed;
  dt_rule_.dt_min = case_.parameters.dt_min > 0
                        ? case_.parameters.dt_min
                        : case_.parameters.coef_dt_min * constants_.h / pc.cs0;
  grid_ = interaction_grid(case_, constants_);
}

void Simulation::load_particles() {
  // Each rank reads one slab of rows; the particles then move to the ranks owning their blocks.
  const int algorithm = case_.parameters.step_algorithm;
  const IoComm io = peers_.io();
  if (options_.restart) {
    Checkpoint c = read_checkpoint(options_.rundir, nullptr, io);
    state_ = std::move(c.state);
    excluded_ = std::move(c.excluded);
    time_ = c.time;
    step_ = c.step;
    next_part_ = c.next_part;
    next_output_time_ = c.next_output_time;
    verlet_counter_ = c.verlet_counter;
    dt_previous_ = c.dt_previous;
    dt_clamped_ = c.dt_clamped;
    state_.set_has(Field::pos_prev, algorithm == 2);
    state_.set_has(Field::vel_prev, true);
    state_.set_has(Field::rho_prev, true);
    if (state_.vel_prev.size() != 3 * state_.owned || state_.rho_prev.size() != state_.owned) {
      state_.vel_prev = state_.vel;
      state_.rho_prev = state_.rho;
    }
    if (algorithm == 2 && state_.pos_prev.size() != 3 * state_.owned) state_.pos_prev = state_.pos;
    if (algorithm != 2) state_.pos_prev.clear();
  } else {
    state_ = state_from_arrays(
        read_particle_rows(initial_path(), even_slab(header_.total(), rank_, ranks_), io));
  }
}

double Simulation::set_up_mdbc() {
  // mDBC: the normals come with the particles (initial.h5 or the checkpoint).
  mdbc_ = case_.parameters.boundary == 2;
  double normal_max = 0;
  if (mdbc_) {
    int lacking = state_.owned > 0 && state_.normal.size() != 3 * state_.owned ? 1 : 0;
    lacking = peers_.max(lacking);
    if (lacking)
      throw IoError(options_.restart ? options_.rundir + "/checkpoint.h5" : initial_path(),
                    "the case asks for mDBC (parameter Boundary 2) but the file holds no normal "
                    "dataset for its "
                    "particles: run gencase again on the case (it writes the normals), and restart "
                    "only from a "
                    "checkpoint of an mDBC run");
    state_.set_has(Field::normal, true);
    state_.normal.resize(3 * state_.owned);
    for (std::size_t r = 0; r < state_.owned; ++r) {
      const float* n = state_.normal.data() + 3 * r;
      normal_max = std::max(
          normal_max, std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]));
    }
    normal_max = peers_.max(normal_max);
    mdbc_settings_.dim = constants_.dim;
    mdbc_settings_.cubic = case_.parameters.kernel == 1;
    mdbc_settings_.h = constants_.h;
    mdbc_settings_.rho0 = constants_.rho0;
    mdbc_settings_.mass_fluid = constants_.massfluid;
    mdbc_settings_.threshold = case_.parameters.mdbc_threshold;
    mdbc_settings_.dp = header_.dp;
    mdbc_settings_.slip_mode = case_.parameters.slip_mode;
    no_penetration_ = case_.parameters.no_penetration == 1;
  } else {
    state_.set_has(Field::normal, false);
    state_.normal.clear();
  }
  return normal_max;
}

void Simulation::set_up_trace() {
  // Diagnostics: the trace field (solver/state/trace_field.hpp) checked wherever it goes.
  trace_ = trace_field_requested();
  if (trace_ && !options_.restart) {
    fill_trace(state_);
  } else if (trace_) {
    int lacking = state_.owned > 0 && !state_.has(Field::trace) ? 1 : 0;
    lacking = peers_.max(lacking);
    if (lacking)
      throw IoError(options_.rundir + "/checkpoint.h5",
                    "BREAKWATER_TRACE_FIELD=1 but the checkpoint holds no trace dataset: it was "
                    "written by a run "
                    "without the variable; restart without it, or run from the start");
    check_trace(state_, "read from the checkpoint");
  } else {
    state_.set_has(Field::trace, false);
    state_.trace.clear();
  }
}

void Simulation::set_up_decomposition(double normal_max) {
  // Blocks of whole cells at least 2h wide, so that one block layer is a complete halo; with
  // mDBC wide enough to hold the support of the furthest ghost node too (2h + |normal|).
  const int block_cells = std::max(
      grid_.span,
      static_cast<int>(std::ceil((2.0 * constants_.h + normal_max) / grid_.cell_size - 1e-9)));
  decomposition_ = std::make_unique<Decomposition>(comm_, grid_, block_cells);
  halo_ = std::make_unique<Halo>(comm_);
  halo_->carry(Field::normal, no_penetration_);
  std::uint64_t id_end = 0;
  for (std::uint64_t id : state_.id) id_end = std::max(id_end, id + 1);
  for (const ExcludedParticle& e : excluded_) id_end = std::max(id_end, e.id + 1);
  id_end_ = peers_.max(id_end);
  balancer_.partition(state_, derivatives_.candidates, *decomposition_);
  require_same_fields(state_, comm_);
  figures_.migrated_out += migrate(state_, *decomposition_, comm_).sent;
  if (!options_.restart) allocate_history(state_, case_.parameters.step_algorithm);
}

void Simulation::set_up_pass_state() {
  // Shifting: the sums of each pass (no state between steps, so nothing to checkpoint).
  shifting_ = case_.parameters.shifting != 0;
  derivatives_.with_shift = shifting_;
  shift_settings_.dim = constants_.dim;
  shift_settings_.coef = case_.parameters.shift_coef;
  shift_settings_.tfs = case_.parameters.shift_tfs;
  shift_settings_.h = constants_.h;
  shift_settings_.max_distance = 0.1 * constants_.dp;
  // Laminar + SPS viscosity: the stress of the last pass, zero before the first one.
  const bool sps = case_.parameters.visco_treatment == 2;
  derivatives_.with_tau = sps;
  if (sps && !options_.restart) {
    state_.set_has(Field::tau, true);
    state_.tau.assign(6 * state_.owned, 0.0f);
  } else if (sps && (!state_.has(Field::tau) || state_.tau.size() != 6 * state_.owned)) {
    throw IoError(options_.rundir + "/checkpoint.h5",
                  "the case uses ViscoTreatment 2 (laminar + SPS) but the checkpoint holds no "
                  "sps_tau dataset for its "
                  "particles (written by a run with another viscosity?): restart from a checkpoint "
                  "of this case, or "
                  "run from the start without --restart");
  } else if (!sps) {
    state_.set_has(Field::tau, false);
    state_.tau.clear();
  }

  // The step's largest phase is the pass (the loop's arrays); the sort and the output take
  // less. Under MPI the halo rows add to it, and the arena grows in the first step.
  scratch_.reserve(HotParticles::scratch_bytes(state_.owned, sps));
}

void Simulation::set_up_motion_and_gauges() {
  const std::string case_path = this->case_path();
  // Prescribed motion and wave paddles (pure functions of time: nothing to checkpoint), damping.
  MotionOptions mo;
  mo.dp = constants_.dp;
  mo.time_max = time_max_;
  mo.time_out = time_out_;
  motion_ = MotionSet::read(case_path, case_, mo);
  damping_ = Damping::read(case_path, case_);
  if (!motion_.empty()) {
    // The moving rows start with the body's velocity. A restart finds them in the checkpoint:
    // in SlipMode 2 and 3 that is not the body's, and setting it again would change the bits
    // of the rows the correction does not reach (no normal) against a run that never stopped.
    if (!options_.restart || !(mdbc_ && mdbc_settings_.slip_mode != 1))
      motion_.set_velocity(MovingRows{state_.pos, state_.vel, state_.type, state_.mk}, time_);
    if (rank_ == 0 && !options_.restart) motion_.write_wavemaker_files(options_.rundir);
  }

  std::vector<GaugeDef> gauges =
      read_gauges(case_path, constants_.dim, constants_.dp, constants_.massfluid, time_out_);
  if (!gauges.empty()) {
    gauges_ =
        std::make_unique<GaugeSet>(std::move(gauges), SampleSettings::from_header(header_),
                                   std::array<double, 4>{header_.mass_bound, header_.mass_bound,
                                                         header_.mass_bound, header_.mass_fluid});
    if (options_.restart) gauges_->resume(options_.rundir, time_ - dt_previous_);
  }
}

CellGrid Simulation::local_grid(std::span<const double> pos) const {
  const std::size_t rows = pos.size() / 3;
  if (rows == 0) return grid_.sub({0, 0, 0}, {0, 0, 0});
  const std::int64_t n = static_cast<std::int64_t>(rows);
  constexpr std::int32_t kTop = std::numeric_limits<std::int32_t>::max();
  std::int32_t lo0 = kTop, lo1 = kTop, lo2 = kTop, hi0 = 0, hi1 = 0, hi2 = 0;
#pragma omp parallel for schedule(static) reduction(min                            \
                                                    : lo0, lo1, lo2) reduction(max \
                                                                               : hi0, hi1, hi2)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    const CellCoords c = grid_.global_coords(pos[3 * r], pos[3 * r + 1], pos[3 * r + 2]);
    lo0 = std::min(lo0, c[0]);
    lo1 = std::min(lo1, c[1]);
    lo2 = std::min(lo2, c[2]);
    hi0 = std::max(hi0, c[0]);
    hi1 = std::max(hi1, c[1]);
    hi2 = std::max(hi2, c[2]);
  }
  CellGrid g = grid_.sub({lo0, lo1, lo2}, {hi0, hi1, hi2});
  g.span = grid_.span;
  return g;
}

void Simulation::sort_particles() {
  cells_.build(local_grid(state_.pos), state_.pos, state_.id, scratch_);
  state_.permute(cells_.order(), scratch_);
}

void Simulation::build_merged() {
  // Border particles over the owned particles they may see and the halo together, sorted by
  // (cell, id): their neighbour ranges hold what they hold on one rank.
  const std::vector<std::uint8_t>& near = halo_->near_border();
  merged_rows_.clear();
  for (std::size_t r = 0; r < state_.owned; ++r)
    if (near[r]) merged_rows_.push_back(static_cast<std::uint32_t>(r));
  for (std::size_t r = state_.owned; r < state_.size(); ++r)
    merged_rows_.push_back(static_cast<std::uint32_t>(r));
  merged_pos_.resize(3 * merged_rows_.size());
  merged_id_.resize(merged_rows_.size());
  for (std::size_t k = 0; k < merged_rows_.size(); ++k) {
    const std::size_t r = merged_rows_[k];
    for (int c = 0; c < 3; ++c) merged_pos_[3 * k + c] = state_.pos[3 * r + c];
    merged_id_[k] = state_.id[r];
  }
  merged_.build(local_grid(merged_pos_), merged_pos_, merged_id_, scratch_);
  const auto order = merged_.order();
  row_of_sorted_.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) row_of_sorted_[k] = merged_rows_[order[k]];
  border_targets_.clear();
  const std::vector<std::uint8_t>& border = halo_->border();
  for (std::size_t k = 0; k < row_of_sorted_.size(); ++k) {
    const std::uint32_t r = row_of_sorted_[k];
    if (r < state_.owned && border[r]) border_targets_.push_back(static_cast<std::uint32_t>(k));
  }
}

void Simulation::correct_boundaries() {
  // Interior rows see owned particles only: the owned list, whose sorted positions are the
  // state's rows. Border rows see the halo too: the merged list.
  const bool verlet = case_.parameters.step_algorithm != 2;
  // SlipMode 2 and 3 mirror the fluid's velocity relative to the wall's: the moving rows' wall
  // velocity now (fixed rows' is zero; without motion every wall is at rest).
  std::span<const float> wall;
  if (mdbc_settings_.slip_mode != 1 && !motion_.empty()) {
    const std::size_t n = state_.owned;
    wall_vel_.assign(3 * n, 0.0f);
    motion_.set_velocity(MovingRows{std::span<double>(state_.pos.data(), 3 * n), wall_vel_,
                                    std::span<const std::uint8_t>(state_.type.data(), n),
                                    std::span<const std::uint16_t>(state_.mk.data(), n)},
                         time_);
    wall = wall_vel_;
  }
  if (ranks_ == 1) {
    mdbc_correct(state_, cells_, {}, {}, mdbc_settings_, scratch_, wall);
    if (no_penetration_)
      no_penetration_changed_ +=
          mdbc_no_penetration(state_, cells_, {}, {}, mdbc_settings_, verlet, scratch_);
    return;
  }
  mdbc_correct(state_, cells_, {}, halo_->interior_rows(), mdbc_settings_, scratch_, wall);
  mdbc_correct(state_, merged_, row_of_sorted_, border_targets_, mdbc_settings_, scratch_, wall);
  if (no_penetration_) {
    no_penetration_changed_ += mdbc_no_penetration(state_, cells_, {}, halo_->interior_rows(),
                                                   mdbc_settings_, verlet, scratch_);
    no_penetration_changed_ += mdbc_no_penetration(state_, merged_, row_of_sorted_, border_targets_,
                                                   mdbc_settings_, verlet, scratch_);
  }
}

void Simulation::pass(bool first) {
  Timer t;
  // mDBC at the first pass of a step: the boundary densities from the fluid around the ghost
  // nodes, before the loop reads them. Under MPI the ghost nodes of border particles need the
  // halo first, and the corrected densities go out with a refresh of the halo.
  const bool correct = mdbc_ && first;
  bool merged_ready = !first;
  if (correct) {
    if (ranks_ > 1) {
      halo_->post_full(state_);
      figures_.communication_seconds += t.seconds();
      figures_.wait_seconds += halo_->finish_full(state_);
      t.restart();
      if (halo_->interior_rows().size() != state_.owned) build_merged();
      merged_ready = true;
    }
    correct_boundaries();
    figures_.compute_seconds += t.seconds();
    t.restart();
  }
  const bool full_exchange = first && !correct;
  if (full_exchange) {
    halo_->post_full(state_);
  } else {
    halo_->post_refresh(state_);
  }
  figures_.communication_seconds += t.seconds();
  t.restart();
  // Interior particles first, while the halo is in flight: all their neighbours are owned,
  // and their neighbour ranges in the owned cell list hold the same particles in the same
  // order as in a list with the halo.
  derivatives_.begin_pass(state_.owned);
  const std::vector<std::uint32_t>& interior = halo_->interior_rows();
  bool arrived = false;
  interactor_->load(state_, cells_, {});
  if (ranks_ == 1) {
    interactor_->compute(cells_, PassRows{}, derivatives_, &count_);
  } else {
    // In chunks, testing the messages between them: MPI moves large messages only inside MPI
    // calls, so the tests are what lets the transfer progress behind the computation.
    constexpr std::size_t kChunks = 8;
    const std::size_t n = interior.size();
    for (std::size_t c = 0; c < kChunks; ++c) {
      const std::size_t lo = n * c / kChunks, hi = n * (c + 1) / kChunks;
      if (hi > lo) {
        PassRows rows;
        rows.targets = std::span<const std::uint32_t>(interior).subspan(lo, hi - lo);
        interactor_->compute(cells_, rows, derivatives_, &count_);
      }
      if (!arrived) arrived = halo_->arrived();
    }
  }
  figures_.compute_seconds += t.seconds();
  if (ranks_ == 1) return;
  ++passes_;
  if (arrived) ++passes_hidden_;
  figures_.wait_seconds +=
      full_exchange ? halo_->finish_full(state_) : halo_->finish_refresh(state_);
  if (interior.size() == state_.owned) return;  // no border particle on this rank
  t.restart();
  if (!merged_ready) build_merged();
  interactor_->load(state_, merged_, row_of_sorted_);
  interactor_->compute(merged_, PassRows{row_of_sorted_, border_targets_}, derivatives_, &count_);
  figures_.compute_seconds += t.seconds();
}

double Simulation::step() {
  const float rho0 = interactor_->constants().rho0;
  if (rank_ == fault_rank_ && step_ + 1 == fault_step_)
    throw Error(format("injected fault (BREAKWATER_FAULT=%d:%lld) at step %lld", fault_rank_,
                       static_cast<long long>(fault_step_), static_cast<long long>(fault_step_)));
  Timer t;
  figures_.migrated_out += migrate(state_, *decomposition_, comm_).sent;
  figures_.communication_seconds += t.seconds();
  t.restart();
  sort_particles();
  figures_.compute_seconds += t.seconds();
  t.restart();
  halo_->plan(state_, *decomposition_);
  figures_.communication_seconds += t.seconds();
  halo_rows_sum_ += halo_->halo_size();
  halo_sent_sum_ += halo_->sent_rows();
  pass(true);
  keep_sps_stress();
  if (trace_) check_trace(state_, "after the first pass's halo exchange");
  // Gauges see the particles at the start of the step, halo included.
  if (gauges_ && gauges_->due(time_)) gauges_->compute(time_, state_, *decomposition_, peers_);
  if (ranks_ > 1) {
    // The only global reduction of the step: maxima, so the order does not matter.
    t.restart();
    float maxima[2] = {derivatives_.max_ace, derivatives_.max_visc};
    peers_.max(std::span<float>(maxima));
    derivatives_.max_ace = maxima[0];
    derivatives_.max_visc = maxima[1];
    figures_.communication_seconds += t.seconds();
  }
  bool clamped = false;
  const double dt = dt_rule_.compute(derivatives_, &clamped);
  if (clamped) ++dt_clamped_;
  t.restart();
  if (case_.parameters.step_algorithm == 2) {
    if (shifting_)
      count_shift(shifting_displacement(state_, derivatives_, 0.5 * dt, shift_settings_));
    symplectic_predictor(state_, derivatives_, dt, rho0);
    move_boundaries(time_, time_ + 0.5 * dt);
    figures_.compute_seconds += t.seconds();
    pass(false);
    keep_sps_stress();
    if (trace_) check_trace(state_, "after the halo refresh");
    t.restart();
    if (shifting_) count_shift(shifting_displacement(state_, derivatives_, dt, shift_settings_));
    symplectic_corrector(state_, derivatives_, dt, rho0);
    move_boundaries(time_ + 0.5 * dt, time_ + dt);
  } else {
    const bool euler = (verlet_counter_ + 1) % case_.parameters.verlet_steps == 0;
    if (shifting_) count_shift(shifting_displacement(state_, derivatives_, dt, shift_settings_));
    verlet_step(state_, derivatives_, dt, euler, rho0);
    move_boundaries(time_, time_ + dt);
    verlet_counter_ = euler ? 0 : verlet_counter_ + 1;
  }
  if (!damping_.empty()) damping_.apply(state_.pos, state_.vel, state_.type, state_.owned, dt);
  state_.drop_halo();
  // The loop's arrays (40 B a particle, 64 with SPS, 4 more with shifting, whose 16 B of sums
  // per particle live in derivatives_ through the step) go back to the arena until the next pass
  // loads them: the next sort's and the output's scratch take the same memory, so those do
  // not add to the peak.
  interactor_->release();
  figures_.compute_seconds += t.seconds();
  dt_previous_ = dt;
  return dt;
}

void Simulation::keep_sps_stress() {
  // The pass has read every particle's tau (owned and halo): the owned rows take the new one.
  if (!state_.has(Field::tau)) return;
  std::copy_n(derivatives_.tau.begin(), 6 * state_.owned, state_.tau.begin());
}

void Simulation::move_boundaries(double t0, double t1) {
  if (motion_.empty()) return;  // scenes without motion run nothing here
  const std::size_t n = state_.owned;
  motion_.move(
      MovingRows{std::span<double>(state_.pos.data(), 3 * n),
                 std::span<float>(state_.vel.data(), 3 * n),
                 std::span<const std::uint8_t>(state_.type.data(), n),
                 std::span<const std::uint16_t>(state_.mk.data(), n),
                 mdbc_ ? std::span<float>(state_.normal.data(), 3 * n) : std::span<float>()},
      t0, t1, mdbc_ && mdbc_settings_.slip_mode != 1);
}

void Simulation::maybe_rebalance(RunLog* log) {
  std::uint64_t migrated = 0;
  const std::optional<Rebalance> r =
      balancer_.maybe_rebalance(step_, state_, derivatives_.candidates, *decomposition_, &migrated);
  if (!r) return;
  figures_.migrated_out += migrated;
  figures_.communication_seconds += r->seconds;
  rebalances_.push_back(*r);
  if (log)
    log->line(format(
        "Rebalance at step %lld: max/mean %s %.3f -> %.3f, %llu blocks and %llu particles moved, "
        "%.3g s",
        static_cast<long long>(r->step), options_.balance_by_cost ? "cost" : "particles",
        r->imbalance_before, r->imbalance_after, static_cast<unsigned long long>(r->blocks_moved),
        static_cast<unsigned long long>(r->particles_moved), r->seconds));
}

void Simulation::write_part(PartWriter& parts) {
  if (gauges_ && rank_ == 0) gauges_->write(options_.rundir);
  if (ranks_ == 1) {
    // The state itself, put in id order (the next step's sort by (cell, id) does not depend on
    // the order it finds): no copy of the particles at output.
    state_.put_in_id_order(id_end_, scratch_);
    const LentArrays lent(state_);
    parts.write_rows(next_part_, time_, step_, lent.rows(), 0, part_columns(state_));
  } else {
    std::uint64_t offset = 0;
    ParticleState slab = redistribute_by_id(state_, id_end_, comm_, &offset, kPart);
    const std::vector<ExtraColumn> extra = part_columns(slab);  // the arrays take_arrays leaves
    parts.write_rows(next_part_, time_, step_, take_arrays(std::move(slab)), offset, extra);
  }
  ++next_part_;
}

void Simulation::write_checkpoint_now() {
  Checkpoint c;
  c.time = time_;
  c.step = step_;
  c.next_part = next_part_;
  c.next_output_time = next_output_time_;
  c.verlet_counter = verlet_counter_;
  c.dt_previous = dt_previous_;
  c.dt_clamped = dt_clamped_;
  c.excluded = excluded_;
  if (ranks_ == 1) {
    // As write_part: the state in id order is lent to the writer, which leaves it as it was.
    state_.put_in_id_order(id_end_, scratch_);
    c.state = std::move(state_);
    try {
      write_checkpoint(options_.rundir, header_, c, 0, IoComm::over(comm_));
    } catch (...) {
      state_ = std::move(c.state);
      throw;
    }
    state_ = std::move(c.state);
    return;
  }
  std::uint64_t offset = 0;
  c.state = redistribute_by_id(state_, id_end_, comm_, &offset);
  write_checkpoint(options_.rundir, header_, c, offset, IoComm::over(comm_));
}

void Simulation::announce(RunLog* log, std::uint64_t particles_at_start, int threads) {
  const auto say = [&](const std::string& text) {
    if (log) log->line(text);
  };
  say(format(
      "Breakwater solver: %s, %dD, %llu particles (%llu fluid), %d rank%s x %d threads",
      options_.rundir.c_str(), constants_.dim, static_cast<unsigned long long>(particles_at_start),
      static_cast<unsigned long long>(initial_fluid_), ranks_, ranks_ == 1 ? "" : "s", threads));
  say(format(
      "Physics: kernel %s, viscosity %s (%g), density diffusion %s (%g), %s, boundary %s",
      interactor_->kernel_name.c_str(), interactor_->viscosity_name.c_str(), case_.parameters.visco,
      interactor_->diffusion_name.c_str(), case_.parameters.density_dt_value,
      case_.parameters.step_algorithm == 2 ? "Symplectic" : "Verlet", mdbc_ ? "mDBC" : "DBC"));
  if (shifting_) {
    static const char* const kModes[] = {"", "none near boundaries", "none near fixed boundaries",
                                         "full"};
    say(format("Shifting %d (%s): ShiftCoef %g, ShiftTFS %g%s", case_.parameters.shifting,
               kModes[case_.parameters.shifting], shift_settings_.coef, shift_settings_.tfs,
               shift_settings_.tfs > 0 ? "" : " (no free-surface detection)"));
  }
  say(format("h %.6g, cs0 %.6g, dt_min %.3g, TimeMax %g, TimeOut %g", constants_.h, dt_rule_.cs0,
             dt_rule_.dt_min, time_max_, time_out_));
  if (ranks_ > 1) {
    const auto [max_owned, sum] = max_and_sum(state_.owned, peers_);
    say(format(
        "Decomposition: Zoltan HSFC over blocks of %d^%d cells (%.4g m); max/mean particles per "
        "rank %.3f",
        decomposition_->block_edge_cells(), constants_.dim,
        grid_.cell_size * decomposition_->block_edge_cells(),
        static_cast<double>(max_owned) * ranks_ / std::max<double>(1, static_cast<double>(sum))));
  }
  for (const std::string& line : integrator_warnings(case_.parameters, case_.constants.cflnumber))
    say("Warning: " + line);
  for (const std::string& line : mdbc_warnings(
           case_.parameters.boundary, case_.parameters.slip_mode, case_.parameters.visco_treatment))
    say("Warning: " + line);
  for (const std::string& line : motion_.describe()) say("Motion: " + line);
  for (const std::string& line : motion_.warnings()) say("Warning: " + line);
  for (const std::string& line : damping_.describe()) say("Damping: " + line);
}

std::uint64_t Simulation::exclude_step(RunLog* log, PartWriter& parts) {
  const auto say = [&](const std::string& text) {
    if (log) log->line(text);
  };
  const std::size_t excluded_before = excluded_.size();
  exclude_particles(state_, derivatives_.candidates, exclusion_rule_, time_, step_, excluded_);
  share_exclusions(peers_, excluded_, excluded_before);
  if (excluded_.size() != excluded_before) {
    for (std::size_t k = excluded_before; k < excluded_.size() && k < excluded_before + 5; ++k) {
      const ExcludedParticle& e = excluded_[k];
      say(format("Excluded particle %llu at (%.4g, %.4g, %.4g), t %.6g: %s",
                 static_cast<unsigned long long>(e.id), e.pos[0], e.pos[1], e.pos[2], e.time,
                 exclusion_reason_name(e.reason)));
    }
    if (excluded_.size() - excluded_before > 5) {
      say(format("... and %zu more at this step", excluded_.size() - excluded_before - 5));
    }
    parts.write_excluded(excluded_);
  }
  return excluded_.size() - excluded_before;
}

void Simulation::report(RunLog* log, const RunTotals& totals) {
  const auto say = [&](const std::string& text) {
    if (log) log->line(text);
  };
  const std::int64_t steps = totals.steps;
  const double seconds = totals.seconds;
  // Per-rank figures to rank 0.
  figures_.particles = state_.owned;
  figures_.halo_particles =
      steps > 0 ? static_cast<double>(halo_rows_sum_) / static_cast<double>(steps) : 0;
  figures_.halo_sent =
      steps > 0 ? static_cast<double>(halo_sent_sum_) / static_cast<double>(steps) : 0;
  figures_.neighbour_ranks = halo_->neighbour_ranks();
  const std::vector<RankFigures> all =
      peers_.gather_to_root(std::span<const RankFigures>(&figures_, 1));
  std::uint64_t hidden[2] = {passes_hidden_, passes_};
  const std::uint64_t pairs = peers_.sum(count_.pairs);
  peers_.sum(std::span<std::uint64_t>(hidden));
  const std::uint64_t peak = peers_.sum(peak_rss_bytes());
  const std::uint64_t no_pen = peers_.sum(no_penetration_changed_);
  std::uint64_t shift[2] = {shift_count_.moved, shift_count_.capped};
  peers_.sum(std::span<std::uint64_t>(shift));
  if (rank_ == 0) {
    RunSummary summary;
    summary.particles = totals.particles_at_start;
    summary.fluid_particles = initial_fluid_;
    summary.steps = steps;
    summary.sim_time = time_;
    summary.wall_seconds = seconds;
    summary.ns_per_particle_step =
        totals.particle_steps > 0 ? seconds * 1e9 / static_cast<double>(totals.particle_steps) : 0;
    summary.interactions_per_second = seconds > 0 ? static_cast<double>(pairs) / seconds : 0;
    summary.ranks = ranks_;
    summary.threads = totals.threads;
    summary.peak_memory_bytes = peak;  // all ranks together
    for (const ExcludedParticle& e : excluded_) ++summary.excluded[exclusion_reason_name(e.reason)];
    summary.dt_clamped = dt_clamped_;
    summary.no_penetration = no_pen;
    summary.shifting = case_.parameters.shifting;
    summary.shift_moved = shift[0];
    summary.shift_capped = shift[1];
    summary.exit_reason = totals.reason;
    summary.kernel = interactor_->kernel_name;
    summary.viscosity = interactor_->viscosity_name;
    summary.density_diffusion = interactor_->diffusion_name;
    summary.integrator = case_.parameters.step_algorithm == 2 ? "Symplectic" : "Verlet";
    summary.rebalances = static_cast<int>(rebalances_.size());
    summary.halo_passes_hidden =
        hidden[1] > 0 ? static_cast<double>(hidden[0]) / static_cast<double>(hidden[1]) : 0;
    if (ranks_ > 1) summary.per_rank = all;
    write_run_json(options_.rundir, summary);
    say(
        format("%s: t %.6g s, %lld steps, %.1f s wall, %.1f ns per particle-step, %zu excluded, dt "
               "raised to DtMin %llu times",
               totals.reason.c_str(), time_, static_cast<long long>(summary.steps), seconds,
               summary.ns_per_particle_step, excluded_.size(),
               static_cast<unsigned long long>(dt_clamped_)));
    if (ranks_ > 1) {
      double wait = 0, comm = 0, compute = 0;
      for (const RankFigures& f : all) {
        wait = std::max(wait, f.wait_seconds);
        comm = std::max(comm, f.communication_seconds);
        compute = std::max(compute, f.compute_seconds);
      }
      say(
          format("Ranks: compute up to %.3g s, communication up to %.3g s, halo wait up to %.3g s; "
                 "halo already "
                 "there after interior work in %.0f%% of passes; %zu rebalances",
                 compute, comm, wait, 100 * summary.halo_passes_hidden, rebalances_.size()));
    }
  }
}

void Simulation::warn_dt_clamped(RunLog* log, std::uint64_t& reported) const {
  // A collapsing dt is announced when it first happens, then at each doubling of the count.
  if (!(dt_clamped_ > reported && (reported == 0 || dt_clamped_ >= 2 * reported))) return;
  if (log)
    log->line(format(
        "Warning: dt raised to DtMin %.3g s at step %lld (t %.6g s), %llu time%s so far: the CFL, "
        "force or viscous limit asks for less (max |a| %.4g m/s^2); the run goes on with DtMin",
        dt_rule_.dt_min, static_cast<long long>(step_ + 1), time_,
        static_cast<unsigned long long>(dt_clamped_), dt_clamped_ == 1 ? "" : "s",
        static_cast<double>(derivatives_.max_ace)));
  reported = dt_clamped_;
}

RunResult Simulation::run() {
  Timer wall;
  std::optional<RunLog> log;
  if (rank_ == 0) log.emplace(options_.rundir, options_.restart, options_.quiet);
  const auto say = [&](const std::string& text) {
    if (log) log->line(text);
  };
  PartWriter parts(options_.rundir, header_, IoComm::over(comm_));
  const int threads = omp_get_max_threads();
  const std::uint64_t particles_at_start = max_and_sum(state_.owned, peers_)[1];
  announce(log ? &*log : nullptr, particles_at_start, threads);
  if (options_.restart) {
    say(format("Restart from checkpoint at t %.6g (step %lld)", time_,
               static_cast<long long>(step_)));
    parts.forget_from(next_part_);
  } else {
    parts.forget_from(0);
    write_part(parts);
    next_output_time_ = time_out_;
  }
  const std::int64_t first_step = step_;
  std::uint64_t particle_steps = 0;
  Progress progress(time_max_, rank_ == 0 && options_.progress && !options_.quiet);
  std::string reason = "finished";
  const double stop_count = case_.parameters.parts_out_max * static_cast<double>(initial_fluid_);
  std::uint64_t particles_now = particles_at_start;
  std::uint64_t clamped_reported = dt_clamped_;
  while (time_ < time_max_) {
    const double dt = step();
    warn_dt_clamped(log ? &*log : nullptr, clamped_reported);
    time_ += dt;
    ++step_;
    particle_steps += particles_now;
    particles_now -= exclude_step(log ? &*log : nullptr, parts);
    const bool output_due = time_ >= next_output_time_ * (1 - 1e-12) || time_ >= time_max_;
    if (output_due) {
      write_part(parts);
      while (next_output_time_ <= time_ * (1 + 1e-12)) next_output_time_ += time_out_;
      write_checkpoint_now();
    }
    progress.update(time_, step_, dt, particles_now);
    if (options_.max_steps > 0 && step_ - first_step >= options_.max_steps) {
      reason = "step limit";
      if (!output_due) {
        write_part(parts);
        write_checkpoint_now();
      }
      break;
    }
    if (static_cast<double>(excluded_.size()) > stop_count) {
      reason = "parts out limit";
      say(
          format("Stopping: %zu fluid particles excluded, more than the limit %.0f "
                 "(PartsOutMax/MinFluidStop)",
                 excluded_.size(), stop_count));
      if (!output_due) {
        write_part(parts);
        write_checkpoint_now();
      }
      break;
    }
    maybe_rebalance(log ? &*log : nullptr);
  }
  progress.finish();
  const double seconds = wall.seconds();

  const std::int64_t steps = step_ - first_step;
  report(log ? &*log : nullptr,
         {reason, steps, seconds, particle_steps, particles_at_start, threads});
  return {reason, steps, time_, next_part_};
}

}  // namespace sph::solver
