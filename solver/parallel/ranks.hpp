#pragma once
// The ranks of a run as the rest of the solver sees them: who this rank is, reductions, an
// exclusive prefix sum and gathers of records. The run loop, the gauges and the output call
// MPI only through this (and libsph/io for parallel HDF5). Over a serial IoComm or one rank
// every operation is a copy with no MPI call.

#include <mpi.h>

#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "io/io_comm.hpp"

namespace sph::solver {

class Ranks {
 public:
  /// The ranks of `comm` (MPI started).
  static Ranks over(MPI_Comm comm);
  /// Those of a particle file's communicator: one rank, with no MPI call, when it is serial.
  static Ranks of(const IoComm& io);

  int rank() const { return rank_; }
  int size() const { return size_; }
  IoComm io() const { return parallel_ ? IoComm::over(comm_) : IoComm::serial(); }

  /// Every rank gets the element-wise maximum / sum of `v` over the ranks (in place). T is
  /// int, float, double, std::uint64_t or std::int64_t. A maximum does not depend on the order of
  /// the ranks; nor does a sum of integers (the solver sums no floating-point value this way).
  template <class T>
  void max(std::span<T> v) const;
  template <class T>
  void sum(std::span<T> v) const;
  template <class T>
  T max(T v) const {
    max(std::span<T>(&v, 1));
    return v;
  }
  template <class T>
  T sum(T v) const {
    sum(std::span<T>(&v, 1));
    return v;
  }
  /// The sum of `v` over the lower ranks (0 on rank 0).
  std::uint64_t exclusive_sum(std::uint64_t v) const;

  /// Every rank's records, concatenated in rank order: on rank 0 only (others get none), or
  /// on every rank.
  template <class T>
  std::vector<T> gather_to_root(std::span<const T> mine) const {
    static_assert(std::is_trivially_copyable_v<T>);
    return from_bytes<T>(gather_bytes(as_bytes(mine), false));
  }
  template <class T>
  std::vector<T> all_gather(std::span<const T> mine) const {
    static_assert(std::is_trivially_copyable_v<T>);
    return from_bytes<T>(gather_bytes(as_bytes(mine), true));
  }

 private:
  Ranks(bool parallel, MPI_Comm comm);
  template <class T>
  static std::span<const unsigned char> as_bytes(std::span<const T> v) {
    return {reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(T)};
  }
  template <class T>
  static std::vector<T> from_bytes(const std::vector<unsigned char>& b) {
    std::vector<T> out(b.size() / sizeof(T));
    if (!b.empty()) __builtin_memcpy(out.data(), b.data(), b.size());
    return out;
  }
  std::vector<unsigned char> gather_bytes(std::span<const unsigned char> mine, bool everyone) const;

  bool parallel_ = false;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
};

/// Starts MPI for a program that did not (a test, a library user: a single-rank MPI program
/// that finishes MPI at exit); a no-op once it runs.
void ensure_mpi();
/// The solver's own start and end (main.cpp): MPI with funnelled threads; finish; and the
/// abort that stops every rank when one fails.
void start_mpi(int* argc, char*** argv);
void finish_mpi();
[[noreturn]] void abort_all_ranks(int code);

}  // namespace sph::solver
