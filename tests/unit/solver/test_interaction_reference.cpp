// The whole interaction pass, as the solver dispatches it (make_interactor: every dimension x
// kernel x viscosity x density diffusion x shifting mode), against a plain loop over all pairs
// in double precision written from the formulas (docs/DESIGN.md, "Physics"), on a random cloud
// of fluid over fixed and moving walls, with the standard materials and again with a second
// fluid (its own mass and equation of state) and an accelerated floating body among the fluid
// (solver/physics/materials.hpp). Every row's acceleration, density rate, SPS stress and
// shifting sums, and the pass's maxima, are compared. Without walls, the forces between the
// fluid and the body are equal and opposite: the pass conserves momentum.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "case/case_def.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/physics/interactor.hpp"
#include "solver/physics/materials.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {
namespace {

constexpr double kDp = 0.01;

struct Options {
  int dim, kernel, visco, ddt, shifting;
  std::string name() const {
    return std::to_string(dim) + "D kernel " + std::to_string(kernel) + " visco " +
           std::to_string(visco) + " ddt " + std::to_string(ddt) + " shifting " +
           std::to_string(shifting);
  }
};

double h_of(int dim) {
  return dim == 2 ? 0.015 : 0.017;
}

/// The mk of the test's second fluid and of its floating body (with `materials`).
constexpr std::uint16_t kBrineMk = 3, kBodyMk = 4;

/// A jittered block of fluid over two wall layers and a wall column, some of whose particles
/// move (none with `walls` false); random velocities, densities and (fluid) SPS stresses. With
/// `materials` a patch of the fluid is a second fluid (mk kBrineMk) and another a floating
/// body moving as one (type kFloating, mk kBodyMk).
ParticleState cloud(int dim, unsigned seed, bool materials = false, bool walls = true) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25 * kDp, 0.25 * kDp), vel(-0.5, 0.5),
      rho(995, 1008), wall_rho(998, 1004), stress(-2e-3, 2e-3);
  ParticleState s;
  s.set_has(Field::tau, true);
  const int nx = dim == 2 ? 20 : 8, ny = dim == 2 ? 1 : 8, nz = dim == 2 ? 15 : 8;
  const double x0 = 0.1, y0 = dim == 2 ? 0.0 : 0.1, z0 = 0.1;
  std::uint64_t id = 0;
  const auto add = [&](double x, double y, double z, ParticleType t, std::uint16_t mk = 0) {
    s.pos.insert(s.pos.end(), {x, y, z});
    const bool fluid = t == ParticleType::kFluid;
    const bool rigid = t == ParticleType::kMoving || t == ParticleType::kFloating;
    const double vx = fluid ? vel(rng) : rigid ? 0.2 : 0.0;
    const double vy = dim == 3 && fluid ? vel(rng) : 0.0;
    const double vz = fluid ? vel(rng) : rigid ? 0.1 : 0.0;
    s.vel.insert(s.vel.end(),
                 {static_cast<float>(vx), static_cast<float>(vy), static_cast<float>(vz)});
    s.rho.push_back(static_cast<float>(fluid ? rho(rng) : wall_rho(rng)));
    s.type.push_back(static_cast<std::uint8_t>(t));
    s.id.push_back(id++);
    s.mk.push_back(mk != 0 ? mk : fluid ? 1 : 2);
    for (int c = 0; c < 6; ++c) s.tau.push_back(fluid ? static_cast<float>(stress(rng)) : 0.0f);
  };
  for (int k = 1; walls && k <= 2; ++k)  // two wall layers under the fluid, one column beside it
    for (int j = 0; j < ny; ++j)
      for (int i = -2; i < nx; ++i)
        add(x0 + i * kDp, y0 + j * kDp, z0 - k * kDp,
            i % 3 == 0 ? ParticleType::kMoving : ParticleType::kFixed);
  for (int j = 0; walls && j < ny; ++j)
    for (int m = 0; m < nz; ++m) add(x0 - kDp, y0 + j * kDp, z0 + m * kDp, ParticleType::kFixed);
  for (int m = 0; m < nz; ++m)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = x0 + i * kDp, y = dim == 2 ? 0.0 : y0 + j * kDp, z = z0 + m * kDp;
        // The body: a block of 3 (x) by 3 (z) (by 3 in y) on the lattice; the second fluid
        // beside it.
        const bool body =
            materials && i >= 3 && i < 6 && m >= 4 && m < 7 && (dim == 2 || (j >= 2 && j < 5));
        const bool brine = materials && i < 3 && m < 4;
        if (body) {
          add(x, y, z, ParticleType::kFloating, kBodyMk);
        } else {
          add(x + jitter(rng), dim == 2 ? 0.0 : y + jitter(rng), z + jitter(rng),
              ParticleType::kFluid, brine ? kBrineMk : 0);
        }
      }
  s.owned = s.id.size();
  return s;
}

