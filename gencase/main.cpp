// gencase: fills the domains of a case XML with particles and writes a run directory.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "core/error.hpp"
#include "core/version.hpp"
#include "gencase/generate.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "gencase: fills the shapes of a DualSPHysics-style case XML with particles and writes a "
      "run directory (case.xml resolved, initial.h5, geometry/*.vtp)."};
  std::string case_path, outdir;
  bool quiet = false;
  app.add_option("CASE", case_path,
                 "case definition XML (e.g. cases/dambreak2d/dambreak2d_Def.xml)")
      ->required();
  app.add_option("OUTDIR", outdir, "run directory to write (created if missing)")->required();
  app.add_flag("-q,--quiet", quiet, "print only warnings and errors");
  app.set_version_flag("--version", std::string("gencase (Breakwater) ") + sph::kVersion);
  CLI11_PARSE(app, argc, argv);

  return sph::run_guarded("gencase", [&]() {
    const sph::gencase::GenerateReport r = sph::gencase::generate_case(case_path, outdir);
    const std::string summary = sph::gencase::format_report(r);
    if (quiet) {
      for (const std::string& w : r.warnings)
        std::fprintf(stderr, "gencase: warning: %s\n", w.c_str());
    } else {
      std::fputs(summary.c_str(), stdout);
      std::printf("Wrote %s/:", outdir.c_str());
      for (const std::string& f : r.files) std::printf(" %s", f.c_str());
      std::printf("\n");
    }
    return sph::kExitOk;
  });
}
