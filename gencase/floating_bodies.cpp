#include "gencase/floating_bodies.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace sph::gencase {

std::vector<FloatingBody> measure_floating_bodies(const GeneratedParticles& p, const CaseDef& c,
                                                  double dp) {
  std::vector<FloatingBody> out;
  const ParticleArrays& a = p.arrays;
  const SourceLocation at{c.path, 0, "floating"};
  for (const FloatingDef& f : c.floatings) {
    FloatingBody b;
    b.mkbound = f.mkbound;
    b.mk = static_cast<std::uint16_t>(f.mkbound + c.mkfluid_count + 1);
    const MkBlock* block = nullptr;
    for (const MkBlock& k : p.blocks)
      if (k.type == ParticleType::kFloating && k.mk == b.mk) block = &k;
    SourceLocation where = at;
    where.line = f.line;
    if (!block || block->count == 0)
      throw InputError(where, "floating mkbound=" + std::to_string(f.mkbound) + " has no particles",
                       "draw the body with setmkbound mk=\"" + std::to_string(f.mkbound) +
                           "\" before its shape, or remove the <floating>");
    b.count = block->count;
    const double n = static_cast<double>(b.count);
    const double volume = std::pow(dp, c.dim());
    if (f.massbody) {
      b.massbody = *f.massbody;
      b.masspart = b.massbody / n;
      if (f.masspart && std::fabs(*f.masspart - b.masspart) > 1e-9 * b.masspart)
        throw InputError(where,
                         "massbody " + format_double(b.massbody) + " over the body's " +
                             std::to_string(b.count) + " particles is a masspart of " +
                             format_double(b.masspart) + ", not " + format_double(*f.masspart),
                         "give one of <massbody> and <masspart>");
    } else if (f.masspart) {
      b.masspart = *f.masspart;
      b.massbody = b.masspart * n;
    } else {
      b.masspart = *f.rhopbody * volume;
      b.massbody = b.masspart * n;
    }
    // Centre and inertia in row order (fixed by the lattice, so the same bits every time).
    const std::uint64_t end = block->begin + block->count;
    Vec3 sum{};
    for (std::uint64_t r = block->begin; r < end; ++r)
      sum += Vec3{a.pos[3 * r], a.pos[3 * r + 1], a.pos[3 * r + 2]};
    b.center = f.center ? *f.center : sum / n;
    if (f.inertia) {
      b.inertia = *f.inertia;
    } else {
      std::array<double, 9> m{};
      for (std::uint64_t r = block->begin; r < end; ++r) {
        const double d[3] = {a.pos[3 * r] - b.center.x, a.pos[3 * r + 1] - b.center.y,
                             a.pos[3 * r + 2] - b.center.z};
        const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) m[3 * i + j] += (i == j ? r2 : 0.0) - d[i] * d[j];
      }
      for (int k = 0; k < 9; ++k) m[k] *= b.masspart;
      const double own = b.massbody * dp * dp / 6.0;  // each particle's cube about its centre
      for (int i = 0; i < 3; ++i) m[4 * i] += own;
      b.inertia = m;
    }
    out.push_back(b);
  }
  return out;
}

void write_floating_bodies(XmlDoc& xml, const std::vector<FloatingBody>& bodies) {
  tinyxml2::XMLDocument& doc = xml.doc();
  tinyxml2::XMLElement* casedef = doc.RootElement()->FirstChildElement("casedef");
  tinyxml2::XMLElement* floatings = casedef ? casedef->FirstChildElement("floatings") : nullptr;
  if (!floatings) return;
  auto set_child = [&](tinyxml2::XMLElement* parent, const char* name) {
    tinyxml2::XMLElement* e = parent->FirstChildElement(name);
    return e ? e : parent->InsertNewChildElement(name);
  };
  for (const FloatingBody& b : bodies) {
    tinyxml2::XMLElement* f = floatings->FirstChildElement("floating");
    for (; f; f = f->NextSiblingElement("floating"))
      if (f->IntAttribute("mkbound", -1) == b.mkbound) break;
    if (!f) continue;
    set_child(f, "massbody")->SetAttribute("value", format_double(b.massbody).c_str());
    set_child(f, "masspart")->SetAttribute("value", format_double(b.masspart).c_str());
    tinyxml2::XMLElement* center = set_child(f, "center");
    center->SetAttribute("x", format_double(b.center.x).c_str());
    center->SetAttribute("y", format_double(b.center.y).c_str());
    center->SetAttribute("z", format_double(b.center.z).c_str());
    if (!f->FirstChildElement("inertia") && !f->FirstChildElement("inertiafull")) {
      tinyxml2::XMLElement* in = f->InsertNewChildElement("inertiafull");
      const char* names[9] = {"v11", "v12", "v13", "v21", "v22", "v23", "v31", "v32", "v33"};
      for (int k = 0; k < 9; ++k) in->SetAttribute(names[k], format_double(b.inertia[k]).c_str());
      in->SetAttribute("units_comment", "kg m^2, about the centre of mass");
    }
  }
}

void inline_property_files(XmlDoc& xml) {
  tinyxml2::XMLDocument& doc = xml.doc();
  tinyxml2::XMLElement* casedef = doc.RootElement()->FirstChildElement("casedef");
  tinyxml2::XMLElement* props = casedef ? casedef->FirstChildElement("properties") : nullptr;
  if (!props) return;
  for (tinyxml2::XMLElement* file = props->FirstChildElement("propertyfile"); file;) {
    tinyxml2::XMLElement* next = file->NextSiblingElement("propertyfile");
    const std::string name = file->Attribute("file") ? file->Attribute("file") : "";
    const XmlDoc materials = XmlDoc::load(
        (std::filesystem::path(xml.path()).parent_path() / name).string());  // read already
    tinyxml2::XMLNode* at =
        props->InsertAfterChild(file, doc.NewComment((" the properties of " + name + " ").c_str()));
    for (const tinyxml2::XMLElement* p =
             materials.doc().RootElement()->FirstChildElement("property");
         p; p = p->NextSiblingElement("property"))
      at = props->InsertAfterChild(at, p->DeepClone(&doc));
    props->DeleteChild(file);
    file = next;
  }
}

}  // namespace sph::gencase