CaseDef case_for(const Options& o) {
  CaseDef c;
  c.parameters.kernel = o.kernel;
  c.parameters.visco_treatment = o.visco;
  c.parameters.visco = o.visco == 1 ? 0.1 : 1e-3;
  c.parameters.visco_bound_factor = 1.5;
  c.parameters.density_dt = o.ddt;
  c.parameters.density_dt_value = 0.1;
  c.parameters.shifting = o.shifting;
  c.constants.gravity = {0, 0, -9.81};
  for (int a = 0; a < 3; ++a) {
    c.domain.posmin[a].relative = c.domain.posmax[a].relative = false;
    c.domain.posmin[a].absolute = 0;
    c.domain.posmax[a].absolute = 0.4;
  }
  return c;
}

ResolvedConstants constants_for(int dim) {
  ResolvedConstants k;
  k.dim = dim;
  k.dp = kDp;
  k.h = h_of(dim);
  k.rho0 = 1000;
  k.gamma = 7;
  k.cs = 20;
  k.b = k.cs * k.cs * k.rho0 / k.gamma;
  k.massfluid = k.rho0 * std::pow(kDp, dim);
  k.massbound = 1.2 * k.massfluid;  // unlike the fluid's, so that a mix-up shows
  return k;
}

/// (dW/dr) / r of the case's kernel, in double, from its formula.
double grad_factor(int kernel, int dim, double h, double r) {
  const double q = r / h;
  if (q >= 2) return 0;
  if (kernel == 1) {  // cubic spline (Monaghan & Lattanzio 1985)
    const double ad =
        dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h) : 1.0 / (std::numbers::pi * h * h * h);
    const double dwdq = q < 1 ? -3 * q + 2.25 * q * q : -0.75 * (2 - q) * (2 - q);
    return r > 0 ? ad * dwdq / (h * r) : ad * -3 / (h * h);
  }
  const double ad = dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                             : 21.0 / (16.0 * std::numbers::pi * h * h * h);
  return -5 * ad * std::pow(1 - q / 2, 3) / (h * h);  // Wendland C2
}

/// One row's expected derivatives and, for each, the sum of the absolute values of the terms
/// it is made of (the scale of its rounding).
struct Expected {
  double ace[3] = {}, drho = 0, g[6] = {}, shift[4] = {};
  double ace_abs[3] = {}, drho_abs = 0, g_abs[6] = {}, shift_abs[4] = {};
  bool blocked = false, block_uncertain = false;
  double visc = 0;  // max over neighbours of v.r / (r^2 + eta^2) (the particle itself gives 0)
};

/// The test's materials added to the standard ones: the second fluid (heavier, with its own
/// rho0 and B) and the floating body (lighter than the walls), accelerated.
void add_materials(MaterialTable& t, const ResolvedConstants& k) {
  const double cs = 20, rho_brine = 1030;
  const std::uint8_t brine =
      t.add({"brine", true, true, 1.03 * k.massfluid, rho_brine, cs * cs * rho_brine / 7, 7});
  const std::uint8_t body = t.add({"body", false, true, 0.7 * k.massfluid, k.rho0, k.b, 7});
  t.assign_mk(kBrineMk, brine);
  t.assign_mk(kBodyMk, body);
}

