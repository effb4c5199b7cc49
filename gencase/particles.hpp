#pragma once
// Turns the drawn node grid into the particles of initial.h5.

#include <map>
#include <vector>

#include "case/case_def.hpp"
#include "gencase/node_grid.hpp"
#include "io/particle_arrays.hpp"

namespace sph::gencase {

/// A run of particles with one mk: rows [begin, begin + count).
struct MkBlock {
  ParticleType type = ParticleType::kFixed;
  int mk_local = 0;      ///< mkbound or mkfluid
  std::uint16_t mk = 0;  ///< stored mk
  std::uint64_t begin = 0;
  std::uint64_t count = 0;
};

struct GeneratedParticles {
  ParticleArrays arrays;
  std::vector<MkBlock> blocks;
  std::array<std::uint64_t, kParticleTypeCount> counts{};
  Vec3 lower{}, upper{};  ///< bounds of all particles
  FluidExtent fluid;
};

/// The particles of every non-empty node, ordered by type (fixed, moving, floating, fluid),
/// then mk, then position (z, then y, then x); ids 0..N-1 in that order. Velocity zero;
/// density is set by set_initial_density.
GeneratedParticles collect_particles(const NodeGrid& grid, const CaseDef& c);

/// Initial density per <rhopgradient>:
/// 1: rho0; 2: hydrostatic below the top fluid particle of the same vertical column;
/// 3: hydrostatic below the highest fluid particle. Hydrostatic means the Tait equation
/// inverted for P = rho0 |g| depth: rho = rho0 (1 + rho0 |g| depth / B)^(1/gamma), the depth
/// taken from the free surface half a spacing above the top particle's centre (each particle
/// stands for a cube of water dp wide), so the initial state carries the water's weight.
/// Boundary particles (modes 2 and 3) take the same hydrostatic density as the water beside
/// them: below the top fluid particle of their column, or of the highest fluid particle where
/// their column holds no fluid (side walls); rho0 above it. A wall that starts at rho0 under
/// a hydrostatic fluid gives no pressure at first, so the water sinks into it before the wall
/// has compressed enough to hold it (dynamic boundary condition).
void set_initial_density(GeneratedParticles& p, const NodeGrid& grid, const CaseDef& c,
                         const ResolvedConstants& k);

}  // namespace sph::gencase
