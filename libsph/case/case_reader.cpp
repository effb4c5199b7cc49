#include "case/case_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "case/case_schema.hpp"
#include "case/parameter_table.hpp"

namespace sph {
namespace {

/// <name value="..." auto="..."/>: automatic when auto is true or the element is absent.
AutoValue read_auto(const XmlDoc& doc, const XmlElement* parent, const char* name) {
  AutoValue v;
  const XmlElement* e = optional_child(doc, parent, name);
  if (!e) return v;
  check_attributes(doc, e, {"value", "auto"});
  v.automatic = attr_bool_or(doc, e, "auto", false);
  if (!v.automatic) v.value = attr_double(doc, e, "value");
  return v;
}

std::optional<double> read_optional(const XmlDoc& doc, const XmlElement* parent, const char* name) {
  const AutoValue v = read_auto(doc, parent, name);
  if (v.automatic) return std::nullopt;
  return v.value;
}

double read_value(const XmlDoc& doc, const XmlElement* parent, const char* name, double fallback) {
  const XmlElement* e = optional_child(doc, parent, name);
  if (e) check_attributes(doc, e, {"value"});
  return e ? attr_double(doc, e, "value") : fallback;
}

void require_positive(const XmlDoc& doc, const XmlElement* e, const char* what, double v) {
  if (!(v > 0)) {
    doc.fail(e, std::string(what) + " = " + format_double(v) + " must be positive",
             "give a value above zero");
  }
}

Constants read_constants(const XmlDoc& doc, const XmlElement* cdef) {
  Constants c;
  if (const XmlElement* lat = optional_child(doc, cdef, "lattice")) {
    check_attributes(doc, lat, {"bound", "fluid"});
    c.lattice_bound = static_cast<int>(attr_int_or(doc, lat, "bound", 1));
    c.lattice_fluid = static_cast<int>(attr_int_or(doc, lat, "fluid", 1));
    if (c.lattice_bound != 1 || c.lattice_fluid != 1) {
      const bool known = (c.lattice_bound == 1 || c.lattice_bound == 2) &&
                         (c.lattice_fluid == 1 || c.lattice_fluid == 2);
      doc.fail(lat,
               known ? "the staggered lattice (2) is not supported yet"
                     : "lattice types are 1 (simple cubic) or 2 (staggered)",
               "use <lattice bound=\"1\" fluid=\"1\"/>");
    }
  }
  if (const XmlElement* g = optional_child(doc, cdef, "gravity")) {
    check_attributes(doc, g, {"x", "y", "z"});
    c.gravity = attr_vec3(doc, g);
  }
  c.rhop0 = read_value(doc, cdef, "rhop0", c.rhop0);
  c.gamma = read_value(doc, cdef, "gamma", c.gamma);
  c.cflnumber = read_value(doc, cdef, "cflnumber", c.cflnumber);
  c.coefsound = read_value(doc, cdef, "coefsound", c.coefsound);
  require_positive(doc, cdef, "rhop0", c.rhop0);
  require_positive(doc, cdef, "gamma", c.gamma);
  require_positive(doc, cdef, "cflnumber", c.cflnumber);
  if (c.cflnumber > 1) {
    doc.fail(optional_child(doc, cdef, "cflnumber"),
             "cflnumber " + format_double(c.cflnumber) + " is above 1",
             "use a Courant number in (0, 1], typically 0.2");
  }
  require_positive(doc, cdef, "coefsound", c.coefsound);
  if (const XmlElement* rg = optional_child(doc, cdef, "rhopgradient")) {
    check_attributes(doc, rg, {"value"});
    const long long v = attr_int(doc, rg, "value");
    if (v < 1 || v > 3)
      doc.fail(rg, "rhopgradient must be 1, 2 or 3", "2 is the hydrostatic water column");
    c.rhopgradient = static_cast<int>(v);
  }
  c.hswl = read_auto(doc, cdef, "hswl");
  c.speedsystem = read_auto(doc, cdef, "speedsystem");
  c.speedsound = read_auto(doc, cdef, "speedsound");
  c.coefh = read_optional(doc, cdef, "coefh");
  c.hdp = read_optional(doc, cdef, "hdp");
  const XmlElement* coefh_e = optional_child(doc, cdef, "coefh");
  const XmlElement* hdp_e = optional_child(doc, cdef, "hdp");
  if (c.coefh && c.hdp) {
    doc.fail(hdp_e, "both <coefh> and <hdp> give the smoothing length", "keep one of them");
  }
  c.h = read_optional(doc, cdef, "h");
  if (!c.coefh && !c.hdp && !c.h) {
    doc.fail(cdef, "the smoothing length is not given",
             "add <coefh value=\"1.2\"/> or <hdp value=\"1.5\"/>");
  }
  if (c.coefh) require_positive(doc, coefh_e, "coefh", *c.coefh);
  if (c.hdp) require_positive(doc, hdp_e, "hdp", *c.hdp);
  c.b = read_optional(doc, cdef, "b");
  c.massbound = read_optional(doc, cdef, "massbound");
  c.massfluid = read_optional(doc, cdef, "massfluid");
  return c;
}

LatticeDefinition read_definition(const XmlDoc& doc, const XmlElement* def) {
  LatticeDefinition d;
  check_attributes(doc, def, {"dp"});
  d.dp = attr_double(doc, def, "dp");
  if (!(d.dp > 0))
    doc.fail(def, "dp = " + format_double(d.dp) + " must be positive",
             "set dp to the particle spacing, e.g. dp=\"0.01\"");
  const XmlElement* pmin = required_child(doc, def, "pointmin");
  const XmlElement* pmax = required_child(doc, def, "pointmax");
  d.pointmin = attr_vec3(doc, pmin);
  d.pointmax = attr_vec3(doc, pmax);
  const XmlElement* pref = optional_child(doc, def, "pointref");
  for (const XmlElement* p : {pmin, pmax, pref}) {
    if (p) check_attributes(doc, p, {"x", "y", "z"});
  }
  d.pointref = pref ? attr_vec3(doc, pref) : d.pointmin;
  const char* axis = "xyz";
  for (int i = 0; i < 3; ++i) {
    if (d.pointmin[i] > d.pointmax[i]) {
      doc.fail(pmax,
               std::string("pointmax ") + axis[i] + "=" + format_double(d.pointmax[i]) +
                   " is below pointmin " + axis[i] + "=" + format_double(d.pointmin[i]),
               "swap the two points or correct the value");
    }
  }
  if (d.pointmin.x == d.pointmax.x || d.pointmin.z == d.pointmax.z) {
    doc.fail(pmax, "the domain is flat in x or z",
             "only y may be flat (a 2D case in the x-z plane)");
  }
  return d;
}

DomainValue parse_domain_value(const XmlDoc& doc, const XmlElement* e, const char* axis) {
  DomainValue v;
  if (!has_attr(e, axis)) return v;  // missing: default
  std::string text;                  // spaces dropped and lower-cased, as DualSPHysics reads it
  for (const char ch : std::string(e->Attribute(axis))) {
    if (!std::isspace(static_cast<unsigned char>(ch))) {
      text += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
  }
  auto bad = [&]() {
    doc.fail(e, std::string("value ") + axis + "=\"" + e->Attribute(axis) + "\" is not understood",
             "use a number, \"default\", \"default+0.1\" or \"default+10%\"");
  };
  if (text.rfind("default", 0) != 0) {
    v.relative = false;
    if (!parse_double(text, v.absolute)) bad();
    return v;
  }
  std::string rest = text.substr(7);
  if (rest.empty()) return v;
  if (rest[0] != '+' && rest[0] != '-') bad();
  const double sign = rest[0] == '-' ? -1 : 1;
  rest = rest.substr(1);
  if (!rest.empty() && rest.back() == '%') {
    v.percent = true;
    rest.pop_back();
  }
  double amount = 0;
  if (!parse_double(rest, amount) || amount < 0) bad();
  v.offset = sign * (v.percent ? amount / 100.0 : amount);
  return v;
}

SimulationDomain read_domain(const XmlDoc& doc, const XmlElement* sd) {
  SimulationDomain d;
  if (!sd) return d;
  const char* axes[3] = {"x", "y", "z"};
  const XmlElement* pmin = optional_child(doc, sd, "posmin");
  const XmlElement* pmax = optional_child(doc, sd, "posmax");
  for (const XmlElement* p : {pmin, pmax}) {
    if (p) check_attributes(doc, p, {"x", "y", "z"});
  }
  for (int i = 0; i < 3; ++i) {
    if (pmin) d.posmin[i] = parse_domain_value(doc, pmin, axes[i]);
    if (pmax) d.posmax[i] = parse_domain_value(doc, pmax, axes[i]);
    // The sign says the domain grows: "default - X" for posmin, "default + X" for posmax.
    if (d.posmin[i].relative && d.posmin[i].offset > 0) {
      doc.fail(pmin,
               std::string("posmin ") + axes[i] + " = \"" + pmin->Attribute(axes[i]) +
                   "\" would shrink the domain below the particles",
               "write \"default - ...\" to widen it");
    }
    if (d.posmax[i].relative && d.posmax[i].offset < 0) {
      doc.fail(pmax,
               std::string("posmax ") + axes[i] + " = \"" + pmax->Attribute(axes[i]) +
                   "\" would shrink the domain below the particles",
               "write \"default + ...\" to widen it");
    }
  }
  return d;
}

std::vector<MotionObject> read_motion_objects(const XmlDoc& doc, const XmlElement* motion,
                                              int mkbound_count) {
  std::vector<MotionObject> out;
  if (!motion) return out;
  for (const XmlElement* o : active_children(motion)) {
    MotionObject m;
    check_attributes(doc, o, {"ref"});
    m.mkbound = static_cast<int>(attr_int(doc, o, "ref"));
    m.line = o->GetLineNum();
    if (m.mkbound < 0 || m.mkbound >= mkbound_count) {
      doc.fail(o, "objreal ref=" + std::to_string(m.mkbound) + " is not a boundary mk",
               "use an mkbound from 0 to " + std::to_string(mkbound_count - 1));
    }
    for (const MotionObject& prev : out) {
      if (prev.mkbound == m.mkbound) {
        doc.fail(o, "mkbound " + std::to_string(m.mkbound) + " has two <objreal>",
                 "merge them (the other is at line " + std::to_string(prev.line) + ")");
      }
    }
    out.push_back(m);
  }
  return out;
}

/// <inertia x y z/> (diagonal), or <inertiafull v11=".." .. v33=".."/> (row-major, symmetric),
/// checked positive definite.
std::optional<std::array<double, 9>> read_inertia(const XmlDoc& doc, const XmlElement* f) {
  const XmlElement* diag = optional_child(doc, f, "inertia");
  const XmlElement* full = optional_child(doc, f, "inertiafull");
  if (diag && full) doc.fail(full, "both <inertia> and <inertiafull> are given", "keep one");
  if (!diag && !full) return std::nullopt;
  std::array<double, 9> m{};
  if (diag) {
    check_attributes(doc, diag, {"x", "y", "z", "comment", "units_comment"});
    const Vec3 v = attr_vec3(doc, diag);
    m = {v.x, 0, 0, 0, v.y, 0, 0, 0, v.z};
  } else {
    check_attributes(doc, full,
                     {"v11", "v12", "v13", "v21", "v22", "v23", "v31", "v32", "v33", "comment",
                      "units_comment"});
    const char* names[9] = {"v11", "v12", "v13", "v21", "v22", "v23", "v31", "v32", "v33"};
    for (int k = 0; k < 9; ++k) m[k] = attr_double(doc, full, names[k]);
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (m[3 * i + j] != m[3 * j + i])
          doc.fail(full,
                   "the inertia tensor is not symmetric (v" + std::to_string(i + 1) +
                       std::to_string(j + 1) + " differs from v" + std::to_string(j + 1) +
                       std::to_string(i + 1) + ")",
                   "give a symmetric tensor about the centre of mass, in kg m^2");
  }
  // Sylvester's criterion: the leading minors are positive.
  const double d1 = m[0], d2 = m[0] * m[4] - m[1] * m[3];
  const double d3 = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                    m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (!(d1 > 0 && d2 > 0 && d3 > 0))
    doc.fail(diag ? diag : full, "the inertia tensor is not positive definite",
             "give the body's moments of inertia about its centre of mass (kg m^2, all "
             "positive), or leave the element out for gencase to compute them from the particles");
  return m;
}

std::array<int, 3> read_dof(const XmlDoc& doc, const XmlElement* f, const char* name) {
  std::array<int, 3> dof{1, 1, 1};
  const XmlElement* e = optional_child(doc, f, name);
  if (!e) return dof;
  check_attributes(doc, e, {"x", "y", "z", "comment"});
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!has_attr(e, axes[i])) continue;
    const long long v = attr_int(doc, e, axes[i]);
    if (v != 0 && v != 1)
      doc.fail(e,
               std::string("<") + name + "> " + axes[i] + "=\"" + e->Attribute(axes[i]) +
                   "\" is not a mask",
               "use 1 (free) or 0 (fixed)");
    dof[i] = static_cast<int>(v);
  }
  return dof;
}

/// The three components of `e` (x, y, z attributes; "none" or absent: not given).
std::array<std::optional<double>, 3> read_components(const XmlDoc& doc, const XmlElement* e) {
  std::array<std::optional<double>, 3> v{};
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (has_attr(e, axes[i]) && attr_string(doc, e, axes[i]) != "none")
      v[static_cast<std::size_t>(i)] = attr_double(doc, e, axes[i]);
  return v;
}

/// The rows of a floating series file: time, x, y, z per line (spaces, tabs, commas or
/// semicolons between them; lines before the first numeric one are headers).
void read_series_file(const XmlDoc& doc, const XmlElement* e, FloatingSeries& s) {
  const std::string name = attr_string(doc, e, "file");
  bool up = false;
  for (const auto& part : std::filesystem::path(name)) up = up || part == "..";
  if (std::filesystem::path(name).is_absolute() || up)
    doc.fail(e, "file=\"" + name + "\" is not a path below the case's folder",
             "put the file next to the case XML (or in a folder below it) and name it so");
  const std::filesystem::path path = std::filesystem::path(doc.path()).parent_path() / name;
  std::ifstream in(path);
  if (!in)
    doc.fail(e, "the time series file " + path.string() + " cannot be read",
             "put it next to the case XML (gencase copies it into the run directory)");
  s.file = name;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> fields = split_fields(line);
    if (fields.empty()) continue;
    std::array<double, 4> v{};
    bool numeric = fields.size() >= 4;
    for (std::size_t k = 0; numeric && k < 4; ++k) numeric = parse_double(fields[k], v[k]);
    const std::string where = path.string() + ":" + std::to_string(number);
    if (!numeric) {
      double first = 0;
      if (s.time.empty() && !parse_double(fields[0], first)) continue;  // a header
      doc.fail(e, where + " is not a line of four numbers (time, x, y, z)",
               "give the time and the three components on each line after the header");
    }
    if (!s.time.empty() && v[0] < s.time.back())
      doc.fail(e, where + ": time " + format_double(v[0]) + " is before the line above's",
               "sort the file by time (two lines at one time make a jump)");
    s.time.push_back(v[0]);
    s.value.push_back({v[1], v[2], v[3]});
  }
  if (s.time.empty())
    doc.fail(e, "the time series file " + path.string() + " holds no line of numbers",
             "give time, x, y, z per line");
}

