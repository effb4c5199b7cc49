// Reads <execution><special><wavepaddles> into WavePaddle objects.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "solver/motion/object_motion_reader.hpp"
#include "solver/motion/wave_spectrum.hpp"
#include "solver/motion/wave_theory.hpp"
#include "solver/motion/wavemaker.hpp"

namespace sph::solver {
namespace {

using namespace xml_detail;

constexpr long long kMaxCsvRows = 10'000'000;

struct Reader {
  const XmlDoc& doc;
  const CaseDef& c;
  const WaveContext& ctx;
  std::vector<std::string>& warnings;

  double positive(const XmlElement* e, const char* name) const {
    const double v = child_value(doc, e, name);
    if (!(v > 0)) {
      doc.fail(optional_child(doc, e, name),
               std::string(name) + " = " + format_double(v) + " must be positive",
               "give a value above zero");
    }
    return v;
  }
  double non_negative_or(const XmlElement* e, const char* name, double fallback) const {
    const double v = child_value_or(doc, e, name, fallback);
    if (v < 0) {
      doc.fail(optional_child(doc, e, name),
               std::string(name) + " = " + format_double(v) + " is negative", "give zero or more");
    }
    return v;
  }
  int integer_or(const XmlElement* e, const char* name, long long fallback) const {
    const XmlElement* ch = optional_child(doc, e, name);
    if (!ch) return static_cast<int>(fallback);
    check_attributes(doc, ch, {"value"});
    return static_cast<int>(attr_int(doc, ch, "value"));
  }
  std::string text_or(const XmlElement* e, const char* name, const std::string& fallback) const {
    const XmlElement* ch = optional_child(doc, e, name);
    if (!ch) return fallback;
    check_attributes(doc, ch, {"value"});
    std::string v = attr_string(doc, ch, "value");
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char x) { return std::tolower(x); });
    return v;
  }

  void read_common(const XmlElement* e, WavePaddleSpec& s) const {
    s.location = doc.where(e);
    s.where = s.location.describe();
    const XmlElement* mk = required_child(doc, e, "mkbound");
    check_attributes(doc, mk, {"value"});
    s.mkbound = static_cast<int>(attr_int(doc, mk, "value"));
    if (s.mkbound < 0 || s.mkbound >= c.mkbound_count) {
      doc.fail(mk, "mkbound " + std::to_string(s.mkbound) + " is not a boundary mk",
               "use an mkbound from 0 to " + std::to_string(c.mkbound_count - 1));
    }
    if (!c.is_moving_bound(s.mkbound)) {
      doc.fail(mk,
               "the paddle's mkbound " + std::to_string(s.mkbound) +
                   " has no <objreal> in <motion>, so its particles are fixed",
               "add <objreal ref=\"" + std::to_string(s.mkbound) +
                   "\"><begin mov=\"1\" start=\"0\"/><mvnull id=\"1\"/></objreal> to <motion>");
    }
    s.start = non_negative_or(e, "start", 0);
    s.duration = non_negative_or(e, "duration", 0);
    s.depth = positive(e, "depth");
    s.height = positive(e, "waveheight");
    s.period = positive(e, "waveperiod");
    s.gain = child_value_or(doc, e, "gainstroke", 1);
    if (!(s.gain > 0))
      doc.fail(optional_child(doc, e, "gainstroke"), "gainstroke must be positive",
               "1 keeps the theoretical stroke");
    for (const char* later : {"usefiledata", "fixeddepth"}) {
      if (const XmlElement* x = optional_child(doc, e, later)) {
        doc.fail(x, std::string("<") + later + "> is not supported yet",
                 std::string("remove it (or comment it out as <_") + later + ">)");
      }
    }
  }

