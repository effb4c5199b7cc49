#pragma once
// Moving particles between ranks (docs/DESIGN.md, "Parallel design"):
// - migrate(): after a position update, owned particles whose block belongs to another rank
//   move there with their whole state (integrator history included);
// - Halo: before each interaction pass, the particles of owned blocks adjacent to another
//   rank's blocks are sent there (non-blocking), so that every owned particle sees all its
//   neighbours; the second pass of a Symplectic step refreshes the same rows' pos, vel, rho;
// - redistribute_by_id(): for output, particles move to the rank holding their id range, in id
//   order, so the files' rows are the same for any number of ranks.
// On one rank every function is a cheap no-op and the single-rank path is the same code.

#include <mpi.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "solver/parallel/decomposition.hpp"
#include "solver/state/particle_records.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// Collective: throws Error on every rank when the ranks do not hold the same fields (the
/// records between ranks are laid out from them), naming the fields held on some ranks only.
void require_same_fields(const ParticleState& s, MPI_Comm comm);

/// What migrate() did on this rank.
struct MigrationCount {
  std::uint64_t sent = 0, received = 0;
};

/// Moves every owned row of `s` whose block is owned by another rank to that rank (any rank:
/// a particle that crossed two subdomains in one step goes straight to the right one).
/// Collective. Rows that stay keep their order; arrivals follow, by source rank then the
/// sender's order. `s` must hold no halo rows.
MigrationCount migrate(ParticleState& s, Decomposition& d, MPI_Comm comm);

/// The halo of one time step.
class Halo {
 public:
  explicit Halo(MPI_Comm comm);

  /// Finds, for the owned rows of `s` (sorted, no halo rows yet), which rows other ranks
  /// need and which rows are interior (every adjacent block owned here). Collective (it
  /// exchanges the counts).
  void plan(const ParticleState& s, Decomposition& d);
  /// With several ranks: the owned rows whose neighbours all lie in owned blocks, in row order
  /// (on one rank every row is interior and the lists below stay empty: nothing to build).
  const std::vector<std::uint32_t>& interior_rows() const { return interior_; }
  /// 1 for owned rows near another rank's blocks (their blocks touch a foreign block).
  const std::vector<std::uint8_t>& border() const { return border_; }
  /// 1 for owned rows that a border row may have as a neighbour (their blocks lie within two
  /// blocks of a foreign block): with the halo, what the border pass needs.
  const std::vector<std::uint8_t>& near_border() const { return near_; }

  /// Starts sending the planned rows' fields of role kHaloFull that the state holds (pos, vel,
  /// rho, type, id; tau with SPS viscosity), and those carry() adds, and receiving the others'.
  void post_full(const ParticleState& s);
  /// The full exchange carries field `f` too, when the state holds it (the no-penetration
  /// condition reads the halo's mDBC normals).
  void carry(Field f, bool on) {
    std::erase(carried_, f);
    if (on) carried_.push_back(f);
  }
  /// Waits for post_full's messages and appends the received particles to `s` as halo rows
  /// (rows [owned, owned + halo_size())), by source rank. Returns the seconds spent waiting.
  double finish_full(ParticleState& s);
  /// Starts sending the same rows' fields of role kHaloRefresh again (after the predictor):
  /// pos, vel, rho (and tau).
  void post_refresh(const ParticleState& s);
  /// Waits and overwrites the halo rows of `s` in place. Returns the seconds spent waiting.
  double finish_refresh(ParticleState& s);
  /// True when every message posted last has arrived (does not wait).
  bool arrived();

  std::uint64_t halo_size() const { return recv_total_; }
  std::uint64_t sent_rows() const { return send_total_; }
  std::uint64_t bytes_sent_last() const { return bytes_sent_last_; }
  /// Ranks this rank sends to or receives from this step.
  int neighbour_ranks() const;

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::vector<std::vector<std::uint32_t>> send_rows_;  ///< per destination rank
  std::vector<int> recv_count_;                        ///< per source rank
  std::uint64_t recv_total_ = 0, send_total_ = 0, bytes_sent_last_ = 0;
  std::vector<std::uint32_t> interior_;
  std::vector<std::uint8_t> border_, near_;
  std::vector<unsigned char> send_buf_, recv_buf_;
  std::vector<MPI_Request> requests_;
  std::vector<Field> carried_;
  // The ranks other than this one adjacent to a block: cached until the partition changes.
  std::unordered_map<std::uint64_t, std::vector<int>> foreign_;
  std::unordered_map<std::uint64_t, bool> near_block_;
  bool near_foreign(std::uint64_t block, Decomposition& d);
  int cached_partition_ = -1;
  const std::vector<int>& foreign_ranks(std::uint64_t block, Decomposition& d);
  void post(const ParticleState& s, bool full);
  RecordLayout layout(const ParticleState& s, bool full) const;
  RecordLayout layout_;  ///< the records of the exchange posted last
};

/// The owned particles of `s`, with the fields it holds whose roles meet `roles` (kMigrated:
/// all, for a checkpoint; kPart: those of the part files), moved to the rank that holds their
/// id range: rank r of N gets ids [r id_end / N, (r + 1) id_end / N), sorted by id. `offset`
/// receives the first row of this rank's slab in the id-ordered file. `s` itself is
/// unchanged. Collective.
ParticleState redistribute_by_id(const ParticleState& s, std::uint64_t id_end, MPI_Comm comm,
                                 std::uint64_t* offset, unsigned roles = kMigrated);

}  // namespace sph::solver
