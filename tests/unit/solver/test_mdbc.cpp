// mDBC's extrapolation to a boundary particle from the fluid around its ghost node: exact for
// a linear density field, the zeroth-order fallback near a free surface, dry and threshold
// cases, and the cell-list pass against the direct sums.

#include <gtest/gtest.h>
#include <omp.h>

#include <array>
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
Fluid linear_fluid(int dim, double dp, double w, double top, const double g[3],
                   std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15 * dp, 0.15 * dp);
  Fluid f;
  const int n = static_cast<int>(std::lround(w / dp));
  const int nz = static_cast<int>(std::lround(top / dp));
  for (int k = 0; k < nz; ++k)
    for (int j = dim == 3 ? -n : 0; j <= (dim == 3 ? n : 0); ++j)
      for (int i = -n; i <= n; ++i) {
        const double x = i * dp + jitter(rng), y = dim == 3 ? j * dp + jitter(rng) : 0.0,
                     z = (k + 0.5) * dp + jitter(rng);
        f.x.insert(f.x.end(), {x, y, z});
        f.rho.push_back(static_cast<float>(1000.0 + g[0] * x + g[1] * y + g[2] * z));
      }
  return f;
}

/// Ids in row order, mk 0, every row owned, with normals.
void finish(ParticleState& s) {
  for (std::size_t r = 0; r < s.rho.size(); ++r) s.id.push_back(r);
  s.mk.assign(s.rho.size(), 0);
  s.owned = s.rho.size();
  s.set_has(Field::normal, true);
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
  finish(s);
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

/// A 2D state: a flat bed of three layers under z = 0 over |x| < (half + 1/2) dp (normals up,
/// 2 (k + 1/2) dp), optionally a vertical wall of three layers left of x = 0 moving at wall_u
/// (normals +x), and the fluid particles given (x, z, u, w).
ParticleState wall_state(double dp, bool side_wall, const std::vector<std::array<double, 4>>& fluid,
                         float wall_u, int half = 8) {
  ParticleState s;
  auto add = [&s](double x, double z, float u, const std::array<float, 3>& n, std::uint8_t type) {
    s.pos.insert(s.pos.end(), {x, 0.0, z});
    s.vel.insert(s.vel.end(), {u, 0.0f, 0.0f});
    s.rho.push_back(1000.0f);
    s.type.push_back(type);
    s.normal.insert(s.normal.end(), n.begin(), n.end());
  };
  for (int layer = 0; layer < 3; ++layer)
    for (int i = -half; i < half; ++i)
      add((i + 0.5) * dp, -(layer + 0.5) * dp, 0.0f, {0.0f, 0.0f, float((2 * layer + 1) * dp)}, 0);
  if (side_wall)
    for (int layer = 0; layer < 3; ++layer)
      for (int k = 0; k < 8; ++k)
        add(-(layer + 0.5) * dp, (k + 0.5) * dp, wall_u, {float((2 * layer + 1) * dp), 0.0f, 0.0f},
            1);
  for (const auto& f : fluid) {
    s.pos.insert(s.pos.end(), {f[0], 0.0, f[1]});
    s.vel.insert(s.vel.end(), {float(f[2]), 0.0f, float(f[3])});
    s.rho.push_back(1000.0f);
    s.type.push_back(3);
    s.normal.insert(s.normal.end(), {0.0f, 0.0f, 0.0f});
  }
  finish(s);
  s.vel_prev = s.vel;
  return s;
}

/// Runs the no-penetration pass over `s` (unsorted rows: sorts a copy) and returns the fluid
/// velocities (x, z) in the order given, and the changed count.
std::vector<std::array<float, 2>> no_pen(ParticleState s, double dp, bool verlet,
                                         std::uint64_t* changed,
                                         std::vector<std::array<float, 2>>* prev = nullptr,
                                         double extent = 0.2) {
  MdbcSettings set = settings(2, false, dp);
  set.dp = dp;
  CellList cells;
  CellGrid grid = CellGrid::covering({-extent, -0.2, -0.2}, {extent, 0.2, 0.2}, set.h, 2);
  grid.span = 2;
  cells.build(grid, s.pos, s.id);
  s.permute(cells.order());
  ScratchArena scratch;
  *changed = mdbc_no_penetration(s, cells, {}, {}, set, verlet, scratch);
  std::vector<std::array<float, 2>> out(s.owned), out_prev(s.owned);
  std::size_t nf = 0;
  for (std::size_t r = 0; r < s.owned; ++r) {
    out[s.id[r]] = {s.vel[3 * r], s.vel[3 * r + 2]};
    out_prev[s.id[r]] = {s.vel_prev[3 * r], s.vel_prev[3 * r + 2]};
    nf += s.type[r] == 3;
  }
  out.erase(out.begin(), out.end() - static_cast<std::ptrdiff_t>(nf));
  out_prev.erase(out_prev.begin(), out_prev.end() - static_cast<std::ptrdiff_t>(nf));
  if (prev) *prev = out_prev;
  return out;
}

TEST(NoPenetration, StopsAnApproachInsideTheBandAndNothingElse) {
  // The bed's surface is z = 0. Fluid at its lattice height dp/2 or at dp/4 moving down is
  // untouched (the band starts at dp/4); at dp/8 half of the downward speed goes; on the
  // surface and below it all of it; tangential speed and a particle moving away stay.
  const double dp = 0.01;
  std::uint64_t changed = 0;
  const std::vector<std::array<double, 4>> fluid = {
      {0.0, 0.5 * dp, 0.3, -0.2},      // natural height, approaching
      {0.03, 0.25 * dp, 0.3, -0.2},    // the band's edge
      {-0.03, 0.125 * dp, 0.3, -0.2},  // half way in
      {0.06, 0.0, 0.3, -0.2},          // on the surface
      {-0.06, -0.2 * dp, 0.3, -0.2},   // behind it
      {0.045, 0.1 * dp, 0.3, 0.2},     // close but moving away
  };
  const auto v = no_pen(wall_state(dp, false, fluid, 0.0f), dp, false, &changed);
  ASSERT_EQ(v.size(), fluid.size());
  for (const auto& vi : v) EXPECT_FLOAT_EQ(vi[0], 0.3f);  // tangential: untouched
  EXPECT_FLOAT_EQ(v[0][1], -0.2f);
  EXPECT_FLOAT_EQ(v[1][1], -0.2f);
  EXPECT_NEAR(v[2][1], -0.1f, 1e-6);
  EXPECT_NEAR(v[3][1], 0.0f, 1e-7);
  EXPECT_NEAR(v[4][1], 0.0f, 1e-7);
  EXPECT_FLOAT_EQ(v[5][1], 0.2f);
  EXPECT_EQ(changed, 3u);
}

TEST(NoPenetration, TakesTheWallsMotionAndBothWallsOfACorner) {
  // A side wall moving at +0.5 m/s (a piston) beside the bed: a particle in the corner, inside
  // both bands, moving down and slower than the wall keeps neither approach: it goes with the
  // wall in x and stops in z. One moving faster than the wall is left alone in x. Under Verlet
  // vel_prev takes the same change, the leapfrog's base.
  const double dp = 0.01;
  std::uint64_t changed = 0;
  const std::vector<std::array<double, 4>> fluid = {
      {0.1 * dp, 0.1 * dp, 0.1, -0.3},  // in the corner, overtaken by the wall, sinking
      {0.1 * dp, 0.1 * dp, 0.8, -0.3},  // in the corner, ahead of the wall, sinking
      {0.1 * dp, 3.0 * dp, 0.1, 0.0},   // against the wall higher up, overtaken
  };
  std::vector<std::array<float, 2>> prev;
  const auto v = no_pen(wall_state(dp, true, fluid, 0.5f), dp, true, &changed, &prev);
  ASSERT_EQ(v.size(), 3u);
  const float f = 1.0f - 0.1f / 0.25f;  // the scale at 0.1 dp from each surface: 0.6
  EXPECT_NEAR(v[0][0], 0.1f + f * 0.4f, 1e-6);
  EXPECT_NEAR(v[0][1], -0.3f * (1 - f), 1e-6);
  EXPECT_FLOAT_EQ(v[1][0], 0.8f);
  EXPECT_NEAR(v[1][1], -0.3f * (1 - f), 1e-6);
  EXPECT_NEAR(v[2][0], 0.1f + f * 0.4f, 1e-6);
  EXPECT_FLOAT_EQ(v[2][1], 0.0f);
  EXPECT_EQ(changed, 3u);
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_NEAR(prev[k][0] - float(fluid[k][2]), v[k][0] - float(fluid[k][2]), 1e-6);
    EXPECT_NEAR(prev[k][1] - float(fluid[k][3]), v[k][1] - float(fluid[k][3]), 1e-6);
  }
}

