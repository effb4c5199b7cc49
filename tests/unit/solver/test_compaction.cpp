// The pair loop's first pass (compact_within): the candidates it keeps, their order and their
// separations, against a plain filter, for ranges of every length around the vector widths
// (8 with AVX2, 16 with AVX-512) and starting anywhere, so every tail mask is taken. Whichever
// path the build compiled (AVX-512, AVX2 or scalar), the result must be the filter's. Then the
// copy of the kept neighbours' records into per-field arrays (stage_records).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "solver/physics/interaction.hpp"

namespace sph::solver {
namespace {

constexpr float kSupport = 0.04f;

struct Cloud {
  std::vector<float> x, y, z;
};

/// n points in a cube of side 3 supports around the origin, none within 1e-4 of the support
/// radius of the origin in `dim` dimensions (2: y not counted), so that the rounding of r^2
/// (fused or not) cannot decide whether a point is kept; and a few exactly at the origin
/// (r = 0: the particle itself).
Cloud cloud(std::size_t n, std::uint32_t seed, int dim = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.5f * kSupport, 1.5f * kSupport);
  Cloud c;
  while (c.x.size() < n) {
    float px = u(rng), py = u(rng), pz = u(rng);
    if (c.x.size() % 29 == 3) px = py = pz = 0.0f;
    const double ry = dim == 3 ? double(py) : 0.0;
    const double r = std::sqrt(double(px) * px + ry * ry + double(pz) * pz);
    if (std::abs(r - kSupport) < 1e-4 * kSupport) continue;
    c.x.push_back(px);
    c.y.push_back(py);
    c.z.push_back(pz);
  }
  return c;
}

/// 8 x 256 points, the j-th within the support of the origin if bit j % 8 of j / 8 is set, so
/// that a range starting at a multiple of 8 meets every one of the 256 masks of eight lanes
/// (and of sixteen, the pairs of them, in order). Inside: r up to 0.9 supports, outside: from
/// 1.1 to 1.5, random directions.
Cloud every_mask(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dir(-1.0f, 1.0f), in(0.0f, 0.9f), out(1.1f, 1.5f);
  Cloud c;
  for (unsigned j = 0; j < 8 * 256; ++j) {
    float px, py, pz, norm;
    do {
      px = dir(rng), py = dir(rng), pz = dir(rng);
      norm = std::sqrt(px * px + py * py + pz * pz);
    } while (norm < 0.1f || norm > 1.0f);
    const bool inside = ((j / 8) >> (j % 8)) & 1u;
    const float r = kSupport * (inside ? in(rng) : out(rng)) / norm;
    c.x.push_back(px * r);
    c.y.push_back(py * r);
    c.z.push_back(pz * r);
  }
  return c;
}

/// Runs compact_within over [lo, hi) appended after `start` entries already in the buffer,
/// and checks it against the filter.
template <int Dim>
void check_range(const Cloud& c, std::size_t lo, std::size_t hi, std::size_t start, float xa,
                 float ya, float za) {
  NeighbourBuffer buf;
  buf.reserve(start + (hi - lo));
  for (std::size_t k = 0; k < start; ++k)
    buf.index[k] = 0xFFFFFFFFu - static_cast<std::uint32_t>(k);
  const float support2 = kSupport * kSupport;
  const std::size_t k = compact_within<Dim>(lo, hi, xa, ya, za, c.x.data(), c.y.data(), c.z.data(),
                                            support2, buf, start);
  // The entries before `start` are left as they were.
  for (std::size_t j = 0; j < start; ++j)
    ASSERT_EQ(buf.index[j], 0xFFFFFFFFu - static_cast<std::uint32_t>(j));
  std::size_t j = start;
  for (std::size_t b = lo; b < hi; ++b) {
    const double dx = double(xa) - c.x[b], dy = Dim == 3 ? double(ya) - c.y[b] : 0.0,
                 dz = double(za) - c.z[b];
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= double(support2)) continue;
    ASSERT_LT(j, k) << "candidate " << b << " of [" << lo << ", " << hi << ") was dropped";
    ASSERT_EQ(buf.index[j], b) << "entry " << j << " of [" << lo << ", " << hi << ")";
    // A difference of two floats, exactly as the body would compute it.
    EXPECT_EQ(buf.dx[j], xa - c.x[b]);
    if constexpr (Dim == 3) {
      EXPECT_EQ(buf.dy[j], ya - c.y[b]);
    }
    EXPECT_EQ(buf.dz[j], za - c.z[b]);
    // r^2 of the float separations, with or without fused multiply-adds: within 3 roundings.
    const double sx = buf.dx[j], sy = Dim == 3 ? double(buf.dy[j]) : 0.0, sz = buf.dz[j];
    const double exact = sx * sx + sy * sy + sz * sz;
    EXPECT_NEAR(buf.r2[j], exact, 3 * 6e-8 * exact + 1e-30) << "entry " << j;
    ++j;
  }
  EXPECT_EQ(k, j) << "[" << lo << ", " << hi << ") kept a candidate outside the support";
}