  void read_direction(const XmlElement* e, WavePaddleSpec& s) const {
    if (s.kind == PaddleKind::kPiston) {
      const Vec3 d = child_vec3(doc, e, "pistondir", false, Vec3{1, 0, 0});
      if (!(norm(d) > 0))
        doc.fail(optional_child(doc, e, "pistondir"), "pistondir is the zero vector",
                 "give the direction the piston moves in, e.g. x=\"1\" y=\"0\" z=\"0\"");
      s.direction = d / norm(d);
      return;
    }
    s.hinge_below = child_value_or(doc, e, "variabledraft", 0);
    if (!(s.depth + s.hinge_below > 0)) {
      doc.fail(optional_child(doc, e, "variabledraft"),
               "variabledraft = " + format_double(s.hinge_below) +
                   " puts the hinge above the still-water level (depth " + format_double(s.depth) +
                   ")",
               "variabledraft is the hinge's distance below the bottom (negative: above it), more "
               "than -depth");
    }
    s.axis_point = child_vec3(doc, e, "flapaxis0", true);
    const Vec3 p1 = child_vec3(doc, e, "flapaxis1", true);
    const Vec3 a = p1 - s.axis_point;
    if (!(norm(a) > 0))
      doc.fail(optional_child(doc, e, "flapaxis1"),
               "flapaxis0 and flapaxis1 are the same point: the hinge has no direction",
               "give two points on the hinge line");
    s.axis = a / norm(a);
    if (std::abs(dot(s.axis, ctx.up)) > 1e-6) {
      doc.fail(optional_child(doc, e, "flapaxis1"),
               "the hinge line flapaxis0 -> flapaxis1 is not horizontal",
               "give two points at the same height");
    }
    s.direction = cross(s.axis, ctx.up);
    s.direction = s.direction / norm(s.direction);
  }

  std::vector<SaveMotion> read_saves(const XmlElement* e, const WavePaddleSpec& s) const {
    std::vector<SaveMotion> out;
    for (const XmlElement* sm : active_children(e)) {
      if (std::string(sm->Name()) != "savemotion") continue;
      SaveMotion save;
      if (s.irregular) {
        check_attributes(doc, sm, {"time", "timedt", "xpos", "zpos"});
        save.end = attr_double_or(doc, sm, "time", ctx.time_max);
        save.step = attr_double_or(doc, sm, "timedt", ctx.time_out);
      } else {
        check_attributes(doc, sm, {"periods", "periodsteps", "xpos", "zpos"});
        save.end = has_attr(sm, "periods") ? s.start + attr_double(doc, sm, "periods") * s.period
                                           : ctx.time_max;
        save.step = has_attr(sm, "periodsteps") ? s.period / attr_double(doc, sm, "periodsteps")
                                                : ctx.time_out;
      }
      save.xpos = attr_double_or(doc, sm, "xpos", 0);
      if (has_attr(sm, "zpos")) save.zpos = attr_double(doc, sm, "zpos");
      if (save.zpos && !(*save.zpos <= 0 && *save.zpos >= -s.depth)) {
        doc.fail(sm,
                 "zpos = " + format_double(*save.zpos) +
                     " is not in the water (0 at the still-water level, -depth at the bottom)",
                 "give zpos between " + format_double(-s.depth) + " and 0");
      }
      check_rows(sm, save.end, save.step);
      out.push_back(save);
    }
    return out;
  }

  void check_rows(const XmlElement* e, double span, double step) const {
    if (!(step > 0) || !(span >= 0)) {
      doc.fail(e, "the output interval must be positive and the span not negative",
               "check periods/periodsteps (time/timedt)");
    }
    if (span / step > static_cast<double>(kMaxCsvRows)) {
      doc.fail(e, "this would write " + format_double(std::floor(span / step)) + " rows",
               "use a longer interval or a shorter span");
    }
  }

  /// Under mDBC a flap's foot lets water into the bed without the no-penetration condition.
  void warn_flap_under_mdbc(const WavePaddleSpec& s) const {
    if (s.kind != PaddleKind::kFlap || c.parameters.boundary != 2 ||
        c.parameters.no_penetration != 0)
      return;
    warnings.push_back(
        s.where +
        ": a flap under mDBC (Boundary 2) without the no-penetration condition: water in the "
        "corner "
        "between the turning plate and the bed gets into the bed (0.3-0.4 % of a flume's water in "
        "14.4 s at dp 0.015, none with it: docs/WAVES.md); add <parameter key=\"NoPenetration\" "
        "value=\"1\"/>");
  }

