#include "gencase/generate.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case/case_reader.hpp"
#include "case/case_writer.hpp"
#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/timer.hpp"
#include "gencase/mainlist.hpp"
#include "gencase/shape_vtk.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_file.hpp"

namespace sph::gencase {
namespace {

void make_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create the directory: " + ec.message());
}

ParticleFileHeader header_for(const GenerateReport& r, const CaseDef& c) {
  ParticleFileHeader h;
  h.dim = r.constants.dim;
  h.dp = r.constants.dp;
  h.h = r.constants.h;
  h.counts = r.counts;
  h.kernel = c.parameters.kernel == 1 ? "cubic" : "wendland";
  h.rho0 = r.constants.rho0;
  h.cs = r.constants.cs;
  h.gamma = r.constants.gamma;
  h.b = r.constants.b;
  h.mass_bound = r.constants.massbound;
  h.mass_fluid = r.constants.massfluid;
  return h;
}

}  // namespace

/// The files the <motion> segments read (<file name>, relative to the case's folder), checked
/// before anything is written.
std::vector<std::pair<std::filesystem::path, std::string>> motion_files(const XmlDoc& doc) {
  std::vector<std::pair<std::filesystem::path, std::string>> out;
  const XmlElement* casedef = doc.root("case")->FirstChildElement("casedef");
  const XmlElement* motion = casedef ? casedef->FirstChildElement("motion") : nullptr;
  if (!motion) return out;
  std::vector<const XmlElement*> todo = {motion};
  while (!todo.empty()) {
    const XmlElement* e = todo.back();
    todo.pop_back();
    for (const XmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      todo.push_back(c);
      if (std::string(c->Name()) != "file" || !c->Attribute("name")) continue;
      const std::string name = c->Attribute("name");
      const std::filesystem::path from = std::filesystem::path(doc.path()).parent_path() / name;
      bool up = false;
      for (const auto& part : std::filesystem::path(name)) up = up || part == "..";
      if (std::filesystem::path(name).is_absolute() || up)
        doc.fail(c, "motion file name=\"" + name + "\" is not a path below the case's folder",
                 "put the file next to the case XML (or in a folder below it) and name it so");
      if (!std::filesystem::is_regular_file(from))
        doc.fail(c, "the motion file " + from.string() + " does not exist",
                 "put it next to the case XML or correct name=\"..\"");
      out.emplace_back(from, name);
    }
  }
  return out;
}

/// The time series files of the floating bodies (<linearvel file=".."> and the like; read_case
/// has read and checked them), to go with the case as the motion files do.
std::vector<std::pair<std::filesystem::path, std::string>> floating_files(const CaseDef& c,
                                                                          const XmlDoc& doc) {
  std::vector<std::pair<std::filesystem::path, std::string>> out;
  for (const FloatingDef& f : c.floatings)
    for (const FloatingSeries* s : {&f.linearvel, &f.angularvel, &f.linearforce, &f.angularforce})
      if (!s->file.empty())
        out.emplace_back(std::filesystem::path(doc.path()).parent_path() / s->file, s->file);
  return out;
}

