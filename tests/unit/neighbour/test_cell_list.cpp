// The cell list against the brute-force reference on random particles (boundaries, edges,
// outliers, duplicates included), and its sorted order: by (cell, id), independent of the
// input order and of the number of threads.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "neighbour/brute_force.hpp"
#include "neighbour/cell_list.hpp"

namespace sph {
namespace {

struct Particles {
  std::vector<double> pos;  // x y z interleaved
  std::vector<std::uint64_t> id;
  std::size_t size() const { return id.size(); }
  void add(double x, double y, double z) {
    pos.insert(pos.end(), {x, y, z});
    id.push_back(0);  // assigned by finish()
  }
};

/// Gives unique, non-contiguous, shuffled ids.
void assign_ids(Particles& p, std::mt19937_64& rng) {
  std::vector<std::uint64_t> ids(p.size());
  std::iota(ids.begin(), ids.end(), std::uint64_t{0});
  std::shuffle(ids.begin(), ids.end(), rng);
  for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = ids[i] * 7 + (std::uint64_t{1} << 33);
}

/// Random particles in [0, 1]^3 (y irrelevant in 2D) plus the awkward ones: coordinates exactly
/// on cell faces (multiples of `cell`, exact in binary) or one ulp off them, at the box faces
/// and corners, pairs exactly `cell` apart, duplicates, and outliers outside the box.
Particles awkward_particles(std::size_t random_count, double cell, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int faces = static_cast<int>(std::round(1.0 / cell));
  std::uniform_int_distribution<int> face(0, faces);
  Particles p;
  for (std::size_t i = 0; i < random_count; ++i) p.add(u(rng), u(rng), u(rng));
  auto on_face = [&]() {
    const double x = face(rng) * cell;
    switch (rng() % 4) {
      case 0:
        return std::nextafter(x, -1.0);
      case 1:
        return std::nextafter(x, 2.0);
      default:
        return x;
    }
  };
  for (std::size_t i = 0; i < random_count / 3; ++i) {
    const double x = rng() % 2 ? on_face() : u(rng);
    const double y = rng() % 2 ? on_face() : u(rng);
    const double z = rng() % 2 ? on_face() : u(rng);
    p.add(x, y, z);
  }
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0})
      for (double z : {0.0, 1.0}) p.add(x, y, z);
  for (int i = 0; i < 20; ++i) {  // exactly one cell apart: not neighbours (strict <)
    const double x = face(rng) * cell, y = u(rng), z = face(rng) * cell;
    p.add(x, y, z);
    p.add(std::min(x + cell, 1.0), y, z);
  }
  for (int i = 0; i < 20; ++i) {  // duplicates of earlier particles
    const std::size_t k = rng() % p.size();
    p.add(p.pos[3 * k], p.pos[3 * k + 1], p.pos[3 * k + 2]);
  }
  for (double out : {-0.05, -0.3, 1.04, 1.2, 3.0}) {  // clamped into the edge cells
    p.add(out, u(rng), u(rng));
    p.add(u(rng), out, u(rng));
    p.add(u(rng), u(rng), out);
    p.add(out, out, out);
  }
  assign_ids(p, rng);
  return p;
}

Particles random_particles(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) p.add(u(rng), u(rng), u(rng));
  assign_ids(p, rng);
  return p;
}

/// Neighbour lists (input indices, ascending) found through the cell ranges; also the most
/// ranges any particle visited.
template <class List>
std::vector<std::vector<std::uint64_t>> cell_list_neighbours(const List& list,
                                                             std::span<const double> pos,
                                                             double radius, int dim,
                                                             int& max_ranges) {
  const double r2 = radius * radius;
  const auto order = list.order();
  const auto cells = list.cell_of_sorted();
  std::vector<std::vector<std::uint64_t>> neighbours(list.size());
  max_ranges = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::uint64_t i = order[k];
    int ranges = 0;
    list.for_each_neighbour_range(cells[k], [&](auto first, auto last) {
      ++ranges;
      for (auto s = first; s < last; ++s) {
        const std::uint64_t j = order[s];
        if (j != i && distance2(pos, i, j, dim) < r2) neighbours[i].push_back(j);
      }
    });
    max_ranges = std::max(max_ranges, ranges);
    std::sort(neighbours[i].begin(), neighbours[i].end());
  }
  return neighbours;
}