/// A 3D bed of three layers under a jittered fluid (velocity u + shear * z in x), sorted by a
/// cell list; the boundary rows first (`nb` of them, type `wall_type`, resting).
struct SlipScene {
  ParticleState s;
  CellList cells;
  std::vector<double> fx;
  std::vector<float> frho, fv;
  std::size_t nb = 0;
};

SlipScene slip_scene(const MdbcSettings& set, double dp, const float u[3], double shear,
                     std::uint8_t wall_type, int half = 5) {
  SlipScene sc;
  const double g[3] = {0.0, 0.0, -9.81};
  const Fluid f = linear_fluid(3, dp, half * dp, 0.06, g, 11);
  ParticleState& s = sc.s;
  for (int layer = 0; layer < 3; ++layer)
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j) {
        s.pos.insert(s.pos.end(), {i * dp, j * dp, -(layer + 0.5) * dp});
        s.vel.insert(s.vel.end(), {0.0f, 0.0f, 0.0f});
        s.rho.push_back(1000.0f);
        s.type.push_back(wall_type);
        s.normal.insert(s.normal.end(), {0.0f, 0.0f, float((2 * layer + 1) * dp)});
      }
  sc.nb = s.rho.size();
  for (std::size_t j = 0; j < f.rho.size(); ++j) {
    const float v[3] = {static_cast<float>(u[0] + shear * f.x[3 * j + 2]), u[1], u[2]};
    s.pos.insert(s.pos.end(), {f.x[3 * j], f.x[3 * j + 1], f.x[3 * j + 2]});
    s.vel.insert(s.vel.end(), {v[0], v[1], v[2]});
    s.rho.push_back(f.rho[j]);
    s.type.push_back(3);
    s.normal.insert(s.normal.end(), {0.0f, 0.0f, 0.0f});
    sc.fv.insert(sc.fv.end(), {v[0], v[1], v[2]});
  }
  sc.fx = f.x;
  sc.frho = f.rho;
  finish(s);
  const double e = (half + 5) * dp;
  CellGrid grid = CellGrid::covering({-e, -e, -0.1}, {e, e, 0.1}, set.h, 3);
  grid.span = 2;
  sc.cells.build(grid, s.pos, s.id);
  s.permute(sc.cells.order());
  return sc;
}

