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
#include "solver/parallel/ranks.hpp"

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
  std::sort(order.begin(), order.end(),
            [&](std::uint64_t a, std::uint64_t b) { return s.id[a] < s.id[b]; });
  return order;
}

/// The fields with a dataset of their own in the checkpoint (role kCheckpoint), by Field:
/// whether each is allocated.
using HistoryFlags = std::array<bool, kFieldCount>;

HistoryFlags allocated_history(const ParticleState& s) {
  HistoryFlags h{};
  for_each_field(s, [&](auto def, const auto& v) {
    if (def.roles & kCheckpoint) h[static_cast<int>(def.field)] = s.has(def.field) || !v.empty();
  });
  return h;
}

/// The history arrays allocated on any rank; `problem` says when a rank with rows lacks one.
HistoryFlags history_on_any_rank(const ParticleState& s, const IoComm& comm, std::string& problem) {
  const HistoryFlags mine = allocated_history(s);
  if (!comm.parallel) return mine;
  std::array<int, kFieldCount> any{};
  for (int k = 0; k < kFieldCount; ++k) any[k] = mine[k];
  Ranks::of(comm).max(std::span<int>(any));
  HistoryFlags all{};
  // A rank without rows cannot tell an allocated empty array from none: it needs no check.
  for (int k = 0; k < kFieldCount; ++k) {
    all[k] = any[k] != 0;
    if (problem.empty() && all[k] && !mine[k] && s.owned > 0)
      problem = std::string(kFieldNames[k]) + " is allocated on other ranks but not on this one";
  }
  return all;
}

/// True when `order` (from id_order) says the rows are in id order already.
bool is_identity(const std::vector<std::uint64_t>& order) {
  return order.empty();
}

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
const T* in_id_order(const std::vector<T>& v, const std::vector<std::uint64_t>& order,
                     bool in_order, std::vector<T>& scratch) {
  if (in_order) return v.data();
  scratch = gather<T, Width>(v, order);
  return scratch.data();
}

/// Why `s` cannot be checkpointed ("" when it can): every array must hold the owned rows (the
/// optional ones, when they hold anything).
std::string check_state(const ParticleState& s) {
  std::string problem;
  for_each_field(s, [&](auto def, const auto& v) {
    const bool optional = (def.roles & kFileColumn) == 0;
    if (!problem.empty() || (optional && v.empty()) || v.size() >= def.width * s.owned) return;
    problem = std::string(field_name(def.field)) + " holds " + std::to_string(v.size()) +
              " values, fewer than the " + std::to_string(def.width * s.owned) + " of " +
              std::to_string(s.owned) + " owned rows";
  });
  return problem;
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
  h5::write_attribute(file, "checkpoint_version", H5T_STD_I32LE, H5T_NATIVE_INT,
                      &kCheckpointVersion);
  h5::write_attribute(file, "next_part", H5T_STD_I32LE, H5T_NATIVE_INT, &c.next_part);
  h5::write_attribute(file, "next_output_time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                      &c.next_output_time);
  h5::write_attribute(file, "verlet_counter", H5T_STD_I64LE, H5T_NATIVE_INT64, &c.verlet_counter);
  h5::write_attribute(file, "dt_previous", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &c.dt_previous);
  h5::write_attribute(file, "dt_clamped", H5T_STD_U64LE, H5T_NATIVE_UINT64, &c.dt_clamped);
  // A rank without rows may have an empty array where the others have one: it writes none.
  // mDBC's normals go under the name initial.h5 gives them: the particle reader takes them back.
  for_each_field(s, [&](auto def, const auto& v) {
    using T = typename decltype(def)::type;
    if constexpr ((def.roles & kCheckpoint) != 0) {
      if (!history[static_cast<int>(def.field)]) return;
      std::vector<T> scratch;
      const h5::ElementTypes t = h5::element_types(element_type_of<T>());
      h5::write_rows(file, {field_name(def.field), t.mem, def.width}, t.file, rows,
                     in_id_order<T, def.width>(v, order, in_order, scratch), comm);
    }
  });
  h5::Id group = h5::create_group(file, "excluded");
  write_excluded_table(group.get(), c.excluded, comm);
  for (const auto& [name, values] : c.modules)
    h5::write_double_array_attribute(file, ("module_" + name).c_str(), values);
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
  // The fields with a dataset of their own; those the particle part gave already (mDBC's
  // normals) are not read twice.
  ParticleState& s = c.state;
  for_each_field(s, [&](auto def, auto& v) {
    using T = typename decltype(def)::type;
    if constexpr ((def.roles & kCheckpoint) != 0) {
      const char* name = field_name(def.field);
      if (s.has(def.field) || !h5::exists(file, name)) return;
      const h5::ElementTypes t = h5::element_types(element_type_of<T>());
      h5::read_rows(file, {name, t.mem, def.width}, t.expect, rows, v, comm);
      s.set_has(def.field, true);
    }
  });
  if (!h5::exists(file, "excluded")) throw h5::H5Failure("group 'excluded' is missing");
  h5::Id group(h5::check_id(H5Gopen2(file, "excluded", H5P_DEFAULT),
                            "cannot open group 'excluded' (is it a group?)"),
               H5Gclose);
  c.excluded = read_excluded_table(group.get(), "group 'excluded': ", comm);
  for (const std::string& name : h5::attribute_names(file, "module_"))
    c.modules[name.substr(7)] = h5::read_double_array_attribute(file, name.c_str(), "root ");
}

}  // namespace

void write_checkpoint(const std::string& rundir, const ParticleFileHeader& base, Checkpoint& c,
                      std::uint64_t offset, const IoComm& comm) {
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
  Ranks::of(comm).sum(std::span<std::uint64_t>(header.counts));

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
  const Ranks ranks = Ranks::of(comm);
  // Both validate the particle part as any particle file; an IoError names the file.
  const ParticleFileHeader h = read_particle_header(path, comm);
  const RowSlab slab = even_slab(h.total(), ranks.rank(), ranks.size());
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