/// <NAME x=".." z=".."/> (a constant: the components given), <NAME file="F.csv"/> or rows
/// <NAME><ROW time=".." x=".." y=".." z=".."/>...</NAME> (DualSPHysics 5.x's forms).
FloatingSeries read_series(const XmlDoc& doc, const XmlElement* f, const char* name,
                           const char* row) {
  FloatingSeries s;
  const XmlElement* e = optional_child(doc, f, name);
  if (!e) return s;
  check_attributes(doc, e, {"x", "y", "z", "file", "comment", "units_comment"});
  const std::vector<const XmlElement*> rows = active_children(e);
  const bool constant = has_attr(e, "x") || has_attr(e, "y") || has_attr(e, "z");
  if (int(!rows.empty()) + int(has_attr(e, "file")) + int(constant) > 1)
    doc.fail(e, std::string("<") + name + "> mixes forms",
             std::string("give constant x, y, z attributes, a file=\"..\", or <") + row +
                 " time=\"..\" x y z/> rows: one of them");
  if (has_attr(e, "file")) {
    read_series_file(doc, e, s);
  } else if (!rows.empty()) {
    for (const XmlElement* r : rows) {
      if (std::string(r->Name()) != row)
        doc.fail(r, "<" + std::string(r->Name()) + "> inside <" + name + "> is not supported",
                 std::string("give the series as <") + row + " time=\"..\" x y z/> rows");
      check_attributes(doc, r, {"time", "x", "y", "z", "comment"});
      const double t = attr_double(doc, r, "time");
      if (!s.time.empty() && t < s.time.back())
        doc.fail(r, "time " + format_double(t) + " is before the row above's",
                 "sort the rows by time (two rows at one time make a jump)");
      s.time.push_back(t);
      s.value.push_back(read_components(doc, r));
    }
  } else if (constant) {
    s.time.push_back(0);
    s.value.push_back(read_components(doc, e));
  }
  return s;
}

