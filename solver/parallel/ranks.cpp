#include "solver/parallel/ranks.hpp"

#include <cstdlib>
#include <cstring>

namespace sph::solver {
namespace {

template <class T>
MPI_Datatype mpi_type();
template <>
MPI_Datatype mpi_type<int>() {
  return MPI_INT;
}
template <>
MPI_Datatype mpi_type<float>() {
  return MPI_FLOAT;
}
template <>
MPI_Datatype mpi_type<double>() {
  return MPI_DOUBLE;
}
template <>
MPI_Datatype mpi_type<std::uint64_t>() {
  return MPI_UINT64_T;
}
template <>
MPI_Datatype mpi_type<std::int64_t>() {
  return MPI_INT64_T;
}

}  // namespace

Ranks::Ranks(bool parallel, MPI_Comm comm) : parallel_(parallel), comm_(comm) {
  if (!parallel_) return;
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

Ranks Ranks::over(MPI_Comm comm) {
  return Ranks(true, comm);
}
Ranks Ranks::of(const IoComm& io) {
  return Ranks(io.parallel, io.comm);
}

template <class T>
void Ranks::max(std::span<T> v) const {
  if (size_ > 1 && !v.empty())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), mpi_type<T>(), MPI_MAX,
                  comm_);
}

template <class T>
void Ranks::sum(std::span<T> v) const {
  if (size_ > 1 && !v.empty())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), mpi_type<T>(), MPI_SUM,
                  comm_);
}

template void Ranks::max<int>(std::span<int>) const;
template void Ranks::max<float>(std::span<float>) const;
template void Ranks::max<double>(std::span<double>) const;
template void Ranks::max<std::uint64_t>(std::span<std::uint64_t>) const;
template void Ranks::sum<int>(std::span<int>) const;
template void Ranks::sum<std::uint64_t>(std::span<std::uint64_t>) const;
template void Ranks::sum<std::int64_t>(std::span<std::int64_t>) const;
template void Ranks::sum<double>(std::span<double>) const;

std::uint64_t Ranks::exclusive_sum(std::uint64_t v) const {
  if (size_ == 1) return 0;
  std::uint64_t before = 0;
  MPI_Exscan(&v, &before, 1, MPI_UINT64_T, MPI_SUM, comm_);
  return rank_ == 0 ? 0 : before;  // MPI_Exscan leaves rank 0's result undefined
}

std::vector<unsigned char> Ranks::gather_bytes(std::span<const unsigned char> mine,
                                               bool everyone) const {
  if (size_ == 1) return {mine.begin(), mine.end()};
  const int bytes = static_cast<int>(mine.size());
  std::vector<int> counts(size_), at(size_, 0);
  if (everyone)
    MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  else
    MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  int total = 0;
  if (everyone || rank_ == 0)
    for (int q = 0; q < size_; ++q) {
      at[q] = total;
      total += counts[q];
    }
  std::vector<unsigned char> all(static_cast<std::size_t>(total));
  if (everyone)
    MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE,
                   comm_);
  else
    MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE, 0,
                comm_);
  return all;
}

void ensure_mpi() {
  int started = 0;
  MPI_Initialized(&started);
  if (started) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  std::atexit([] {
    int finished = 0;
    MPI_Finalized(&finished);
    if (!finished) MPI_Finalize();
  });
}

void start_mpi(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
}

void finish_mpi() {
  MPI_Finalize();
}

void abort_all_ranks(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return
}

}  // namespace sph::solver