std::size_t pair_count(const std::vector<std::vector<std::uint64_t>>& lists) {
  std::size_t n = 0;
  for (const auto& l : lists) n += l.size();
  return n / 2;
}

struct SearchCase {
  int dim;
  double upper;   // box [0, upper]^3
  double cell;    // cell size
  double radius;  // search radius <= cell * span
  int span = 1;   // neighbour cells visited on each side
};

class CellListVsBruteForce : public ::testing::TestWithParam<SearchCase> {};

TEST_P(CellListVsBruteForce, FindsExactlyTheBruteForcePairs) {
  const SearchCase sc = GetParam();
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Particles p = awkward_particles(1500, 0.125, seed);
    CellGrid grid = CellGrid::covering({0, 0, 0}, {sc.upper, sc.upper, sc.upper}, sc.cell, sc.dim);
    grid.span = sc.span;
    CellList list;
    list.build(grid, p.pos, p.id);
    int max_ranges = 0;
    const auto found = cell_list_neighbours(list, p.pos, sc.radius, sc.dim, max_ranges);
    const auto expected = brute_force_neighbours(p.pos, sc.radius, sc.dim);
    ASSERT_GT(pair_count(expected), p.size());  // the case is not trivially sparse
    EXPECT_EQ(pair_count(found), pair_count(expected)) << "seed " << seed;
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(found[i], expected[i]) << "particle " << i << " seed " << seed;
    }
    const int row = 2 * sc.span + 1;
    EXPECT_LE(max_ranges, sc.dim == 3 ? row * row : row);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Grids, CellListVsBruteForce,
    ::testing::Values(SearchCase{3, 1.0, 0.125, 0.125},  // cells fit the box, radius = cell
                      SearchCase{2, 1.0, 0.125, 0.125},
                      SearchCase{3, 1.03, 0.125, 0.125},  // partial last cell
                      SearchCase{2, 1.03, 0.125, 0.125},
                      SearchCase{3, 1.0, 0.1, 0.09},         // radius below the cell size
                      SearchCase{2, 0.6, 0.07, 0.07},        // box smaller than the particles
                      SearchCase{3, 0.0, 0.125, 0.125},      // one cell holds everything
                      SearchCase{3, 1.0, 0.5, 0.5},          // 2 cells per axis
                      SearchCase{3, 1.0, 0.0625, 0.125, 2},  // cells of half the radius
                      SearchCase{2, 1.03, 0.0625, 0.125, 2}, SearchCase{3, 0.6, 0.05, 0.09, 2}));

/// Checks that the sorted order is by (cell, id) and that the offsets delimit the cells.
template <class List>
void expect_sorted_by_cell_and_id(const List& list, const Particles& p) {
  const CellGrid& g = list.grid();
  const auto order = list.order();
  const auto cells = list.cell_of_sorted();
  ASSERT_EQ(order.size(), p.size());
  ASSERT_EQ(list.cell_offsets().size(), g.count() + 1);
  std::vector<bool> seen(p.size(), false);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto i = order[k];
    ASSERT_LT(i, p.size());
    EXPECT_FALSE(seen[i]);
    seen[i] = true;
    EXPECT_EQ(cells[k], g.cell_of({p.pos[3 * i], p.pos[3 * i + 1], p.pos[3 * i + 2]}));
    EXPECT_GE(k, list.begin(cells[k]));
    EXPECT_LT(k, list.end(cells[k]));
    if (k > 0) {
      const auto prev = order[k - 1];
      EXPECT_TRUE(cells[k - 1] < cells[k] || (cells[k - 1] == cells[k] && p.id[prev] < p.id[i]))
          << "sorted position " << k;
    }
  }
  EXPECT_EQ(list.begin(0), 0u);
  EXPECT_EQ(list.end(g.count() - 1), p.size());
}

