#pragma once
// What a measuretool run measures and writes: the options after parsing.

#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "measuretool/points_input.hpp"
#include "sampling/sample_types.hpp"

namespace sph::measure {

/// The interpolated variables written per point (--vars).
struct VarSet {
  bool vel = false;    ///< velocity x, y, z [m/s]
  bool rho = false;    ///< density [kg/m^3]
  bool press = false;  ///< pressure [Pa]
  bool mass = false;   ///< interpolated mass [kg]
  bool kcorr = false;  ///< kernel sum [-]

  bool any() const { return vel || rho || press || mass || kcorr; }
};

/// "vel,rho,press,mass,kcorr" in any order and subset, or "all". Throws InputError naming the
/// unknown variable.
VarSet parse_vars(const std::string& text);

/// "fluid", "bound" (fixed, moving and floating), "fixed", "moving", "floating" or "all",
/// comma-separated. Throws InputError naming the unknown type.
TypeMask parse_types(const std::string& text);

/// Everything a run needs (docs/TOOLS.md, measuretool).
struct MeasureOptions {
  std::string rundir;
  std::vector<Vec3> points;  ///< --points, --point and --line, in the order given
  VarSet vars;
  double kclimit = 0.5;
  TypeMask types = kFluidTypes;
  std::vector<SwlSpec> swl;
  std::vector<MaxzSpec> maxz;    ///< --maxz columns
  std::vector<FlowSpec> flow;    ///< --flow sections
  std::vector<RunupSpec> runup;  ///< --runup lines
  std::string grid;       ///< --grid's text ("" for none), parsed once the dimension is known
  std::string grid_out;   ///< --grid-out folder
  double iso_level = -1;  ///< --isosurface's kernel sum (< 0: none)
  double swl_coef = 0;    ///< mass limit / m_fluid; 0: 0.5 in 3D, 0.4 in 2D
  std::optional<long> first, last;
  std::string csv;            ///< "" for none
  std::string vtk_dir;        ///< "" for none
  std::string plot;           ///< "" for none
  std::string bodies_plot;    ///< the floating bodies' series as a PNG; "" for none
  std::string dummy = "nan";  ///< written in the CSV for values with kcorr < kclimit
  int threads = 0;            ///< 0: all cores
  bool quiet = false;
};

/// Checks the options together (something to measure, something to write, names unique,
/// output folders present); throws InputError or IoError before any part is read.
void check_options(const MeasureOptions& o);

}  // namespace sph::measure
