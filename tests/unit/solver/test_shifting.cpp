// Particle shifting: the loop's sums against hand computations, the blocking of each mode,
// the free-surface detection on a lattice, and the displacement rule.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernels/wendland.hpp"
#include "solver/physics/interaction.hpp"
#include "solver/physics/shifting.hpp"
#include "solver/physics/viscosity.hpp"

namespace sph::solver {
namespace {

constexpr double kH = 0.02;
constexpr double kDp = 0.01;
constexpr float kMass = 0.001f;        // rho0 dp^3
constexpr float kMassBound = 0.0012f;  // unlike the fluid's, so that a mix-up shows

/// The constants of the test; in 2D the masses are rho0 dp^2 (times the 3D ones / dp).
PhysicsConstants constants(int dim = 3) {
  PhysicsConstants c;
  c.h = static_cast<float>(kH);
  c.eta2 = static_cast<float>(0.01 * kH * kH);
  c.mass_fluid = dim == 3 ? kMass : static_cast<float>(kMass / kDp);
  c.mass_bound = dim == 3 ? kMassBound : static_cast<float>(kMassBound / kDp);
  c.rho0 = 1000;
  c.cs0 = 30;
  c.gamma = 7;
  c.b = c.cs0 * c.cs0 * c.rho0 / c.gamma;
  c.visco = 0.1f;
  return c;
}

struct Eos {
  float pressure(float) const { return 0; }
};

/// Adds a particle of `type` at p with density rho.
void add(ParticleState& s, double x, double y, double z, std::uint8_t type, float rho = 1000) {
  s.pos.insert(s.pos.end(), {x, y, z});
  s.vel.insert(s.vel.end(), {0, 0, 0});
  s.rho.push_back(rho);
  s.type.push_back(type);
  s.id.push_back(s.id.size());
  s.mk.push_back(1);
  s.owned = s.id.size();
}

/// The shifting sums of every particle of `s` (sorted in place by the cell list) for `mode`,
/// in Dim dimensions (2: the x-z plane).
template <int Dim = 3>
Derivatives sums(ParticleState& s, int mode) {
  const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, Dim == 3 ? 1.0 : 0.0, 1}, 2 * kH, Dim);
  CellList cells;
  cells.build(grid, s.pos, s.id);
  s.permute(cells.order());
  ScratchArena scratch;
  const ScratchArena::Scope loaded(scratch);
  HotParticles hot;
  const PhysicsConstants c = constants(Dim);
  const Eos eos{};
  hot.fill(
      s, s.size(), {}, grid.origin, [&eos](std::uint8_t, float rho) { return eos.pressure(rho); },
      MaterialArrays::of(MaterialTable::standard(c.mass_fluid, c.mass_bound, c.rho0, c.b, 7)),
      scratch);
  hot.fill_shift(s, s.size(), {}, mode);
  Derivatives d;
  d.with_shift = true;
  d.begin_pass(s.owned);
  const WendlandKernel<Dim, float> kernel(kH);
  interact<Dim, WendlandKernel<Dim, float>, ArtificialViscosity, NoDiffusion, true>(
      hot, cells, PassRows{}, kernel, c, d);
  return d;
}

std::size_t row_of_id(const ParticleState& s, std::uint64_t id) {
  for (std::size_t r = 0; r < s.size(); ++r)
    if (s.id[r] == id) return r;
  return s.size();
}

/// (dW/dr)/r of the Wendland kernel in 3D, in double.
double wendland_f(double r) {
  const double q = r / kH;
  if (q >= 2) return 0;
  const double ad = 21.0 / (16.0 * std::numbers::pi * kH * kH * kH);
  return -5.0 * ad * std::pow(1 - q / 2, 3) / (kH * kH);
}

