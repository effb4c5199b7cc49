#pragma once
// The one place where the run-time choice of dimension and kernel becomes a template argument:
// with_kernel(dim, cubic, h, f) calls f with the evaluator (in precision Real) of that kernel
// in that dimension, and returns what f returns (the same type for every kernel). Every
// templated pass (the interaction loop's instantiations, mDBC, no-penetration, sampling)
// dispatches through it.

#include "kernels/cubic_spline.hpp"
#include "kernels/wendland.hpp"

namespace sph {

template <class Real, class F>
decltype(auto) with_kernel(int dim, bool cubic, double h, F&& f) {
  if (dim == 2) return cubic ? f(CubicSplineKernel<2, Real>(h)) : f(WendlandKernel<2, Real>(h));
  return cubic ? f(CubicSplineKernel<3, Real>(h)) : f(WendlandKernel<3, Real>(h));
}

}  // namespace sph