  std::unique_ptr<WavePaddle> regular(const XmlElement* e, PaddleKind kind) const {
    WavePaddleSpec s;
    s.kind = kind;
    check_children(
        doc, e,
        kind == PaddleKind::kPiston
            ? std::initializer_list<const char*>{"mkbound", "start", "duration", "depth",
                                                 "pistondir", "waveorder", "waveheight",
                                                 "waveperiod", "gainstroke", "phase", "ramp",
                                                 "savemotion", "usefiledata", "fixeddepth"}
            : std::initializer_list<const char*>{"mkbound", "start", "duration", "depth",
                                                 "variabledraft", "flapaxis0", "flapaxis1",
                                                 "waveorder", "waveheight", "waveperiod",
                                                 "gainstroke", "phase", "ramp", "savemotion"});
    read_common(e, s);
    read_direction(e, s);
    s.wave_order = integer_or(e, "waveorder", 1);
    if (s.wave_order != 1 && s.wave_order != 2)
      doc.fail(optional_child(doc, e, "waveorder"), "waveorder must be 1 or 2",
               "1: first order, 2: second order (Madsen's correction for a piston, the complete "
               "second-order stroke for a flap)");
    const double phase = child_value_or(doc, e, "phase", 0) * std::numbers::pi;
    s.ramp_time = non_negative_or(e, "ramp", 0) * s.period;
    const double omega = 2 * std::numbers::pi / s.period;
    const double k = wave_number(omega, s.depth, ctx.g);
    const double transfer = kind == PaddleKind::kPiston ? piston_transfer(k * s.depth)
                                                        : flap_transfer(k, s.depth, s.hinge_below);
    s.components.push_back({s.height / 2 / transfer, omega, phase, s.height / 2, k});
    if (s.wave_order == 2) {
      const HarmonicStroke x2 =
          kind == PaddleKind::kPiston
              ? HarmonicStroke{madsen_second_order_amplitude(s.height, k, s.depth), 0}
              : flap_second_order_stroke(s.height, k, s.depth, s.hinge_below, ctx.g);
      s.components.push_back({x2.amplitude, 2 * omega, 2 * phase + x2.phase, 0, 0});
    }
    s.saves = read_saves(e, s);
    for (const std::string& w :
         wave_warnings(s.height * s.gain, s.period, s.depth, ctx.g, ctx.dp, s.where))
      warnings.push_back(w);
    warn_flap_under_mdbc(s);
    if (s.wave_order == 2 && kind == PaddleKind::kFlap) {
      warnings.push_back(s.where +
                         ": waveorder 2 on a flap: the second-order stroke (evanescent modes "
                         "included) agrees with an "
                         "independent solution, but the SPH flap's free second harmonic at kd 0.65 "
                         "did not follow it "
                         "(0.05 of the bound one at waveorder 1 and 0.17 at waveorder 2 under DBC; "
                         "0.07 and 0.16 under "
                         "mDBC with NoPenetration: docs/WAVES.md), so waveorder 1 left the smaller "
                         "one there; measure the free second "
                         "harmonic along your flume before relying on either order");
    }
    return std::make_unique<WavePaddle>(std::move(s));
  }

