#pragma once
// The material table of the interaction loop: what a particle is made of. A particle's
// material is its type's standard one, or, when a feature gives its mk a material of its own,
// the one-byte index it then carries (Field::material, set at load from its type and mk and
// carried with it to other ranks); the loop reads, per neighbour, its material's mass (and
// whether it is fluid) from the neighbour's record, and each particle's pressure comes from its
// material's equation of state when the loop's arrays are filled.
//
// Every case starts with the standard materials, one per particle type: the fluid, the fixed
// boundary, the moving boundary and the floating boundary, with the case's masses and one
// Tait equation of state. Features add materials of their own (a second fluid phase, a
// floating body with its own particle mass) and give them to particles by mk.
//
// A non-fluid material is not accelerated: its particles keep their positions as far as the
// pair loop is concerned (dynamic boundaries: continuity only, zero acceleration). A module
// may ask for a non-fluid material's accelerations (set_accelerated): the loop then also sums
// the fluid's force per unit mass on each of its particles, gravity excluded (a floating
// body sums m_a a_a over its particles). Scenes where no module asks pay one test per
// boundary particle and pass.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/particle_arrays.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

struct Material {
  std::string name;
  bool fluid = true;  ///< a fluid phase; else a boundary (fixed, moving, floating)
  /// The loop computes its particles' accelerations: always for a fluid; for a non-fluid
  /// material only when a module asks (the fluid's force on it, gravity excluded).
  bool accelerated = true;
  double mass = 0;  ///< particle mass
  /// Tait: P = b ((rho / rho0)^gamma - 1).
  double rho0 = 1000, b = 0, gamma = 7;
};

class MaterialTable {
 public:
  static constexpr std::size_t kMaxMaterials = 256;  ///< indices are one byte
  /// The standard materials' indices (a particle of type t has material t until an mk says
  /// otherwise).
  static constexpr std::uint8_t kFixed = 0, kMoving = 1, kFloating = 2, kFluid = 3;

  /// The standard materials: fixed, moving and floating boundaries of mass `mass_bound`, the
  /// fluid of mass `mass_fluid`, all with the equation of state (rho0, b, gamma).
  static MaterialTable standard(double mass_fluid, double mass_bound, double rho0, double b,
                                double gamma);

  std::size_t size() const { return materials_.size(); }
  const Material& operator[](std::size_t m) const { return materials_[m]; }
  /// Adds a material; returns its index. Throws Error past kMaxMaterials.
  std::uint8_t add(Material m);
  /// The particles of stored mk `mk` get material `m` (in place of their type's).
  void assign_mk(std::uint16_t mk, std::uint8_t m);
  /// The fluid's force on the particles of non-fluid material `m` is computed (or not).
  void set_accelerated(std::uint8_t m, bool on);

  /// The material of a particle of type `type` and stored mk `mk`.
  std::uint8_t material_of(std::uint8_t type, std::uint16_t mk) const;
  /// Some mk has a material of its own (particles need Field::material).
  bool by_mk() const { return !by_mk_.empty(); }
  /// Holds Field::material and sets it for the owned rows of `s` from their type and mk.
  void assign(ParticleState& s) const;
  /// Some non-fluid material is accelerated.
  bool accelerates_non_fluid() const;
  /// Every material has the same equation of state.
  bool one_eos() const;

 private:
  std::vector<Material> materials_;
  std::vector<std::pair<std::uint16_t, std::uint8_t>> by_mk_;  ///< sorted by mk
};

}  // namespace sph::solver
