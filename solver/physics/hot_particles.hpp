#pragma once
// The fields the interaction loop reads, as float arrays (one per component) refreshed before
// each pass: contiguous per neighbour range, so the pair loop vectorises. Positions are stored
// relative to the cell grid's origin, so float keeps 1e-7 of the domain size: differences are
// exact to about 1e-5 h on domains up to 100 h across a cell... in practice the relative error
// of r_ab is below 1e-6 for domains below 10^4 h.

#include <cstdint>
#include <span>

#include "core/scratch_arena.hpp"
#include "core/vec3.hpp"
#include "solver/physics/materials.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// What the pair loop reads of a neighbour besides its position, in one 32-byte record: the
/// loop takes eight neighbours' records with eight loads and transposes them into eight
/// vectors (one per field), where separate arrays would cost seven gathers.
struct alignas(32) NeighbourRecord {
  /// Each field's place among the record's eight floats (and NeighbourBuffer::field's).
  enum Field : int { kVx, kVy, kVz, kRho, kPress, kInvRho, kMass, kShiftBlock, kFields };
  float vx, vy, vz;
  float rho, press;
  float inv_rho;  ///< 1 / rho: the loop multiplies instead of dividing
  /// The particle's mass (its material's, solver/physics/materials.hpp), negative for a
  /// non-fluid particle: the loop takes the mass as |mass| and the boundary flag from the
  /// sign, both exact, so one field holds both.
  float mass;
  /// Shifting only (else 0): 1 where the particle stops the shift of a fluid particle in its
  /// support (any boundary particle with Shifting 1, a fixed one with Shifting 2, none with
  /// Shifting 3).
  float shift_block;
};
static_assert(sizeof(NeighbourRecord) == NeighbourRecord::kFields * sizeof(float));

/// The material table as the fill reads it (MaterialTable, by material index).
struct MaterialArrays {
  float signed_mass[256] = {};         ///< +mass for a fluid, -mass otherwise
  std::uint8_t accelerated[256] = {};  ///< 1 for an accelerated non-fluid material
  bool any_accelerated = false;
  static MaterialArrays of(const MaterialTable& t) {
    MaterialArrays a;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const Material& m = t[k];
      a.signed_mass[k] = static_cast<float>(m.fluid ? m.mass : -m.mass);
      a.accelerated[k] = !m.fluid && m.accelerated ? 1 : 0;
      a.any_accelerated = a.any_accelerated || a.accelerated[k];
    }
    return a;
  }
};

/// The arrays live in a ScratchArena: fill() and fill_tau() take them from the arena's open
/// scope, and they are valid until that scope ends.
struct HotParticles {
  std::span<float> x, y, z;  ///< position - origin (the first pass reads these alone)
  std::span<NeighbourRecord> rec;
  /// With an accelerated non-fluid material (MaterialTable::set_accelerated) only: 1 for the
  /// rows of such a material, whose accelerations the loop computes.
  std::span<std::uint8_t> accelerated;
  /// SPS viscosity only: tau / rho per component (xx xy xz yy yz zz), from ParticleState::tau.
  std::span<float> tau[6];

  /// Arena bytes fill() (and fill_tau() with SPS) take for n rows, alignment included, with
  /// `accelerated` when a non-fluid material is accelerated (its flags). Shifting takes none:
  /// its flag is in the records.
  static std::size_t scratch_bytes(std::size_t n, bool sps, bool accelerated = false) {
    const std::size_t a = ScratchArena::kAlignment;
    const auto aligned = [a](std::size_t bytes) { return (bytes + a - 1) / a * a; };
    return (3 + (sps ? 6 : 0)) * aligned(4 * n) + aligned(sizeof(NeighbourRecord) * n) +
           (accelerated ? aligned(n) : 0);
  }

  /// Copies the tau of the same n rows (fill_tau after fill, with the same row_of).
  void fill_tau(const ParticleState& s, std::size_t n, std::span<const std::uint32_t> row_of,
                ScratchArena& scratch) {
    const std::uint32_t* gather = row_of.empty() ? nullptr : row_of.data();
    for (auto& v : tau) v = scratch.take<float>(n);
    const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const std::size_t r = gather ? gather[k] : k;
      for (int c = 0; c < 6; ++c) tau[c][k] = s.tau[6 * r + c];
    }
  }

  /// Sets the records' shift_block for the same n rows (after fill, with the same row_of) for
  /// `mode` (Parameters::shifting, 1 to 3).
  void fill_shift(const ParticleState& s, std::size_t n, std::span<const std::uint32_t> row_of,
                  int mode) {
    const std::uint32_t* gather = row_of.empty() ? nullptr : row_of.data();
    const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const auto t = static_cast<ParticleType>(s.type[gather ? gather[k] : k]);
      const bool blocks =
          (mode == 1 && t != ParticleType::kFluid) || (mode == 2 && t == ParticleType::kFixed);
      rec[k].shift_block = blocks ? 1.0f : 0.0f;
    }
  }

  /// Copies n rows of the state, hot row k from state row row_of[k] (row k when row_of is
  /// empty). Each row's material is its Field::material when the state holds it, else its
  /// type (the standard materials, MaterialTable); `pressure(material, rho)` gives P and
  /// `m.signed_mass[material]` the record's mass. With m.accelerated, `accelerated` gets each
  /// row's flag of an accelerated non-fluid material.
  template <class Pressure>
  void fill(const ParticleState& s, std::size_t n, std::span<const std::uint32_t> row_of,
            const Vec3& origin, const Pressure& pressure, const MaterialArrays& m,
            ScratchArena& scratch) {
    const std::uint32_t* gather = row_of.empty() ? nullptr : row_of.data();
    const std::uint8_t* material = s.has(Field::material) ? s.material.data() : s.type.data();
    for (auto* v : {&x, &y, &z}) *v = scratch.take<float>(n);
    rec = scratch.take<NeighbourRecord>(n);
    accelerated = m.any_accelerated ? scratch.take<std::uint8_t>(n) : std::span<std::uint8_t>();
    const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const std::size_t r = gather ? gather[k] : k;
      const std::uint8_t mat = material[r];
      x[k] = static_cast<float>(s.pos[3 * r] - origin.x);
      y[k] = static_cast<float>(s.pos[3 * r + 1] - origin.y);
      z[k] = static_cast<float>(s.pos[3 * r + 2] - origin.z);
      rec[k] = NeighbourRecord{s.vel[3 * r],
                               s.vel[3 * r + 1],
                               s.vel[3 * r + 2],
                               s.rho[r],
                               pressure(mat, s.rho[r]),
                               1.0f / s.rho[r],
                               m.signed_mass[mat],
                               0.0f};
      if (m.any_accelerated) accelerated[k] = m.accelerated[mat];
    }
  }
};

}  // namespace sph::solver