  std::unique_ptr<WavePaddle> spectrum(const XmlElement* e, PaddleKind kind) const {
    WavePaddleSpec s;
    s.kind = kind;
    s.irregular = true;
    const std::initializer_list<const char*> common = {
        "mkbound",        "depth",          "start",           "duration",   "spectrum",
        "discretization", "waveorder",      "waveheight",      "waveperiod", "gainstroke",
        "peakcoef",       "waves",          "randomseed",      "serieini",   "ramptime",
        "saveserie",      "saveseriewaves", "calcserielength", "savemotion", "pistondir",
        "variabledraft",  "flapaxis0",      "flapaxis1",       "fixeddepth"};
    check_children(doc, e, common);
    const std::vector<const char*> piston_only = {"pistondir", "fixeddepth"};
    const std::vector<const char*> flap_only = {"variabledraft", "flapaxis0", "flapaxis1"};
    for (const char* other : kind == PaddleKind::kPiston ? flap_only : piston_only) {
      if (const XmlElement* x = optional_child(doc, e, other)) {
        doc.fail(x, std::string("<") + other + "> does not belong in <" + e->Name() + ">",
                 "remove it");
      }
    }
    read_common(e, s);
    read_direction(e, s);
    s.wave_order = integer_or(e, "waveorder", 1);
    if (s.wave_order != 1) {
      doc.fail(optional_child(doc, e, "waveorder"),
               s.wave_order == 2 ? "second-order irregular waves are not supported yet"
                                 : "waveorder must be 1 or 2",
               "use waveorder 1");
    }
    for (const char* later : {"saveseriewaves", "calcserielength"}) {
      if (const XmlElement* x = optional_child(doc, e, later)) {
        doc.fail(x, std::string("<") + later + "> is not supported yet",
                 std::string("remove it (or comment it out as <_") + later + ">)");
      }
    }
    SpectrumSpec spec;
    const std::string kind_text = text_or(e, "spectrum", "jonswap");
    if (kind_text == "jonswap")
      spec.kind = SpectrumKind::kJonswap;
    else if (kind_text == "pierson-moskowitz")
      spec.kind = SpectrumKind::kPiersonMoskowitz;
    else
      doc.fail(optional_child(doc, e, "spectrum"),
               "spectrum \"" + kind_text + "\" is not supported",
               "use jonswap or pierson-moskowitz");
    const std::string disc = text_or(e, "discretization", "stretched");
    if (disc == "regular")
      spec.discretization = Discretization::kRegular;
    else if (disc == "random")
      spec.discretization = Discretization::kRandom;
    else if (disc == "stretched")
      spec.discretization = Discretization::kStretched;
    else if (disc == "cosstretched")
      doc.fail(optional_child(doc, e, "discretization"),
               "discretization cosstretched is not supported yet",
               "use regular, random or stretched");
    else
      doc.fail(optional_child(doc, e, "discretization"),
               "discretization \"" + disc + "\" is not supported",
               "use regular, random or stretched");
    spec.hs = s.height;
    spec.tp = s.period;
    spec.gamma = child_value_or(doc, e, "peakcoef", 3.3);
    if (!(spec.gamma >= 1))
      doc.fail(optional_child(doc, e, "peakcoef"), "peakcoef must be 1 or more",
               "3.3 is the JONSWAP mean");
    spec.waves = integer_or(e, "waves", 50);
    if (spec.waves < 1 || spec.waves > 100000)
      doc.fail(optional_child(doc, e, "waves"), "waves must be from 1 to 100000",
               "50 to 500 components are usual");
    long long seed = 0;
    if (const XmlElement* rs = optional_child(doc, e, "randomseed")) {
      check_attributes(doc, rs, {"value"});
      seed = attr_int(doc, rs, "value");
    }
    if (seed < 0)
      doc.fail(optional_child(doc, e, "randomseed"), "randomseed must not be negative",
               "give 0 or a positive whole number");
    spec.seed = static_cast<std::uint64_t>(seed);
    const WaveSpectrum spectrum(spec);
    for (const SpectralComponent& sc : spectrum.components()) {
      const double omega = 2 * std::numbers::pi * sc.frequency;
      const double k = wave_number(omega, s.depth, ctx.g);
      const double transfer = kind == PaddleKind::kPiston
                                  ? piston_transfer(k * s.depth)
                                  : flap_transfer(k, s.depth, s.hinge_below);
      s.components.push_back({sc.amplitude / transfer, omega, sc.phase, sc.amplitude, k});
    }
    s.ramp_time = non_negative_or(e, "ramptime", 0);
    bool autofit = false;
    if (const XmlElement* si = optional_child(doc, e, "serieini")) {
      check_attributes(doc, si, {"value", "autofit"});
      s.series_offset = attr_double_or(doc, si, "value", 0);
      autofit = attr_bool_or(doc, si, "autofit", false);
    }
    if (autofit) s.series_offset = quiet_start(s, spectrum.peak_frequency());
    s.saves = read_saves(e, s);
    for (const XmlElement* x : active_children(e)) {
      if (std::string(x->Name()) != "saveserie") continue;
      check_attributes(doc, x, {"timemin", "timemax", "timedt", "xpos"});
      SaveSerie serie;
      serie.time_min = attr_double_or(doc, x, "timemin", 0);
      serie.time_max = attr_double(doc, x, "timemax");
      serie.step = attr_double(doc, x, "timedt");
      serie.xpos = attr_double_or(doc, x, "xpos", 0);
      check_rows(x, serie.time_max - serie.time_min, serie.step);
      s.series.push_back(serie);
    }
    for (const std::string& w :
         wave_warnings(s.height * s.gain, s.period, s.depth, ctx.g, ctx.dp, s.where))
      warnings.push_back(w);
    warn_flap_under_mdbc(s);
    return std::make_unique<WavePaddle>(std::move(s));
  }