std::vector<Expected> reference(const ParticleState& s, const Options& o,
                                const ResolvedConstants& k, const CaseDef& c,
                                const MaterialTable& materials) {
  const std::size_t n = s.owned;
  const double h = k.h, eta2 = 0.01 * h * h, cs0 = std::sqrt(k.gamma * k.b / k.rho0);
  const double alpha = c.parameters.visco, nu = c.parameters.visco,
               vbf = c.parameters.visco_bound_factor;
  const double delta = c.parameters.density_dt_value, gz = c.constants.gravity.z;
  const auto material = [&](std::size_t p) -> const Material& {
    return materials[materials.material_of(s.type[p], s.mk[p])];
  };
  const auto pressure = [&](std::size_t p) {
    const Material& m = material(p);
    return m.b * (std::pow(double(s.rho[p]) / m.rho0, m.gamma) - 1);
  };
  std::vector<Expected> e(n);
  for (std::size_t a = 0; a < n; ++a) {
    Expected& x = e[a];
    const bool a_fluid = material(a).fluid, a_accelerated = material(a).accelerated;
    const double ra = s.rho[a], pa = pressure(a);
    for (std::size_t b = 0; b < n; ++b) {
      if (b == a) continue;
      const bool b_fluid = material(b).fluid;
      if (!a_fluid && !b_fluid) continue;  // boundary-boundary pairs do not interact
      double dr[3], dv[3];
      for (int q = 0; q < 3; ++q) {
        dr[q] = s.pos[3 * a + q] - s.pos[3 * b + q];
        dv[q] = double(s.vel[3 * a + q]) - s.vel[3 * b + q];
      }
      if (o.dim == 2) dr[1] = dv[1] = 0;
      const double r2 = dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2], r = std::sqrt(r2);
      if (r >= 2 * h) continue;
      // Shifting mode 1 stops at any wall, mode 2 at fixed walls; near the support's edge
      // the float and double tests may disagree on whether b is inside.
      const bool blocks =
          (o.shifting == 1 && !b_fluid) ||
          (o.shifting == 2 && s.type[b] == static_cast<std::uint8_t>(ParticleType::kFixed));
      if (blocks && a_fluid) {
        if (r > 2 * h * (1 - 1e-5)) {
          x.block_uncertain = true;
        } else {
          x.blocked = true;
        }
      }
      const double f = grad_factor(o.kernel, o.dim, h, r);
      const double mb = material(b).mass, rb = s.rho[b];
      const double dot = dv[0] * dr[0] + dv[1] * dr[1] + dv[2] * dr[2];
      // Continuity, and density diffusion (fluid-fluid pairs; DensityDT 3 fluid-boundary too).
      double d = mb * f * dot;
      const bool diffuses = o.ddt != 0 && (b_fluid || o.ddt == 3) && (a_fluid || o.ddt == 3);
      if (diffuses) {
        double drho_ba = rb - ra;
        if (o.ddt >= 2)  // Fourtakas: the hydrostatic difference taken out, exactly
          drho_ba -= k.rho0 * (std::pow(1 + k.rho0 * -gz * dr[2] / k.b, 1 / k.gamma) - 1);
        d += 2 * delta * h * cs0 * drho_ba * (-f * r2) / (r2 + eta2) * mb / rb;
      }
      x.drho += d;
      x.drho_abs += std::abs(d);
      // Momentum (fluid rows, and the fluid's force on an accelerated body's rows): pressure,
      // then viscosity; a pair with a boundary particle takes ViscoBoundFactor.
      if (!a_accelerated) continue;
      double grad = -mb * (pa + pressure(b)) / (ra * rb) * f;
      double velt = 0;
      const double factor = a_fluid && b_fluid ? 1.0 : vbf;
      if (o.visco == 1) {
        const double mu = h * std::min(dot, 0.0) / (r2 + eta2);
        const double pi = -alpha * factor * cs0 * mu / ((ra + rb) / 2);
        grad += -mb * pi * f;
      } else {
        velt = mb * 4 * nu * factor * f * r2 / ((r2 + eta2) * (ra + rb));
      }
      double term[3];
      for (int q = 0; q < 3; ++q) term[q] = grad * dr[q] + velt * dv[q];
      if (o.visco ==
          2) {  // SPS stress: m_b (t_a + t_b) . grad W, t = tau / rho as the state holds it
        const auto t = [&](std::size_t p, int i, int j) {
          static constexpr int kIdx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
          return double(s.tau[6 * p + kIdx[i][j]]);
        };
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) term[i] += mb * (t(a, i, j) + t(b, i, j)) * f * dr[j];
        // grad v = -sum (m_b / rho_b) v_ab (x) grad W: xx, xy + yx, xz + zx, yy, yz + zy, zz.
        const double vol = -mb / rb;
        const double gt[6] = {vol * dv[0] * f * dr[0],
                              vol * (dv[0] * f * dr[1] + dv[1] * f * dr[0]),
                              vol * (dv[0] * f * dr[2] + dv[2] * f * dr[0]),
                              vol * dv[1] * f * dr[1],
                              vol * (dv[1] * f * dr[2] + dv[2] * f * dr[1]),
                              vol * dv[2] * f * dr[2]};
        for (int q = 0; q < 6; ++q) {
          x.g[q] += gt[q];
          x.g_abs[q] += std::abs(gt[q]);
        }
      }
      for (int q = 0; q < 3; ++q) {
        x.ace[q] += term[q];
        x.ace_abs[q] += std::abs(term[q]);
      }
      if (!a_fluid) continue;  // the rest is the fluid's own
      if (o.shifting != 0) {   // grad C and div r
        const double vf = mb / rb * f;
        const double st[4] = {vf * dr[0], vf * dr[1], vf * dr[2], -vf * r2};
        for (int q = 0; q < 4; ++q) {
          x.shift[q] += st[q];
          x.shift_abs[q] += std::abs(st[q]);
        }
      }
      x.visc = std::max(x.visc, dot / (r2 + eta2));
    }
    if (a_fluid) {
      x.ace[2] += gz;
      x.ace_abs[2] += std::abs(gz);
    }
    if (o.dim == 2) x.ace[1] = x.ace_abs[1] = 0;  // the x-z plane: no equation along y
  }
  return e;
}

