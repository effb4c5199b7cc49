#pragma once
// The fluid's force and moment on sets of boundary particles: the force gauges of the run
// (<special><gauges><force>) and computeforces on saved parts, one function for both.
//
// A boundary particle a of an accelerated material (MaterialTable::set_accelerated) gets from
// the pair loop a_a, the fluid's force per unit mass on it with the same pair terms the fluid
// particles see (solver/physics/interaction.hpp, body_acceleration), gravity excluded. The load
// on a set of boundary particles is then
//   F = sum_a m_a a_a,   M = sum_a (x_a - p) x m_a a_a
// about a point p: minus the force the set exerts on the fluid, exactly (DualSPHysics's
// ComputeForces, eq. 48 of Dominguez et al. 2022, sums the same). In 2D the particle masses are
// per metre of width, so F is in N/m and M in N m/m.
//
// The sums go through ExactSum (solver/floating/exact_sum.hpp): the same bits for any number of
// ranks and threads and any order of the rows, so a part read back by computeforces gives the
// run-time gauge's numbers.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/physics/materials.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// A list of boundary mk as the case names them (mkbound): comma-separated values and inclusive
/// ranges, "1,3-5" (blanks around an item allowed), each 0 to the largest a stored mk can hold
/// with `mkfluid_count` fluid mk. Fills `out` (sorted, no repeats) and returns "", or returns
/// the problem: "'x' is not a boundary mk (0 to N)", "the range '3-1' runs backwards". The
/// force gauge's <target mkbound> and computeforces's --mkbound.
std::string parse_mkbound_list(const std::string& text, int mkfluid_count, std::vector<int>& out);

/// One set of boundary particles and the point its moment is taken about.
struct LoadTarget {
  std::vector<std::uint16_t> mk;  ///< stored mk (sorted, no repeats)
  Vec3 point;                     ///< moments about this point [m]
};

struct WallLoad {
  Vec3 force, moment;
  std::uint64_t particles = 0;  ///< rows summed, over all ranks
};

/// The load on each target from the owned rows of `s` (rows [0, s.owned)) with accelerations
/// `ace` (3 per row, from a pass in which the targets' materials were accelerated), masses from
/// `materials` (by Field::material when held, else by type). Collective.
std::vector<WallLoad> sum_wall_loads(const ParticleState& s, std::span<const float> ace,
                                     const MaterialTable& materials,
                                     std::span<const LoadTarget> targets, const Ranks& peers);

/// The materials the particles of `mk` (stored mk) have among the owned rows of `s`, over all
/// ranks, sorted; `types` gets the particle types seen (a bit per ParticleType code). Collective.
std::vector<std::uint8_t> materials_of_mk(const ParticleState& s, const MaterialTable& materials,
                                          std::span<const std::uint16_t> mk, const Ranks& peers,
                                          unsigned* types);

}  // namespace sph::solver