/// <NAME x y z/>: a constant vector (absent components 0).
Vec3 read_constant_vec(const XmlDoc& doc, const XmlElement* f, const char* name) {
  const XmlElement* e = optional_child(doc, f, name);
  if (!e) return {};
  if (!active_children(e).empty())
    doc.fail(active_children(e).front(), std::string("<") + name + "> takes no children",
             "give its components as attributes x, y, z");
  check_attributes(doc, e, {"x", "y", "z", "comment", "units_comment"});
  const auto c = read_components(doc, e);
  return {c[0].value_or(0), c[1].value_or(0), c[2].value_or(0)};
}

std::optional<double> read_positive_value(const XmlDoc& doc, const XmlElement* f,
                                          const char* name) {
  const XmlElement* e = optional_child(doc, f, name);
  if (!e) return std::nullopt;
  check_attributes(doc, e, {"value", "comment", "units_comment"});
  const double v = attr_double(doc, e, "value");
  if (!(v > 0) || !std::isfinite(v))
    doc.fail(e, std::string("<") + name + "> value " + format_double(v) + " must be positive",
             "give the body's mass in kg (or leave it out: gencase computes it)");
  return v;
}

std::vector<FloatingDef> read_floatings(const XmlDoc& doc, const XmlElement* floatings,
                                        const CaseDef& c) {
  std::vector<FloatingDef> out;
  if (!floatings) return out;
  for (const XmlElement* e : active_children(floatings)) {
    if (std::string(e->Name()) != "floating")
      doc.fail(e, "<" + std::string(e->Name()) + "> inside <floatings> is not supported",
               "write one <floating mkbound=\"..\"> per body");
    check_attributes(doc, e, {"mkbound", "rhopbody", "relativeweight", "property", "comment"});
    for (const XmlElement* child : active_children(e)) {
      static const std::set<std::string> known = {
          "massbody",       "masspart",    "center",       "inertia",       "inertiafull",
          "translationDOF", "rotationDOF", "linearvelini", "angularvelini", "linearvel",
          "angularvel",     "linearforce", "angularforce"};
      if (!known.count(child->Name()))
        doc.fail(child, "<" + std::string(child->Name()) + "> inside <floating> is not supported",
                 "see docs/CASE_XML.md, \"Floating bodies\", for the elements read");
    }
    FloatingDef f;
    f.line = e->GetLineNum();
    f.mkbound = static_cast<int>(attr_int(doc, e, "mkbound"));
    if (f.mkbound < 0 || f.mkbound >= c.mkbound_count)
      doc.fail(e, "floating mkbound=" + std::to_string(f.mkbound) + " is not a boundary mk",
               "use an mkbound from 0 to " + std::to_string(c.mkbound_count - 1) +
                   " (a floating body is made of boundary particles)");
    for (const FloatingDef& prev : out)
      if (prev.mkbound == f.mkbound)
        doc.fail(e, "mkbound " + std::to_string(f.mkbound) + " has two <floating>",
                 "keep one (the other is at line " + std::to_string(prev.line) + ")");
    if (c.is_moving_bound(f.mkbound))
      doc.fail(e, "mkbound " + std::to_string(f.mkbound) + " is both floating and in <motion>",
               "a body either moves as prescribed or with the water: remove one");
    if (has_attr(e, "rhopbody")) {
      f.rhopbody = attr_double(doc, e, "rhopbody");
      if (!(*f.rhopbody > 0) || !std::isfinite(*f.rhopbody))
        doc.fail(e, "rhopbody " + format_double(*f.rhopbody) + " must be positive",
                 "give the body's density in kg/m^3");
    }
    if (has_attr(e, "relativeweight")) {
      const double w = attr_double(doc, e, "relativeweight");
      if (f.rhopbody)
        doc.fail(e,
                 "floating mkbound=" + std::to_string(f.mkbound) +
                     " has both rhopbody and relativeweight",
                 "keep one: relativeweight is the body's density over rhop0");
      if (!(w > 0) || !std::isfinite(w))
        doc.fail(e, "relativeweight " + format_double(w) + " must be positive",
                 "give the body's density as a fraction of rhop0 (0.5 floats half submerged)");
      f.rhopbody = w * c.constants.rhop0;
    }
    if (has_attr(e, "property")) f.property = attr_string(doc, e, "property");
    f.massbody = read_positive_value(doc, e, "massbody");
    f.masspart = read_positive_value(doc, e, "masspart");
    if (!f.rhopbody && !f.massbody && !f.masspart)
      doc.fail(e, "floating mkbound=" + std::to_string(f.mkbound) + " has no mass",
               "give rhopbody=\"..\" (kg/m^3), relativeweight=\"..\" (density over rhop0) or "
               "<massbody value=\"..\"/> (kg)");
    if (const XmlElement* ce = optional_child(doc, e, "center")) {
      check_attributes(doc, ce, {"x", "y", "z", "comment", "units_comment"});
      f.center = attr_vec3(doc, ce);
    }
    f.inertia = read_inertia(doc, e);
    f.translation_dof = read_dof(doc, e, "translationDOF");
    f.rotation_dof = read_dof(doc, e, "rotationDOF");
    f.linearvelini = read_constant_vec(doc, e, "linearvelini");
    f.angularvelini = read_constant_vec(doc, e, "angularvelini");
    f.linearvel = read_series(doc, e, "linearvel", "vel");
    f.angularvel = read_series(doc, e, "angularvel", "vel");
    f.linearforce = read_series(doc, e, "linearforce", "force");
    f.angularforce = read_series(doc, e, "angularforce", "force");
    out.push_back(f);
  }
  return out;
}

