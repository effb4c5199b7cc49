// The exchange functions at 1-4 ranks (run through mpiexec): migration to the owner of any
// block (a particle that crossed two subdomains in one step), a rank whose subdomain empties,
// a halo that holds every neighbour of every owned particle, and the redistribution by id
// that the output uses.

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/exchange.hpp"
#include "support/mpi_test_main.hpp"

namespace sph::solver {
namespace {

int g_rank = 0, g_size = 1;
constexpr double kH = 0.05;  // cell edge; blocks of 2 cells = 0.1 = the kernel support 2h
constexpr int kSide = 20;    // lattice of kSide^3 particles at spacing kH in [0, 1)^3

CellGrid test_grid() {
  CellGrid g = CellGrid::covering({0, 0, 0}, {1, 1, 1}, kH, 3);
  g.span = 2;
  return g;
}

/// The lattice particles with id % size == rank, with recognisable fields and history.
ParticleState dealt_lattice() {
  ParticleState s;
  for (Field f : {Field::pos_prev, Field::vel_prev}) s.set_has(f, true);
  s.set_has(Field::rho_prev, true);
  for (int k = 0; k < kSide * kSide * kSide; ++k) {
    if (k % g_size != g_rank) continue;
    const double p[3] = {(k % kSide + 0.5) * kH, (k / kSide % kSide + 0.5) * kH,
                         (k / (kSide * kSide) + 0.5) * kH};
    for (int c = 0; c < 3; ++c) {
      s.pos.push_back(p[c]);
      s.pos_prev.push_back(p[c] - 1e-3 * (c + 1));
      s.vel.push_back(static_cast<float>(k) * 0.25f + static_cast<float>(c));
      s.vel_prev.push_back(static_cast<float>(k) * 0.5f - static_cast<float>(c));
    }
    s.rho.push_back(1000.0f + static_cast<float>(k % 97));
    s.rho_prev.push_back(999.0f + static_cast<float>(k % 89));
    s.id.push_back(static_cast<std::uint64_t>(k));
    s.mk.push_back(static_cast<std::uint16_t>(k % 7));
    s.type.push_back(static_cast<std::uint8_t>(k % 4));
  }
  s.owned = s.size();
  return s;
}

void partition_by_count(Decomposition& d, const ParticleState& s) {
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
}

/// Checks that row r still carries particle id's recognisable fields.
void expect_fields(const ParticleState& s, std::size_t r) {
  const std::uint64_t k = s.id[r];
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(s.vel[3 * r + c], static_cast<float>(k) * 0.25f + static_cast<float>(c));
    EXPECT_EQ(s.vel_prev[3 * r + c], static_cast<float>(k) * 0.5f - static_cast<float>(c));
  }
  EXPECT_EQ(s.rho[r], 1000.0f + static_cast<float>(k % 97));
  EXPECT_EQ(s.rho_prev[r], 999.0f + static_cast<float>(k % 89));
  EXPECT_EQ(s.mk[r], k % 7);
  EXPECT_EQ(s.type[r], k % 4);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(s.pos_prev[3 * r + c], s.pos[3 * r + c] - 1e-3 * (c + 1)) << "id " << k;
}

std::uint64_t global_sum(std::uint64_t v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  return v;
}

TEST(Exchange, RanksHoldingDifferentFieldsAreRefusedOnEveryRank) {
  ParticleState s = dealt_lattice();
  EXPECT_NO_THROW(require_same_fields(s, MPI_COMM_WORLD));
  if (g_size == 1) return;
  s.set_has(Field::tau, g_rank == 1);  // held on rank 1 alone
  try {
    require_same_fields(s, MPI_COMM_WORLD);
    ADD_FAILURE() << "rank " << g_rank << ": no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sps_tau held on some ranks only"), std::string::npos)
        << e.what();
  }
}

