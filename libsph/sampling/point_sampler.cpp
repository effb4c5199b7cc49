#include "sampling/point_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/kernel_dispatch.hpp"
#include "kernels/wendland.hpp"

namespace sph {

namespace {

/// One particle within the support of a point, before the sums.
struct Contribution {
  std::uint64_t id;
  std::size_t row;
  double w;  ///< W(|x - x_j|)
};

void check_settings(const SampleSettings& s) {
  if (s.dim != 2 && s.dim != 3) {
    throw Error("sampling: dim is " + std::to_string(s.dim) + "; it must be 2 or 3");
  }
  if (!(s.h > 0.0) || !std::isfinite(s.h)) {
    throw Error("sampling: the smoothing length h = " + std::to_string(s.h) +
                " must be positive and finite");
  }
}

template <class Index>
void check_cells(const ParticleSpans& p, const BasicCellList<Index>& cells,
                 const SampleSettings& s) {
  check_particle_spans(p);
  if (cells.size() != p.size()) {
    throw Error("sampling: the cell list holds " + std::to_string(cells.size()) +
                " particles but " + std::to_string(p.size()) +
                " were given: build it over the same particle arrays");
  }
  const CellGrid& g = cells.grid();
  if (g.dim != s.dim) {
    throw Error("sampling: the cell list's grid is " + std::to_string(g.dim) +
                "D but the settings are " + std::to_string(s.dim) + "D");
  }
  const double reach = g.cell_size * g.span;
  if (!(reach >= 2.0 * s.h * (1.0 - 1e-12))) {
    throw Error("sampling: the cell list's neighbour ranges reach " + std::to_string(reach) +
                " m (cell size x span), less than the kernel support 2h = " +
                std::to_string(2.0 * s.h) + " m: use cells of at least 2h / span");
  }
}

/// The sums at one point (see point_sampler.hpp), contributions in increasing id.
template <class Kernel, class Index>
PointSample sample_one(const Kernel& kernel, const ParticleSpans& p,
                       const BasicCellList<Index>& cells, const Vec3& x, const SampleSettings& s,
                       std::vector<Contribution>& found) {
  found.clear();
  const double support = kernel.support();
  const double support2 = support * support;
  const bool three_d = s.dim == 3;
  const auto order = cells.order();
  const CellCoords c = cells.grid().coords(x);
  cells.for_each_neighbour_range(c, [&](Index first, Index last) {
    for (Index k = first; k < last; ++k) {
      const std::size_t i = order[k];
      if (!type_selected(s.types, p.type[i])) continue;
      const double dx = x.x - p.pos[3 * i];
      const double dy = three_d ? x.y - p.pos[3 * i + 1] : 0.0;
      const double dz = x.z - p.pos[3 * i + 2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < support2) found.push_back({p.id[i], i, kernel.w(std::sqrt(r2))});
    }
  });
  std::sort(found.begin(), found.end(), [](const Contribution& a, const Contribution& b) {
    return a.id < b.id || (a.id == b.id && a.row < b.row);
  });

  double kcorr = 0, mass = 0, rho_sum = 0, press_sum = 0;
  double vel_sum[3] = {0, 0, 0};
  for (const Contribution& f : found) {
    const std::size_t i = f.row;
    const double m = p.mass[p.type[i]];
    const double rho = p.rho[i];
    const double vw = m / rho * f.w;  // V_j W_j
    kcorr += vw;
    mass += m * vw;
    rho_sum += m * f.w;
    press_sum += vw * s.eos.pressure(rho);
    for (int a = 0; a < 3; ++a) vel_sum[a] += vw * static_cast<double>(p.vel[3 * i + a]);
  }
  PointSample out;
  out.kcorr = kcorr;
  out.mass = mass;
  if (kcorr >= s.kclimit && kcorr > 0.0) {
    for (int a = 0; a < 3; ++a) out.vel[a] = vel_sum[a] / kcorr;
    out.rho = rho_sum / kcorr;
    out.press = press_sum / kcorr;
  }
  return out;
}

}  // namespace

ParticleSpans particle_spans(const ParticleArrays& p, const ParticleFileHeader& header) {
  ParticleSpans s;
  s.id = p.id;
  s.type = p.type;
  s.pos = p.pos;
  s.vel = p.vel;
  s.rho = p.rho;
  s.mass = {header.mass_bound, header.mass_bound, header.mass_bound, header.mass_fluid};
  return s;
}

void check_particle_spans(const ParticleSpans& p) {
  const std::size_t n = p.size();
  auto check = [n](const char* name, std::size_t size, std::size_t per_row) {
    if (size != per_row * n) {
      throw Error(std::string("sampling: particle span '") + name + "' has " +
                  std::to_string(size) + " values for " + std::to_string(n) + " particles (" +
                  std::to_string(per_row) + " per particle expected)");
    }
  };
  check("type", p.type.size(), 1);
  check("pos", p.pos.size(), 3);
  check("vel", p.vel.size(), 3);
  check("rho", p.rho.size(), 1);
}

SampleSettings SampleSettings::from_header(const ParticleFileHeader& header) {
  SampleSettings s;
  s.dim = header.dim;
  s.h = header.h;
  if (header.kernel == "wendland") {
    s.kernel = KernelKind::kWendland;
  } else if (header.kernel == "cubic") {
    s.kernel = KernelKind::kCubicSpline;
  } else {
    throw Error("sampling: unknown kernel '" + header.kernel + "' (wendland or cubic)");
  }
  s.eos = TaitEos{header.rho0, header.b, header.gamma};
  return s;
}

template <class Index>
void sample_points(const ParticleSpans& particles, const BasicCellList<Index>& cells,
                   std::span<const Vec3> points, const SampleSettings& settings,
                   std::span<PointSample> out) {
  check_settings(settings);
  check_cells(particles, cells, settings);
  if (out.size() != points.size()) {
    throw Error("sampling: " + std::to_string(out.size()) + " results for " +
                std::to_string(points.size()) + " points");
  }
  const auto n = static_cast<std::int64_t>(points.size());
  const bool cubic = settings.kernel == KernelKind::kCubicSpline;
  with_kernel<double>(settings.dim, cubic, settings.h, [&](const auto& kernel) {
#pragma omp parallel if (n > 16)
    {
      std::vector<Contribution> found;
#pragma omp for schedule(dynamic, 8)
      for (std::int64_t k = 0; k < n; ++k) {
        out[k] = sample_one(kernel, particles, cells, points[k], settings, found);
      }
    }
  });
}

template <class Index>
PointSample sample_point(const ParticleSpans& particles, const BasicCellList<Index>& cells,
                         const Vec3& point, const SampleSettings& settings) {
  PointSample out;
  sample_points(particles, cells, std::span<const Vec3>(&point, 1), settings,
                std::span<PointSample>(&out, 1));
  return out;
}

CellGrid sampling_grid(const ParticleSpans& particles, const SampleSettings& settings) {
  check_settings(settings);
  check_particle_spans(particles);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = particles.size();
  const double* const pos = particles.pos.data();
  // The bounding box in one branch-free pass (NaN never wins a comparison); again, skipping
  // non-finite positions, only if one got in.
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double v = pos[3 * i + a];
      lo[a] = v < lo[a] ? v : lo[a];
      hi[a] = v > hi[a] ? v : hi[a];
    }
  }
  Vec3 lower{lo[0], lo[1], lo[2]}, upper{hi[0], hi[1], hi[2]};
  if (n > 0 && !(std::isfinite(lower.x) && std::isfinite(lower.y) && std::isfinite(lower.z) &&
                 std::isfinite(upper.x) && std::isfinite(upper.y) && std::isfinite(upper.z))) {
    lower = {kInf, kInf, kInf};
    upper = {-kInf, -kInf, -kInf};
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 q{pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
      lower = min(lower, q);
      upper = max(upper, q);
    }
  }
  if (!(lower.x <= upper.x)) lower = upper = Vec3{};  // no (finite) particle
  if (settings.dim == 2) lower.y = upper.y = 0.0;
  // Cells of 2h, doubled while they would outnumber the particles many times over (a few
  // particles far apart): larger cells find the same neighbours, and the cell offsets stay
  // within a few bytes per particle.
  const double most_cells = std::max(8.0 * static_cast<double>(n), 65536.0);
  double cell = 2.0 * settings.h;
  auto cells_of = [&](double size) {
    double count = 1.0;
    for (int a = 0; a < 3; ++a) {
      if (settings.dim == 2 && a == 1) continue;
      count *= std::max(1.0, std::ceil((upper[a] - lower[a]) / size));
    }
    return count;
  };
  while (cells_of(cell) > most_cells) cell *= 2.0;
  return CellGrid::covering(lower, upper, cell, settings.dim);
}

