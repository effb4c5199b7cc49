#include "gencase/normals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sph::gencase {
namespace {

/// The slots of NormalsReport::moving_slot_nodes: along each axis, a run of wet nodes closed on
/// both sides by boundary nodes of different mk, at least one moving, narrower than `reach`.
void find_moving_slots(const NodeGrid& grid, const CaseDef& c, const std::vector<std::uint8_t>& wet,
                       double reach, NormalsReport& report) {
  const auto n = grid.size();
  const bool three = grid.dim() == 3;
  const auto last_fluid = static_cast<NodeCode>(c.mkfluid_count);
  const int widest =
      static_cast<int>(std::ceil(reach / grid.dp() - 1e-9)) - 1;  // width * dp < reach
  if (widest < 1 || c.motions.empty()) return;
  auto mkbound = [&](NodeCode code) { return static_cast<int>(code) - c.mkfluid_count - 1; };
  auto boundary = [&](NodeCode code) { return code != kEmptyNode && code > last_fluid; };
  const std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t count = 0, first = none;
  int first_width = 0, first_mk[2] = {0, 0};
  std::int64_t first_at[3] = {0, 0, 0};
  const std::int64_t nx = n[0], ny = n[1], nz = n[2];
  // The run of wet nodes through (i, j, k) along `axis`: its width in nodes, and the codes of
  // the nodes that close it on either side (kEmptyNode where it is wider than `widest` or
  // reaches the lattice's edge).
  auto run_through = [&](const std::int64_t at[3], int axis, NodeCode ends[2]) {
    int width = 1;
    for (int side = 0; side < 2; ++side) {
      ends[side] = kEmptyNode;
      std::int64_t idx[3] = {at[0], at[1], at[2]};
      for (;;) {
        idx[axis] += side == 0 ? -1 : 1;
        if (idx[axis] < 0 || idx[axis] >= n[axis]) break;
        const std::uint64_t r = grid.index(idx[0], idx[1], idx[2]);
        if (!wet[r]) {
          ends[side] = grid.at(r);
          break;
        }
        if (++width > widest) return width;
      }
    }
    return width;
  };
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const std::uint64_t q = grid.index(i, j, k);
        if (!wet[q]) continue;
        const std::int64_t at[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          if (axis == 1 && !three) continue;
          NodeCode ends[2];
          const int width = run_through(at, axis, ends);
          if (width > widest || !boundary(ends[0]) || !boundary(ends[1]) || ends[0] == ends[1])
            continue;
          const bool moving0 = c.is_moving_bound(mkbound(ends[0]));
          if (!moving0 && !c.is_moving_bound(mkbound(ends[1]))) continue;
          ++count;
#pragma omp critical(moving_slot_first)
          if (q < first) {
            first = q;
            for (int a = 0; a < 3; ++a) first_at[a] = at[a];
            first_width = width;
            first_mk[0] = mkbound(ends[moving0 ? 0 : 1]);
            first_mk[1] = mkbound(ends[moving0 ? 1 : 0]);
          }
          break;  // a node counts once
        }
      }
  report.moving_slot_nodes = count;
  if (first != none) {
    report.slot_at = grid.position(first_at[0], first_at[1], first_at[2]);
    report.slot_width = first_width;
    report.slot_mkbound[0] = first_mk[0];
    report.slot_mkbound[1] = first_mk[1];
  }
}

}  // namespace

