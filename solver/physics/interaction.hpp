#pragma once
// The one interaction loop: for every owned particle, sums over its neighbours in the cells
// of h within two cells of its own, 5^dim of them (gather form: each particle writes only itself,
// no atomics) the continuity equation, density diffusion, pressure gradient and viscosity of weakly
// compressible SPH with dynamic boundaries, the DualSPHysics formulation:
//   drho_a/dt = sum_b m_b v_ab . grad_a W_ab  +  D_a                                  (continuity)
//   dv_a/dt   = -sum_b m_b (P_a + P_b) / (rho_a rho_b) grad_a W_ab + viscosity + g     (momentum)
// with grad_a W_ab = f(r) r_ab, m_b and P_b from b's material (solver/physics/materials.hpp).
// Boundary particles (dynamic boundary condition, Crespo et al. 2007) obey continuity with the
// fluid around them and keep their positions; boundary-boundary pairs do not interact; a
// boundary particle of an accelerated material (a floating body's) also gets the fluid's force
// per unit mass, gravity excluded. With shifting (Shift) each fluid particle also sums
// grad C and div r for its shift (solver/physics/shifting.hpp) into Derivatives::shift.
//
// Speed: for each particle a first pass over its contiguous neighbour ranges keeps the
// candidates within the support (about a quarter of the 5^dim cells of h in 3D) with their
// separations and r^2, in order (AVX-512 compress, or AVX2 permutes, where the processor has
// them); a second copies the kept neighbours' records (NeighbourRecord, one of 32 bytes per
// particle) into one array per field (with AVX2, eight records at a time and a transpose in
// registers, in place of a gather per field); the physics then runs over those arrays alone,
// without branches (zero for a particle with itself because r_ab = v_ab = 0 and
// rho_b - rho_a = 0), so it vectorises (`omp simd` over contiguous loads; where the processor
// has no masked arithmetic this needs -fno-trapping-math, see solver/CMakeLists.txt).
// Determinism: the ranges and the order inside them are fixed by the (cell, id) sort, the
// compaction keeps that order and the vector reduction order is fixed by the binary, so the
// sums, and the results, are the same for any number of threads (and, with halos, of ranks).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

#include "neighbour/cell_list.hpp"
#include "solver/physics/density_diffusion.hpp"
#include "solver/physics/hot_particles.hpp"
#include "solver/physics/physics_constants.hpp"
#include "solver/state/particle_state.hpp"