std::vector<std::uint64_t> sorted_ids(const CellList& list, const Particles& p) {
  std::vector<std::uint64_t> ids;
  for (auto i : list.order()) ids.push_back(p.id[i]);
  return ids;
}

Particles permuted(const Particles& p, std::uint64_t seed) {
  std::vector<std::size_t> perm(p.size());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  Particles q;
  for (std::size_t k : perm) {
    q.add(p.pos[3 * k], p.pos[3 * k + 1], p.pos[3 * k + 2]);
    q.id.back() = p.id[k];
  }
  return q;
}

TEST(CellList, SortsByCellThenId) {
  for (int dim : {2, 3}) {
    // Cells of tens of particles (insertion sort), and one cell holding all 4000 (std::sort).
    for (double cell : {0.125, 2.0}) {
      const Particles p = awkward_particles(3000, 0.125, 11);
      CellList list;
      list.build(CellGrid::covering({0, 0, 0}, {1, 1, 1}, cell, dim), p.pos, p.id);
      expect_sorted_by_cell_and_id(list, p);
    }
  }
}

TEST(CellList, OrderDoesNotDependOnTheInputOrder) {
  for (int dim : {2, 3}) {
    const Particles p = awkward_particles(3000, 0.125, 5);
    const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, 1, 1}, dim == 3 ? 0.125 : 0.5, dim);
    CellList reference;
    reference.build(grid, p.pos, p.id);
    for (std::uint64_t seed : {21u, 22u, 23u}) {
      const Particles q = permuted(p, seed);
      CellList list;
      list.build(grid, q.pos, q.id);
      EXPECT_EQ(sorted_ids(list, q), sorted_ids(reference, p)) << "dim " << dim;
      EXPECT_TRUE(std::ranges::equal(list.cell_of_sorted(), reference.cell_of_sorted()));
      EXPECT_TRUE(std::ranges::equal(list.cell_offsets(), reference.cell_offsets()));
    }
    // Rebuilding from the sorted order (the solver's next step) changes nothing either.
    Particles sorted;
    for (auto i : reference.order()) {
      sorted.add(p.pos[3 * i], p.pos[3 * i + 1], p.pos[3 * i + 2]);
      sorted.id.back() = p.id[i];
    }
    CellList again;
    again.build(grid, sorted.pos, sorted.id);
    EXPECT_EQ(sorted_ids(again, sorted), sorted_ids(reference, p));
  }
}

/// Restores the OpenMP thread count when a test ends.
class ThreadCount {
 public:
  ThreadCount() : saved_(omp_get_max_threads()) {}
  ~ThreadCount() { omp_set_num_threads(saved_); }

 private:
  int saved_;
};

TEST(CellList, OrderDoesNotDependOnTheThreadCount) {
  ThreadCount restore;
  struct Config {
    int dim;
    std::size_t n;
    double cell;
  };
  // Enough particles for several counting chunks; the last grid (125 000 cells) takes the
  // parallel prefix sum.
  for (const Config c : {Config{3, 60000, 0.05}, Config{2, 40000, 0.01}, Config{3, 100000, 0.02}}) {
    const Particles p = random_particles(c.n, 99);
    const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, 1, 1}, c.cell, c.dim);
    omp_set_num_threads(1);
    CellList one;
    one.build(grid, p.pos, p.id);
    expect_sorted_by_cell_and_id(one, p);
    for (int threads : {2, 3, 4}) {
      omp_set_num_threads(threads);
      CellList many;
      many.build(grid, p.pos, p.id);
      EXPECT_TRUE(std::ranges::equal(many.order(), one.order())) << threads << " threads";
      EXPECT_TRUE(std::ranges::equal(many.cell_offsets(), one.cell_offsets()));
      EXPECT_TRUE(std::ranges::equal(many.cell_of_sorted(), one.cell_of_sorted()));
      // A rebuild into the same object (reused scratch) gives the same again.
      many.build(grid, p.pos, p.id);
      EXPECT_TRUE(std::ranges::equal(many.order(), one.order()));
    }
  }
}