TEST(MdbcSlip, MirrorsAUniformFlowAsEachModeSays) {
  // Fluid moving at u = (0.3, -0.2, -0.1) m/s over a bed: the Shepard velocity at every ghost
  // node is u (to float rounding), so no-slip gives v_w - (u - v_w), free slip u with its
  // normal (z) component reversed relative to the wall, SlipMode 1 the wall's own velocity
  // untouched; the densities are those of SlipMode 1 to the bit.
  const double dp = 0.01;
  const float u[3] = {0.3f, -0.2f, -0.1f};
  const float wall[3] = {0.05f, 0.0f, 0.02f};
  for (bool moving : {false, true}) {
    MdbcSettings set = settings(3, false, dp);
    const SlipScene sc = slip_scene(set, dp, u, 0.0, moving ? 1 : 0);
    std::vector<float> wall_vel;
    if (moving)
      for (std::size_t r = 0; r < sc.s.owned; ++r) wall_vel.insert(wall_vel.end(), wall, wall + 3);
    const float vw[3] = {moving ? wall[0] : 0.0f, moving ? wall[1] : 0.0f, moving ? wall[2] : 0.0f};
    std::vector<float> rho_mode1;
    for (int mode : {1, 2, 3}) {
      set.slip_mode = mode;
      ParticleState t = sc.s;
      mdbc_correct(t, sc.cells, {}, {}, set, wall_vel);
      if (mode == 1) rho_mode1 = t.rho;
      EXPECT_EQ(t.rho, rho_mode1) << "mode " << mode;
      for (std::size_t r = 0; r < t.owned; ++r) {
        const float* v = &t.vel[3 * r];
        if (t.type[r] == 3) {
          EXPECT_EQ(v[0], sc.s.vel[3 * r]);  // fluid untouched
          continue;
        }
        float expect[3];
        for (int c = 0; c < 3; ++c) {
          if (mode == 1)
            expect[c] = 0.0f;  // the rows' own velocity, which was zero
          else if (mode == 2)
            expect[c] = 2 * vw[c] - u[c];
          else
            expect[c] = c == 2 ? 2 * vw[c] - u[c] : u[c];
        }
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(v[c], expect[c], 2e-6) << "mode " << mode << " c " << c;
      }
    }
  }
}