/// "0-1", "3", "2,5-7": the mkbound values of a link.
std::vector<int> parse_mk_list(const XmlDoc& doc, const XmlElement* e, const std::string& text,
                               int mkbound_count) {
  std::vector<int> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, comma - from);
    const std::size_t dash = item.find('-', 1);
    long long a = 0, b = 0;
    const bool ok = dash == std::string::npos
                        ? parse_int(item, a) && (b = a, true)
                        : parse_int(item.substr(0, dash), a) && parse_int(item.substr(dash + 1), b);
    if (!ok || a < 0 || b < a || b >= mkbound_count)
      doc.fail(e, "mkbound=\"" + text + "\" is not a list of boundary mk",
               "write mkbound values from 0 to " + std::to_string(mkbound_count - 1) +
                   " as \"2\", \"0-3\" or \"0-1,5\"");
    for (long long k = a; k <= b; ++k) out.push_back(static_cast<int>(k));
    from = comma + 1;
  }
  return out;
}

/// One <property name>: Young_Modulus, PoissonRatio, Restitution_Coefficient, Kfric.
ContactMaterial read_contact_material(const XmlDoc& doc, const XmlElement* p) {
  check_attributes(doc, p, {"name", "comment"});
  ContactMaterial m;
  m.name = attr_string(doc, p, "name");
  m.file = doc.path();
  m.line = p->GetLineNum();
  for (const XmlElement* c : active_children(p)) {
    const std::string name = c->Name();
    if (name != "Young_Modulus" && name != "PoissonRatio" && name != "Restitution_Coefficient" &&
        name != "Kfric")
      doc.fail(c, "<" + name + "> in a contact material is not supported",
               "a property holds <Young_Modulus>, <PoissonRatio>, <Restitution_Coefficient> and "
               "<Kfric>");
  }
  const auto value = [&](const char* name, double lo, double hi, const char* what,
                         bool lo_allowed = false) {
    const XmlElement* e = optional_child(doc, p, name);
    if (!e)
      doc.fail(p, "property \"" + m.name + "\" has no <" + name + ">",
               std::string("give ") + what + " as <" + name + " value=\"..\"/>");
    check_attributes(doc, e, {"value", "comment", "units_comment"});
    const double v = attr_double(doc, e, "value");
    if (!((v > lo || (lo_allowed && v == lo)) && v <= hi))
      doc.fail(e,
               std::string("<") + name + "> " + format_double(v) + " is outside " +
                   (lo_allowed ? "[" : "(") + format_double(lo) + ", " + format_double(hi) + "]",
               std::string("give ") + what);
    return v;
  };
  m.young = value("Young_Modulus", 0, 1e15, "Young's modulus in Pa (steel 2.1e11)");
  m.poisson = value("PoissonRatio", -1, 0.4999, "the Poisson ratio (steel 0.3)");
  m.restitution = value("Restitution_Coefficient", 0, 1, "the coefficient of restitution");
  m.friction = value("Kfric", 0, 100, "the kinetic friction coefficient", true);
  return m;
}

