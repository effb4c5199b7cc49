#include "io/hdf5_util.hpp"

#include <algorithm>

#include "io/atomic_file.hpp"

namespace sph::h5 {
namespace {

/// The innermost message of HDF5's error stack (e.g. the errno text of a failed open).
std::string hdf5_detail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc != nullptr) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &detail);
  H5Eclear2(H5E_DEFAULT);
  const std::string marker = "error message = '";
  const std::size_t at = detail.find(marker);
  if (at != std::string::npos) {
    const std::size_t from = at + marker.size();
    detail = detail.substr(from, detail.find('\'', from) - from);
  }
  return detail.empty() ? std::string() : " (" + detail + ")";
}

std::string type_description(hid_t type) {
  const std::string bytes = " of " + std::to_string(H5Tget_size(type)) + " bytes";
  switch (H5Tget_class(type)) {
    case H5T_INTEGER:
      return (H5Tget_sign(type) == H5T_SGN_NONE ? "unsigned integer" : "signed integer") + bytes;
    case H5T_FLOAT:
      return "float" + bytes;
    case H5T_STRING:
      return "string";
    default:
      return "a non-numeric type";
  }
}

Id open_attribute(hid_t loc, const char* name, const std::string& where) {
  if (H5Aexists(loc, name) <= 0) throw H5Failure(where + "attribute '" + name + "' is missing");
  return Id(
      check_id(H5Aopen(loc, name, H5P_DEFAULT), where + "cannot open attribute '" + name + "'"),
      H5Aclose);
}

/// Opens dataset `name` and checks its rank and columns; returns it and its row count.
std::pair<Id, std::uint64_t> open_checked(hid_t loc, const char* name, int cols,
                                          const std::string& where) {
  const std::string what = where + "dataset '" + name + "'";
  if (!exists(loc, name)) throw H5Failure(what + " is missing");
  Id dset(check_id(H5Dopen2(loc, name, H5P_DEFAULT), "cannot open " + what + " (is it a dataset?)"),
          H5Dclose);
  Id space(check_id(H5Dget_space(dset.get()), "cannot read the dataspace of " + what), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  if (rank == 1 || rank == 2) H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const bool ok = cols == 1 ? rank == 1 : (rank == 2 && dims[1] == static_cast<hsize_t>(cols));
  if (!ok)
    throw H5Failure(what + " has rank " + std::to_string(rank) +
                    (rank == 2 ? " and " + std::to_string(dims[1]) + " columns" : "") +
                    ", expected " + (cols == 1 ? "rank 1" : "shape N x " + std::to_string(cols)));
  return {std::move(dset), dims[0]};
}

}  // namespace

hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw H5Failure(what + hdf5_detail());
  return id;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw H5Failure(what + hdf5_detail());
}

void silence_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// ---- ranks working together

int rank_of(const IoComm& comm) {
  int rank = 0;
  if (comm.parallel) MPI_Comm_rank(comm.comm, &rank);
  return rank;
}

void broadcast(const IoComm& comm, std::string& text) {
  if (!comm.parallel) return;
  unsigned long long length = text.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, comm.comm);
  text.resize(length);
  if (length > 0) MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, comm.comm);
}

std::string agree(const IoComm& comm, std::string local_problem, bool name_rank) {
  if (!comm.parallel) return local_problem;
  int size = 1;
  MPI_Comm_size(comm.comm, &size);
  int first = local_problem.empty() ? size : rank_of(comm);
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm.comm);
  if (first == size) return {};
  unsigned long long length = local_problem.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, first, comm.comm);
  local_problem.resize(length);
  MPI_Bcast(local_problem.data(), static_cast<int>(length), MPI_CHAR, first, comm.comm);
  return name_rank ? "rank " + std::to_string(first) + ": " + local_problem : local_problem;
}

