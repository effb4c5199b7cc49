#include "case/case_schema.hpp"

#include <map>
#include <set>
#include <string>

namespace sph {
namespace {

struct Rule {
  std::set<std::string> children;  ///< allowed active children
  bool opaque = false;             ///< children checked by the reader that owns the section
};

const std::map<std::string, Rule>& rules() {
  static const std::map<std::string, Rule> r = {
      {"case", {{"casedef", "execution"}}},
      {"casedef", {{"constantsdef", "mkconfig", "geometry", "motion", "floatings", "properties"}}},
      {"constantsdef",
       {{"lattice", "gravity", "rhop0", "gamma", "cflnumber", "rhopgradient", "hswl", "speedsystem",
         "coefsound", "speedsound", "coefh", "hdp", "h", "b", "massbound", "massfluid"}}},
      {"mkconfig", {{}}},
      {"geometry", {{"definition", "commands"}}},
      {"definition", {{"pointref", "pointmin", "pointmax"}}},
      {"commands", {{"mainlist"}}},
      {"mainlist", {{}, true}},  // gencase checks each command
      {"motion", {{"objreal"}}},
      {"floatings", {{}, true}},   // the case reader checks each <floating>
      {"properties", {{}, true}},  // and the contact materials
      {"objreal", {{}, true}},     // motion segments: the solver's motion reader
      {"execution", {{"special", "parameters"}}},
      {"special", {{"gauges", "wavepaddles", "damping"}}},
      {"gauges", {{}, true}},
      {"wavepaddles", {{}, true}},
      {"damping", {{}, true}},
      {"parameters", {{"parameter", "simulationdomain"}}},
      {"simulationdomain", {{"posmin", "posmax"}}},
  };
  return r;
}

// Elements of the DualSPHysics format that are recognised but not built yet.
const std::map<std::string, std::string>& not_yet() {
  static const std::map<std::string, std::string> n = {
      {"list", "named <list> command lists"},
      {"runlist", "<runlist> command lists"},
  };
  return n;
}

void check(const XmlDoc& doc, const XmlElement* e) {
  const auto rule = rules().find(e->Name());
  if (rule == rules().end() || rule->second.opaque) return;
  for (const XmlElement* c : active_children(e)) {
    const std::string name = c->Name();
    if (rule->second.children.count(name) == 0) {
      const auto later = not_yet().find(name);
      if (later != not_yet().end()) {
        doc.fail(c, later->second + " are not supported yet",
                 "remove the element or comment it out by renaming it <_" + name + ">");
      }
      doc.fail(c, "<" + name + "> inside <" + e->Name() + "> is not supported",
               "see docs/CASE_XML.md for the elements Breakwater reads; rename it <_" + name +
                   "> to comment it out");
    }
    check(doc, c);
  }
}

}  // namespace

void check_case_schema(const XmlDoc& doc) {
  check(doc, doc.root("case"));
}

}  // namespace sph