NormalsReport compute_boundary_normals(GeneratedParticles& p, const NodeGrid& grid,
                                       const CaseDef& c, const std::array<Vec3, 2>& domain,
                                       double reach) {
  NormalsReport report;
  const auto n = grid.size();
  const double dp = grid.dp();
  const bool three = grid.dim() == 3;
  const std::uint64_t nodes = grid.node_count();
  const NodeCode last_fluid = static_cast<NodeCode>(c.mkfluid_count);
  const double tol = 1e-9 * dp;
  auto inside_domain = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    const Vec3 x = grid.position(i, j, k);
    return x.x >= domain[0].x - tol && x.x <= domain[1].x + tol && x.z >= domain[0].z - tol &&
           x.z <= domain[1].z + tol &&
           (!three || (x.y >= domain[0].y - tol && x.y <= domain[1].y + tol));
  };

  // Flood fill from the fluid nodes, one axis step at a time, through fluid and empty nodes.
  std::vector<std::uint8_t> wet(nodes, 0);
  std::vector<std::uint64_t> queue;
  for (std::int64_t k = 0; k < n[2]; ++k)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t i = 0; i < n[0]; ++i) {
        const std::uint64_t q = grid.index(i, j, k);
        const NodeCode code = grid.at(q);
        if (code != kEmptyNode && code <= last_fluid && inside_domain(i, j, k)) {
          wet[q] = 1;
          queue.push_back(q);
        }
      }
  const std::int64_t nx = n[0], ny = n[1];
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint64_t q = queue[head];
    const std::int64_t i = static_cast<std::int64_t>(q % static_cast<std::uint64_t>(nx));
    const std::int64_t j = static_cast<std::int64_t>((q / static_cast<std::uint64_t>(nx)) %
                                                     static_cast<std::uint64_t>(ny));
    const std::int64_t k = static_cast<std::int64_t>(q / static_cast<std::uint64_t>(nx * ny));
    const std::int64_t step[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 0, 1},
                                     {0, 0, -1}, {0, 1, 0},  {0, -1, 0}};
    for (int s = 0; s < (three ? 6 : 4); ++s) {
      const std::int64_t a = i + step[s][0], b = j + step[s][1], e = k + step[s][2];
      if (a < 0 || b < 0 || e < 0 || a >= n[0] || b >= n[1] || e >= n[2]) continue;
      const std::uint64_t r = grid.index(a, b, e);
      if (wet[r]) continue;
      const NodeCode code = grid.at(r);
      if (code > last_fluid || !inside_domain(a, b, e)) continue;  // boundary, or outside
      wet[r] = 1;
      queue.push_back(r);
    }
  }
  report.wet_nodes = queue.size();
  std::vector<std::uint64_t>().swap(queue);
  find_moving_slots(grid, c, wet, reach, report);

  // The nodes a moving boundary stands on at t = 0 are wet to every other boundary: the body
  // moves off them and the water takes them (the bed under a paddle faces up, not towards the
  // paddle's front). A code is never wet to its own particles.
  std::vector<std::uint8_t> moving_code(std::size_t{std::numeric_limits<NodeCode>::max()} + 1, 0);
  for (int code = c.mkfluid_count + 1; code < static_cast<int>(moving_code.size()); ++code)
    moving_code[code] =
        c.is_moving_bound(code - c.mkfluid_count - 1) || c.floating_of(code - c.mkfluid_count - 1)
            ? 1
            : 0;

  // Nearest point of the wet cubes to each boundary particle, within reach.
  ParticleArrays& a = p.arrays;
  const std::size_t rows = a.size();
  a.normal.assign(3 * rows, 0.0f);
  const auto span = static_cast<std::int64_t>(std::ceil(reach / dp)) + 1;
  const double half = 0.5 * dp;
  std::uint64_t with = 0, without = 0, moving = 0;
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : with, without, moving)
  for (std::int64_t r = 0; r < static_cast<std::int64_t>(rows); ++r) {
    const auto t = static_cast<ParticleType>(a.type[r]);
    if (t == ParticleType::kFluid) continue;
    if (t != ParticleType::kFixed) ++moving;
    const Vec3 x{a.pos[3 * r], a.pos[3 * r + 1], a.pos[3 * r + 2]};
    const NodeCode own = a.mk[r];
    const std::int64_t ci = grid.snap(0, x.x), cj = three ? grid.snap(1, x.y) : 0,
                       ck = grid.snap(2, x.z);
    // The nearest points; several at the same distance (a convex edge or corner, where the
    // faces of the wet region are equally near) add up to the corner's point.
    double best = std::numeric_limits<double>::infinity();
    Vec3 nearest[8];
    int ties = 0;
    const double same = 1e-6 * dp * dp;
    const std::int64_t jlo = three ? std::max<std::int64_t>(cj - span, 0) : 0;
    const std::int64_t jhi = three ? std::min<std::int64_t>(cj + span, n[1] - 1) : 0;
    for (std::int64_t k = std::max<std::int64_t>(ck - span, 0);
         k <= std::min<std::int64_t>(ck + span, n[2] - 1); ++k)
      for (std::int64_t j = jlo; j <= jhi; ++j)
        for (std::int64_t i = std::max<std::int64_t>(ci - span, 0);
             i <= std::min<std::int64_t>(ci + span, n[0] - 1); ++i) {
          const std::uint64_t node = grid.index(i, j, k);
          const NodeCode code = grid.at(node);
          if (!wet[node] && !(moving_code[code] && code != own)) continue;
          const Vec3 w = grid.position(i, j, k);
          const Vec3 q{std::clamp(x.x, w.x - half, w.x + half),
                       three ? std::clamp(x.y, w.y - half, w.y + half) : x.y,
                       std::clamp(x.z, w.z - half, w.z + half)};
          const double d2 =
              (q.x - x.x) * (q.x - x.x) + (q.y - x.y) * (q.y - x.y) + (q.z - x.z) * (q.z - x.z);
          if (d2 < best - same) {
            best = d2;
            nearest[0] = q;
            ties = 1;
          } else if (d2 <= best + same && ties < 8) {
            bool seen = false;
            for (int t = 0; t < ties; ++t)
              seen = seen || (std::abs(nearest[t].x - q.x) + std::abs(nearest[t].y - q.y) +
                                  std::abs(nearest[t].z - q.z) <
                              1e-6 * dp);
            if (!seen) nearest[ties++] = q;
          }
        }
    if (!(best <= reach * reach)) {
      ++without;
      continue;
    }
    ++with;
    Vec3 to{0, 0, 0};
    for (int t = 0; t < ties; ++t) to = to + (nearest[t] - x);
    a.normal[3 * r] = static_cast<float>(2.0 * to.x);
    a.normal[3 * r + 1] = static_cast<float>(2.0 * to.y);
    a.normal[3 * r + 2] = static_cast<float>(2.0 * to.z);
  }
  // Wall thickness behind the fluid-facing layer, along its normal.
  report.layers_needed = std::max(1, static_cast<int>(std::ceil(reach / dp - 1.5 - 1e-9)));
  std::uint64_t thin = 0;
