// The material table: the standard materials by type, materials by mk, the limits of a
// one-byte index, and what the loop's arrays take from it.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "solver/physics/hot_particles.hpp"
#include "solver/physics/materials.hpp"

namespace sph::solver {
namespace {

MaterialTable table() {
  return MaterialTable::standard(1.0e-3, 1.2e-3, 1000, 57000, 7);
}

TEST(Materials, TheStandardOnesFollowTheParticleType) {
  const MaterialTable t = table();
  ASSERT_EQ(t.size(), 4u);
  for (std::uint8_t type = 0; type < kParticleTypeCount; ++type) {
    EXPECT_EQ(t.material_of(type, 7), type);
    EXPECT_EQ(t[type].fluid, type == static_cast<std::uint8_t>(ParticleType::kFluid));
    EXPECT_EQ(t[type].accelerated, t[type].fluid);  // boundaries only when asked
    EXPECT_DOUBLE_EQ(t[type].mass, t[type].fluid ? 1.0e-3 : 1.2e-3);
  }
  EXPECT_TRUE(t.one_eos());
  EXPECT_FALSE(t.by_mk());
  EXPECT_FALSE(t.accelerates_non_fluid());
  EXPECT_THROW(t.material_of(4, 0), Error);
}

TEST(Materials, AnMkTakesItsOwnMaterial) {
  MaterialTable t = table();
  const std::uint8_t body = t.add({"body", false, false, 0.8e-3, 1000, 57000, 7});
  const std::uint8_t brine = t.add({"brine", true, false, 1.03e-3, 1030, 58000, 7});
  EXPECT_TRUE(t[brine].accelerated) << "a fluid is always accelerated";
  t.assign_mk(12, body);
  t.assign_mk(5, brine);
  EXPECT_TRUE(t.by_mk());
  EXPECT_FALSE(t.one_eos());
  EXPECT_EQ(t.material_of(2, 12), body);
  EXPECT_EQ(t.material_of(3, 5), brine);
  EXPECT_EQ(t.material_of(3, 6), MaterialTable::kFluid);
  t.set_accelerated(body, true);
  EXPECT_TRUE(t.accelerates_non_fluid());
  t.set_accelerated(brine, false);
  EXPECT_TRUE(t[brine].accelerated);

  ParticleState s;
  s.type = {3, 2, 0, 3};
  s.mk = {5, 12, 12, 9};
  s.owned = 4;
  t.assign(s);
  ASSERT_TRUE(s.has(Field::material));
  EXPECT_EQ(s.material, (std::vector<std::uint8_t>{brine, body, body, MaterialTable::kFluid}));

  const MaterialArrays a = MaterialArrays::of(t);
  EXPECT_FLOAT_EQ(a.signed_mass[MaterialTable::kFluid], 1.0e-3f);
  EXPECT_FLOAT_EQ(a.signed_mass[MaterialTable::kFixed], -1.2e-3f);
  EXPECT_FLOAT_EQ(a.signed_mass[body], -0.8e-3f);
  EXPECT_EQ(a.accelerated[body], 1);
  EXPECT_EQ(a.accelerated[MaterialTable::kMoving], 0);
  EXPECT_TRUE(a.any_accelerated);
}

TEST(Materials, AnIndexIsOneByte) {
  MaterialTable t = table();
  while (t.size() < MaterialTable::kMaxMaterials) t.add({"phase", true, true, 1e-3, 1000, 1, 7});
  EXPECT_THROW(t.add({"one too many", true, true, 1e-3, 1000, 1, 7}), Error);
  MaterialTable standard = table();
  EXPECT_THROW(standard.assign_mk(1, 9), Error) << "no material 9 among the four";
  EXPECT_THROW(standard.set_accelerated(9, true), Error);
}

}  // namespace
}  // namespace sph::solver