namespace sph::solver {

/// Pairs within the support evaluated by the passes so far (for interactions per second).
struct InteractionCount {
  std::uint64_t pairs = 0;
};

/// One thread's candidates within the support of the particle at hand: sorted positions and
/// separations x_a - x_b (float, relative to the grid origin) and r^2, in candidate order,
/// then (stage_records) their records' fields, one array per field of NeighbourRecord.
/// Sized with kSlack spare entries: the vector paths store whole vectors past the count.
struct NeighbourBuffer {
  static constexpr std::size_t kSlack = 16;
  static constexpr int kFields =
      NeighbourRecord::kFields;  ///< one array per field, in the record's order
  std::vector<std::uint32_t> index;
  std::vector<float> dx, dy, dz, r2;
  std::vector<float> field[kFields];
  void reserve(std::size_t candidates) {
    if (index.size() >= candidates + kSlack) return;
    const std::size_t n = 2 * candidates + kSlack;  // grows rarely
    index.resize(n);
    dx.resize(n);
    dy.resize(n);
    dz.resize(n);
    r2.resize(n);
    for (auto& f : field) f.resize(n);
  }
};

/// Copies the records of the buffer's first k candidates into its field arrays, in candidate
/// order. With AVX2, eight records at a time and eight fields at a time: two 16-byte loads per
/// record and group and an 8 x 8 transpose in registers (16 shuffles), in place of a gather per
/// field and neighbour; a record of more than eight floats (a multiple of eight) takes one
/// transpose per group of eight. The last block reads the records of `pad` (any valid row) for
/// the entries past k, which no one reads.
inline void stage_records(const NeighbourRecord* __restrict rec, NeighbourBuffer& buf,
                          std::size_t k, std::uint32_t pad) {
  std::uint32_t* __restrict nb = buf.index.data();
  constexpr int fields = NeighbourBuffer::kFields;
  const float* base = reinterpret_cast<const float*>(rec);
#if defined(__AVX2__)
  static_assert(fields % 8 == 0 && NeighbourBuffer::kSlack >= 8);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(nb + k), _mm256_set1_epi32(static_cast<int>(pad)));
  float* __restrict out[fields];
  for (int c = 0; c < fields; ++c) out[c] = buf.field[c].data();
  for (std::size_t j = 0; j < k; j += 8) {
    // Records q and q + 4 share a register: lanes 0-3 from the one, 4-7 from the other.
    const auto row = [&](int q, int at) {
      return _mm256_insertf128_ps(
          _mm256_castps128_ps256(_mm_load_ps(base + fields * std::size_t{nb[j + q]} + at)),
          _mm_load_ps(base + fields * std::size_t{nb[j + q + 4]} + at), 1);
    };
    for (int at = 0; at < fields; at += 4) {
      const __m256 a0 = row(0, at), a1 = row(1, at), a2 = row(2, at), a3 = row(3, at);
      const __m256 u0 = _mm256_unpacklo_ps(a0, a1), u1 = _mm256_unpackhi_ps(a0, a1);
      const __m256 u2 = _mm256_unpacklo_ps(a2, a3), u3 = _mm256_unpackhi_ps(a2, a3);
      _mm256_storeu_ps(out[at + 0] + j, _mm256_shuffle_ps(u0, u2, _MM_SHUFFLE(1, 0, 1, 0)));
      _mm256_storeu_ps(out[at + 1] + j, _mm256_shuffle_ps(u0, u2, _MM_SHUFFLE(3, 2, 3, 2)));
      _mm256_storeu_ps(out[at + 2] + j, _mm256_shuffle_ps(u1, u3, _MM_SHUFFLE(1, 0, 1, 0)));
      _mm256_storeu_ps(out[at + 3] + j, _mm256_shuffle_ps(u1, u3, _MM_SHUFFLE(3, 2, 3, 2)));
    }
  }
#else
  (void)pad;
  for (std::size_t j = 0; j < k; ++j)
    for (int c = 0; c < fields; ++c) buf.field[c][j] = base[fields * std::size_t{nb[j]} + c];
#endif
}

#if !defined(__AVX512F__) && defined(__AVX2__)
namespace detail {
/// For each 8-bit mask, the lanes set in it in ascending order, one per nibble (lowest first),
/// the rest 0: the permutation that packs those lanes to the front of a vector of eight.
struct CompressTable {
  std::uint32_t lanes[256];
  constexpr CompressTable() : lanes{} {
    for (unsigned m = 0; m < 256; ++m) {
      std::uint32_t packed = 0;
      unsigned out = 0;
      for (unsigned lane = 0; lane < 8; ++lane)
        if (m & (1u << lane)) packed |= lane << (4 * out++);
      lanes[m] = packed;
    }
  }
};
inline constexpr CompressTable kCompress{};
}  // namespace detail
#endif

