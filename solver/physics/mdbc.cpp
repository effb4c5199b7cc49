#include "solver/physics/mdbc.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"

#include "kernels/cubic_spline.hpp"
#include "kernels/kernel_dispatch.hpp"
#include "kernels/wendland.hpp"

namespace sph::solver {

MdbcSettings MdbcSettings::of(const CaseDef& c, const ResolvedConstants& k, double dp) {
  const Parameters& p = c.parameters;
  MdbcSettings s;
  s.dim = k.dim;
  s.cubic = p.kernel == 1;
  s.h = k.h;
  s.rho0 = k.rho0;
  s.mass_fluid = k.massfluid;
  s.threshold = p.mdbc_threshold;
  s.dp = dp;
  s.slip_mode = p.slip_mode;
  return s;
}

namespace {

/// One thread's fluid candidates of a ghost node kept within the support: separations
/// x_g - x_j, r^2 and rho_j (and v_j in SlipMode 2 and 3), filled without branches (every
/// candidate is written, the count advances for those kept).
struct GhostBuffer {
  std::vector<double> dx, dy, dz, r2;
  std::vector<float> rho;
  std::vector<float> vx, vy, vz;  // empty unless `with_velocity`
  void reserve(std::size_t n, bool with_velocity) {
    if (dx.size() >= n) return;
    const std::size_t m = 2 * n + 16;
    for (auto* v : {&dx, &dy, &dz, &r2}) v->resize(m);
    rho.resize(m);
    if (with_velocity)
      for (auto* v : {&vx, &vy, &vz}) v->resize(m);
  }
};

/// The boundary velocity of SlipMode 2 (no-slip: v_w - u) or 3 (free slip: v_w + u - 2 (u.n) n)
/// with u = v_g - v_w, from the sums sum V W v at the ghost node; v_w where the node has no
/// fluid (sum_w not positive, or `dry`).
void slip_velocity(int mode, double sum_w, const double sv[3], bool dry, const float* wall,
                   const float* normal, float out[3]) {
  const double vw[3] = {wall ? wall[0] : 0.0f, wall ? wall[1] : 0.0f, wall ? wall[2] : 0.0f};
  if (dry || !(sum_w > 0)) {
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(vw[c]);
    return;
  }
  double u[3];
  for (int c = 0; c < 3; ++c) u[c] = sv[c] / sum_w - vw[c];
  if (mode == 2) {
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(vw[c] - u[c]);
    return;
  }
  const double len = std::sqrt(double(normal[0]) * normal[0] + double(normal[1]) * normal[1] +
                               double(normal[2]) * normal[2]);
  const double n[3] = {normal[0] / len, normal[1] / len, normal[2] / len};
  const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(vw[c] + u[c] - 2.0 * un * n[c]);
}

/// The sums at one ghost node: the corrected-kernel system A u = b, with N = Dim + 1 unknowns
/// (rho_g and minus its gradient; in 2D the axes x and z).
template <int Dim>
struct GhostSums {
  static constexpr int N = Dim + 1;
  double a[N][N] = {};
  double b[N] = {};
  double sum_w = 0;   // sum V W
  double sum_mw = 0;  // sum m W
  double sv[3] = {};  // sum V W v (SlipMode 2 and 3)

  /// One fluid particle at separation d = x_g - x_j (d[1] ignored in 2D), with W, F and its
  /// volume and mass.
  void add(const double d[3], double w, double f, double volume, double mass) {
    double dv[N - 1];
    if constexpr (Dim == 3) {
      dv[0] = d[0];
      dv[1] = d[1];
      dv[2] = d[2];
    } else {
      dv[0] = d[0];
      dv[1] = d[2];
    }
    const double vw = volume * w;
    sum_w += vw;
    sum_mw += mass * w;
    a[0][0] += vw;
    b[0] += mass * w;
    for (int c = 0; c < N - 1; ++c) {
      a[0][c + 1] += vw * dv[c];
      const double vg = volume * f * dv[c];  // V grad W, component c
      a[c + 1][0] += vg;
      for (int e = 0; e < N - 1; ++e) a[c + 1][e + 1] += vg * dv[e];
      b[c + 1] += mass * f * dv[c];
    }
  }

