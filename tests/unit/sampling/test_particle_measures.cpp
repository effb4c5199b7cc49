// The particle measures (libsph/sampling/particle_measures.hpp): the top of a column and the
// fluid beyond a section, on particles placed by hand.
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
