#pragma once
// The main of a GoogleTest executable run through mpiexec: MPI starts, every rank runs the
// tests, ranks other than 0 print only their failures (tagged with the rank), and the exit code
// is non-zero when any rank failed. With a work directory (argv[1]), rank 0 empties it first.
// Also the bit-mixing helpers the MPI tests build their particle sets with.

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>

namespace sph::test {

struct MpiTestWorld {
  int rank = 0;
  int size = 1;
  std::filesystem::path dir;  ///< argv[1] when a work directory is asked for
};

/// Runs the tests; `setup` gets the world before they start (to fill a test file's globals).
inline int run_mpi_tests(int argc, char** argv, const char* name, bool needs_dir,
                         const std::function<void(const MpiTestWorld&)>& setup) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  MpiTestWorld world;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  if (needs_dir) {
    if (argc < 2) {
      if (world.rank == 0) std::fprintf(stderr, "usage: %s WORK_DIR [gtest flags]\n", argv[0]);
      MPI_Finalize();
      return 2;
    }
    world.dir = argv[1];
    if (world.rank == 0) {
      std::filesystem::remove_all(world.dir);
      std::filesystem::create_directories(world.dir);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  setup(world);
  /// Prints the failures of a rank other than 0 (whose default printer is removed).
  class RankFailurePrinter : public ::testing::EmptyTestEventListener {
   public:
    explicit RankFailurePrinter(int rank) : rank_(rank) {}
    void OnTestPartResult(const ::testing::TestPartResult& r) override {
      if (r.failed())
        std::fprintf(stderr, "rank %d: %s:%d: %s\n", rank_, r.file_name() ? r.file_name() : "?",
                     r.line_number(), r.summary());
    }

   private:
    int rank_;
  };
  auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
  if (world.rank != 0) {
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(world.rank));
  }
  int failed = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (world.rank == 0 && failed)
    std::fprintf(stderr, "%s: FAILED on at least one of %d ranks\n", name, world.size);
  MPI_Finalize();
  return failed ? 1 : 0;
}

/// SplitMix64: a fixed, well-mixed sequence of 64-bit values.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// A value in [-10, 10) with all 53 mantissa bits in use.
inline double full_double(std::uint64_t bits) {
  return (bits >> 11) * 0x1.0p-53 * 20.0 - 10.0;
}

}  // namespace sph::test
