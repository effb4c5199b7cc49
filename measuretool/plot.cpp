#include "measuretool/plot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/part_names.hpp"
#include "measuretool/plot_script.hpp"

extern char** environ;

namespace sph::measure {

namespace {

/// Runs the plot script on `inputs`, into `png` through a temporary; `option` names the flag.
void run_plot_script(const std::vector<std::string>& inputs, const std::string& png,
                     const std::string& option) {
  if (::access(kPython, X_OK) != 0) {
    throw IoError(kPython, "not found, so " + option +
                               " cannot draw: install python3-matplotlib "
                               "(scripts/install_deps.sh) or leave out " +
                               option);
  }
  const std::string tmp = temporary_path_for(png);
  std::vector<std::string> args{"python3", "-c", kPlotScript};
  args.insert(args.end(), inputs.begin(), inputs.end());
  args.push_back(tmp);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    throw IoError(kPython, "cannot start it for " + option + ": " + std::strerror(spawned));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      discard_temporary(tmp);
      throw IoError(kPython, "lost the " + option + " subprocess: " + std::strerror(errno));
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    discard_temporary(tmp);
    throw IoError(png, "the plot failed (python3 exited with status " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                           ", its message is above); is python3-matplotlib installed?");
  }
  commit_temporary(tmp, png);
}

}  // namespace

void plot_series(const std::string& csv, const std::string& png) {
  run_plot_script({csv}, png, "--plot");
}

void plot_series_text(const std::string& csv, const std::function<std::string()>& text,
                      const std::string& png) {
  if (!csv.empty()) {
    plot_series(csv, png);
    return;
  }
  const std::string temporary = temporary_path_for(png + ".csv");
  write_file_atomically(temporary, text());
  try {
    plot_series(temporary, png);
  } catch (...) {
    discard_temporary(temporary);
    throw;
  }
  discard_temporary(temporary);
}

void plot_bodies(const std::string& rundir, const std::string& png) {
  std::vector<std::string> inputs;
  for (const auto& [mk, path] : floating_series_files(rundir)) inputs.push_back(path);
  if (inputs.empty())
    throw InputError({(std::filesystem::path(rundir) / "floating").string(), 0, ""},
                     "holds no floating body series (mkMK.csv)",
                     "--bodies-plot needs a run with floating bodies, run by the solver");
  run_plot_script(inputs, png, "--bodies-plot");
}

}  // namespace sph::measure