  /// The fluid particle at x_j with density rho_j, when it lies within the support of the
  /// ghost node at xg.
  template <class Kernel>
  void add_if_within(const Kernel& kernel, double support2, const double xg[3], const double* xj,
                     float rho_j, double mass) {
    const double d[3] = {xg[0] - xj[0], Dim == 3 ? xg[1] - xj[1] : 0.0, xg[2] - xj[2]};
    const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (!(r2 < support2)) return;
    const double r = std::sqrt(r2);
    add(d, kernel.w(r), kernel.grad_factor(r), mass / rho_j, mass);
  }

  /// The k fluid particles kept in `buf` (all within the support), in one vectorised loop:
  /// the same sums as add() for each, with the symmetric block V F d_c d_e summed once; with
  /// `Velocity`, sum V W v too.
  template <bool Velocity, class Kernel>
  void add_kept(const Kernel& kernel, const GhostBuffer& buf, std::size_t k, double mass);

  /// Solves A u = b by Gaussian elimination with partial pivoting; returns det A (0 when
  /// singular, u untouched then).
  double solve(double u[N]) const {
    double m[N][N + 1];
    for (int r = 0; r < N; ++r) {
      for (int c = 0; c < N; ++c) m[r][c] = a[r][c];
      m[r][N] = b[r];
    }
    double det = 1;
    for (int c = 0; c < N; ++c) {
      int p = c;
      for (int r = c + 1; r < N; ++r)
        if (std::abs(m[r][c]) > std::abs(m[p][c])) p = r;
      if (m[p][c] == 0) return 0;
      if (p != c) {
        for (int k = 0; k <= N; ++k) std::swap(m[p][k], m[c][k]);
        det = -det;
      }
      det *= m[c][c];
      for (int r = c + 1; r < N; ++r) {
        const double q = m[r][c] / m[c][c];
        for (int k = c; k <= N; ++k) m[r][k] -= q * m[c][k];
      }
    }
    for (int r = N - 1; r >= 0; --r) {
      double v = m[r][N];
      for (int k = r + 1; k < N; ++k) v -= m[r][k] * u[k];
      u[r] = v / m[r][r];
    }
    return det;
  }

