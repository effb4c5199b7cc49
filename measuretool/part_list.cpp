#include "measuretool/part_list.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "io/part_names.hpp"

namespace sph::measure {

namespace {

/// NNNN of "part_NNNN.h5" (at least 4 digits), or -1.
long part_index(const std::string& name) {
  const std::optional<int> index = sph::part_index(name);
  return index ? *index : -1;
}

std::string part_name(long index) {
  return sph::part_file_name(static_cast<int>(index));
}

}  // namespace

std::vector<PartFile> select_parts(const std::string& rundir, std::optional<long> first,
                                   std::optional<long> last) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(rundir, ec)) {
    throw IoError(rundir, fs::exists(rundir, ec)
                              ? "is not a folder: give the run directory (made by gencase)"
                              : "no such run directory: check the path (gencase CASE.xml "
                                "RUNDIR makes one, the solver fills RUNDIR/parts)");
  }
  const fs::path parts = fs::path(rundir) / "parts";
  if (!fs::is_directory(parts, ec)) {
    throw IoError(parts.string(),
                  "no parts folder: run the solver on the run directory first "
                  "(solver " +
                      rundir + ")");
  }
  std::map<long, std::string> found;
  for (const fs::directory_entry& e : fs::directory_iterator(parts, ec)) {
    const long index = part_index(e.path().filename().string());
    if (index >= 0) found[index] = e.path().string();
  }
  if (ec) throw IoError(parts.string(), "cannot list the folder: " + ec.message());
  if (found.empty()) {
    throw IoError(parts.string(), "holds no part_NNNN.h5: run the solver (solver " + rundir +
                                      ") or check the run directory");
  }
  for (const auto& [bound, option] : {std::pair{first, "--first"}, std::pair{last, "--last"}}) {
    if (bound && !found.contains(*bound)) {
      throw IoError((parts / part_name(*bound)).string(),
                    std::string("no such part (") + option + " " + std::to_string(*bound) +
                        "); the run has parts " + std::to_string(found.begin()->first) + " to " +
                        std::to_string(found.rbegin()->first));
    }
  }
  const long lo = first.value_or(found.begin()->first);
  const long hi = last.value_or(found.rbegin()->first);
  std::vector<PartFile> selected;
  for (auto it = found.lower_bound(lo); it != found.end() && it->first <= hi; ++it) {
    if (!selected.empty() && it->first != selected.back().index + 1) {
      throw IoError((parts / part_name(selected.back().index + 1)).string(),
                    "missing: the parts around it are there, so the series would have a hole; "
                    "measure the parts on either side with --first/--last, or restore it");
    }
    selected.push_back({it->first, it->second});
  }
  if (selected.empty()) {
    throw IoError(parts.string(), "no part between " + std::to_string(lo) + " and " +
                                      std::to_string(hi) + ": check --first/--last");
  }
  return selected;
}

}  // namespace sph::measure
