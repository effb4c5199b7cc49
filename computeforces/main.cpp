// computeforces: the fluid's force and moment on boundary mk over the parts of a run directory
// (computeforces/force_run.hpp): a CSV time series with the columns of a <force> gauge, and a
// PNG plot.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "computeforces/force_run.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "measuretool/plot.hpp"
#include "measuretool/points_input.hpp"

namespace {

using namespace sph::forces;

int run(ForceOptions& o, const std::string& point) {
  const auto start = std::chrono::steady_clock::now();
  if (!point.empty()) o.point = sph::measure::parse_point(point);
  if (o.csv.empty() && o.plot.empty() && o.vtk_dir.empty())
    throw sph::InputError({"--csv, --plot", 0, ""}, "no output asked for",
                          "give --csv FILE.csv, --plot FILE.png and/or --vtk DIR");
  const ForceSeries series = compute_forces(o);
  const std::string text = force_csv(series);
  std::vector<std::string> wrote;
  if (!o.csv.empty()) {
    sph::write_file_atomically(o.csv, text);
    wrote.push_back(o.csv);
  }
  if (!o.vtk_dir.empty()) wrote.push_back(o.vtk_dir + "/forces_NNNN.vtp, forces.pvd");
  if (!o.plot.empty()) {
    sph::measure::plot_series_text(
        o.csv, [&] { return text; }, o.plot);
    wrote.push_back(o.plot);
  }
  if (!o.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t n = series.rows.size();
    std::printf("computeforces: %zu part%s (%ld to %ld, t = %g to %g s), mkbound %s, in %.2f s\n",
                n, n == 1 ? "" : "s", series.rows.front().part, series.rows.back().part,
                series.rows.front().time, series.rows.back().time, o.mkbound.c_str(), seconds);
    for (const std::string& w : wrote) std::printf("Wrote %s\n", w.c_str());
  }
  return sph::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "computeforces: the fluid's force and moment on boundary particles (walls, moving and "
      "floating bodies, by mkbound) at each part of a run directory, from the solver's own pair "
      "loop: the numbers a <force> gauge of the run gives at the same times. Writes a CSV time "
      "series (and a PNG plot). See docs/TOOLS.md."};
  ForceOptions o;
  std::string point;
  long first = -1, last = -1;
  app.add_option("RUNDIR", o.rundir, "run directory (case.xml, initial.h5, parts/part_NNNN.h5)")
      ->required();
  app.add_option("--mkbound", o.mkbound,
                 "the boundary mk whose load is summed: values and ranges, e.g. 1 or 0,2-4")
      ->required();
  app.add_option("--point", point, "moments about this point x,y,z [m] (default 0,0,0)");
  app.add_option("--csv", o.csv, "write the time series here");
  app.add_option("--plot", o.plot, "plot the force and moment into this PNG (matplotlib)");
  app.add_option("--vtk", o.vtk_dir,
                 "each part's target particles with their force (and pressure, mk, id) as "
                 "DIR/forces_NNNN.vtp, and DIR/forces.pvd, for ParaView");
  app.add_option("--first", first, "first part index to read (default: the first there is)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--last", last, "last part index to read (default: the last there is)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", o.threads, "OpenMP threads; 0 = all cores (default)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("-q,--quiet", o.quiet, "print only warnings and errors");
  app.set_version_flag("--version", std::string("computeforces (Breakwater) ") + sph::kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? sph::kExitOk : sph::kExitInput;
  }
  if (first >= 0) o.first = first;
  if (last >= 0) o.last = last;
  return sph::run_guarded("computeforces", [&]() { return run(o, point); });
}
