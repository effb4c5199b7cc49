#include "solver/run/exclusion.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace sph::solver {

void exclude_particles(ParticleState& s, std::vector<std::uint32_t>& cost,
                       const ExclusionRule& rule, double time, std::int64_t step,
                       std::vector<ExcludedParticle>& out) {
  constexpr auto kFluid = static_cast<std::uint8_t>(ParticleType::kFluid);
  const std::uint64_t n = s.owned;
  std::vector<std::uint8_t> keep(s.size(), 1);
  const double rmin = rule.rho_min, rmax = rule.rho_max;
  const std::array<Vec3, 2>& domain = rule.domain;
  std::uint64_t dropped = 0;
  for (std::uint64_t r = 0; r < n; ++r) {
    if (s.type[r] != kFluid) continue;
    const double* p = &s.pos[3 * r];
    const float* v = &s.vel[3 * r];
    const float rho = s.rho[r];
    ExclusionReason why{};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) ||
        !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
        !std::isfinite(rho)) {
      why = ExclusionReason::kNotFinite;
    } else if (p[0] < domain[0].x || p[0] > domain[1].x || p[1] < domain[0].y ||
               p[1] > domain[1].y || p[2] < domain[0].z || p[2] > domain[1].z) {
      why = ExclusionReason::kOutOfDomain;
    } else if (rho < rmin) {
      why = ExclusionReason::kDensityLow;
    } else if (rho > rmax) {
      why = ExclusionReason::kDensityHigh;
    } else {
      continue;
    }
    keep[r] = 0;
    ++dropped;
    ExcludedParticle e;
    e.id = s.id[r];
    e.type = s.type[r];
    e.mk = s.mk[r];
    for (int c = 0; c < 3; ++c) {
      e.pos[c] = p[c];
      e.vel[c] = v[c];
    }
    e.rho = rho;
    e.time = time;
    e.step = step;
    e.reason = why;
    out.push_back(e);
  }
  if (dropped > 0) {
    s.compact(keep);
    if (cost.size() == n) {  // the measured costs stay with their rows
      std::size_t w = 0;
      for (std::size_t r = 0; r < n; ++r)
        if (keep[r]) cost[w++] = cost[r];
      cost.resize(w);
    }
  }
}

void share_exclusions(const Ranks& ranks, std::vector<ExcludedParticle>& list,
                      std::size_t first_new) {
  // Every rank keeps the whole list; a step's exclusions are ordered by id, so the list is the
  // same for any number of ranks.
  if (ranks.size() > 1) {
    const std::span<const ExcludedParticle> mine(list.data() + first_new, list.size() - first_new);
    // Most steps exclude nothing: a sum (log P) first, the gather (P) only when needed.
    if (ranks.sum(static_cast<std::uint64_t>(mine.size())) == 0) return;
    std::vector<ExcludedParticle> all = ranks.all_gather(mine);
    list.resize(first_new);
    list.insert(list.end(), all.begin(), all.end());
  }
  std::sort(list.begin() + static_cast<long>(first_new), list.end(),
            [](const ExcludedParticle& a, const ExcludedParticle& b) { return a.id < b.id; });
}

}  // namespace sph::solver