TEST(MdbcSlip, CellListPassMatchesTheDirectSumsForAnyThreadCount) {
  // A sheared flow (u = 0.2 + 5 z m/s in x, w = -0.05) over a bed 41 x 41 particles wide
  // (15,129 rows: the pass runs in parallel from 4,096): for no-slip and free slip, it gives
  // each boundary particle the direct Shepard sums' velocity within 4 float ulps of the
  // largest component (the sums run in another order), the same bits for 1 and 2 threads.
  const double dp = 0.01;
  const float u[3] = {0.2f, 0.0f, -0.05f};
  for (int mode : {2, 3}) {
    MdbcSettings set = settings(3, false, dp);
    set.slip_mode = mode;
    const SlipScene sc = slip_scene(set, dp, u, 5.0, 0, 20);
    std::vector<float> by_thread[2];
    for (int threads : {1, 2}) {
      ParticleState t = sc.s;
      omp_set_num_threads(threads);
      mdbc_correct(t, sc.cells, {}, {}, set);
      by_thread[threads - 1] = t.vel;
    }
    EXPECT_EQ(by_thread[0], by_thread[1]);
    double largest = 0;
    for (std::size_t r = 0; r < sc.s.owned; ++r) {
      if (sc.s.type[r] == 3) continue;
      const double xg[3] = {sc.s.pos[3 * r], sc.s.pos[3 * r + 1],
                            sc.s.pos[3 * r + 2] + sc.s.normal[3 * r + 2]};
      float direct[3];
      mdbc_velocity(set, xg, &sc.s.normal[3 * r], nullptr, sc.fx, sc.frho, sc.fv, direct);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(by_thread[0][3 * r + c], direct[c], 4 * 6e-8 * 0.6)
            << "mode " << mode << " row " << r;
        largest = std::max(largest, std::abs(double(direct[0])));
      }
      // The ghost node sees the shear: the x velocity mirrored from deeper nodes is larger.
      if (mode == 2) {
        EXPECT_LT(direct[0], -0.2f);
      } else {
        EXPECT_GT(direct[0], 0.2f);
      }
    }
    EXPECT_GT(largest, 0.3);  // the deepest layer's ghost node lies 2.5 dp up: u ~ 0.33
  }
}

TEST(MdbcSlip, ADryGhostNodeGivesTheWallsVelocity) {
  const double dp = 0.01;
  MdbcSettings s = settings(2, false, dp);
  s.slip_mode = 2;
  const std::vector<double> x = {0.0, 0.0, 0.005};
  const std::vector<float> rho = {1000.0f}, v = {1.0f, 0.0f, 0.0f};
  const float normal[3] = {0.0f, 0.0f, 0.01f}, wall[3] = {0.1f, 0.0f, 0.0f};
  const double far[3] = {1, 0, 1}, near[3] = {0, 0, 0.005};
  float out[3];
  mdbc_velocity(s, far, normal, wall, x, rho, v, out);
  EXPECT_EQ(out[0], 0.1f);
  EXPECT_EQ(out[2], 0.0f);
  mdbc_velocity(s, near, normal, wall, x, rho, v, out);  // one particle: v_g = 1
  EXPECT_FLOAT_EQ(out[0], 0.2f - 1.0f);
  s.threshold = 10;  // below MdbcThreshold: the wall's velocity too
  mdbc_velocity(s, near, normal, wall, x, rho, v, out);
  EXPECT_EQ(out[0], 0.1f);
}

TEST(MdbcSlip, WarnsOfNoSlipWithArtificialViscosityOnly) {
  ASSERT_EQ(mdbc_warnings(2, 2, 1).size(), 1u);
  EXPECT_NE(mdbc_warnings(2, 2, 1)[0].find("ViscoTreatment 2"), std::string::npos);
  EXPECT_TRUE(mdbc_warnings(2, 2, 2).empty());  // laminar (+ SPS): the validated use
  EXPECT_TRUE(mdbc_warnings(2, 1, 1).empty());
  EXPECT_TRUE(mdbc_warnings(2, 3, 1).empty());
}

TEST(NoPenetration, SameBitsForOneAndTwoThreads) {
  // 6,000 fluid particles at random over a bed 2 m long, from 0.3 dp inside it to 2 dp above,
  // with random velocities: the pass (parallel from 4,096 rows) changes the same particles by
  // the same bits on 1 and 2 threads.
  const double dp = 0.01;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uz(-0.3 * dp, 2.0 * dp), uv(-0.5, 0.5);
  std::vector<std::array<double, 4>> fluid(6000);
  for (auto& f : fluid) f = {ux(rng), uz(rng), uv(rng), uv(rng)};
  const ParticleState s = wall_state(dp, false, fluid, 0.0f, 100);
  std::vector<std::array<float, 2>> by_thread[2];
  std::uint64_t changed[2] = {0, 0};
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    by_thread[threads - 1] = no_pen(s, dp, false, &changed[threads - 1], nullptr, 1.1);
  }
  EXPECT_EQ(changed[0], changed[1]);
  // In the band (z < dp/4: 0.55 of the 2.3 dp drawn) and moving down (half): 717 expected,
  // a binomial spread of 25.
  EXPECT_NEAR(static_cast<double>(changed[0]), 6000 * 0.55 / 2.3 * 0.5, 100.0);
  EXPECT_EQ(by_thread[0], by_thread[1]);
}

}  // namespace
}  // namespace sph::solver
