#pragma once
// The normals of the modified dynamic boundary condition (mDBC, English et al. 2022): for each
// boundary particle, the vector to its ghost node, the mirror image of the particle in the
// boundary surface.

#include <array>

#include "case/case_def.hpp"
#include "gencase/node_grid.hpp"
#include "gencase/particles.hpp"

namespace sph::gencase {

/// What compute_boundary_normals() found (for the report).
struct NormalsReport {
  std::uint64_t wet_nodes = 0;    ///< lattice nodes fluid can reach
  std::uint64_t with_normal = 0;  ///< boundary particles given a normal
  std::uint64_t without = 0;      ///< boundary particles beyond reach of any wet node
  std::uint64_t moving = 0;       ///< moving boundary particles among them
  /// Boundary layers a flat wall needs so that the support of a fluid particle dp/2 off its
  /// surface holds boundary particles to within dp/2 of its edge, ceil(2h/dp - 3/2) (a layer
  /// further out lies where the kernel is under 1 % of its centre value): 2 in 2D and 3D at
  /// coefh 1, 3 in 2D at coefh 1.5.
  int layers_needed = 0;
  /// Particles of a wall's fluid-facing layer (normal dp along an axis) with fewer boundary
  /// nodes than layers_needed behind them: walls the fluid can be pushed through under mDBC,
  /// which gives the wall the fluid's pressure and no more.
  std::uint64_t thin_wall = 0;
  /// Wet lattice nodes in a slot narrower than the kernel support (2h) between a moving
  /// boundary and another boundary of a different mk, along an axis (a paddle's foot drawn
  /// above the bed, a gate short of its sill): the moving body pumps water through it under
  /// mDBC. The first such node (lowest lattice index), the slot's width in nodes and the two
  /// mkbounds (the moving one first) are kept for the message.
  std::uint64_t moving_slot_nodes = 0;
  Vec3 slot_at{};
  int slot_width = 0;
  int slot_mkbound[2] = {0, 0};
};

/// Fills p.arrays.normal (3 floats per particle) from the drawn lattice.
///
/// The wet region is the set of lattice nodes that hold fluid, or are empty and joined to a
/// fluid node by steps along the axes through fluid or empty nodes inside the simulation
/// domain [domain[0], domain[1]]: the water of a tank and the air above it, not the inside of a
/// closed obstacle nor what lies outside the domain. Each node stands for a cube (a square in
/// 2D) of side dp, so the boundary surface is where boundary cubes meet wet ones, dp/2 beyond
/// the boundary's outer layer. A boundary particle's normal is twice the vector from it
/// to the nearest point of the union of the wet cubes, searched within `reach` (the kernel
/// support: a particle further from every wet node never sees fluid and keeps a zero normal).
/// Where several nearest points lie at the same distance (a particle of a convex edge or
/// corner, equally near the faces that meet there) their offsets add up: the ghost node is the
/// particle's mirror image through the edge or corner. On a flat wall the particle k layers deep
/// gets 2 (k + 1/2) dp along the wall's normal; in a concave corner the normal points to the
/// corner of the wet region, at a convex one away from the solid's corner. Moving boundaries
/// get normals as drawn (at t = 0); the solver turns them with the motion. The nodes a moving
/// boundary stands on at t = 0 count as wet for the particles of every other mk (the body
/// moves off them and the water takes its place): the bed under a paddle faces up, like the
/// rest of the bed, not towards the paddle's front or down through the bed. A layer as near the
/// wet region on two opposite sides (the middle of a thin plate wet on both) gets a zero
/// normal: it keeps the dynamic boundary condition. Slots next to moving boundaries are counted
/// (NormalsReport::moving_slot_nodes).
NormalsReport compute_boundary_normals(GeneratedParticles& p, const NodeGrid& grid,
                                       const CaseDef& c, const std::array<Vec3, 2>& domain,
                                       double reach);

}  // namespace sph::gencase
