#include "solver/physics/materials.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace sph::solver {

MaterialTable MaterialTable::standard(double mass_fluid, double mass_bound, double rho0, double b,
                                      double gamma) {
  MaterialTable t;
  const auto boundary = [&](const char* name) {
    return Material{name, false, false, mass_bound, rho0, b, gamma};
  };
  t.materials_ = {boundary("fixed boundary"), boundary("moving boundary"),
                  boundary("floating boundary"),
                  Material{"fluid", true, true, mass_fluid, rho0, b, gamma}};
  return t;
}

std::uint8_t MaterialTable::add(Material m) {
  if (materials_.size() >= kMaxMaterials)
    throw Error("MaterialTable::add: more than " + std::to_string(kMaxMaterials) +
                " materials (a particle's index is one byte)");
  if (m.fluid) m.accelerated = true;
  materials_.push_back(std::move(m));
  return static_cast<std::uint8_t>(materials_.size() - 1);
}

void MaterialTable::assign_mk(std::uint16_t mk, std::uint8_t m) {
  if (m >= materials_.size())
    throw Error("MaterialTable::assign_mk: no material " + std::to_string(m));
  const auto at =
      std::lower_bound(by_mk_.begin(), by_mk_.end(), std::make_pair(mk, std::uint8_t{0}));
  if (at != by_mk_.end() && at->first == mk) {
    at->second = m;
  } else {
    by_mk_.insert(at, {mk, m});
  }
}

void MaterialTable::set_accelerated(std::uint8_t m, bool on) {
  if (m >= materials_.size())
    throw Error("MaterialTable::set_accelerated: no material " + std::to_string(m));
  if (materials_[m].fluid) return;  // a fluid always is
  materials_[m].accelerated = on;
}

std::uint8_t MaterialTable::material_of(std::uint8_t type, std::uint16_t mk) const {
  if (!by_mk_.empty()) {
    const auto at =
        std::lower_bound(by_mk_.begin(), by_mk_.end(), std::make_pair(mk, std::uint8_t{0}));
    if (at != by_mk_.end() && at->first == mk) return at->second;
  }
  if (type >= kParticleTypeCount)
    throw Error("MaterialTable::material_of: particle type " + std::to_string(type) +
                " is none of fixed, moving, floating, fluid");
  return type;  // the standard materials are in type order
}

void MaterialTable::assign(ParticleState& s) const {
  s.set_has(Field::material, true);
  s.material.resize(s.owned);
  for (std::size_t r = 0; r < s.owned; ++r) s.material[r] = material_of(s.type[r], s.mk[r]);
}

bool MaterialTable::accelerates_non_fluid() const {
  return std::any_of(materials_.begin(), materials_.end(),
                     [](const Material& m) { return !m.fluid && m.accelerated; });
}

bool MaterialTable::one_eos() const {
  return std::all_of(materials_.begin(), materials_.end(), [&](const Material& m) {
    return m.rho0 == materials_[0].rho0 && m.b == materials_[0].b && m.gamma == materials_[0].gamma;
  });
}

}  // namespace sph::solver
