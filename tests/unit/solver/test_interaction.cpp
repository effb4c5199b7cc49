// The interaction loop against hand computations of one pair, and its conservation properties.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kernels/cubic_spline.hpp"
#include "kernels/wendland.hpp"
#include "solver/physics/interaction.hpp"
#include "solver/physics/viscosity.hpp"

namespace sph::solver {
namespace {

constexpr double kH = 0.02;

PhysicsConstants constants() {
  PhysicsConstants c;
  c.h = static_cast<float>(kH);
  c.eta2 = static_cast<float>(0.01 * kH * kH);
  c.mass_fluid = 0.001f;
  c.mass_bound = 0.001f;
  c.rho0 = 1000;
  c.cs0 = 30;
  c.gamma = 7;
  c.b = c.cs0 * c.cs0 * c.rho0 / c.gamma;
  c.visco = 0.1f;
  c.visco_bound_factor = 1;
  c.ddt_value = 0.1f;
  return c;
}

/// Two particles a (row 0) and b (row 1).
ParticleState two_particles(double dx, double dz, float vax, float vbx, float rho_a, float rho_b,
                            std::uint8_t type_b = 3) {
  ParticleState s;
  s.owned = 2;
  s.pos = {0.5, 0.5, 0.5, 0.5 + dx, 0.5, 0.5 + dz};
  s.vel = {vax, 0, 0, vbx, 0, 0};
  s.rho = {rho_a, rho_b};
  s.type = {3, type_b};
  s.id = {0, 1};
  s.mk = {1, 1};
  return s;
}

/// The pressure of the test, computed independently of the solver's evaluator.
struct TestEos {
  double b, rho0;
  float pressure(float rho) const {
    return static_cast<float>(b * (std::pow(rho / rho0, 7.0) - 1));
  }
};

template <class Visc, class Diff>
Derivatives run(ParticleState& s, const PhysicsConstants& c) {
  const CellGrid grid = CellGrid::covering({0, 0, 0}, {1, 1, 1}, 2 * kH, 3);
  CellList cells;
  cells.build(grid, s.pos, s.id);
  s.permute(cells.order());
  ScratchArena scratch;
  const ScratchArena::Scope loaded(scratch);
  HotParticles hot;
  const TestEos eos{c.b, c.rho0};
  hot.fill(
      s, s.size(), {}, grid.origin, [&eos](std::uint8_t, float rho) { return eos.pressure(rho); },
      MaterialArrays::of(MaterialTable::standard(c.mass_fluid, c.mass_bound, c.rho0, c.b, 7)),
      scratch);
  Derivatives d;
  if constexpr (Visc::kSps) {
    if (!s.has(Field::tau)) {
      s.set_has(Field::tau, true);
      s.tau.assign(6 * s.size(), 0.0f);
    }
    hot.fill_tau(s, s.size(), {}, scratch);
    d.with_tau = true;
  }
  d.begin_pass(s.owned);
  const WendlandKernel<3, float> kernel(kH);
  interact<3, WendlandKernel<3, float>, Visc, Diff>(hot, cells, PassRows{}, kernel, c, d);
  return d;
}

/// Hand computation, in double, of the Wendland gradient factor (dW/dr)/r.
double wendland_f(double r) {
  const double q = r / kH;
  const double ad = 21.0 / (16.0 * std::numbers::pi * kH * kH * kH);
  return -5.0 * ad * std::pow(1 - q / 2, 3) / (kH * kH);
}

TEST(Interaction, PressureAndArtificialViscosityOfOnePair) {
  PhysicsConstants c = constants();
  c.gravity[2] = 0;
  const double r = 0.025;
  ParticleState s = two_particles(r, 0, 1.0f, -1.0f, 1002, 1001);  // approaching
  const Derivatives d = run<ArtificialViscosity, NoDiffusion>(s, c);
  const double f = wendland_f(r);
  const double pa = c.b * (std::pow(1002.0 / 1000, 7) - 1),
               pb = c.b * (std::pow(1001.0 / 1000, 7) - 1);
  const double dx = -r;   // x_a - x_b
  const double dv = 2.0;  // v_a - v_b
  const double m = c.mass_fluid;
  // Pressure: -m (Pa + Pb)/(rho_a rho_b) F dx.
  const double acc_p = -m * (pa + pb) / (1002.0 * 1001.0) * f * dx;
  // Artificial viscosity: v.r = dv dx < 0; mu = h v.r/(r^2 + eta^2); Pi = -alpha cs0 mu / rho_bar.
  const double vr = dv * dx;
  const double mu = kH * vr / (r * r + 0.01 * kH * kH);
  const double pi = -0.1 * 30 * mu / 1001.5;
  const double acc_v = -m * pi * f * dx;
  // Continuity: m F v.r.
  const double drho = m * f * vr;
  // Tolerance: the loop holds positions as float relative to the grid origin (|x| <= 1 m, so
  // each is off by up to 6e-8 m); the gradient factor's sensitivity d ln f / d ln r =
  // 3 (q/2) / (1 - q/2) = 5 at q = 1.25 turns 2 x 6e-8 / 0.025 into 2.4e-5.
  const double tol = 3e-5;
  EXPECT_NEAR(d.ace[0], acc_p + acc_v, tol * std::abs(acc_p + acc_v));
  EXPECT_EQ(d.ace[3], -d.ace[0]);  // Newton's third law, exactly: the pair terms are antisymmetric
  EXPECT_NEAR(d.drho[0], drho, tol * std::abs(drho));
  EXPECT_EQ(d.drho[1], d.drho[0]);
  EXPECT_NEAR(d.ace[1], 0, 1e-12);
  EXPECT_NEAR(d.ace[2], 0, 1e-12);
  EXPECT_NEAR(d.max_visc, std::max(0.0, vr / (r * r + 0.01 * kH * kH)), 1e-6);
}

TEST(Interaction, LaminarViscosityOfOnePair) {
  PhysicsConstants c = constants();
  c.gravity[2] = 0;
  c.visco = 1e-6f;
  const double r = 0.018;
  ParticleState s =
      two_particles(r, 0, 0.5f, 0.1f, 1000, 1000);  // equal density: no pressure force
  const Derivatives d = run<LaminarViscosity, NoDiffusion>(s, c);
  const double f = wendland_f(r);
  // Lo & Shao: m 4 nu (r.gradW) / ((rho_a + rho_b)(r^2 + eta^2)) v_ab, r.gradW = F r^2.
  const double expected =
      c.mass_fluid * 4 * 1e-6 * f * r * r / (2000.0 * (r * r + 0.01 * kH * kH)) * 0.4;
  EXPECT_NEAR(d.ace[0], expected, 1e-5 * std::abs(expected));
}

PhysicsConstants sps_constants(double dp) {
  PhysicsConstants c = constants();
  c.gravity[2] = 0;
  c.visco = 1e-6f;
  c.sps_smag = static_cast<float>(std::pow(0.12 * dp, 2));
  c.sps_blin = static_cast<float>((2.0 / 3.0) * 0.0066 * dp * dp);
  return c;
}

/// tau / rho of a particle whose only velocity gradient sum is the xz one, g_xz (hand
/// computation of Dalrymple & Rogers's stress, in double): |S|^2 = g_xz^2, nu_t = (Cs dp)^2 |S|,
/// div v = 0, so tau_xz / rho = nu_t g_xz / rho and every diagonal term is -(2/3) CI dp^2 |S|^2 /
/// rho.
struct ShearStress {
  double xz, diag;
};
ShearStress shear_stress(double g_xz, double dp, double rho) {
  const double nu_t = std::pow(0.12 * dp, 2) * std::abs(g_xz);
  return {nu_t * g_xz / rho, -(2.0 / 3.0) * 0.0066 * dp * dp * g_xz * g_xz / rho};
}

TEST(Interaction, SpsStressOfOnePair) {
  // a and b side by side along x, moving in z at different speeds: a shear d v_z / d x.
  const double dp = 0.01, r = 0.018;
  const PhysicsConstants c = sps_constants(dp);
  ParticleState s = two_particles(r, 0, 0, 0, 1000, 1000);
  s.vel = {0, 0, 0.3f, 0, 0, -0.2f};
  ParticleState laminar_state = s;
  const Derivatives laminar = run<LaminarViscosity, NoDiffusion>(laminar_state, c);
  const Derivatives first = run<LaminarSpsViscosity, NoDiffusion>(s, c);
  // Before any stress exists the pass is the laminar one, bit for bit.
  EXPECT_EQ(first.ace, laminar.ace);
  EXPECT_EQ(first.drho, laminar.drho);
  // Velocity gradient of a: -(m / rho_b) (v_a - v_b)_z F (x_a - x_b), in the xz sum.
  const double f = wendland_f(r), m = c.mass_fluid;
  const double g_a = -(m / 1000.0) * 0.5 * f * (-r);
  const ShearStress t = shear_stress(g_a, dp, 1000.0);
  const std::size_t a = s.id[0] == 0 ? 0 : 1;
  // Tolerance: float positions (2.4e-5 relative in F, see above), squared in the diagonal.
  EXPECT_NEAR(first.tau[6 * a + 2], t.xz, 1e-4 * std::abs(t.xz));
  for (int k : {0, 3, 5}) EXPECT_NEAR(first.tau[6 * a + k], t.diag, 1e-4 * std::abs(t.diag));
  for (int k : {1, 4}) EXPECT_EQ(first.tau[6 * a + k], 0.0f);
  // b sees the same gradient (the pair is symmetric), so it has the same stress.
  EXPECT_NEAR(first.tau[6 * (1 - a) + 2], t.xz, 1e-4 * std::abs(t.xz));

  // The next pass uses that stress: m (tau_a + tau_b) . F r_ab on top of the laminar term.
  s.tau = first.tau;
  const Derivatives second = run<LaminarSpsViscosity, NoDiffusion>(s, c);
  const double dx = s.pos[3 * a] - s.pos[3 * (1 - a)];
  const double extra_x = m * 2 * t.diag * f * dx, extra_z = m * 2 * t.xz * f * dx;
  EXPECT_NEAR(second.ace[3 * a] - laminar.ace[3 * a], extra_x, 1e-4 * std::abs(extra_x));
  EXPECT_NEAR(second.ace[3 * a + 2] - laminar.ace[3 * a + 2], extra_z,
              1e-4 * std::abs(extra_z) + 1e-6 * std::abs(laminar.ace[3 * a + 2]));
  // The stress terms are antisymmetric too: momentum is conserved.
  EXPECT_EQ(second.ace[3 * a] + second.ace[3 * (1 - a)], 0.0f);
}

TEST(Interaction, SpsStressOfAUniformShearOnALattice) {
  // v = (gamma z, 0, 0) on a cubic lattice: at a particle with a full neighbourhood the SPH
  // gradient gives d v_x / d z = gamma times the lattice sum -sum_b V_b F_ab (z_a - z_b)^2, which
  // is 1 in the continuum limit. The test computes that sum itself (in double) and checks the
  // loop's stress against it, and the sum against 1 within 0.2 % (Wendland at h = 2 dp: the
  // lattice sum is 0.99941, its integral 1).
  const double dp = 0.01, gamma = 4.0;
  const PhysicsConstants c = sps_constants(dp);
  ParticleState s;
  const int n = 11;  // 11^3 particles, the centre one 5 dp (2.5 h) from every face
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double z = 0.4 + k * dp;
        s.pos.insert(s.pos.end(), {0.4 + i * dp, 0.4 + j * dp, z});
        s.vel.insert(s.vel.end(), {static_cast<float>(gamma * (z - 0.45)), 0.0f, 0.0f});
        s.rho.push_back(1000);
        s.type.push_back(3);
        s.id.push_back(s.id.size());
        s.mk.push_back(1);
      }
  s.owned = s.id.size();
  PhysicsConstants cm = c;
  cm.mass_fluid = static_cast<float>(1000 * dp * dp * dp);  // V_b = dp^3
  const Derivatives d = run<LaminarSpsViscosity, NoDiffusion>(s, cm);
  const std::uint64_t centre = (n / 2) * n * n + (n / 2) * n + n / 2;
  std::size_t a = 0;
  while (s.id[a] != centre) ++a;
  double moment = 0;
  for (std::size_t b = 0; b < s.size(); ++b) {
    const double dx = s.pos[3 * a] - s.pos[3 * b], dy = s.pos[3 * a + 1] - s.pos[3 * b + 1];
    const double dz = s.pos[3 * a + 2] - s.pos[3 * b + 2];
    const double rr = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (b == a || rr >= 2 * kH) continue;
    moment -= dp * dp * dp * wendland_f(rr) * dz * dz;
  }
  EXPECT_NEAR(moment, 1.0, 0.002);
  const ShearStress t = shear_stress(gamma * moment, dp, 1000.0);
  EXPECT_NEAR(d.tau[6 * a + 2], t.xz, 1e-4 * std::abs(t.xz));
  EXPECT_NEAR(d.tau[6 * a], t.diag, 1e-4 * std::abs(t.diag));
  EXPECT_NEAR(d.tau[6 * a + 1], 0.0, 1e-6 * std::abs(t.xz));
  EXPECT_NEAR(d.tau[6 * a + 4], 0.0, 1e-6 * std::abs(t.xz));
}

TEST(Interaction, FourtakasDiffusionVanishesInHydrostaticEquilibrium) {
  PhysicsConstants c = constants();
  const double dz = 0.02;
  // b is dz below a, with the hydrostatic density difference of that depth.
  const double x = c.rho0 * 9.81 * dz / c.b;
  const float rho_a = 1000.0f;
  const float rho_b = static_cast<float>(1000.0 * std::pow(1 + x, 1.0 / 7));
  ParticleState s = two_particles(0, -dz, 0, 0, rho_a, rho_b);
  const Derivatives fourtakas = run<ArtificialViscosity, FourtakasDiffusion<false>>(s, c);
  // Molteni-Colagrossi diffuses the hydrostatic difference itself: a gains density.
  ParticleState s2 = two_particles(0, -dz, 0, 0, rho_a, rho_b);
  const Derivatives d = run<ArtificialViscosity, MolteniDiffusion>(s2, c);
  const double f = wendland_f(dz);
  const double expected = 2 * 0.1 * kH * 30 * (rho_b - rho_a) * (-f * dz * dz) /
                          (dz * dz + 0.01 * kH * kH) * c.mass_fluid / rho_b;
  EXPECT_GT(expected, 0);
  // rho is float: rho_b - rho_a = 0.218 carries up to ulp(1000) = 6e-5, 3e-4 of itself.
  EXPECT_NEAR(d.drho[0], expected, 3e-4 * expected);
  // Fourtakas takes the hydrostatic part out: what is left is that float rounding.
  EXPECT_NEAR(fourtakas.drho[0], 0, 3e-4 * expected);
}

TEST(Interaction, BoundaryParticlesFeelOnlyContinuity) {
  PhysicsConstants c = constants();
  ParticleState s = two_particles(0.02, 0, 1.0f, 0.0f, 1000, 1000, /*type_b=*/0);
  const Derivatives d = run<ArtificialViscosity, NoDiffusion>(s, c);
  // Row order after the sort is by (cell, id): a (id 0) stays row 0 only if in a lower cell;
  // find the boundary row by type.
  const std::size_t bound = s.type[0] == 0 ? 0 : 1;
  EXPECT_EQ(d.ace[3 * bound], 0);
  EXPECT_EQ(d.ace[3 * bound + 2], 0);
  EXPECT_NE(d.drho[bound], 0);
}

TEST(Interaction, PairForcesConserveMomentum) {
  // Random fluid particles, no gravity, no walls: the pair terms are antisymmetric, so the
  // total force vanishes up to float rounding.
  PhysicsConstants c = constants();
  c.gravity[2] = 0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::uniform_real_distribution<float> v(-1, 1), rho(990, 1010);
  ParticleState s;
  const double dp = 0.01;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) {
        s.pos.insert(s.pos.end(),
                     {0.3 + i * dp + dp * 0.2 * u(rng), 0.3 + j * dp + dp * 0.2 * u(rng),
                      0.3 + k * dp + dp * 0.2 * u(rng)});
        s.vel.insert(s.vel.end(), {v(rng), v(rng), v(rng)});
        s.rho.push_back(rho(rng));
        s.type.push_back(3);
        s.id.push_back(s.id.size());
        s.mk.push_back(1);
      }
  s.owned = s.id.size();
  const Derivatives d = run<ArtificialViscosity, NoDiffusion>(s, c);
  double total[3] = {0, 0, 0}, scale = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int a = 0; a < 3; ++a) total[a] += c.mass_fluid * d.ace[3 * i + a];
    scale += c.mass_fluid * std::abs(d.ace[3 * i]);
  }
  for (double t : total) EXPECT_LT(std::abs(t), 1e-5 * scale);
}

}  // namespace
}  // namespace sph::solver