void rethrow_from_rank0(const IoComm& comm, std::string message) {
  broadcast(comm, message);
  if (message.empty()) return;
  // IoError(path, problem) says "path: problem"; cutting at any ": " gives the same text back.
  const std::size_t cut = message.find(": ");
  if (cut == std::string::npos) throw IoError("rank 0", message);
  throw IoError(message.substr(0, cut), message.substr(cut + 2));
}

std::string shared_temporary_path(const std::string& final_path, const IoComm& comm) {
  std::string temporary = rank_of(comm) == 0 ? temporary_path_for(final_path) : std::string();
  broadcast(comm, temporary);
  return temporary;
}

void commit_collective(const std::string& temporary, const std::string& final_path,
                       std::string problem, const IoComm& comm) {
  problem = agree(comm, std::move(problem), false);  // also the barrier before the rename
  if (rank_of(comm) == 0) {
    if (!problem.empty()) {
      discard_temporary(temporary);
    } else {
      try {
        commit_temporary(temporary, final_path);
      } catch (const IoError& e) {
        problem = e.what();  // "final_path: what failed": keep only what failed
        if (problem.starts_with(final_path + ": ")) problem.erase(0, final_path.size() + 2);
      }
    }
  }
  broadcast(comm, problem);
  if (!problem.empty()) throw IoError(final_path, problem);
}

// ---- files

Id file_access(const IoComm& comm) {
  Id fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), "cannot create file access properties"), H5Pclose);
  if (comm.parallel) {
    check(H5Pset_fapl_mpio(fapl.get(), comm.comm, MPI_INFO_NULL),
          "cannot select the MPI-IO driver");
    check(H5Pset_all_coll_metadata_ops(fapl.get(), true), "cannot set collective metadata reads");
    // Metadata is written independently (HDF5's distributed strategy), not in one collective
    // write: a collective write spans the unused gaps between metadata blocks, and the MPI-IO
    // two-phase writers (ROMIO and OMPIO) fill gaps past the end of the file with stale bytes
    // of their buffers, so that files of equal content would differ in their unused bytes.
    check(H5Pset_coll_metadata_write(fapl.get(), false), "cannot set independent metadata writes");
  }
  return fapl;
}

Id transfer(const IoComm& comm) {
  Id dxpl(check_id(H5Pcreate(H5P_DATASET_XFER), "cannot create transfer properties"), H5Pclose);
  if (comm.parallel)
    check(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), "cannot set collective transfer");
  return dxpl;
}

Id create_file(const std::string& path, const IoComm& comm) {
  Id fapl = file_access(comm);
  return Id(check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                     "cannot create the file (does the directory exist and is it writable?)"),
            H5Fclose);
}

Id open_file(const std::string& path, bool writable, const IoComm& comm) {
  Id fapl = file_access(comm);
  return Id(check_id(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get()),
                     "cannot open the file"),
            H5Fclose);
}

Id create_group(hid_t loc, const char* name) {
  const std::string what = std::string("group '") + name + "'";
  Id gcpl(check_id(H5Pcreate(H5P_GROUP_CREATE), "cannot create group properties"), H5Pclose);
  check(H5Pset_obj_track_times(gcpl.get(), false), "cannot turn off timestamps");
  return Id(check_id(H5Gcreate2(loc, name, H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                     "cannot create " + what),
            H5Gclose);
}

// ---- datasets of rows

std::pair<Id, Id> row_spaces(hid_t file_space, int cols, std::uint64_t offset,
                             std::uint64_t count) {
  const int rank = cols == 1 ? 1 : 2;
  const hsize_t start[2] = {offset, 0};
  const hsize_t extent[2] = {std::max<hsize_t>(count, 1), static_cast<hsize_t>(cols)};
  Id mem(check_id(H5Screate_simple(rank, extent, nullptr), "cannot create a dataspace"), H5Sclose);
  Id file(check_id(H5Scopy(file_space), "cannot copy a dataspace"), H5Sclose);
  if (count == 0) {
    check(H5Sselect_none(file.get()), "cannot select no rows");
    check(H5Sselect_none(mem.get()), "cannot select no rows");
  } else {
    check(H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, start, nullptr, extent, nullptr),
          "cannot select the rows");
  }
  return {std::move(file), std::move(mem)};
}

