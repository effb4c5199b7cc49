// The loads on sets of boundary particles (solver/gauges/wall_loads.hpp): the force and the
// moment about a point from each particle's mass and acceleration, a particle in two targets
// counted in both, the fluid left out, and the same bits whatever the order of the rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "solver/gauges/wall_loads.hpp"

namespace sph::solver {
namespace {

constexpr std::uint8_t kFixed = 0, kFluid = 3;

struct Rows {
  ParticleState s;
  std::vector<float> ace;
  void add(std::uint8_t type, std::uint16_t mk, Vec3 x, Vec3 a) {
    s.pos.insert(s.pos.end(), {x.x, x.y, x.z});
    s.vel.insert(s.vel.end(), {0.0f, 0.0f, 0.0f});
    s.rho.push_back(1000.0f);
    s.type.push_back(type);
    s.id.push_back(s.id.size());
    s.mk.push_back(mk);
    ace.insert(ace.end(),
               {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z)});
    s.owned = s.id.size();
  }
};

MaterialTable table() {
  return MaterialTable::standard(0.4, 0.5, 1000, 57000, 7);
}

TEST(WallLoads, ForceAndMomentAboutThePoint) {
  Rows r;
  r.add(kFixed, 10, {1, 0, 0}, {0, 0, -2});  // a wall of mk 10
  r.add(kFixed, 10, {0, 0, 1}, {4, 0, 0});
  r.add(kFixed, 11, {2, 0, 2}, {-1, 0, 0});        // another wall
  r.add(kFluid, 1, {0.5, 0, 0.5}, {100, 0, 100});  // fluid: never summed
  const std::vector<LoadTarget> targets = {{{10}, {0, 0, 0}}, {{10, 11}, {1, 0, 1}}};
  const Ranks one = Ranks::of(IoComm::serial());
  const std::vector<WallLoad> w = sum_wall_loads(r.s, r.ace, table(), targets, one);
  ASSERT_EQ(w.size(), 2u);
  // mk 10, about the origin: F = 0.5 (0,0,-2) + 0.5 (4,0,0) = (2, 0, -1);
  // M = (1,0,0) x (0,0,-1) + (0,0,1) x (2,0,0) = (0,1,0) + (0,2,0) = (0, 3, 0).
  EXPECT_EQ(w[0].particles, 2u);
  EXPECT_DOUBLE_EQ(w[0].force.x, 2);
  EXPECT_DOUBLE_EQ(w[0].force.z, -1);
  EXPECT_DOUBLE_EQ(w[0].moment.y, 3);
  EXPECT_DOUBLE_EQ(w[0].moment.x, 0);
  EXPECT_DOUBLE_EQ(w[0].moment.z, 0);
  // mk 10 and 11 about (1,0,1): F = (2 - 0.5, 0, -1); arm by arm,
  //   (0,0,-1) x (0,0,-1) = 0, (-1,0,0) x (2,0,0) = 0, (1,0,1) x (-0.5,0,0) = (0,-0.5,0).
  EXPECT_EQ(w[1].particles, 3u);
  EXPECT_DOUBLE_EQ(w[1].force.x, 1.5);
  EXPECT_DOUBLE_EQ(w[1].force.z, -1);
  EXPECT_DOUBLE_EQ(w[1].moment.y, -0.5);
}

TEST(WallLoads, TheSameBitsInAnyRowOrder) {
  Rows r;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 2000; ++k)
    r.add(kFixed, static_cast<std::uint16_t>(10 + k % 3), {u(gen), u(gen), u(gen)},
          {u(gen) * 30, u(gen) * 30, u(gen) * 30 - 9.81});
  const std::vector<LoadTarget> targets = {{{10, 11, 12}, {0.1, 0.2, 0.3}}, {{11}, {0, 0, 0}}};
  const Ranks one = Ranks::of(IoComm::serial());
  const std::vector<WallLoad> a = sum_wall_loads(r.s, r.ace, table(), targets, one);
  // The rows reversed (and their accelerations with them).
  std::vector<std::uint32_t> order(r.s.owned);
  std::iota(order.rbegin(), order.rend(), 0u);
  std::vector<float> ace(r.ace.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    std::copy_n(r.ace.data() + 3 * order[k], 3, ace.data() + 3 * k);
  r.s.permute(order);
  const std::vector<WallLoad> b = sum_wall_loads(r.s, ace, table(), targets, one);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(a[t].force[c], b[t].force[c]);
      EXPECT_EQ(a[t].moment[c], b[t].moment[c]);
    }
  }
  // And close to the plain sum (the grid's spacing is about 2^-60 of the largest term times
  // the number of terms).
  double fx = 0;
  for (std::size_t k = 0; k < r.s.owned; ++k)
    if (r.s.mk[k] == 11) fx += 0.5 * static_cast<double>(ace[3 * k]);
  EXPECT_NEAR(a[1].force.x, fx, 1e-9 * 30 * 2000);
}

TEST(WallLoads, MaterialsAndTypesOfTheTargets) {
  Rows r;
  r.add(kFixed, 10, {0, 0, 0}, {});
  r.add(kFixed, 11, {0, 0, 0}, {});
  MaterialTable t = table();
  const std::uint8_t own = t.add({"wall 11", false, false, 0.5, 1000, 57000, 7});
  t.assign_mk(11, own);
  unsigned types = 0;
  const std::vector<std::uint16_t> mk = {10, 11, 12};
  const std::vector<std::uint8_t> m =
      materials_of_mk(r.s, t, mk, Ranks::of(IoComm::serial()), &types);
  EXPECT_EQ(m, (std::vector<std::uint8_t>{0, own}));
  EXPECT_EQ(types, 1u);  // fixed only
}

}  // namespace
}  // namespace sph::solver
