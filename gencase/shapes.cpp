#include "gencase/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gencase/paint.hpp"

namespace sph::gencase {
namespace {

constexpr double kOnSurface = 1e-9;  // in units of dp: a node on the surface counts as inside

/// Clips `raw` to the grid and records whether anything was cut off, or everything.
IndexBox clip_and_flag(const NodeGrid& grid, const IndexBox& raw, DrawResult& result) {
  const IndexBox clipped = grid.clip(raw);
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && grid.dim() == 2) continue;
    if (clipped.lo[a] != raw.lo[a] || clipped.hi[a] != raw.hi[a]) result.clipped = true;
  }
  result.outside = clipped.empty();
  return clipped;
}

/// Which signed distances a draw mode takes (half = dp/2).
bool mode_takes(DrawMode mode, double d, double half) {
  switch (mode) {
    case DrawMode::kFull:
      return d <= kOnSurface * 2 * half;
    case DrawMode::kSolid:
      return d <= -half;
    case DrawMode::kFace:
      return d > -half && d <= half;
  }
  return false;
}

/// Nodes in the world-space box [lo, hi] grown by dp/2, clipped to the grid; flags clipping
/// (along y in a 2D case, clipping to the plane is the point and is not flagged).
IndexBox candidates(const NodeGrid& grid, Vec3 lo, Vec3 hi, DrawResult& result) {
  const double half = 0.5 * grid.dp();
  const Vec3 grow{half, grid.dim() == 2 ? 0.0 : half, half};
  const IndexBox raw = grid.covering(lo - grow, hi + grow);
  return clip_and_flag(grid, raw, result);
}

struct WorldBox {  // origin + three orthogonal edges
  Vec3 origin;
  std::array<Vec3, 3> edge;
};

WorldBox world_box(const Pen& pen, const BoxShape& box) {
  Vec3 lo = box.point, hi = box.point + box.size;
  for (int a = 0; a < 3; ++a) {
    if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
  }
  const Vec3 d = hi - lo;
  WorldBox w;
  w.origin = pen.transform.apply(lo);
  w.edge = {pen.transform.apply_linear({d.x, 0, 0}), pen.transform.apply_linear({0, d.y, 0}),
            pen.transform.apply_linear({0, 0, d.z})};
  return w;
}

DrawResult draw_aligned_box(NodeGrid& grid, const Pen& pen, const BoxShape& box) {
  DrawResult result;
  Vec3 lo = pen.transform.apply(box.point), hi = pen.transform.apply(box.point + box.size);
  lo = min(lo, hi);
  hi = max(pen.transform.apply(box.point), pen.transform.apply(box.point + box.size));
  // GenCase: each end snaps to the nearest lattice node (halves up); the range is inclusive.
  IndexBox snapped;
  for (int a = 0; a < 3; ++a) {
    snapped.lo[a] = grid.snap(a, lo[a]);
    snapped.hi[a] = grid.snap(a, hi[a]);
  }
  IndexBox to_clip = snapped;
  if (grid.dim() == 2) {
    // The plane is node j = 0: the box takes it when its snapped y range spans it, and its
    // front/back faces lie on it only when a snapped y end falls on it.
    const bool spans = snapped.lo[1] <= 0 && snapped.hi[1] >= 0;
    to_clip.lo[1] = spans ? 0 : 1;
    to_clip.hi[1] = spans ? 0 : -1;
  }
  const IndexBox clipped = clip_and_flag(grid, to_clip, result);
  if (clipped.empty()) return result;
  const auto& s = snapped;
  auto on = [&](std::int64_t i, int a, bool high) { return i == (high ? s.hi[a] : s.lo[a]); };
  unsigned faces = box.faces;
  if (box.solid && pen.mode == DrawMode::kFace) faces = kFaceAll;
  const Vec3 origin = grid.position(0, 0, 0);
  const double dp = grid.dp();
  auto index_of = [&](const Vec3& p, int a) {
    return static_cast<std::int64_t>(std::llround((p[a] - origin[a]) / dp));
  };
  if (box.solid && pen.mode == DrawMode::kFull) {
    result.nodes = paint_where(grid, clipped, pen.code, [](const Vec3&) { return true; });
  } else if (box.solid && pen.mode == DrawMode::kSolid) {
    result.nodes = paint_where(grid, clipped, pen.code, [&](const Vec3& p) {
      for (int a = 0; a < 3; ++a) {
        if (a == 1 && grid.dim() == 2) continue;
        const std::int64_t i = index_of(p, a);
        if (i == s.lo[a] || i == s.hi[a]) return false;
      }
      return true;
    });
  } else {
    result.nodes = paint_where(grid, clipped, pen.code, [&](const Vec3& p) {
      const std::int64_t i = index_of(p, 0), j = grid.dim() == 2 ? 0 : index_of(p, 1),
                         k = index_of(p, 2);
      return ((faces & kFaceLeft) && on(i, 0, false)) || ((faces & kFaceRight) && on(i, 0, true)) ||
             ((faces & kFaceFront) && on(j, 1, false)) || ((faces & kFaceBack) && on(j, 1, true)) ||
             ((faces & kFaceBottom) && on(k, 2, false)) || ((faces & kFaceTop) && on(k, 2, true));
    });
  }
  return result;
}

}  // namespace

