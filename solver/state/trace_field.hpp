#pragma once
// The trace field (Field::trace), a diagnostic of the parallel machinery: with the environment
// variable BREAKWATER_TRACE_FIELD=1 every particle carries a 64-bit value fixed by its id
// (splitmix64 of the id), declared like any other field and taken through everything the
// schema drives: the sort, migration, the halo exchange and its refresh, redistribution,
// the checkpoint and the part files (dataset "trace"). The solver checks every row, owned and
// halo, after each exchange of a step; a value that does not match its id stops the run with
// the row and the id. Without the variable the field is not held and costs nothing.

#include <cstdint>

#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// True when BREAKWATER_TRACE_FIELD is set to 1.
bool trace_field_requested();

/// The value the trace field holds for a particle id (splitmix64's finaliser of id + 1).
constexpr std::uint64_t trace_value(std::uint64_t id) {
  std::uint64_t z = id + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Holds the field and gives each owned row its value.
void fill_trace(ParticleState& s);

/// Throws Error when a row of `s` (owned, then halo) holds another value than its id's, or
/// when `s` does not hold the field over all its rows; `where` names the point of the step.
void check_trace(const ParticleState& s, const char* where);

}  // namespace sph::solver