/// Appends, from entry k of `buf`, the sorted positions in [lo, hi) closer than sqrt(support2)
/// to (xa, ya, za), with their separations; returns the new count. Order is kept, so the sums
/// over the buffer are the same for any thread or rank count. With AVX-512 sixteen candidates
/// at a time (compress), with AVX2 eight (a permute from a table of the 256 masks), else one
/// by one without branches. The vector paths compute r^2 with the same fused operations, so
/// they keep the same candidates with the same values.
template <int Dim>
inline std::size_t compact_within(std::size_t lo, std::size_t hi, float xa, float ya, float za,
                                  const float* __restrict x, const float* __restrict y,
                                  const float* __restrict z, float support2, NeighbourBuffer& buf,
                                  std::size_t k) {
  std::uint32_t* __restrict out_i = buf.index.data();
  float* __restrict out_x = buf.dx.data();
  float* __restrict out_y = buf.dy.data();
  float* __restrict out_z = buf.dz.data();
  float* __restrict out_r2 = buf.r2.data();
  std::size_t b = lo;
#if defined(__AVX512F__)
  const __m512 vxa = _mm512_set1_ps(xa), vya = _mm512_set1_ps(ya), vza = _mm512_set1_ps(za);
  const __m512 vsup = _mm512_set1_ps(support2);
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (; b < hi; b += 16) {
    // The last vector of the range is loaded under a mask (the lanes past hi read nothing).
    const __mmask16 live = hi - b >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << (hi - b)) - 1);
    const __m512 ddx = _mm512_sub_ps(vxa, _mm512_maskz_loadu_ps(live, x + b));
    const __m512 ddz = _mm512_sub_ps(vza, _mm512_maskz_loadu_ps(live, z + b));
    __m512 ddy = _mm512_setzero_ps();
    if constexpr (Dim == 3) ddy = _mm512_sub_ps(vya, _mm512_maskz_loadu_ps(live, y + b));
    const __m512 rr = _mm512_fmadd_ps(ddz, ddz, _mm512_fmadd_ps(ddy, ddy, _mm512_mul_ps(ddx, ddx)));
    const __mmask16 in = _mm512_mask_cmp_ps_mask(live, rr, vsup, _CMP_LT_OQ);
    if (in == 0) continue;
    const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(b)), lane);
    _mm512_storeu_si512(out_i + k, _mm512_maskz_compress_epi32(in, idx));
    _mm512_storeu_ps(out_x + k, _mm512_maskz_compress_ps(in, ddx));
    if constexpr (Dim == 3) _mm512_storeu_ps(out_y + k, _mm512_maskz_compress_ps(in, ddy));
    _mm512_storeu_ps(out_z + k, _mm512_maskz_compress_ps(in, ddz));
    _mm512_storeu_ps(out_r2 + k, _mm512_maskz_compress_ps(in, rr));
    k += static_cast<std::size_t>(__builtin_popcount(in));
  }
#elif defined(__AVX2__)
  const __m256 vxa = _mm256_set1_ps(xa), vya = _mm256_set1_ps(ya), vza = _mm256_set1_ps(za);
  const __m256 vsup = _mm256_set1_ps(support2);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i nibble = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  const __m256i seven = _mm256_set1_epi32(7);
  for (; b < hi; b += 8) {
    // The last vector of the range is loaded under a mask (the lanes past hi read nothing).
    const bool full = hi - b >= 8;
    const int left = full ? 8 : static_cast<int>(hi - b);
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(left), lane);
    const __m256 px = full ? _mm256_loadu_ps(x + b) : _mm256_maskload_ps(x + b, live);
    const __m256 pz = full ? _mm256_loadu_ps(z + b) : _mm256_maskload_ps(z + b, live);
    const __m256 ddx = _mm256_sub_ps(vxa, px);
    const __m256 ddz = _mm256_sub_ps(vza, pz);
    __m256 ddy = _mm256_setzero_ps();
    if constexpr (Dim == 3)
      ddy = _mm256_sub_ps(vya, full ? _mm256_loadu_ps(y + b) : _mm256_maskload_ps(y + b, live));
    const __m256 rr = _mm256_fmadd_ps(ddz, ddz, _mm256_fmadd_ps(ddy, ddy, _mm256_mul_ps(ddx, ddx)));
    const __m256 in = _mm256_and_ps(_mm256_cmp_ps(rr, vsup, _CMP_LT_OQ), _mm256_castsi256_ps(live));
    const unsigned mask = static_cast<unsigned>(_mm256_movemask_ps(in));
    if (mask == 0) continue;
    const __m256i packed = _mm256_set1_epi32(static_cast<int>(detail::kCompress.lanes[mask]));
    const __m256i perm = _mm256_and_si256(_mm256_srlv_epi32(packed, nibble), seven);
    const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(b)), lane);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out_i + k),
                        _mm256_permutevar8x32_epi32(idx, perm));
    _mm256_storeu_ps(out_x + k, _mm256_permutevar8x32_ps(ddx, perm));
    if constexpr (Dim == 3) _mm256_storeu_ps(out_y + k, _mm256_permutevar8x32_ps(ddy, perm));
    _mm256_storeu_ps(out_z + k, _mm256_permutevar8x32_ps(ddz, perm));
    _mm256_storeu_ps(out_r2 + k, _mm256_permutevar8x32_ps(rr, perm));
    k += static_cast<std::size_t>(__builtin_popcount(mask));
  }
