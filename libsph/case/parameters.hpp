#pragma once
// <execution><parameters>: the solver's run-time options, by DualSPHysics key.

#include <map>
#include <string>

namespace sph {

struct Parameters {
  int save_pos_double = 0;
  int step_algorithm = 2;  ///< 1 Verlet, 2 Symplectic
  int verlet_steps = 40;
  int kernel = 2;           ///< 1 cubic spline, 2 Wendland
  int visco_treatment = 1;  ///< 1 artificial, 2 laminar+SPS, 3 laminar
  double visco = 0.01;
  double visco_bound_factor = 1;
  int density_dt = 0;  ///< 0 none, 1 Molteni, 2 Fourtakas, 3 Fourtakas full
  double density_dt_value = 0.1;
  int shifting = 0;        ///< 0 none, 1 no shift near boundaries, 2 none near fixed ones, 3 full
  double shift_coef = -2;  ///< A in dr = A h |v| dt grad C (negative)
  double shift_tfs = 0;    ///< free-surface threshold on div r (0: no detection)
  double coef_dt_min = 0.05;
  double dt_ini = 0;    ///< 0: computed from h / cs
  double dt_min = 0;    ///< 0: coef_dt_min * h / cs
  double dt_fixed = 0;  ///< 0: variable dt
  std::string dt_fixed_file = "NONE";
  int dt_all_particles = 0;
  double time_max = 1.0;
  double time_out = 0.01;
  double parts_out_max = 1.0;  ///< fraction of fluid particles allowed to leave before stopping
  double rhop_out_min = 700;
  double rhop_out_max = 1300;
  int rigid_algorithm = 1;
  double ft_pause = 0;
  int boundary = 1;           ///< 1 DBC, 2 mDBC (English et al. 2022)
  int slip_mode = 1;          ///< mDBC boundary velocity: 1 the wall's, 2 no-slip, 3 free slip
  double mdbc_threshold = 0;  ///< mDBC: least kernel sum at the ghost node to correct
  int no_penetration = 0;     ///< mDBC: 1 stops fluid moving into a wall closer than dp/4

  /// The keys as read (or defaulted), with their values as text, for the resolved case.xml.
  std::map<std::string, std::string> given;
};

}  // namespace sph