/// tau / rho from the velocity gradient sums (Dalrymple & Rogers 2006; Smagorinsky Cs 0.12,
/// CI 0.0066, filter width dp).
std::array<double, 6> sps_stress(const double g[6], double rho) {
  const double smag = std::pow(0.12 * kDp, 2), blin = (2.0 / 3.0) * 0.0066 * kDp * kDp;
  const double s2 =
      2 * (g[0] * g[0] + g[3] * g[3] + g[5] * g[5]) + g[1] * g[1] + g[2] * g[2] + g[4] * g[4];
  const double nu_t = smag * std::sqrt(s2), div = g[0] + g[3] + g[5];
  const double iso = -((2.0 / 3.0) * nu_t * div + blin * s2);
  return {(2 * nu_t * g[0] + iso) / rho, nu_t * g[1] / rho, nu_t * g[2] / rho,
          (2 * nu_t * g[3] + iso) / rho, nu_t * g[4] / rho, (2 * nu_t * g[5] + iso) / rho};
}

// Tolerance of every sum: the pass computes in float with positions relative to the grid
// origin (|x| < 0.4 m: each coordinate off by up to 3e-8 m), so a separation of at least half
// a particle spacing (the jitter is a quarter on each side), 5e-3 m, is off by 1.2e-5 of
// itself; the kernel gradient factor's logarithmic derivative is at most 5 where it is not
// already small (Wendland at q = 1.25; the cubic spline's is smaller), so each term is off by
// 6e-5 of its size, and float rounding over fewer than 100 terms adds about 1e-6. Against the
// sum of the terms' absolute values, 1e-4.
constexpr double kRel = 1e-4;

/// A cloud sorted by its cell list, the interactor the solver makes for the case (with the
/// test's materials when asked) and the reference's expectations.
struct Prepared {
  ResolvedConstants k;
  ParticleState s;
  std::unique_ptr<Interactor> interactor;
  CellList cells;
  std::vector<Expected> want;
};

Prepared prepare(const Options& o, const CaseDef& c, ParticleState cloud, bool materials) {
  Prepared p{constants_for(o.dim), std::move(cloud), nullptr, {}, {}};
  p.interactor = make_interactor(c, p.k);
  if (materials) add_materials(p.interactor->materials(), p.k);
  p.interactor->materials().assign(p.s);
  p.cells.build(interaction_grid(c, p.k), p.s.pos, p.s.id);
  p.s.permute(p.cells.order());
  p.want = reference(p.s, o, p.k, c, p.interactor->materials());
  return p;
}