  /// The boundary particle's density, at xb - xg = -normal (components x y z).
  double density(const MdbcSettings& s, const double back[3], float current, int* how) const {
    if (sum_w < s.threshold) {
      *how = 3;
      return current;
    }
    if (!(a[0][0] > 0)) {
      *how = 2;
      return s.rho0;
    }
    double u[N];
    const double det = solve(u);
    if (std::abs(det) >= s.determinant_limit) {
      *how = 0;
      // grad rho = -u[1..]; rho_b = rho_g + grad rho . (x_b - x_g)
      if constexpr (Dim == 3)
        return u[0] - (u[1] * back[0] + u[2] * back[1] + u[3] * back[2]);
      else
        return u[0] - (u[1] * back[0] + u[2] * back[2]);
    }
    *how = 1;
    return sum_mw / sum_w;
  }
};

template <int Dim>
template <bool Velocity, class Kernel>
void GhostSums<Dim>::add_kept(const Kernel& kernel, const GhostBuffer& buf, std::size_t k,
                              double mass) {
  const double* __restrict bx = buf.dx.data();
  const double* __restrict by = buf.dy.data();
  const double* __restrict bz = buf.dz.data();
  const double* __restrict br2 = buf.r2.data();
  const float* __restrict brho = buf.rho.data();
  const float* __restrict bvx = buf.vx.data();
  const float* __restrict bvy = buf.vy.data();
  const float* __restrict bvz = buf.vz.data();
  // Sums of V W, m W, V W d_c, V F d_c, V F d_c d_e (c <= e) and m F d_c; d = (x, y, z) in 3D,
  // (x, z) in 2D; and V W v (x, y, z).
  double vw = 0, mw = 0, vw0 = 0, vw1 = 0, vw2 = 0, vg0 = 0, vg1 = 0, vg2 = 0;
  double g00 = 0, g01 = 0, g02 = 0, g11 = 0, g12 = 0, g22 = 0, mg0 = 0, mg1 = 0, mg2 = 0;
  double sv0 = 0, sv1 = 0, sv2 = 0;
#pragma omp simd reduction(+ : vw, mw, vw0, vw1, vw2, vg0, vg1, vg2, g00, g01, g02, g11, g12, g22, mg0, mg1, mg2, sv0, sv1, sv2)
  for (std::size_t i = 0; i < k; ++i) {
    const double r = std::sqrt(br2[i]);
    const double w = kernel.w(r), f = kernel.grad_factor(r);
    const double volume = mass / static_cast<double>(brho[i]);
    const double d0 = bx[i], d1 = Dim == 3 ? by[i] : bz[i], d2 = Dim == 3 ? bz[i] : 0.0;
    const double v_w = volume * w, v_f = volume * f, m_f = mass * f;
    vw += v_w;
    mw += mass * w;
    vw0 += v_w * d0;
    vw1 += v_w * d1;
    vg0 += v_f * d0;
    vg1 += v_f * d1;
    g00 += v_f * d0 * d0;
    g01 += v_f * d0 * d1;
    g11 += v_f * d1 * d1;
    mg0 += m_f * d0;
    mg1 += m_f * d1;
    if constexpr (Dim == 3) {
      vw2 += v_w * d2;
      vg2 += v_f * d2;
      g02 += v_f * d0 * d2;
      g12 += v_f * d1 * d2;
      g22 += v_f * d2 * d2;
      mg2 += m_f * d2;
    }
    if constexpr (Velocity) {
      sv0 += v_w * static_cast<double>(bvx[i]);
      sv1 += v_w * static_cast<double>(bvy[i]);
      sv2 += v_w * static_cast<double>(bvz[i]);
    }
  }
  sv[0] += sv0;
  sv[1] += sv1;
  sv[2] += sv2;
  const double vwd[3] = {vw0, vw1, vw2}, vgd[3] = {vg0, vg1, vg2}, mgd[3] = {mg0, mg1, mg2};
  const double gg[3][3] = {{g00, g01, g02}, {g01, g11, g12}, {g02, g12, g22}};
  sum_w += vw;
  sum_mw += mw;
  a[0][0] += vw;
  b[0] += mw;
  for (int c = 0; c < N - 1; ++c) {
    a[0][c + 1] += vwd[c];
    a[c + 1][0] += vgd[c];
    for (int e = 0; e < N - 1; ++e) a[c + 1][e + 1] += gg[c][e];
    b[c + 1] += mgd[c];
  }
}

template <int Dim, class Kernel>
double density_from_lists(const MdbcSettings& s, const Kernel& kernel, const double* xb,
                          const double* xg, std::span<const double> xj, std::span<const float> rhoj,
                          float current, int* how) {
  GhostSums<Dim> g;
  const double support2 = kernel.support() * kernel.support();
  for (std::size_t j = 0; j < rhoj.size(); ++j)
    g.add_if_within(kernel, support2, xg, &xj[3 * j], rhoj[j], s.mass_fluid);
  const double back[3] = {xb[0] - xg[0], xb[1] - xg[1], xb[2] - xg[2]};
  return g.density(s, back, current, how);
}

/// count[k]: fluid particles (`fluid`; else boundary particles) among the sorted positions
/// [0, k) of `cells`, k = 0 .. size, in scratch from `scratch`. A neighbour range [lo, hi)
/// holds none when count[hi] == count[lo].
const std::uint32_t* count_before(const ParticleState& st, const CellList& cells,
                                  std::span<const std::uint32_t> row_of_sorted, bool fluid,
                                  ScratchArena& scratch) {
  const std::size_t ns = cells.size();
  std::uint32_t* const count = scratch.take<std::uint32_t>(ns + 1).data();
  const std::uint32_t* row = row_of_sorted.empty() ? nullptr : row_of_sorted.data();
  const auto fl = static_cast<std::uint8_t>(ParticleType::kFluid);
  std::uint32_t c = 0;
  for (std::size_t k = 0; k < ns; ++k) {
    count[k] = c;
    c += (st.type[row ? row[k] : k] == fl) == fluid ? 1u : 0u;
  }
  count[ns] = c;
  return count;
}

template <int Dim, class Kernel, bool Slip>
MdbcCount correct(ParticleState& st, const CellList& cells,
                  std::span<const std::uint32_t> row_of_sorted,
                  std::span<const std::uint32_t> targets, const MdbcSettings& s,
                  ScratchArena& scratch, std::span<const float> wall_vel) {
  const Kernel kernel(s.h);
  // fluid_before[k]: fluid particles among sorted positions [0, k). A neighbour range with no
  // fluid (a wall's own rows, the air) is skipped without being read: the result is the same.
  const ScratchArena::Scope scope(scratch);
  const std::uint32_t* const fluid_before = count_before(st, cells, row_of_sorted, true, scratch);
  const double support2 = kernel.support() * kernel.support();
  const std::uint32_t* row_of = row_of_sorted.empty() ? nullptr : row_of_sorted.data();
  const std::int64_t n = static_cast<std::int64_t>(targets.empty() ? cells.size() : targets.size());
  const double* pos = st.pos.data();
  const float* rho = st.rho.data();
  float* vel = st.vel.data();
  const float* wall = wall_vel.empty() ? nullptr : wall_vel.data();
  const std::uint8_t* type = st.type.data();
  const float* normal = st.normal.data();
  const auto fluid = static_cast<std::uint8_t>(ParticleType::kFluid);
  std::uint64_t first = 0, zeroth = 0, dry = 0, kept = 0;
#pragma omp parallel if (n >= 4096)
  {
    GhostBuffer buf;  // this thread's
#pragma omp for schedule(dynamic, 256) reduction(+ : first, zeroth, dry, kept)
    for (std::int64_t t = 0; t < n; ++t) {
      const std::uint32_t k = targets.empty() ? static_cast<std::uint32_t>(t) : targets[t];
      const std::uint32_t r = row_of ? row_of[k] : k;
      if (type[r] == fluid) continue;
      const float* nb = normal + 3 * r;
      if (nb[0] == 0.0f && nb[1] == 0.0f && nb[2] == 0.0f) continue;
      const double xb[3] = {pos[3 * r], pos[3 * r + 1], pos[3 * r + 2]};
      const double xg[3] = {xb[0] + nb[0], xb[1] + nb[1], xb[2] + nb[2]};
      GhostSums<Dim> g;
      // The fluid candidates within the support, in (cell, id) order, then their sums.
      std::size_t within = 0;
      cells.for_each_neighbour_range(
          cells.grid().coords(xg[0], xg[1], xg[2]), [&](std::uint32_t lo, std::uint32_t hi) {
            if (fluid_before[hi] == fluid_before[lo]) return;
            buf.reserve(within + (hi - lo), Slip);
            double* __restrict ox = buf.dx.data();
            double* __restrict oy = buf.dy.data();
            double* __restrict oz = buf.dz.data();
            double* __restrict or2 = buf.r2.data();
            float* __restrict orho = buf.rho.data();
            float* __restrict ovx = buf.vx.data();
            float* __restrict ovy = buf.vy.data();
            float* __restrict ovz = buf.vz.data();
            for (std::uint32_t q = lo; q < hi; ++q) {
              const std::uint32_t j = row_of ? row_of[q] : q;
              const double* xj = pos + 3 * j;
              const double d[3] = {xg[0] - xj[0], Dim == 3 ? xg[1] - xj[1] : 0.0, xg[2] - xj[2]};
              const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
              ox[within] = d[0];
              oy[within] = d[1];
              oz[within] = d[2];
              or2[within] = r2;
              orho[within] = rho[j];
              if constexpr (Slip) {
                ovx[within] = vel[3 * j];
                ovy[within] = vel[3 * j + 1];
                ovz[within] = vel[3 * j + 2];
              }
              within += (type[j] == fluid) & (r2 < support2) ? 1 : 0;
            }
          });
      g.template add_kept<Slip>(kernel, buf, within, s.mass_fluid);
      const double back[3] = {-double(nb[0]), -double(nb[1]), -double(nb[2])};
      int how = 0;
      const double value = g.density(s, back, st.rho[r], &how);
      st.rho[r] = static_cast<float>(value);
      // The velocity is written after every candidate's was read: a boundary row is never a
      // fluid candidate, so no other target reads it in this pass.
      if constexpr (Slip)
        slip_velocity(s.slip_mode, g.sum_w, g.sv, how >= 2, wall ? wall + 3 * r : nullptr, nb,
                      vel + 3 * r);
      first += how == 0;
      zeroth += how == 1;
      dry += how == 2;
      kept += how == 3;
    }
  }
  return {first, zeroth, dry, kept};
}

/// One wall seen by a fluid particle: the boundary particle, its unit normal, its distance.
struct Wall {
  std::uint32_t row = 0;
  double r2 = 0;
  double n[3] = {0, 0, 0};
  double half = 0;  // |normal| / 2: from the particle to the surface
  bool found = false;
};

template <class Kernel>
std::uint64_t no_penetration(ParticleState& st, const CellList& cells,
                             std::span<const std::uint32_t> row_of_sorted,
                             std::span<const std::uint32_t> targets, const MdbcSettings& s,
                             bool verlet, ScratchArena& scratch) {
  const Kernel kernel(s.h);
  const ScratchArena::Scope scope(scratch);
  const std::uint32_t* row_of = row_of_sorted.empty() ? nullptr : row_of_sorted.data();
  const auto fluid = static_cast<std::uint8_t>(ParticleType::kFluid);
  const std::uint8_t* type = st.type.data();
  // Ranges without boundary particles (the fluid's own cells) are skipped without being read.
  const std::uint32_t* const walls_before = count_before(st, cells, row_of_sorted, false, scratch);
  const double support2 = kernel.support() * kernel.support();
  const double band = 0.25 * s.dp;
  const std::int64_t n = static_cast<std::int64_t>(targets.empty() ? cells.size() : targets.size());
  const double* pos = st.pos.data();
  float* vel = st.vel.data();
  float* vel_prev = verlet ? st.vel_prev.data() : nullptr;
  const float* normal = st.normal.data();
  std::uint64_t changed = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : changed) if (n >= 4096)
  for (std::int64_t t = 0; t < n; ++t) {
    const std::uint32_t k = targets.empty() ? static_cast<std::uint32_t>(t) : targets[t];
    const std::uint32_t i = row_of ? row_of[k] : k;
    if (type[i] != fluid) continue;
    const double* xi = pos + 3 * i;
    Wall first, second;
    // The nearest wall particle, then the nearest whose normal is more than 45 degrees off
    // the first's: two passes over the same ranges, each in (cell, id) order.
    for (int round = 0; round < 2; ++round) {
      Wall& w = round == 0 ? first : second;
      cells.for_each_neighbour_range(cells.grid().coords(xi[0], xi[1], xi[2]), [&](std::uint32_t lo,
                                                                                   std::uint32_t
                                                                                       hi) {
        if (walls_before[hi] == walls_before[lo]) return;
        for (std::uint32_t q = lo; q < hi; ++q) {
          const std::uint32_t b = row_of ? row_of[q] : q;
          if (type[b] == fluid) continue;
          const float* nb = normal + 3 * b;
          const double len2 = double(nb[0]) * nb[0] + double(nb[1]) * nb[1] + double(nb[2]) * nb[2];
          if (!(len2 > 0)) continue;
          const double d[3] = {xi[0] - pos[3 * b], xi[1] - pos[3 * b + 1], xi[2] - pos[3 * b + 2]};
          const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          if (!(r2 < support2) || (w.found && !(r2 < w.r2))) continue;
          const double len = std::sqrt(len2);
          const double u[3] = {nb[0] / len, nb[1] / len, nb[2] / len};
          if (round == 1 &&
              u[0] * first.n[0] + u[1] * first.n[1] + u[2] * first.n[2] > 0.7071067811865476)
            continue;
          w.found = true;
          w.row = b;
          w.r2 = r2;
          w.half = 0.5 * len;
          for (int c = 0; c < 3; ++c) w.n[c] = u[c];
        }
      });
      if (!first.found) break;
    }
    bool touched = false;
    for (const Wall* w : {&first, &second}) {
      if (!w->found) continue;
      const std::uint32_t b = w->row;
      const double dist = (xi[0] - pos[3 * b]) * w->n[0] + (xi[1] - pos[3 * b + 1]) * w->n[1] +
                          (xi[2] - pos[3 * b + 2]) * w->n[2] - w->half;
      if (!(dist < band)) continue;
      float* vi = vel + 3 * i;
      const double vn = (double(vi[0]) - vel[3 * b]) * w->n[0] +
                        (double(vi[1]) - vel[3 * b + 1]) * w->n[1] +
                        (double(vi[2]) - vel[3 * b + 2]) * w->n[2];
      if (!(vn < 0)) continue;
      const double f = std::min(1.0, 1.0 - dist / band);
      for (int c = 0; c < 3; ++c) {
        const float dv = static_cast<float>(-f * vn * w->n[c]);
        vi[c] += dv;
        if (vel_prev) vel_prev[3 * i + c] += dv;
      }
      touched = true;
    }
    changed += touched ? 1 : 0;
  }
  return changed;
}

}  // namespace

