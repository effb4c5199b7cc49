// The interaction loop's instantiations with particle shifting (interactor_impl.hpp).
#include "solver/physics/interactor_impl.hpp"

namespace sph::solver::detail {

std::unique_ptr<Interactor> make_shifting_interactor(const CaseDef& c, const ResolvedConstants& k) {
  return make_interactor_for<true>(c, k);
}

}  // namespace sph::solver::detail