GenerateReport generate_case(const std::string& case_path, const std::string& outdir) {
  Timer timer;
  XmlDoc doc = XmlDoc::load(case_path);
  GenerateReport r;
  r.case_def = read_case(doc);
  const CaseDef& c = r.case_def;

  auto motion_inputs = motion_files(doc);
  for (auto& f : floating_files(c, doc)) motion_inputs.push_back(std::move(f));
  NodeGrid grid(c.lattice, case_path);
  r.lattice_nodes = grid.node_count();
  MainlistResult drawn = run_mainlist(doc, c, grid);
  r.warnings = drawn.warnings;

  GeneratedParticles particles = collect_particles(grid, c);
  r.counts = particles.counts;
  r.blocks = particles.blocks;
  if (particles.counts[static_cast<int>(ParticleType::kFluid)] == 0) {
    throw InputError(doc.where(nullptr), "the case has no fluid particles",
                     "draw a fluid shape (setmkfluid, then drawbox ...) inside the domain");
  }
  r.constants = resolve_constants(c, particles.fluid);
  if (!(r.constants.b > 0)) {
    throw InputError(doc.where(nullptr), "the speed of sound is zero (the fluid has no height)",
                     "give <hswl value=\"...\" auto=\"false\"/> or a fluid with height");
  }
  set_initial_density(particles, grid, c, r.constants);
  r.floatings = measure_floating_bodies(particles, c, c.lattice.dp);
  r.domain = resolve_domain(c.domain, particles.lower, particles.upper, r.constants.h, c.dim());
  for (int a = 0; a < 3; ++a) {
    if (r.domain[0][a] > particles.lower[a] || r.domain[1][a] < particles.upper[a]) {
      throw InputError(doc.where(nullptr),
                       std::string("the simulation domain along ") + "xyz"[a] +
                           " does not contain the particles",
                       "widen <simulationdomain> (posmin/posmax) or use \"default\"");
    }
  }
  // mDBC's ghost nodes and the DEM contact's wall surfaces both come from the normals.
  const bool dem = !c.floatings.empty() && c.parameters.rigid_algorithm == 2;
  if (c.parameters.boundary == 2 || dem) {
    r.mdbc = true;
    r.normals = compute_boundary_normals(particles, grid, c, r.domain, 2.0 * r.constants.h);
  }
  if (c.parameters.boundary == 2) {
    if (r.normals.thin_wall > 0)
      r.warnings.push_back("mDBC: " + std::to_string(r.normals.thin_wall) +
                           " particles of fluid-facing wall layers have fewer than " +
                           std::to_string(r.normals.layers_needed) +
                           " boundary layers behind them (the kernel support, 2h): mDBC gives a "
                           "wall the fluid's pressure and no "
                           "more, so water can be pushed through a thinner wall; draw the walls "
                           "thicker (<layers vdp=\"0,1,2\"/> "
                           "inside each drawbox) or use Boundary 1");
    if (r.normals.moving_slot_nodes > 0) {
      const NormalsReport& w = r.normals;
      char where[160];
      std::snprintf(where, sizeof where, "(%.6g, %.6g, %.6g), %d node%s wide", w.slot_at.x,
                    w.slot_at.y, w.slot_at.z, w.slot_width, w.slot_width == 1 ? "" : "s");
      r.warnings.push_back("mDBC: " + std::to_string(w.moving_slot_nodes) +
                           " lattice nodes open to the fluid lie in slots narrower "
                           "than the kernel support (2h) between the moving mkbound " +
                           std::to_string(w.slot_mkbound[0]) + " and mkbound " +
                           std::to_string(w.slot_mkbound[1]) + ", the first at " + where +
                           ": under mDBC the moving body pumps water through such a slot (to "
                           "behind a paddle); draw the body to "
                           "meet the other boundary (a paddle from the bed up, the bed drawn after "
                           "it so that it keeps its top "
                           "row) or leave a clearance of 2h or more");
    }
  }
  r.particle_bytes = particles.arrays.size() * (8 + 1 + 2 + 24 + 12 + 4 + (r.mdbc ? 12 : 0));
  grid.release();  // the node codes are not needed for writing

  make_directory(outdir);
  const std::string geometry = (std::filesystem::path(outdir) / "geometry").string();
  for (const ShapeOut& s : drawn.shapeouts) {
    make_directory(geometry);
    if (s.actual) {
      write_shapes_vtp(geometry + "/" + s.file + "_Actual.vtp", s.shapes, false);
      r.files.push_back("geometry/" + s.file + "_Actual.vtp");
    }
    if (s.dp) {
      write_shapes_vtp(geometry + "/" + s.file + "_Dp.vtp", s.shapes, true);
      r.files.push_back("geometry/" + s.file + "_Dp.vtp");
    }
  }
  if (r.mdbc) {
    make_directory(geometry);
    write_normals_vtp(geometry + "/Normals.vtp", particles.arrays);
    r.files.push_back("geometry/Normals.vtp");
  }
  write_particle_file((std::filesystem::path(outdir) / "initial.h5").string(), header_for(r, c),
                      particles.arrays, 0);
  r.files.push_back("initial.h5");
  // The motion and series files go with the case (the solver reads them from the run
  // directory).
  for (const auto& [from, name] : motion_inputs) {
    const std::filesystem::path to = std::filesystem::path(outdir) / name;
    make_directory(to.parent_path().string());
    std::ifstream in(from, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw IoError(from.string(), "cannot be read");
    write_file_atomically(to.string(), text.str());
    r.files.push_back(name);
  }
  resolve_into_document(doc, c, r.constants, r.domain);
  write_floating_bodies(doc, r.floatings);
  inline_property_files(doc);
  doc.save((std::filesystem::path(outdir) / "case.xml").string());
  r.files.push_back("case.xml");
  r.seconds = timer.seconds();
  return r;
}

std::string format_report(const GenerateReport& r) {
  std::ostringstream o;
  char line[512];
  const ResolvedConstants& k = r.constants;
  std::uint64_t total = 0;
  for (auto n : r.counts) total += n;
  std::snprintf(line, sizeof line,
                "Case %s: %dD, dp %g, h %.6g, cs %.6g m/s, B %.6g Pa, hswl %.6g m\n",
                r.case_def.path.c_str(), k.dim, k.dp, k.h, k.cs, k.b, k.hswl);
  o << line;
  std::snprintf(
      line, sizeof line, "Particles: %llu (fixed %llu, moving %llu, floating %llu, fluid %llu)\n",
      static_cast<unsigned long long>(total), static_cast<unsigned long long>(r.counts[0]),
      static_cast<unsigned long long>(r.counts[1]), static_cast<unsigned long long>(r.counts[2]),
      static_cast<unsigned long long>(r.counts[3]));
  o << line;
  for (const MkBlock& b : r.blocks) {
    std::snprintf(line, sizeof line, "  %-8s mk%s %-3d (mk %u): %llu particles, ids %llu..%llu\n",
                  particle_type_name(b.type), b.type == ParticleType::kFluid ? "fluid" : "bound",
                  b.mk_local, static_cast<unsigned>(b.mk), static_cast<unsigned long long>(b.count),
                  static_cast<unsigned long long>(b.begin),
                  static_cast<unsigned long long>(b.begin + b.count - 1));
    o << line;
  }
  std::snprintf(line, sizeof line, "Domain: (%.6g, %.6g, %.6g) - (%.6g, %.6g, %.6g)\n",
                r.domain[0].x, r.domain[0].y, r.domain[0].z, r.domain[1].x, r.domain[1].y,
                r.domain[1].z);
  o << line;
  std::snprintf(line, sizeof line, "Mass: fluid %.6g kg, bound %.6g kg; lattice nodes %llu\n",
                k.massfluid, k.massbound, static_cast<unsigned long long>(r.lattice_nodes));
  o << line;
  for (const FloatingBody& b : r.floatings) {
    std::snprintf(line, sizeof line,
                  "Floating mkbound %d: %llu particles, mass %.6g kg (%.6g per particle), centre "
                  "(%.6g, %.6g, %.6g), inertia diagonal (%.6g, %.6g, %.6g) kg m^2\n",
                  b.mkbound, static_cast<unsigned long long>(b.count), b.massbody, b.masspart,
                  b.center.x, b.center.y, b.center.z, b.inertia[0], b.inertia[4], b.inertia[8]);
    o << line;
  }
  if (r.mdbc) {
    std::snprintf(line, sizeof line,
                  "Boundary normals (mDBC, DEM contact): %llu boundary particles (%llu beyond "
                  "reach of the fluid: zero); "
                  "wet lattice nodes %llu\n",
                  static_cast<unsigned long long>(r.normals.with_normal),
                  static_cast<unsigned long long>(r.normals.without),
                  static_cast<unsigned long long>(r.normals.wet_nodes));
    o << line;
  }
  std::snprintf(line, sizeof line,
                "Memory: particle arrays %.1f MB, peak resident %.1f MB; time %.2f s\n",
                r.particle_bytes / 1e6, peak_rss_bytes() / 1e6, r.seconds);
  o << line;
  for (const std::string& w : r.warnings) o << "warning: " << w << "\n";
  return o.str();
}

}  // namespace sph::gencase