void write_rows(hid_t loc, const Column& column, hid_t file_type, Rows rows, const void* data,
                const IoComm& comm) {
  const std::string what = std::string(" dataset '") + column.name + "'";
  if (rows.offset > rows.total || rows.count > rows.total - rows.offset)
    throw H5Failure("cannot write" + what + ": rows [" + std::to_string(rows.offset) + ", " +
                    std::to_string(rows.offset + rows.count) + ") lie outside its " +
                    std::to_string(rows.total) + " rows");
  const hsize_t dims[2] = {rows.total, static_cast<hsize_t>(column.cols)};
  Id space(check_id(H5Screate_simple(column.cols == 1 ? 1 : 2, dims, nullptr),
                    "cannot create a dataspace"),
           H5Sclose);
  // Parallel HDF5 allocates contiguous datasets at creation; doing so in serial too, and
  // storing no timestamps, gives the same file bytes for any number of ranks.
  Id dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), "cannot create dataset properties"), H5Pclose);
  check(H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS), "cannot set contiguous layout");
  check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "cannot disable fill values");
  check(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), "cannot set early allocation");
  check(H5Pset_obj_track_times(dcpl.get(), false), "cannot turn off timestamps");
  Id dset(check_id(H5Dcreate2(loc, column.name, file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                              H5P_DEFAULT),
                   "cannot create" + what),
          H5Dclose);
  if (rows.total > 0) {  // the same on every rank: all ranks transfer, or none
    auto [file_sel, mem_sel] = row_spaces(space.get(), column.cols, rows.offset, rows.count);
    Id dxpl = transfer(comm);
    static const std::uint64_t no_rows = 0;  // HDF5 wants a buffer even for an empty selection
    check(H5Dwrite(dset.get(), column.mem_type, mem_sel.get(), file_sel.get(), dxpl.get(),
                   rows.count == 0 || data == nullptr ? &no_rows : data),
          "cannot write" + what);
  }
  check(dset.close(), "cannot close" + what);
}

ElementTypes element_types(ElementType t) {
  switch (t) {
    case ElementType::kF64:
      return {H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {H5T_FLOAT, false, 8}};
    case ElementType::kF32:
      return {H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, {H5T_FLOAT, false, 4}};
    case ElementType::kU64:
      return {H5T_NATIVE_UINT64, H5T_STD_U64LE, {H5T_INTEGER, true, 8}};
    case ElementType::kU32:
      return {H5T_NATIVE_UINT32, H5T_STD_U32LE, {H5T_INTEGER, true, 4}};
    case ElementType::kU16:
      return {H5T_NATIVE_UINT16, H5T_STD_U16LE, {H5T_INTEGER, true, 2}};
    case ElementType::kU8:
      break;
  }
  return {H5T_NATIVE_UINT8, H5T_STD_U8LE, {H5T_INTEGER, true, 1}};
}

