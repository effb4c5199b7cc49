#include "core/scratch_arena.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <optional>

#include "core/error.hpp"

namespace sph {
namespace {

std::uintptr_t address(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p);
}

TEST(ScratchArena, ArraysOfOneScopeAreAlignedAndDisjoint) {
  ScratchArena arena;
  const ScratchArena::Scope scope(arena);
  const std::span<float> a = arena.take<float>(1000);
  const std::span<std::uint8_t> b = arena.take<std::uint8_t>(3);
  const std::span<double> c = arena.take<double>(777);
  for (const void* p : {static_cast<const void*>(a.data()), static_cast<const void*>(b.data()),
                        static_cast<const void*>(c.data())})
    EXPECT_EQ(address(p) % ScratchArena::kAlignment, 0u);
  std::iota(a.begin(), a.end(), 0.0f);
  std::fill(b.begin(), b.end(), std::uint8_t{7});
  std::iota(c.begin(), c.end(), 1e6);
  // Each array kept its values: none overlaps another.
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], static_cast<float>(k));
  for (const std::uint8_t v : b) ASSERT_EQ(v, 7);
  for (std::size_t k = 0; k < c.size(); ++k) ASSERT_EQ(c[k], 1e6 + static_cast<double>(k));
}

TEST(ScratchArena, TheNextPhaseTakesTheSameBytes) {
  ScratchArena arena;
  std::uintptr_t first = 0;
  {
    const ScratchArena::Scope sort(arena);
    first = address(arena.take<std::uint64_t>(5000).data());
  }
  const std::size_t held = arena.capacity();
  {
    const ScratchArena::Scope pass(arena);
    EXPECT_EQ(address(arena.take<float>(4000).data()), first);
    arena.take<float>(6000);  // the pass needs less than the sort held: no new block
  }
  EXPECT_EQ(arena.capacity(), held);
  EXPECT_EQ(arena.blocks(), 1u);
}

TEST(ScratchArena, AnInnerScopeGivesBackOnlyWhatItTook) {
  ScratchArena arena;
  const ScratchArena::Scope outer(arena);
  const std::span<int> kept = arena.take<int>(100);
  std::iota(kept.begin(), kept.end(), 0);
  std::uintptr_t inner_first = 0;
  {
    const ScratchArena::Scope inner(arena);
    const std::span<int> temp = arena.take<int>(100);
    inner_first = address(temp.data());
    std::fill(temp.begin(), temp.end(), -1);
  }
  {
    const ScratchArena::Scope again(arena);
    EXPECT_EQ(address(arena.take<int>(10).data()), inner_first);
  }
  for (std::size_t k = 0; k < kept.size(); ++k) ASSERT_EQ(kept[k], static_cast<int>(k));
  EXPECT_EQ(arena.depth(), 1);
}

TEST(ScratchArena, GrowsWithoutMovingWhatWasTakenAndSettlesIntoOneBlock) {
  ScratchArena arena;
  arena.reserve(1000);
  {
    const ScratchArena::Scope pass(arena);
    const std::span<std::uint32_t> a = arena.take<std::uint32_t>(200);  // 800 B: fits
    std::iota(a.begin(), a.end(), 0u);
    const std::span<std::uint32_t> b = arena.take<std::uint32_t>(5000);  // does not fit
    std::iota(b.begin(), b.end(), 100000u);
    EXPECT_EQ(arena.blocks(), 2u);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], k);
    for (std::size_t k = 0; k < b.size(); ++k) ASSERT_EQ(b[k], 100000u + k);
  }
  // One block of the phase's total, into which the same phase fits from now on.
  EXPECT_EQ(arena.blocks(), 1u);
  EXPECT_EQ(arena.high_water(), 832u + 20032u);  // each array rounded up to 64 bytes
  EXPECT_GE(arena.capacity(), arena.high_water());
  const std::size_t held = arena.capacity();
  {
    const ScratchArena::Scope pass(arena);
    arena.take<std::uint32_t>(200);
    arena.take<std::uint32_t>(5000);
    EXPECT_EQ(arena.blocks(), 1u);
  }
  EXPECT_EQ(arena.capacity(), held);
}

TEST(ScratchArena, ReserveIsOneBlockAndWaitsForTheScopesToEnd) {
  ScratchArena arena;
  {
    const ScratchArena::Scope scope(arena);
    arena.take<char>(10);
    arena.reserve(1 << 20);  // a scope is open: nothing moves
    EXPECT_LT(arena.capacity(), std::size_t{1} << 20);
  }
  arena.reserve(1 << 20);
  EXPECT_EQ(arena.blocks(), 1u);
  EXPECT_GE(arena.capacity(), std::size_t{1} << 20);
}

TEST(ScratchArena, TakingOutsideAnyScopeIsAnError) {
  ScratchArena arena;
  EXPECT_THROW(arena.take<float>(10), Error);
}

TEST(ScratchArenaDeathTest, ScopesEndingOutOfOrderAbort) {
  EXPECT_DEATH(
      {
        ScratchArena arena;
        std::optional<ScratchArena::Scope> outer(std::in_place, arena);
        const ScratchArena::Scope inner(arena);
        outer.reset();  // ends while `inner` is open
      },
      "ended while depth 2 was open");
}

}  // namespace
}  // namespace sph
