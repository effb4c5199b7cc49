// RUNDIR/checkpoint.h5: a particle file (rows in id order) plus what a run needs to continue
// bit for bit (docs/FORMATS.md, "Checkpoint (checkpoint.h5)"). In parallel every rank writes
// and reads its slab of the rows collectively; the scalars and the excluded table are the same
// on every rank.

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"
#include "io/particle_file.hpp"
#include "solver/output/excluded_io.hpp"
#include "solver/output/run_output.hpp"
#include "solver/output/type_counts.hpp"

namespace sph::solver {
namespace {

constexpr int kCheckpointVersion = 1;

std::string checkpoint_path(const std::string& rundir) {
  return (std::filesystem::path(rundir) / "checkpoint.h5").string();
}

/// Row permutation that puts the owned rows of `s` in id order; empty when they are in id
/// order already (the solver's case: no 8 bytes per row for an identity).
std::vector<std::uint64_t> id_order(const ParticleState& s) {
  const auto ids = s.id.begin();
  if (std::is_sorted(ids, ids + static_cast<std::ptrdiff_t>(s.owned))) return {};
  std::vector<std::uint64_t> order(s.owned);
  std::iota(order.begin(), order.end(), std::uint64_t{0});
  std::sort(order.begin(), order.end(), [&](std::uint64_t a, std::uint64_t b) { return s.id[a] < s.id[b]; });
  return order;
}

/// The integrator history arrays, in the order of the datasets.
struct HistoryFlags {
  bool pos_prev = false, vel_prev = false, rho_prev = false, tau = false, normal = false;
};

HistoryFlags allocated_history(const ParticleState& s) {
  return {!s.pos_prev.empty(), !s.vel_prev.empty(), !s.rho_prev.empty(), s.has_tau, s.has_normal};
}

/// The history arrays allocated on any rank; `problem` says when a rank with rows lacks one.
HistoryFlags history_on_any_rank(const ParticleState& s, const IoComm& comm, std::string& problem) {
  const HistoryFlags mine = allocated_history(s);
  if (!comm.parallel) return mine;
  int any[5] = {mine.pos_prev, mine.vel_prev, mine.rho_prev, mine.tau, mine.normal};
  MPI_Allreduce(MPI_IN_PLACE, any, 5, MPI_INT, MPI_MAX, comm.comm);
  const HistoryFlags all{any[0] != 0, any[1] != 0, any[2] != 0, any[3] != 0, any[4] != 0};
  // A rank without rows cannot tell an allocated empty array from none: it needs no check.
  const auto lacks = [&](bool anywhere, bool here, const char* name) {
    if (problem.empty() && anywhere && !here && s.owned > 0)
      problem = std::string(name) + " is allocated on other ranks but not on this one";
  };
  lacks(all.pos_prev, mine.pos_prev, "pos_prev");
  lacks(all.vel_prev, mine.vel_prev, "vel_prev");
  lacks(all.rho_prev, mine.rho_prev, "rho_prev");
  lacks(all.tau, mine.tau, "sps_tau");
  lacks(all.normal, mine.normal, "normal");
  return all;
}

/// True when `order` (from id_order) says the rows are in id order already.
bool is_identity(const std::vector<std::uint64_t>& order) { return order.empty(); }

/// Rows `order` of a `Width`-per-row array.
template <class T, int Width>
std::vector<T> gather(const std::vector<T>& v, const std::vector<std::uint64_t>& order) {
  std::vector<T> out(order.size() * Width);
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c = 0; c < Width; ++c) out[Width * k + c] = v[Width * order[k] + c];
  return out;
}

/// The rows of `v` in id order: `v` itself when they are (in_order), else a copy in `scratch`.
template <class T, int Width>
const T* in_id_order(const std::vector<T>& v, const std::vector<std::uint64_t>& order, bool in_order,
                     std::vector<T>& scratch) {
  if (in_order) return v.data();
  scratch = gather<T, Width>(v, order);
  return scratch.data();
}

/// Why `s` cannot be checkpointed ("" when it can): every array must hold the owned rows.
std::string check_state(const ParticleState& s) {
  const auto short_of = [&](const char* name, std::size_t got, std::size_t per_row,
                            bool optional) -> std::string {
    if ((optional && got == 0) || got >= per_row * s.owned) return {};
    return std::string(name) + " holds " + std::to_string(got) + " values, fewer than the " +
           std::to_string(per_row * s.owned) + " of " + std::to_string(s.owned) + " owned rows";
  };
  for (const std::string& problem :
       {short_of("id", s.id.size(), 1, false), short_of("type", s.type.size(), 1, false),
        short_of("mk", s.mk.size(), 1, false), short_of("pos", s.pos.size(), 3, false),
        short_of("vel", s.vel.size(), 3, false), short_of("rho", s.rho.size(), 1, false),
        short_of("pos_prev", s.pos_prev.size(), 3, true),
        short_of("vel_prev", s.vel_prev.size(), 3, true),
        short_of("rho_prev", s.rho_prev.size(), 1, true),
        short_of("sps_tau", s.tau.size(), 6, true), short_of("normal", s.normal.size(), 3, true)})
    if (!problem.empty()) return problem;
  return {};
}

/// The particle datasets' rows in id order, copied (the solver's states are in id order
/// already and are lent instead, see write_checkpoint).
ParticleArrays rows_in_order(const ParticleState& s, const std::vector<std::uint64_t>& order) {
  ParticleArrays a;
  a.id = gather<std::uint64_t, 1>(s.id, order);
  a.type = gather<std::uint8_t, 1>(s.type, order);
  a.mk = gather<std::uint16_t, 1>(s.mk, order);
  a.pos = gather<double, 3>(s.pos, order);
  a.vel = gather<float, 3>(s.vel, order);
  a.rho = gather<float, 1>(s.rho, order);
  return a;
}

/// Root attributes and datasets added to the particle file; `rows` is this rank's slab.
void write_extras(hid_t file, const Checkpoint& c, const std::vector<std::uint64_t>& order,
                  HistoryFlags history, h5::Rows rows, const IoComm& comm) {
  const ParticleState& s = c.state;
  const bool in_order = is_identity(order);
  std::vector<double> scratch_d;
  std::vector<float> scratch_f;
  h5::write_attribute(file, "checkpoint_version", H5T_STD_I32LE, H5T_NATIVE_INT,
                      &kCheckpointVersion);
  h5::write_attribute(file, "next_part", H5T_STD_I32LE, H5T_NATIVE_INT, &c.next_part);
  h5::write_attribute(file, "next_output_time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                      &c.next_output_time);
  h5::write_attribute(file, "verlet_counter", H5T_STD_I64LE, H5T_NATIVE_INT64, &c.verlet_counter);
  h5::write_attribute(file, "dt_previous", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &c.dt_previous);
  h5::write_attribute(file, "dt_clamped", H5T_STD_U64LE, H5T_NATIVE_UINT64, &c.dt_clamped);
  // A rank without rows may have an empty array where the others have one: it writes none.
  if (history.pos_prev)
    h5::write_rows(file, {"pos_prev", H5T_NATIVE_DOUBLE, 3}, H5T_IEEE_F64LE, rows,
                   in_id_order<double, 3>(s.pos_prev, order, in_order, scratch_d), comm);
  if (history.vel_prev)
    h5::write_rows(file, {"vel_prev", H5T_NATIVE_FLOAT, 3}, H5T_IEEE_F32LE, rows,
                   in_id_order<float, 3>(s.vel_prev, order, in_order, scratch_f), comm);
  if (history.rho_prev)
    h5::write_rows(file, {"rho_prev", H5T_NATIVE_FLOAT, 1}, H5T_IEEE_F32LE, rows,
                   in_id_order<float, 1>(s.rho_prev, order, in_order, scratch_f), comm);
  if (history.tau)
    h5::write_rows(file, {"sps_tau", H5T_NATIVE_FLOAT, 6}, H5T_IEEE_F32LE, rows,
                   in_id_order<float, 6>(s.tau, order, in_order, scratch_f), comm);
  // mDBC's normals under the name initial.h5 gives them: the particle reader takes them back.
  if (history.normal)
    h5::write_rows(file, {"normal", H5T_NATIVE_FLOAT, 3}, H5T_IEEE_F32LE, rows,
                   in_id_order<float, 3>(s.normal, order, in_order, scratch_f), comm);
  h5::Id group = h5::create_group(file, "excluded");
  write_excluded_table(group.get(), c.excluded, comm);
}

/// Reads the added attributes, this rank's rows `rows` of the history datasets and the whole
/// excluded table.
void read_extras(hid_t file, Checkpoint& c, h5::Rows rows, const IoComm& comm) {
  int version = 0;
  if (H5Aexists(file, "checkpoint_version") <= 0)
    throw h5::H5Failure(
        "root attribute 'checkpoint_version' is missing: a particle file, but not a checkpoint");
  h5::read_attribute(file, "checkpoint_version", H5T_INTEGER, H5T_NATIVE_INT, &version, "root ");
  if (version != kCheckpointVersion)
    throw h5::H5Failure("checkpoint_version " + std::to_string(version) +
                        " is not supported: this build reads version " +
                        std::to_string(kCheckpointVersion));
  h5::read_attribute(file, "next_part", H5T_INTEGER, H5T_NATIVE_INT, &c.next_part, "root ");
  h5::read_attribute(file, "next_output_time", H5T_FLOAT, H5T_NATIVE_DOUBLE, &c.next_output_time,
                     "root ");
  h5::read_attribute(file, "verlet_counter", H5T_INTEGER, H5T_NATIVE_INT64, &c.verlet_counter,
                     "root ");
  h5::read_attribute(file, "dt_previous", H5T_FLOAT, H5T_NATIVE_DOUBLE, &c.dt_previous, "root ");
  h5::read_attribute(file, "dt_clamped", H5T_INTEGER, H5T_NATIVE_UINT64, &c.dt_clamped, "root ");
  ParticleState& s = c.state;
  if (h5::exists(file, "pos_prev"))
    h5::read_rows(file, {"pos_prev", H5T_NATIVE_DOUBLE, 3}, {H5T_FLOAT, false, 8}, rows, s.pos_prev,
                  comm);
  if (h5::exists(file, "vel_prev"))
    h5::read_rows(file, {"vel_prev", H5T_NATIVE_FLOAT, 3}, {H5T_FLOAT, false, 4}, rows, s.vel_prev,
                  comm);
  if (h5::exists(file, "rho_prev"))
    h5::read_rows(file, {"rho_prev", H5T_NATIVE_FLOAT, 1}, {H5T_FLOAT, false, 4}, rows, s.rho_prev,
                  comm);
  if (h5::exists(file, "sps_tau")) {
    h5::read_rows(file, {"sps_tau", H5T_NATIVE_FLOAT, 6}, {H5T_FLOAT, false, 4}, rows, s.tau, comm);
    s.has_tau = true;
  }
  if (!h5::exists(file, "excluded")) throw h5::H5Failure("group 'excluded' is missing");
  h5::Id group(h5::check_id(H5Gopen2(file, "excluded", H5P_DEFAULT),
                            "cannot open group 'excluded' (is it a group?)"),
               H5Gclose);
  c.excluded = read_excluded_table(group.get(), "group 'excluded': ", comm);
}

/// Rows [r T / N, (r + 1) T / N) of the T rows, for rank r of N.
RowSlab even_slab(std::uint64_t total, int rank, int ranks) {
  // floor(r T / N) without forming r T, which can pass 2^64.
  const auto start = [&](std::uint64_t r) {
    const std::uint64_t n = static_cast<std::uint64_t>(ranks);
    return r * (total / n) + r * (total % n) / n;
  };
  const std::uint64_t first = start(rank), end = start(rank + 1);
  return {first, end - first};
}

}  // namespace

void write_checkpoint(const std::string& rundir, const ParticleFileHeader& base,
                      Checkpoint& c, std::uint64_t offset, const IoComm& comm) {
  const std::string path = checkpoint_path(rundir);
  h5::silence_errors();
  std::string problem = check_state(c.state);
  const HistoryFlags history = history_on_any_rank(c.state, comm, problem);
  problem = h5::agree(comm, problem, comm.parallel);
  if (!problem.empty()) throw IoError(path, "not written: " + problem);
  const std::vector<std::uint64_t> order = id_order(c.state);
  // Rows in id order are lent to the writer as they are (the state's own arrays, after
  // dropping the halo); others are copied into that order.
  std::optional<LentArrays> lent;
  ParticleArrays copied;
  if (is_identity(order)) {
    c.state.drop_halo();
    lent.emplace(c.state);
  } else {
    copied = rows_in_order(c.state, order);
  }
  const ParticleArrays& rows = lent ? lent->rows() : copied;
  ParticleFileHeader header = base;
  header.time = c.time;
  header.step = c.step;
  header.counts = {};
  problem = h5::agree(comm, count_types(rows.type, offset, header.counts), comm.parallel);
  const std::string lists = excluded_lists_differ(c.excluded, comm);  // the same on every rank
  if (problem.empty()) problem = lists;
  if (!problem.empty()) throw IoError(path, "not written: " + problem);
  if (comm.parallel)
    MPI_Allreduce(MPI_IN_PLACE, header.counts.data(), kParticleTypeCount, MPI_UINT64_T, MPI_SUM,
                  comm.comm);

  // The particle part goes through the particle-file writer onto the temporary name, the rest
  // is added to it there, and only the complete file is renamed onto checkpoint.h5.
  const std::string temporary = h5::shared_temporary_path(path, comm);
  try {
    write_particle_file(temporary, header, rows, offset, comm);  // throws on every rank together
  } catch (const IoError& e) {
    std::string what = e.what();
    if (what.starts_with(temporary + ": ")) what.erase(0, temporary.size() + 2);
    throw IoError(path, what);
  }
  std::string failure;
  try {
    h5::Id file = h5::open_file(temporary, true, comm);
    write_extras(file.get(), c, order, history, {header.total(), offset, rows.size()}, comm);
    h5::check(file.close(), "cannot finish the file (disk full?)");
  } catch (const h5::H5Failure& e) {
    failure = e.what();
  }
  h5::commit_collective(temporary, path, failure, comm);
}

Checkpoint read_checkpoint(const std::string& rundir, ParticleFileHeader* header,
                           const IoComm& comm) {
  const std::string path = checkpoint_path(rundir);
  int rank = 0, ranks = 1;
  if (comm.parallel) {
    MPI_Comm_rank(comm.comm, &rank);
    MPI_Comm_size(comm.comm, &ranks);
  }
  // Both validate the particle part as any particle file; an IoError names the file.
  const ParticleFileHeader h = read_particle_header(path, comm);
  const RowSlab slab = even_slab(h.total(), rank, ranks);
  Checkpoint c;
  c.time = h.time;
  c.step = h.step;
  c.state = state_from_arrays(read_particle_rows(path, slab, comm));
  std::string failure;
  try {
    h5::Id file = h5::open_file(path, false, comm);
    read_extras(file.get(), c, {h.total(), slab.offset, slab.count}, comm);
  } catch (const h5::H5Failure& e) {
    failure = e.what();
  }
  // The same file gives every rank the same verdict; agreeing also keeps them together.
  failure = h5::agree(comm, failure, false);
  if (!failure.empty()) throw IoError(path, failure);
  if (header != nullptr) *header = h;
  return c;
}

}  // namespace sph::solver
