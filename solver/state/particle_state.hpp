#pragma once
// The particles a rank works on, as a structure of arrays: its own particles first
// (rows [0, owned)), halo copies from other ranks after them (rows [owned, size())). On one
// rank there is no halo. Hot fields of the interaction loop (pos, vel, rho, type) are apart
// from cold ones (id, mk); arrays a run does not need stay empty.

#include <cstdint>
#include <span>
#include <vector>

#include "core/scratch_arena.hpp"
#include "io/particle_arrays.hpp"
#include "solver/state/particle_fields.hpp"

namespace sph::solver {

struct ParticleState {
  std::uint64_t owned = 0;  ///< rows owned by this rank; the rest are halo

  // One array per field of SPH_PARTICLE_FIELDS (solver/state/particle_fields.hpp): pos (x y z
  // per particle), vel (3), rho, type (ParticleType codes), id, mk; the integrator history
  // pos_prev, vel_prev, rho_prev (allocated by the integrator that needs it); tau (laminar +
  // SPS: tau / rho of the last pass, read by the next; the halo carries it); normal (mDBC: the
  // vector from each owned particle to its ghost node; migration carries it, the halo only
  // when Halo::carry asks); trace (diagnostics).
#define SPH_FIELD_MEMBER(member, T, width, name, roles) std::vector<T> member;
  SPH_PARTICLE_FIELDS(SPH_FIELD_MEMBER)
#undef SPH_FIELD_MEMBER

  /// Whether field `f` is held (its array live; it may be empty on a rank with no particle).
  /// The particle files' columns always are. The set is the same on every rank of a run.
  bool has(Field f) const {
    return (field_roles(f) & kFileColumn) != 0 || live_[static_cast<int>(f)];
  }
  void set_has(Field f, bool on) {
    live_[static_cast<int>(f)] = on;
  }

  std::uint64_t size() const {
    return id.size();
  }
  /// Removes the halo rows (rows >= owned) of the fields a halo carries.
  void drop_halo();

  /// Reorders every allocated array so that new row k holds old row order[k], each array in
  /// place through a gather buffer from `scratch`.
  void permute(std::span<const std::uint32_t> order, ScratchArena& scratch);
  /// Same, with a buffer of its own.
  void permute(std::span<const std::uint32_t> order);
  /// Keeps the rows whose `keep` flag is set, in order.
  void compact(std::span<const std::uint8_t> keep);
  /// Drops the halo and reorders the owned rows by id, every id being below `id_end` (the
  /// writers of one rank then read the rows as they are, with no copy). Throws when an id is
  /// not below id_end or appears twice. Scratch (4 bytes per id and per row) from `scratch`.
  void put_in_id_order(std::uint64_t id_end, ScratchArena& scratch);
  /// Same, with scratch of its own.
  void put_in_id_order(std::uint64_t id_end);
  /// Bytes held by the arrays (capacity).
  std::uint64_t bytes() const;

 private:
  std::array<bool, kFieldCount> live_{};
};

/// The particles of a run-directory file as a state (owned = all).
ParticleState state_from_arrays(ParticleArrays&& a);
/// The inverse: the particle fields of `s` moved out, every row as it is (drop_halo() first
/// for the owned rows alone).
ParticleArrays take_arrays(ParticleState&& s);
/// The particle fields of a state without halo (drop_halo() first), moved into rows() for a
/// writer and moved back when the loan ends: a writer reads the state without a copy.
class LentArrays {
 public:
  explicit LentArrays(ParticleState& s);
  ~LentArrays();
  LentArrays(const LentArrays&) = delete;
  LentArrays& operator=(const LentArrays&) = delete;
  const ParticleArrays& rows() const { return rows_; }

 private:
  ParticleState& s_;
  ParticleArrays rows_;
};

/// The owned particles in id order, as written to part files.
ParticleArrays arrays_in_id_order(const ParticleState& s);

/// The derivatives an interaction pass produces for each row.
struct Derivatives {
  std::vector<float> ace;   ///< dv/dt, 3 per particle (gravity included for fluid)
  std::vector<float> drho;  ///< drho/dt
  float max_ace = 0;        ///< max |ace| over fluid particles (force condition on dt)
  float max_visc = 0;       ///< max over pairs of h |v.r| / (r^2 + eta^2) (viscous condition)
  /// With track_cost, each row's work in the last pass: its neighbours within the support plus
  /// an eighth of the candidates it examined (the load balancer's measured cost).
  bool track_cost = false;
  std::vector<std::uint32_t> candidates;
  /// With SPS viscosity (with_tau), each row's tau / rho from this pass's velocity gradient,
  /// 6 per row (ParticleState::tau), for the next pass.
  bool with_tau = false;
  std::vector<float> tau;
  /// With shifting (with_shift), 4 per row for fluid rows: the concentration gradient
  /// grad C = sum_b (m_b / rho_b) grad_a W_ab (x y z) and the divergence of position
  /// div r = -sum_b (m_b / rho_b) r_ab . grad_a W_ab, or kShiftBlocked in its place where a
  /// neighbour stops the shift (Parameters::shifting 1 and 2); zero for boundary rows.
  /// shifting_displacement() turns the first three into the row's displacement.
  static constexpr float kShiftBlocked = -1.0f;
  bool with_shift = false;
  std::vector<float> shift;
  void resize(std::uint64_t n) {
    ace.assign(3 * n, 0.0f);
    drho.assign(n, 0.0f);
  }
  /// Before the first computation of a pass over n rows: zeroes and resets the maxima.
  void begin_pass(std::uint64_t n) {
    resize(n);
    if (track_cost) candidates.assign(n, 0);
    if (with_tau) tau.assign(6 * n, 0.0f);
    if (with_shift) shift.assign(4 * n, 0.0f);
    max_ace = 0;
    max_visc = 0;
  }
};

}  // namespace sph::solver