std::uint64_t mdbc_no_penetration(ParticleState& s, const CellList& cells,
                                  std::span<const std::uint32_t> row_of_sorted,
                                  std::span<const std::uint32_t> targets,
                                  const MdbcSettings& settings, bool verlet,
                                  ScratchArena& scratch) {
  if (!s.has(Field::normal) || s.normal.size() < s.pos.size())
    throw Error("the no-penetration condition needs the normal of every row the cell list holds (" +
                std::to_string(s.pos.size() / 3) + " rows, " + std::to_string(s.normal.size() / 3) +
                " normals): the halo must carry them (Halo::carry)");
  return with_kernel<double>(settings.dim, settings.cubic, settings.h, [&](auto kernel) {
    return no_penetration<decltype(kernel)>(s, cells, row_of_sorted, targets, settings, verlet,
                                            scratch);
  });
}

double mdbc_density(const MdbcSettings& s, const double* xb, const double* xg,
                    std::span<const double> xj, std::span<const float> rhoj, float current,
                    int* how) {
  return with_kernel<double>(s.dim, s.cubic, s.h, [&](const auto& kernel) {
    return density_from_lists<std::decay_t<decltype(kernel)>::dim>(s, kernel, xb, xg, xj, rhoj,
                                                                   current, how);
  });
}

