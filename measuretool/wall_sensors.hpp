#pragma once
// --wall: pressure sensors on a structure's face, placed from its boundary particles, and
// --peaks: each point's peak pressure, raw and low-pass filtered.
//
// A wall's sensors: for every fixed boundary particle of the mkbound whose normal (the vector
// to its ghost node that gencase writes for mDBC, twice the particle's distance to the
// boundary surface, pointing into the fluid) is at most 1.5 dp long (the layer next to the
// surface), the point x_b + n / 2 + offset n / |n|: on the surface, moved `offset` into the
// fluid. The kernel of a point on the surface is half in the wall; an offset of dp/2 or more
// puts more of it in the water (the interpolation is Shepard-corrected over the fluid only).

#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "measuretool/measure_run.hpp"

namespace sph::measure {

struct WallSpec {
  int mkbound = 0;
  double offset = -1;  ///< [m]; < 0: dp / 2
};

/// "MKBOUND[:offset]" (--wall). Throws InputError.
WallSpec parse_wall(const std::string& text);

/// The sensors of `w` in RUNDIR (case.xml for the mk, initial.h5 for the particles and their
/// normals), in particle-id order. Throws InputError when the mk has no fixed particle next to
/// the surface, IoError when initial.h5 holds no normals (a case without mDBC: gencase writes
/// them for Boundary 2).
std::vector<Vec3> wall_sensors(const std::string& rundir, const WallSpec& w,
                               const std::string& text);

/// Per point: the largest pressure over the parts, raw and after a centred moving average of
/// `window` seconds over the parts' series (each part's value replaced by the mean of the parts
/// within window / 2 of it), with their times; NaN values (no water) are left out. CSV:
/// point,x [m],y [m],z [m],peak [Pa],at [s],filtered peak [Pa],at [s].
std::string peaks_csv(const MeasureSeries& s, const std::vector<Vec3>& points, double window);

}  // namespace sph::measure
