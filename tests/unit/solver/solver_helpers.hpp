#pragma once
// Small run directories for solver tests, made with gencase.

#include <filesystem>
#include <string>

#include "gencase/generate.hpp"
#include "io/particle_file.hpp"
#include "solver/run/simulation.hpp"
#include "support/case_text.hpp"

namespace sph::test {

/// A 2D water column (width w, height hgt) in a tank with walls, at dp; parameters appended.
/// `layers`: the walls' <layers vdp> (empty: one layer).
inline CaseText column_case(double dp, double w, double hgt, const std::string& params,
                            const std::string& layers = "") {
  CaseText t;
  t.dp = std::to_string(dp);
  t.pointmin = R"(x="-0.1" y="0" z="-0.1")";
  t.pointmax = R"(x="1.1" y="0" z="1.1")";
  char box[512];
  std::snprintf(
      box, sizeof box,
      R"(<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="%g" y="2" z="%g"/></drawbox>
<setmkbound mk="0"/><drawbox><boxfill>bottom | left | right</boxfill>%s<point x="0" y="-1" z="0"/><size x="1" y="2" z="1"/></drawbox>)",
      w, hgt, layers.empty() ? "" : ("<layers vdp=\"" + layers + "\"/>").c_str());
  t.mainlist = box;
  t.parameters = params;
  return t;
}

/// Generates `t` into DIR/run and returns the run directory.
inline std::string make_run(const std::string& dir, const CaseText& t) {
  std::filesystem::create_directories(dir);
  const std::string xml = write_text(dir + "/case_Def.xml", t.str());
  gencase::generate_case(xml, dir + "/run");
  return dir + "/run";
}

/// Runs the solver quietly on `rundir`.
inline solver::RunResult solve(const std::string& rundir, double tmax, double tout, int threads = 0,
                               bool restart = false) {
  solver::RunOptions o;
  o.rundir = rundir;
  o.tmax = tmax;
  o.tout = tout;
  o.threads = threads;
  o.restart = restart;
  o.quiet = true;
  return solver::Simulation(o).run();
}

inline std::string part_path(const std::string& rundir, int k) {
  char name[64];
  std::snprintf(name, sizeof name, "/parts/part_%04d.h5", k);
  return rundir + name;
}

}  // namespace sph::test