  /// serieini autofit (Breakwater's rule): the series time in [serieini, serieini + 2 Tp] where
  /// the stroke and its rate are smallest together, so that the paddle starts quietly.
  static double quiet_start(const WavePaddleSpec& s, double fp) {
    double sum2 = 0;
    for (const PaddleComponent& c : s.components) sum2 += 0.5 * c.stroke * c.stroke;
    const double rms = std::sqrt(sum2), wp = 2 * std::numbers::pi * fp, tp = 1 / fp;
    double best = s.series_offset, best_score = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 1000; ++i) {
      const double tau = s.series_offset + 2 * tp * i / 1000.0;
      double x = 0, v = 0;
      for (const PaddleComponent& c : s.components) {
        x += c.stroke * std::sin(c.omega * tau + c.phase);
        v += c.stroke * c.omega * std::cos(c.omega * tau + c.phase);
      }
      const double score = std::abs(x) / rms + std::abs(v) / (wp * rms);
      if (score < best_score) {
        best_score = score;
        best = tau;
      }
    }
    return best;
  }
};

}  // namespace

std::vector<std::unique_ptr<WavePaddle>> read_wave_paddles(const XmlDoc& doc, const CaseDef& c,
                                                           const WaveContext& ctx,
                                                           std::vector<std::string>& warnings) {
  std::vector<std::unique_ptr<WavePaddle>> out;
  const XmlElement* w = find_path(doc, {"execution", "special", "wavepaddles"});
  if (!w) return out;
  check_attributes(doc, w, {"active"});
  if (!is_active(doc, w)) return out;
  const Reader r{doc, c, ctx, warnings};
  for (const XmlElement* e : active_children(w)) {
    check_attributes(doc, e, {"active"});
    const std::string name = e->Name();
    if (!is_active(doc, e)) continue;
    std::unique_ptr<WavePaddle> p;
    if (name == "piston")
      p = r.regular(e, PaddleKind::kPiston);
    else if (name == "flap")
      p = r.regular(e, PaddleKind::kFlap);
    else if (name == "piston_spectrum")
      p = r.spectrum(e, PaddleKind::kPiston);
    else if (name == "flap_spectrum")
      p = r.spectrum(e, PaddleKind::kFlap);
    else if (name == "piston_focused" || name == "piston_solitary" || name == "flap_focused") {
      doc.fail(e, "<" + name + "> is not supported yet",
               "use piston, flap, piston_spectrum or flap_spectrum");
    } else {
      doc.fail(e, "<" + name + "> inside <wavepaddles> is not supported",
               "the paddles are piston, flap, piston_spectrum and flap_spectrum");
    }
    for (const auto& prev : out) {
      if (prev->spec().mkbound == p->spec().mkbound) {
        doc.fail(e, "a second wave paddle on mkbound " + std::to_string(p->spec().mkbound),
                 "give each paddle its own mkbound (the other is " + prev->spec().where + ")");
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace sph::solver
