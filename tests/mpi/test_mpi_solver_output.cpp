// The solver's outputs through MPI-IO: a part, parts/excluded.h5 and checkpoint.h5 written by
// N ranks from their slabs of a known particle set (one rank with no rows from 3 ranks on)
// hold the same datasets as the serial writes, byte for byte, and are in fact the same files
// byte for byte (also as a write through the MPI-IO driver by one rank); read_checkpoint gives
// each rank its even slab with the history arrays and the whole excluded list; problems on one
// rank make every rank throw, leaving no file behind.
//
// Usage: mpiexec -n N test_mpi_solver_output WORK_DIR [gtest flags]

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"
#include "io/particle_file.hpp"
#include "solver/output/excluded_io.hpp"
#include "solver/output/run_output.hpp"

#include "support/mpi_test_main.hpp"

namespace sph::solver {
namespace {

namespace fs = std::filesystem;

int g_rank = 0;
int g_size = 1;
fs::path g_dir;

IoComm world() {
  return IoComm::over(MPI_COMM_WORLD);
}

/// The MPI-IO driver with this process alone (a parallel write at N = 1).
IoComm self() {
  return IoComm::over(MPI_COMM_SELF);
}

// ---- the particle set

using test::full_double;
using test::splitmix64;

ParticleFileHeader base_header() {
  ParticleFileHeader h;
  h.dim = 3;
  h.dp = 0.01;
  h.h = 0.0173205080756888;
  h.kernel = "wendland";
  h.rho0 = 1000;
  h.cs = 30.1;
  h.b = 129437.5;
  h.mass_bound = 1e-3;
  h.mass_fluid = 1.0000000000000002e-3;
  return h;
}

constexpr std::uint64_t kRows = 1001;

/// Every particle in id order (ids from `first_id`, with gaps), with the history arrays asked
/// for; the same on every rank.
ParticleState full_set(bool history, std::uint64_t first_id = 3) {
  ParticleState s;
  s.owned = kRows;
  std::uint64_t id = first_id;
  for (std::uint64_t i = 0; i < kRows; ++i) {
    const std::uint64_t r = splitmix64(i);
    s.id.push_back(id);
    id += 1 + r % 5;
    s.type.push_back(static_cast<std::uint8_t>(r % kParticleTypeCount));
    s.mk.push_back(static_cast<std::uint16_t>(r >> 48));
    for (int k = 0; k < 3; ++k) s.pos.push_back(full_double(splitmix64(r + k)));
    for (int k = 0; k < 3; ++k)
      s.vel.push_back(static_cast<float>(full_double(splitmix64(r + 7 + k))));
    s.rho.push_back(1000.0f + static_cast<float>(full_double(splitmix64(r + 11))) * 1e-3f);
    if (history) {
      for (int k = 0; k < 3; ++k) s.pos_prev.push_back(full_double(splitmix64(r + 13 + k)));
      for (int k = 0; k < 3; ++k)
        s.vel_prev.push_back(static_cast<float>(full_double(splitmix64(r + 17 + k))));
      s.rho_prev.push_back(999.0f + static_cast<float>(full_double(splitmix64(r + 19))) * 1e-3f);
    }
  }
  return s;
}

/// The rows of `rank`: an even split, except that rank 1 has none when there are 3+ ranks.
RowSlab slab_for(int rank, std::uint64_t total) {
  const bool skip = g_size >= 3;
  if (skip && rank == 1) return {total / 2, 0};
  const std::uint64_t parts = skip ? g_size - 1 : g_size;
  const std::uint64_t k = skip && rank > 1 ? rank - 1 : rank;
  return {k * total / parts, (k + 1) * total / parts - k * total / parts};
}

/// Rows `rows` of `s` (in order), followed by copies of `halo` as halo rows.
ParticleState rows_of(const ParticleState& s, RowSlab rows, RowSlab halo = {}) {
  ParticleState out;
  out.owned = rows.count;
  const auto take = [](const auto& from, auto& to, RowSlab r, std::size_t per) {
    if (from.empty()) return;
    to.insert(to.end(), from.begin() + r.offset * per, from.begin() + (r.offset + r.count) * per);
  };
  for (RowSlab r : {rows, halo}) {
    take(s.id, out.id, r, 1);
    take(s.type, out.type, r, 1);
    take(s.mk, out.mk, r, 1);
    take(s.pos, out.pos, r, 3);
    take(s.vel, out.vel, r, 3);
    take(s.rho, out.rho, r, 1);
    take(s.pos_prev, out.pos_prev, r, 3);
    take(s.vel_prev, out.vel_prev, r, 3);
    take(s.rho_prev, out.rho_prev, r, 1);
  }
  return out;
}

/// The state with its owned rows shuffled (what the serial API accepts), plus halo rows.
ParticleState shuffled_with_halo(const ParticleState& s, unsigned seed) {
  ParticleState out = rows_of(s, {0, s.owned}, {0, std::min<std::uint64_t>(s.owned, 17)});
  std::vector<std::uint32_t> order(out.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.begin() + static_cast<long>(out.owned), std::mt19937(seed));
  out.permute(order);
  return out;
}

ParticleArrays arrays_of(const ParticleState& s) {
  ParticleArrays a;
  a.id = s.id;
  a.type = s.type;
  a.mk = s.mk;
  a.pos = s.pos;
  a.vel = s.vel;
  a.rho = s.rho;
  return a;
}

std::vector<ExcludedParticle> excluded_set(std::size_t n) {
  std::vector<ExcludedParticle> v(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t r = splitmix64(1000 + k);
    ExcludedParticle& e = v[k];
    e.id = k == 3 ? (std::uint64_t{1} << 40) + 7 : 5000 + 3 * k;
    e.type = static_cast<std::uint8_t>(r % 4);
    e.mk = static_cast<std::uint16_t>(r >> 48);
    for (int c = 0; c < 3; ++c) {
      e.pos[c] = full_double(splitmix64(r + c));
      e.vel[c] = static_cast<float>(full_double(splitmix64(r + 3 + c)));
    }
    e.rho = k == 5 ? std::numeric_limits<float>::quiet_NaN() : 1000.0f + k / 3.0f;
    e.time = 0.123456789012345 * (k + 1);
    e.step = 1234567890123 + static_cast<std::int64_t>(k);
    e.reason = static_cast<ExclusionReason>(1 + r % 4);
  }
  return v;
}

Checkpoint checkpoint_of(ParticleState state) {
  Checkpoint c;
  c.time = 0.7071067811865476;
  c.step = 98765432123;
  c.next_part = 42;
  c.next_output_time = 0.75000000000000011;
  c.verlet_counter = 37;
  c.dt_previous = 1.2345678901234567e-5;
  c.dt_clamped = (std::uint64_t{1} << 50) + 3;
  c.state = std::move(state);
  c.excluded = excluded_set(29);
  return c;
}

// ---- comparing files

/// A fresh directory `name/sub` of the work directory (made by rank 0; all ranks wait).
std::string fresh_dir(const std::string& name, const std::string& sub) {
  const fs::path dir = g_dir / name / sub;
  if (g_rank == 0) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir.string();
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Stored type, shape and bytes of dataset `name` (read with the stored type: no conversion).
struct RawDataset {
  bool found = false;
  hid_t type = H5I_INVALID_HID;
  std::vector<hsize_t> dims;
  std::vector<unsigned char> bytes;
};

/// True when every link along `name` ("excluded/id") exists in `file`.
bool has_path(hid_t file, const std::string& name) {
  for (std::size_t cut = name.find('/');; cut = name.find('/', cut + 1)) {
    if (H5Lexists(file, name.substr(0, cut).c_str(), H5P_DEFAULT) <= 0) return false;
    if (cut == std::string::npos) return true;
  }
}

RawDataset read_raw(const std::string& path, const char* name) {
  RawDataset raw;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return raw;
  if (has_path(file, name)) {
    const hid_t dset = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(dset);
    raw.found = true;
    raw.type = H5Dget_type(dset);
    raw.dims.resize(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, raw.dims.data(), nullptr);
    raw.bytes.resize(H5Sget_simple_extent_npoints(space) * H5Tget_size(raw.type));
    if (!raw.bytes.empty())
      H5Dread(dset, raw.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.bytes.data());
    H5Sclose(space);
    H5Dclose(dset);
  }
  H5Fclose(file);
  return raw;
}

const std::vector<const char*> kPartDatasets = {"id", "type", "mk", "pos", "vel", "rho"};
const std::vector<const char*> kExcludedDatasets = {"id",  "type", "mk",   "pos",   "vel",
                                                    "rho", "time", "step", "reason"};

/// Every dataset `names` of `got` has the stored type, shape and bytes of that of `want`.
void expect_same_datasets(const std::string& got, const std::string& want,
                          const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const RawDataset a = read_raw(got, name.c_str());
    const RawDataset b = read_raw(want, name.c_str());
    ASSERT_TRUE(a.found) << got << ": no dataset " << name;
    ASSERT_TRUE(b.found) << want << ": no dataset " << name;
    EXPECT_GT(H5Tequal(a.type, b.type), 0) << "dataset " << name << ": stored types differ";
    EXPECT_EQ(a.dims, b.dims) << "dataset " << name << ": shapes differ";
    EXPECT_TRUE(a.bytes == b.bytes) << "dataset " << name << ": bytes differ";
    H5Tclose(a.type);
    H5Tclose(b.type);
  }
}

/// The same whole file, byte for byte; on a difference says the first differing offset.
void expect_same_file(const std::string& got, const std::string& want) {
  const std::string a = file_bytes(got), b = file_bytes(want);
  ASSERT_FALSE(b.empty()) << want;
  const auto diff = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  EXPECT_TRUE(a == b) << got << " (" << a.size() << " bytes) and " << want << " (" << b.size()
                      << " bytes) differ from byte " << (diff.first - a.begin());
}

std::vector<std::string> with_prefix(const std::string& prefix,
                                     const std::vector<const char*>& names) {
  std::vector<std::string> out;
  for (const char* n : names) out.push_back(prefix + n);
  return out;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_state(const ParticleState& got, const ParticleState& want) {
  EXPECT_EQ(got.owned, want.owned);
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.type, want.type);
  EXPECT_EQ(got.mk, want.mk);
  EXPECT_TRUE(same_bits(got.pos, want.pos)) << "pos";
  EXPECT_TRUE(same_bits(got.vel, want.vel)) << "vel";
  EXPECT_TRUE(same_bits(got.rho, want.rho)) << "rho";
  EXPECT_TRUE(same_bits(got.pos_prev, want.pos_prev)) << "pos_prev";
  EXPECT_TRUE(same_bits(got.vel_prev, want.vel_prev)) << "vel_prev";
  EXPECT_TRUE(same_bits(got.rho_prev, want.rho_prev)) << "rho_prev";
}

void expect_same_excluded(const std::vector<ExcludedParticle>& got,
                          const std::vector<ExcludedParticle>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].id, want[k].id);
    EXPECT_EQ(got[k].type, want[k].type);
    EXPECT_EQ(got[k].mk, want[k].mk);
    EXPECT_EQ(std::memcmp(got[k].pos, want[k].pos, sizeof got[k].pos), 0);
    EXPECT_EQ(std::memcmp(got[k].vel, want[k].vel, sizeof got[k].vel), 0);
    EXPECT_EQ(std::memcmp(&got[k].rho, &want[k].rho, sizeof(float)), 0);
    EXPECT_EQ(got[k].time, want[k].time);
    EXPECT_EQ(got[k].step, want[k].step);
    EXPECT_EQ(got[k].reason, want[k].reason);
  }
}

