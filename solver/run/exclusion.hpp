#pragma once
// Exclusion: the fluid particles a run takes out (a non-finite value, out of the domain, a
// density outside [RhopOutMin, RhopOutMax]), recorded with their reason, time and step for
// parts/excluded.h5 and the checkpoint; every rank keeps the whole list, in the same order
// for any number of ranks.

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "solver/output/excluded.hpp"
#include "solver/parallel/ranks.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct ExclusionRule {
  std::array<Vec3, 2> domain{};  ///< lower and upper corners (y unbounded in 2D)
  double rho_min = 0, rho_max = 0;
};

/// Takes out of `s` the owned fluid rows `rule` excludes, appending them to `out` in row order
/// with `time`, `step` and the reason; `cost`, when it holds one value per owned row (the load
/// balancer's measured cost), keeps its values with their rows.
void exclude_particles(ParticleState& s, std::vector<std::uint32_t>& cost,
                       const ExclusionRule& rule, double time, std::int64_t step,
                       std::vector<ExcludedParticle>& out);

/// Collective: the entries of `list` from `first_new` on become every rank's, sorted by id.
void share_exclusions(const Ranks& ranks, std::vector<ExcludedParticle>& list,
                      std::size_t first_new);

}  // namespace sph::solver
