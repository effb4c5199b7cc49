#include "case/parameter_table.hpp"

#include <cctype>
#include <functional>
#include <map>
#include <string>

namespace sph {
namespace {

struct Setter {
  std::function<void(const XmlDoc&, const XmlElement*, Parameters&)> apply;
};

double number(const XmlDoc& doc, const XmlElement* e) {
  return attr_double(doc, e, "value");
}

int choice(const XmlDoc& doc, const XmlElement* e, int lo, int hi) {
  const long long v = attr_int(doc, e, "value");
  if (v < lo || v > hi) {
    doc.fail(e,
             "parameter " + std::string(e->Attribute("key")) + " = " + std::to_string(v) +
                 " is out of range",
             "use a value from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return static_cast<int>(v);
}

double positive(const XmlDoc& doc, const XmlElement* e, bool allow_zero) {
  const double v = number(doc, e);
  if (v < 0 || (!allow_zero && v == 0)) {
    doc.fail(e,
             "parameter " + std::string(e->Attribute("key")) + " = " + format_double(v) +
                 " must be " + (allow_zero ? "zero or positive" : "positive"),
             "give a value above zero");
  }
  return v;
}

[[noreturn]] void not_yet(const XmlDoc& doc, const XmlElement* e, const std::string& what) {
  doc.fail(e, what + " is not supported yet", "set it to its default or remove the parameter");
}

const std::map<std::string, Setter>& table() {
  using P = Parameters;
  static const std::map<std::string, Setter> t = {
      {"SavePosDouble", {[](auto& d, auto e, P& p) { p.save_pos_double = choice(d, e, 0, 1); }}},
      {"StepAlgorithm", {[](auto& d, auto e, P& p) { p.step_algorithm = choice(d, e, 1, 2); }}},
      {"VerletSteps", {[](auto& d, auto e, P& p) { p.verlet_steps = choice(d, e, 1, 1000000); }}},
      {"Kernel", {[](auto& d, auto e, P& p) { p.kernel = choice(d, e, 1, 2); }}},
      {"ViscoTreatment", {[](auto& d, auto e, P& p) { p.visco_treatment = choice(d, e, 1, 3); }}},
      {"Visco", {[](auto& d, auto e, P& p) { p.visco = positive(d, e, true); }}},
      {"ViscoBoundFactor",
       {[](auto& d, auto e, P& p) { p.visco_bound_factor = positive(d, e, true); }}},
      {"DensityDT", {[](auto& d, auto e, P& p) { p.density_dt = choice(d, e, 0, 3); }}},
      {"DensityDTvalue",
       {[](auto& d, auto e, P& p) { p.density_dt_value = positive(d, e, true); }}},
      {"Shifting", {[](auto& d, auto e, P& p) { p.shifting = choice(d, e, 0, 3); }}},
      {"ShiftCoef", {[](auto& d, auto e, P& p) { p.shift_coef = number(d, e); }}},
      {"ShiftTFS", {[](auto& d, auto e, P& p) { p.shift_tfs = positive(d, e, true); }}},
      {"CoefDtMin", {[](auto& d, auto e, P& p) { p.coef_dt_min = positive(d, e, false); }}},
      {"DtIni", {[](auto& d, auto e, P& p) { p.dt_ini = positive(d, e, true); }}},
      {"DtMin", {[](auto& d, auto e, P& p) { p.dt_min = positive(d, e, true); }}},
      {"DtFixed", {[](auto& d, auto e, P& p) { p.dt_fixed = positive(d, e, true); }}},
      {"DtFixedFile", {[](auto& d, auto e, P& p) {
         p.dt_fixed_file = attr_string(d, e, "value");
         std::string upper = p.dt_fixed_file;
         for (char& ch : upper)
           ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
         if (upper == "NONE") p.dt_fixed_file = "NONE";
         if (p.dt_fixed_file != "NONE") not_yet(d, e, "a dt table (DtFixedFile)");
       }}},
      {"DtAllParticles", {[](auto& d, auto e, P& p) { p.dt_all_particles = choice(d, e, 0, 1); }}},
      {"TimeMax", {[](auto& d, auto e, P& p) { p.time_max = positive(d, e, false); }}},
      {"TimeOut", {[](auto& d, auto e, P& p) { p.time_out = positive(d, e, false); }}},
      {"PartsOutMax", {[](auto& d, auto e, P& p) {
         p.parts_out_max = positive(d, e, true);
         if (p.parts_out_max > 1)
           d.fail(e, "PartsOutMax is a fraction of the fluid particles", "use a value from 0 to 1");
       }}},
      {"MinFluidStop", {[](auto& d, auto e, P& p) {
         const double v = positive(d, e, true);
         if (v > 1)
           d.fail(e, "MinFluidStop is a fraction of the fluid particles",
                  "use a value from 0 to 1");
         p.parts_out_max = 1.0 - v;
       }}},
      {"RhopOutMin", {[](auto& d, auto e, P& p) { p.rhop_out_min = number(d, e); }}},
      {"RhopOutMax", {[](auto& d, auto e, P& p) { p.rhop_out_max = number(d, e); }}},
      {"RigidAlgorithm", {[](auto& d, auto e, P& p) { p.rigid_algorithm = choice(d, e, 0, 3); }}},
      {"FtPause", {[](auto& d, auto e, P& p) { p.ft_pause = positive(d, e, true); }}},
      {"Boundary", {[](auto& d, auto e, P& p) { p.boundary = choice(d, e, 1, 2); }}},
      {"SlipMode", {[](auto& d, auto e, P& p) { p.slip_mode = choice(d, e, 1, 3); }}},
      {"MdbcThreshold", {[](auto& d, auto e, P& p) { p.mdbc_threshold = positive(d, e, true); }}},
      {"NoPenetration", {[](auto& d, auto e, P& p) { p.no_penetration = choice(d, e, 0, 1); }}},
  };
  return t;
}

}  // namespace

Parameters read_parameters(const XmlDoc& doc, const XmlElement* parameters) {
  Parameters p;
  if (parameters == nullptr) return p;
  std::map<std::string, int> seen;
  for (const XmlElement* e = parameters->FirstChildElement("parameter"); e;
       e = e->NextSiblingElement("parameter")) {
    check_attributes(doc, e, {"key", "value"});
    const std::string key = attr_string(doc, e, "key");
    if (!key.empty() && key[0] == '#') continue;  // the format's way to comment a key out
    const auto it = table().find(key);
    if (it == table().end()) {
      doc.fail(e, "unknown parameter key '" + key + "'",
               "check the spelling (keys are case-sensitive); docs/CASE_XML.md lists the keys");
    }
    if (const auto prev = seen.find(key); prev != seen.end()) {
      doc.fail(e, "parameter '" + key + "' is given twice",
               "keep one (the other is at line " + std::to_string(prev->second) + ")");
    }
    seen[key] = e->GetLineNum();
    it->second.apply(doc, e, p);
    p.given[key] = attr_string(doc, e, "value");
  }
  if (seen.count("PartsOutMax") && seen.count("MinFluidStop")) {
    doc.fail(parameters,
             "both PartsOutMax (line " + std::to_string(seen["PartsOutMax"]) +
                 ") and MinFluidStop (line " + std::to_string(seen["MinFluidStop"]) +
                 ") say when to stop",
             "keep one: MinFluidStop is the newer name (the fraction of fluid that must remain)");
  }
  if (p.rhop_out_min >= p.rhop_out_max) {
    doc.fail(parameters, "RhopOutMin must be below RhopOutMax", "e.g. 700 and 1300 for water");
  }
  if (p.shifting != 0 && p.shift_coef >= 0) {
    doc.fail(
        parameters,
        "ShiftCoef = " + format_double(p.shift_coef) +
            (seen.count("ShiftCoef") ? " (line " + std::to_string(seen["ShiftCoef"]) + ")" : "") +
            " would move particles towards their neighbours (shifting needs a negative "
            "coefficient)",
        "use a negative ShiftCoef, usually -2, or set Shifting to 0");
  }
  if (p.slip_mode != 1 && p.boundary != 2) {
    doc.fail(parameters,
             "SlipMode " + std::to_string(p.slip_mode) + " (line " +
                 std::to_string(seen["SlipMode"]) +
                 ") sets mDBC's boundary velocity, and Boundary is " + std::to_string(p.boundary),
             "set Boundary to 2 (mDBC), or SlipMode to 1 or remove it");
  }
  if (p.no_penetration == 1 && p.slip_mode != 1) {
    doc.fail(parameters,
             "NoPenetration 1 (line " + std::to_string(seen["NoPenetration"]) + ") with SlipMode " +
                 std::to_string(p.slip_mode) + " (line " + std::to_string(seen["SlipMode"]) +
                 ") is not supported: the condition takes a boundary particle's velocity for its "
                 "wall's, "
                 "which SlipMode 2 and 3 replace with the mirrored fluid velocity",
             "use NoPenetration with SlipMode 1, or SlipMode 2 or 3 without it");
  }
  if (p.no_penetration == 1 && p.boundary != 2) {
    doc.fail(parameters,
             "NoPenetration 1 (line " + std::to_string(seen["NoPenetration"]) +
                 ") works with mDBC's normals, and Boundary is " + std::to_string(p.boundary),
             "set Boundary to 2 or remove NoPenetration");
  }
  return p;
}

std::vector<std::pair<std::string, std::string>> parameter_values(const Parameters& p) {
  auto i = [](long long v) { return std::to_string(v); };
  auto d = [](double v) { return format_double(v); };
  return {{"SavePosDouble", i(p.save_pos_double)},
          {"StepAlgorithm", i(p.step_algorithm)},
          {"VerletSteps", i(p.verlet_steps)},
          {"Kernel", i(p.kernel)},
          {"ViscoTreatment", i(p.visco_treatment)},
          {"Visco", d(p.visco)},
          {"ViscoBoundFactor", d(p.visco_bound_factor)},
          {"DensityDT", i(p.density_dt)},
          {"DensityDTvalue", d(p.density_dt_value)},
          {"Shifting", i(p.shifting)},
          {"ShiftCoef", d(p.shift_coef)},
          {"ShiftTFS", d(p.shift_tfs)},
          {"RigidAlgorithm", i(p.rigid_algorithm)},
          {"FtPause", d(p.ft_pause)},
          {"CoefDtMin", d(p.coef_dt_min)},
          {"DtIni", d(p.dt_ini)},
          {"DtMin", d(p.dt_min)},
          {"DtFixed", d(p.dt_fixed)},
          {"DtFixedFile", p.dt_fixed_file},
          {"DtAllParticles", i(p.dt_all_particles)},
          {"TimeMax", d(p.time_max)},
          {"TimeOut", d(p.time_out)},
          {"MinFluidStop", d(1.0 - p.parts_out_max)},
          {"RhopOutMin", d(p.rhop_out_min)},
          {"RhopOutMax", d(p.rhop_out_max)},
          {"Boundary", i(p.boundary)},
          {"SlipMode", i(p.slip_mode)},
          {"MdbcThreshold", d(p.mdbc_threshold)},
          {"NoPenetration", i(p.no_penetration)}};
}

}  // namespace sph
