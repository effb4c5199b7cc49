#pragma once
// Where measuretool measures: points files in DualSPHysics MeasureTool's format, and the
// --point, --line and --swl options.

#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "sampling/free_surface.hpp"
#include "sampling/particle_measures.hpp"

namespace sph::measure {

/// Reads a points file of DualSPHysics MeasureTool (-points FILE). Sections, each starting
/// with a keyword line:
///
///   POINTS              then one point per line: x y z
///   POINTSLIST          then three lines: x0 y0 z0 (first point), dx dy dz (steps),
///                       nx ny nz (counts, >= 1): the points x0 + i dx, y0 + j dy, z0 + k dz,
///                       i fastest, then j, then k
///
/// Numbers are separated by blanks, commas or semicolons; '#' starts a comment; blank lines are
/// skipped; keywords are case-insensitive. Throws IoError when the file cannot be read and
/// InputError naming FILE:LINE for anything malformed.
std::vector<Vec3> read_points_file(const std::string& path);

/// "x,y,z" (--point). `option` names the option in messages. Throws InputError.
Vec3 parse_point(const std::string& text, const std::string& option = "--point");

/// "x0,y0,z0:x1,y1,z1:n" (--line): n >= 1 points evenly from the first to the second end, both
/// included (n = 1: the first end only). Throws InputError.
std::vector<Vec3> parse_line(const std::string& text);

/// A named free-surface line (--swl).
struct SwlSpec {
  std::string name;
  SurfaceLine line;
};

/// --maxz: the highest fluid particle in a column (libsph/sampling/particle_measures.hpp).
struct MaxzSpec {
  std::string name;
  MaxzColumn column;  ///< dist_limit 0: dp (the caller resolves it)
};

/// --runup: how far up a line along a slope the water reaches.
struct RunupSpec {
  std::string name;
  RunupLine line;  ///< dist_limit 0: dp (the caller resolves it)
};

/// "NAME=x0,y0,z0:x1,y1,z1[:distlimit]" (--runup): the line from below the still level up the
/// slope, particles within distlimit (default dp) of it. Throws InputError.
RunupSpec parse_runup(const std::string& text);

/// --flow: the fluid beyond a section (its normal of unit length).
struct FlowSpec {
  std::string name;
  FlowSection section;
};

/// "NAME=x,y,z:height[:distlimit]" (--maxz): the column from x,y,z up `height` metres, particles
/// within distlimit (default dp) of its axis. Throws InputError.
MaxzSpec parse_maxz(const std::string& text);

/// "NAME=x,y,z:nx,ny,nz" (--flow): the section through x,y,z with normal nx,ny,nz, the fluid
/// counted on the side the normal points to. Throws InputError.
FlowSpec parse_flow(const std::string& text);

/// "NAME=x0,y0,z0:x1,y1,z1[:step]" (--swl). Without a step, SurfaceLine::step is 0 (the caller
/// chooses, measuretool dp / 2). NAME: letters, digits, '_', '-', '.'. Throws InputError.
SwlSpec parse_swl(const std::string& text);

}  // namespace sph::measure
