#pragma once
// The interaction loop's instantiations behind the Interactor interface, for the two
// translation units that hold them (interactor.cpp without shifting, interactor_shift.cpp
// with it). Internal to the solver's physics.

#include <memory>
#include <optional>

#include "core/error.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/kernel_dispatch.hpp"
#include "kernels/tait_eos.hpp"
#include "kernels/wendland.hpp"
#include "solver/physics/interactor.hpp"
#include "solver/physics/viscosity.hpp"

namespace sph::solver::detail {

template <int Dim, class Kernel, class Viscosity, class Diffusion, bool Shift>
class InteractorImpl final : public Interactor {
 public:
  InteractorImpl(const PhysicsConstants& c, double h, int shift_mode)
      : c_(c), kernel_(h), shift_mode_(shift_mode) {
    kernel_name = Kernel::name;
    viscosity_name = Viscosity::name;
    diffusion_name = Diffusion::name;
  }
  using Interactor::compute;
  void load(const ParticleState& s, const CellList& cells,
            std::span<const std::uint32_t> row_of_sorted) override {
    // Pressure once per particle and pass, outside the pair loop. The origin is the global
    // grid's on every rank, so a particle's float coordinates are the same everywhere.
    const Vec3 origin = cells.grid().origin;
    if constexpr (Viscosity::kSps) {
      if (!s.has(Field::tau))
        throw Error(
            "Interactor::load: SPS viscosity needs the particles' tau "
            "(ParticleState::has(Field::tau))");
    }
    if (materials_.by_mk() && !s.has(Field::material))
      throw Error(
          "Interactor::load: some mk has a material of its own, but the particles hold no "
          "Field::material (MaterialTable::assign)");
    release();
    loaded_.emplace(*scratch_);
    fill_hot(hot_, s, cells.size(), row_of_sorted, origin, materials_, *scratch_);
    if constexpr (Viscosity::kSps) hot_.fill_tau(s, cells.size(), row_of_sorted, *scratch_);
    if constexpr (Shift) hot_.fill_shift(s, cells.size(), row_of_sorted, shift_mode_);
  }
  void compute(const CellList& cells, const PassRows& rows, Derivatives& out,
               InteractionCount* count) override {
    if (!loaded_ || hot_.x.size() != cells.size())
      throw Error(
          "Interactor::compute: the loaded particles are not those of this cell list (load() it "
          "first)");
    if (Viscosity::kSps && out.tau.size() < 6 * out.drho.size())
      throw Error(
          "Interactor::compute: SPS viscosity needs Derivatives::with_tau before begin_pass()");
    if (Shift && out.shift.size() < 4 * out.drho.size())
      throw Error(
          "Interactor::compute: shifting needs Derivatives::with_shift before begin_pass()");
    interact<Dim, Kernel, Viscosity, Diffusion, Shift>(hot_, cells, rows, kernel_, c_, out, count);
  }
  void release() override {
    hot_ = HotParticles{};
    loaded_.reset();
  }
  void share_scratch(ScratchArena& scratch) override {
    if (loaded_)
      throw Error("Interactor::share_scratch: the loop's arrays are loaded (release() them first)");
    scratch_ = &scratch;
  }
  const PhysicsConstants& constants() const override { return c_; }

 private:
  PhysicsConstants c_;
  Kernel kernel_;
  int shift_mode_;  ///< Parameters::shifting (with Shift)
  ScratchArena own_scratch_;
  ScratchArena* scratch_ = &own_scratch_;
  std::optional<ScratchArena::Scope> loaded_;  ///< open while hot_ holds arrays
  HotParticles hot_;
};

template <bool Shift, int Dim, class Kernel, class Viscosity>
std::unique_ptr<Interactor> with_diffusion(int ddt, const PhysicsConstants& pc, double h,
                                           int shift) {
  switch (ddt) {
    case 0:
      return std::make_unique<InteractorImpl<Dim, Kernel, Viscosity, NoDiffusion, Shift>>(pc, h,
                                                                                          shift);
    case 1:
      return std::make_unique<InteractorImpl<Dim, Kernel, Viscosity, MolteniDiffusion, Shift>>(
          pc, h, shift);
    case 2:
      return std::make_unique<
          InteractorImpl<Dim, Kernel, Viscosity, FourtakasDiffusion<false>, Shift>>(pc, h, shift);
    default:
      return std::make_unique<
          InteractorImpl<Dim, Kernel, Viscosity, FourtakasDiffusion<true>, Shift>>(pc, h, shift);
  }
}

template <bool Shift, int Dim, class Kernel>
std::unique_ptr<Interactor> with_viscosity(const CaseDef& c, const PhysicsConstants& pc, double h) {
  const int ddt = c.parameters.density_dt, sh = c.parameters.shifting;
  if (c.parameters.visco_treatment == 1)
    return with_diffusion<Shift, Dim, Kernel, ArtificialViscosity>(ddt, pc, h, sh);
  if (c.parameters.visco_treatment == 2)
    return with_diffusion<Shift, Dim, Kernel, LaminarSpsViscosity>(ddt, pc, h, sh);
  return with_diffusion<Shift, Dim, Kernel, LaminarViscosity>(ddt, pc, h, sh);
}

/// The instantiations for one value of Shift (each in its own translation unit: the
/// instantiations compile in parallel).
template <bool Shift>
std::unique_ptr<Interactor> make_interactor_for(const CaseDef& c, const ResolvedConstants& k) {
  const PhysicsConstants pc = physics_constants(c, k);
  return with_kernel<float>(k.dim, c.parameters.kernel == 1, k.h, [&](auto kernel) {
    using Kernel = decltype(kernel);
    return with_viscosity<Shift, Kernel::dim, Kernel>(c, pc, k.h);
  });
}

std::unique_ptr<Interactor> make_shifting_interactor(const CaseDef& c, const ResolvedConstants& k);

}  // namespace sph::solver::detail
