#include "solver/state/particle_state.hpp"

#include <algorithm>
#include <numeric>

namespace sph::solver {
namespace {

template <class T, int Width>
void permute_array(std::vector<T>& v, std::span<const std::uint32_t> order) {
  if (v.empty()) return;
  std::vector<T> out(order.size() * Width);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int c = 0; c < Width; ++c) out[Width * k + c] = v[Width * order[k] + c];
  }
  v.swap(out);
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

void ParticleState::permute(std::span<const std::uint32_t> order) {
  permute_array<double, 3>(pos, order);
  permute_array<float, 3>(vel, order);
  permute_array<float, 1>(rho, order);
  permute_array<std::uint8_t, 1>(type, order);
  permute_array<std::uint64_t, 1>(id, order);
  permute_array<std::uint16_t, 1>(mk, order);
  permute_array<double, 3>(pos_prev, order);
  permute_array<float, 3>(vel_prev, order);
  permute_array<float, 1>(rho_prev, order);
  permute_array<float, 6>(tau, order);
}

void ParticleState::compact(std::span<const std::uint8_t> keep) {
  const std::uint64_t kept_owned =
      static_cast<std::uint64_t>(std::count(keep.begin(), keep.begin() + static_cast<long>(owned), 1));
  compact_array<double, 3>(pos, keep);
  compact_array<float, 3>(vel, keep);
  compact_array<float, 1>(rho, keep);
  compact_array<std::uint8_t, 1>(type, keep);
  compact_array<std::uint64_t, 1>(id, keep);
  compact_array<std::uint16_t, 1>(mk, keep);
  compact_array<double, 3>(pos_prev, keep);
  compact_array<float, 3>(vel_prev, keep);
  compact_array<float, 1>(rho_prev, keep);
  compact_array<float, 6>(tau, keep);
  owned = kept_owned;
}

void ParticleState::drop_halo() {
  pos.resize(3 * owned);
  vel.resize(3 * owned);
  rho.resize(owned);
  type.resize(owned);
  id.resize(owned);
  mk.resize(owned);
  if (has_tau) tau.resize(6 * owned);
}

std::uint64_t ParticleState::bytes() const {
  return pos.capacity() * 8 + vel.capacity() * 4 + rho.capacity() * 4 + type.capacity() +
         id.capacity() * 8 + mk.capacity() * 2 + pos_prev.capacity() * 8 +
         vel_prev.capacity() * 4 + rho_prev.capacity() * 4 + tau.capacity() * 4;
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
  return a;
}

ParticleArrays arrays_in_id_order(const ParticleState& s) {
  std::vector<std::uint32_t> order(s.owned);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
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