TEST(CellList, SixtyFourBitListMatchesThirtyTwoBit) {
  const Particles p = awkward_particles(2000, 0.125, 8);
  const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, 1, 1}, 0.125, 3);
  CellList narrow;
  CellList64 wide;
  narrow.build(grid, p.pos, p.id);
  wide.build(grid, p.pos, p.id);
  ASSERT_EQ(narrow.size(), wide.size());
  for (std::size_t k = 0; k < narrow.size(); ++k) EXPECT_EQ(narrow.order()[k], wide.order()[k]);
  expect_sorted_by_cell_and_id(wide, p);
}

TEST(CellList, NeighbourRangesAreOnePerRow) {
  for (int dim : {2, 3}) {
    const Particles p = random_particles(dim == 3 ? 20000 : 5000, 3);  // every cell occupied
    const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, 1, 1}, 0.125, dim);
    CellList list;
    list.build(grid, p.pos, p.id);
    for (std::uint64_t c = 0; c < grid.count(); ++c) ASSERT_LT(list.begin(c), list.end(c));
    auto ranges_of = [&](const CellCoords& c) {
      int ranges = 0;
      std::size_t particles = 0;
      list.for_each_neighbour_range(c, [&](auto first, auto last) {
        ++ranges;
        particles += last - first;
      });
      // The same particles as the 3^dim cells one by one.
      std::size_t expected = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = (dim == 3 ? -1 : 0); dy <= (dim == 3 ? 1 : 0); ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const CellCoords d{c[0] + dx, c[1] + dy, c[2] + dz};
            bool inside = true;
            for (int a = 0; a < 3; ++a) inside = inside && d[a] >= 0 && d[a] < grid.n[a];
            if (inside) expected += list.end(grid.index(d)) - list.begin(grid.index(d));
          }
      EXPECT_EQ(particles, expected);
      return ranges;
    };
    const std::int32_t y_mid = dim == 3 ? 4 : 0;
    EXPECT_EQ(ranges_of({4, y_mid, 4}), dim == 3 ? 9 : 3);  // interior: one per row
    EXPECT_EQ(ranges_of({0, 0, 0}), dim == 3 ? 4 : 2);      // corner
    EXPECT_EQ(ranges_of({7, y_mid, 7}), dim == 3 ? 6 : 2);  // edge (3D) / corner (2D)
    for (std::uint64_t c = 0; c < grid.count(); ++c) {
      int by_index = 0;
      list.for_each_neighbour_range(c, [&](auto, auto) { ++by_index; });
      EXPECT_EQ(by_index, ranges_of(grid.coords_of(c)));
      EXPECT_LE(by_index, dim == 3 ? 9 : 3);
    }
  }
}

TEST(CellList, EmptyInputGivesEmptyCells) {
  CellList list;
  const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, 1, 1}, 0.25, 3);
  list.build(grid, {}, {});
  EXPECT_EQ(list.size(), 0u);
  for (std::uint64_t c = 0; c < grid.count(); ++c) EXPECT_EQ(list.begin(c), list.end(c));
  int ranges = 0;
  list.for_each_neighbour_range(std::uint64_t{0}, [&](auto, auto) { ++ranges; });
  EXPECT_EQ(ranges, 0);
}

TEST(CellList, RejectsPositionsThatDoNotMatchTheIds) {
  CellList list;
  const std::vector<double> pos{0.1, 0.2, 0.3, 0.4};
  const std::vector<std::uint64_t> id{1};
  EXPECT_THROW(list.build(CellGrid::covering({0, 0, 0}, {1, 1, 1}, 0.25, 3), pos, id), Error);
}

}  // namespace
}  // namespace sph