void check(const Options& o, unsigned seed, bool materials) {
  SCOPED_TRACE(o.name() + (materials ? " with a second fluid and a body" : ""));
  const CaseDef c = case_for(o);
  Prepared p = prepare(o, c, cloud(o.dim, seed, materials), materials);
  ParticleState& s = p.s;
  const std::vector<Expected>& want = p.want;
  const MaterialTable& table = p.interactor->materials();
  const std::unique_ptr<Interactor>& interactor = p.interactor;
  const CellList& cells = p.cells;

  Derivatives d;
  d.with_tau = o.visco == 2;
  d.with_shift = o.shifting != 0;
  interactor->compute(s, cells, d, nullptr);

  double max_ace = 0, max_visc = 0;
  int bad = 0;  // failures of this set (those past the fifth are counted, not printed)
  for (std::size_t a = 0; a < s.owned; ++a) {
    const Expected& e = want[a];
    const Material& material = table[s.material[a]];
    const bool fluid = material.fluid;
    const auto near = [&](double got, double ref, double scale, const char* what, int q) {
      if (std::abs(got - ref) <= kRel * scale + 1e-12) return;
      if (++bad > 5) return;  // the first five failures of a set are enough to read
      ADD_FAILURE() << what << "[" << q << "] of row " << a << " (id " << s.id[a] << ", type "
                    << int(s.type[a]) << "): " << got << " against " << ref << " (terms' scale "
                    << scale << ")";
    };
    for (int q = 0; q < 3; ++q)
      near(d.ace[3 * a + q], material.accelerated ? e.ace[q] : 0.0, e.ace_abs[q], "ace", q);
    near(d.drho[a], e.drho, e.drho_abs, "drho", 0);
    if (!fluid) continue;
    max_ace = std::max(max_ace,
                       std::sqrt(e.ace[0] * e.ace[0] + e.ace[1] * e.ace[1] + e.ace[2] * e.ace[2]));
    max_visc = std::max(max_visc, e.visc);
    if (o.visco == 2) {
      // tau is quadratic in the gradient: an error kRel G in each sum (G the largest sum of
      // absolute terms) moves it by at most 4 (smag + blin) G^2 kRel / rho (a bound of its
      // derivative), with smag + blin < 2 dp^2 / 100.
      const std::array<double, 6> tau = sps_stress(e.g, s.rho[a]);
      const double g_scale = *std::max_element(e.g_abs, e.g_abs + 6);
      const double tau_scale = 4 * (0.02 * kDp * kDp) * g_scale * g_scale / s.rho[a];
      for (int q = 0; q < 6; ++q) near(d.tau[6 * a + q], tau[q], tau_scale, "tau", q);
    }
    if (o.shifting != 0) {
      for (int q = 0; q < 3; ++q) near(d.shift[4 * a + q], e.shift[q], e.shift_abs[q], "grad C", q);
      const float div = d.shift[4 * a + 3];
      if (e.block_uncertain) continue;
      if (e.blocked) {
        EXPECT_EQ(div, Derivatives::kShiftBlocked)
            << "row " << a << " is next to a wall that stops its shift";
      } else {
        near(div, e.shift[3], e.shift_abs[3], "div r", 3);
      }
    }
  }
  EXPECT_LE(bad, 5) << bad << " values of this set differ in all";
  EXPECT_NEAR(d.max_ace, max_ace, 1e-4 * max_ace);
  EXPECT_NEAR(d.max_visc, max_visc, 1e-4 * max_visc);
}

class InteractionReference : public ::testing::TestWithParam<int> {};

TEST_P(InteractionReference, EveryOptionSetMatchesAllPairsInDouble) {
  const int dim = GetParam();
  for (int kernel : {1, 2})
    for (int visco : {1, 2, 3})
      for (int ddt : {0, 1, 2, 3})
        for (int shifting : {0, 1, 2, 3})
          for (bool materials : {false, true})
            check({dim, kernel, visco, ddt, shifting}, 17u + static_cast<unsigned>(dim), materials);
}

// Without walls, every pair's forces are equal and opposite (the body's rows take the terms
// the fluid sees for the same pair), so sum m_a a_a over the fluid and the body is zero with
// gravity off. Each term is computed from the same float values for (a, b) as for (b, a),
// with the masses multiplied in another order: a rounding of 6e-8 of each term, summed over
// at most a few thousand terms of either sign; against the sum of m_a times the absolute terms
// of a_a, 1e-5 leaves a margin of ten over the worst case of a linear growth.
TEST_P(InteractionReference, FluidAndBodyForcesAreEqualAndOpposite) {
  const int dim = GetParam();
  for (int kernel : {1, 2})
    for (int visco : {1, 2, 3}) {
      const Options o{dim, kernel, visco, 0, 0};
      SCOPED_TRACE(o.name());
      CaseDef c = case_for(o);
      c.constants.gravity = {0, 0, 0};
      Prepared p = prepare(o, c, cloud(dim, 5u + static_cast<unsigned>(dim), true, false), true);
      const ParticleState& s = p.s;
      const MaterialTable& table = p.interactor->materials();
      Derivatives d;
      d.with_tau = visco == 2;
      p.interactor->compute(s, p.cells, d, nullptr);
      double total[3] = {}, scale[3] = {}, on_body[3] = {};
      for (std::size_t a = 0; a < s.owned; ++a) {
        const Material& m = table[s.material[a]];
        for (int q = 0; q < 3; ++q) {
          total[q] += m.mass * d.ace[3 * a + q];
          scale[q] += m.mass * p.want[a].ace_abs[q];
          if (!m.fluid) on_body[q] += m.mass * d.ace[3 * a + q];
        }
      }
      for (int q = 0; q < 3; q += dim == 2 ? 2 : 1) {
        EXPECT_LE(std::abs(total[q]), 1e-5 * scale[q]) << "momentum rate along axis " << q;
        // The fluid's force on the body is ten times the tolerance or more, so a body that
        // felt nothing, or the force with the wrong sign, would fail the balance above.
        EXPECT_GT(std::abs(on_body[q]), 10 * 1e-5 * scale[q]) << "force on the body along " << q;
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Dims, InteractionReference, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

}  // namespace
}  // namespace sph::solver
