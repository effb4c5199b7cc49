// mDBC's extrapolation to a boundary particle from the fluid around its ghost node: exact for
// a linear density field, the zeroth-order fallback near a free surface, dry and threshold
// cases, and the cell-list pass against the direct sums.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

#include "kernels/wendland.hpp"
#include "neighbour/cell_grid.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/physics/mdbc.hpp"

namespace sph::solver {
namespace {

struct Fluid {
  std::vector<double> x;
  std::vector<float> rho;
};

/// Fluid on a jittered lattice of spacing dp filling z > 0 over [-w, w] (y too in 3D), with
/// rho = rho0 + g . x.
Fluid linear_fluid(int dim, double dp, double w, double top, const double g[3], std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15 * dp, 0.15 * dp);
  Fluid f;
  const int n = static_cast<int>(std::lround(w / dp));
  const int nz = static_cast<int>(std::lround(top / dp));
  for (int k = 0; k < nz; ++k)
    for (int j = dim == 3 ? -n : 0; j <= (dim == 3 ? n : 0); ++j)
      for (int i = -n; i <= n; ++i) {
        const double x = i * dp + jitter(rng), y = dim == 3 ? j * dp + jitter(rng) : 0.0, z = (k + 0.5) * dp + jitter(rng);
        f.x.insert(f.x.end(), {x, y, z});
        f.rho.push_back(static_cast<float>(1000.0 + g[0] * x + g[1] * y + g[2] * z));
      }
  return f;
}

MdbcSettings settings(int dim, bool cubic, double dp) {
  MdbcSettings s;
  s.dim = dim;
  s.cubic = cubic;
  s.h = std::sqrt(double(dim)) * dp;
  s.rho0 = 1000;
  s.mass_fluid = 1000 * std::pow(dp, dim);
  return s;
}

TEST(Mdbc, ALinearDensityFieldIsExtrapolatedExactly) {
  // The first-order correction reproduces constant and linear fields: the boundary particle
  // gets the field's value at its own position, below the fluid, from a ghost node inside it
  // (floats in rho: relative error ~1e-7).
  const double dp = 0.01;
  const double g[3] = {3.0, -2.0, -9.0};  // kg/m^3 per m, a hydrostatic-like gradient
  for (int dim : {2, 3}) {
    for (bool cubic : {false, true}) {
      const Fluid f = linear_fluid(dim, dp, 0.06, 0.08, g, 7);
      const MdbcSettings s = settings(dim, cubic, dp);
      for (double depth : {0.5, 1.5, 2.5}) {  // boundary layers below the surface z = 0
        const double xb[3] = {0.003, dim == 3 ? -0.002 : 0.0, -depth * dp};
        const double xg[3] = {xb[0], xb[1], depth * dp};
        int how = -1;
        const double rho = mdbc_density(s, xb, xg, f.x, f.rho, 0.0f, &how);
        const double exact = 1000.0 + g[0] * xb[0] + g[1] * xb[1] + g[2] * xb[2];
        EXPECT_EQ(how, 0);
        EXPECT_NEAR(rho, exact, 2e-4) << "dim " << dim << " cubic " << cubic << " depth " << depth;
      }
      // A ghost node off the normal line (a corner's diagonal normal) too.
      const double xb[3] = {-0.015, 0.0, -0.015}, xg[3] = {0.015, 0.0, 0.015};
      int how = -1;
      const double rho = mdbc_density(s, xb, xg, f.x, f.rho, 0.0f, &how);
      EXPECT_EQ(how, 0);
      EXPECT_NEAR(rho, 1000.0 + g[0] * xb[0] + g[2] * xb[2], 2e-4);
    }
  }
}

TEST(Mdbc, FallsBackToShepardWhereTheSystemIsSingularAndToRho0WithoutFluid) {
  const double dp = 0.01;
  const MdbcSettings s = settings(2, false, dp);
  // Two fluid particles on one vertical line: the x row of A vanishes (det 0).
  const std::vector<double> x = {0.0, 0.0, 0.005, 0.0, 0.0, 0.015};
  const std::vector<float> rho = {1002.0f, 1001.0f};
  const double xb[3] = {0, 0, -0.005}, xg[3] = {0, 0, 0.005};
  int how = -1;
  const double v = mdbc_density(s, xb, xg, x, rho, 0.0f, &how);
  EXPECT_EQ(how, 1);
  // Shepard: sum m W / sum (m / rho) W over the two.
  WendlandKernel<2, double> k(s.h);
  const double w0 = k.w(0.0), w1 = k.w(0.01);
  EXPECT_NEAR(v, (w0 + w1) / (w0 / 1002.0 + w1 / 1001.0), 1e-9);
  // No fluid within 2h of the ghost node: rho0.
  const double far[3] = {1, 0, 1};
  EXPECT_EQ(mdbc_density(s, xb, far, x, rho, 1234.0f, &how), 1000.0);
  EXPECT_EQ(how, 2);
  // Below MdbcThreshold: the particle keeps its density.
  MdbcSettings t = s;
  t.threshold = 0.5;
  EXPECT_EQ(mdbc_density(t, xb, xg, x, rho, 1234.0f, &how), 1234.0);
  EXPECT_EQ(how, 3);
}

TEST(Mdbc, CellListPassMatchesTheDirectSumsForAnyThreadCount) {
  // A wall of boundary particles under a jittered fluid: the pass over the cell list gives each
  // the value of the direct sums over all the fluid, the same bits for 1 and 2 threads.
  const double dp = 0.01;
  const double g[3] = {0.0, 0.0, -9.81};
  const Fluid f = linear_fluid(3, dp, 0.05, 0.06, g, 3);
  ParticleState s;
  for (int layer = 0; layer < 3; ++layer)
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        s.pos.insert(s.pos.end(), {i * dp, j * dp, -(layer + 0.5) * dp});
        s.rho.push_back(1000.0f);
        s.type.push_back(0);
        s.normal.insert(s.normal.end(), {0.0f, 0.0f, float((2 * layer + 1) * dp)});
      }
  const std::size_t nb = s.rho.size();
  for (std::size_t j = 0; j < f.rho.size(); ++j) {
    s.pos.insert(s.pos.end(), {f.x[3 * j], f.x[3 * j + 1], f.x[3 * j + 2]});
    s.rho.push_back(f.rho[j]);
    s.type.push_back(3);
    s.normal.insert(s.normal.end(), {0.0f, 0.0f, 0.0f});
  }
  for (std::size_t r = 0; r < s.rho.size(); ++r) s.id.push_back(r);
  s.mk.assign(s.rho.size(), 0);
  s.owned = s.rho.size();
  s.has_normal = true;
  const MdbcSettings set = settings(3, false, dp);
  CellList cells;
  CellGrid grid = CellGrid::covering({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}, set.h, 3);
  grid.span = 2;
  cells.build(grid, s.pos, s.id);
  s.permute(cells.order());
  std::vector<float> by_thread[2];
  for (int threads : {1, 2}) {
    ParticleState t = s;
    omp_set_num_threads(threads);
    const MdbcCount c = mdbc_correct(t, cells, {}, {}, set);
    EXPECT_EQ(c.first_order, nb);
    by_thread[threads - 1] = t.rho;
  }
  EXPECT_EQ(by_thread[0], by_thread[1]);
  for (std::size_t r = 0; r < s.owned; ++r) {
    if (s.type[r] == 3) {
      EXPECT_EQ(by_thread[0][r], s.rho[r]);  // fluid untouched
      continue;
    }
    const double xb[3] = {s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]};
    const double xg[3] = {xb[0], xb[1], xb[2] + s.normal[3 * r + 2]};
    int how = -1;
    const float direct = static_cast<float>(mdbc_density(set, xb, xg, f.x, f.rho, 0.0f, &how));
    EXPECT_FLOAT_EQ(by_thread[0][r], direct);
  }
}

}  // namespace
}  // namespace sph::solver
