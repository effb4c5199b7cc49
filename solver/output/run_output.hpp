#pragma once
// What a run writes into its run directory (docs/FORMATS.md): parts/part_NNNN.h5 at each
// output time and the parts.xdmf index over them, parts/excluded.h5, the checkpoint, run.log
// and run.json. Every file appears under its final name only when complete.
//
// In parallel (an IoComm over the solver's ranks) the part, checkpoint and excluded files are
// written together through MPI-IO: every rank calls the same functions in the same order, each
// passing its slab of the rows (rows in id order, slabs tiling the file in rank order); errors
// reach every rank together. The files hold the same bytes for any number of ranks.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "io/io_comm.hpp"
#include "io/particle_arrays.hpp"
#include "io/particle_file.hpp"
#include "solver/output/excluded.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// Writes the part files and keeps parts.xdmf in step with them. In parallel every member
/// function is collective over `comm`; rank 0 alone touches parts.xdmf and removes files.
class PartWriter {
 public:
  /// `base` holds the constants copied into every part (dim, dp, h, kernel, rho0, cs, ...).
  /// Creates RUNDIR/parts and lists the parts already there (rank 0 reads them, every rank
  /// gets the list).
  PartWriter(const std::string& rundir, const ParticleFileHeader& base,
             const IoComm& comm = IoComm::serial());
  /// Writes parts/part_NNNN.h5 (NNNN = index, 4 digits or more) with the owned particles of
  /// `s` in id order, the time and step in the header, then rewrites parts.xdmf listing every
  /// part written so far in this run directory (parts from an earlier, restarted run included).
  /// In parallel each rank's owned rows (any order) follow those of the lower ranks, so the
  /// ranks' id ranges must be in rank order.
  void write(int index, double time, std::int64_t step, const ParticleState& s);
  /// Collective: this rank's slab of the particles, rows already in id order, which are rows
  /// [offset, offset + slab.size()) of the file; the ranks' slabs tile [0, total) in rank order.
  /// The header counts per type are the sums over the ranks. parts.xdmf is written by rank 0.
  /// `extra`: datasets beside the particle columns, this rank's rows of them (the same list
  /// on every rank; part_columns() gives the state's fields of role kPart).
  void write_rows(int index, double time, std::int64_t step, const ParticleArrays& slab,
                  std::uint64_t offset, std::span<const ExtraColumn> extra = {});
  /// Rewrites parts/excluded.h5 with every particle excluded so far. In parallel every rank
  /// passes the same complete list (checked), and it is written once.
  void write_excluded(const std::vector<ExcludedParticle>& excluded);
  /// Removes parts with an index >= `first` (a restart from an earlier checkpoint overwrites
  /// them). In parallel rank 0 removes the files and every rank updates its list.
  void forget_from(int first);
  /// Part files found at construction that could not be read (one IoError message each); they
  /// are left out of parts.xdmf, and forget_from still removes them. The same on every rank.
  std::vector<std::string> unreadable_parts() const;

 private:
  std::string rundir_;
  ParticleFileHeader base_;
  IoComm comm_;
  struct Entry {
    int index;
    double time;
    std::uint64_t count;
    int dim;
    int id_bytes;  ///< stored size of `id`: 4 or 8
  };
  std::vector<Entry> entries_;
  std::vector<std::pair<int, std::string>> unreadable_;  ///< index, IoError message
  void scan_parts();          ///< fills entries_ and unreadable_ from the files (rank 0)
  void share_scan();          ///< rank 0's entries_ and unreadable_ on every rank
  void update_index() const;  ///< rank 0 rewrites parts.xdmf (removes it when no part is left)
  std::string xdmf_text() const;
};

/// The fields of role kPart that `s` holds beyond the particle files' columns, as extra
/// datasets of a part (pointing into `s`'s arrays, which must outlive them).
std::vector<ExtraColumn> part_columns(const ParticleState& s);

/// The complete state needed to continue a run bit for bit.
struct Checkpoint {
  double time = 0;
  std::int64_t step = 0;
  int next_part = 0;  ///< index of the next part file
  double next_output_time = 0;
  std::int64_t verlet_counter = 0;
  double dt_previous = 0;        ///< last dt used
  std::uint64_t dt_clamped = 0;  ///< steps where dt was raised to DtMin
  ParticleState state;           ///< owned rows (pos/vel/rho/type/id/mk and histories); see below
  std::vector<ExcludedParticle> excluded;
  /// What a step module keeps beyond the particles (StepModule::save), by module name: the
  /// same on every rank; each a root attribute "module_NAME" of doubles (none when empty).
  std::map<std::string, std::vector<double>> modules;
};

/// Writes RUNDIR/checkpoint.h5 atomically, rows in id order; the history arrays that are
/// allocated (pos_prev, vel_prev, rho_prev) are stored too.
/// Serial (the default): c.state holds every row, in any order (sorted inside).
/// Parallel (collective over `comm`): c.state holds this rank's slab, owned rows in id order,
/// which are rows [offset, offset + c.state.owned) of the file; the slabs tile the file in
/// rank order. A history array is allocated on all ranks or none (a rank without rows may
/// leave it empty). c.excluded is the same full list on every rank (checked).
/// The state's rows are written as they are when they are in id order (its arrays are lent to
/// the writer and back: c.state is unchanged, its halo dropped), through a copy otherwise.
void write_checkpoint(const std::string& rundir, const ParticleFileHeader& base, Checkpoint& c,
                      std::uint64_t offset = 0, const IoComm& comm = IoComm::serial());
inline void write_checkpoint(const std::string& rundir, const ParticleFileHeader& base,
                             Checkpoint&& c, std::uint64_t offset = 0,
                             const IoComm& comm = IoComm::serial()) {
  write_checkpoint(rundir, base, c, offset, comm);
}
/// Reads RUNDIR/checkpoint.h5, validating it; an IoError says what is wrong. `header`, when
/// given, receives the file's particle header (the constants the run was written with).
/// Serial: every row, in id order. Parallel (collective): rank r of N gets the even slab
/// [r T / N, (r + 1) T / N) of the T rows, history arrays included, with c.state.owned its
/// row count; c.excluded is read in full on every rank.
Checkpoint read_checkpoint(const std::string& rundir, ParticleFileHeader* header = nullptr,
                           const IoComm& comm = IoComm::serial());

}  // namespace sph::solver