TEST(Shifting, SumsOfAFewNeighboursByHand) {
  // A fluid particle (id 0) with a fluid neighbour, a fixed and a moving boundary particle.
  const double xa = 0.5, ya = 0.5, za = 0.5;
  const double nb[3][3] = {{0.015, 0.0, 0.005}, {-0.01, 0.004, -0.012}, {0.0, 0.01, 0.02}};
  const std::uint8_t types[3] = {3, 0, 1};
  const float rhos[3] = {1001, 1003, 998};
  auto make = [&] {
    ParticleState s;
    add(s, xa, ya, za, 3);
    for (int k = 0; k < 3; ++k)
      add(s, xa + nb[k][0], ya + nb[k][1], za + nb[k][2], types[k], rhos[k]);
    return s;
  };
  double g[3] = {0, 0, 0}, g_abs[3] = {0, 0, 0}, div = 0;
  for (int k = 0; k < 3; ++k) {
    const double rx = -nb[k][0], ry = -nb[k][1], rz = -nb[k][2];  // r_ab = x_a - x_b
    const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
    const double vf = (types[k] == 3 ? kMass : kMassBound) / rhos[k] * wendland_f(r);
    const double term[3] = {vf * rx, vf * ry, vf * rz};
    for (int c = 0; c < 3; ++c) {
      g[c] += term[c];
      g_abs[c] += std::abs(term[c]);
    }
    div -= vf * r * r;
  }
  // Shifting 3: every neighbour counts and none stops the shift.
  ParticleState s = make();
  const Derivatives d = sums(s, 3);
  const float* a = d.shift.data() + 4 * row_of_id(s, 0);
  // Positions are float relative to the grid origin (error 6e-8 m over separations of
  // 0.012 m or more: relative 1e-5 of each term, times the factor's sensitivity
  // d ln f / d ln r of at most 5 here): 5e-5 of the sum of the terms' magnitudes, which bounds
  // the error where the terms cancel (grad C's z component) as where they add (div r).
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], g[c], 5e-5 * g_abs[c]) << c;
  EXPECT_NEAR(a[3], div, 5e-5 * div);
  EXPECT_GT(div, 0);
  // Boundary rows carry no sums.
  for (std::uint64_t id = 1; id < 4; ++id) {
    const float* b = d.shift.data() + 4 * row_of_id(s, id);
    if (s.type[row_of_id(s, id)] != 3) {
      EXPECT_EQ(b[0], 0);
      EXPECT_EQ(b[3], 0);
    }
  }
  // Shifting 1: the boundary neighbours stop it; Shifting 2: the fixed one does.
  for (int mode : {1, 2}) {
    ParticleState t = make();
    const Derivatives e = sums(t, mode);
    EXPECT_EQ(e.shift[4 * row_of_id(t, 0) + 3], Derivatives::kShiftBlocked) << mode;
  }
  // Without the fixed particle, Shifting 2 shifts (the moving one does not stop it), 1 does not.
  for (int mode : {1, 2}) {
    ParticleState t;
    add(t, xa, ya, za, 3);
    add(t, xa + nb[0][0], ya + nb[0][1], za + nb[0][2], 3, rhos[0]);
    add(t, xa + nb[2][0], ya + nb[2][1], za + nb[2][2], 1, rhos[2]);
    const Derivatives e = sums(t, mode);
    const float flag = e.shift[4 * row_of_id(t, 0) + 3];
    if (mode == 1) {
      EXPECT_EQ(flag, Derivatives::kShiftBlocked);
    } else {
      EXPECT_GT(flag, 0);
    }
  }
}

/// A 9 x 9 x 9 block of fluid on a cubic lattice of spacing dp; returns the id at (i, j, k).
ParticleState lattice(std::uint64_t* centre, std::uint64_t* top) {
  ParticleState s;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) {
        if (i == 4 && j == 4 && k == 4) *centre = s.id.size();
        if (i == 4 && j == 4 && k == 8) *top = s.id.size();
        add(s, 0.4 + i * kDp, 0.4 + j * kDp, 0.4 + k * kDp, 3);
      }
  return s;
}