#else
  for (; b < hi; ++b) {
    const float ddx = xa - x[b], ddz = za - z[b];
    const float ddy = Dim == 3 ? ya - y[b] : 0.0f;
    const float rr = ddx * ddx + ddy * ddy + ddz * ddz;
    out_i[k] = static_cast<std::uint32_t>(b);
    out_x[k] = ddx;
    if constexpr (Dim == 3) out_y[k] = ddy;
    out_z[k] = ddz;
    out_r2[k] = rr;
    k += rr < support2 ? 1 : 0;
  }
#endif
  return k;
}

namespace detail {
/// SPS viscosity's stresses for a particle's pairs: its own tau / rho and the loaded rows'.
struct SpsStress {
  float self[6];
  const float* rows[6];
};

/// One pair's force per unit mass on particle a (pressure, viscosity and, with SPS, the
/// stress), added to (ax, ay, az): the terms a fluid row and an accelerated body's row both
/// sum, so that the two are one formula. `press_ab` is P_a + P_b, `inv_rho_ab` 1 / (rho_a rho_b),
/// `b` the neighbour's sorted position (SPS only).
template <class Viscosity>
[[gnu::always_inline]] inline void add_pair_force(const Viscosity& viscosity, const SpsStress& sps,
                                                  std::uint32_t b, float m, float f, float dx,
                                                  float dy, float dz, float dvx, float dvy,
                                                  float dvz, float dot, float r2, float inv_r2_eta2,
                                                  float press_ab, float inv_rho_ab, float rho_a,
                                                  float rho_b, float bound_b, float& ax, float& ay,
                                                  float& az) {
  const float prs = -m * press_ab * inv_rho_ab * f;
  const float g = prs + viscosity.grad_term(m, f, dot, inv_r2_eta2, rho_a, rho_b, bound_b);
  const float v = viscosity.vel_term(m, f, r2, inv_r2_eta2, rho_a, rho_b, bound_b);
  ax += g * dx + v * dvx;
  ay += g * dy + v * dvy;
  az += g * dz + v * dvz;
  if constexpr (Viscosity::kSps) {
    const float frx = f * dx, fry = f * dy, frz = f * dz;
    const float* const* t = sps.rows;
    const float sxx = sps.self[0] + t[0][b], sxy = sps.self[1] + t[1][b];
    const float sxz = sps.self[2] + t[2][b], syy = sps.self[3] + t[3][b];
    const float syz = sps.self[4] + t[4][b], szz = sps.self[5] + t[5][b];
    ax += m * (sxx * frx + sxy * fry + sxz * frz);
    ay += m * (sxy * frx + syy * fry + syz * frz);
    az += m * (sxz * frx + syz * fry + szz * frz);
  }
}

/// The fluid's force per unit mass on a particle of an accelerated non-fluid material (a
/// floating body's), gravity excluded, into ace: the sums over the k neighbours staged in
/// `buf`, from the terms the fluid particles see for the same pair (a fluid-boundary pair:
/// ViscoBoundFactor), so that m_a a_a from b is minus m_b a_b from a. Out of line, so that the
/// loop of a scene without such particles holds only a call it never makes.
template <int Dim, class Kernel, class Viscosity>
[[gnu::noinline]] void body_acceleration(const Kernel& kernel, const Viscosity& viscosity,
                                         float eta2, const NeighbourBuffer& buf, std::size_t k,
                                         const NeighbourRecord& self, const SpsStress& sps,
                                         float* ace) {
  using F = NeighbourRecord;
  const float* __restrict bdx = buf.dx.data();
  const float* __restrict bdy = buf.dy.data();
  const float* __restrict bdz = buf.dz.data();
  const float* __restrict br2 = buf.r2.data();
  const float* __restrict vx = buf.field[F::kVx].data();
  const float* __restrict vy = buf.field[F::kVy].data();
  const float* __restrict vz = buf.field[F::kVz].data();
  const float* __restrict rho = buf.field[F::kRho].data();
  const float* __restrict press = buf.field[F::kPress].data();
  const float* __restrict inv_rho = buf.field[F::kInvRho].data();
  const float* __restrict mass = buf.field[F::kMass].data();
  const std::uint32_t* __restrict nb = buf.index.data();
  const float vxa = self.vx, vya = self.vy, vza = self.vz;
  const float rho_a = self.rho, press_a = self.press, inv_rho_a = self.inv_rho;
  float bx = 0, by = 0, bz = 0;
#pragma omp simd reduction(+ : bx, by, bz)
  for (std::size_t j = 0; j < k; ++j) {
    const float dx = bdx[j], dz = bdz[j];
    const float dy = Dim == 3 ? bdy[j] : 0.0f;
    const float r2 = br2[j];
    const float ms = mass[j], m = std::fabs(ms);
    const float f = kernel.grad_factor(std::sqrt(r2)) * (ms < 0.0f ? 0.0f : 1.0f);
    const float dvx = vxa - vx[j], dvz = vza - vz[j];
    const float dvy = Dim == 3 ? vya - vy[j] : 0.0f;
    const float dot = dvx * dx + dvy * dy + dvz * dz;
    const float inv_r2_eta2 = 1.0f / (r2 + eta2);
    add_pair_force(viscosity, sps, nb[j], m, f, dx, dy, dz, dvx, dvy, dvz, dot, r2, inv_r2_eta2,
                   press_a + press[j], inv_rho_a * inv_rho[j], rho_a, rho[j], 1.0f, bx, by, bz);
  }
  ace[0] = bx;
  ace[1] = Dim == 3 ? by : 0.0f;
  ace[2] = bz;
}
}  // namespace detail

