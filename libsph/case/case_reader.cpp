#include "case/case_reader.hpp"

#include <cctype>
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

}  // namespace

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