/// <properties>: materials from <propertyfile file path> (relative to the case's folder) and
/// inline <property>, and the <links> of boundary mk to them.
void read_properties(const XmlDoc& doc, const XmlElement* props, CaseDef& c) {
  if (!props) return;
  for (const XmlElement* e : active_children(props)) {
    const std::string name = e->Name();
    if (name == "property") {
      c.contact_materials.push_back(read_contact_material(doc, e));
    } else if (name == "propertyfile") {
      check_attributes(doc, e, {"file", "path", "comment"});
      const std::filesystem::path file =
          std::filesystem::path(doc.path()).parent_path() / attr_string(doc, e, "file");
      if (!std::filesystem::exists(file))
        doc.fail(e, "the materials file " + file.string() + " does not exist",
                 "put it next to the case XML or correct file=\"..\"");
      const XmlDoc mats = XmlDoc::load(file.string());
      const std::string path = has_attr(e, "path") ? attr_string(doc, e, "path") : "materials";
      const XmlElement* root = mats.doc().RootElement();
      if (!root || path != root->Name())
        doc.fail(e, "the materials file " + file.string() + " has no root element <" + path + ">",
                 "path=\"..\" names the element that holds the <property> elements");
      for (const XmlElement* p : active_children(root)) {
        if (std::string(p->Name()) != "property")
          mats.fail(p, "<" + std::string(p->Name()) + "> in a materials file is not supported",
                    "a materials file holds <property name=\"..\"> elements");
        c.contact_materials.push_back(read_contact_material(mats, p));
      }
    } else if (name == "links") {
      for (const XmlElement* l : active_children(e)) {
        if (std::string(l->Name()) != "link")
          doc.fail(l, "<" + std::string(l->Name()) + "> inside <links> is not supported",
                   "write <link mkbound=\"..\" property=\"..\"/>");
        check_attributes(doc, l, {"mkbound", "property", "comment"});
        MaterialLink link;
        link.line = l->GetLineNum();
        link.property = attr_string(doc, l, "property");
        link.mkbound = parse_mk_list(doc, l, attr_string(doc, l, "mkbound"), c.mkbound_count);
        c.material_links.push_back(link);
      }
    } else {
      doc.fail(e, "<" + name + "> inside <properties> is not supported",
               "<properties> holds <propertyfile>, <property> and <links>");
    }
  }
  // Every name is defined once, and every link and floating names a defined one.
  for (std::size_t i = 0; i < c.contact_materials.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (c.contact_materials[i].name == c.contact_materials[j].name)
        throw InputError({c.contact_materials[i].file, c.contact_materials[i].line, "property"},
                         "property \"" + c.contact_materials[i].name + "\" is defined twice",
                         "keep one (the other is at " + c.contact_materials[j].file + ":" +
                             std::to_string(c.contact_materials[j].line) + ")");
}

void check_property_names(const XmlDoc& doc, const CaseDef& c) {
  const auto defined = [&](const std::string& name) {
    for (const ContactMaterial& m : c.contact_materials)
      if (m.name == name) return true;
    return false;
  };
  for (const MaterialLink& l : c.material_links)
    if (!defined(l.property))
      throw InputError({doc.path(), l.line, "link"},
                       "property \"" + l.property + "\" is not defined",
                       "define it in a <property name=\"" + l.property +
                           "\"> or a <propertyfile> of <properties>");
  for (const FloatingDef& f : c.floatings)
    if (!f.property.empty() && !defined(f.property))
      throw InputError({doc.path(), f.line, "floating"},
                       "floating mkbound=" + std::to_string(f.mkbound) + ": property \"" +
                           f.property + "\" is not defined",
                       "define it in <casedef><properties> (a <property> or a <propertyfile>)");
}

}  // namespace

