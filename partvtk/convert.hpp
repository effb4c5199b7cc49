#pragma once
// partvtk's work: the selected parts of a run directory to DIR/part_NNNN.vtp, DIR/parts.pvd
// and (on request) DIR/excluded.vtp and the floating bodies' DIR/bodies_NNNN.vtp, DIR/bodies.pvd.
// Every input check runs before the first file is written; the .vtp files are written under
// temporary names and renamed only when every one of them is complete, so a failure or an
// interruption leaves no file under a final name.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "partvtk/bodies.hpp"
#include "partvtk/part_series.hpp"
#include "partvtk/selection.hpp"
#include "partvtk/vtp_file.hpp"

namespace sph::partvtk {

struct ConvertOptions {
  std::string rundir;
  std::string outdir;  ///< empty: RUNDIR/vtk
  ParticleSelection selection;
  VarSet vars;
  std::optional<int> first, last;  ///< part indices, inclusive
  bool excluded = false;           ///< also write excluded.vtp from parts/excluded.h5
  bool bodies = false;             ///< also write each part's floating bodies as boxes (bodies.hpp)
  Compressor compressor = Compressor::kZlib;
  int threads = 0;  ///< OpenMP threads; 0: all cores (fewer when memory is short)
  /// When set and it becomes true, the parts not yet started are skipped, the temporaries
  /// removed and the report says `interrupted` (for SIGINT).
  const std::atomic<bool>* stop = nullptr;
};

/// One part as converted.
struct ConvertedPart {
  PartFile part;
  double time = 0;
  std::uint64_t particles = 0;  ///< rows in the part file
  std::uint64_t written = 0;    ///< points in the .vtp (the selection)
};

struct ConvertReport {
  std::string outdir;
  std::vector<ConvertedPart> parts;  ///< in index order
  std::uint64_t points = 0;          ///< summed over the parts
  bool excluded_written = false;
  bool excluded_file_found =
      false;  ///< parts/excluded.h5 existed (the solver writes it at the first exclusion)
  std::uint64_t excluded_points = 0;
  std::size_t bodies = 0;  ///< floating bodies per bodies_NNNN.vtp (0: --bodies not asked)
  int threads = 1;
  bool interrupted = false;
};

/// Called after each part, one call at a time: parts done so far, parts in all, that part.
using ProgressFn = std::function<void(std::size_t, std::size_t, const ConvertedPart&)>;

/// Converts as described at the top of this file. Throws InputError for a bad selection (no
/// part in --first/--last, no particle in --types/--mk, missing run directory or parts) and
/// IoError for a file that cannot be read or written.
ConvertReport convert_run(const ConvertOptions& options, const ProgressFn& progress = {});

}  // namespace sph::partvtk
