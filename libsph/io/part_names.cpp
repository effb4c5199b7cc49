#include "io/part_names.hpp"

#include <algorithm>
#include <cstdio>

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

}  // namespace sph