TEST(Shifting, DivergenceOfPositionFindsTheFreeSurface) {
  std::uint64_t centre = 0, top = 0;
  ParticleState s = lattice(&centre, &top);
  const Derivatives d = sums(s, 3);
  const float* c = d.shift.data() + 4 * row_of_id(s, centre);
  const float* t = d.shift.data() + 4 * row_of_id(s, top);
  // Inside: div r is the dimension up to the lattice sum's quadrature error (a C2 kernel at
  // h = 2 dp: 0.06 % here; allowed 0.2 %), and grad C vanishes by symmetry up to the float
  // rounding of some 250 terms of either sign, each below the one-sided sum at the surface
  // (|t[2]| ~ 35 m^-1): a few 1e-7 of it; allowed 1e-5.
  EXPECT_NEAR(c[3], 3.0, 0.006);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], 0.0, 1e-5 * std::abs(t[2])) << k;
  // On the top face only the lower half of the support holds particles: div r about half of 3,
  // below DualSPHysics's 3D threshold 2.75, and grad C points down, into the fluid.
  EXPECT_LT(t[3], 2.75);
  EXPECT_GT(t[3], 1.0);
  EXPECT_LT(t[2], 0);
  EXPECT_NEAR(t[0], 0, 1e-5 * std::abs(t[2]));
  EXPECT_NEAR(t[1], 0, 1e-5 * std::abs(t[2]));
}

TEST(Shifting, TwoDimensionalLattice) {
  // 15 x 15 particles in the x-z plane: inside div r is 2 (quadrature error 0.08 % here;
  // allowed 0.2 %) and grad C has no y component; at the top below DualSPHysics's 2D
  // threshold 1.5.
  ParticleState s;
  std::uint64_t centre = 0, top = 0;
  for (int k = 0; k < 15; ++k)
    for (int i = 0; i < 15; ++i) {
      if (i == 7 && k == 7) centre = s.id.size();
      if (i == 7 && k == 14) top = s.id.size();
      add(s, 0.4 + i * kDp, 0, 0.4 + k * kDp, 3);
    }
  const Derivatives d = sums<2>(s, 3);
  const float* c = d.shift.data() + 4 * row_of_id(s, centre);
  const float* t = d.shift.data() + 4 * row_of_id(s, top);
  EXPECT_NEAR(c[3], 2.0, 0.004);
  EXPECT_EQ(c[1], 0.0f);
  EXPECT_EQ(t[1], 0.0f);
  EXPECT_LT(t[3], 1.5);
  EXPECT_GT(t[3], 0.5);
  EXPECT_LT(t[2], 0);
  EXPECT_NEAR(c[0], 0.0, 1e-5 * std::abs(t[2]));
  EXPECT_NEAR(c[2], 0.0, 1e-5 * std::abs(t[2]));
}

TEST(Shifting, ADisplacedParticleIsMovedBackTowardsItsSite) {
  std::uint64_t centre = 0, top = 0;
  ParticleState s = lattice(&centre, &top);
  const double off[3] = {0.2 * kDp, -0.1 * kDp, 0.15 * kDp};
  std::size_t r = row_of_id(s, centre);
  for (int c = 0; c < 3; ++c) s.pos[3 * r + c] += off[c];
  Derivatives d = sums(s, 3);
  r = row_of_id(s, centre);
  const float grad[3] = {d.shift[4 * r], d.shift[4 * r + 1], d.shift[4 * r + 2]};
  // The particle moves at 1 m/s for dt = 1e-4 s: A h |v| dt = -4e-6 m per unit of grad C.
  for (std::size_t q = 0; q < s.size(); ++q) s.vel[3 * q] = 1.0f;
  ShiftSettings k;
  k.dim = 3;
  k.coef = -2;
  k.h = kH;
  k.max_distance = 0.1 * kDp;
  shifting_displacement(s, d, 1e-4, k);
  const float* dr = d.shift.data() + 4 * r;
  const double along = (dr[0] * off[0] + dr[1] * off[1] + dr[2] * off[2]);
  const double off_len = std::sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]);
  const double dr_len =
      std::sqrt(double(dr[0]) * dr[0] + double(dr[1]) * dr[1] + double(dr[2]) * dr[2]);
  // Back towards the site (the component against the offset is most of the move), by less than
  // the offset, so the step does not overshoot.
  EXPECT_LT(along, -0.9 * dr_len * off_len);
  EXPECT_GT(dr_len, 0);
  EXPECT_LT(dr_len, off_len);
  // Exactly A h |v| dt grad C (below the cap, no surface threshold).
  for (int c = 0; c < 3; ++c)
    EXPECT_FLOAT_EQ(dr[c], static_cast<float>(-2 * kH * 1.0 * 1e-4 * grad[c])) << c;
}