TEST(Compaction, KeepsTheCandidatesWithinTheSupportInOrderFor3D) {
  const Cloud c = cloud(200, 7);
  for (std::size_t lo = 0; lo < 20; ++lo)
    for (std::size_t len = 0; len <= 40; ++len)
      for (std::size_t start : {std::size_t(0), std::size_t(5)})
        check_range<3>(c, lo, lo + len, start, 0.0f, 0.0f, 0.0f);
  // Away from the cloud's centre, fewer kept: other masks.
  check_range<3>(c, 0, 200, 3, 0.03f, -0.02f, 0.01f);
  check_range<3>(c, 37, 200, 0, -0.05f, 0.05f, 0.0f);
}

TEST(Compaction, EveryMaskOfEightAndSixteenLanes) {
  const Cloud c = every_mask(3);
  // Aligned: each vector of eight is one mask, 0 to 255 in turn; then shifted by 1 to 7, and
  // split into ranges of 24 and 40, to meet them in other positions and in the tails.
  for (std::size_t shift = 0; shift < 8; ++shift)
    check_range<3>(c, shift, c.x.size(), 1, 0.0f, 0.0f, 0.0f);
  for (std::size_t lo = 0; lo + 40 <= c.x.size(); lo += 40) {
    check_range<3>(c, lo, lo + 24, 0, 0.0f, 0.0f, 0.0f);
    check_range<3>(c, lo + 24, lo + 40, 0, 0.0f, 0.0f, 0.0f);
  }
}

TEST(Compaction, KeepsTheCandidatesWithinTheSupportInOrderFor2D) {
  // In 2D the y coordinates are not read: give them values that would exclude every point.
  Cloud c = cloud(150, 11, 2);
  for (float& v : c.y) v = 10.0f;
  for (std::size_t lo = 0; lo < 18; ++lo)
    for (std::size_t len = 0; len <= 35; ++len)
      check_range<2>(c, lo, lo + len, 2, 0.0f, 0.0f, 0.0f);
}

TEST(Compaction, RangesEndingAtTheArraysEnd) {
  // The last vector of a range is loaded under a mask: ranges ending exactly at the arrays'
  // end, of every length up to two vectors and a bit, against arrays with no capacity past
  // them. Here the values are checked; a read past the end is what the sanitize preset's
  // AddressSanitizer reports.
  for (std::size_t n = 1; n <= 36; ++n) {
    Cloud c = cloud(n, 100 + static_cast<std::uint32_t>(n));
    for (auto* v : {&c.x, &c.y, &c.z}) v->shrink_to_fit();
    for (std::size_t lo = 0; lo < n; ++lo) check_range<3>(c, lo, n, 0, 0.0f, 0.0f, 0.0f);
  }
}

// The second step (stage_records): each kept neighbour's record, field by field, in candidate
// order, for every count around the transpose's block of eight, with indices in any order and
// repeated, and records at the ends of their array. Exact: it only moves floats.
TEST(Compaction, StagesTheRecordsOfTheKeptNeighboursInOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  std::vector<NeighbourRecord> rec(53);
  for (auto& r : rec)
    r = NeighbourRecord{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
  NeighbourBuffer buf;
  for (std::size_t k = 0; k <= 41; ++k) {
    buf.reserve(k);
    std::uniform_int_distribution<std::uint32_t> row(0, static_cast<std::uint32_t>(rec.size() - 1));
    for (std::size_t j = 0; j < k; ++j) buf.index[j] = j % 5 == 0 ? (j % 2 ? 0u : 52u) : row(rng);
    stage_records(rec.data(), buf, k, 52);
    for (std::size_t j = 0; j < k; ++j) {
      const NeighbourRecord& r = rec[buf.index[j]];
      const float want[8] = {r.vx, r.vy, r.vz, r.rho, r.press, r.inv_rho, r.mass, r.shift_block};
      for (int f = 0; f < NeighbourBuffer::kFields; ++f)
        ASSERT_EQ(buf.field[f][j], want[f]) << "count " << k << " entry " << j << " field " << f;
    }
  }
}

}  // namespace
}  // namespace sph::solver
