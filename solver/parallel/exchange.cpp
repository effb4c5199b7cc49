#include "solver/parallel/exchange.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "solver/state/particle_records.hpp"

namespace sph::solver {
namespace {

__extension__ typedef unsigned __int128 Uint128;  // exact products of 64-bit counts

int comm_size(MPI_Comm c) {
  int n = 1;
  MPI_Comm_size(c, &n);
  return n;
}
int comm_rank(MPI_Comm c) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}

/// Sends buckets[q] (records of `record` bytes) to rank q and returns what every rank sent
/// here, by source rank. Counts go through one MPI_Alltoall, the records point to point (only
/// between ranks that have something to send). Blocking.
std::vector<unsigned char> exchange_all(const std::vector<std::vector<unsigned char>>& buckets,
                                        std::size_t record, MPI_Comm comm) {
  const int n = comm_size(comm), me = comm_rank(comm);
  std::vector<int> send_count(n), recv_count(n);
  for (int q = 0; q < n; ++q) send_count[q] = static_cast<int>(buckets[q].size() / record);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);
  std::vector<std::size_t> first(n + 1, 0);
  for (int q = 0; q < n; ++q)
    first[q + 1] = first[q] + static_cast<std::size_t>(recv_count[q]) * record;
  std::vector<unsigned char> in(first[n]);
  std::vector<MPI_Request> req;
  for (int q = 0; q < n; ++q) {
    if (q == me || recv_count[q] == 0) continue;
    req.emplace_back();
    MPI_Irecv(in.data() + first[q], static_cast<int>(recv_count[q] * record), MPI_BYTE, q, 11, comm,
              &req.back());
  }
  for (int q = 0; q < n; ++q) {
    if (q == me || send_count[q] == 0) continue;
    req.emplace_back();
    MPI_Isend(buckets[q].data(), static_cast<int>(buckets[q].size()), MPI_BYTE, q, 11, comm,
              &req.back());
  }
  std::copy(buckets[me].begin(), buckets[me].end(), in.begin() + static_cast<long>(first[me]));
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  return in;
}

/// Gives `s` rows [first, first + count) for every field it holds (new rows zero) and unpacks
/// `count` records of `in` into them.
void append_records(ParticleState& s, const RecordLayout& layout, const unsigned char* in,
                    std::size_t count) {
  const std::size_t first = s.size(), n = first + count;
  for_each_field(s, [&](auto def, auto& v) {
    if (s.has(def.field)) v.resize(def.width * n);
  });
  for (std::size_t k = 0; k < count; ++k) layout.unpack(s, first + k, in + k * layout.bytes);
}

}  // namespace

void require_same_fields(const ParticleState& s, MPI_Comm comm) {
  // Bit k of held: field k held here; of lacking: not held here. Their maxima over the ranks
  // share a bit where some rank holds a field another lacks.
  int mask[2] = {0, 0};
  for (int k = 0; k < kFieldCount; ++k) mask[s.has(static_cast<Field>(k)) ? 0 : 1] |= 1 << k;
  if (comm_size(comm) > 1) MPI_Allreduce(MPI_IN_PLACE, mask, 2, MPI_INT, MPI_BOR, comm);
  const int both = mask[0] & mask[1];
  if (both == 0) return;
  std::string names;
  for (int k = 0; k < kFieldCount; ++k)
    if (both & (1 << k)) names += (names.empty() ? "" : ", ") + std::string(kFieldNames[k]);
  throw Error("the ranks do not hold the same particle fields (" + names +
              " held on some ranks only): the records between ranks would not match");
}

MigrationCount migrate(ParticleState& s, Decomposition& d, MPI_Comm comm) {
  MigrationCount count;
  const int n = comm_size(comm), me = comm_rank(comm);
  if (n == 1) return count;
  if (s.size() != s.owned) throw Error("migrate: the state still holds halo rows");
  const RecordLayout layout = RecordLayout::of(s, kMigrated);
  std::vector<std::vector<unsigned char>> buckets(n);
  std::vector<std::uint8_t> keep(s.owned, 1);
  std::uint64_t last_block = ~std::uint64_t{0};
  int last_owner = me;
  for (std::size_t r = 0; r < s.owned; ++r) {
    const std::uint64_t b = d.block_of(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]);
    if (b != last_block) {
      last_block = b;
      last_owner = d.owner(b);
    }
    if (last_owner == me) continue;
    std::vector<unsigned char>& bucket = buckets[last_owner];
    bucket.resize(bucket.size() + layout.bytes);
    layout.pack(s, r, bucket.data() + bucket.size() - layout.bytes);
    keep[r] = 0;
    ++count.sent;
  }
  const std::vector<unsigned char> in = exchange_all(buckets, layout.bytes, comm);
  if (count.sent > 0) s.compact(keep);
  count.received = in.size() / layout.bytes;
  append_records(s, layout, in.data(), count.received);
  s.owned = s.size();
  return count;
}

