#include "measuretool/measure_run.hpp"

#include <omp.h>

#include <atomic>
#include <climits>
#include <cmath>
#include <exception>
#include <limits>

#include "core/error.hpp"
#include "io/particle_file.hpp"
#include "measuretool/particle_subset.hpp"
#include "sampling/particle_measures.hpp"

namespace sph::measure {

namespace {

/// Per point, whether it lies more than `margin` outside the box of all particles.
std::vector<char> outside_particles(const ParticleArrays& a, int dim, double margin,
                                    const std::vector<Vec3>& points) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 p{a.pos[3 * i], a.pos[3 * i + 1], a.pos[3 * i + 2]};
    lo = min(lo, p);
    hi = max(hi, p);
  }
  std::vector<char> out(points.size(), 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec3& x = points[k];
    for (int axis = 0; axis < 3; ++axis) {
      if (dim == 2 && axis == 1) continue;
      if (!(x[axis] >= lo[axis] - margin && x[axis] <= hi[axis] + margin)) out[k] = 1;
    }
  }
  return out;
}

/// Measures one part (its file already read).
PartMeasure measure_one(long index, const ParticleArrays& a, const ParticleFileHeader& h,
                        const MeasureOptions& o, const MeasureSeries& series) {
  PartMeasure m;
  m.index = index;
  m.time = h.time;
  SampleSettings settings = SampleSettings::from_header(h);
  settings.kclimit = o.kclimit;
  settings.types = o.types;
  // Only the particles near a point or a line matter: when they are under half of the part,
  // the sampler sees just those (the same sums, bit for bit, for a smaller cell list).
  const std::optional<std::vector<std::size_t>> rows =
      rows_near(a, series.probe_points, 2.0 * h.h, h.dim,
                series.swl.empty() ? o.types : TypeMask(o.types | kFluidTypes), 0.5);
  const bool subset = rows && rows->size() < a.size() / 2;
  const ParticleArrays near = subset ? gather_rows(a, *rows) : ParticleArrays{};
  const ParticleSpans spans = particle_spans(subset ? near : a, h);
  const ParticleSampler sampler(spans, settings);
  m.samples = sampler.sample(o.points);
  SampleSettings fluid = settings;
  fluid.types = kFluidTypes;
  for (const SwlSpec& s : series.swl) {
    m.surfaces.push_back(
        find_free_surface(spans, sampler.cells(), s.line, fluid, series.swl_mass_limit));
  }
  for (const MaxzSpec& c : series.maxz)
    m.maxz.push_back(column_max_z(a.pos, a.type, c.column, h.dim));
  for (const FlowSpec& f : series.flow) m.beyond.push_back(count_beyond(a.pos, a.type, f.section));
  for (const RunupSpec& r : series.runup)
    m.runup.push_back(runup_along(a.pos, a.type, r.line, h.dim));
  return m;
}

}  // namespace

MeasureSeries measure_parts(const std::vector<PartFile>& parts, const MeasureOptions& o) {
  if (parts.empty()) throw Error("measure_parts: no parts");
  const ParticleFileHeader head = read_particle_header(parts.front().path);
  MeasureSeries series;
  series.dim = head.dim;
  series.dp = head.dp;
  series.h = head.h;
  const double coef = o.swl_coef > 0 ? o.swl_coef : default_surface_mass_limit(head.dim, 1.0);
  series.swl_mass_limit = coef * head.mass_fluid;
  series.swl = o.swl;
  series.maxz = o.maxz;
  for (MaxzSpec& c : series.maxz)
    if (c.column.dist_limit <= 0) c.column.dist_limit = head.dp;
  series.runup = o.runup;
  for (RunupSpec& r : series.runup) {
    if (r.line.dist_limit <= 0) r.line.dist_limit = head.dp;
    if (head.dim == 2) r.line.point0.y = r.line.point2.y = 0;
  }
  series.flow = o.flow;
  if (head.dim == 2)
    for (FlowSpec& f : series.flow) {
      f.section.point.y = f.section.normal.y = 0;
      if (!(norm(f.section.normal) > 0))
        throw InputError({"--flow " + f.name, 0, ""},
                         "the normal has no component in the x-z plane of this 2D run",
                         "give the direction the flow is counted in, in x and z");
      f.section.normal = f.section.normal * (1.0 / norm(f.section.normal));
    }
  series.fluid_volume = head.mass_fluid / head.rho0;
  series.probe_points = o.points;
  for (SwlSpec& s : series.swl) {
    if (s.line.step <= 0) s.line.step = 0.5 * head.dp;
    // (a bad step is an error here, before any part is read)
    for (const Vec3& x : surface_line_points(s.line)) series.probe_points.push_back(x);
  }
  const auto n = static_cast<long>(parts.size());
  series.parts.resize(parts.size());
  series.outside_parts.assign(o.points.size(), 0);
  std::vector<std::vector<char>> outside(parts.size());
  std::vector<std::exception_ptr> errors(parts.size());
  std::atomic<long> first_error{LONG_MAX};

  if (o.threads > 0) omp_set_num_threads(o.threads);
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < n; ++k) {
    if (k > first_error.load()) continue;  // an earlier part failed: the run stops there
    try {
      ParticleArrays a;
      ParticleFileHeader h;
      std::exception_ptr read_error;
#pragma omp critical(breakwater_hdf5)
      {
        try {
          a = read_particle_file(parts[k].path, &h);
        } catch (...) {
          read_error = std::current_exception();
        }
      }
      if (read_error) std::rethrow_exception(read_error);
      if (h.dim != head.dim || h.dp != head.dp || h.h != head.h) {
        throw IoError(parts[k].path, "dim, dp or h differ from those of " + parts.front().path +
                                         ": not the same run");
      }
      series.parts[k] = measure_one(parts[k].index, a, h, o, series);
      outside[k] = outside_particles(a, h.dim, 2.0 * h.h, o.points);
    } catch (...) {
      errors[k] = std::current_exception();
      long seen = first_error.load();
      while (k < seen && !first_error.compare_exchange_weak(seen, k)) {
      }
    }
  }
  for (long k = 0; k < n; ++k) {
    if (errors[k]) std::rethrow_exception(errors[k]);
  }
  for (const std::vector<char>& part : outside) {
    for (std::size_t p = 0; p < part.size(); ++p) series.outside_parts[p] += part[p];
  }
  return series;
}

}  // namespace sph::measure
