#include "io/particle_file.hpp"

#include "io/hdf5_util.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

// Layout reference: docs/FORMATS.md, "Particle files". In parallel every HDF5 call that touches
// metadata is collective, so all ranks run the same sequence of calls; local problems are agreed
// on (MPI_Allreduce) before the collective calls start, so that all ranks throw together.

namespace sph {
namespace {

constexpr const char* kFormatName = "breakwater-particles";

using H5Id = h5::Id;
using Failure = h5::H5Failure;
using h5::agree;
using h5::check;
using h5::check_id;
using h5::rank_of;
using h5::write_string_attribute;

// ---- writing

/// What every rank tells the others about its rows before writing.
struct RankRows {
  std::uint64_t offset, count, first_id, last_id;
  std::array<std::uint64_t, kParticleTypeCount> per_type;
};

std::string check_header(const ParticleFileHeader& h) {
  if (h.dim != 2 && h.dim != 3) return "dim is " + std::to_string(h.dim) + ", must be 2 or 3";
  if (h.kernel != "wendland" && h.kernel != "cubic")
    return "kernel '" + h.kernel + "' is unknown (use wendland or cubic)";
  return {};
}

std::string check_local_rows(const ParticleArrays& a, std::uint64_t offset, std::uint64_t total,
                             RankRows& mine) {
  const std::size_t n = a.size();
  const auto bad_size = [n](const char* name, std::size_t got, std::size_t per_row) {
    return std::string("array ") + name + " holds " + std::to_string(got) + " values, expected " +
           std::to_string(per_row * n) + " for " + std::to_string(n) + " rows";
  };
  if (a.type.size() != n) return bad_size("type", a.type.size(), 1);
  if (a.mk.size() != n) return bad_size("mk", a.mk.size(), 1);
  if (a.rho.size() != n) return bad_size("rho", a.rho.size(), 1);
  if (a.pos.size() != 3 * n) return bad_size("pos", a.pos.size(), 3);
  if (a.vel.size() != 3 * n) return bad_size("vel", a.vel.size(), 3);
  if (!a.normal.empty() && a.normal.size() != 3 * n) return bad_size("normal", a.normal.size(), 3);
  if (offset > total || n > total - offset)
    return "rows [" + std::to_string(offset) + ", " + std::to_string(offset + n) +
           ") lie outside the " + std::to_string(total) + " rows of the header counts";
  mine = {offset, n, n ? a.id.front() : 0, n ? a.id.back() : 0, {}};
  for (std::size_t i = 0; i < n; ++i) {
    if (a.type[i] >= kParticleTypeCount)
      return "row " + std::to_string(offset + i) + " has type code " + std::to_string(a.type[i]) +
             " (valid: 0 fixed, 1 moving, 2 floating, 3 fluid)";
    ++mine.per_type[a.type[i]];
    if (i > 0 && a.id[i] <= a.id[i - 1])
      return "ids are not increasing at row " + std::to_string(offset + i) +
             " (rows must be ordered by id)";
  }
  return {};
}

std::vector<RankRows> gather_rows(const IoComm& comm, const RankRows& mine) {
  if (!comm.parallel) return {mine};
  static_assert(sizeof(RankRows) == 8 * sizeof(std::uint64_t));
  int size = 1;
  MPI_Comm_size(comm.comm, &size);
  std::vector<RankRows> all(size);
  MPI_Allgather(&mine, 8, MPI_UINT64_T, all.data(), 8, MPI_UINT64_T, comm.comm);
  return all;
}

/// Checks that the ranks' rows tile [0, total) in id order and match the header counts.
std::string check_global_rows(std::vector<RankRows> all, const ParticleFileHeader& h) {
  std::uint64_t sum = 0;
  std::array<std::uint64_t, kParticleTypeCount> per_type{};
  for (const RankRows& r : all) {
    sum += r.count;
    for (int t = 0; t < kParticleTypeCount; ++t) per_type[t] += r.per_type[t];
  }
  if (sum != h.total())
    return "the rows passed add up to " + std::to_string(sum) + " but the header counts sum to " +
           std::to_string(h.total());
  std::erase_if(all, [](const RankRows& r) { return r.count == 0; });
  std::sort(all.begin(), all.end(),
            [](const RankRows& a, const RankRows& b) { return a.offset < b.offset; });
  std::uint64_t next_row = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (all[k].offset != next_row)
      return "the ranks' row slabs overlap or leave a gap at row " + std::to_string(next_row);
    if (k > 0 && all[k].first_id <= all[k - 1].last_id)
      return "ids are not increasing at row " + std::to_string(next_row) +
             " (rows must be ordered by id)";
    next_row += all[k].count;
  }
  for (int t = 0; t < kParticleTypeCount; ++t)
    if (per_type[t] != h.counts[t])
      return "the rows hold " + std::to_string(per_type[t]) + " " +
             particle_type_name(static_cast<ParticleType>(t)) + " particles but header counts[" +
             std::to_string(t) + "] is " + std::to_string(h.counts[t]);
  return {};
}

bool needs_64bit_ids(const std::vector<RankRows>& all) {
  std::uint64_t max_id = 0;
  for (const RankRows& r : all)
    if (r.count > 0) max_id = std::max(max_id, r.last_id);
  return max_id > std::numeric_limits<std::uint32_t>::max();
}

void write_attribute(hid_t file, const char* name, hid_t file_type, hid_t mem_type, hsize_t length,
                     const void* value) {
  H5Id space(check_id(length == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &length, nullptr),
                      "cannot create a dataspace"),
             H5Sclose);
  H5Id attr(check_id(H5Acreate2(file, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     std::string("cannot create attribute '") + name + "'"),
            H5Aclose);
  check(H5Awrite(attr.get(), mem_type, value),
        std::string("cannot write attribute '") + name + "'");
}

void write_header(hid_t file, const ParticleFileHeader& h) {
  const int version = ParticleFileHeader::kFormatVersion;
  write_string_attribute(file, "format", kFormatName);
  write_attribute(file, "format_version", H5T_STD_I32LE, H5T_NATIVE_INT, 0, &version);
  write_attribute(file, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, 0, &h.dim);
  write_attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, 0, &h.step);
  write_attribute(file, "counts", H5T_STD_U64LE, H5T_NATIVE_UINT64, kParticleTypeCount,
                  h.counts.data());
  write_string_attribute(file, "kernel", h.kernel);
  const std::pair<const char*, double> doubles[] = {{"dp", h.dp},
                                                    {"h", h.h},
                                                    {"time", h.time},
                                                    {"rho0", h.rho0},
                                                    {"cs", h.cs},
                                                    {"gamma", h.gamma},
                                                    {"b", h.b},
                                                    {"mass_bound", h.mass_bound},
                                                    {"mass_fluid", h.mass_fluid}};
  for (const auto& [name, value] : doubles)
    write_attribute(file, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &value);
}