DrawResult draw_box(NodeGrid& grid, const Pen& pen, const BoxShape& box) {
  if (pen.transform.axis_aligned()) return draw_aligned_box(grid, pen, box);
  // A rotated box: classify by the distance to its six planes.
  const WorldBox w = world_box(pen, box);
  std::array<double, 3> len;
  std::array<Vec3, 3> unit;
  for (int a = 0; a < 3; ++a) {
    len[a] = norm(w.edge[a]);
    unit[a] = len[a] > 0 ? w.edge[a] / len[a] : Vec3{};
  }
  Vec3 lo = w.origin, hi = w.origin;
  for (int c = 0; c < 8; ++c) {
    Vec3 p = w.origin;
    for (int a = 0; a < 3; ++a) {
      if (c & (1 << a)) p += w.edge[a];
    }
    lo = min(lo, p);
    hi = max(hi, p);
  }
  DrawResult result;
  const IndexBox b = candidates(grid, lo, hi, result);
  const double half = 0.5 * grid.dp();
  const unsigned faces = box.solid ? kFaceAll : box.faces;
  const DrawMode mode = box.solid ? pen.mode : DrawMode::kFace;
  const unsigned low_face[3] = {kFaceLeft, kFaceFront, kFaceBottom};
  const unsigned high_face[3] = {kFaceRight, kFaceBack, kFaceTop};
  result.nodes = paint_where(grid, b, pen.code, [&](const Vec3& p) {
    double d = -1e300;
    unsigned face = 0;
    for (int a = 0; a < 3; ++a) {
      const double u = dot(p - w.origin, unit[a]);
      if (-u > d) {
        d = -u;
        face = low_face[a];
      }
      if (u - len[a] > d) {
        d = u - len[a];
        face = high_face[a];
      }
    }
    return mode_takes(mode, d, half) && (mode != DrawMode::kFace || (faces & face));
  });
  return result;
}

DrawResult draw_cylinder(NodeGrid& grid, const Pen& pen, const CylinderShape& cyl) {
  const double scale = pen.transform.uniform_scale();
  const Vec3 p1 = pen.transform.apply(cyl.p1), p2 = pen.transform.apply(cyl.p2);
  const double r = cyl.radius * scale;
  const Vec3 axis = p2 - p1;
  const double length = norm(axis);
  const Vec3 a = axis / length;
  Vec3 lo = min(p1, p2), hi = max(p1, p2);
  for (int i = 0; i < 3; ++i) {
    // The covers' extent along axis i: r * sqrt(1 - a_i^2).
    const double e = r * std::sqrt(std::max(0.0, 1 - a[i] * a[i]));
    lo[i] -= e;
    hi[i] += e;
  }
  DrawResult result;
  const IndexBox b = candidates(grid, lo, hi, result);
  const double half = 0.5 * grid.dp();
  result.nodes = paint_where(grid, b, pen.code, [&](const Vec3& p) {
    const Vec3 q = p - p1;
    const double t = dot(q, a);
    const double rho = norm(q - a * t);
    const double d_tube = rho - r, d_first = -t, d_second = t - length;
    const double d = std::max({d_tube, d_first, d_second});
    if (!mode_takes(pen.mode, d, half)) return false;
    if (pen.mode == DrawMode::kFace) {
      if (cyl.mask_first && d == d_first) return false;
      if (cyl.mask_second && d == d_second) return false;
    }
    return true;
  });
  return result;
}

DrawResult draw_sphere(NodeGrid& grid, const Pen& pen, const SphereShape& sphere) {
  const double r = sphere.radius * pen.transform.uniform_scale();
  const Vec3 c = pen.transform.apply(sphere.centre);
  DrawResult result;
  const IndexBox b = candidates(grid, c - Vec3{r, r, r}, c + Vec3{r, r, r}, result);
  const double half = 0.5 * grid.dp();
  result.nodes = paint_where(grid, b, pen.code, [&](const Vec3& p) {
    return mode_takes(pen.mode, norm(p - c) - r, half);
  });
  return result;
}

