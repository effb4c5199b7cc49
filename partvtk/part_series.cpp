#include "partvtk/part_series.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/error.hpp"
#include "io/part_names.hpp"

namespace sph::partvtk {
namespace {

namespace fs = std::filesystem;

std::string stem_of(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "part_%04d", index);
  return name;
}

std::string window_text(std::optional<int> first, std::optional<int> last) {
  std::string s;
  if (first) s += "--first " + std::to_string(*first);
  if (last) s += std::string(s.empty() ? "" : " ") + "--last " + std::to_string(*last);
  return s;
}

}  // namespace

std::optional<int> part_index(const std::string& name) {
  return sph::part_index(name);
}

std::vector<PartFile> list_parts(const std::string& rundir) {
  std::error_code ec;
  const SourceLocation where{rundir, 0, {}};
  if (!fs::exists(rundir, ec))
    throw InputError(where, "the run directory does not exist",
                     "give a run directory made by gencase and run by the solver");
  if (!fs::is_directory(rundir, ec))
    throw InputError(where, "is not a directory",
                     "give the run directory (the folder that holds case.xml and parts/)");
  const fs::path parts_dir = fs::path(rundir) / "parts";
  if (!fs::is_directory(parts_dir, ec))
    throw InputError({parts_dir.string(), 0, {}}, "the run directory has no parts/ folder",
                     "run the solver on it first (solver " + rundir + ")");
  std::vector<PartFile> parts;
  for (const fs::directory_entry& entry : fs::directory_iterator(parts_dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::optional<int> index = part_index(name);
    if (index) parts.push_back({*index, entry.path().string(), stem_of(*index)});
  }
  if (ec) throw IoError(parts_dir.string(), "cannot list the directory: " + ec.message());
  if (parts.empty())
    throw InputError({parts_dir.string(), 0, {}}, "holds no part file (part_NNNN.h5)",
                     "run the solver on the run directory first (solver " + rundir + ")");
  std::sort(parts.begin(), parts.end(),
            [](const PartFile& a, const PartFile& b) { return a.index < b.index; });
  return parts;
}

std::vector<PartFile> select_parts(const std::vector<PartFile>& parts, std::optional<int> first,
                                   std::optional<int> last) {
  if (first && last && *first > *last)
    throw InputError(
        {"--first " + std::to_string(*first) + " --last " + std::to_string(*last), 0, {}},
        "the first part comes after the last", "give --first at most --last");
  std::vector<PartFile> chosen;
  for (const PartFile& p : parts)
    if ((!first || p.index >= *first) && (!last || p.index <= *last)) chosen.push_back(p);
  if (chosen.empty()) {
    const std::string there = parts.size() == 1
                                  ? "the run has only part " + std::to_string(parts.front().index)
                                  : "the run has parts " + std::to_string(parts.front().index) +
                                        " to " + std::to_string(parts.back().index) + " (" +
                                        std::to_string(parts.size()) + " files)";
    throw InputError({window_text(first, last), 0, {}}, "selects no part file",
                     there + "; choose --first/--last within them");
  }
  return chosen;
}

}  // namespace sph::partvtk
