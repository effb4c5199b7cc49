// Particle files through MPI-IO: a collective write from any number of ranks (one of them with
// no rows) stores the same dataset bytes as a serial write of the same particles; collective
// reads give each rank its slab; a problem on one rank makes every rank throw, with no file left.
//
// Usage: mpiexec -n N test_mpi_particle_file WORK_DIR [gtest flags]

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/particle_file.hpp"

#include "support/mpi_test_main.hpp"

namespace sph {
namespace {

namespace fs = std::filesystem;

int g_rank = 0;
int g_size = 1;
fs::path g_dir;

IoComm world() {
  return IoComm::over(MPI_COMM_WORLD);
}

using test::full_double;
using test::splitmix64;

ParticleFileHeader set_header() {
  ParticleFileHeader h;
  h.dim = 3;
  h.dp = 0.01;
  h.h = 0.0173205080756888;
  h.time = 0.75;
  h.step = 4321;
  h.counts = {120, 30, 11, 840};
  h.kernel = "wendland";
  h.rho0 = 1000;
  h.cs = 30.1;
  h.b = 129437.5;
  h.mass_bound = 1e-3;
  h.mass_fluid = 1.0000000000000002e-3;
  return h;
}

/// The same particles on every rank: ids from `first_id` with gaps, types interleaved.
ParticleArrays full_set(const ParticleFileHeader& h, std::uint64_t first_id) {
  ParticleArrays a;
  std::array<std::uint64_t, kParticleTypeCount> left = h.counts;
  std::uint64_t id = first_id;
  for (std::uint64_t i = 0; i < h.total(); ++i) {
    const std::uint64_t r = splitmix64(i);
    int t = static_cast<int>(r % kParticleTypeCount);
    while (left[t] == 0) t = (t + 1) % kParticleTypeCount;
    --left[t];
    a.id.push_back(id);
    id += 1 + r % 5;
    a.type.push_back(static_cast<std::uint8_t>(t));
    a.mk.push_back(static_cast<std::uint16_t>(r >> 48));
    for (int k = 0; k < 3; ++k) a.pos.push_back(full_double(splitmix64(r + k)));
    for (int k = 0; k < 3; ++k)
      a.vel.push_back(static_cast<float>(full_double(splitmix64(r + 7 + k))));
    a.rho.push_back(1000.0f + static_cast<float>(full_double(splitmix64(r + 11))) * 1e-3f);
  }
  return a;
}

/// The rows of `rank`: an even split, except that rank 1 has none when there are 3+ ranks.
RowSlab slab_for(int rank, std::uint64_t total) {
  const bool skip = g_size >= 3;
  if (skip && rank == 1) return {total / 2, 0};
  const std::uint64_t parts = skip ? g_size - 1 : g_size;
  const std::uint64_t k = skip && rank > 1 ? rank - 1 : rank;
  return {k * total / parts, (k + 1) * total / parts - k * total / parts};
}

ParticleArrays rows_of(const ParticleArrays& a, RowSlab s) {
  ParticleArrays out;
  const auto cut = [&](const auto& v, std::size_t per) {
    return std::decay_t<decltype(v)>(v.begin() + s.offset * per,
                                     v.begin() + (s.offset + s.count) * per);
  };
  out.id = cut(a.id, 1);
  out.type = cut(a.type, 1);
  out.mk = cut(a.mk, 1);
  out.pos = cut(a.pos, 3);
  out.vel = cut(a.vel, 3);
  out.rho = cut(a.rho, 1);
  return out;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_rows(const ParticleArrays& got, const ParticleArrays& want) {
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.type, want.type);
  EXPECT_EQ(got.mk, want.mk);
  EXPECT_TRUE(same_bits(got.pos, want.pos));
  EXPECT_TRUE(same_bits(got.vel, want.vel));
  EXPECT_TRUE(same_bits(got.rho, want.rho));
}

/// Stored type, shape and bytes of dataset `name` (read with the stored type: no conversion).
struct RawDataset {
  hid_t type = H5I_INVALID_HID;
  std::vector<hsize_t> dims;
  std::vector<unsigned char> bytes;
};

RawDataset read_raw(const std::string& path, const char* name) {
  RawDataset raw;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t dset = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(dset);
  raw.type = H5Dget_type(dset);
  raw.dims.resize(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, raw.dims.data(), nullptr);
  raw.bytes.resize(H5Sget_simple_extent_npoints(space) * H5Tget_size(raw.type));
  H5Dread(dset, raw.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.bytes.data());
  H5Sclose(space);
  H5Dclose(dset);
  H5Fclose(file);
  return raw;
}

/// Checks that every dataset of `a` and `b` has the same type, shape and bytes.
void expect_same_datasets(const std::string& a, const std::string& b) {
  for (const char* name : {"id", "type", "mk", "pos", "vel", "rho"}) {
    const RawDataset ra = read_raw(a, name);
    const RawDataset rb = read_raw(b, name);
    EXPECT_GT(H5Tequal(ra.type, rb.type), 0) << "dataset " << name << ": stored types differ";
    EXPECT_EQ(ra.dims, rb.dims) << "dataset " << name << ": shapes differ";
    EXPECT_FALSE(ra.bytes.empty()) << "dataset " << name << " is empty";
    EXPECT_TRUE(ra.bytes == rb.bytes) << "dataset " << name << ": bytes differ";
    H5Tclose(ra.type);
    H5Tclose(rb.type);
  }
}

/// Collective write of the slabs, then rank 0 compares with a serial write of the whole set.
void check_collective_write(const std::string& name, std::uint64_t first_id, std::size_t id_bytes) {
  const ParticleFileHeader header = set_header();
  const ParticleArrays all = full_set(header, first_id);
  const RowSlab mine = slab_for(g_rank, header.total());
  const std::string parallel = (g_dir / (name + "_parallel.h5")).string();
  const std::string serial = (g_dir / (name + "_serial.h5")).string();
  EXPECT_NO_THROW(write_particle_file(parallel, header, rows_of(all, mine), mine.offset, world()));
  if (g_rank == 0) {
    write_particle_file(serial, header, all, 0);  // serial path, no MPI calls
    expect_same_datasets(parallel, serial);
    EXPECT_EQ(read_raw(parallel, "id").bytes.size(), header.total() * id_bytes);
    ParticleFileHeader got_header;
    expect_same_rows(read_particle_file(parallel, &got_header), all);
    EXPECT_EQ(got_header.counts, header.counts);
    EXPECT_EQ(got_header.h, header.h);
    EXPECT_EQ(got_header.step, header.step);
  }
  MPI_Barrier(MPI_COMM_WORLD);

  // Collective read with another partition (rank r reads what rank size-1-r wrote).
  const RowSlab other = slab_for(g_size - 1 - g_rank, header.total());
  const ParticleFileHeader read_header = read_particle_header(parallel, world());
  EXPECT_EQ(read_header.total(), header.total());
  expect_same_rows(read_particle_rows(parallel, other, world()), rows_of(all, other));
}

TEST(MpiParticleFile, CollectiveWriteEqualsSerialWrite) {
  check_collective_write("ids32", 0, 4);
}

TEST(MpiParticleFile, CollectiveWriteEqualsSerialWriteWith64BitIds) {
  check_collective_write("ids64", (std::uint64_t{1} << 32) - 100, 8);
}

/// Every rank must throw an IoError containing `expected`, and no file (final or temporary)
/// may be left in the work directory under `name`.
template <class Write>
void expect_collective_failure(const std::string& name, Write write, const std::string& expected) {
  const std::string path = (g_dir / name).string();
  try {
    write(path);
    ADD_FAILURE() << "rank " << g_rank << ": expected IoError containing: " << expected;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (g_rank == 0) {
    for (const auto& entry : fs::directory_iterator(g_dir))
      EXPECT_EQ(entry.path().filename().string().find(name), std::string::npos)
          << "left behind: " << entry.path();
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiParticleFile, BadArraysOnOneRankFailEveryRank) {
  const ParticleFileHeader header = set_header();
  const ParticleArrays all = full_set(header, 0);
  const RowSlab mine = slab_for(g_rank, header.total());
  ParticleArrays local = rows_of(all, mine);
  const int bad = g_size - 1;  // never the rank without rows
  if (g_rank == bad) local.vel.pop_back();
  expect_collective_failure(
      "bad_arrays.h5",
      [&](const std::string& p) { write_particle_file(p, header, local, mine.offset, world()); },
      "rank " + std::to_string(bad) + ": array vel holds");
}

TEST(MpiParticleFile, RowsThatDoNotAddUpFailEveryRank) {
  ParticleFileHeader header = set_header();
  const ParticleArrays all = full_set(header, 0);
  const RowSlab mine = slab_for(g_rank, header.total());
  header.counts[3] -= 1;  // header claims one row less than the ranks pass
  expect_collective_failure(
      "short_header.h5",
      [&](const std::string& p) {
        write_particle_file(p, header, rows_of(all, mine), mine.offset, world());
      },
      "not written:");
}

TEST(MpiParticleFile, OverlappingSlabsFailEveryRank) {
  if (g_size < 2) GTEST_SKIP() << "needs two ranks";
  const ParticleFileHeader header = set_header();
  const ParticleArrays all = full_set(header, 0);
  // Ranks 0 and 1 both claim rows [0, 10); the rest get nothing.
  const RowSlab mine = g_rank < 2 ? RowSlab{0, 10} : RowSlab{0, 0};
  ParticleFileHeader small = header;
  small.counts = {0, 0, 0, 20};
  ParticleArrays local = rows_of(all, mine);
  local.type.assign(local.size(), 3);
  expect_collective_failure(
      "overlap.h5",
      [&](const std::string& p) { write_particle_file(p, small, local, mine.offset, world()); },
      "overlap or leave a gap at row 10");
}

TEST(MpiParticleFile, MissingDirectoryFailsEveryRank) {
  const ParticleFileHeader header = set_header();
  const ParticleArrays all = full_set(header, 0);
  const RowSlab mine = slab_for(g_rank, header.total());
  expect_collective_failure(
      "no_such_dir/p.h5",
      [&](const std::string& p) {
        write_particle_file(p, header, rows_of(all, mine), mine.offset, world());
      },
      "cannot create the file");
}

TEST(MpiParticleFile, BadSlabOnOneRankFailsEveryRank) {
  const ParticleFileHeader header = set_header();
  const ParticleArrays all = full_set(header, 0);
  const std::string path = (g_dir / "slab.h5").string();
  if (g_rank == 0) write_particle_file(path, header, all, 0);
  MPI_Barrier(MPI_COMM_WORLD);
  const int bad = g_size - 1;
  const RowSlab slab =
      g_rank == bad ? RowSlab{header.total(), 1} : slab_for(g_rank, header.total());
  try {
    read_particle_rows(path, slab, world());
    ADD_FAILURE() << "rank " << g_rank << ": expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("rank " + std::to_string(bad) + ": rows [1001, 1002)"),
              std::string::npos)
        << e.what();
  }
}

TEST(MpiParticleFile, MissingFileFailsEveryRank) {
  const std::string path = (g_dir / "absent.h5").string();
  EXPECT_THROW(read_particle_header(path, world()), IoError);
  EXPECT_THROW(read_particle_rows(path, {0, 0}, world()), IoError);
}

}  // namespace
}  // namespace sph

int main(int argc, char** argv) {
  return sph::test::run_mpi_tests(argc, argv, "test_mpi_particle_file", true,
                                  [](const sph::test::MpiTestWorld& w) {
                                    sph::g_rank = w.rank;
                                    sph::g_size = w.size;
                                    sph::g_dir = w.dir;
                                  });
}