TEST(Exchange, MigrationPutsEveryParticleOnTheOwnerOfItsBlock) {
  Decomposition d(MPI_COMM_WORLD, test_grid(), 2);
  ParticleState s = dealt_lattice();
  partition_by_count(d, s);
  migrate(s, d, MPI_COMM_WORLD);
  EXPECT_EQ(global_sum(s.owned), static_cast<std::uint64_t>(kSide * kSide * kSide));
  std::uint64_t id_sum = 0;
  for (std::size_t r = 0; r < s.owned; ++r) {
    EXPECT_EQ(d.owner(d.block_of(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2])), g_rank);
    expect_fields(s, r);
    id_sum += s.id[r];
  }
  const std::uint64_t n = kSide * kSide * kSide;
  EXPECT_EQ(global_sum(id_sum), n * (n - 1) / 2);
  // The weights balance: HSFC cuts within a block's weight (8 particles) of the mean.
  std::uint64_t max_owned = s.owned;
  MPI_Allreduce(MPI_IN_PLACE, &max_owned, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_LE(static_cast<double>(max_owned), static_cast<double>(n) / g_size * 1.05 + 8);
}

TEST(Exchange, ParticleCrossingTwoSubdomainsGoesStraightToItsOwner) {
  Decomposition d(MPI_COMM_WORLD, test_grid(), 2);
  ParticleState s = dealt_lattice();
  partition_by_count(d, s);
  migrate(s, d, MPI_COMM_WORLD);
  // The last rank's block farthest along the curve from rank 0: a point owned by rank size-1.
  const int last = g_size - 1;
  std::array<double, 3> target{-1, -1, -1};
  for (int k = 0; k < kSide * kSide * kSide && target[0] < 0; ++k) {
    const double p[3] = {(k % kSide + 0.5) * kH, (k / kSide % kSide + 0.5) * kH,
                         (k / (kSide * kSide) + 0.5) * kH};
    if (d.owner(d.block_of(p[0], p[1], p[2])) == last) target = {p[0], p[1], p[2]};
  }
  ASSERT_GE(target[0], 0);
  std::uint64_t moved_id = ~std::uint64_t{0};
  if (g_rank == 0 && s.owned > 0) {
    moved_id = s.id[0];
    for (int c = 0; c < 3; ++c) {
      s.pos[c] = target[c];
      s.pos_prev[c] = target[c] - 1e-3 * (c + 1);
    }
  }
  MPI_Bcast(&moved_id, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  const MigrationCount m = migrate(s, d, MPI_COMM_WORLD);
  EXPECT_EQ(global_sum(m.sent), g_size > 1 ? 1u : 0u);
  bool here = false;
  for (std::size_t r = 0; r < s.owned; ++r) {
    if (s.id[r] != moved_id) continue;
    here = true;
    expect_fields(s, r);
    EXPECT_EQ(s.pos[3 * r], target[0]);
  }
  EXPECT_EQ(here, g_rank == last);
}

TEST(Exchange, RankWhoseSubdomainEmptiesKeepsWorking) {
  Decomposition d(MPI_COMM_WORLD, test_grid(), 2);
  ParticleState s = dealt_lattice();
  partition_by_count(d, s);
  migrate(s, d, MPI_COMM_WORLD);
  // Every particle of rank 1 jumps into a block of rank 0 (the first lattice point rank 0 owns).
  std::array<double, 3> target{-1, -1, -1};
  for (int k = 0; k < kSide * kSide * kSide && target[0] < 0; ++k) {
    const double p[3] = {(k % kSide + 0.5) * kH, (k / kSide % kSide + 0.5) * kH,
                         (k / (kSide * kSide) + 0.5) * kH};
    if (d.owner(d.block_of(p[0], p[1], p[2])) == 0) target = {p[0], p[1], p[2]};
  }
  if (g_rank == 1) {
    for (std::size_t r = 0; r < s.owned; ++r)
      for (int c = 0; c < 3; ++c) {
        s.pos[3 * r + c] = target[c];
        s.pos_prev[3 * r + c] = target[c] - 1e-3 * (c + 1);
      }
  }
  migrate(s, d, MPI_COMM_WORLD);
  if (g_rank == 1) {
    EXPECT_EQ(s.owned, 0u);
  }
  EXPECT_EQ(global_sum(s.owned), static_cast<std::uint64_t>(kSide * kSide * kSide));
  for (std::size_t r = 0; r < s.owned; ++r) expect_fields(s, r);
  // The halo and the output still work with an empty rank.
  Halo halo(MPI_COMM_WORLD);
  halo.plan(s, d);
  halo.post_full(s);
  halo.finish_full(s);
  EXPECT_EQ(s.size(), s.owned + halo.halo_size());
  s.drop_halo();
  std::uint64_t offset = 0;
  const ParticleState slab = redistribute_by_id(s, kSide * kSide * kSide, MPI_COMM_WORLD, &offset);
  EXPECT_EQ(global_sum(slab.owned), static_cast<std::uint64_t>(kSide * kSide * kSide));
  for (std::size_t r = 0; r < slab.owned; ++r)
    EXPECT_EQ(slab.id[r], offset + r);  // ids 0..n-1, in order
  for (std::size_t r = 0; r < slab.owned; ++r) expect_fields(slab, r);
}

TEST(Exchange, HaloHoldsEveryNeighbourOfEveryOwnedParticle) {
  Decomposition d(MPI_COMM_WORLD, test_grid(), 2);
  ParticleState s = dealt_lattice();
  // Jitter the lattice so that particles sit at every distance from the block faces.
  for (std::size_t r = 0; r < s.owned; ++r)
    for (int c = 0; c < 3; ++c)
      s.pos[3 * r + c] += 0.45 * kH * std::sin(1.7 * static_cast<double>(s.id[r]) + c);
  partition_by_count(d, s);
  migrate(s, d, MPI_COMM_WORLD);
  Halo halo(MPI_COMM_WORLD);
  halo.plan(s, d);
  halo.post_full(s);
  halo.finish_full(s);
  // Every particle everywhere, to count the neighbours within 2h = 0.1 by brute force.
  int mine = static_cast<int>(3 * s.owned);
  std::vector<int> counts(g_size), at(g_size, 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int q = 1; q < g_size; ++q) at[q] = at[q - 1] + counts[q - 1];
  std::vector<double> all(static_cast<std::size_t>(at.back() + counts.back()));
  MPI_Allgatherv(s.pos.data(), mine, MPI_DOUBLE, all.data(), counts.data(), at.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);
  const double r2max = 4 * kH * kH;
  std::uint64_t missing = 0;
  for (std::size_t a = 0; a < s.owned; ++a) {
    std::size_t global = 0, local = 0;
    for (std::size_t b = 0; b < all.size() / 3; ++b) {
      double r2 = 0;
      for (int c = 0; c < 3; ++c)
        r2 += (s.pos[3 * a + c] - all[3 * b + c]) * (s.pos[3 * a + c] - all[3 * b + c]);
      global += r2 < r2max;
    }
    for (std::size_t b = 0; b < s.size(); ++b) {
      double r2 = 0;
      for (int c = 0; c < 3; ++c)
        r2 += (s.pos[3 * a + c] - s.pos[3 * b + c]) * (s.pos[3 * a + c] - s.pos[3 * b + c]);
      local += r2 < r2max;
    }
    missing += global - local;
  }
  EXPECT_EQ(global_sum(missing), 0u);
  EXPECT_EQ(global_sum(halo.halo_size()), global_sum(halo.sent_rows()));
  if (g_size == 1) {
    EXPECT_EQ(halo.halo_size(), 0u);
  }
  // A refresh carries the new positions into the same halo rows.
  const std::size_t halo_rows = s.size() - s.owned;
  const std::vector<double> before(s.pos.begin() + static_cast<long>(3 * s.owned), s.pos.end());
  for (std::size_t r = 0; r < s.owned; ++r) s.pos[3 * r] += 1e-4;
  halo.post_refresh(s);
  halo.finish_refresh(s);
  for (std::size_t k = 0; k < halo_rows; ++k)
    EXPECT_EQ(s.pos[3 * (s.owned + k)], before[3 * k] + 1e-4);
}

}  // namespace
}  // namespace sph::solver

int main(int argc, char** argv) {
  return sph::test::run_mpi_tests(argc, argv, "test_mpi_exchange", false,
                                  [](const sph::test::MpiTestWorld& w) {
                                    sph::solver::g_rank = w.rank;
                                    sph::solver::g_size = w.size;
                                  });
}