void write_contents(const std::string& temporary, const ParticleFileHeader& h,
                    const ParticleArrays& a, std::uint64_t offset, bool ids64, bool with_normal,
                    std::span<const ExtraColumn> extra, const IoComm& comm) {
  H5Id file = h5::create_file(temporary, comm);
  write_header(file.get(), h);
  std::vector<std::uint32_t> id32;
  if (!ids64) id32.assign(a.id.begin(), a.id.end());
  struct Stored {
    h5::Column column;
    hid_t file_type;
    const void* data;
  };
  const Stored columns[] = {ids64
                                ? Stored{{"id", H5T_NATIVE_UINT64, 1}, H5T_STD_U64LE, a.id.data()}
                                : Stored{{"id", H5T_NATIVE_UINT32, 1}, H5T_STD_U32LE, id32.data()},
                            {{"type", H5T_NATIVE_UINT8, 1}, H5T_STD_U8LE, a.type.data()},
                            {{"mk", H5T_NATIVE_UINT16, 1}, H5T_STD_U16LE, a.mk.data()},
                            {{"pos", H5T_NATIVE_DOUBLE, 3}, H5T_IEEE_F64LE, a.pos.data()},
                            {{"vel", H5T_NATIVE_FLOAT, 3}, H5T_IEEE_F32LE, a.vel.data()},
                            {{"rho", H5T_NATIVE_FLOAT, 1}, H5T_IEEE_F32LE, a.rho.data()}};
  const h5::Rows rows{h.total(), offset, a.size()};
  for (const Stored& c : columns)
    h5::write_rows(file.get(), c.column, c.file_type, rows, c.data, comm);
  if (with_normal)
    h5::write_rows(file.get(), {"normal", H5T_NATIVE_FLOAT, 3}, H5T_IEEE_F32LE, rows,
                   a.normal.data(), comm);
  for (const ExtraColumn& c : extra) {
    const h5::ElementTypes t = h5::element_types(c.type);
    h5::write_rows(file.get(), {c.name.c_str(), t.mem, c.width}, t.file, rows, c.data, comm);
  }
  check(file.close(), "cannot finish the file (disk full?)");
}