const ContactMaterial* CaseDef::contact_material_of(int mkbound) const {
  std::string name;
  if (const FloatingDef* f = floating_of(mkbound)) name = f->property;
  if (name.empty())
    for (const MaterialLink& l : material_links)
      for (int mk : l.mkbound)
        if (mk == mkbound) name = l.property;
  for (const ContactMaterial& m : contact_materials)
    if (!name.empty() && m.name == name) return &m;
  return nullptr;
}

std::array<std::optional<double>, 3> FloatingSeries::at(double t) const {
  if (time.empty()) return {};
  // The last row at or before t (the later of a jump's two); before the first row, the first.
  const auto after = std::upper_bound(time.begin(), time.end(), t);
  if (after == time.begin()) return value.front();
  const std::size_t k = static_cast<std::size_t>(after - time.begin()) - 1;
  if (k + 1 == time.size() || time[k] == t) return value[k];
  const double w = (t - time[k]) / (time[k + 1] - time[k]);
  std::array<std::optional<double>, 3> v{};
  for (std::size_t i = 0; i < 3; ++i)
    if (value[k][i] && value[k + 1][i]) v[i] = *value[k][i] + w * (*value[k + 1][i] - *value[k][i]);
  return v;
}

Vec3 FloatingSeries::load_at(double t) const {
  const auto v = at(t);
  return {v[0].value_or(0), v[1].value_or(0), v[2].value_or(0)};
}

