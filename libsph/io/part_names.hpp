#pragma once
// The names of the run directory's part files: parts/part_NNNN.h5, NNNN the index with at
// least 4 digits (docs/FORMATS.md). Every tool that writes or lists parts uses these.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

/// "part_0042.h5": 4 digits, more past 9999. `index` must not be negative.
std::string part_file_name(int index);

/// The index of a file named exactly as part_file_name() names it, or nothing (part_042.h5,
/// part_00042.h5, temporaries and other files are not parts).
std::optional<int> part_index(const std::string& file_name);

/// "floating/mk60.csv": the series the solver writes for the floating body of stored mk `mk`,
/// relative to the run directory.
std::string floating_series_name(int mk);

/// The floating bodies' series in RUNDIR/floating (files named as floating_series_name()
/// names them), as (mk, path) sorted by mk; empty when there are none.
std::vector<std::pair<int, std::string>> floating_series_files(const std::string& rundir);

}  // namespace sph