// ---- reading

/// Why `path` cannot be a particle file before HDF5 opens it ("" when it may be one).
std::string probe_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "file does not exist";
  if (std::filesystem::is_directory(path, ec)) return "is a directory, not a particle file";
  if (!std::ifstream(path, std::ios::binary)) return "cannot be opened for reading (permissions?)";
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return "not an HDF5 file";
  }
  return {};
}

H5Id open_attribute(hid_t file, const char* name) {
  if (H5Aexists(file, name) <= 0)
    throw Failure(std::string("root attribute '") + name + "' is missing");
  return H5Id(check_id(H5Aopen(file, name, H5P_DEFAULT),
                       std::string("cannot open root attribute '") + name + "'"),
              H5Aclose);
}

/// Reads `length` values of a numeric attribute of class `cls` into `out` (as `mem_type`).
void read_numeric_attribute(hid_t file, const char* name, H5T_class_t cls, hid_t mem_type,
                            hssize_t length, void* out) {
  H5Id attr = open_attribute(file, name);
  H5Id type(check_id(H5Aget_type(attr.get()), "cannot read a type"), H5Tclose);
  H5Id space(check_id(H5Aget_space(attr.get()), "cannot read a dataspace"), H5Sclose);
  const std::string where = std::string("root attribute '") + name + "'";
  if (H5Tget_class(type.get()) != cls)
    throw Failure(where + " must be " +
                  (cls == H5T_INTEGER ? "an integer" : "a floating-point number"));
  if (H5Sget_simple_extent_npoints(space.get()) != length)
    throw Failure(where + " must hold " + std::to_string(length) + " value(s), found " +
                  std::to_string(H5Sget_simple_extent_npoints(space.get())));
  check(H5Aread(attr.get(), mem_type, out), "cannot read " + where);
}

std::string read_string_attribute(hid_t file, const char* name) {
  return h5::read_string_attribute(file, name, "root ");
}