/// Every rank must throw an IoError naming `path` and containing `expected`.
template <class Body>
void expect_io_error_everywhere(Body body, const std::string& path, const std::string& expected) {
  try {
    body();
    ADD_FAILURE() << "rank " << g_rank << ": expected IoError containing: " << expected;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

/// File names in `dir`, hidden temporaries included.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// ---- parts

TEST(MpiSolverOutput, PartFromSlabsIsTheSerialPartByteForByte) {
  const ParticleState all = full_set(false);
  const RowSlab mine = slab_for(g_rank, kRows);
  const std::string parallel = fresh_dir("part", "parallel");
  const std::string serial = fresh_dir("part", "serial");
  const std::string one = fresh_dir("part", "one_rank_mpio");

  PartWriter writer(parallel, base_header(), world());
  writer.write_rows(7, 0.25, 1234, arrays_of(rows_of(all, mine)), mine.offset);
  if (g_rank == 0) {
    PartWriter(serial, base_header()).write(7, 0.25, 1234, shuffled_with_halo(all, 1));
    PartWriter(one, base_header(), self()).write_rows(7, 0.25, 1234, arrays_of(all), 0);
    const std::string name = "/parts/part_0007.h5";
    expect_same_datasets(parallel + name, serial + name, with_prefix("", kPartDatasets));
    expect_same_file(parallel + name, serial + name);
    expect_same_file(one + name, serial + name);
    EXPECT_EQ(file_bytes(parallel + "/parts.xdmf"), file_bytes(serial + "/parts.xdmf"));
    EXPECT_EQ(listing(parallel), (std::vector<std::string>{"parts", "parts.xdmf"}));
    EXPECT_EQ(listing(parallel + "/parts"), std::vector<std::string>{"part_0007.h5"});
    ParticleFileHeader h;
    const ParticleArrays back = read_particle_file(parallel + name, &h);
    EXPECT_EQ(back.id, all.id);
    std::array<std::uint64_t, kParticleTypeCount> counts{};
    for (std::uint8_t t : all.type) ++counts[t];
    EXPECT_EQ(h.counts, counts);
    EXPECT_EQ(h.time, 0.25);
    EXPECT_EQ(h.step, 1234);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiSolverOutput, PartFromShuffledOwnedRowsFollowsRankOrder) {
  // write(): each rank's owned rows in any order, with halo rows; the lower ranks' rows first.
  const ParticleState all = full_set(false, std::uint64_t{1} << 32);  // 64-bit ids
  const RowSlab mine = slab_for(g_rank, kRows);
  const std::string parallel = fresh_dir("part_shuffled", "parallel");
  const std::string serial = fresh_dir("part_shuffled", "serial");
  PartWriter writer(parallel, base_header(), world());
  writer.write(0, 1.5, 99, shuffled_with_halo(rows_of(all, mine), 7 + g_rank));
  if (g_rank == 0) {
    PartWriter(serial, base_header()).write(0, 1.5, 99, all);
    expect_same_file(parallel + "/parts/part_0000.h5", serial + "/parts/part_0000.h5");
    EXPECT_EQ(read_raw(parallel + "/parts/part_0000.h5", "id").bytes.size(), 8 * kRows);
    EXPECT_EQ(file_bytes(parallel + "/parts.xdmf"), file_bytes(serial + "/parts.xdmf"));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiSolverOutput, IndexOfEarlierPartsAndForgetFromAgreeOnEveryRank) {
  const ParticleState all = full_set(false);
  const RowSlab mine = slab_for(g_rank, kRows);
  const std::string parallel = fresh_dir("index", "parallel");
  const std::string serial = fresh_dir("index", "serial");
  if (g_rank == 0) {  // an earlier run: three parts and a damaged one
    PartWriter first(parallel, base_header());
    for (int k = 0; k < 3; ++k) first.write(k, 0.1 * k, k, all);
    std::ofstream(parallel + "/parts/part_0004.h5") << "not an HDF5 file";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  PartWriter writer(parallel, base_header(), world());
  ASSERT_EQ(writer.unreadable_parts().size(), 1u);
  EXPECT_NE(writer.unreadable_parts()[0].find("part_0004.h5"), std::string::npos);
  writer.forget_from(2);
  EXPECT_TRUE(writer.unreadable_parts().empty());
  writer.write_rows(2, 0.25, 2, arrays_of(rows_of(all, mine)), mine.offset);
  if (g_rank == 0) {
    EXPECT_EQ(listing(parallel + "/parts"),
              (std::vector<std::string>{"part_0000.h5", "part_0001.h5", "part_0002.h5"}));
    PartWriter again(serial, base_header());
    again.write(0, 0.0, 0, all);
    again.write(1, 0.1, 1, all);
    again.write(2, 0.25, 2, all);
    EXPECT_EQ(file_bytes(parallel + "/parts.xdmf"), file_bytes(serial + "/parts.xdmf"));
  }
  writer.forget_from(0);
  if (g_rank == 0) {
    EXPECT_TRUE(listing(parallel + "/parts").empty());
    EXPECT_FALSE(fs::exists(parallel + "/parts.xdmf"));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiSolverOutput, BadTypeOnOneRankFailsTheIndexOnEveryRank) {
  const ParticleState all = full_set(false);
  const RowSlab mine = slab_for(g_rank, kRows);
  const std::string dir = fresh_dir("bad_part", "parallel");
  PartWriter writer(dir, base_header(), world());
  writer.write_rows(0, 0.0, 0, arrays_of(rows_of(all, mine)), mine.offset);
  const std::string xdmf_before = g_rank == 0 ? file_bytes(dir + "/parts.xdmf") : "";
  ParticleArrays slab = arrays_of(rows_of(all, mine));
  const int bad = g_size - 1;  // never the rank without rows
  if (g_rank == bad) slab.type[0] = 9;
  expect_io_error_everywhere([&] { writer.write_rows(1, 0.1, 1, slab, mine.offset); },
                             dir + "/parts/part_0001.h5",
                             "not written: rank " + std::to_string(bad) + ": row " +
                                 std::to_string(slab_for(bad, kRows).offset) + " has type code 9");
  if (g_rank == 0) {
    EXPECT_EQ(listing(dir + "/parts"), std::vector<std::string>{"part_0000.h5"});
    EXPECT_EQ(file_bytes(dir + "/parts.xdmf"), xdmf_before);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// ---- parts/excluded.h5

TEST(MpiSolverOutput, ExcludedTableIsTheSerialOneByteForByte) {
  const std::vector<ExcludedParticle> excluded = excluded_set(23);
  const std::string parallel = fresh_dir("excluded", "parallel");
  const std::string serial = fresh_dir("excluded", "serial");
  PartWriter writer(parallel, base_header(), world());
  writer.write_excluded(excluded);
  const std::string name = "/parts/excluded.h5";
  if (g_rank == 0) {
    PartWriter(serial, base_header()).write_excluded(excluded);
    expect_same_datasets(parallel + name, serial + name, with_prefix("", kExcludedDatasets));
    expect_same_file(parallel + name, serial + name);
    EXPECT_EQ(listing(parallel + "/parts"), std::vector<std::string>{"excluded.h5"});
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // Every rank reads the whole table back, collectively.
  {
    h5::Id file = h5::open_file(parallel + name, false, world());
    expect_same_excluded(read_excluded_table(file.get(), {}, world()), excluded);
  }
  writer.write_excluded({});  // no rows: still a valid, complete table
  if (g_rank == 0) {
    PartWriter(serial, base_header()).write_excluded({});
    expect_same_file(parallel + name, serial + name);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiSolverOutput, DifferentExcludedListsFailEveryRank) {
  if (g_size < 2) GTEST_SKIP() << "needs two ranks";
  const std::string dir = fresh_dir("excluded_differ", "parallel");
  PartWriter writer(dir, base_header(), world());
  std::vector<ExcludedParticle> excluded = excluded_set(5);
  if (g_rank == g_size - 1) excluded[2].time += 1e-9;
  expect_io_error_everywhere([&] { writer.write_excluded(excluded); }, dir + "/parts/excluded.h5",
                             "different excluded lists");
  if (g_rank == g_size - 1) excluded.pop_back();
  expect_io_error_everywhere([&] { writer.write_excluded(excluded); }, dir + "/parts/excluded.h5",
                             "different lengths");
  if (g_rank == 0) {
    EXPECT_TRUE(listing(dir + "/parts").empty());
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// ---- checkpoint.h5

std::vector<std::string> checkpoint_datasets(bool history) {
  std::vector<std::string> names = with_prefix("", kPartDatasets);
  if (history) {
    for (const char* n : {"pos_prev", "vel_prev", "rho_prev"}) {
      names.push_back(n);
    }
  }
  for (const std::string& n : with_prefix("excluded/", kExcludedDatasets)) names.push_back(n);
  return names;
}

class MpiCheckpoint : public ::testing::TestWithParam<bool> {};

TEST_P(MpiCheckpoint, FromSlabsIsTheSerialCheckpointAndReadsBackInEvenSlabs) {
  const bool history = GetParam();
  const ParticleState all = full_set(history);
  const RowSlab mine = slab_for(g_rank, kRows);
  const std::string name = history ? "checkpoint_history" : "checkpoint";
  const std::string parallel = fresh_dir(name, "parallel");
  const std::string serial = fresh_dir(name, "serial");
  const std::string one = fresh_dir(name, "one_rank_mpio");
  // The slab's owned rows in id order, then halo rows (copies of the first rows of the set).
  Checkpoint c = checkpoint_of(rows_of(all, mine, {0, 9}));
  write_checkpoint(parallel, base_header(), c, mine.offset, world());
  const std::string file = "/checkpoint.h5";
  if (g_rank == 0) {
    write_checkpoint(serial, base_header(), checkpoint_of(shuffled_with_halo(all, 3)));
    write_checkpoint(one, base_header(), checkpoint_of(all), 0, self());
    expect_same_datasets(parallel + file, serial + file, checkpoint_datasets(history));
    EXPECT_EQ(read_raw(parallel + file, "pos_prev").found, history);
    expect_same_file(parallel + file, serial + file);
    expect_same_file(one + file, serial + file);
    EXPECT_EQ(listing(parallel), std::vector<std::string>{"checkpoint.h5"});
    // Read back serially: every row in id order, every scalar.
    ParticleFileHeader h;
    const Checkpoint back = read_checkpoint(parallel, &h);
    expect_same_state(back.state, all);
    EXPECT_EQ(back.next_output_time, c.next_output_time);
    EXPECT_EQ(back.dt_clamped, c.dt_clamped);
    EXPECT_EQ(h.mass_fluid, base_header().mass_fluid);
  }
  MPI_Barrier(MPI_COMM_WORLD);

  // Read back by every rank: the even slab [r T / N, (r + 1) T / N).
  ParticleFileHeader h;
  const Checkpoint got = read_checkpoint(parallel, &h, world());
  const std::uint64_t first = kRows * g_rank / g_size, end = kRows * (g_rank + 1) / g_size;
  expect_same_state(got.state, rows_of(all, {first, end - first}));
  expect_same_excluded(got.excluded, c.excluded);
  EXPECT_EQ(got.time, c.time);
  EXPECT_EQ(got.step, c.step);
  EXPECT_EQ(got.next_part, c.next_part);
  EXPECT_EQ(got.next_output_time, c.next_output_time);
  EXPECT_EQ(got.verlet_counter, c.verlet_counter);
  EXPECT_EQ(got.dt_previous, c.dt_previous);
  EXPECT_EQ(got.dt_clamped, c.dt_clamped);
  EXPECT_EQ(h.total(), kRows);
  EXPECT_EQ(h.time, c.time);
  EXPECT_EQ(h.b, base_header().b);
}

INSTANTIATE_TEST_SUITE_P(History, MpiCheckpoint, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Symplectic" : "None"; });

TEST(MpiSolverOutput, CheckpointProblemOnOneRankFailsEveryRankAndKeepsTheOldOne) {
  const ParticleState all = full_set(true);
  const RowSlab mine = slab_for(g_rank, kRows);
  const std::string dir = fresh_dir("checkpoint_errors", "parallel");
  write_checkpoint(dir, base_header(), checkpoint_of(rows_of(all, mine)), mine.offset, world());
  const std::string path = dir + "/checkpoint.h5";
  const std::string before = g_rank == 0 ? file_bytes(path) : "";
  const int bad = g_size - 1;  // never the rank without rows

  Checkpoint missing = checkpoint_of(rows_of(all, mine));
  if (g_rank == bad) missing.state.vel_prev.clear();
  const std::string lacks =
      g_size > 1 ? "rank " + std::to_string(bad) + ": vel_prev is allocated on other ranks" : "";
  if (g_size > 1)
    expect_io_error_everywhere(
        [&] { write_checkpoint(dir, base_header(), missing, mine.offset, world()); }, path, lacks);

  Checkpoint short_history = checkpoint_of(rows_of(all, mine));
  if (g_rank == bad) short_history.state.pos_prev.resize(3);
  expect_io_error_everywhere(
      [&] { write_checkpoint(dir, base_header(), short_history, mine.offset, world()); }, path,
      "pos_prev holds");

  // The last rank claims its slab one row later: the slabs no longer tile the rows.
  const std::uint64_t shifted = g_rank == bad ? mine.offset + 1 : mine.offset;
  expect_io_error_everywhere(
      [&] {
        write_checkpoint(dir, base_header(), checkpoint_of(rows_of(all, mine)), shifted, world());
      },
      path, "not written:");
  if (g_rank == 0) {
    EXPECT_EQ(file_bytes(path), before);
    EXPECT_EQ(listing(dir), std::vector<std::string>{"checkpoint.h5"});
  }
  MPI_Barrier(MPI_COMM_WORLD);

  const std::string absent = fresh_dir("checkpoint_errors", "absent");
  expect_io_error_everywhere([&] { read_checkpoint(absent, nullptr, world()); },
                             absent + "/checkpoint.h5", "does not exist");
  if (g_rank == 0) {  // a part copied over the checkpoint
    PartWriter(absent, base_header()).write(0, 0.0, 0, all);
    fs::copy_file(absent + "/parts/part_0000.h5", absent + "/checkpoint.h5");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  expect_io_error_everywhere([&] { read_checkpoint(absent, nullptr, world()); },
                             absent + "/checkpoint.h5", "not a checkpoint");
}

}  // namespace
}  // namespace sph::solver

int main(int argc, char** argv) {
  return sph::test::run_mpi_tests(argc, argv, "test_mpi_solver_output", true,
                                  [](const sph::test::MpiTestWorld& w) {
                                    sph::solver::g_rank = w.rank;
                                    sph::solver::g_size = w.size;
                                    sph::solver::g_dir = w.dir;
                                  });
}
