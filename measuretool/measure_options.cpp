#include "measuretool/measure_options.hpp"

#include <filesystem>
#include <set>

#include "core/error.hpp"

namespace sph::measure {

namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::string field;
  for (const char c : text) {
    if (c == ',') {
      out.push_back(field);
      field.clear();
    } else if (c != ' ') {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

/// The folder a file will be written in must exist.
void check_parent_folder(const std::string& file, const std::string& option) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(file).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw IoError(file, "the folder " + parent.string() + " for " + option +
                            " does not exist: create it or write elsewhere");
  }
  if (fs::is_directory(file, ec)) {
    throw IoError(file, option + " names a folder, not a file");
  }
}

}  // namespace

VarSet parse_vars(const std::string& text) {
  VarSet v;
  for (const std::string& name : split_commas(text)) {
    if (name == "vel") {
      v.vel = true;
    } else if (name == "rho") {
      v.rho = true;
    } else if (name == "press") {
      v.press = true;
    } else if (name == "mass") {
      v.mass = true;
    } else if (name == "kcorr") {
      v.kcorr = true;
    } else if (name == "all") {
      v = {true, true, true, true, true};
    } else {
      throw InputError(
          {"--vars '" + text + "'", 0, ""},
          name.empty() ? std::string("empty variable name") : "unknown variable '" + name + "'",
          "the variables are vel, rho, press, mass, kcorr (or all), "
          "comma-separated, e.g. --vars vel,press");
    }
  }
  return v;
}

TypeMask parse_types(const std::string& text) {
  TypeMask mask = 0;
  for (const std::string& name : split_commas(text)) {
    if (name == "fluid") {
      mask |= kFluidTypes;
    } else if (name == "bound") {
      mask |= kBoundaryTypes;
    } else if (name == "fixed") {
      mask |= TypeMask{1} << 0;
    } else if (name == "moving") {
      mask |= TypeMask{1} << 1;
    } else if (name == "floating") {
      mask |= TypeMask{1} << 2;
    } else if (name == "all") {
      mask |= kAllTypes;
    } else {
      throw InputError(
          {"--types '" + text + "'", 0, ""},
          name.empty() ? std::string("empty type name") : "unknown particle type '" + name + "'",
          "the types are fluid, bound (= fixed,moving,floating), fixed, moving, "
          "floating and all, comma-separated, e.g. --types fluid,floating");
    }
  }
  return mask;
}

void check_options(const MeasureOptions& o) {
  const SourceLocation cli{"command line", 0, ""};
  if (!o.bodies_plot.empty()) check_parent_folder(o.bodies_plot, "--bodies-plot");
  const bool series =
      !o.points.empty() || !o.swl.empty() || !o.maxz.empty() || !o.flow.empty() || !o.runup.empty();
  const bool measures = series || !o.grid.empty();
  if (!o.grid.empty() && o.grid_out.empty())
    throw InputError({"--grid", 0, ""}, "the grid's files need a folder",
                     "give --grid-out DIR (grid_NNNN.vti, grid_NNNN.h5, grid.pvd go there)");
  if (o.grid.empty() && (!o.grid_out.empty() || o.iso_level >= 0))
    throw InputError({o.grid_out.empty() ? "--isosurface" : "--grid-out", 0, ""},
                     "is for a grid, and no --grid is given",
                     "give --grid x0,y0,z0:x1,y1,z1:spacing");
  if (o.iso_level >= 0 && !(o.iso_level > 0 && o.iso_level < 1))
    throw InputError({"--isosurface", 0, ""}, "the kernel sum's level must be in (0, 1)",
                     "0.5 is the free surface (half the kernel in the water)");
  if (!o.bodies_plot.empty() && !measures) {
    if (!o.csv.empty() || !o.vtk_dir.empty() || !o.plot.empty())
      throw InputError(
          cli, "--csv, --vtk and --plot write what points and lines measure: none given",
          "give points (--point, --line, --points) or --swl lines, or only --bodies-plot");
    return;  // only the bodies' plot: nothing is measured
  }
  if (!measures) {
    throw InputError(cli, "nothing to measure",
                     "give points (--points FILE, --point x,y,z, --line "
                     "x0,y0,z0:x1,y1,z1:n), free-surface lines (--swl "
                     "NAME=x0,y0,z0:x1,y1,z1), columns (--maxz), sections (--flow), or "
                     "--bodies-plot FILE.png for the floating bodies");
  }
  if ((!o.points.empty() || !o.grid.empty()) && !o.vars.any()) {
    throw InputError(cli, "--vars selects no variable", "e.g. --vars vel,press");
  }
  // (the grid alone: its folder is its output)
  if (series && o.csv.empty() && o.vtk_dir.empty() && o.plot.empty()) {
    throw InputError(cli, "nothing to write",
                     "give --csv FILE (the time series) and/or --vtk DIR, --plot FILE.png");
  }
  if (!(o.kclimit >= 0)) {
    throw InputError({"--kclimit", 0, ""}, "must be a number >= 0", "0.5 is usual");
  }
  if (o.types == 0) throw InputError({"--types", 0, ""}, "selects no particle type", "");
  if (o.swl_coef < 0 || o.swl_coef >= 1) {
    throw InputError({"--swl-coef", 0, ""}, "must be in (0, 1)",
                     "leave it out for 0.5 in 3D and 0.4 in 2D (DualSPHysics)");
  }
  if (o.first && o.last && *o.first > *o.last) {
    throw InputError(
        {"--first/--last", 0, ""},
        "--first " + std::to_string(*o.first) + " is after --last " + std::to_string(*o.last),
        "give --first <= --last");
  }
  std::set<std::string> names;
  const auto unique = [&](const std::string& option, const std::string& name) {
    if (!names.insert(name).second)
      throw InputError(
          {option + " " + name, 0, ""}, "the name is used twice",
          "give each line, column and section (--swl, --maxz, --runup, --flow) its own name");
  };
  for (const SwlSpec& s : o.swl) unique("--swl", s.name);
  for (const MaxzSpec& s : o.maxz) unique("--maxz", s.name);
  for (const FlowSpec& s : o.flow) unique("--flow", s.name);
  for (const RunupSpec& s : o.runup) unique("--runup", s.name);
  if (!o.csv.empty()) check_parent_folder(o.csv, "--csv");
  if (!o.plot.empty()) check_parent_folder(o.plot, "--plot");
  if (!o.vtk_dir.empty()) {
    std::error_code ec;
    std::filesystem::path dir(o.vtk_dir);
    if (dir.filename().empty()) dir = dir.parent_path();  // "out/vtk/"
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
      throw IoError(o.vtk_dir, "--vtk names a file, not a folder");
    }
    if (dir.has_parent_path() && !std::filesystem::is_directory(dir.parent_path(), ec)) {
      throw IoError(o.vtk_dir, "the folder " + dir.parent_path().string() +
                                   " for --vtk does not exist: create it or write elsewhere");
    }
  }
}

}  // namespace sph::measure