template <class T>
void read_rows(hid_t loc, const Column& column, Expect expect, Rows rows, std::vector<T>& out,
               const IoComm& comm, const std::string& where) {
  const std::string what = where + "dataset '" + column.name + "'";
  auto [dset, found_rows] = open_checked(loc, column.name, column.cols, where);
  if (found_rows != rows.total)
    throw H5Failure(what + " has " + std::to_string(found_rows) + " rows, expected " +
                    std::to_string(rows.total));
  if (rows.offset > rows.total || rows.count > rows.total - rows.offset)
    throw H5Failure(what + ": rows [" + std::to_string(rows.offset) + ", " +
                    std::to_string(rows.offset + rows.count) + ") requested of " +
                    std::to_string(rows.total));
  Id type(check_id(H5Dget_type(dset.get()), "cannot read the type of " + what), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  const bool is_unsigned = cls == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_NONE;
  if (cls != expect.cls || (cls == H5T_INTEGER && is_unsigned != expect.is_unsigned) ||
      H5Tget_size(type.get()) > expect.max_size)
    throw H5Failure(what + " is stored as " + type_description(type.get()) + ", expected " +
                    (expect.cls == H5T_FLOAT
                         ? std::string("float")
                         : std::string(expect.is_unsigned ? "unsigned" : "signed") + " integer") +
                    " of at most " + std::to_string(expect.max_size) + " bytes");
  out.resize(rows.count * static_cast<std::uint64_t>(column.cols));
  if (rows.total == 0) return;  // the same on every rank
  Id space(check_id(H5Dget_space(dset.get()), "cannot read the dataspace of " + what), H5Sclose);
  auto [file_sel, mem_sel] = row_spaces(space.get(), column.cols, rows.offset, rows.count);
  Id dxpl = transfer(comm);
  T no_rows{};
  check(H5Dread(dset.get(), column.mem_type, mem_sel.get(), file_sel.get(), dxpl.get(),
                rows.count == 0 ? &no_rows : out.data()),
        "cannot read " + what);
}

void write_dataset(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, std::uint64_t rows,
                   int cols, const void* data) {
  write_rows(loc, {name, mem_type, cols}, file_type, Rows::all(rows), data);
}

template <class T>
void read_dataset(hid_t loc, const char* name, hid_t mem_type, Expect expect, std::uint64_t rows,
                  int cols, std::vector<T>& out, const std::string& where) {
  read_rows(loc, {name, mem_type, cols}, expect, Rows::all(rows), out, IoComm::serial(), where);
}

#define SPH_H5_READ_INSTANCES(T)                                                              \
  template void read_rows(hid_t, const Column&, Expect, Rows, std::vector<T>&, const IoComm&, \
                          const std::string&);                                                \
  template void read_dataset(hid_t, const char*, hid_t, Expect, std::uint64_t, int,           \
                             std::vector<T>&, const std::string&);
SPH_H5_READ_INSTANCES(double)
SPH_H5_READ_INSTANCES(float)
SPH_H5_READ_INSTANCES(std::uint64_t)
SPH_H5_READ_INSTANCES(std::uint32_t)
SPH_H5_READ_INSTANCES(std::int64_t)
SPH_H5_READ_INSTANCES(std::uint16_t)
SPH_H5_READ_INSTANCES(std::uint8_t)
#undef SPH_H5_READ_INSTANCES

std::uint64_t dataset_rows(hid_t loc, const char* name, const std::string& where) {
  const std::string what = where + "dataset '" + name + "'";
  if (!exists(loc, name)) throw H5Failure(what + " is missing");
  Id dset(check_id(H5Dopen2(loc, name, H5P_DEFAULT), "cannot open " + what + " (is it a dataset?)"),
          H5Dclose);
  Id space(check_id(H5Dget_space(dset.get()), "cannot read the dataspace of " + what), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1 && rank != 2) throw H5Failure(what + " has rank " + std::to_string(rank));
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return dims[0];
}

bool exists(hid_t loc, const char* name) {
  return H5Lexists(loc, name, H5P_DEFAULT) > 0;
}

std::size_t stored_size(hid_t loc, const char* name) {
  Id dset(
      check_id(H5Dopen2(loc, name, H5P_DEFAULT), std::string("cannot open dataset '") + name + "'"),
      H5Dclose);
  Id type(check_id(H5Dget_type(dset.get()), "cannot read a dataset type"), H5Tclose);
  return H5Tget_size(type.get());
}

void write_attribute(hid_t loc, const char* name, hid_t file_type, hid_t mem_type,
                     const void* value) {
  Id space(check_id(H5Screate(H5S_SCALAR), "cannot create a dataspace"), H5Sclose);
  Id attr(check_id(H5Acreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   std::string("cannot create attribute '") + name + "'"),
          H5Aclose);
  check(H5Awrite(attr.get(), mem_type, value),
        std::string("cannot write attribute '") + name + "'");
}

void write_string_attribute(hid_t loc, const char* name, const std::string& value) {
  // Fixed-length, null-padded ASCII, as the particle files store their strings.
  Id type(check_id(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
  check(H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1)), "cannot size a string");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "cannot set string padding");
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_attribute(loc, name, type.get(), type.get(), padded.data());
}

