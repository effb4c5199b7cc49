#pragma once
// Sums of doubles that give the same bits whatever the order of the terms and however they are
// split among threads and ranks: the floating bodies' force and torque (docs/DESIGN.md,
// "Floating bodies"). Each slot's terms are put on a fixed-point grid before summing:
//   q = round(v 2^s),  s = 61 - ceil(log2(max |v| (n + 1)))
// with max |v| the exact largest term over all ranks and n a bound on the number of terms, so
// the integer sum stays below 2^62 and integer addition is exact in any order. The grid's
// spacing 2^-s is below max |v| (n + 1) 2^-60, so each term moves by at most half that (about
// 5e-13 max |v| for a body of 10^6 particles), far below the single-precision rounding of the
// accelerations summed.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/parallel/ranks.hpp"

namespace sph::solver {

class ExactSum {
 public:
  /// `slots` sums, each of at most `terms[k]` terms over all ranks.
  explicit ExactSum(std::vector<std::uint64_t> terms)
      : terms_(std::move(terms)),
        max_(terms_.size(), 0.0),
        shift_(terms_.size(), 0),
        sum_(terms_.size(), 0) {}

  std::size_t slots() const { return terms_.size(); }
  /// First pass: the terms' magnitudes (any order, any thread; local to this rank).
  std::vector<double>& maxima() { return max_; }
  /// Makes the maxima global and fixes each slot's grid. Collective.
  void fix_grid(const Ranks& peers) {
    if (peers.size() > 1) peers.max(std::span<double>(max_));
    for (std::size_t k = 0; k < max_.size(); ++k) {
      if (!(max_[k] > 0)) {
        shift_[k] = 0;
        continue;
      }
      const double bound = max_[k] * static_cast<double>(terms_[k] + 1);
      shift_[k] = 62 - static_cast<int>(std::ceil(std::log2(bound))) - 1;
    }
    std::fill(sum_.begin(), sum_.end(), 0);
  }
  /// A term on slot k's grid.
  std::int64_t quantise(std::size_t k, double v) const {
    return static_cast<std::int64_t>(std::llround(std::ldexp(v, shift_[k])));
  }
  /// Second pass: the quantised terms added in (integers, any order).
  std::vector<std::int64_t>& sums() { return sum_; }
  /// The global sums. Collective.
  std::vector<double> finish(const Ranks& peers) {
    if (peers.size() > 1) peers.sum(std::span<std::int64_t>(sum_));
    std::vector<double> out(sum_.size());
    for (std::size_t k = 0; k < sum_.size(); ++k)
      out[k] = std::ldexp(static_cast<double>(sum_[k]), -shift_[k]);
    return out;
  }

 private:
  std::vector<std::uint64_t> terms_;
  std::vector<double> max_;
  std::vector<int> shift_;
  std::vector<std::int64_t> sum_;
};

}  // namespace sph::solver
