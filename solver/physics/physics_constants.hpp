#pragma once
// The constants the interaction loop reads, in the precision it computes in.

namespace sph::solver {

struct PhysicsConstants {
  float h = 0;
  float eta2 = 0;  ///< 0.01 h^2: keeps the 1/r^2 terms finite
  /// The case's particle masses. The pair loop does not read these: it reads each
  /// neighbour's mass from its record, filled from the material table
  /// (solver/physics/materials.hpp), which make_interactor builds from the same masses.
  float mass_fluid = 0;
  float mass_bound = 0;
  float rho0 = 1000;
  float cs0 = 0;  ///< speed of sound at rho0
  float b = 0;    ///< Tait B
  float gamma = 7;
  float gravity[3] = {0, 0, -9.81f};
  float visco = 0;  ///< alpha (artificial) or kinematic viscosity nu (laminar)
  float visco_bound_factor = 1;
  float ddt_value = 0.1f;  ///< delta of the density diffusion term
  float sps_smag = 0;      ///< SPS: (Cs dp)^2, Smagorinsky constant Cs = 0.12, filter width dp
  float sps_blin = 0;      ///< SPS: (2/3) CI dp^2, CI = 0.0066 (Blin et al. 2003)
};

}  // namespace sph::solver
