// STL reading/writing and mesh queries: round trips, format detection, errors, and the CGAL
// queries checked against analytic shapes and a brute-force distance.

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "gencase/stl_mesh.hpp"
#include "support/scratch_dirs.hpp"

namespace sph::gencase {
namespace {

namespace fs = std::filesystem;
using Tri = std::array<std::uint32_t, 3>;
using sph::test::ScratchDirs;

fs::path temp_dir() {
  // One folder per process (ctest runs the tests of this file in parallel processes),
  // removed at exit when they pass.
  static const fs::path dir = ScratchDirs::instance().fresh("stl_mesh");
  return dir;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = (temp_dir() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// Unit cube [0,1]^3, 8 vertices, 12 outward-facing triangles.
TriangleMesh unit_cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2)});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

/// The cube as ASCII STL text, with uneven whitespace, tabs and CRLF line ends.
std::string cube_ascii(const TriangleMesh& cube, std::size_t skip = SIZE_MAX) {
  std::ostringstream s;
  s << "solid  cube exported by hand\r\n";
  for (std::size_t t = 0; t < cube.triangles.size(); ++t) {
    if (t == skip) continue;
    s << (t % 2 ? "facet normal 0 0 0\r\n" : "  FACET\tnormal  0.0 +0e0 -0\n") << "  outer loop\n";
    for (std::uint32_t k : cube.triangles[t]) {
      const Vec3& v = cube.vertices[k];
      s << "\t vertex " << v.x << "  " << v.y << " \t" << v.z << "\r\n";
    }
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

/// Icosahedron subdivided `levels` times, vertices projected onto the sphere of radius r.
TriangleMesh sphere(double r, int levels) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  TriangleMesh m;
  m.vertices = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, added] = midpoint.try_emplace(key, std::uint32_t(m.vertices.size()));
      if (added) m.vertices.push_back((m.vertices[a] + m.vertices[b]) / 2);
      return it->second;
    };
    std::vector<Tri> finer;
    for (const Tri& t : m.triangles) {
      const std::uint32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      finer.insert(finer.end(), {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
    }
    m.triangles = std::move(finer);
  }
  for (Vec3& v : m.vertices) v = v * (r / norm(v));
  return m;
}

/// Reference: closest point on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm(p - a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return norm(p - (a + ab * (d1 / (d1 - d3))));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return norm(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return norm(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  }
  const double denom = 1 / (va + vb + vc);
  return norm(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

double brute_force_distance(const TriangleMesh& m, const Vec3& p) {
  double best = INFINITY;
  for (const Tri& t : m.triangles) {
    best = std::min(
        best, point_triangle_distance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  }
  return best;
}

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return {};
}

void expect_same_cube(const TriangleMesh& read) {
  EXPECT_EQ(read.vertices.size(), 8u);
  ASSERT_EQ(read.triangles.size(), 12u);
  EXPECT_EQ(read.dropped_degenerate, 0u);
  EXPECT_EQ(read.lower(), (Vec3{0, 0, 0}));
  EXPECT_EQ(read.upper(), (Vec3{1, 1, 1}));
  const TriangleMesh cube = unit_cube();
  for (std::size_t t = 0; t < 12; ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(read.vertices[read.triangles[t][k]], cube.vertices[cube.triangles[t][k]]);
    }
  }
  MeshQuery q(read, "cube");
  EXPECT_TRUE(q.closed());
  EXPECT_NO_THROW(q.require_closed("autofill"));
}

TEST(StlMesh, AsciiRoundTripMergesVertices) {
  expect_same_cube(read_stl(write_text("cube_ascii.stl", cube_ascii(unit_cube()))));
}

TEST(StlMesh, BinaryRoundTrip) {
  const std::string path = (temp_dir() / "cube_binary.stl").string();
  write_stl_binary(path, unit_cube());
  EXPECT_EQ(fs::file_size(path), 84u + 50u * 12u);
  expect_same_cube(read_stl(path));
}

TEST(StlMesh, BinaryWhoseHeaderStartsWithSolid) {
  const std::string path = (temp_dir() / "cube_binary_solid.stl").string();
  write_stl_binary(path, unit_cube());
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.write("solid cube", 10);
  }
  expect_same_cube(read_stl(path));
}

TEST(StlMesh, DegenerateTrianglesAreDroppedAndCounted) {
  std::string text = cube_ascii(unit_cube());
  const std::string sliver =
      "facet normal 0 0 0 outer loop vertex 0 0 0 vertex 0.5 0.5 0.5 vertex 1 1 1 endloop "
      "endfacet\nfacet normal 0 0 0 outer loop vertex 0 0 0 vertex 0 0 0 vertex 1 0 0 endloop "
      "endfacet\n";
  text.insert(text.find("endsolid"), sliver);
  const TriangleMesh m = read_stl(write_text("cube_degenerate.stl", text));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.dropped_degenerate, 2u);
  EXPECT_EQ(m.vertices.size(), 8u);  // the sliver's midpoint is not kept
  EXPECT_TRUE(MeshQuery(m, "cube").closed());

  const std::string only_degenerate = "solid d\n" + sliver + "endsolid d\n";
  const std::string msg =
      message_of<InputError>([&] { read_stl(write_text("all_degenerate.stl", only_degenerate)); });
  EXPECT_NE(msg.find("all 2 triangles"), std::string::npos) << msg;
  EXPECT_NE(msg.find("degenerate"), std::string::npos) << msg;
}

