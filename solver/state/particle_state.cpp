#include "solver/state/particle_state.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace sph::solver {
namespace {

/// Gathers into the arena and copies back: the array keeps its memory (a new vector per
/// array and step would leave the allocator's slack behind, and the copy back streams).
template <class T, int Width>
void permute_array(std::vector<T>& v, std::span<const std::uint32_t> order, ScratchArena& scratch) {
  if (v.empty()) return;
  const std::size_t n = order.size() * Width;
  const ScratchArena::Scope scope(scratch);
  T* const out = scratch.take<T>(n).data();
  const T* const in = v.data();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int c = 0; c < Width; ++c) out[Width * k + c] = in[Width * order[k] + c];
  }
  v.resize(n);
  T* const dst = v.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) dst[i] = out[i];
}

template <class T, int Width>
void compact_array(std::vector<T>& v, std::span<const std::uint8_t> keep) {
  if (v.empty()) return;
  std::size_t w = 0;
  for (std::size_t k = 0; k < keep.size(); ++k) {
    if (!keep[k]) continue;
    for (int c = 0; c < Width; ++c) v[Width * w + c] = v[Width * k + c];
    ++w;
  }
  v.resize(Width * w);
}

}  // namespace

void ParticleState::permute(std::span<const std::uint32_t> order, ScratchArena& scratch) {
  for_each_field(*this, [&](auto def, auto& v) {
    permute_array<typename decltype(def)::type, def.width>(v, order, scratch);
  });
}

void ParticleState::permute(std::span<const std::uint32_t> order) {
  ScratchArena scratch;
  permute(order, scratch);
}

void ParticleState::compact(std::span<const std::uint8_t> keep) {
  const std::uint64_t kept_owned = static_cast<std::uint64_t>(
      std::count(keep.begin(), keep.begin() + static_cast<long>(owned), 1));
  for_each_field(*this, [&](auto def, auto& v) {
    compact_array<typename decltype(def)::type, def.width>(v, keep);
  });
  owned = kept_owned;
}

void ParticleState::put_in_id_order(std::uint64_t id_end, ScratchArena& scratch) {
  drop_halo();
  if (std::is_sorted(id.begin(), id.end())) return;
  const ScratchArena::Scope scope(scratch);
  const std::span<std::uint32_t> order = scratch.take<std::uint32_t>(owned);
  {
    // The row of each id (a scatter over the id range: linear, where a sort is n log n).
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    const ScratchArena::Scope inner(scratch);
    const std::span<std::uint32_t> row_of_id = scratch.take<std::uint32_t>(id_end);
    std::fill(row_of_id.begin(), row_of_id.end(), kNone);
    for (std::uint64_t r = 0; r < owned; ++r) {
      if (id[r] >= id_end)
        throw Error("particle id " + std::to_string(id[r]) + " (row " + std::to_string(r) +
                    ") is not below the run's id bound " + std::to_string(id_end));
      if (row_of_id[id[r]] != kNone)
        throw Error("particle id " + std::to_string(id[r]) + " is held twice (rows " +
                    std::to_string(row_of_id[id[r]]) + " and " + std::to_string(r) + ")");
      row_of_id[id[r]] = static_cast<std::uint32_t>(r);
    }
    std::size_t k = 0;
    for (const std::uint32_t r : row_of_id)
      if (r != kNone) order[k++] = r;
  }
  permute(order, scratch);
}

void ParticleState::put_in_id_order(std::uint64_t id_end) {
  ScratchArena scratch;
  put_in_id_order(id_end, scratch);
}

void ParticleState::drop_halo() {
  // Only arrays with halo rows are longer than the owned rows; the others are left alone.
  for_each_field(*this, [&](auto def, auto& v) {
    if (v.size() > def.width * owned) v.resize(def.width * owned);
  });
}

std::uint64_t ParticleState::bytes() const {
  std::uint64_t sum = 0;
  for_each_field(*this, [&](auto def, const auto& v) {
    sum += v.capacity() * sizeof(typename decltype(def)::type);
  });
  return sum;
}

ParticleState state_from_arrays(ParticleArrays&& a) {
  ParticleState s;
  s.owned = a.size();
  s.pos = std::move(a.pos);
  s.vel = std::move(a.vel);
  s.rho = std::move(a.rho);
  s.type = std::move(a.type);
  s.id = std::move(a.id);
  s.mk = std::move(a.mk);
  s.normal = std::move(a.normal);
  s.set_has(Field::normal, !s.normal.empty());
  return s;
}

ParticleArrays take_arrays(ParticleState&& s) {
  ParticleArrays a;
  a.pos = std::move(s.pos);
  a.vel = std::move(s.vel);
  a.rho = std::move(s.rho);
  a.type = std::move(s.type);
  a.id = std::move(s.id);
  a.mk = std::move(s.mk);
  if (s.has(Field::normal)) a.normal = std::move(s.normal);
  return a;
}

LentArrays::LentArrays(ParticleState& s) : s_(s) {
  if (s.size() != s.owned)
    throw Error("LentArrays: the state holds " + std::to_string(s.size() - s.owned) +
                " halo rows (drop_halo() first)");
  rows_.pos = std::move(s.pos);
  rows_.vel = std::move(s.vel);
  rows_.rho = std::move(s.rho);
  rows_.type = std::move(s.type);
  rows_.id = std::move(s.id);
  rows_.mk = std::move(s.mk);
}

LentArrays::~LentArrays() {
  s_.pos = std::move(rows_.pos);
  s_.vel = std::move(rows_.vel);
  s_.rho = std::move(rows_.rho);
  s_.type = std::move(rows_.type);
  s_.id = std::move(rows_.id);
  s_.mk = std::move(rows_.mk);
}

ParticleArrays arrays_in_id_order(const ParticleState& s) {
  std::vector<std::uint32_t> order(s.owned);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
  ParticleArrays out;
  out.resize(s.owned);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t r = order[k];
    out.id[k] = s.id[r];
    out.type[k] = s.type[r];
    out.mk[k] = s.mk[r];
    for (int c = 0; c < 3; ++c) {
      out.pos[3 * k + c] = s.pos[3 * r + c];
      out.vel[3 * k + c] = s.vel[3 * r + c];
    }
    out.rho[k] = s.rho[r];
  }
  return out;
}

}  // namespace sph::solver
