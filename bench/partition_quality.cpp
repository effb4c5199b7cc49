// Partition quality at N ranks, without running the physics (so N can pass the cores):
// loads a run directory's initial.h5 in parallel (one slab per rank), cuts the blocks with
// Zoltan HSFC weighted by particle count, migrates the particles to their owners and builds
// the halo of a step, then prints one CSV row from rank 0:
//   ranks,particles,max_over_mean,halo_over_owned,max_halo_over_owned,neighbours_mean,
//   neighbours_max,halo_bytes_per_step_mean,halo_bytes_per_step_max,partition_seconds,migrated
// Halo bytes per step: the two Symplectic passes (a full record, then a refresh) of every row
// sent. For comparison a second row gives the same figures for a 1D slab decomposition along x
// (equal particle counts per slab of whole block columns, the layout of earlier MPI ports of
// DualSPHysics), computed from the particle count per block column.
// Usage: mpiexec -n N partition_quality RUNDIR [--header]

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unordered_map>

#include "case/case_reader.hpp"
#include "core/timer.hpp"
#include "io/particle_file.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/exchange.hpp"
#include "solver/physics/interactor.hpp"

using namespace sph;
using namespace sph::solver;

namespace {

void measure(const std::string& dir, bool header_row) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank == 0 && header_row)
    std::printf(
        "method,ranks,particles,max_over_mean,halo_over_owned,max_halo_over_owned,neighbours_mean,"
        "neighbours_max,"
        "halo_bytes_per_step_mean,halo_bytes_per_step_max,partition_seconds,migrated\n");
  const CaseDef c = read_case_file((std::filesystem::path(dir) / "case.xml").string());
  FluidExtent extent{true, 0, 0};
  const ResolvedConstants k = resolve_constants(c, extent);
  const CellGrid grid = interaction_grid(c, k);

  const std::string initial = (std::filesystem::path(dir) / "initial.h5").string();
  const IoComm io = IoComm::over(MPI_COMM_WORLD);
  const ParticleFileHeader header = read_particle_header(initial, io);
  const std::uint64_t total = header.total();
  const std::uint64_t first =
      total * static_cast<std::uint64_t>(rank) / static_cast<std::uint64_t>(size);
  const std::uint64_t last =
      total * static_cast<std::uint64_t>(rank + 1) / static_cast<std::uint64_t>(size);
  ParticleState s = state_from_arrays(read_particle_rows(initial, {first, last - first}, io));

  Decomposition d(MPI_COMM_WORLD, grid, grid.span);
  Timer t;
  std::unordered_map<std::uint64_t, double> count;
  for (std::size_t r = 0; r < s.owned; ++r)
    count[d.block_of(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2])] += 1;
  std::vector<std::uint64_t> blocks;
  std::vector<double> weights;
  for (const auto& [b, w] : count) {
    blocks.push_back(b);
    weights.push_back(w);
  }
  d.partition(blocks, weights);
  const double seconds = t.seconds();
  std::uint64_t migrated = migrate(s, d, MPI_COMM_WORLD).sent;
  Halo halo(MPI_COMM_WORLD);
  halo.plan(s, d);
  halo.post_full(s);
  halo.finish_full(s);
  const double full_bytes = static_cast<double>(halo.bytes_sent_last());
  s.drop_halo();
  halo.post_refresh(s);
  halo.finish_refresh(s);
  const double bytes = full_bytes + static_cast<double>(halo.bytes_sent_last());

  const double owned = static_cast<double>(s.owned);
  const double ratio = owned > 0 ? static_cast<double>(halo.halo_size()) / owned : 0;
  double v_max[4] = {owned, ratio, static_cast<double>(halo.neighbour_ranks()), bytes};
  double v_sum[5] = {owned, static_cast<double>(halo.halo_size()),
                     static_cast<double>(halo.neighbour_ranks()), bytes,
                     static_cast<double>(migrated)};
  MPI_Allreduce(MPI_IN_PLACE, v_max, 4, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, v_sum, 5, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  double partition_seconds = seconds;
  MPI_Allreduce(MPI_IN_PLACE, &partition_seconds, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0) {
    const double mean = v_sum[0] / size;
    std::printf("hsfc,%d,%.0f,%.4f,%.4f,%.4f,%.2f,%.0f,%.0f,%.0f,%.4f,%.0f\n", size, v_sum[0],
                v_max[0] / mean, v_sum[1] / v_sum[0], v_max[1], v_sum[2] / size, v_max[2],
                v_sum[3] / size, v_max[3], partition_seconds, v_sum[4]);
  }

  // The slab decomposition: particles per block column bx, cut into N runs of columns.
  const int columns = (grid.whole[0] + grid.span - 1) / grid.span;
  std::vector<double> hist(static_cast<std::size_t>(columns), 0.0);
  for (std::size_t r = 0; r < s.owned; ++r) {
    const CellCoords cc = grid.global_coords(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]);
    hist[static_cast<std::size_t>(cc[0] / grid.span)] += 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, hist.data(), columns, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  if (rank == 0) {
    double all = 0;
    for (double h : hist) all += h;
    // Slab q ends at the first column where the running count passes (q + 1) / N of all.
    std::vector<int> first_col(static_cast<std::size_t>(size) + 1, columns);
    first_col[0] = 0;
    double run = 0;
    int q = 1;
    for (int c = 0; c < columns && q < size; ++c) {
      run += hist[c];
      while (q < size && run >= all * q / size) first_col[q++] = c + 1;
    }
    double max_owned = 0, halo_sum = 0, max_ratio = 0, max_bytes = 0, bytes_sum = 0, neighbours = 0;
    const double record_bytes = 56 + 40;  // full + refresh record per halo row and step
    for (int r = 0; r < size; ++r) {
      double owned_r = 0;
      for (int c = first_col[r]; c < first_col[r + 1]; ++c) owned_r += hist[c];
      double halo_r = 0;
      int nb = 0;
      if (first_col[r] < first_col[r + 1]) {
        if (first_col[r] > 0) halo_r += hist[first_col[r] - 1], ++nb;
        if (first_col[r + 1] < columns) halo_r += hist[first_col[r + 1]], ++nb;
      }
      max_owned = std::max(max_owned, owned_r);
      halo_sum += halo_r;
      max_ratio = std::max(max_ratio, owned_r > 0 ? halo_r / owned_r : 0.0);
      bytes_sum += halo_r * record_bytes;  // what a rank receives equals what its neighbours send
      max_bytes = std::max(max_bytes, halo_r * record_bytes);
      neighbours += nb;
    }
    std::printf("slab,%d,%.0f,%.4f,%.4f,%.4f,%.2f,%d,%.0f,%.0f,0,0\n", size, all,
                max_owned / (all / size), halo_sum / all, max_ratio, neighbours / size,
                size > 2 ? 2 : size - 1, bytes_sum / size, max_bytes);
  }
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (argc < 2) {
    if (rank == 0) std::fprintf(stderr, "usage: partition_quality RUNDIR [--header]\n");
    MPI_Finalize();
    return 2;
  }
  measure(argv[1],
          argc > 2 && std::string(argv[2]) == "--header");  // Zoltan is freed before MPI ends
  MPI_Finalize();
  return 0;
}