ParticleFileHeader read_header_attributes(hid_t file) {
  ParticleFileHeader h;
  if (H5Aexists(file, "format") <= 0)
    throw Failure("root attribute 'format' is missing (not a Breakwater particle file)");
  const std::string format = read_string_attribute(file, "format");
  if (format != kFormatName)
    throw Failure("root attribute 'format' is '" + format + "', expected '" + kFormatName +
                  "' (not a Breakwater particle file)");
  read_numeric_attribute(file, "format_version", H5T_INTEGER, H5T_NATIVE_INT, 1, &h.format_version);
  if (h.format_version < 1 || h.format_version > ParticleFileHeader::kFormatVersion)
    throw Failure(
        "format_version " + std::to_string(h.format_version) +
        " is not supported: this build reads versions 1 to " +
        std::to_string(ParticleFileHeader::kFormatVersion) +
        (h.format_version > 1 ? " (a newer Breakwater wrote it; upgrade to read it)" : ""));
  read_numeric_attribute(file, "dim", H5T_INTEGER, H5T_NATIVE_INT, 1, &h.dim);
  if (h.dim != 2 && h.dim != 3)
    throw Failure("root attribute 'dim' is " + std::to_string(h.dim) + ", must be 2 or 3");
  read_numeric_attribute(file, "step", H5T_INTEGER, H5T_NATIVE_INT64, 1, &h.step);
  read_numeric_attribute(file, "counts", H5T_INTEGER, H5T_NATIVE_UINT64, kParticleTypeCount,
                         h.counts.data());
  for (std::uint64_t c : h.counts)
    if (c > (std::uint64_t{1} << 60))
      throw Failure("root attribute 'counts' holds an implausible count");
  h.kernel = read_string_attribute(file, "kernel");
  if (h.kernel != "wendland" && h.kernel != "cubic")
    throw Failure("root attribute 'kernel' is '" + h.kernel + "', expected wendland or cubic");
  const std::pair<const char*, double*> doubles[] = {{"dp", &h.dp},
                                                     {"h", &h.h},
                                                     {"time", &h.time},
                                                     {"rho0", &h.rho0},
                                                     {"cs", &h.cs},
                                                     {"gamma", &h.gamma},
                                                     {"b", &h.b},
                                                     {"mass_bound", &h.mass_bound},
                                                     {"mass_fluid", &h.mass_fluid}};
  for (const auto& [name, value] : doubles)
    read_numeric_attribute(file, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, 1, value);
  return h;
}

/// What a dataset must look like: values per row, type class, largest stored size that
/// converts to the in-memory type without loss.
struct DatasetSpec {
  const char* name;
  int cols;
  H5T_class_t cls;
  std::size_t max_size;
};
constexpr DatasetSpec kDatasets[] = {{"id", 1, H5T_INTEGER, 8}, {"type", 1, H5T_INTEGER, 1},
                                     {"mk", 1, H5T_INTEGER, 2}, {"pos", 3, H5T_FLOAT, 8},
                                     {"vel", 3, H5T_FLOAT, 4},  {"rho", 1, H5T_FLOAT, 4}};
/// Optional: mDBC's normals (ParticleArrays::normal).
constexpr DatasetSpec kNormal{"normal", 3, H5T_FLOAT, 4};

/// "unsigned integer of 4 bytes", "float of 8 bytes", "string", ...
std::string type_description(hid_t type) {
  const std::string bytes = " of " + std::to_string(H5Tget_size(type)) + " bytes";
  switch (H5Tget_class(type)) {
    case H5T_INTEGER:
      return (H5Tget_sign(type) == H5T_SGN_NONE ? "unsigned integer" : "signed integer") + bytes;
    case H5T_FLOAT:
      return "float" + bytes;
    case H5T_STRING:
      return "string";
    case H5T_COMPOUND:
      return "compound";
    default:
      return "a non-numeric type";
  }
}

