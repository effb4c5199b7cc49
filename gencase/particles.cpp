#include "gencase/particles.hpp"

#include <omp.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sph::gencase {
namespace {

constexpr std::size_t kCodeSpace = 65536;

ParticleType type_of(NodeCode code, const CaseDef& c, int* mk_local) {
  if (code <= c.mkfluid_count) {
    *mk_local = code - 1;
    return ParticleType::kFluid;
  }
  *mk_local = code - c.mkfluid_count - 1;
  if (c.floating_of(*mk_local)) return ParticleType::kFloating;
  return c.is_moving_bound(*mk_local) ? ParticleType::kMoving : ParticleType::kFixed;
}

}  // namespace

GeneratedParticles collect_particles(const NodeGrid& grid, const CaseDef& c) {
  const auto n = grid.size();
  const std::int64_t slabs = n[2];  // one chunk per z slab: the order is independent of threads
  const std::vector<NodeCode>& codes = grid.codes();
  const std::uint64_t per_slab = static_cast<std::uint64_t>(n[0] * n[1]);

  // Pass 1: which codes occur.
  std::vector<std::uint8_t> present(kCodeSpace, 0);
#pragma omp parallel
  {
    std::vector<std::uint8_t> local(kCodeSpace, 0);
#pragma omp for schedule(static) nowait
    for (std::int64_t k = 0; k < slabs; ++k) {
      const NodeCode* row = codes.data() + static_cast<std::uint64_t>(k) * per_slab;
      for (std::uint64_t q = 0; q < per_slab; ++q) local[row[q]] = 1;
    }
#pragma omp critical
    for (std::size_t i = 0; i < kCodeSpace; ++i) present[i] |= local[i];
  }

  // Blocks in output order.
  GeneratedParticles out;
  for (std::size_t code = 1; code < kCodeSpace; ++code) {
    if (!present[code]) continue;
    MkBlock b;
    b.mk = static_cast<std::uint16_t>(code);
    b.type = type_of(static_cast<NodeCode>(code), c, &b.mk_local);
    out.blocks.push_back(b);
  }
  std::stable_sort(out.blocks.begin(), out.blocks.end(), [](const MkBlock& a, const MkBlock& b) {
    return a.type != b.type ? a.type < b.type : a.mk < b.mk;
  });
  std::vector<std::int32_t> block_of(kCodeSpace, -1);
  for (std::size_t b = 0; b < out.blocks.size(); ++b)
    block_of[out.blocks[b].mk] = static_cast<std::int32_t>(b);
  const std::size_t nblocks = out.blocks.size();

  // Pass 2: counts per (slab, block); offsets by prefix sums in (block, slab) order.
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(slabs) * nblocks, 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < slabs; ++k) {
    const NodeCode* row = codes.data() + static_cast<std::uint64_t>(k) * per_slab;
    std::uint64_t* cnt = counts.data() + static_cast<std::size_t>(k) * nblocks;
    for (std::uint64_t q = 0; q < per_slab; ++q) {
      if (row[q] != kEmptyNode) ++cnt[block_of[row[q]]];
    }
  }
  std::vector<std::uint64_t> offsets(counts.size());
  std::uint64_t total = 0;
  for (std::size_t b = 0; b < nblocks; ++b) {
    out.blocks[b].begin = total;
    for (std::int64_t k = 0; k < slabs; ++k) {
      const std::size_t at = static_cast<std::size_t>(k) * nblocks + b;
      offsets[at] = total;
      total += counts[at];
    }
    out.blocks[b].count = total - out.blocks[b].begin;
    out.counts[static_cast<int>(out.blocks[b].type)] += out.blocks[b].count;
  }

  // Pass 3: fill the rows.
  ParticleArrays& a = out.arrays;
  a.resize(total);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < slabs; ++k) {
    std::uint64_t* next = offsets.data() + static_cast<std::size_t>(k) * nblocks;
    for (std::int64_t j = 0; j < n[1]; ++j) {
      for (std::int64_t i = 0; i < n[0]; ++i) {
        const NodeCode code = codes[grid.index(i, j, k)];
        if (code == kEmptyNode) continue;
        const std::uint64_t row = next[block_of[code]]++;
        const Vec3 p = grid.position(i, j, k);
        a.id[row] = row;
        a.type[row] = static_cast<std::uint8_t>(out.blocks[block_of[code]].type);
        a.mk[row] = code;
        a.pos[3 * row] = p.x;
        a.pos[3 * row + 1] = p.y;
        a.pos[3 * row + 2] = p.z;
        a.vel[3 * row] = a.vel[3 * row + 1] = a.vel[3 * row + 2] = 0.0f;
        a.rho[row] = 0.0f;
      }
    }
  }

  // Bounds and the fluid's vertical extent.
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  double ftop = -inf, fbottom = inf;
#pragma omp parallel for reduction(min : fbottom) reduction(max : ftop)
  for (std::uint64_t r = 0; r < total; ++r) {
    if (a.type[r] == static_cast<std::uint8_t>(ParticleType::kFluid)) {
      ftop = std::max(ftop, a.pos[3 * r + 2]);
      fbottom = std::min(fbottom, a.pos[3 * r + 2]);
    }
  }
  for (int ax = 0; ax < 3; ++ax) {
    double mn = inf, mx = -inf;
#pragma omp parallel for reduction(min : mn) reduction(max : mx)
    for (std::uint64_t r = 0; r < total; ++r) {
      mn = std::min(mn, a.pos[3 * r + ax]);
      mx = std::max(mx, a.pos[3 * r + ax]);
    }
    lo[ax] = mn;
    hi[ax] = mx;
  }
  out.lower = lo;
  out.upper = hi;
  out.fluid.has_fluid = out.counts[static_cast<int>(ParticleType::kFluid)] > 0;
  out.fluid.fluid_top = out.fluid.has_fluid ? ftop : 0;
  out.fluid.fluid_bottom = out.fluid.has_fluid ? fbottom : 0;
  return out;
}

