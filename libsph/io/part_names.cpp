#include "io/part_names.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace sph {

std::string part_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "part_%04d.h5", index);
  return name;
}

std::optional<int> part_index(const std::string& name) {
  const std::string prefix = "part_", suffix = ".h5";
  if (name.size() < prefix.size() + 4 + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return std::nullopt;
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  const int index = std::stoi(digits);
  if (part_file_name(index) != name) return std::nullopt;  // e.g. part_00042.h5: not a part
  return index;
}

std::string floating_series_name(int mk) {
  return "floating/mk" + std::to_string(mk) + ".csv";
}

std::vector<std::pair<int, std::string>> floating_series_files(const std::string& rundir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<int, std::string>> out;
  std::error_code ec;
  const fs::path dir = fs::path(rundir) / "floating";
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 7 || name.size() > 16 || !name.starts_with("mk") || !name.ends_with(".csv"))
      continue;
    const std::string digits = name.substr(2, name.size() - 6);
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const int mk = std::stoi(digits);
    if (fs::path(floating_series_name(mk)).filename() != name) continue;  // mk060.csv: not one
    out.emplace_back(mk, e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sph
