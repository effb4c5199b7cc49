// run.log, run.json and the progress line (docs/FORMATS.md, "run.json").

#include "solver/output/run_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace sph::solver {
namespace {

namespace fs = std::filesystem;

/// Terminal refresh limit: rewriting the line every step would cost more than the step.
constexpr double kTerminalRefreshSeconds = 0.2;

/// "2024-05-01 13:45:07", local time.
std::string timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &local);
  return text;
}

// ---- JSON

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", c);
          out += esc;
        } else {
          out += ch;  // UTF-8 passes through
        }
    }
  }
  return out + "\"";
}

/// Shortest text that reads back as exactly `v`; JSON has no NaN or infinity: null.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

template <class Int>
std::string json_integer(Int v) {
  return std::to_string(v);
}

// ---- progress

/// "45s", "1m23s", "2h05m".
std::string duration_text(double seconds) {
  const long long s = std::llround(seconds);
  char text[32];
  if (s < 60)
    std::snprintf(text, sizeof text, "%llds", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  return text;
}

}  // namespace

// ---- RunLog

RunLog::RunLog(const std::string& rundir, bool append, bool quiet) : quiet_(quiet) {
  const std::string path = (fs::path(rundir) / "run.log").string();
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (file_ == nullptr)
    throw IoError(path,
                  "cannot open the log for writing (does the directory exist and is it "
                  "writable?)");
}

