#include "solver/gauges/wall_loads.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "solver/floating/exact_sum.hpp"

namespace sph::solver {
namespace {

/// For each mk 0..65535, the targets that hold it (an index list per mk, most empty).
struct TargetsOfMk {
  std::vector<std::vector<std::uint32_t>> of;
  explicit TargetsOfMk(std::span<const LoadTarget> targets) {
    std::uint16_t top = 0;
    for (const LoadTarget& t : targets)
      for (std::uint16_t mk : t.mk) top = std::max(top, mk);
    of.resize(static_cast<std::size_t>(top) + 1);
    for (std::size_t k = 0; k < targets.size(); ++k)
      for (std::uint16_t mk : targets[k].mk) of[mk].push_back(static_cast<std::uint32_t>(k));
  }
  std::span<const std::uint32_t> operator[](std::uint16_t mk) const {
    if (mk >= of.size()) return {};
    return of[mk];
  }
};

}  // namespace

std::string parse_mkbound_list(const std::string& text, int mkfluid_count, std::vector<int>& out) {
  out.clear();
  const int top = 65535 - mkfluid_count - 1;
  std::string problem;
  const auto value = [&](const std::string& v) {
    int x = -1;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size() || x < 0 || x > top) {
      if (problem.empty())
        problem = "'" + v + "' is not a boundary mk (0 to " + std::to_string(top) + ")";
      return -1;
    }
    return x;
  };
  for (std::size_t at = 0; at <= text.size();) {
    std::size_t end = text.find(',', at);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(at, end - at);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    const std::size_t dash = item.find('-', 1);
    const int first = value(item.substr(0, dash));
    const int last = dash == std::string::npos ? first : value(item.substr(dash + 1));
    if (!problem.empty()) return problem;
    if (last < first) return "the range '" + item + "' runs backwards";
    for (int m = first; m <= last; ++m) out.push_back(m);
    at = end + 1;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return "";
}

std::vector<WallLoad> sum_wall_loads(const ParticleState& s, std::span<const float> ace,
                                     const MaterialTable& materials,
                                     std::span<const LoadTarget> targets, const Ranks& peers) {
  const TargetsOfMk which(targets);
  const bool by_material = s.has(Field::material);
  // The rows summed, once: (row, target) pairs in row order.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> terms_of;
  for (std::size_t r = 0; r < s.owned; ++r)
    for (std::uint32_t t : which[s.mk[r]]) terms_of.emplace_back(static_cast<std::uint32_t>(r), t);
  const std::size_t n_targets = targets.size();
  std::vector<std::uint64_t> counts(n_targets, 0);
  for (const auto& [r, t] : terms_of) ++counts[t];
  peers.sum(std::span<std::uint64_t>(counts));
  std::vector<std::uint64_t> bound(6 * n_targets);
  for (std::size_t t = 0; t < n_targets; ++t)
    std::fill(bound.begin() + 6 * t, bound.begin() + 6 * t + 6, counts[t]);
  ExactSum sum(std::move(bound));
  std::vector<double> values(6 * terms_of.size());
  std::vector<double>& maxima = sum.maxima();
  for (std::size_t k = 0; k < terms_of.size(); ++k) {
    const auto [r, t] = terms_of[k];
    const std::uint8_t m = by_material ? s.material[r] : s.type[r];
    const double mass = materials[m].mass;
    const Vec3 f = Vec3{ace[3 * r], ace[3 * r + 1], ace[3 * r + 2]} * mass;
    const Vec3 d = Vec3{s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]} - targets[t].point;
    const Vec3 torque = cross(d, f);
    double* v = values.data() + 6 * k;
    v[0] = f.x, v[1] = f.y, v[2] = f.z, v[3] = torque.x, v[4] = torque.y, v[5] = torque.z;
    for (int i = 0; i < 6; ++i) maxima[6 * t + i] = std::max(maxima[6 * t + i], std::fabs(v[i]));
  }
  sum.fix_grid(peers);
  std::vector<std::int64_t>& sums = sum.sums();
  for (std::size_t k = 0; k < terms_of.size(); ++k) {
    const std::uint32_t t = terms_of[k].second;
    for (int i = 0; i < 6; ++i) sums[6 * t + i] += sum.quantise(6 * t + i, values[6 * k + i]);
  }
  const std::vector<double> total = sum.finish(peers);
  std::vector<WallLoad> out(n_targets);
  for (std::size_t t = 0; t < n_targets; ++t) {
    const double* v = total.data() + 6 * t;
    out[t] = {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, counts[t]};
  }
  return out;
}

std::vector<std::uint8_t> materials_of_mk(const ParticleState& s, const MaterialTable& materials,
                                          std::span<const std::uint16_t> mk, const Ranks& peers,
                                          unsigned* types) {
  std::vector<int> seen(MaterialTable::kMaxMaterials, 0);
  std::vector<int> type_seen(kParticleTypeCount, 0);
  for (std::size_t r = 0; r < s.owned; ++r) {
    if (!std::binary_search(mk.begin(), mk.end(), s.mk[r])) continue;
    seen[materials.material_of(s.type[r], s.mk[r])] = 1;
    type_seen[s.type[r]] = 1;
  }
  peers.max(std::span<int>(seen));
  peers.max(std::span<int>(type_seen));
  std::vector<std::uint8_t> out;
  for (std::size_t m = 0; m < seen.size(); ++m)
    if (seen[m]) out.push_back(static_cast<std::uint8_t>(m));
  *types = 0;
  for (std::size_t t = 0; t < type_seen.size(); ++t)
    if (type_seen[t]) *types |= 1u << t;
  return out;
}

}  // namespace sph::solver