namespace {

template <bool Slip>
MdbcCount correct_with(ParticleState& s, const CellList& cells,
                       std::span<const std::uint32_t> row_of_sorted,
                       std::span<const std::uint32_t> targets, const MdbcSettings& set,
                       ScratchArena& scratch, std::span<const float> wall_vel) {
  return with_kernel<double>(set.dim, set.cubic, set.h, [&](auto kernel) {
    using Kernel = decltype(kernel);
    return correct<Kernel::dim, Kernel, Slip>(s, cells, row_of_sorted, targets, set, scratch,
                                              wall_vel);
  });
}

}  // namespace

void mdbc_velocity(const MdbcSettings& s, const double* xg, const float* normal,
                   const float* wall_vel, std::span<const double> xj, std::span<const float> rhoj,
                   std::span<const float> vj, float out[3]) {
  if (s.slip_mode == 1) {
    for (int c = 0; c < 3; ++c) out[c] = wall_vel ? wall_vel[c] : 0.0f;
    return;
  }
  // The Shepard sums one particle at a time, in the order given.
  const auto sums = [&](const auto& kernel) {
    const double support = kernel.support();
    double sum_w = 0, sv[3] = {0, 0, 0};
    for (std::size_t j = 0; j < rhoj.size(); ++j) {
      const double d[3] = {xg[0] - xj[3 * j], s.dim == 3 ? xg[1] - xj[3 * j + 1] : 0.0,
                           xg[2] - xj[3 * j + 2]};
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (!(r < support)) continue;
      const double vw = s.mass_fluid / rhoj[j] * kernel.w(r);
      sum_w += vw;
      for (int c = 0; c < 3; ++c) sv[c] += vw * vj[3 * j + c];
    }
    slip_velocity(s.slip_mode, sum_w, sv, sum_w < s.threshold, wall_vel, normal, out);
  };
  with_kernel<double>(s.dim, s.cubic, s.h, sums);
}

