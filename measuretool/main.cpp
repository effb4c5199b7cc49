// measuretool: SPH interpolation at points and free-surface positions along lines, over the
// parts of a run directory: CSV time series, VTK points, PNG plots.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_file.hpp"
#include "measuretool/csv_output.hpp"
#include "measuretool/grid_output.hpp"
#include "measuretool/measure_run.hpp"
#include "measuretool/part_list.hpp"
#include "measuretool/plot.hpp"
#include "measuretool/vtk_output.hpp"
#include "measuretool/wall_sensors.hpp"

namespace {

using namespace sph::measure;

/// Warns (stderr) about points outside all particles: their values are the dummy there.
void report_outside(const MeasureSeries& s, const MeasureOptions& o) {
  constexpr int kMaxLines = 10;
  int shown = 0, more = 0;
  for (std::size_t p = 0; p < o.points.size(); ++p) {
    if (s.outside_parts[p] == 0) continue;
    if (shown == kMaxLines) {
      ++more;
      continue;
    }
    ++shown;
    const sph::Vec3& x = o.points[p];
    std::fprintf(stderr,
                 "measuretool: warning: point p%zu (%g, %g, %g) lies outside the particles "
                 "(more than 2h beyond their extent) in %ld of %zu parts: its values there are "
                 "the dummy (%s)\n",
                 p, x.x, x.y, x.z, s.outside_parts[p], s.parts.size(), o.dummy.c_str());
  }
  if (more > 0) {
    std::fprintf(stderr, "measuretool: warning: ... and %d more points outside the particles\n",
                 more);
  }
}

int run(MeasureOptions& o, const std::vector<std::string>& point_files,
        const std::vector<std::string>& point_texts, const std::vector<std::string>& line_texts,
        const std::vector<std::string>& swl_texts, const std::vector<std::string>& maxz_texts,
        const std::vector<std::string>& flow_texts, const std::vector<std::string>& runup_texts,
        const std::vector<std::string>& wall_texts, const std::string& peaks, double peak_window,
        const std::string& vars, const std::string& types) {
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& f : point_files) {
    for (const sph::Vec3& x : read_points_file(f)) o.points.push_back(x);
  }
  for (const std::string& t : point_texts) o.points.push_back(parse_point(t));
  for (const std::string& t : line_texts) {
    for (const sph::Vec3& x : parse_line(t)) o.points.push_back(x);
  }
  for (const std::string& t : wall_texts) {
    const std::vector<sph::Vec3> at = wall_sensors(o.rundir, parse_wall(t), t);
    o.points.insert(o.points.end(), at.begin(), at.end());
    if (!o.quiet)
      std::printf("measuretool: --wall %s: %zu sensors on the face\n", t.c_str(), at.size());
  }
  for (const std::string& t : swl_texts) o.swl.push_back(parse_swl(t));
  for (const std::string& t : maxz_texts) o.maxz.push_back(parse_maxz(t));
  for (const std::string& t : flow_texts) o.flow.push_back(parse_flow(t));
  for (const std::string& t : runup_texts) o.runup.push_back(parse_runup(t));
  o.vars = parse_vars(vars);
  o.types = parse_types(types);
  check_options(o);
  if (!peaks.empty()) {
    if (o.points.empty() || !o.vars.press)
      throw sph::InputError({"--peaks", 0, ""},
                            "is each point's peak pressure: no point or no press",
                            "give points (--wall, --point, ...) and keep press in --vars");
    if (!(peak_window >= 0))
      throw sph::InputError({"--peak-window", 0, ""}, "must be a time >= 0 in seconds",
                            "0 (the default) filters nothing");
  }
  std::vector<std::string> wrote;
  if (!o.bodies_plot.empty()) {
    plot_bodies(o.rundir, o.bodies_plot);
    wrote.push_back(o.bodies_plot);
    if (o.points.empty() && o.swl.empty() && o.maxz.empty() && o.flow.empty() && o.runup.empty()) {
      if (!o.quiet) std::printf("Wrote %s\n", o.bodies_plot.c_str());
      return sph::kExitOk;
    }
  }