Halo::Halo(MPI_Comm comm) : comm_(comm), rank_(comm_rank(comm)), size_(comm_size(comm)) {
  send_rows_.resize(size_);
  recv_count_.assign(size_, 0);
}

const std::vector<int>& Halo::foreign_ranks(std::uint64_t block, Decomposition& d) {
  const auto it = foreign_.find(block);
  if (it != foreign_.end()) return it->second;
  std::vector<int> ranks;
  d.for_each_adjacent(block, [&](std::uint64_t b) {
    const int q = d.owner(b);
    if (q != rank_ && std::find(ranks.begin(), ranks.end(), q) == ranks.end()) ranks.push_back(q);
  });
  std::sort(ranks.begin(), ranks.end());
  return foreign_.emplace(block, std::move(ranks)).first->second;
}

bool Halo::near_foreign(std::uint64_t block, Decomposition& d) {
  const auto it = near_block_.find(block);
  if (it != near_block_.end()) return it->second;
  bool near = false;
  d.for_each_adjacent(block, [&](std::uint64_t b) {
    if (!near && !foreign_ranks(b, d).empty()) near = true;
  });
  near_block_.emplace(block, near);
  return near;
}

void Halo::plan(const ParticleState& s, Decomposition& d) {
  if (d.partitions() != cached_partition_) {
    foreign_.clear();
    near_block_.clear();
    cached_partition_ = d.partitions();
  }
  for (auto& rows : send_rows_) rows.clear();
  interior_.clear();
  send_total_ = recv_total_ = 0;
  if (size_ == 1) {  // no halo: nothing to list, every row is interior
    border_.clear();
    near_.clear();
    return;
  }
  border_.assign(s.owned, 0);
  near_.assign(s.owned, 0);
  interior_.reserve(s.owned);
  std::uint64_t last_block = ~std::uint64_t{0};
  const std::vector<int>* last = nullptr;
  bool last_near = false;
  for (std::size_t r = 0; r < s.owned; ++r) {
    const std::uint64_t b = d.block_of(s.pos[3 * r], s.pos[3 * r + 1], s.pos[3 * r + 2]);
    if (b != last_block) {
      last_block = b;
      last = &foreign_ranks(b, d);
      last_near = near_foreign(b, d);
    }
    near_[r] = last_near ? 1 : 0;
    if (last->empty()) {
      interior_.push_back(static_cast<std::uint32_t>(r));
      continue;
    }
    border_[r] = 1;
    for (int q : *last) send_rows_[q].push_back(static_cast<std::uint32_t>(r));
  }
  std::vector<int> send_count(size_);
  for (int q = 0; q < size_; ++q) {
    send_count[q] = static_cast<int>(send_rows_[q].size());
    send_total_ += send_rows_[q].size();
  }
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count_.data(), 1, MPI_INT, comm_);
  for (int q = 0; q < size_; ++q) recv_total_ += static_cast<std::uint64_t>(recv_count_[q]);
}

int Halo::neighbour_ranks() const {
  int k = 0;
  for (int q = 0; q < size_; ++q)
    if (q != rank_ && (!send_rows_[q].empty() || recv_count_[q] > 0)) ++k;
  return k;
}

RecordLayout Halo::layout(const ParticleState& s, bool full) const {
  return full ? RecordLayout::of(s, kHaloFull, carried_) : RecordLayout::of(s, kHaloRefresh);
}

void Halo::post(const ParticleState& s, bool full) {
  requests_.clear();
  if (size_ == 1) return;
  layout_ = layout(s, full);
  const RecordLayout& l = layout_;
  const std::size_t record = l.bytes;
  send_buf_.resize(send_total_ * record);
  recv_buf_.resize(recv_total_ * record);
  std::size_t at = 0;
  for (int q = 0; q < size_; ++q) {
    if (recv_count_[q] == 0) continue;
    requests_.emplace_back();
    MPI_Irecv(recv_buf_.data() + at, static_cast<int>(recv_count_[q] * record), MPI_BYTE, q,
              full ? 21 : 22, comm_, &requests_.back());
    at += recv_count_[q] * record;
  }
  at = 0;
  for (int q = 0; q < size_; ++q) {
    const std::vector<std::uint32_t>& rows = send_rows_[q];
    if (rows.empty()) continue;
    unsigned char* out = send_buf_.data() + at;
    for (std::size_t k = 0; k < rows.size(); ++k) l.pack(s, rows[k], out + k * record);
    requests_.emplace_back();
    MPI_Isend(out, static_cast<int>(rows.size() * record), MPI_BYTE, q, full ? 21 : 22, comm_,
              &requests_.back());
    at += rows.size() * record;
  }
  bytes_sent_last_ = send_total_ * record;
}

