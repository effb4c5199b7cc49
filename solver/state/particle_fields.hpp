#pragma once
// The per-particle fields of the solver, declared once (docs/DESIGN.md, "How to add a
// per-particle field"). Each line of SPH_PARTICLE_FIELDS names a field and says in which of
// the generic operations it takes part; ParticleState holds one array per line, and sorting,
// compaction, dropping the halo, migration, the halo exchange and its refresh, redistribution
// by id, the checkpoint and the part files loop over this list rather than naming fields.

#include <array>
#include <cstdint>
#include <type_traits>

namespace sph::solver {

/// What a field takes part in (FieldDef::roles).
enum FieldRole : unsigned {
  kFileColumn = 1u << 0,   ///< a column of the particle files (ParticleArrays): always held
  kMigrated = 1u << 1,     ///< travels with its particle to another rank and in redistributions
  kHaloFull = 1u << 2,     ///< sent to the neighbour ranks before the first pass of a step
  kHaloRefresh = 1u << 3,  ///< sent again between the passes of a step (after the predictor)
  kHaloRows = 1u << 4,     ///< spans the halo rows without being sent (they read zero)
  kCheckpoint = 1u << 5,   ///< a dataset of its own in checkpoint.h5 (under its dataset name)
  kPart = 1u << 6,         ///< written to the part files (file columns always are)
};

// X(member, element type, values per row, dataset name, roles). Every field is sorted with
// the rows (cell order, id order) and compacted when rows are dropped; a field other than the
// file columns is held only while ParticleState::has() says so (its array is empty otherwise).
// The order of the lines is the order of the fields in the records sent between ranks.
#define SPH_PARTICLE_FIELDS(X)                                                                     \
  /* The particle files' columns: position x y z, velocity, density, ParticleType code, id, mk. */ \
  X(pos, double, 3, "pos", kFileColumn | kPart | kMigrated | kHaloFull | kHaloRefresh)             \
  X(vel, float, 3, "vel", kFileColumn | kPart | kMigrated | kHaloFull | kHaloRefresh)              \
  X(rho, float, 1, "rho", kFileColumn | kPart | kMigrated | kHaloFull | kHaloRefresh)              \
  X(type, std::uint8_t, 1, "type", kFileColumn | kPart | kMigrated | kHaloFull)                    \
  X(id, std::uint64_t, 1, "id", kFileColumn | kPart | kMigrated | kHaloFull)                       \
  X(mk, std::uint16_t, 1, "mk", kFileColumn | kPart | kMigrated | kHaloRows)                       \
  /* The index into the material table (solver/physics/materials.hpp), from type and mk at         \
     load, held when some mk has a material of its own (else the type is the index): the pair      \
     loop reads every neighbour's, so it goes with the halo. */                                    \
  X(material, std::uint8_t, 1, "material", kMigrated | kHaloFull)                                  \
  /* Integrator history: Symplectic's start of step, Verlet's previous step. */                    \
  X(pos_prev, double, 3, "pos_prev", kMigrated | kCheckpoint)                                      \
  X(vel_prev, float, 3, "vel_prev", kMigrated | kCheckpoint)                                       \
  X(rho_prev, float, 1, "rho_prev", kMigrated | kCheckpoint)                                       \
  /* Laminar + SPS: tau / rho (xx xy xz yy yz zz) of the last pass, read by the next. */           \
  X(tau, float, 6, "sps_tau", kMigrated | kHaloFull | kHaloRefresh | kCheckpoint)                  \
  /* mDBC: the vector to the ghost node; the no-penetration condition adds it to the halo          \
     (Halo::carry). */                                                                             \
  X(normal, float, 3, "normal", kMigrated | kCheckpoint)                                           \
  /* Diagnostics (BREAKWATER_TRACE_FIELD=1): a value fixed by the particle's id, checked           \
     wherever the particle goes (solver/state/trace_field.hpp). */                                 \
  X(trace, std::uint64_t, 1, "trace", kMigrated | kHaloFull | kHaloRefresh | kCheckpoint | kPart)

/// The fields by name: Field::pos, Field::tau, ...
enum class Field : int {
#define SPH_FIELD_ENUM(member, T, width, name, roles) member,
  SPH_PARTICLE_FIELDS(SPH_FIELD_ENUM)
#undef SPH_FIELD_ENUM
};

inline constexpr int kFieldCount = 0
#define SPH_FIELD_COUNT(member, T, width, name, roles) +1
    SPH_PARTICLE_FIELDS(SPH_FIELD_COUNT)
#undef SPH_FIELD_COUNT
    ;

/// A field's declaration as a type, so that generic code knows its element type and width at
/// compile time (the loops over rows stay as fast as the hand-written ones).
template <Field F, class T, int W, unsigned R>
struct FieldDef {
  using type = T;
  static constexpr Field field = F;
  static constexpr int width = W;
  static constexpr unsigned roles = R;
  static constexpr std::size_t row_bytes = sizeof(T) * W;
  static_assert(std::is_trivially_copyable_v<T>);
};

/// Dataset names, by Field.
inline constexpr std::array<const char*, kFieldCount> kFieldNames = {
#define SPH_FIELD_NAME(member, T, width, name, roles) name,
    SPH_PARTICLE_FIELDS(SPH_FIELD_NAME)
#undef SPH_FIELD_NAME
};

/// Roles, by Field.
inline constexpr std::array<unsigned, kFieldCount> kFieldRoles = {
#define SPH_FIELD_ROLES(member, T, width, name, roles) (roles),
    SPH_PARTICLE_FIELDS(SPH_FIELD_ROLES)
#undef SPH_FIELD_ROLES
};

inline constexpr const char* field_name(Field f) {
  return kFieldNames[static_cast<int>(f)];
}
inline constexpr unsigned field_roles(Field f) {
  return kFieldRoles[static_cast<int>(f)];
}

/// Calls f(FieldDef<...>{}, array) for every field of `s` (a ParticleState, const or not), in
/// the order of SPH_PARTICLE_FIELDS.
template <class State, class F>
void for_each_field(State& s, F&& f) {
#define SPH_FIELD_VISIT(member, T, width, name, roles) \
  f(FieldDef<Field::member, T, width, (roles)>{}, s.member);
  SPH_PARTICLE_FIELDS(SPH_FIELD_VISIT)
#undef SPH_FIELD_VISIT
}

/// Calls f(FieldDef<...>{}, a's array, b's array) for every field of two states side by side.
template <class StateA, class StateB, class F>
void for_each_field_pair(StateA& a, StateB& b, F&& f) {
#define SPH_FIELD_VISIT2(member, T, width, name, roles) \
  f(FieldDef<Field::member, T, width, (roles)>{}, a.member, b.member);
  SPH_PARTICLE_FIELDS(SPH_FIELD_VISIT2)
#undef SPH_FIELD_VISIT2
}

}  // namespace sph::solver