const FloatingDef* CaseDef::floating_of(int mkbound) const {
  for (const FloatingDef& f : floatings)
    if (f.mkbound == mkbound) return &f;
  return nullptr;
}

bool CaseDef::is_moving_bound(int mkbound) const {
  for (const MotionObject& m : motions) {
    if (m.mkbound == mkbound) return true;
  }
  return false;
}

CaseDef read_case(const XmlDoc& doc) {
  check_case_schema(doc);
  const XmlElement* root = doc.root("case");
  const XmlElement* casedef = required_child(doc, root, "casedef");
  CaseDef c;
  c.path = doc.path();
  c.constants = read_constants(doc, required_child(doc, casedef, "constantsdef"));
  if (const XmlElement* mk = optional_child(doc, casedef, "mkconfig")) {
    check_attributes(doc, mk, {"boundcount", "fluidcount"});
    c.mkbound_count = static_cast<int>(attr_int_or(doc, mk, "boundcount", c.mkbound_count));
    c.mkfluid_count = static_cast<int>(attr_int_or(doc, mk, "fluidcount", c.mkfluid_count));
    if (c.mkbound_count < 1 || c.mkfluid_count < 1 || c.mkbound_count + c.mkfluid_count > 65535) {
      doc.fail(mk, "boundcount and fluidcount must be at least 1 and add up to at most 65535",
               "the usual values are boundcount=\"240\" fluidcount=\"9\"");
    }
  }
  const XmlElement* geometry = required_child(doc, casedef, "geometry");
  c.lattice = read_definition(doc, required_child(doc, geometry, "definition"));
  c.motions = read_motion_objects(doc, optional_child(doc, casedef, "motion"), c.mkbound_count);
  c.floatings = read_floatings(doc, optional_child(doc, casedef, "floatings"), c);
  read_properties(doc, optional_child(doc, casedef, "properties"), c);
  check_property_names(doc, c);
  const XmlElement* execution = optional_child(doc, root, "execution");
  const XmlElement* params = execution ? optional_child(doc, execution, "parameters") : nullptr;
  c.parameters = read_parameters(doc, params);
  if (c.parameters.shifting != 0 && c.parameters.shift_tfs >= c.dim()) {
    // The free-surface scale (div r - TFS) / (dim - TFS) needs TFS below the bulk's div r = dim.
    doc.fail(params,
             "ShiftTFS = " + format_double(c.parameters.shift_tfs) +
                 " is not below the dimension (" + std::to_string(c.dim()) +
                 "), the divergence of position inside the fluid: no particle would shift",
             "use 0 (no free-surface detection) or a value below " + std::to_string(c.dim()) +
                 " (usually 1.5 in 2D, 2.75 in 3D)");
  }
  c.domain = read_domain(doc, params ? optional_child(doc, params, "simulationdomain") : nullptr);
  return c;
}

CaseDef read_case_file(const std::string& path) {
  return read_case(XmlDoc::load(path));
}

}  // namespace sph
