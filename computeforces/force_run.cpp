#include "computeforces/force_run.hpp"

#include <omp.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt64Array.h>

#include <algorithm>
#include <filesystem>

#include "case/case_reader.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_file.hpp"
#include "kernels/tait_eos.hpp"
#include "measuretool/part_list.hpp"
#include "solver/gauges/gauges.hpp"
#include "solver/parallel/pass_executor.hpp"
#include "solver/physics/interactor.hpp"
#include "solver/physics/mdbc.hpp"
#include "vtk/pvd_file.hpp"
#include "vtk/vtp_writer.hpp"

namespace sph::forces {
namespace {

using solver::MaterialTable;
using solver::ParticleState;

constexpr auto kFixed = static_cast<std::uint8_t>(ParticleType::kFixed);
constexpr auto kFloating = static_cast<std::uint8_t>(ParticleType::kFloating);

std::string numbered(long index) {
  char name[64];
  std::snprintf(name, sizeof name, "forces_%04ld.vtp", index);
  return name;
}

/// The target particles of one part with their forces (rows `rows` of `s`).
void write_particle_forces(const std::string& path, const ParticleState& s,
                           const std::vector<float>& ace, const MaterialTable& table,
                           const std::vector<std::uint32_t>& rows) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> force, press;
  force->SetName("force");
  force->SetNumberOfComponents(3);
  press->SetName("press");
  vtkNew<vtkIntArray> mk;
  mk->SetName("mk");
  vtkNew<vtkTypeUInt64Array> id;
  id->SetName("id");
  for (std::uint32_t r : rows) {
    const vtkIdType k = points->InsertNextPoint(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]);
    cells->InsertNextCell(1, &k);
    const solver::Material& m = table[s.material[r]];
    const double f[3] = {m.mass * ace[3 * r], m.mass * ace[3 * r + 1], m.mass * ace[3 * r + 2]};
    force->InsertNextTuple(f);
    press->InsertNextValue(TaitEos{m.rho0, m.b, m.gamma}.pressure(s.rho[r]));
    mk->InsertNextValue(s.mk[r]);
    id->InsertNextValue(s.id[r]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(cells);
  poly->GetPointData()->AddArray(force);
  poly->GetPointData()->AddArray(press);
  poly->GetPointData()->AddArray(mk);
  poly->GetPointData()->AddArray(id);
  write_vtp_atomically(path, poly);
}

}  // namespace

ForceSeries compute_forces(const ForceOptions& o) {
  namespace fs = std::filesystem;
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const std::string case_path = (fs::path(o.rundir) / "case.xml").string();
  const std::string initial_path = (fs::path(o.rundir) / "initial.h5").string();
  if (!fs::exists(case_path))
    throw IoError(case_path,
                  "no case.xml in the run directory; give the run directory that "
                  "gencase made and the solver ran");
  const CaseDef c = read_case_file(case_path);
  const ParticleFileHeader header = read_particle_header(initial_path, IoComm::serial());
  const ResolvedConstants k = resolve_constants(c, FluidExtent{true, 0, 0});
  const Parameters& p = c.parameters;
  if (p.visco_treatment == 2)
    throw InputError({case_path, 0, "parameter ViscoTreatment"},
                     "the case uses laminar + SPS viscosity, whose stress of the step before is "
                     "not in the parts, so the loads cannot be recomputed from them",
                     "put a <force> gauge in the case's <special><gauges>: the solver computes "
                     "it during the run");
  const bool mdbc = p.boundary == 2;
  if (mdbc && (header.counts[1] > 0 || header.counts[2] > 0))
    throw InputError({case_path, 0, "parameter Boundary"},
                     "the case uses mDBC with moving or floating boundaries, whose normals turn "
                     "with them and are not in the parts",
                     "put a <force> gauge in the case's <special><gauges>: the solver computes "
                     "it during the run");
  ForceSeries series;
  series.dim = k.dim;
  const std::string problem =
      solver::parse_mkbound_list(o.mkbound, c.mkfluid_count, series.mkbound);
  if (!problem.empty())
    throw InputError({"--mkbound '" + o.mkbound + "'", 0, ""}, problem,
                     "give comma-separated mkbound values and ranges, lowest first, such as 1,3-5");
  solver::LoadTarget target;
  for (int m : series.mkbound)
    target.mk.push_back(static_cast<std::uint16_t>(m + c.mkfluid_count + 1));
  target.point = o.point;
  if (k.dim == 2) target.point.y = 0;

  // The solver's loop for the case; the targets' particles get materials of their own,
  // accelerated, with the masses the run gives them (a floating body's masspart).
  std::unique_ptr<solver::Interactor> interactor = solver::make_interactor(c, k);
  MaterialTable& table = interactor->materials();  // the standard materials
  const CellGrid grid = solver::interaction_grid(c, k);
  const solver::MdbcSettings ms = solver::MdbcSettings::of(c, k, header.dp);
  // mDBC: the fixed walls' normals, by id, from initial.h5 (they do not move).
  std::vector<float> normal_of_id;
  if (mdbc) {
    const ParticleArrays initial = read_particle_file(initial_path);
    if (initial.normal.size() != 3 * initial.size())
      throw IoError(initial_path,
                    "the case asks for mDBC but the file holds no normals: run "
                    "gencase again on the case");
    std::uint64_t top = 0;
    for (std::uint64_t id : initial.id) top = std::max(top, id);
    normal_of_id.assign(3 * (top + 1), 0.0f);
    for (std::size_t r = 0; r < initial.size(); ++r)
      std::copy_n(initial.normal.data() + 3 * r, 3, normal_of_id.data() + 3 * initial.id[r]);
  }

  const std::vector<measure::PartFile> parts = measure::select_parts(o.rundir, o.first, o.last);
  if (!o.vtk_dir.empty()) {
    std::error_code ec;
    fs::create_directories(o.vtk_dir, ec);
    if (ec) throw IoError(o.vtk_dir, "cannot create the --vtk folder: " + ec.message());
  }
  const solver::Ranks one = solver::Ranks::of(IoComm::serial());
  bool materials_set = false;
  for (const measure::PartFile& part : parts) {
    ParticleFileHeader h;
    ParticleState s = solver::state_from_arrays(read_particle_file(part.path, &h));
    if (!materials_set) {
      // Each target mk's particle type, from the first part; every one must have particles.
      for (std::uint16_t mk : target.mk) {
        int type = -1;
        for (std::size_t r = 0; r < s.owned && type < 0; ++r)
          if (s.mk[r] == mk) type = s.type[r];
        if (type < 0)
          throw InputError({"--mkbound '" + o.mkbound + "'", 0, ""},
                           "no particle of " + part.path + " has mkbound " +
                               std::to_string(mk - c.mkfluid_count - 1),
                           "name the mkbound of a wall, a moving body or a floating body of the "
                           "case");
        solver::Material m = table[static_cast<std::size_t>(type)];
        m.name += " mk " + std::to_string(mk);
        if (type == kFloating)
          for (const FloatingDef& f : c.floatings)
            if (f.mkbound + c.mkfluid_count + 1 == mk && f.masspart) m.mass = *f.masspart;
        m.accelerated = true;
        table.assign_mk(mk, table.add(m));
      }
      materials_set = true;
    }
    table.assign(s);
    if (mdbc) {
      s.set_has(solver::Field::normal, true);
      s.normal.assign(3 * s.owned, 0.0f);
      for (std::size_t r = 0; r < s.owned; ++r)
        if (s.type[r] == kFixed && 3 * s.id[r] + 2 < normal_of_id.size())
          std::copy_n(normal_of_id.data() + 3 * s.id[r], 3, s.normal.data() + 3 * r);
    }
    // The step's sort: (cell, id) over the global grid, as one rank of the run sorts.
    CellList cells;
    cells.build(solver::bounding_grid(grid, s.pos), s.pos, s.id);
    s.permute(cells.order());
    std::vector<std::uint32_t> rows;  // the targets' rows
    for (std::size_t r = 0; r < s.owned; ++r)
      if (std::binary_search(target.mk.begin(), target.mk.end(), s.mk[r]))
        rows.push_back(static_cast<std::uint32_t>(r));
    if (mdbc) {
      // The correction the run applies before the first pass (the targets' rows are the ones
      // whose density the loads read), then the no-penetration condition on the fluid.
      solver::mdbc_correct(s, cells, {}, rows, ms);
      if (p.no_penetration == 1) {
        ScratchArena scratch;
        solver::mdbc_no_penetration(s, cells, {}, {}, ms, false, scratch);
      }
    }
    solver::Derivatives d;
    d.with_shift = p.shifting != 0;
    interactor->compute(s, cells, d, nullptr);
    const std::vector<solver::WallLoad> loads = solver::sum_wall_loads(
        s, d.ace, table, std::span<const solver::LoadTarget>(&target, 1), one);
    series.rows.push_back({part.index, h.time, loads[0]});
    if (!o.vtk_dir.empty())
      write_particle_forces((fs::path(o.vtk_dir) / numbered(part.index)).string(), s, d.ace, table,
                            rows);
  }
  if (!o.vtk_dir.empty()) {
    std::vector<PvdEntry> entries;
    for (const ForceRow& r : series.rows) entries.push_back({numbered(r.part), r.time});
    write_file_atomically((fs::path(o.vtk_dir) / "forces.pvd").string(), pvd_text(entries));
  }
  return series;
}

std::string force_csv(const ForceSeries& s) {
  solver::GaugeDef g;
  g.kind = solver::GaugeDef::Kind::kForce;
  std::string text = solver::GaugeSet::header(g, s.dim) + "\n";
  for (const ForceRow& r : s.rows) text += solver::force_gauge_row(r.time, r.load) + "\n";
  return text;
}

}  // namespace sph::forces