/// Opens dataset `spec` and checks its rank, shape (total or total x 3) and type.
H5Id open_dataset(hid_t file, const DatasetSpec& spec, std::uint64_t total) {
  const std::string where = std::string("dataset '") + spec.name + "'";
  if (H5Lexists(file, spec.name, H5P_DEFAULT) <= 0) throw Failure(where + " is missing");
  H5Id dset(check_id(H5Dopen2(file, spec.name, H5P_DEFAULT),
                     "cannot open " + where + " (is it a dataset?)"),
            H5Dclose);
  H5Id space(check_id(H5Dget_space(dset.get()), "cannot read the dataspace of " + where), H5Sclose);
  const int rank = spec.cols == 1 ? 1 : 2;
  const std::string expected = std::to_string(total) + (spec.cols == 1 ? "" : " x 3");
  const int found_rank = H5Sget_simple_extent_ndims(space.get());
  if (found_rank != rank)
    throw Failure(where + " has rank " + std::to_string(found_rank) + ", expected shape " +
                  expected);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[0] != total || (rank == 2 && dims[1] != 3)) {
    const std::string found =
        std::to_string(dims[0]) + (rank == 2 ? " x " + std::to_string(dims[1]) : "");
    throw Failure(where + " has shape " + found + ", expected " + expected +
                  " (rows = sum of the counts attribute)");
  }
  H5Id type(check_id(H5Dget_type(dset.get()), "cannot read the type of " + where), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  const bool is_signed = cls == H5T_INTEGER && H5Tget_sign(type.get()) != H5T_SGN_NONE;
  if (cls != spec.cls || is_signed || H5Tget_size(type.get()) > spec.max_size)
    throw Failure(where + " is stored as " + type_description(type.get()) + ", expected " +
                  (spec.cls == H5T_INTEGER ? "unsigned integer" : "float") + " of at most " +
                  std::to_string(spec.max_size) + " bytes");
  return dset;
}

struct OpenedFile {
  H5Id file;
  ParticleFileHeader header;
};

/// Opens `path` and validates it; every rank of `comm` gets the same verdict.
OpenedFile open_validated(const std::string& path, const IoComm& comm) {
  h5::silence_errors();
  std::string problem = rank_of(comm) == 0 ? probe_file(path) : std::string();
  h5::broadcast(comm, problem);
  if (!problem.empty()) throw IoError(path, problem);
  try {
    OpenedFile f{h5::open_file(path, false, comm), {}};
    f.header = read_header_attributes(f.file.get());
    for (const DatasetSpec& spec : kDatasets) open_dataset(f.file.get(), spec, f.header.total());
    return f;
  } catch (const Failure& e) {
    throw IoError(path, e.what());
  }
}

template <class T>
void read_column(hid_t file, const DatasetSpec& spec, hid_t mem_type, RowSlab slab,
                 std::uint64_t total, hid_t dxpl, std::vector<T>& out) {
  H5Id dset = open_dataset(file, spec, total);
  H5Id space(check_id(H5Dget_space(dset.get()), "cannot read a dataspace"), H5Sclose);
  auto [file_sel, mem_sel] = h5::row_spaces(space.get(), spec.cols, slab.offset, slab.count);
  out.resize(slab.count * spec.cols);
  T no_rows{};
  check(H5Dread(dset.get(), mem_type, mem_sel.get(), file_sel.get(), dxpl,
                slab.count == 0 ? &no_rows : out.data()),
        std::string("cannot read dataset '") + spec.name + "'");
}

ParticleArrays read_rows(const std::string& path, hid_t file, std::uint64_t total, RowSlab slab,
                         const IoComm& comm) {
  ParticleArrays a;
  try {
    H5Id dxpl = h5::transfer(comm);
    // 4-byte ids are read as stored and widened here: a type conversion inside HDF5 would
    // turn a collective read into independent ones.
    H5Id id_set(check_id(H5Dopen2(file, "id", H5P_DEFAULT), "cannot open dataset 'id'"), H5Dclose);
    H5Id id_type(check_id(H5Dget_type(id_set.get()), "cannot read the type of 'id'"), H5Tclose);
    if (H5Tget_size(id_type.get()) == 4) {
      std::vector<std::uint32_t> id32;
      read_column(file, kDatasets[0], H5T_NATIVE_UINT32, slab, total, dxpl.get(), id32);
      a.id.assign(id32.begin(), id32.end());
    } else {
      read_column(file, kDatasets[0], H5T_NATIVE_UINT64, slab, total, dxpl.get(), a.id);
    }
    read_column(file, kDatasets[1], H5T_NATIVE_UINT8, slab, total, dxpl.get(), a.type);
    read_column(file, kDatasets[2], H5T_NATIVE_UINT16, slab, total, dxpl.get(), a.mk);
    read_column(file, kDatasets[3], H5T_NATIVE_DOUBLE, slab, total, dxpl.get(), a.pos);
    read_column(file, kDatasets[4], H5T_NATIVE_FLOAT, slab, total, dxpl.get(), a.vel);
    read_column(file, kDatasets[5], H5T_NATIVE_FLOAT, slab, total, dxpl.get(), a.rho);
    if (h5::exists(file, kNormal.name))
      read_column(file, kNormal, H5T_NATIVE_FLOAT, slab, total, dxpl.get(), a.normal);
  } catch (const Failure& e) {
    throw IoError(path, e.what());
  }
  return a;
}

}  // namespace

