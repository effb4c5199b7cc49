// partvtk --bodies: each floating body as the oriented box that holds its particles, read back
// through VTK: corners, outward faces, the rigid velocity at the corners, and bad input.

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "partvtk_fixture.hpp"

namespace sph::partvtk {
namespace {

using test::PartvtkTest;
using test::read_pvd;
using test::read_vtp;
namespace fs = std::filesystem;

using Bodies = PartvtkTest;

constexpr double kPi = 3.14159265358979323846;

struct Pose {
  Vec3 c, v, w;
  std::array<double, 4> q;  // w, x, y, z
};

Vec3 rotate(const std::array<double, 4>& q, const Vec3& p) {
  const Vec3 u{q[1], q[2], q[3]};
  const Vec3 t = 2.0 * cross(u, p);
  return p + q[0] * t + cross(u, t);  // v' = v + 2 w (u x v) + u x (2 u x v)
}

/// A 4 x 3 x 2 lattice of spacing dp centred on the body centre, turned by the pose and placed.
std::vector<Vec3> body_particles(const Pose& pose, double dp) {
  std::vector<Vec3> out;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        out.push_back(pose.c + rotate(pose.q, Vec3{(i - 1.5) * dp, (j - 1) * dp, (k - 0.5) * dp}));
  return out;
}

class BodiesRun : public Bodies {
 protected:
  /// Part `index` at `time` with 3 fluid particles and the body mk 60 at `pose`.
  void write_body_part(int index, double time, const Pose& pose) {
    ParticleArrays a;
    for (const Vec3& p : body_particles(pose, kDp)) push(a, 2, 60, p);
    for (int i = 0; i < 3; ++i) push(a, 3, 1, {0.1 * i, 0, 0});
    write_part(index, time, a);
  }
  void write_series(const std::vector<std::pair<double, Pose>>& rows) {
    fs::create_directories(fs::path(rundir()) / "floating");
    std::ofstream out(fs::path(rundir()) / "floating" / "mk60.csv");
    out << "time;cx;cy;cz;vx;vy;vz;wx;wy;wz;roll;pitch;yaw;qw;qx;qy;qz;fx\n";
    out.precision(17);
    for (const auto& [t, p] : rows)
      out << t << ';' << p.c.x << ';' << p.c.y << ';' << p.c.z << ';' << p.v.x << ';' << p.v.y
          << ';' << p.v.z << ';' << p.w.x << ';' << p.w.y << ';' << p.w.z << ";0;0;0;" << p.q[0]
          << ';' << p.q[1] << ';' << p.q[2] << ';' << p.q[3] << ";0\n";
  }
  static void push(ParticleArrays& a, std::uint8_t type, std::uint16_t mk, const Vec3& p) {
    a.id.push_back(a.id.size());
    a.type.push_back(type);
    a.mk.push_back(mk);
    a.pos.insert(a.pos.end(), {p.x, p.y, p.z});
    a.vel.insert(a.vel.end(), {0.f, 0.f, 0.f});
    a.rho.push_back(1000.f);
  }
  ConvertOptions body_options() const {
    ConvertOptions o = options(2);
    o.bodies = true;
    return o;
  }
  static constexpr double kDp = 0.01;  // the fixture's header dp
};

/// Turned 30 degrees about (1, 1, 1)/sqrt(3): the box is 0.04 x 0.03 x 0.02 about the centre in
/// the body's axes, its corners where the pose takes them.
TEST_F(BodiesRun, BoxHoldsTheParticlesInTheBodysAxes) {
  const double half = 15 * kPi / 180, s = std::sin(half) / std::sqrt(3.0);
  const Pose still{{1, 2, 3}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}};
  const Pose turned{{1.5, 2, 2.5}, {0.1, -0.2, 0.3}, {1, 2, -3}, {std::cos(half), s, s, s}};
  write_body_part(0, 0, still);
  write_body_part(1, 0.25, turned);
  write_series({{0, still}, {0.125, still}, {0.25, turned}});
  const ConvertReport r = convert_run(body_options());
  EXPECT_EQ(r.bodies, 1u);
  const auto pvd = read_pvd(vtkdir() + "/bodies.pvd");
  ASSERT_EQ(pvd.size(), 2u);
  EXPECT_EQ(pvd[1].first, "bodies_0001.vtp");
  EXPECT_EQ(pvd[1].second, 0.25);

