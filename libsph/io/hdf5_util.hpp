#pragma once
// Small HDF5 helpers shared by the particle files and the solver's own files (checkpoint.h5,
// parts/excluded.h5): an owning id, files opened through an IoComm (POSIX driver in serial,
// MPI-IO in parallel), row-slab dataset writes and validated reads, root attributes, and the
// few MPI steps that keep ranks together (agreeing on errors, one temporary name, the final
// rename by rank 0). Failures are H5Failure (without the file name), which the caller turns
// into an IoError naming the file.
//
// In parallel every call that touches HDF5 metadata (create, open, attributes, dataset
// creation, close) is collective: all ranks of the IoComm make the same calls in the same
// order with the same values. Data moves with collective transfers; a rank with no rows
// selects none but still takes part.

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "io/io_comm.hpp"
#include "io/particle_arrays.hpp"

namespace sph::h5 {

/// A failed step, without the file name (added once by the caller).
struct H5Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Id& operator=(Id&&) = delete;
  ~Id() { close(); }
  hid_t get() const { return id_; }
  /// Closes now; a negative result means HDF5 could not finish (e.g. the flush on file close).
  herr_t close() {
    const herr_t status = id_ >= 0 ? closer_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_;
  Closer closer_;
};

/// Throws H5Failure(what + HDF5's innermost message) when id < 0; returns id.
hid_t check_id(hid_t id, const std::string& what);
/// Throws H5Failure when status < 0.
void check(herr_t status, const std::string& what);
/// Stops HDF5 from printing its error stack: our messages replace it.
void silence_errors();

// ---- ranks working together (no MPI call at all when !comm.parallel)

/// This process's rank in `comm` (0 in serial).
int rank_of(const IoComm& comm);
/// Rank 0's `text` on every rank (nothing in serial).
void broadcast(const IoComm& comm, std::string& text);
/// Every rank learns the problem of the lowest rank that has one ("" when none has), prefixed
/// "rank R: " when `name_rank`. Collective (it is also a barrier); in serial returns `local`.
std::string agree(const IoComm& comm, std::string local_problem, bool name_rank);
/// Runs `body` on rank 0 alone (in serial: here, exceptions untouched). In parallel an
/// exception it throws becomes, on every rank, an IoError with the same message, and the
/// ranks leave together.
template <class F>
void on_rank0(const IoComm& comm, F&& body);
/// The temporary name of `final_path` (atomic_file.hpp), rank 0's on every rank.
std::string shared_temporary_path(const std::string& final_path, const IoComm& comm);
/// Ends a collective write of `temporary` once every rank has closed it: the ranks agree on
/// `problem` (a rank's H5Failure text, "" when none); rank 0 then renames the temporary onto
/// `final_path`, or removes it when a rank failed; every rank throws the same
/// IoError(final_path, ...) if anything failed.
void commit_collective(const std::string& temporary, const std::string& final_path,
                       std::string problem, const IoComm& comm);

// ---- files

/// File access properties: POSIX driver in serial; MPI-IO with collective metadata in parallel.
Id file_access(const IoComm& comm);
/// Dataset transfer properties: default in serial; H5FD_MPIO_COLLECTIVE in parallel.
Id transfer(const IoComm& comm);
/// Creates `path` (truncating). Collective in parallel.
Id create_file(const std::string& path, const IoComm& comm = IoComm::serial());
/// Opens an existing file read-only or read-write. Collective in parallel.
Id open_file(const std::string& path, bool writable, const IoComm& comm = IoComm::serial());
/// Creates group `name` in `loc` (no timestamps, so that equal content gives equal bytes).
Id create_group(hid_t loc, const char* name);

// ---- datasets of rows

/// Rows [offset, offset + count) of a dataset of `total` rows: one rank's slab of it.
struct Rows {
  std::uint64_t total = 0;
  std::uint64_t offset = 0;
  std::uint64_t count = 0;
  /// Every row, as written or read by one process.
  static Rows all(std::uint64_t n) { return {n, 0, n}; }
};

/// A dataset as the program sees it: name, memory type, values per row (1: a 1-D dataset).
struct Column {
  const char* name;
  hid_t mem_type;
  int cols = 1;
};

/// File and memory dataspaces selecting rows [offset, offset + count) of `file_space` (a
/// dataset of `cols` values per row); with count 0 both select nothing.
std::pair<Id, Id> row_spaces(hid_t file_space, int cols, std::uint64_t offset, std::uint64_t count);

/// Creates dataset `column` of `rows.total` rows in `loc`, stored as `file_type`, and writes
/// this rank's rows `rows` from `data` (count x cols values) in one collective transfer.
/// Layout: contiguous, space allocated at creation, no fill, no timestamps, so that the
/// file's bytes do not depend on how many ranks wrote it.
void write_rows(hid_t loc, const Column& column, hid_t file_type, Rows rows, const void* data,
                const IoComm& comm = IoComm::serial());

/// What a dataset read back must be: class (H5T_INTEGER / H5T_FLOAT), unsignedness for
/// integers, and the largest stored size that converts to the memory type without loss.
struct Expect {
  H5T_class_t cls;
  bool is_unsigned;
  std::size_t max_size;
};

/// HDF5's view of an element type: in memory, in the file (little-endian), and what a dataset
/// read back into it may hold.
struct ElementTypes {
  hid_t mem;
  hid_t file;
  Expect expect;
};
ElementTypes element_types(ElementType t);

/// Reads this rank's rows `rows` of dataset `column` into `out` (count x cols values), after
/// checking that it exists, has rank 1 (cols 1) or 2 with `rows.total` rows of `cols` values,
/// and a type that fits `expect`; `where` prefixes messages ("group 'excluded': ").
/// Collective in parallel (ranks may read overlapping rows).
template <class T>
void read_rows(hid_t loc, const Column& column, Expect expect, Rows rows, std::vector<T>& out,
               const IoComm& comm = IoComm::serial(), const std::string& where = {});

/// Serial whole-dataset forms of write_rows / read_rows (rows x cols values).
void write_dataset(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, std::uint64_t rows,
                   int cols, const void* data);
template <class T>
void read_dataset(hid_t loc, const char* name, hid_t mem_type, Expect expect, std::uint64_t rows,
                  int cols, std::vector<T>& out, const std::string& where = {});

/// The number of rows of a rank-1 or rank-2 dataset (throws when it is missing).
std::uint64_t dataset_rows(hid_t loc, const char* name, const std::string& where = {});
/// True when `loc` has a link `name`.
bool exists(hid_t loc, const char* name);
/// Stored size in bytes of dataset `name`'s element type.
std::size_t stored_size(hid_t loc, const char* name);

// ---- attributes

/// Scalar attributes on `loc` (a file or group).
void write_attribute(hid_t loc, const char* name, hid_t file_type, hid_t mem_type,
                     const void* value);
void write_string_attribute(hid_t loc, const char* name, const std::string& value);
/// Reads a scalar numeric attribute of class `cls` into `out` as `mem_type`.
void read_attribute(hid_t loc, const char* name, H5T_class_t cls, hid_t mem_type, void* out,
                    const std::string& where = {});
std::string read_string_attribute(hid_t loc, const char* name, const std::string& where = {});
/// A one-dimensional attribute of doubles (IEEE little-endian in the file).
void write_double_array_attribute(hid_t loc, const char* name, const std::vector<double>& values);
std::vector<double> read_double_array_attribute(hid_t loc, const char* name,
                                                const std::string& where = {});
/// The names of the attributes of `loc` that start with `prefix`, in the file's order.
std::vector<std::string> attribute_names(hid_t loc, const std::string& prefix);

// ---- implementation of on_rank0

/// Throws, on every rank, an IoError with rank 0's `message` unless it is empty.
void rethrow_from_rank0(const IoComm& comm, std::string message);

template <class F>
void on_rank0(const IoComm& comm, F&& body) {
  if (!comm.parallel) {
    body();
    return;
  }
  std::string message;
  if (rank_of(comm) == 0) {
    try {
      body();
    } catch (const std::exception& e) {  // IoError mostly; anything else must not strand ranks
      message = e.what();
    }
  }
  rethrow_from_rank0(comm, std::move(message));
}

}  // namespace sph::h5