  const std::vector<PartFile> parts = select_parts(o.rundir, o.first, o.last);
  if (!o.grid.empty()) {
    const sph::ParticleFileHeader head = sph::read_particle_header(parts.front().path);
    const GridSpec g = parse_grid(o.grid, head.dim);
    check_grid_memory(g, sph::available_memory_bytes(), o.grid);
    const std::size_t n = write_grid_series(parts, o, g, o.grid_out, o.iso_level > 0, o.iso_level);
    wrote.push_back(o.grid_out + "/ (" + std::to_string(n) + (n == 1 ? " part" : " parts") +
                    " on " + std::to_string(g.count[0]) + " x " + std::to_string(g.count[1]) +
                    " x " + std::to_string(g.count[2]) + " points" +
                    (o.iso_level > 0 ? ", with the surface" : "") + ")");
    if (o.points.empty() && o.swl.empty() && o.maxz.empty() && o.flow.empty() && o.runup.empty()) {
      if (!o.quiet)
        for (const std::string& w : wrote) std::printf("Wrote %s\n", w.c_str());
      return sph::kExitOk;
    }
  }
  const MeasureSeries series = measure_parts(parts, o);
  report_outside(series, o);

  if (!peaks.empty()) {
    sph::write_file_atomically(peaks, peaks_csv(series, o.points, peak_window));
    wrote.push_back(peaks);
  }
  if (!o.csv.empty()) {
    write_series_csv(o.csv, series, o);
    wrote.push_back(o.csv + (o.points.empty() ? "" : " (+ " + points_csv_path(o.csv) + ")"));
  }
  if (!o.vtk_dir.empty()) {
    write_series_vtk(o.vtk_dir, series, o);
    wrote.push_back(o.vtk_dir + "/");
  }
  if (!o.plot.empty()) {
    plot_series_text(
        o.csv, [&] { return series_csv(series, o); }, o.plot);
    wrote.push_back(o.plot);
  }
  if (!o.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto plural = [](std::size_t n) { return n == 1 ? "" : "s"; };
    std::printf(
        "measuretool: %zu part%s (%ld to %ld, t = %g to %g s), %zu point%s, %zu "
        "free-surface line%s, %zu column%s, %zu section%s, in %.2f s\n",
        parts.size(), plural(parts.size()), parts.front().index, parts.back().index,
        series.parts.front().time, series.parts.back().time, o.points.size(),
        plural(o.points.size()), o.swl.size(), plural(o.swl.size()), o.maxz.size(),
        plural(o.maxz.size()), o.flow.size(), plural(o.flow.size()), seconds);
    for (const std::string& w : wrote) std::printf("Wrote %s\n", w.c_str());
  }
  return sph::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "measuretool: interpolates the particles of a run directory's parts at points (SPH with "
      "kernel correction) and finds the free surface along lines; writes one CSV time series "
      "(and VTK points, a PNG plot). Points come from DualSPHysics points files (POINTS / "
      "POINTSLIST), --point and --line, in that order. See docs/TOOLS.md."};
  MeasureOptions o;
  std::vector<std::string> point_files, point_texts, line_texts, swl_texts, maxz_texts, flow_texts,
      wall_texts, runup_texts;
  std::string peaks;
  double peak_window = 0;
  std::string vars = "vel,rho,press", types = "fluid";
  long first = -1, last = -1;
  app.add_option("RUNDIR", o.rundir, "run directory (its parts/part_NNNN.h5 are read)")->required();
  app.add_option("--points", point_files,
                 "points file in DualSPHysics MeasureTool format (POINTS: one 'x y z' per line; "
                 "POINTSLIST: first point, steps, counts); repeatable")
      ->allow_extra_args(false);
  app.add_option("--point", point_texts, "one point x,y,z [m]; repeatable")
      ->allow_extra_args(false);
  app.add_option("--line", line_texts,
                 "n points evenly from x0,y0,z0 to x1,y1,z1 (both included), as "
                 "x0,y0,z0:x1,y1,z1:n; repeatable")
      ->allow_extra_args(false);
  app.add_option("--vars", vars,
                 "variables per point: vel,rho,press,mass,kcorr or all (default vel,rho,press)");
  app.add_option("--kclimit", o.kclimit,
                 "below this kernel sum a point's vel, rho, press are the dummy (default 0.5)");
  app.add_option("--types", types,
                 "particles interpolated from: fluid, bound, fixed, moving, floating, all "
                 "(default fluid)");
  app.add_option("--swl", swl_texts,
                 "free surface along a line, walked from the first end: "
                 "NAME=x0,y0,z0:x1,y1,z1[:step] (step default dp/2); its x, y, z go in the CSV; "
                 "repeatable")
      ->allow_extra_args(false);
  app.add_option("--maxz", maxz_texts,
                 "the highest fluid particle in a vertical column (a run-up or crest level): "
                 "NAME=x,y,z:height[:distlimit], particles within distlimit (default dp) of "
                 "the column's axis; its z goes in the CSV; repeatable")
      ->allow_extra_args(false);
  app.add_option("--runup", runup_texts,
                 "how far up a slope the water reaches: NAME=x0,y0,z0:x1,y1,z1[:distlimit], a "
                 "line along the slope from below the still level, fluid particles within "
                 "distlimit (default dp) of it; the tip's x, y, z go in the CSV; repeatable")
      ->allow_extra_args(false);
  app.add_option("--flow", flow_texts,
                 "the fluid beyond a section (overtopping, discharge): NAME=x,y,z:nx,ny,nz, "
                 "the plane through x,y,z counted along the normal; the volume beyond, what "
                 "crossed since the first part and the discharge between parts go in the CSV; "
                 "repeatable")
      ->allow_extra_args(false);
  app.add_option("--wall", wall_texts,
                 "pressure sensors on a fixed wall's face: MKBOUND[:offset], one point per "
                 "boundary particle next to the surface, offset (default dp/2) into the water "
                 "along its mDBC normal (initial.h5); they follow the other points; repeatable")
      ->allow_extra_args(false);
  app.add_option("--peaks", peaks,
                 "each point's peak pressure over the parts, raw and low-pass filtered, into "
                 "this CSV");
  app.add_option("--peak-window", peak_window,
                 "the filter of --peaks: a centred moving average over this many seconds of "
                 "the parts' series (default 0: none)");
  app.add_option("--grid", o.grid,
                 "interpolate on a regular grid of points over a box, x0,y0,z0:x1,y1,z1:spacing "
                 "(in 2D the x-z plane): each part as VTK image data and HDF5 in --grid-out "
                 "(the --vars, and the kernel sum)");
  app.add_option("--grid-out", o.grid_out,
                 "the grid's folder: grid_NNNN.vti, grid_NNNN.h5, grid.pvd (and the surface)");
  app.add_option("--isosurface", o.iso_level,
                 "with --grid, the free surface as a surface: the contour of the kernel sum at "
                 "this level (0.5: half the kernel in the water), surface_NNNN.vtp and "
                 "surface.pvd (lines in 2D)");
  app.add_option("--swl-coef", o.swl_coef,
                 "free surface where the interpolated mass drops below this times the fluid "
                 "particle mass (default 0.5 in 3D, 0.4 in 2D, as DualSPHysics)");
  app.add_option("--csv", o.csv, "write the time series here (and the points in FILE_points.csv)");
  app.add_option("--vtk", o.vtk_dir, "write the points of each part as VTK here (folder)");
  app.add_option("--plot", o.plot, "plot the series into this PNG (matplotlib)");
  app.add_option("--bodies-plot", o.bodies_plot,
                 "plot the floating bodies' series RUNDIR/floating/mkMK.csv (centre displacement, "
                 "velocity, angles, fluid and contact loads) into this PNG; alone it needs no "
                 "points");
  app.add_option("--first", first, "first part index to read (default: the first there is)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--last", last, "last part index to read (default: the last there is)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--dummy", o.dummy, "CSV text of values not interpolated (default nan)");
  app.add_option("--threads", o.threads, "OpenMP threads; 0 = all cores (default)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("-q,--quiet", o.quiet, "print only warnings and errors");
  app.set_version_flag("--version", std::string("measuretool (Breakwater) ") + sph::kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a malformed command line is bad input (2), as everywhere.
    return app.exit(e) == 0 ? sph::kExitOk : sph::kExitInput;
  }
  if (first >= 0) o.first = first;
  if (last >= 0) o.last = last;

  return sph::run_guarded("measuretool", [&]() {
    return run(o, point_files, point_texts, line_texts, swl_texts, maxz_texts, flow_texts,
               runup_texts, wall_texts, peaks, peak_window, vars, types);
  });
}