ParticleSampler::ParticleSampler(const ParticleSpans& particles, const SampleSettings& settings)
    : ParticleSampler(particles, settings, sampling_grid(particles, settings)) {}

ParticleSampler::ParticleSampler(const ParticleSpans& particles, const SampleSettings& settings,
                                 const CellGrid& grid)
    : particles_(particles), settings_(settings) {
  check_particle_spans(particles);
  cells_.build(grid, particles.pos, particles.id);
}

std::vector<PointSample> ParticleSampler::sample(std::span<const Vec3> points) const {
  std::vector<PointSample> out(points.size());
  sample_points(particles_, cells_, points, settings_, out);
  return out;
}

PointSample ParticleSampler::sample(const Vec3& point) const {
  return sample_point(particles_, cells_, point, settings_);
}

template void sample_points(const ParticleSpans&, const BasicCellList<std::uint32_t>&,
                            std::span<const Vec3>, const SampleSettings&, std::span<PointSample>);
template void sample_points(const ParticleSpans&, const BasicCellList<std::uint64_t>&,
                            std::span<const Vec3>, const SampleSettings&, std::span<PointSample>);
template PointSample sample_point(const ParticleSpans&, const BasicCellList<std::uint32_t>&,
                                  const Vec3&, const SampleSettings&);
template PointSample sample_point(const ParticleSpans&, const BasicCellList<std::uint64_t>&,
                                  const Vec3&, const SampleSettings&);

}  // namespace sph
