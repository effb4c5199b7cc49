#pragma once
// --plot: the series as a PNG, drawn by matplotlib in a /usr/bin/python3 subprocess.

#include <functional>
#include <string>

namespace sph::measure {

/// The Python interpreter --plot runs (Debian's, where python3-matplotlib installs).
inline constexpr const char* kPython = "/usr/bin/python3";

/// Plots the series CSV `csv` into `png` (written under a temporary name, renamed when the
/// plot succeeded), running measuretool/plot_series.py with kPython. Throws IoError when the
/// interpreter is missing or the script fails (its own message is on stderr).
void plot_series(const std::string& csv, const std::string& png);

/// The same from `csv`, the file the series was written to, or when that is "" from a temporary
/// CSV of `text()` beside the PNG, removed afterwards (measuretool --plot, computeforces --plot).
void plot_series_text(const std::string& csv, const std::function<std::string()>& text,
                      const std::string& png);

/// Plots the floating bodies' series RUNDIR/floating/mkMK.csv (all of them, by mk) into `png`,
/// as plot_series does. Throws InputError when the run has none.
void plot_bodies(const std::string& rundir, const std::string& png);

}  // namespace sph::measure
