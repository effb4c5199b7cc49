#include "case/case_writer.hpp"

#include <set>

#include "case/parameter_table.hpp"

namespace sph {
namespace {

tinyxml2::XMLElement* ensure_child(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent,
                                   const char* name) {
  tinyxml2::XMLElement* e = parent->FirstChildElement(name);
  if (!e) e = parent->InsertNewChildElement(name);
  (void)doc;
  return e;
}

void set_value(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent, const char* name,
               double value, const char* units) {
  tinyxml2::XMLElement* e = ensure_child(doc, parent, name);
  e->SetAttribute("value", format_double(value).c_str());
  e->SetAttribute("auto", "false");
  if (units && !e->Attribute("units_comment")) e->SetAttribute("units_comment", units);
}

}  // namespace

std::array<Vec3, 2> resolve_domain(const SimulationDomain& domain, Vec3 lower, Vec3 upper, double h,
                                   int dim) {
  const double border = 0.05 * h;
  lower = lower - Vec3{border, border, border};
  upper = upper + Vec3{border, border, border};
  std::array<Vec3, 2> out{lower, upper};
  for (int i = 0; i < 3; ++i) {
    if (i == 1 && dim == 2) continue;
    const double extent = upper[i] - lower[i];
    out[0][i] = domain.posmin[i].resolve(lower[i], extent);
    out[1][i] = domain.posmax[i].resolve(upper[i], extent);
  }
  return out;
}

void resolve_into_document(XmlDoc& xml, const CaseDef& c, const ResolvedConstants& r,
                           const std::array<Vec3, 2>& domain) {
  tinyxml2::XMLDocument& doc = xml.doc();
  tinyxml2::XMLElement* casedef = doc.RootElement()->FirstChildElement("casedef");
  tinyxml2::XMLElement* cdef = casedef->FirstChildElement("constantsdef");
  const Constants& k = c.constants;
  if (!cdef->FirstChildElement("gravity")) {
    tinyxml2::XMLElement* g = cdef->InsertNewChildElement("gravity");
    g->SetAttribute("x", format_double(k.gravity.x).c_str());
    g->SetAttribute("y", format_double(k.gravity.y).c_str());
    g->SetAttribute("z", format_double(k.gravity.z).c_str());
  }
  auto ensure_value = [&](const char* name, double v) {
    if (!cdef->FirstChildElement(name)) {
      cdef->InsertNewChildElement(name)->SetAttribute("value", format_double(v).c_str());
    }
  };
  ensure_value("rhop0", k.rhop0);
  ensure_value("gamma", k.gamma);
  ensure_value("cflnumber", k.cflnumber);
  ensure_value("coefsound", k.coefsound);
  ensure_value("rhopgradient", k.rhopgradient);
  set_value(doc, cdef, "hswl", r.hswl, "metres (m)");
  set_value(doc, cdef, "speedsystem", r.speedsystem, "metres per second (m/s)");
  set_value(doc, cdef, "speedsound", r.cs, "metres per second (m/s)");
  set_value(doc, cdef, "h", r.h, "metres (m)");
  set_value(doc, cdef, "b", r.b, "Pascal (Pa)");
  set_value(doc, cdef, "massbound", r.massbound, "kg");
  set_value(doc, cdef, "massfluid", r.massfluid, "kg");

  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* execution = ensure_child(doc, root, "execution");
  tinyxml2::XMLElement* params = ensure_child(doc, execution, "parameters");
  std::set<std::string> present;
  for (tinyxml2::XMLElement* p = params->FirstChildElement("parameter"); p;
       p = p->NextSiblingElement("parameter")) {
    if (const char* key = p->Attribute("key")) present.insert(key);
  }
  const bool stop_given = present.count("PartsOutMax") || present.count("MinFluidStop");
  for (const auto& [key, value] : parameter_values(c.parameters)) {
    if (present.count(key) || (key == "MinFluidStop" && stop_given)) continue;
    tinyxml2::XMLElement* p = doc.NewElement("parameter");
    p->SetAttribute("key", key.c_str());
    p->SetAttribute("value", value.c_str());
    p->SetAttribute("comment", "default");
    tinyxml2::XMLElement* before = params->FirstChildElement("simulationdomain");
    if (before && before->PreviousSibling()) {
      params->InsertAfterChild(before->PreviousSibling(), p);
    } else if (before) {
      params->InsertFirstChild(p);
    } else {
      params->InsertEndChild(p);
    }
  }
  tinyxml2::XMLElement* sd = ensure_child(doc, params, "simulationdomain");
  const char* axes[3] = {"x", "y", "z"};
  tinyxml2::XMLElement* pmin = ensure_child(doc, sd, "posmin");
  tinyxml2::XMLElement* pmax = ensure_child(doc, sd, "posmax");
  for (int i = 0; i < 3; ++i) {
    pmin->SetAttribute(axes[i], format_double(domain[0][i]).c_str());
    pmax->SetAttribute(axes[i], format_double(domain[1][i]).c_str());
  }
}

}  // namespace sph
