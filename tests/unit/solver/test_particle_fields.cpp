// The field schema: the generic operations of ParticleState and the records between ranks go
// over every held field and leave the others alone.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "core/error.hpp"
#include "solver/state/particle_records.hpp"
#include "solver/state/particle_state.hpp"
#include "solver/state/trace_field.hpp"

namespace sph::solver {
namespace {

/// n rows whose every value names its row: field f's component c of row r is 1000 r + 10 f + c
/// (as the field's element type), for the file columns and those in `held`.
ParticleState numbered_state(std::size_t n, std::initializer_list<Field> held) {
  ParticleState s;
  for (const Field f : held) s.set_has(f, true);
  s.owned = n;
  for_each_field(s, [&](auto def, auto& v) {
    using T = typename decltype(def)::type;
    if (!s.has(def.field)) return;
    v.resize(def.width * n);
    for (std::size_t r = 0; r < n; ++r)
      for (int c = 0; c < def.width; ++c)
        v[def.width * r + c] = static_cast<T>(1000 * r + 10 * static_cast<int>(def.field) + c);
  });
  return s;
}

/// The row of `s` whose values are those numbered_state gave row `was` (every held field).
void expect_row(const ParticleState& s, std::size_t row, std::size_t was) {
  for_each_field(s, [&](auto def, const auto& v) {
    using T = typename decltype(def)::type;
    if (!s.has(def.field)) return;
    for (int c = 0; c < def.width; ++c)
      EXPECT_EQ(v[def.width * row + c],
                static_cast<T>(1000 * was + 10 * static_cast<int>(def.field) + c))
          << field_name(def.field) << " row " << row;
  });
}

TEST(ParticleFields, DatasetNamesAndRolesAsTheFilesHaveThem) {
  EXPECT_STREQ(field_name(Field::tau), "sps_tau");
  EXPECT_STREQ(field_name(Field::pos_prev), "pos_prev");
  for (const Field f : {Field::pos, Field::vel, Field::rho, Field::type, Field::id, Field::mk})
    EXPECT_TRUE(field_roles(f) & kFileColumn) << field_name(f);
  EXPECT_FALSE(field_roles(Field::normal) & kHaloFull);  // only when the halo carries it
  EXPECT_FALSE(field_roles(Field::mk) & kHaloFull);      // halo rows read mk 0
}

TEST(ParticleFields, PermuteAndCompactMoveEveryHeldField) {
  ParticleState s = numbered_state(7, {Field::pos_prev, Field::vel_prev, Field::rho_prev,
                                       Field::tau, Field::normal, Field::trace});
  const std::vector<std::uint32_t> order = {6, 2, 0, 5, 1, 3, 4};
  s.permute(order);
  for (std::size_t k = 0; k < order.size(); ++k) expect_row(s, k, order[k]);
  const std::vector<std::uint8_t> keep = {1, 0, 1, 1, 0, 0, 1};
  s.compact(keep);
  ASSERT_EQ(s.owned, 4u);
  const std::size_t was[] = {6, 0, 5, 4};
  for (std::size_t k = 0; k < 4; ++k) expect_row(s, k, was[k]);
  EXPECT_TRUE(s.pos_prev.size() == 12 && s.tau.size() == 24 && s.trace.size() == 4);
}

TEST(ParticleFields, FieldsNotHeldStayEmpty) {
  ParticleState s = numbered_state(5, {Field::tau});
  s.permute(std::vector<std::uint32_t>{4, 3, 2, 1, 0});
  EXPECT_TRUE(s.pos_prev.empty() && s.normal.empty() && s.trace.empty());
  EXPECT_EQ(s.tau.size(), 30u);
}

TEST(ParticleFields, RecordsHoldTheHeldFieldsOfTheirRole) {
  ParticleState s = numbered_state(
      3, {Field::pos_prev, Field::vel_prev, Field::rho_prev, Field::tau, Field::normal});
  const RecordLayout migrated = RecordLayout::of(s, kMigrated);
  // pos 24 + vel 12 + rho 4 + type 1 + id 8 + mk 2 + pos_prev 24 + vel_prev 12 + rho_prev 4 +
  // tau 24 + normal 12 (the trace field is not held).
  EXPECT_EQ(migrated.bytes, 127u);
  EXPECT_FALSE(migrated.holds(Field::trace));
  const RecordLayout full = RecordLayout::of(s, kHaloFull);
  EXPECT_EQ(full.bytes, 24u + 12 + 4 + 1 + 8 + 24);  // pos vel rho type id tau
  EXPECT_FALSE(full.holds(Field::normal));
  const Field normal[] = {Field::normal};
  EXPECT_TRUE(RecordLayout::of(s, kHaloFull, normal).holds(Field::normal));
  const RecordLayout refresh = RecordLayout::of(s, kHaloRefresh);
  EXPECT_EQ(refresh.bytes, 24u + 12 + 4 + 24);  // pos vel rho tau

  // A record packed from one row and unpacked into another state's row holds every field.
  std::vector<unsigned char> record(migrated.bytes);
  migrated.pack(s, 2, record.data());
  ParticleState t = numbered_state(
      2, {Field::pos_prev, Field::vel_prev, Field::rho_prev, Field::tau, Field::normal});
  migrated.unpack(t, 0, record.data());
  expect_row(t, 0, 2);
  expect_row(t, 1, 1);
}

TEST(ParticleFields, DropHaloTrimsOnlyTheArraysWithHaloRows) {
  ParticleState s = numbered_state(4, {Field::pos_prev, Field::tau});
  s.owned = 3;           // the last row plays a halo row
  s.pos_prev.resize(9);  // history has no halo rows
  s.drop_halo();
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.tau.size(), 18u);
  EXPECT_EQ(s.pos_prev.size(), 9u);
  for (std::size_t r = 0; r < 3; ++r) expect_row(s, r, r);
}

TEST(TraceField, CheckNamesTheRowThatDoesNotMatch) {
  ParticleState s = numbered_state(4, {});
  std::iota(s.id.begin(), s.id.end(), std::uint64_t{40});
  fill_trace(s);
  EXPECT_NO_THROW(check_trace(s, "test"));
  s.trace[2] ^= 1;
  try {
    check_trace(s, "test");
    FAIL() << "a wrong trace passed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 2 (owned, particle id 42)"), std::string::npos)
        << e.what();
  }
  EXPECT_NE(trace_value(0), trace_value(1));
}

}  // namespace
}  // namespace sph::solver
