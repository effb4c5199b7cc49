// The particle measures (libsph/sampling/particle_measures.hpp): the top of a column, the
// run-up along a line and the fluid beyond a section, on particles placed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sampling/particle_measures.hpp"

namespace sph {
namespace {

constexpr std::uint8_t kFixed = 0, kFluid = 3;

struct Particles {
  std::vector<double> pos;
  std::vector<std::uint8_t> type;
  void add(double x, double y, double z, std::uint8_t t = kFluid) {
    pos.insert(pos.end(), {x, y, z});
    type.push_back(t);
  }
};

TEST(ColumnMaxZ, TheHighestFluidParticleWithinTheColumn) {
  Particles p;
  p.add(1.00, 0, 0.30);
  p.add(1.015, 0, 0.45);         // 0.015 from the axis: in
  p.add(1.03, 0, 0.60);          // 0.03 from it: out
  p.add(1.00, 0, 0.70, kFixed);  // a wall particle: never
  p.add(1.00, 0, 1.30);          // above the column's top
  const MaxzColumn c{{1.0, 0, 0.1}, 1.0, 0.02};
  EXPECT_DOUBLE_EQ(column_max_z(p.pos, p.type, c, 2), 0.45);
  // In 3D the distance is horizontal: y counts.
  p.add(1.0, 0.01, 0.5);
  p.add(1.0, 0.05, 0.9);
  EXPECT_DOUBLE_EQ(column_max_z(p.pos, p.type, c, 3), 0.5);
  // In 2D y is ignored.
  EXPECT_DOUBLE_EQ(column_max_z(p.pos, p.type, c, 2), 0.9);
  // A dry column.
  const MaxzColumn dry{{3.0, 0, 0}, 1.0, 0.02};
  EXPECT_EQ(column_max_z(p.pos, p.type, dry, 2), -INFINITY);
}

TEST(RunupAlong, HowFarUpTheLineTheWaterReaches) {
  // A 1:2 slope from (0, 0, 0) to (2, 0, 1): its unit vector (2, 0, 1) / sqrt 5.
  Particles p;
  p.add(0.4, 0, 0.22);         // 0.02 above the line: in, lower down
  p.add(1.0, 0, 0.5 + 0.01);   // 0.01 above the line at x = 1: in
  p.add(1.2, 0, 0.6 + 0.2);    // far above it: out
  p.add(1.6, 0, 0.8, kFixed);  // a wall particle: never
  const RunupLine line{{0, 0, 0}, {2, 0, 1}, 0.03};
  const double s = runup_along(p.pos, p.type, line, 2);
  // The particle at x = 1 projects to s = (2 + 0.51) / sqrt 5.
  EXPECT_NEAR(s, 2.51 / std::sqrt(5.0), 1e-12);
  const Vec3 tip = runup_point(line, s);
  EXPECT_NEAR(tip.z, 0.502, 1e-12);  // the tip on the line: z = s / sqrt 5
  // Dry: the line's foot.
  const RunupLine dry{{5, 0, 0}, {6, 0, 0.5}, 0.03};
  EXPECT_EQ(runup_along(p.pos, p.type, dry, 2), -INFINITY);
  EXPECT_EQ(runup_point(dry, -INFINITY).x, 5);
}

TEST(CountBeyond, TheFluidOnTheSideTheNormalPointsTo) {
  Particles p;
  for (int i = 0; i < 10; ++i) p.add(0.1 * i + 0.05, 0, 0.1);  // x = 0.05 .. 0.95
  p.add(0.9, 0, 0.1, kFixed);
  p.add(0.5, 0, 0.1);  // on the plane: on neither side
  EXPECT_EQ(count_beyond(p.pos, p.type, {{0.5, 0, 0}, {1, 0, 0}}), 5u);
  EXPECT_EQ(count_beyond(p.pos, p.type, {{0.5, 0, 0}, {-1, 0, 0}}), 5u);
  EXPECT_EQ(count_beyond(p.pos, p.type, {{0.72, 0, 0}, {1, 0, 0}}), 3u);
  // A sloping section: the plane x + z = 0.5 (normal (1,0,1)), the particles at z = 0.1
  // beyond it where x > 0.4: 0.45 .. 0.95 and the one at 0.5.
  EXPECT_EQ(count_beyond(p.pos, p.type, {{0.5, 0, 0}, {1, 0, 1}}), 7u);
}

}  // namespace
}  // namespace sph
