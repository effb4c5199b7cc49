#pragma once
// The floating bodies as oriented boxes for ParaView (partvtk --bodies): each body's state at a
// part's time from RUNDIR/floating/mkMK.csv (the solver writes a row at every output), and the
// box in the body's own frame that holds its particles in that part.

#include <vtkSmartPointer.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/rotation.hpp"
#include "core/vec3.hpp"
#include "io/particle_arrays.hpp"

class vtkPolyData;

namespace sph::partvtk {

/// One row of floating/mkMK.csv: what the box needs.
struct BodyState {
  int mk = 0;
  double time = 0;
  Vec3 centre, vel, omega;
  Quaternion q;  ///< orientation: body frame to world (core/rotation.hpp)
};

/// A body's rows in file order, and the file they came from.
struct BodySeries {
  std::string path;
  std::vector<BodyState> rows;
};

/// The series of RUNDIR/floating/mk*.csv by mk. Throws InputError when the folder holds none
/// (the run has no floating body) and IoError for a file that cannot be read, lacks a column
/// or holds a row that is not numbers (file and line named).
std::map<int, BodySeries> read_body_series(const std::string& rundir);

/// Each body's state at exactly `time` (the last row at that time, so that a restart's rewritten
/// rows win). Throws InputError naming the file and `part_name` when a body has no row then.
std::vector<BodyState> bodies_at(const std::map<int, BodySeries>& series, double time,
                                 const std::string& part_name);

/// The bodies as poly data: per body 8 points and 6 outward quads, the box in the body's frame
/// (axes rotated by q from the world's) that holds the body's particles of `a` grown by dp/2
/// (each particle stands for a cube of side dp). Point array vel (float64 x 3): the rigid
/// velocity v + w x (p - c) at each corner; cell array mk (uint16). Throws InputError naming
/// `part_name` when a body has no particle in `a`.
vtkSmartPointer<vtkPolyData> bodies_polydata(const ParticleArrays& a,
                                             const std::vector<BodyState>& bodies, double dp,
                                             const std::string& part_name);

}  // namespace sph::partvtk
