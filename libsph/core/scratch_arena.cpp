#include "core/scratch_arena.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "core/error.hpp"

namespace sph {

namespace {

std::size_t round_up(std::size_t bytes) {
  return (bytes + ScratchArena::kAlignment - 1) / ScratchArena::kAlignment *
         ScratchArena::kAlignment;
}

}  // namespace

void ScratchArena::FreeBlock::operator()(std::byte* p) const {
  ::operator delete (p, std::align_val_t{kAlignment});
}

ScratchArena::Block ScratchArena::allocate(std::size_t bytes) {
  // Not value-initialised: the pages are touched by the phase that first uses them.
  auto* p = static_cast<std::byte*>(::operator new (bytes, std::align_val_t{kAlignment}));
  return Block{std::unique_ptr<std::byte, FreeBlock>(p), bytes};
}

std::size_t ScratchArena::capacity() const {
  std::size_t total = 0;
  for (const Block& b : blocks_) total += b.size;
  return total;
}

void ScratchArena::reserve(std::size_t bytes) {
  if (depth_ > 0 || capacity() >= bytes) return;
  blocks_.clear();
  blocks_.push_back(allocate(round_up(bytes)));
  block_ = 0;
  offset_ = 0;
}

void* ScratchArena::take_bytes(std::size_t bytes) {
  if (depth_ == 0)
    throw Error("ScratchArena::take: no scope is open (open a ScratchArena::Scope first)");
  const std::size_t need = round_up(bytes == 0 ? 1 : bytes);
  // The top's block, or the first later block with room, or a new one.
  while (block_ < blocks_.size() && offset_ + need > blocks_[block_].size) {
    ++block_;
    offset_ = 0;
  }
  if (block_ == blocks_.size()) {
    // At least what the open scopes hold already: the blocks a phase adds grow geometrically.
    blocks_.push_back(allocate(std::max(need, in_use_)));
    offset_ = 0;
  }
  std::byte* p = blocks_[block_].data.get() + offset_;
  offset_ += need;
  in_use_ += need;
  high_water_ = std::max(high_water_, in_use_);
  return p;
}

ScratchArena::Scope::Scope(ScratchArena& arena)
    : arena_(arena),
      block_(arena.block_),
      offset_(arena.offset_),
      in_use_(arena.in_use_),
      depth_(++arena.depth_) {}

ScratchArena::Scope::~Scope() {
  arena_.end_scope(block_, offset_, in_use_, depth_);
}

void ScratchArena::end_scope(std::size_t block, std::size_t offset, std::size_t in_use, int depth) {
  if (depth != depth_) {
    std::fprintf(stderr, "ScratchArena: a scope of depth %d ended while depth %d was open\n", depth,
                 depth_);
    std::abort();
  }
  --depth_;
  block_ = block;
  offset_ = offset;
  in_use_ = in_use;
  if (depth_ == 0 && blocks_.size() > 1) {
    // One block of the high water: the next phases as large as the ones seen fit in it. The
    // old blocks go first, so the peak does not hold both; should the allocation fail (this
    // runs in a destructor), the arena is left empty and the next take() allocates again.
    blocks_.clear();
    block_ = 0;
    offset_ = 0;
    try {
      blocks_.push_back(allocate(high_water_));
    } catch (const std::bad_alloc&) {
      blocks_.clear();
    }
  }
}

}  // namespace sph
