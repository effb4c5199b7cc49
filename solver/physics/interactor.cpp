#include "solver/physics/interactor.hpp"

#include <cmath>

#include "solver/physics/interactor_impl.hpp"

namespace sph::solver {

void fill_hot(HotParticles& hot, const ParticleState& s, std::size_t n,
              std::span<const std::uint32_t> row_of_sorted, const Vec3& origin,
              const MaterialTable& materials, ScratchArena& scratch) {
  const MaterialArrays m = MaterialArrays::of(materials);
  if (materials.one_eos()) {
    // One equation of state (every single-phase scene).
    const TaitEos eos{materials[0].rho0, materials[0].b, materials[0].gamma};
    if (eos.gamma_is_7()) {
      const TaitEvaluator<float, true> e(eos);
      hot.fill(
          s, n, row_of_sorted, origin, [&e](std::uint8_t, float rho) { return e.pressure(rho); }, m,
          scratch);
    } else {
      const TaitEvaluator<float, false> e(eos);
      hot.fill(
          s, n, row_of_sorted, origin, [&e](std::uint8_t, float rho) { return e.pressure(rho); }, m,
          scratch);
    }
    return;
  }
  std::vector<TaitEvaluator<float, false>> e;
  for (std::size_t k = 0; k < materials.size(); ++k)
    e.emplace_back(TaitEos{materials[k].rho0, materials[k].b, materials[k].gamma});
  hot.fill(
      s, n, row_of_sorted, origin,
      [&e](std::uint8_t mat, float rho) { return e[mat].pressure(rho); }, m, scratch);
}

PhysicsConstants physics_constants(const CaseDef& c, const ResolvedConstants& k) {
  PhysicsConstants p;
  p.h = static_cast<float>(k.h);
  p.eta2 = static_cast<float>(0.01 * k.h * k.h);
  p.mass_fluid = static_cast<float>(k.massfluid);
  p.mass_bound = static_cast<float>(k.massbound);
  p.rho0 = static_cast<float>(k.rho0);
  p.cs0 = static_cast<float>(std::sqrt(k.gamma * k.b / k.rho0));
  p.b = static_cast<float>(k.b);
  p.gamma = static_cast<float>(k.gamma);
  p.gravity[0] = static_cast<float>(c.constants.gravity.x);
  p.gravity[1] = static_cast<float>(c.constants.gravity.y);
  p.gravity[2] = static_cast<float>(c.constants.gravity.z);
  p.visco = static_cast<float>(c.parameters.visco);
  p.visco_bound_factor = static_cast<float>(c.parameters.visco_bound_factor);
  p.ddt_value = static_cast<float>(c.parameters.density_dt_value);
  p.sps_smag = static_cast<float>(std::pow(0.12 * k.dp, 2));
  p.sps_blin = static_cast<float>((2.0 / 3.0) * 0.0066 * k.dp * k.dp);
  return p;
}

CellGrid interaction_grid(const CaseDef& c, const ResolvedConstants& k) {
  Vec3 lower, upper;
  for (int a = 0; a < 3; ++a) {
    lower[a] = c.domain.posmin[a].absolute;
    upper[a] = c.domain.posmax[a].absolute;
  }
  if (k.dim == 2) lower.y = upper.y = 0;
  CellGrid grid = CellGrid::covering(lower, upper, k.h, k.dim);
  grid.span = 2;
  return grid;
}

std::unique_ptr<Interactor> make_interactor(const CaseDef& c, const ResolvedConstants& k) {
  // A scene without shifting runs an instantiation without its sums and arrays.
  std::unique_ptr<Interactor> in = c.parameters.shifting != 0
                                       ? detail::make_shifting_interactor(c, k)
                                       : detail::make_interactor_for<false>(c, k);
  in->materials() = MaterialTable::standard(k.massfluid, k.massbound, k.rho0, k.b, k.gamma);
  return in;
}

}  // namespace sph::solver
