// measuretool --grid: the grid's points, its memory check, and on a still tank of particles
// (a part written here) the interpolation of a linear velocity field, exact inside the water
// where the kernel is whole, and the free surface's contour at the top of the water.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"
#include "io/particle_file.hpp"
#include "measuretool/grid_output.hpp"
#include "measuretool/part_list.hpp"

namespace sph::measure {
namespace {

namespace fs = std::filesystem;

TEST(Grid, PointsOfTheBox) {
  const GridSpec g = parse_grid("0,0,0:1,0.5,0.2:0.1", 3);
  EXPECT_EQ(g.count[0], 11u);  // both corners included
  EXPECT_EQ(g.count[1], 6u);
  EXPECT_EQ(g.count[2], 3u);
  const GridSpec flat = parse_grid("0,7,0:1,9,0.25:0.1", 2);
  EXPECT_EQ(flat.count[1], 1u);  // in 2D one point thick in y
  EXPECT_EQ(flat.count[2], 3u);  // 0, 0.1, 0.2: 0.25 is not reached
  EXPECT_THROW(parse_grid("0,0,0:1,1,1", 3), InputError);
  EXPECT_THROW(parse_grid("0,0,0:1,1,1:0", 3), InputError);
  EXPECT_THROW(parse_grid("0,0,1:1,1,0:0.1", 3), InputError);
  EXPECT_THROW(parse_grid("0,0:1,1,1:0.1", 3), InputError);
}

TEST(Grid, RefusedBeforeAllocatingWhenTooLarge) {
  const GridSpec g = parse_grid("0,0,0:1,1,1:0.001", 3);  // 10^9 points
  try {
    check_grid_memory(g, std::uint64_t{24} << 30, "0,0,0:1,1,1:0.001");
    FAIL() << "a 10^9-point grid passed on 24 GiB";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("1001 x 1001 x 1001"), std::string::npos) << m;
    EXPECT_NE(m.find("GiB while they are written"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(
      check_grid_memory(parse_grid("0,0,0:1,1,1:0.01", 3), std::uint64_t{24} << 30, ""));
}

/// A 2D still tank part: fluid on the lattice (i + 1/2) dp, 0 <= x < 1, 0 <= z < 0.5, with
/// velocity (0.1 + 0.2 x, 0, -0.3 z) and density rho0.
class GridTank : public ::testing::Test {
 protected:
  static constexpr double kDp = 0.02;
  void SetUp() override {
    dir_ = fs::path(BREAKWATER_BINARY_DIR) / "test_grid" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "parts");
    ParticleArrays a;
    std::uint64_t id = 0;
    for (int k = 0; k < 25; ++k)
      for (int i = 0; i < 50; ++i) {
        const double x = (i + 0.5) * kDp, z = (k + 0.5) * kDp;
        a.id.push_back(id++);
        a.type.push_back(static_cast<std::uint8_t>(ParticleType::kFluid));
        a.mk.push_back(1);
        a.pos.insert(a.pos.end(), {x, 0, z});
        a.vel.insert(a.vel.end(),
                     {static_cast<float>(0.1 + 0.2 * x), 0.0f, static_cast<float>(-0.3 * z)});
        a.rho.push_back(1000.0f);
      }
    ParticleFileHeader h;
    h.dim = 2;
    h.dp = kDp;
    h.h = 1.4142135623730951 * kDp;
    h.counts = {0, 0, 0, a.size()};
    h.rho0 = 1000;
    h.cs = 20;
    h.b = 1000 * 400 / 7.0;
    h.mass_fluid = h.mass_bound = 1000 * kDp * kDp;
    write_particle_file((dir_ / "parts" / "part_0000.h5").string(), h, a, 0);
  }
  fs::path dir_;
};

TEST_F(GridTank, ALinearFieldInsideAndTheSurfaceAtTheTop) {
  MeasureOptions o;
  o.rundir = dir_.string();
  o.vars.vel = o.vars.rho = o.vars.press = true;
  const GridSpec g = parse_grid("0.01,0,0.01:0.99,0,0.7:0.01", 2);
  const std::string out = (dir_ / "grid").string();
  ASSERT_EQ(write_grid_series(select_parts(o.rundir, {}, {}), o, g, out, true, 0.5), 1u);
  for (const char* f :
       {"grid_0000.vti", "grid_0000.h5", "grid.pvd", "surface_0000.vtp", "surface.pvd"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;

  // The HDF5 grid: the velocity where the kernel (radius 2h = 2.83 dp) lies wholly in the
  // water is the linear field to float rounding: the Shepard-corrected sum reproduces a
  // linear field on a lattice symmetric about the point. Elsewhere it is not first order.
  h5::Id file = h5::open_file((fs::path(out) / "grid_0000.h5").string(), false);
  std::vector<double> vel, kcorr;
  h5::read_dataset(file.get(), "vel", H5T_NATIVE_DOUBLE, h5::Expect{H5T_FLOAT, false, 8},
                   g.points(), 3, vel);
  h5::read_dataset(file.get(), "kcorr", H5T_NATIVE_DOUBLE, h5::Expect{H5T_FLOAT, false, 8},
                   g.points(), 1, kcorr);
  const double reach = 2 * 1.4142135623730951 * kDp;
  int inside = 0;
  for (std::uint64_t k = 0; k < g.count[2]; ++k)
    for (std::uint64_t i = 0; i < g.count[0]; ++i) {
      const double x = g.lo.x + i * g.spacing, z = g.lo.z + k * g.spacing;
      if (x < reach || x > 1 - reach || z < reach || z > 0.5 - reach) continue;
      const std::uint64_t p = k * g.count[0] + i;
      EXPECT_NEAR(vel[3 * p], 0.1 + 0.2 * x, 1e-6) << "x " << x << " z " << z;
      EXPECT_NEAR(vel[3 * p + 2], -0.3 * z, 1e-6) << "x " << x << " z " << z;
      EXPECT_NEAR(kcorr[p], 1.0, 0.01);
      ++inside;
    }
  EXPECT_GT(inside, 1000);

  // The surface: the contour of the kernel sum at 0.5 crosses the columns away from the tank's
  // sides at the water's top, 0.5 m (25 layers of dp), within dp / 2.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((fs::path(out) / "surface_0000.vtp").c_str());
  reader->Update();
  vtkPolyData* surface = reader->GetOutput();
  ASSERT_GT(surface->GetNumberOfPoints(), 0);
  double top = -1, low = 1e9;

  for (vtkIdType k = 0; k < surface->GetNumberOfPoints(); ++k) {
    double p[3];
    surface->GetPoint(k, p);
    if (p[0] < 0.2 || p[0] > 0.8 || p[2] < 0.25) continue;
    top = std::max(top, p[2]);
    low = std::min(low, p[2]);
  }
  EXPECT_NEAR(top, 0.5, kDp / 2);
  EXPECT_NEAR(low, 0.5, kDp / 2);
  std::printf("surface between z = %.5f and %.5f m over 0.2 < x < 0.8 (the water's top 0.5 m)\n",
              low, top);
}

}  // namespace
}  // namespace sph::measure