void Halo::post_full(const ParticleState& s) {
  post(s, true);
}
void Halo::post_refresh(const ParticleState& s) {
  post(s, false);
}

bool Halo::arrived() {
  if (requests_.empty()) return true;
  int done = 0;
  MPI_Testall(static_cast<int>(requests_.size()), requests_.data(), &done, MPI_STATUSES_IGNORE);
  if (done) requests_.clear();
  return done != 0;
}

double Halo::finish_full(ParticleState& s) {
  Timer wait;
  if (!requests_.empty())
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  const double waited = wait.seconds();
  // The fields with halo rows span them (those not sent read zero), then the records fill them.
  const RecordLayout& l = layout_;  // that of the full exchange posted last
  const std::size_t n = s.owned + recv_total_;
  for_each_field(s, [&](auto def, auto& v) {
    if (l.holds(def.field) || (def.roles & kHaloRows) != 0) v.resize(def.width * n);
  });
  for (std::size_t k = 0; k < recv_total_; ++k)
    l.unpack(s, s.owned + k, recv_buf_.data() + k * l.bytes);
  return waited;
}

double Halo::finish_refresh(ParticleState& s) {
  Timer wait;
  if (!requests_.empty())
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  const double waited = wait.seconds();
  const RecordLayout& l = layout_;  // that of the refresh posted last
  for (std::size_t k = 0; k < recv_total_; ++k)
    l.unpack(s, s.owned + k, recv_buf_.data() + k * l.bytes);
  return waited;
}

ParticleState redistribute_by_id(const ParticleState& s, std::uint64_t id_end, MPI_Comm comm,
                                 std::uint64_t* offset, unsigned roles) {
  const int n = comm_size(comm), me = comm_rank(comm);
  const RecordLayout layout = RecordLayout::of(s, roles);
  ParticleState out;
  for_each_field(s,
                 [&](auto def, const auto&) { out.set_has(def.field, layout.holds(def.field)); });
  if (n == 1) {
    // One rank: each array gathered straight into id order, without the records or a second
    // copy (the least memory at output time).
    std::vector<std::uint32_t> order(s.owned);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
    out.owned = s.owned;
    const std::int64_t rows = static_cast<std::int64_t>(s.owned);
    for_each_field_pair(s, out, [&](auto def, const auto& v, auto& g) {
      constexpr std::size_t width = def.width;
      // A field this run does not keep, or short of the owned rows, stays empty.
      if (!layout.holds(def.field) || v.size() < width * s.owned) return;
      g.resize(width * s.owned);
#pragma omp parallel for schedule(static)
      for (std::int64_t k = 0; k < rows; ++k)
        for (std::size_t c = 0; c < width; ++c) g[width * k + c] = v[width * order[k] + c];
    });
    *offset = 0;
    return out;
  }
  std::vector<std::vector<unsigned char>> buckets(n);
  for (std::size_t r = 0; r < s.owned; ++r) {
    // rank q holds ids [q id_end / n, (q + 1) id_end / n): q = floor(id n / id_end), in 128 bits
    const Uint128 wide = static_cast<Uint128>(s.id[r]) * static_cast<unsigned>(n);
    int q = id_end > 0 ? static_cast<int>(wide / id_end) : 0;
    q = std::min(q, n - 1);
    std::vector<unsigned char>& bucket = buckets[q];
    bucket.resize(bucket.size() + layout.bytes);
    layout.pack(s, r, bucket.data() + bucket.size() - layout.bytes);
  }
  const std::vector<unsigned char> in = exchange_all(buckets, layout.bytes, comm);
  const std::size_t count = in.size() / layout.bytes;
  // The records in id order (ids are unique).
  const std::size_t id_at = layout.offset[static_cast<int>(Field::id)];
  std::vector<std::uint64_t> ids(count);
  for (std::size_t k = 0; k < count; ++k)
    std::memcpy(&ids[k], in.data() + k * layout.bytes + id_at, sizeof(std::uint64_t));
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
  for_each_field(out, [&](auto def, auto& v) {
    if (layout.holds(def.field)) v.resize(def.width * count);
  });
  for (std::size_t k = 0; k < count; ++k)
    layout.unpack(out, k, in.data() + order[k] * layout.bytes);
  out.owned = out.size();
  std::uint64_t mine = out.owned, before = 0;
  MPI_Exscan(&mine, &before, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (me == 0) before = 0;
  *offset = before;
  return out;
}

}  // namespace sph::solver
