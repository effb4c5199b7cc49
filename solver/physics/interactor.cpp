#include "solver/physics/interactor.hpp"

#include <cmath>

#include "solver/physics/interactor_impl.hpp"

namespace sph::solver {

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
  if (c.parameters.shifting != 0) return detail::make_shifting_interactor(c, k);
  return detail::make_interactor_for<false>(c, k);
}

}  // namespace sph::solver
