#pragma once
// One particle's fields as a flat record of bytes, for what travels between ranks (migration,
// the halo, redistribution by id): the record holds the fields of SPH_PARTICLE_FIELDS that a
// state holds and that take part in the exchange, in the order of the list. Every rank of a
// run holds the same fields, so every rank builds the same layout.

#include <array>
#include <cstdint>
#include <cstring>
#include <span>

#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct RecordLayout {
  std::array<bool, kFieldCount> in{};             ///< fields in the record
  std::array<std::size_t, kFieldCount> offset{};  ///< their byte offsets
  std::size_t bytes = 0;                          ///< bytes per record

  /// The fields `s` holds whose roles meet `roles`, and those of `also` that it holds.
  static RecordLayout of(const ParticleState& s, unsigned roles, std::span<const Field> also = {}) {
    RecordLayout l;
    for_each_field(s, [&](auto def, const auto&) {
      bool wanted = (def.roles & roles) != 0;
      for (const Field f : also) wanted = wanted || f == def.field;
      if (!wanted || !s.has(def.field)) return;
      const int k = static_cast<int>(def.field);
      l.in[k] = true;
      l.offset[k] = l.bytes;
      l.bytes += def.row_bytes;
    });
    return l;
  }
  bool holds(Field f) const { return in[static_cast<int>(f)]; }

  /// Copies row `row` of `s` into the record at `out`.
  void pack(const ParticleState& s, std::size_t row, unsigned char* out) const {
    for_each_field(s, [&](auto def, const auto& v) {
      const int k = static_cast<int>(def.field);
      if (in[k]) std::memcpy(out + offset[k], v.data() + def.width * row, def.row_bytes);
    });
  }
  /// Copies the record at `record` into row `row` of `s` (its arrays already hold the row).
  void unpack(ParticleState& s, std::size_t row, const unsigned char* record) const {
    for_each_field(s, [&](auto def, auto& v) {
      const int k = static_cast<int>(def.field);
      if (in[k]) std::memcpy(v.data() + def.width * row, record + offset[k], def.row_bytes);
    });
  }
};

}  // namespace sph::solver