  vtkSmartPointer<vtkPolyData> poly = read_vtp(vtkdir() + "/bodies_0001.vtp");
  ASSERT_EQ(poly->GetNumberOfPoints(), 8);
  ASSERT_EQ(poly->GetNumberOfPolys(), 6);
  vtkDataArray* vel = poly->GetPointData()->GetArray("vel");
  vtkDataArray* mk = poly->GetCellData()->GetArray("mk");
  ASSERT_TRUE(vel && mk);
  for (int k = 0; k < 8; ++k) {
    const Vec3 local{(k & 1 ? 1 : -1) * 0.02, (k & 2 ? 1 : -1) * 0.015, (k & 4 ? 1 : -1) * 0.01};
    const Vec3 arm = rotate(turned.q, local);
    const Vec3 want = turned.c + arm;
    double p[3];
    poly->GetPoint(k, p);
    EXPECT_NEAR(p[0], want.x, 1e-12);
    EXPECT_NEAR(p[1], want.y, 1e-12);
    EXPECT_NEAR(p[2], want.z, 1e-12);
    const Vec3 v = turned.v + cross(turned.w, arm);
    const double* got = vel->GetTuple3(k);
    EXPECT_NEAR(got[0], v.x, 1e-12);
    EXPECT_NEAR(got[1], v.y, 1e-12);
    EXPECT_NEAR(got[2], v.z, 1e-12);
  }
  // Every face's normal (counterclockwise from outside) points away from the centre, and
  // the six face areas are the box's.
  double area = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType f = 0; f < 6; ++f) {
    poly->GetPolys()->GetCellAtId(f, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 4);
    Vec3 q[4];
    for (int k = 0; k < 4; ++k) {
      double p[3];
      poly->GetPoint(ids->GetId(k), p);
      q[k] = {p[0], p[1], p[2]};
    }
    const Vec3 n = cross(q[1] - q[0], q[2] - q[1]);
    const Vec3 mid = (q[0] + q[1] + q[2] + q[3]) * 0.25;
    EXPECT_GT(dot(n, mid - turned.c), 0) << "face " << f;
    area += norm(n);
    EXPECT_EQ(mk->GetTuple1(f), 60);
  }
  EXPECT_NEAR(area, 2 * (0.04 * 0.03 + 0.04 * 0.02 + 0.03 * 0.02), 1e-14);
}

TEST_F(BodiesRun, APartWithoutItsRowIsBadInputAndWritesNothing) {
  const Pose still{{1, 2, 3}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}};
  write_body_part(0, 0, still);
  write_body_part(1, 0.25, still);
  write_series({{0, still}, {0.2, still}});
  try {
    convert_run(body_options());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mk60.csv: has no row at t = 0.25 s, the time of part_0001.h5"),
              std::string::npos)
        << m;
  }
  EXPECT_FALSE(fs::exists(vtkdir() + "/part_0000.vtp"));
  EXPECT_FALSE(fs::exists(vtkdir() + "/bodies_0000.vtp"));
}

TEST_F(BodiesRun, ARunWithoutBodiesIsBadInput) {
  write_parts(2);
  try {
    convert_run(body_options());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no floating body series"), std::string::npos)
        << e.what();
  }
}

TEST_F(BodiesRun, ABrokenSeriesNamesTheLine) {
  const Pose still{{1, 2, 3}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}};
  write_body_part(0, 0, still);
  write_series({{0, still}});
  std::ofstream(fs::path(rundir()) / "floating" / "mk60.csv", std::ios::app) << "0.5;1;2\n";
  try {
    convert_run(body_options());
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("mk60.csv: line 3 is not a row of numbers"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(BodiesRun, AMissingBodyInAPartIsBadInput) {
  const Pose still{{1, 2, 3}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}};
  write_body_part(0, 0, still);
  write_series({{0, still}});
  std::ofstream(fs::path(rundir()) / "floating" / "mk61.csv")
      << "time;cx;cy;cz;vx;vy;vz;wx;wy;wz;qw;qx;qy;qz\n0;0;0;0;0;0;0;0;0;0;1;0;0;0\n";
  try {
    convert_run(body_options());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no floating particle of mk 61"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(!fs::exists(vtkdir()) || listing(vtkdir()).empty());
}

}  // namespace
}  // namespace sph::partvtk
