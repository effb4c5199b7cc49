#include "solver/physics/interactor.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "core/error.hpp"

#include "kernels/cubic_spline.hpp"
#include "kernels/tait_eos.hpp"
#include "kernels/wendland.hpp"
#include "solver/physics/viscosity.hpp"

namespace sph::solver {
namespace {

template <int Dim, class Kernel, class Viscosity, class Diffusion>
class InteractorImpl final : public Interactor {
 public:
  InteractorImpl(const PhysicsConstants& c, double h, const TaitEos& eos)
      : c_(c), kernel_(h), gamma7_(eos.gamma_is_7()), eos7_(TaitEos{eos.rho0, eos.b, 7.0}), eos_any_(eos) {
    kernel_name = Kernel::name;
    viscosity_name = Viscosity::name;
    diffusion_name = Diffusion::name;
  }
  using Interactor::compute;
  void load(const ParticleState& s, const CellList& cells, std::span<const std::uint32_t> row_of_sorted) override {
    // Pressure once per particle and pass, outside the pair loop. The origin is the global
    // grid's on every rank, so a particle's float coordinates are the same everywhere.
    const Vec3 origin = cells.grid().origin;
    if constexpr (Viscosity::kSps) {
      if (!s.has_tau) throw Error("Interactor::load: SPS viscosity needs the particles' tau (ParticleState::has_tau)");
    }
    release();
    loaded_.emplace(*scratch_);
    if (gamma7_) {
      hot_.fill(s, cells.size(), row_of_sorted, origin, eos7_, *scratch_);
    } else {
      hot_.fill(s, cells.size(), row_of_sorted, origin, eos_any_, *scratch_);
    }
    if constexpr (Viscosity::kSps) hot_.fill_tau(s, cells.size(), row_of_sorted, *scratch_);
  }
  void compute(const CellList& cells, const PassRows& rows, Derivatives& out, InteractionCount* count) override {
    if (!loaded_ || hot_.x.size() != cells.size())
      throw Error("Interactor::compute: the loaded particles are not those of this cell list (load() it first)");
    if (Viscosity::kSps && out.tau.size() < 6 * out.drho.size())
      throw Error("Interactor::compute: SPS viscosity needs Derivatives::with_tau before begin_pass()");
    interact<Dim, Kernel, Viscosity, Diffusion>(hot_, cells, rows, kernel_, c_, out, count);
  }
  void release() override {
    hot_ = HotParticles{};
    loaded_.reset();
  }
  void share_scratch(ScratchArena& scratch) override {
    if (loaded_) throw Error("Interactor::share_scratch: the loop's arrays are loaded (release() them first)");
    scratch_ = &scratch;
  }
  const PhysicsConstants& constants() const override { return c_; }

 private:
  PhysicsConstants c_;
  Kernel kernel_;
  bool gamma7_;
  TaitEvaluator<float, true> eos7_;     ///< gamma = 7: multiplications only
  TaitEvaluator<float, false> eos_any_;  ///< any other gamma
  ScratchArena own_scratch_;
  ScratchArena* scratch_ = &own_scratch_;
  std::optional<ScratchArena::Scope> loaded_;  ///< open while hot_ holds arrays
  HotParticles hot_;
};

template <int Dim, class Kernel, class Viscosity>
std::unique_ptr<Interactor> with_diffusion(int ddt, const PhysicsConstants& pc, double h, const TaitEos& eos) {
  switch (ddt) {
    case 0: return std::make_unique<InteractorImpl<Dim, Kernel, Viscosity, NoDiffusion>>(pc, h, eos);
    case 1: return std::make_unique<InteractorImpl<Dim, Kernel, Viscosity, MolteniDiffusion>>(pc, h, eos);
    case 2: return std::make_unique<InteractorImpl<Dim, Kernel, Viscosity, FourtakasDiffusion<false>>>(pc, h, eos);
    default: return std::make_unique<InteractorImpl<Dim, Kernel, Viscosity, FourtakasDiffusion<true>>>(pc, h, eos);
  }
}

template <int Dim, class Kernel>
std::unique_ptr<Interactor> with_viscosity(const CaseDef& c, const PhysicsConstants& pc, double h, const TaitEos& eos) {
  const int ddt = c.parameters.density_dt;
  if (c.parameters.visco_treatment == 1) return with_diffusion<Dim, Kernel, ArtificialViscosity>(ddt, pc, h, eos);
  if (c.parameters.visco_treatment == 2) return with_diffusion<Dim, Kernel, LaminarSpsViscosity>(ddt, pc, h, eos);
  return with_diffusion<Dim, Kernel, LaminarViscosity>(ddt, pc, h, eos);
}

template <int Dim>
std::unique_ptr<Interactor> with_kernel(const CaseDef& c, const PhysicsConstants& pc, double h, const TaitEos& eos) {
  if (c.parameters.kernel == 1) return with_viscosity<Dim, CubicSplineKernel<Dim, float>>(c, pc, h, eos);
  return with_viscosity<Dim, WendlandKernel<Dim, float>>(c, pc, h, eos);
}

}  // namespace

PhysicsConstants physics_constants(const CaseDef& c, const ResolvedConstants& k) {
  PhysicsConstants p;
  p.h = static_cast<float>(k.h);
  p.eta2 = static_cast<float>(0.01 * k.h * k.h);
  p.mass_fluid = static_cast<float>(k.massfluid);
  p.mass_bound = static_cast<float>(k.massbound);
  p.rho0 = static_cast<float>(k.rho0);
  p.cs0 = static_cast<float>(std::sqrt(k.gamma * k.b / k.rho0));
  p.b = static_cast<float>(k.b);
  p.gamma = static_cast<float>(k.gamma);
  p.gravity[0] = static_cast<float>(c.constants.gravity.x);
  p.gravity[1] = static_cast<float>(c.constants.gravity.y);
  p.gravity[2] = static_cast<float>(c.constants.gravity.z);
  p.visco = static_cast<float>(c.parameters.visco);
  p.visco_bound_factor = static_cast<float>(c.parameters.visco_bound_factor);
  p.ddt_value = static_cast<float>(c.parameters.density_dt_value);
  p.sps_smag = static_cast<float>(std::pow(0.12 * k.dp, 2));
  p.sps_blin = static_cast<float>((2.0 / 3.0) * 0.0066 * k.dp * k.dp);
  return p;
}

CellGrid interaction_grid(const CaseDef& c, const ResolvedConstants& k) {
  Vec3 lower, upper;
  for (int a = 0; a < 3; ++a) {
    lower[a] = c.domain.posmin[a].absolute;
    upper[a] = c.domain.posmax[a].absolute;
  }
  if (k.dim == 2) lower.y = upper.y = 0;
  CellGrid grid = CellGrid::covering(lower, upper, k.h, k.dim);
  grid.span = 2;
  return grid;
}

std::unique_ptr<Interactor> make_interactor(const CaseDef& c, const ResolvedConstants& k) {
  const PhysicsConstants pc = physics_constants(c, k);
  const TaitEos eos{k.rho0, k.b, k.gamma};
  if (k.dim == 2) return with_kernel<2>(c, pc, k.h, eos);
  return with_kernel<3>(c, pc, k.h, eos);
}

}  // namespace sph::solver