/// Computes the derivatives of the targets of `rows` into their state rows of `out` (which
/// must hold them) and raises out.max_ace / out.max_visc.
template <int Dim, class Kernel, class Viscosity, class Diffusion, bool Shift = false>
void interact(const HotParticles& hp, const CellList& cells, const PassRows& rows,
              const Kernel& kernel, const PhysicsConstants& c, Derivatives& out,
              InteractionCount* count = nullptr) {
  const Viscosity viscosity(c);
  const Diffusion diffusion(c);
  const std::uint32_t* __restrict targets = rows.targets.empty() ? nullptr : rows.targets.data();
  const std::uint32_t* __restrict row_of =
      rows.row_of_sorted.empty() ? nullptr : rows.row_of_sorted.data();
  const std::int64_t n = static_cast<std::int64_t>(targets ? rows.targets.size() : cells.size());
  const float support2 = kernel.support() * kernel.support();
  const float eta2 = c.eta2;
  const float* __restrict x = hp.x.data();
  const float* __restrict y = hp.y.data();
  const float* __restrict z = hp.z.data();
  const NeighbourRecord* __restrict rec = hp.rec.data();
  // A neighbour's mass is its material's, negative for a non-fluid particle: the mass and the
  // boundary flag from one field (|m| and the sign, exact).
  // Non-fluid particles of an accelerated material (a floating body's): flags by sorted
  // position, or none.
  const std::uint8_t* __restrict accelerated =
      hp.accelerated.empty() ? nullptr : hp.accelerated.data();
  // SPS viscosity: tau / rho of the neighbours (zero for boundary particles).
  const float* __restrict t0 = Viscosity::kSps ? hp.tau[0].data() : nullptr;
  const float* __restrict t1 = Viscosity::kSps ? hp.tau[1].data() : nullptr;
  const float* __restrict t2 = Viscosity::kSps ? hp.tau[2].data() : nullptr;
  const float* __restrict t3 = Viscosity::kSps ? hp.tau[3].data() : nullptr;
  const float* __restrict t4 = Viscosity::kSps ? hp.tau[4].data() : nullptr;
  const float* __restrict t5 = Viscosity::kSps ? hp.tau[5].data() : nullptr;
  // Shifting: the sums' destination.
  float* const shift_out = Shift ? out.shift.data() : nullptr;
  const auto cell_of = cells.cell_of_sorted();
  std::uint32_t* const cost = out.track_cost ? out.candidates.data() : nullptr;
  float max_ace = 0, max_visc = -std::numeric_limits<float>::max();
  std::uint64_t pairs = 0;

#pragma omp parallel
  {
    NeighbourBuffer buf;  // this thread's
#pragma omp for schedule(dynamic, 256) reduction(max : max_ace, max_visc) reduction(+ : pairs)
    for (std::int64_t ai = 0; ai < n; ++ai) {
      const std::size_t a = targets ? targets[ai] : static_cast<std::size_t>(ai);
      const std::size_t row = row_of ? row_of[a] : a;
      const NeighbourRecord self = rec[a];
      const bool a_bound = self.mass < 0.0f;
      const float xa = x[a], ya = y[a], za = z[a];
      const float vxa = self.vx, vya = self.vy, vza = self.vz;
      const float rho_a = self.rho, press_a = self.press, inv_rho_a = self.inv_rho;
      float ax = 0, ay = 0, az = 0, drho = 0;
      // SPS: the particle's own tau / rho, and its velocity gradient sums (see
      // LaminarSpsViscosity).
      float ta0 = 0, ta1 = 0, ta2 = 0, ta3 = 0, ta4 = 0, ta5 = 0;
      float g0 = 0, g1 = 0, g2 = 0, g3 = 0, g4 = 0, g5 = 0;
      if constexpr (Viscosity::kSps) {
        ta0 = t0[a], ta1 = t1[a], ta2 = t2[a], ta3 = t3[a], ta4 = t4[a], ta5 = t5[a];
      }
      const detail::SpsStress sps{{ta0, ta1, ta2, ta3, ta4, ta5}, {t0, t1, t2, t3, t4, t5}};
      float visc = -std::numeric_limits<float>::max();
      // The neighbour ranges (one per row of cells: at most 25 with cells of h), then the
      // candidates within the support, compacted in their order (about a quarter of them in
      // 3D), with their separations; the sums run over those alone.
      std::uint32_t range_lo[25], range_hi[25];
      int ranges = 0;
      std::uint32_t visited = 0;
      cells.for_each_neighbour_range(cell_of[a], [&](auto first, auto last) {
        range_lo[ranges] = static_cast<std::uint32_t>(first);
        range_hi[ranges] = static_cast<std::uint32_t>(last);
        visited += range_hi[ranges] - range_lo[ranges];
        ++ranges;
      });
      buf.reserve(visited);
      std::size_t k = 0;
      for (int q = 0; q < ranges; ++q)
        k = compact_within<Dim>(range_lo[q], range_hi[q], xa, ya, za, x, y, z, support2, buf, k);
      // The work of this row: each kept neighbour costs the body's ~75 operations and its
      // staging, each candidate the first pass's ~8 (in kept-neighbour units, an eighth).
      if (cost) cost[row] = static_cast<std::uint32_t>(k + visited / 8);
      stage_records(rec, buf, k, static_cast<std::uint32_t>(a));
      const std::uint32_t* __restrict nb = buf.index.data();
      const float* __restrict bdx = buf.dx.data();
      const float* __restrict bdy = buf.dy.data();
      const float* __restrict bdz = buf.dz.data();
      const float* __restrict br2 = buf.r2.data();
      using F = NeighbourRecord;  // the neighbours' fields, by j
      const float* __restrict vx = buf.field[F::kVx].data();
      const float* __restrict vy = buf.field[F::kVy].data();
      const float* __restrict vz = buf.field[F::kVz].data();
      const float* __restrict rho = buf.field[F::kRho].data();
      const float* __restrict press = buf.field[F::kPress].data();
      const float* __restrict inv_rho = buf.field[F::kInvRho].data();
      const float* __restrict mass = buf.field[F::kMass].data();
      const float* __restrict shift_block = buf.field[F::kShiftBlock].data();
      pairs += k > 0 ? k - 1 : 0;  // less the particle itself
      if (a_bound) {
        // A boundary particle: continuity (and full density diffusion) with fluid neighbours.
#pragma omp simd reduction(+ : drho)
        for (std::size_t j = 0; j < k; ++j) {
          const float dx = bdx[j], dz = bdz[j];
          const float dy = Dim == 3 ? bdy[j] : 0.0f;
          const float r2 = br2[j];
          // Boundary neighbours drop out (f = 0).
          const float ms = mass[j], m = std::fabs(ms);
          const float f = kernel.grad_factor(std::sqrt(r2)) * (ms < 0.0f ? 0.0f : 1.0f);
          const float dot =
              (vxa - vx[j]) * dx + (Dim == 3 ? (vya - vy[j]) * dy : 0.0f) + (vza - vz[j]) * dz;
          float d = m * f * dot;
          if constexpr (Diffusion::kActive && Diffusion::kFull) {
            d += diffusion.term(rho[j] - rho_a, dz, f * r2, 1.0f / (r2 + eta2), m * inv_rho[j],
                                1.0f);
          }
          drho += d;
        }
        out.drho[row] = drho;
        float* ace = out.ace.data() + 3 * row;
        ace[0] = ace[1] = ace[2] = 0;
        if (!accelerated || !accelerated[a]) continue;
        // A particle of an accelerated non-fluid material (a floating body's), out of line.
        detail::body_acceleration<Dim, Kernel, Viscosity>(kernel, viscosity, eta2, buf, k, self,
                                                          sps, ace);
        continue;
      }
      float sgx = 0, sgy = 0, sgz = 0, sdiv = 0, sblock = 0;  // shifting
#pragma omp simd reduction(+ : ax, ay, az, drho, g0, g1, g2, g3, g4, g5, sgx, sgy, sgz, sdiv) reduction(max : visc, sblock)
      for (std::size_t j = 0; j < k; ++j) {
        const float dx = bdx[j], dz = bdz[j];
        const float dy = Dim == 3 ? bdy[j] : 0.0f;
        const float r2 = br2[j];
        const float f = kernel.grad_factor(std::sqrt(r2));
        const float dvx = vxa - vx[j], dvz = vza - vz[j];
        const float dvy = Dim == 3 ? vya - vy[j] : 0.0f;
        const float dot = dvx * dx + dvy * dy + dvz * dz;
        const float ms = mass[j];
        const float bound_b = ms < 0.0f ? 1.0f : 0.0f;
        const float m = std::fabs(ms), rho_b = rho[j], inv_rho_b = inv_rho[j];
        const float r2_eta2 = r2 + eta2;
        const float inv_r2_eta2 = 1.0f / r2_eta2;
        float d = m * f * dot;
        if constexpr (Diffusion::kActive) {
          const float pair = Diffusion::kFull ? 1.0f : 1.0f - bound_b;
          d += diffusion.term(rho_b - rho_a, dz, f * r2, inv_r2_eta2, m * inv_rho_b, pair);
        }
        drho += d;
        detail::add_pair_force(viscosity, sps, nb[j], m, f, dx, dy, dz, dvx, dvy, dvz, dot, r2,
                               inv_r2_eta2, press_a + press[j], inv_rho_a * inv_rho_b, rho_a, rho_b,
                               bound_b, ax, ay, az);
        if constexpr (Viscosity::kSps) {
          const float frx = f * dx, fry = f * dy, frz = f * dz;
          const float vol = -m * inv_rho_b;
          const float ux = dvx * vol, uy = dvy * vol, uz = dvz * vol;
          g0 += ux * frx;
          g1 += ux * fry + uy * frx;
          g2 += ux * frz + uz * frx;
          g3 += uy * fry;
          g4 += uy * frz + uz * fry;
          g5 += uz * frz;
        }
        if constexpr (Shift) {
          // grad C and div r (Lind et al. 2012): volume m_b / rho_b times grad_a W_ab = f r_ab.
          const float vf = m * inv_rho_b * f;
          sgx += vf * dx;
          sgy += vf * dy;
          sgz += vf * dz;
          sdiv -= vf * r2;
          sblock = std::max(sblock, shift_block[j]);
        }
        visc = std::max(visc, dot * inv_r2_eta2);
      }
      out.drho[row] = drho;
      float* ace = out.ace.data() + 3 * row;
      ace[0] = ax + c.gravity[0];
      ace[1] = Dim == 3 ? ay + c.gravity[1] : 0.0f;
      ace[2] = az + c.gravity[2];
      max_ace = std::max(max_ace, std::sqrt(ace[0] * ace[0] + ace[1] * ace[1] + ace[2] * ace[2]));
      max_visc = std::max(max_visc, visc);
      if constexpr (Shift) {
        float* sh = shift_out + 4 * row;
        sh[0] = sgx;
        sh[1] = Dim == 3 ? sgy : 0.0f;
        sh[2] = sgz;
        sh[3] = sblock != 0.0f ? Derivatives::kShiftBlocked : sdiv;
      }
      if constexpr (Viscosity::kSps) {
        const float grad[6] = {g0, g1, g2, g3, g4, g5};
        viscosity.stress(grad, rho_a, out.tau.data() + 6 * row);  // boundary rows keep tau 0
      }
    }
  }
  out.max_ace = std::max(out.max_ace, max_ace);
  out.max_visc = std::max(out.max_visc, max_visc);
  if (count) count->pairs += pairs;
}

}  // namespace sph::solver