TEST(Shifting, DisplacementRule) {
  ParticleState s;
  for (int q = 0; q < 6; ++q) add(s, 0, 0, 0, q == 5 ? 0 : 3);
  for (int q = 0; q < 6; ++q) {
    s.vel[3 * q] = 3.0f;
    s.vel[3 * q + 2] = 4.0f;  // |v| = 5
  }
  Derivatives d;
  d.with_shift = true;
  d.begin_pass(6);
  const float rows[6][4] = {{1, 0, -2, 3.0f},    // 0: div r above dim
                            {10, 0, -20, 2.0f},  // 1: div r = dim: the whole move
                            {10, 0, -20, 1.0f},  // 2: below TFS
                            {10, 0, -20, Derivatives::kShiftBlocked},  // 3: blocked
                            {1e4f, 0, 0, 3.0f},                        // 4: capped
                            {10, 0, -20, 3.0f}};                       // 5: a boundary row
  for (int q = 0; q < 6; ++q)
    for (int c = 0; c < 4; ++c) d.shift[4 * q + c] = rows[q][c];
  ShiftSettings k;
  k.dim = 2;
  k.coef = -2;
  k.tfs = 1.5;
  k.h = kH;
  k.max_distance = 0.1 * kDp;
  const double dt = 1e-4;
  const double base = -2 * kH * 5 * dt;  // A h |v| dt = -2e-5 m
  const ShiftCount count = shifting_displacement(s, d, dt, k);
  EXPECT_EQ(count.moved, 3u);  // rows 0, 1 and 4
  EXPECT_EQ(count.capped, 1u);
  // Row 0: div 3 above dim: scale (3 - 1.5) / (2 - 1.5) = 3.
  EXPECT_FLOAT_EQ(d.shift[0], static_cast<float>(3 * base * 1));
  EXPECT_FLOAT_EQ(d.shift[2], static_cast<float>(3 * base * -2));
  EXPECT_FLOAT_EQ(d.shift[4 + 0], static_cast<float>(base * 10));
  EXPECT_FLOAT_EQ(d.shift[4 + 2], static_cast<float>(base * -20));
  EXPECT_FLOAT_EQ(d.shift[4 + 3], 2.0f);  // div r kept
  for (int q : {2, 3, 5})
    for (int c = 0; c < 3; ++c) EXPECT_EQ(d.shift[4 * q + c], 0.0f) << q << " " << c;
  // Row 4: |dr| = 3 * 2e-5 * 1e4 = 0.6 m, capped to 0.1 dp along -x.
  EXPECT_FLOAT_EQ(d.shift[16], static_cast<float>(-0.1 * kDp));
  EXPECT_EQ(d.shift[18], 0.0f);
  // Without detection (TFS 0) row 2 moves by the whole A h |v| dt grad C.
  k.tfs = 0;
  d.shift[8] = 10;
  d.shift[10] = -20;
  shifting_displacement(s, d, dt, k);
  EXPECT_FLOAT_EQ(d.shift[8], static_cast<float>(base * 10));
}

}  // namespace
}  // namespace sph::solver