void read_attribute(hid_t loc, const char* name, H5T_class_t cls, hid_t mem_type, void* out,
                    const std::string& where) {
  Id attr = open_attribute(loc, name, where);
  Id type(check_id(H5Aget_type(attr.get()), "cannot read a type"), H5Tclose);
  Id space(check_id(H5Aget_space(attr.get()), "cannot read a dataspace"), H5Sclose);
  const std::string what = where + "attribute '" + name + "'";
  if (H5Tget_class(type.get()) != cls)
    throw H5Failure(what + " must be " +
                    (cls == H5T_INTEGER ? "an integer" : "a floating-point number"));
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw H5Failure(what + " must hold one value");
  check(H5Aread(attr.get(), mem_type, out), "cannot read " + what);
}

void write_double_array_attribute(hid_t loc, const char* name, const std::vector<double>& values) {
  const hsize_t n = values.size();
  Id space(check_id(n == 0 ? H5Screate(H5S_NULL) : H5Screate_simple(1, &n, nullptr),
                    "cannot create a dataspace"),
           H5Sclose);
  Id attr(check_id(H5Acreate2(loc, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   std::string("cannot create attribute '") + name + "'"),
          H5Aclose);
  if (n > 0)
    check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values.data()),
          std::string("cannot write attribute '") + name + "'");
}

std::vector<double> read_double_array_attribute(hid_t loc, const char* name,
                                                const std::string& where) {
  Id attr = open_attribute(loc, name, where);
  Id type(check_id(H5Aget_type(attr.get()), "cannot read a type"), H5Tclose);
  Id space(check_id(H5Aget_space(attr.get()), "cannot read a dataspace"), H5Sclose);
  const std::string what = where + "attribute '" + name + "'";
  if (H5Tget_class(type.get()) != H5T_FLOAT)
    throw H5Failure(what + " must hold floating-point numbers");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw H5Failure("cannot read the size of " + what);
  std::vector<double> out(static_cast<std::size_t>(n));
  if (n > 0) check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, out.data()), "cannot read " + what);
  return out;
}

std::vector<std::string> attribute_names(hid_t loc, const std::string& prefix) {
  std::pair<std::vector<std::string>, const std::string*> acc{{}, &prefix};
  const auto visit = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    auto* a = static_cast<std::pair<std::vector<std::string>, const std::string*>*>(data);
    if (std::string(name).rfind(*a->second, 0) == 0) a->first.emplace_back(name);
    return 0;
  };
  check(H5Aiterate2(loc, H5_INDEX_NAME, H5_ITER_INC, nullptr, visit, &acc),
        "cannot list the attributes");
  return acc.first;
}

std::string read_string_attribute(hid_t loc, const char* name, const std::string& where) {
  Id attr = open_attribute(loc, name, where);
  Id type(check_id(H5Aget_type(attr.get()), "cannot read a type"), H5Tclose);
  const std::string what = where + "attribute '" + name + "'";
  if (H5Tget_class(type.get()) != H5T_STRING) throw H5Failure(what + " must be a string");
  std::string value;
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    check(H5Aread(attr.get(), type.get(), &text), "cannot read " + what);
    value = text != nullptr ? text : "";
    H5free_memory(text);
  } else {
    value.assign(H5Tget_size(type.get()), '\0');
    check(H5Aread(attr.get(), type.get(), value.data()), "cannot read " + what);
    value.resize(std::min(value.size(), value.find('\0')));
  }
  return value;
}

}  // namespace sph::h5