MdbcCount mdbc_correct(ParticleState& s, const CellList& cells,
                       std::span<const std::uint32_t> row_of_sorted,
                       std::span<const std::uint32_t> targets, const MdbcSettings& settings,
                       ScratchArena& scratch, std::span<const float> wall_vel) {
  if (!s.has(Field::normal) || s.normal.size() < 3 * s.owned) return {};
  if (settings.slip_mode != 1) {
    if (s.vel.size() < s.pos.size())
      throw Error("mDBC slip mode " + std::to_string(settings.slip_mode) +
                  " needs every row's velocity (" + std::to_string(s.pos.size() / 3) + " rows, " +
                  std::to_string(s.vel.size() / 3) + " velocities)");
    if (!wall_vel.empty() && wall_vel.size() < 3 * s.owned)
      throw Error("mDBC: " + std::to_string(wall_vel.size() / 3) + " wall velocities for " +
                  std::to_string(s.owned) + " owned rows");
    return correct_with<true>(s, cells, row_of_sorted, targets, settings, scratch, wall_vel);
  }
  return correct_with<false>(s, cells, row_of_sorted, targets, settings, scratch, wall_vel);
}

std::vector<std::string> mdbc_warnings(int boundary, int slip_mode, int visco_treatment) {
  std::vector<std::string> out;
  if (boundary == 2 && slip_mode == 2 && visco_treatment == 1)
    out.emplace_back(
        "SlipMode 2 (no-slip) with artificial viscosity (ViscoTreatment 1): the mirrored wall "
        "velocity then acts "
        "through the artificial viscosity and the continuity term; on SPHERIC Test 2 at dp 0.02 it "
        "let 0.44 % of "
        "the water out through the walls and raised the impact pressure from 1.7 to 3.5 times the "
        "experiment's "
        "(docs/VALIDATION.md). The no-slip wall is validated with laminar viscosity "
        "(ViscoTreatment 2, Stokes's "
        "first problem): use that, or SlipMode 1 for violent flows with artificial viscosity");
  return out;
}

MdbcCount mdbc_correct(ParticleState& s, const CellList& cells,
                       std::span<const std::uint32_t> row_of_sorted,
                       std::span<const std::uint32_t> targets, const MdbcSettings& settings,
                       std::span<const float> wall_vel) {
  ScratchArena scratch;
  return mdbc_correct(s, cells, row_of_sorted, targets, settings, scratch, wall_vel);
}

}  // namespace sph::solver