#pragma omp parallel for schedule(static) reduction(+ : thin)
  for (std::int64_t r = 0; r < static_cast<std::int64_t>(rows); ++r) {
    const float* nr = a.normal.data() + 3 * r;
    int axis = -1, nonzero = 0;
    for (int c = 0; c < 3; ++c)
      if (nr[c] != 0.0f) {
        axis = c;
        ++nonzero;
      }
    if (nonzero != 1 || std::abs(std::abs(nr[axis]) - dp) > 1e-3 * dp) continue;
    const std::int64_t sign = nr[axis] > 0 ? -1 : 1;  // into the wall
    std::int64_t idx[3] = {grid.snap(0, a.pos[3 * r]), three ? grid.snap(1, a.pos[3 * r + 1]) : 0,
                           grid.snap(2, a.pos[3 * r + 2])};
    int layers = 0;
    while (layers < report.layers_needed) {
      if (idx[axis] < 0 || idx[axis] >= n[axis]) break;
      if (grid.at(grid.index(idx[0], idx[1], idx[2])) <= last_fluid) break;  // empty or fluid
      ++layers;
      idx[axis] += sign;
    }
    if (layers < report.layers_needed) ++thin;
  }
  report.thin_wall = thin;
  report.with_normal = with;
  report.without = without;
  report.moving = moving;
  return report;
}

}  // namespace sph::gencase
