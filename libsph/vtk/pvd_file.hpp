#pragma once
// The ParaView collection file (partvtk's DIR/parts.pvd, measuretool's grid.pvd and
// surface.pvd, computeforces's forces.pvd) that lists a series' VTK files with their times, so
// that ParaView opens them as one time series.

#include <string>
#include <vector>

namespace sph {

struct PvdEntry {
  std::string file;  ///< relative to the .pvd file: "part_0003.vtp"
  double time = 0;   ///< simulated time [s]
};

/// The text of a VTK "Collection" file: one <DataSet timestep="T" part="0" file="F"/> per
/// entry in the order given; times are the shortest decimal text that reads back as the same
/// double.
std::string pvd_text(const std::vector<PvdEntry>& entries);

}  // namespace sph