RunLog::~RunLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void RunLog::line(const std::string& text) {
  const std::string stamp = timestamp();
  std::size_t from = 0;
  do {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    std::fprintf(file_, "%s %.*s\n", stamp.c_str(), static_cast<int>(end - from),
                 text.data() + from);
    from = end + 1;
  } while (from < text.size());
  std::fflush(file_);
  if (!quiet_) {
    // On a terminal a progress line may stand on the current line: clear it first (the
    // progress display redraws itself on its next update).
    if (::isatty(STDOUT_FILENO)) std::fputs("\r\033[K", stdout);
    std::fputs(text.c_str(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
  }
}

// ---- run.json

std::string run_json_text(const RunSummary& s) {
  std::string j = "{\n";
  const auto field = [&j](const char* key, const std::string& value) {
    if (j.size() > 2) j += ",\n";
    j += "  " + json_string(key) + ": " + value;
  };
  field("particles", json_integer(s.particles));
  field("fluid_particles", json_integer(s.fluid_particles));
  field("steps", json_integer(s.steps));
  field("sim_time", json_number(s.sim_time));
  field("wall_seconds", json_number(s.wall_seconds));
  field("ns_per_particle_step", json_number(s.ns_per_particle_step));
  field("interactions_per_second", json_number(s.interactions_per_second));
  field("ranks", json_integer(s.ranks));
  field("threads", json_integer(s.threads));
  field("peak_memory_bytes", json_integer(s.peak_memory_bytes));
  std::string excluded = "{";
  for (const auto& [reason, count] : s.excluded)
    excluded +=
        (excluded.size() > 1 ? ", " : "") + json_string(reason) + ": " + json_integer(count);
  field("excluded", excluded + "}");
  field("dt_clamped", json_integer(s.dt_clamped));
  field("no_penetration", json_integer(s.no_penetration));
  field("shifting", json_integer(s.shifting));
  field("shift_moved", json_integer(s.shift_moved));
  field("shift_capped", json_integer(s.shift_capped));
  field("exit_reason", json_string(s.exit_reason));
  field("kernel", json_string(s.kernel));
  field("viscosity", json_string(s.viscosity));
  field("density_diffusion", json_string(s.density_diffusion));
  field("integrator", json_string(s.integrator));
  field("rebalances", json_integer(s.rebalances));
  field("halo_passes_hidden", json_number(s.halo_passes_hidden));
  std::string ranks = "[";
  for (const RankFigures& r : s.per_rank) {
    ranks += std::string(ranks.size() > 1 ? "," : "") + "\n    {\"rank\": " + json_integer(r.rank) +
             ", \"particles\": " + json_integer(r.particles) +
             ", \"halo_particles\": " + json_number(r.halo_particles) +
             ", \"halo_sent\": " + json_number(r.halo_sent) +
             ", \"neighbour_ranks\": " + json_integer(r.neighbour_ranks) +
             ", \"compute_seconds\": " + json_number(r.compute_seconds) +
             ", \"communication_seconds\": " + json_number(r.communication_seconds) +
             ", \"wait_seconds\": " + json_number(r.wait_seconds) +
             ", \"migrated_out\": " + json_integer(r.migrated_out) + "}";
  }
  field("per_rank", ranks + (s.per_rank.empty() ? "]" : "\n  ]"));
  if (!s.floating.empty()) {
    const auto vec = [](const std::array<double, 3>& v) {
      return "[" + json_number(v[0]) + ", " + json_number(v[1]) + ", " + json_number(v[2]) + "]";
    };
    std::string bodies = "[";
    for (const FloatingFigures& f : s.floating)
      bodies += std::string(bodies.size() > 1 ? "," : "") +
                "\n    {\"mkbound\": " + json_integer(f.mkbound) +
                ", \"center\": " + vec(f.center) +
                ", \"displacement\": " + json_number(f.displacement) +
                ", \"angles_deg\": " + vec(f.angles_deg) +
                ", \"max_speed\": " + json_number(f.max_speed) + "}";
    field("floating", bodies + "\n  ]");
  }
  return j + "\n}\n";
}

void write_run_json(const std::string& rundir, const RunSummary& s) {
  write_file_atomically((fs::path(rundir) / "run.json").string(), run_json_text(s));
}

// ---- Progress

std::string progress_line(double t, double t_end, std::int64_t steps, double dt,
                          std::uint64_t particles, double elapsed_s) {
  const double percent = t_end > 0 ? 100.0 * t / t_end : 0.0;
  std::string eta = "--";
  if (t >= t_end && t_end > 0)
    eta = "0s";
  else if (t > 0 && elapsed_s > 0)
    eta = duration_text(elapsed_s * (t_end - t) / t);
  char text[160];
  std::snprintf(text, sizeof text,
                "t %.3f/%.3f s (%.1f%%)  step %lld  dt %.1e  particles %llu  ETA %s", t, t_end,
                percent, static_cast<long long>(steps), dt,
                static_cast<unsigned long long>(particles), eta.c_str());
  return text;
}

Progress::Progress(double t_end, bool enabled, double interval_s)
    : t_end_(t_end),
      enabled_(enabled),
      tty_(isatty(STDOUT_FILENO) == 1),
      start_wall_(0),
      interval_s_(interval_s) {
  start_wall_ = now();
}

double Progress::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void Progress::update(double t, std::int64_t steps, double dt, std::uint64_t particles) {
  if (!enabled_ || finished_) return;
  t_ = t;
  steps_ = steps;
  dt_ = dt;
  particles_ = particles;
  have_state_ = true;
  const double wall = now();
  const double every = tty_ ? kTerminalRefreshSeconds : interval_s_;
  if (last_print_ >= 0 && wall - last_print_ < every) return;
  last_print_ = wall;
  print();
}

void Progress::print() {
  const std::string line = progress_line(t_, t_end_, steps_, dt_, particles_, now() - start_wall_);
  if (tty_) {
    // Pad with blanks so that a shorter line fully covers the one on screen.
    const std::size_t pad = last_width_ > line.size() ? last_width_ - line.size() : 0;
    std::fprintf(stdout, "\r%s%*s", line.c_str(), static_cast<int>(pad), "");
    last_width_ = line.size();
  } else {
    std::fprintf(stdout, "%s\n", line.c_str());
  }
  std::fflush(stdout);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (have_state_) print();
  if (tty_ && last_width_ > 0) {
    std::fputc('\n', stdout);
    std::fflush(stdout);
  }
}

}  // namespace sph::solver