void set_initial_density(GeneratedParticles& p, const NodeGrid& grid, const CaseDef& c,
                         const ResolvedConstants& k) {
  ParticleArrays& a = p.arrays;
  const int mode = c.constants.rhopgradient;
  const auto n = grid.size();
  // Top fluid node z of each vertical column (mode 2).
  std::vector<double> column_top;
  const Vec3 origin = grid.position(0, 0, 0);
  const double dp = grid.dp();
  auto column = [&](std::uint64_t r) {
    const auto i = static_cast<std::int64_t>(std::llround((a.pos[3 * r] - origin.x) / dp));
    const auto j =
        grid.dim() == 2
            ? 0
            : static_cast<std::int64_t>(std::llround((a.pos[3 * r + 1] - origin.y) / dp));
    return static_cast<std::size_t>(i + n[0] * j);
  };
  const std::uint8_t fluid = static_cast<std::uint8_t>(ParticleType::kFluid);
  if (mode != 1) {
    column_top.assign(static_cast<std::size_t>(n[0] * n[1]),
                      -std::numeric_limits<double>::infinity());
    for (std::uint64_t r = 0; r < a.size(); ++r) {
      if (a.type[r] == fluid)
        column_top[column(r)] = std::max(column_top[column(r)], a.pos[3 * r + 2]);
    }
  }
  const double rho0 = k.rho0, g = k.gravity_norm, b = k.b, inv_gamma = 1.0 / k.gamma;
  const double global_top = p.fluid.fluid_top;
  // The fluid top next to a boundary particle: its own column's, else the highest of the
  // columns within the kernel support 2h (a wall beside the water); none farther away.
  const auto reach = static_cast<std::int64_t>(std::floor(2 * k.h / dp + 1e-9));
  auto top_near = [&](std::uint64_t r) {
    const std::size_t own = column(r);
    if (std::isfinite(column_top[own])) return column_top[own];
    const std::int64_t i0 = static_cast<std::int64_t>(own % static_cast<std::size_t>(n[0]));
    const std::int64_t j0 = static_cast<std::int64_t>(own / static_cast<std::size_t>(n[0]));
    double top = -std::numeric_limits<double>::infinity();
    for (std::int64_t j = std::max<std::int64_t>(0, j0 - reach);
         j <= std::min(n[1] - 1, j0 + reach); ++j) {
      for (std::int64_t i = std::max<std::int64_t>(0, i0 - reach);
           i <= std::min(n[0] - 1, i0 + reach); ++i) {
        top = std::max(top, column_top[static_cast<std::size_t>(i + n[0] * j)]);
      }
    }
    return top;
  };
#pragma omp parallel for schedule(static)
  for (std::uint64_t r = 0; r < a.size(); ++r) {
    double rho = rho0;
    if (mode != 1 && b > 0) {
      double top = a.type[r] == fluid ? column_top[column(r)] : top_near(r);
      if (mode == 3 && std::isfinite(top)) top = global_top;
      // The free surface lies half a spacing above the top particle's centre: each particle
      // stands for a cube of water of side dp, so that is the depth whose weight it carries.
      const double depth = top + 0.5 * dp - a.pos[3 * r + 2];
      if (depth > 0) rho = rho0 * std::pow(1.0 + rho0 * g * depth / b, inv_gamma);
    }
    a.rho[r] = static_cast<float>(rho);
  }
}

}  // namespace sph::gencase