TEST(StlMesh, SphereInsideAndDistance) {
  const double r = 2.0;
  const TriangleMesh m = sphere(r, 3);
  ASSERT_EQ(m.triangles.size(), 1280u);
  const MeshQuery q(m, "sphere");
  ASSERT_TRUE(q.closed());

  // Chord error: the closest the mesh comes to the centre is the nearest face plane.
  double nearest_plane = INFINITY;
  for (const Tri& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Vec3 n = cross(b - a, c - a);
    nearest_plane = std::min(nearest_plane, std::abs(dot(n, a)) / norm(n));
  }
  ASSERT_GT(nearest_plane, 0.99 * r);
  EXPECT_NEAR(q.distance({0, 0, 0}), nearest_plane, 1e-12 * r);
  EXPECT_TRUE(q.inside({0, 0, 0}));

  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 200; ++i) {
    Vec3 dir{gauss(rng), gauss(rng), gauss(rng)};
    dir = dir / norm(dir);
    EXPECT_TRUE(q.inside(0.9 * r * dir)) << i;
    EXPECT_FALSE(q.inside(1.1 * r * dir)) << i;
    EXPECT_NEAR(q.distance(1.5 * r * dir), 0.5 * r, r - nearest_plane) << i;
  }
  for (const Vec3& v : m.vertices) EXPECT_TRUE(q.inside(v));  // on the boundary counts
}

TEST(StlMesh, DistanceMatchesBruteForce) {
  const TriangleMesh m = sphere(1.0, 2);
  const MeshQuery q(m, "sphere");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-2, 2);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p{coord(rng), coord(rng), coord(rng)};
    EXPECT_NEAR(q.distance(p), brute_force_distance(m, p), 1e-12) << i;
  }
}

TEST(StlMesh, ConcurrentQueriesMatchSerial) {
  const TriangleMesh m = sphere(1.0, 3);
  const MeshQuery q(m, "sphere");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-1.3, 1.3);
  std::vector<Vec3> points(4000);
  for (Vec3& p : points) p = {coord(rng), coord(rng), coord(rng)};
  std::vector<double> serial_distance(points.size());
  std::vector<char> serial_inside(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    serial_distance[i] = q.distance(points[i]);
    serial_inside[i] = q.inside(points[i]);
  }
  // A fresh query object, so that any lazy construction would happen under contention.
  const MeshQuery fresh(m, "sphere");
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < points.size(); i += 4) {
        if (fresh.distance(points[i]) != serial_distance[i]) ++mismatches;
        if (fresh.inside(points[i]) != bool(serial_inside[i])) ++mismatches;
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(StlMesh, OpenCubeIsNotClosed) {
  const TriangleMesh m = read_stl(write_text("open_cube.stl", cube_ascii(unit_cube(), 5)));
  ASSERT_EQ(m.triangles.size(), 11u);
  const MeshQuery q(m, "case.xml:7 open_cube.stl");
  EXPECT_FALSE(q.closed());
  const std::string msg = message_of<InputError>([&] { q.require_closed("autofill"); });
  EXPECT_NE(msg.find("case.xml:7 open_cube.stl"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("3 border edges"), std::string::npos) << msg;
  EXPECT_NE(msg.find("without autofill"), std::string::npos) << msg;
  EXPECT_THROW(q.inside({0.5, 0.5, 0.5}), InputError);
  EXPECT_DOUBLE_EQ(q.distance({0.5, 0.5, 2}), 1.0);
}

TEST(StlMesh, NonManifoldEdgeIsReported) {
  TriangleMesh fin = unit_cube();  // a fin on the cube's edge from vertex 0 to vertex 1
  fin.vertices.push_back({0.5, -1, -1});
  fin.triangles.push_back({0, 1, 8});
  TriangleMesh flipped = unit_cube();
  std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
  for (const TriangleMesh& m : {fin, flipped}) {
    const MeshQuery q(m, "bad.stl");
    EXPECT_FALSE(q.closed());
    const std::string msg = message_of<InputError>([&] { q.require_closed("autofill"); });
    EXPECT_NE(msg.find("non-manifold edge"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
  }
  EXPECT_DOUBLE_EQ(MeshQuery(fin, "fin").distance({0.5, -1, -1}), 0.0);  // the fin still counts
}

TEST(StlMesh, MalformedAsciiNamesTheLine) {
  const std::string text =
      "solid bad\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 2\n"
      "   vertex 0 1 0\n  endloop\n endfacet\nendsolid bad\n";
  const std::string path = write_text("malformed.stl", text);
  const std::string msg = message_of<InputError>([&] { read_stl(path); });
  EXPECT_NE(msg.find(path + ":5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vertex"), std::string::npos) << msg;

  const std::string typo = "solid bad\nfacet normal 0 0 1\nouter lop\n";
  const std::string msg2 = message_of<InputError>([&] { read_stl(write_text("typo.stl", typo)); });
  EXPECT_NE(msg2.find(":3"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("'lop'"), std::string::npos) << msg2;
}

TEST(StlMesh, AsciiWithoutTrianglesIsAnError) {
  const std::string msg = message_of<InputError>(
      [&] { read_stl(write_text("empty.stl", "solid empty\nendsolid empty\n")); });
  EXPECT_NE(msg.find("no triangles"), std::string::npos) << msg;
}

TEST(StlMesh, TruncatedBinaryIsAnError) {
  const std::string path = (temp_dir() / "truncated.stl").string();
  write_stl_binary(path, unit_cube());
  fs::resize_file(path, 84 + 50 * 12 - 20);
  const std::string msg = message_of<InputError>([&] { read_stl(path); });
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("12 triangles"), std::string::npos) << msg;

  fs::resize_file(path, 40);
  EXPECT_THROW(read_stl(path), InputError);
}

TEST(StlMesh, MissingFileIsAnIoError) {
  const std::string path = (temp_dir() / "does_not_exist.stl").string();
  const std::string msg = message_of<IoError>([&] { read_stl(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

}  // namespace
}  // namespace sph::gencase
