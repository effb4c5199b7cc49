// partvtk: the part files of a run directory (RUNDIR/parts/part_NNNN.h5) as VTK XML poly data
// for ParaView: DIR/part_NNNN.vtp, the DIR/parts.pvd series and DIR/excluded.vtp.

#include <unistd.h>
#include <vtkObject.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "core/version.hpp"
#include "partvtk/convert.hpp"
#include "partvtk/progress_display.hpp"

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

/// The first SIGINT/SIGTERM asks the conversion to stop and clean up; a second one kills.
extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
  std::signal(sig, SIG_DFL);
}

/// A whole number 0 or more that fits an int; CLI11's own checks word this as a range of doubles.
CLI::Validator whole_number(const char* what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        int value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0)
          return "'" + text + "' is not " + what + " (a whole number, 0 or more)";
        return {};
      },
      "N");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "partvtk: writes the part files of a run directory (RUNDIR/parts/part_NNNN.h5) as VTK XML "
      "poly data for ParaView: DIR/part_NNNN.vtp (one vertex per particle, binary, compressed), "
      "DIR/parts.pvd (the series with its times; open it in ParaView) and, with --excluded, "
      "DIR/excluded.vtp. Pressure comes from the density through the case's Tait equation of "
      "state, P = B ((rho/rho0)^gamma - 1)."};
  sph::partvtk::ConvertOptions o;
  std::string types = "all", mk, vars = "all", compress = "zlib";
  std::optional<int> first, last;
  bool quiet = false;
  app.add_option("RUNDIR", o.rundir, "run directory (made by gencase, run by the solver)")
      ->required();
  app.add_option("--out", o.outdir, "output directory (default RUNDIR/vtk; created if missing)");
  app.add_option("--types", types,
                 "particle types to write, comma-separated: fluid, bound (= fixed, moving and "
                 "floating), fixed, moving, floating, all (default all)");
  app.add_option("--mk", mk, "only these mk numbers, comma-separated values and ranges: 1,10-12");
  app.add_option("--vars", vars,
                 "point arrays to write, comma-separated: vel, rho, press, id, mk, type, all "
                 "(default all; positions are always written)");
  app.add_option("--first", first, "first part index to convert (the NNNN of part_NNNN.h5)")
      ->check(whole_number("a part index"));
  app.add_option("--last", last, "last part index to convert")->check(whole_number("a part index"));
  app.add_flag("--excluded", o.excluded,
               "also write DIR/excluded.vtp from parts/excluded.h5 (reason, reason_name, time, "
               "step as point arrays)");
  app.add_flag("--bodies", o.bodies,
               "also write each floating body as the oriented box that holds its particles: "
               "DIR/bodies_NNNN.vtp per part and the series DIR/bodies.pvd (cell array mk, point "
               "array vel: the body's velocity at the corner), from RUNDIR/floating/mkMK.csv");
  app.add_option("--compress", compress, "compressor: zlib (default) or lz4 (faster, larger)");
  app.add_option("--threads", o.threads, "OpenMP threads; 0 = all cores (default)")
      ->check(whole_number("a thread count"));
  app.add_flag("-q,--quiet", quiet, "print only errors");
  app.set_version_flag("--version", std::string("partvtk (Breakwater) ") + sph::kVersion);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("partvtk: error: ") + e.what() + "; see partvtk --help\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the message
    return code == 0 ? sph::kExitOk : sph::kExitInput;
  }

  vtkObject::GlobalWarningDisplayOff();  // VTK's own messages: ours name the file instead
  return sph::run_guarded("partvtk", [&]() -> int {
    o.selection.types = sph::partvtk::parse_types(types);
    if (!mk.empty()) o.selection.mk = sph::partvtk::parse_mk_list(mk);
    o.vars = sph::partvtk::parse_vars(vars);
    o.compressor = sph::partvtk::parse_compressor(compress);
    o.first = first;
    o.last = last;
    o.stop = &g_stop;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    const auto start = std::chrono::steady_clock::now();
    sph::partvtk::ProgressDisplay display(stdout, ::isatty(STDOUT_FILENO) == 1, !quiet);
    const sph::partvtk::ConvertReport r = sph::partvtk::convert_run(
        o, [&](std::size_t done, std::size_t total, const sph::partvtk::ConvertedPart& p) {
          display.update(done, total, p);
        });
    display.finish();
    if (r.interrupted) {
      std::fprintf(stderr,
                   "partvtk: interrupted: the files written so far were removed, no file was "
                   "written under its final name\n");
      return 128 + g_signal.load();  // the shell's code for death by that signal
    }
    if (!quiet) {
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto& parts = r.parts;
      std::printf(
          "partvtk: wrote %zu part%s (%s to %s, %llu points) and parts.pvd to %s/ "
          "in %.1f s on %d thread%s\n",
          parts.size(), parts.size() == 1 ? "" : "s", parts.front().part.stem.c_str(),
          parts.back().part.stem.c_str(), static_cast<unsigned long long>(r.points),
          r.outdir.c_str(), seconds, r.threads, r.threads == 1 ? "" : "s");
      if (r.bodies > 0)
        std::printf("partvtk: bodies_NNNN.vtp and bodies.pvd: %zu floating bod%s per part\n",
                    r.bodies, r.bodies == 1 ? "y" : "ies");
      if (r.excluded_written)
        std::printf("partvtk: excluded.vtp: %llu excluded particle%s%s\n",
                    static_cast<unsigned long long>(r.excluded_points),
                    r.excluded_points == 1 ? "" : "s",
                    r.excluded_file_found ? "" : " (no parts/excluded.h5: the run excluded none)");
    }
    return sph::kExitOk;
  });
}