DrawResult draw_mesh(NodeGrid& grid, const Pen& pen, const TriangleMesh& mesh,
                     const MeshQuery& query, bool fill) {
  DrawResult result;
  const IndexBox b = candidates(grid, mesh.lower(), mesh.upper(), result);
  const double half = 0.5 * grid.dp();
  const DrawMode mode = fill ? pen.mode : DrawMode::kFace;
  result.nodes = paint_where(grid, b, pen.code, [&](const Vec3& p) {
    const double dist = query.distance(p);
    if (mode == DrawMode::kFace) return dist <= half;
    const bool in = query.inside(p);
    if (mode == DrawMode::kFull) return in;
    return in && dist >= half;  // solid: the interior without the surface layer
  });
  return result;
}

// ---- surfaces for shapeout -------------------------------------------------------------------

TriangleMesh box_surface(const Pen& pen, const BoxShape& box, double grow) {
  WorldBox w = world_box(pen, box);
  TriangleMesh m;
  std::array<Vec3, 3> unit;
  for (int a = 0; a < 3; ++a) {
    const double l = norm(w.edge[a]);
    unit[a] = l > 0 ? w.edge[a] / l : Vec3{};
    w.origin = w.origin - unit[a] * grow;
    w.edge[a] = w.edge[a] + unit[a] * (2 * grow);
  }
  for (int c = 0; c < 8; ++c) {
    Vec3 p = w.origin;
    for (int a = 0; a < 3; ++a) {
      if (c & (1 << a)) p += w.edge[a];
    }
    m.vertices.push_back(p);
  }
  // Corner c has bit a set when it lies at the far end of edge a.
  const std::uint32_t quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

namespace {
/// Two unit vectors perpendicular to `a` and to each other.
std::array<Vec3, 2> perpendiculars(const Vec3& a) {
  const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = cross(a, helper) / norm(cross(a, helper));
  return {u, cross(a, u)};
}
constexpr int kSegments = 48;
}  // namespace

TriangleMesh cylinder_surface(const Pen& pen, const CylinderShape& cyl, double grow) {
  const Vec3 p1 = pen.transform.apply(cyl.p1), p2 = pen.transform.apply(cyl.p2);
  const double r = cyl.radius * pen.transform.uniform_scale() + grow;
  const Vec3 a = (p2 - p1) / norm(p2 - p1);
  const Vec3 b1 = p1 - a * grow, b2 = p2 + a * grow;
  const auto [u, v] = perpendiculars(a);
  TriangleMesh m;
  for (int s = 0; s < kSegments; ++s) {
    const double phi = 2 * std::numbers::pi * s / kSegments;
    const Vec3 off = (u * std::cos(phi) + v * std::sin(phi)) * r;
    m.vertices.push_back(b1 + off);
    m.vertices.push_back(b2 + off);
  }
  const auto c1 = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back(b1);
  m.vertices.push_back(b2);
  for (std::uint32_t s = 0; s < kSegments; ++s) {
    const std::uint32_t n = (s + 1) % kSegments;
    m.triangles.push_back({2 * s, 2 * n, 2 * n + 1});
    m.triangles.push_back({2 * s, 2 * n + 1, 2 * s + 1});
    if (!cyl.mask_first) m.triangles.push_back({c1, 2 * n, 2 * s});
    if (!cyl.mask_second) m.triangles.push_back({c1 + 1, 2 * s + 1, 2 * n + 1});
  }
  return m;
}

TriangleMesh sphere_surface(const Pen& pen, const SphereShape& sphere, double grow) {
  const Vec3 c = pen.transform.apply(sphere.centre);
  const double r = sphere.radius * pen.transform.uniform_scale() + grow;
  constexpr int kRings = 24;
  TriangleMesh m;
  m.vertices.push_back(c + Vec3{0, 0, r});
  for (int i = 1; i < kRings; ++i) {
    const double theta = std::numbers::pi * i / kRings;
    for (int s = 0; s < kSegments; ++s) {
      const double phi = 2 * std::numbers::pi * s / kSegments;
      m.vertices.push_back(c + Vec3{std::sin(theta) * std::cos(phi),
                                    std::sin(theta) * std::sin(phi), std::cos(theta)} *
                                   r);
    }
  }
  m.vertices.push_back(c - Vec3{0, 0, r});
  const auto ring = [](int i, int s) {
    return static_cast<std::uint32_t>(1 + (i - 1) * kSegments + (s % kSegments));
  };
  const auto bottom = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int s = 0; s < kSegments; ++s) {
    m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
    for (int i = 1; i + 1 < kRings; ++i) {
      m.triangles.push_back({ring(i, s), ring(i + 1, s), ring(i + 1, s + 1)});
      m.triangles.push_back({ring(i, s), ring(i + 1, s + 1), ring(i, s + 1)});
    }
    m.triangles.push_back({bottom, ring(kRings - 1, s + 1), ring(kRings - 1, s)});
  }
  return m;
}

}  // namespace sph::gencase