void write_particle_file(const std::string& path, const ParticleFileHeader& header,
                         const ParticleArrays& local, std::uint64_t offset, const IoComm& comm,
                         std::span<const ExtraColumn> extra) {
  h5::silence_errors();
  RankRows mine{};
  std::string problem = check_header(header);
  if (problem.empty()) problem = check_local_rows(local, offset, header.total(), mine);
  for (const ExtraColumn& c : extra)
    if (problem.empty() && c.data == nullptr && local.size() > 0)
      problem = "the dataset '" + c.name + "' has no rows on this rank";
  problem = agree(comm, problem, true);
  if (!problem.empty()) throw IoError(path, "not written: " + problem);
  const std::vector<RankRows> all = gather_rows(comm, mine);
  problem = check_global_rows(all, header);
  if (!problem.empty()) throw IoError(path, "not written: " + problem);

  // The normals are written when any rank holds them; then every rank with rows must.
  int normal_flags[2] = {local.normal.empty() ? 0 : 1,
                         local.normal.empty() && local.size() > 0 ? 1 : 0};
  if (comm.parallel) MPI_Allreduce(MPI_IN_PLACE, normal_flags, 2, MPI_INT, MPI_MAX, comm.comm);
  const bool any_normal = normal_flags[0] != 0;
  if (any_normal && normal_flags[1] != 0)
    throw IoError(path, "not written: some ranks hold normals (mDBC) and others do not");
  const std::string temporary = h5::shared_temporary_path(path, comm);  // one name for all ranks
  try {
    write_contents(temporary, header, local, offset, needs_64bit_ids(all), any_normal, extra, comm);
  } catch (const Failure& e) {
    problem = e.what();
  }
  h5::commit_collective(temporary, path, problem, comm);
}

RowSlab even_slab(std::uint64_t total, int rank, int ranks) {
  __extension__ typedef unsigned __int128 Uint128;  // r T can pass 2^64
  const auto at = [&](int r) {
    return static_cast<std::uint64_t>(static_cast<Uint128>(total) * static_cast<unsigned>(r) /
                                      static_cast<unsigned>(ranks));
  };
  return {at(rank), at(rank + 1) - at(rank)};
}

ParticleFileHeader read_particle_header(const std::string& path, const IoComm& comm) {
  return open_validated(path, comm).header;
}

ParticleArrays read_particle_rows(const std::string& path, RowSlab slab, const IoComm& comm) {
  OpenedFile f = open_validated(path, comm);
  const std::uint64_t total = f.header.total();
  std::string problem;
  if (slab.offset > total || slab.count > total - slab.offset)
    problem = "rows [" + std::to_string(slab.offset) + ", " +
              std::to_string(slab.offset + slab.count) + ") requested, but the file has " +
              std::to_string(total) + " rows";
  problem = agree(comm, problem, true);
  if (!problem.empty()) throw IoError(path, problem);
  return read_rows(path, f.file.get(), total, slab, comm);
}

ParticleArrays read_particle_file(const std::string& path, ParticleFileHeader* header) {
  OpenedFile f = open_validated(path, IoComm::serial());
  ParticleArrays a =
      read_rows(path, f.file.get(), f.header.total(), {0, f.header.total()}, IoComm::serial());
  if (header != nullptr) *header = f.header;
  return a;
}

}  // namespace sph
