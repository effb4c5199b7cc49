#include "solver/parallel/exchange.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "core/error.hpp"
#include "core/timer.hpp"

namespace sph::solver {
namespace {

__extension__ typedef unsigned __int128 Uint128;  // exact products of 64-bit counts

/// A particle with its whole state, as it travels in a migration or a redistribution.
struct Migrant {
  double pos[3];
  double pos_prev[3];
  float vel[3];
  float vel_prev[3];
  float rho;
  float rho_prev;
  float tau[6];
  float normal[3];
  std::uint64_t id;
  std::uint16_t mk;
  std::uint8_t type;
  std::uint8_t pad[1];
};

/// A halo particle at the first pass of a step.
struct HaloFull {
  double pos[3];
  float vel[3];
  float rho;
  std::uint64_t id;
  std::uint8_t type;
  std::uint8_t pad[7];
};

/// What changes of a halo particle between the passes of a step.
struct HaloRefresh {
  double pos[3];
  float vel[3];
  float rho;
};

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

Migrant pack(const ParticleState& s, std::size_t r) {
  Migrant m{};
  for (int c = 0; c < 3; ++c) {
    m.pos[c] = s.pos[3 * r + c];
    m.vel[c] = s.vel[3 * r + c];
    if (s.has_pos_prev) m.pos_prev[c] = s.pos_prev[3 * r + c];
    if (s.has_vel_rho_prev) m.vel_prev[c] = s.vel_prev[3 * r + c];
  }
  m.rho = s.rho[r];
  if (s.has_vel_rho_prev) m.rho_prev = s.rho_prev[r];
  if (s.has_tau) std::copy_n(s.tau.data() + 6 * r, 6, m.tau);
  if (s.has_normal) std::copy_n(s.normal.data() + 3 * r, 3, m.normal);
  m.id = s.id[r];
  m.mk = s.mk[r];
  m.type = s.type[r];
  return m;
}

void append(ParticleState& s, const Migrant& m) {
  for (int c = 0; c < 3; ++c) {
    s.pos.push_back(m.pos[c]);
    s.vel.push_back(m.vel[c]);
    if (s.has_pos_prev) s.pos_prev.push_back(m.pos_prev[c]);
    if (s.has_vel_rho_prev) s.vel_prev.push_back(m.vel_prev[c]);
  }
  s.rho.push_back(m.rho);
  if (s.has_vel_rho_prev) s.rho_prev.push_back(m.rho_prev);
  if (s.has_tau) s.tau.insert(s.tau.end(), m.tau, m.tau + 6);
  if (s.has_normal) s.normal.insert(s.normal.end(), m.normal, m.normal + 3);
  s.id.push_back(m.id);
  s.mk.push_back(m.mk);
  s.type.push_back(m.type);
}

/// Sends buckets[q] to rank q and returns what every rank sent here, by source rank.
/// Counts go through one MPI_Alltoall, the records point to point (only between ranks that
/// have something to send). Blocking.
std::vector<Migrant> exchange_all(const std::vector<std::vector<Migrant>>& buckets, MPI_Comm comm) {
  const int n = comm_size(comm), me = comm_rank(comm);
  std::vector<int> send_count(n), recv_count(n);
  for (int q = 0; q < n; ++q) send_count[q] = static_cast<int>(buckets[q].size());
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);
  std::vector<std::size_t> first(n + 1, 0);
  for (int q = 0; q < n; ++q) first[q + 1] = first[q] + static_cast<std::size_t>(recv_count[q]);
  std::vector<Migrant> in(first[n]);
  std::vector<MPI_Request> req;
  for (int q = 0; q < n; ++q) {
    if (q == me || recv_count[q] == 0) continue;
    req.emplace_back();
    MPI_Irecv(in.data() + first[q], recv_count[q] * static_cast<int>(sizeof(Migrant)), MPI_BYTE, q, 11, comm,
              &req.back());
  }
  for (int q = 0; q < n; ++q) {
    if (q == me || send_count[q] == 0) continue;
    req.emplace_back();
    MPI_Isend(buckets[q].data(), send_count[q] * static_cast<int>(sizeof(Migrant)), MPI_BYTE, q, 11, comm,
              &req.back());
  }
  if (!buckets[me].empty()) std::copy(buckets[me].begin(), buckets[me].end(), in.begin() + static_cast<long>(first[me]));
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  return in;
}

}  // namespace

MigrationCount migrate(ParticleState& s, Decomposition& d, MPI_Comm comm) {
  MigrationCount count;
  const int n = comm_size(comm), me = comm_rank(comm);
  if (n == 1) return count;
  if (s.size() != s.owned) throw Error("migrate: the state still holds halo rows");
  std::vector<std::vector<Migrant>> buckets(n);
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
    buckets[last_owner].push_back(pack(s, r));
    keep[r] = 0;
    ++count.sent;
  }
  const std::vector<Migrant> in = exchange_all(buckets, comm);
  if (count.sent > 0) s.compact(keep);
  for (const Migrant& m : in) append(s, m);
  s.owned = s.size();
  count.received = in.size();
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

void Halo::post(const ParticleState& s, bool full) {
  requests_.clear();
  if (size_ == 1) return;
  // With SPS the particle's tau (6 floats) follows the record.
  const std::size_t base = full ? sizeof(HaloFull) : sizeof(HaloRefresh);
  const std::size_t tau = s.has_tau ? 6 * sizeof(float) : 0;
  const bool normals = full && carry_normals_;
  const std::size_t record = base + tau + (normals ? 3 * sizeof(float) : 0);
  send_buf_.resize(send_total_ * record);
  recv_buf_.resize(recv_total_ * record);
  std::size_t at = 0;
  for (int q = 0; q < size_; ++q) {
    if (recv_count_[q] == 0) continue;
    requests_.emplace_back();
    MPI_Irecv(recv_buf_.data() + at, static_cast<int>(recv_count_[q] * record), MPI_BYTE, q, full ? 21 : 22, comm_,
              &requests_.back());
    at += recv_count_[q] * record;
  }
  at = 0;
  for (int q = 0; q < size_; ++q) {
    const std::vector<std::uint32_t>& rows = send_rows_[q];
    if (rows.empty()) continue;
    unsigned char* out = send_buf_.data() + at;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::size_t r = rows[k];
      if (full) {
        HaloFull h{};
        for (int c = 0; c < 3; ++c) {
          h.pos[c] = s.pos[3 * r + c];
          h.vel[c] = s.vel[3 * r + c];
        }
        h.rho = s.rho[r];
        h.id = s.id[r];
        h.type = s.type[r];
        std::memcpy(out + k * record, &h, base);
      } else {
        HaloRefresh h{};
        for (int c = 0; c < 3; ++c) {
          h.pos[c] = s.pos[3 * r + c];
          h.vel[c] = s.vel[3 * r + c];
        }
        h.rho = s.rho[r];
        std::memcpy(out + k * record, &h, base);
      }
      if (s.has_tau) std::memcpy(out + k * record + base, s.tau.data() + 6 * r, 6 * sizeof(float));
      if (normals) std::memcpy(out + k * record + base + tau, s.normal.data() + 3 * r, 3 * sizeof(float));
    }
    requests_.emplace_back();
    MPI_Isend(out, static_cast<int>(rows.size() * record), MPI_BYTE, q, full ? 21 : 22, comm_, &requests_.back());
    at += rows.size() * record;
  }
  bytes_sent_last_ = send_total_ * record;
}

void Halo::post_full(const ParticleState& s) { post(s, true); }
void Halo::post_refresh(const ParticleState& s) { post(s, false); }

bool Halo::arrived() {
  if (requests_.empty()) return true;
  int done = 0;
  MPI_Testall(static_cast<int>(requests_.size()), requests_.data(), &done, MPI_STATUSES_IGNORE);
  if (done) requests_.clear();
  return done != 0;
}

double Halo::finish_full(ParticleState& s) {
  Timer wait;
  if (!requests_.empty()) MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  const double waited = wait.seconds();
  const std::size_t n = s.owned + recv_total_;
  s.pos.resize(3 * n);
  s.vel.resize(3 * n);
  s.rho.resize(n);
  s.type.resize(n);
  s.id.resize(n);
  s.mk.resize(n, 0);
  const std::size_t tau = s.has_tau ? 6 * sizeof(float) : 0;
  const std::size_t record = sizeof(HaloFull) + tau + (carry_normals_ ? 3 * sizeof(float) : 0);
  if (s.has_tau) s.tau.resize(6 * n);
  if (carry_normals_) s.normal.resize(3 * n);
  for (std::size_t k = 0; k < recv_total_; ++k) {
    HaloFull h;
    std::memcpy(&h, recv_buf_.data() + k * record, sizeof(HaloFull));
    const std::size_t r = s.owned + k;
    if (s.has_tau) std::memcpy(s.tau.data() + 6 * r, recv_buf_.data() + k * record + sizeof(HaloFull), 6 * sizeof(float));
    if (carry_normals_)
      std::memcpy(s.normal.data() + 3 * r, recv_buf_.data() + k * record + sizeof(HaloFull) + tau, 3 * sizeof(float));
    for (int c = 0; c < 3; ++c) {
      s.pos[3 * r + c] = h.pos[c];
      s.vel[3 * r + c] = h.vel[c];
    }
    s.rho[r] = h.rho;
    s.id[r] = h.id;
    s.type[r] = h.type;
  }
  return waited;
}

double Halo::finish_refresh(ParticleState& s) {
  Timer wait;
  if (!requests_.empty()) MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  const double waited = wait.seconds();
  const std::size_t record = sizeof(HaloRefresh) + (s.has_tau ? 6 * sizeof(float) : 0);
  for (std::size_t k = 0; k < recv_total_; ++k) {
    HaloRefresh h;
    std::memcpy(&h, recv_buf_.data() + k * record, sizeof(HaloRefresh));
    const std::size_t r = s.owned + k;
    if (s.has_tau)
      std::memcpy(s.tau.data() + 6 * r, recv_buf_.data() + k * record + sizeof(HaloRefresh), 6 * sizeof(float));
    for (int c = 0; c < 3; ++c) {
      s.pos[3 * r + c] = h.pos[c];
      s.vel[3 * r + c] = h.vel[c];
    }
    s.rho[r] = h.rho;
  }
  return waited;
}

ParticleState redistribute_by_id(const ParticleState& s, std::uint64_t id_end, MPI_Comm comm,
                                 std::uint64_t* offset, bool with_history) {
  const int n = comm_size(comm), me = comm_rank(comm);
  if (n == 1) {
    // One rank: each array gathered straight into id order, without the records or a second
    // copy (the least memory at output time).
    std::vector<std::uint32_t> order(s.owned);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
    ParticleState out;
    out.owned = s.owned;
    const auto rows = [&](const auto& v, std::size_t width) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      std::vector<T> g;
      if (v.size() < width * s.owned) return g;  // an array this run does not keep
      g.resize(width * s.owned);
      const std::int64_t n = static_cast<std::int64_t>(s.owned);
#pragma omp parallel for schedule(static)
      for (std::int64_t k = 0; k < n; ++k)
        for (std::size_t c = 0; c < width; ++c) g[width * k + c] = v[width * order[k] + c];
      return g;
    };
    out.pos = rows(s.pos, 3);
    out.vel = rows(s.vel, 3);
    out.rho = rows(s.rho, 1);
    out.type = rows(s.type, 1);
    out.id = rows(s.id, 1);
    out.mk = rows(s.mk, 1);
    if (with_history) {
      out.has_pos_prev = s.has_pos_prev;
      out.has_vel_rho_prev = s.has_vel_rho_prev;
      out.pos_prev = rows(s.pos_prev, 3);
      out.vel_prev = rows(s.vel_prev, 3);
      out.rho_prev = rows(s.rho_prev, 1);
      out.has_tau = s.has_tau;
      out.tau = rows(s.tau, 6);
      out.has_normal = s.has_normal;
      out.normal = rows(s.normal, 3);
    }
    *offset = 0;
    return out;
  }
  std::vector<std::vector<Migrant>> buckets(n);
  for (std::size_t r = 0; r < s.owned; ++r) {
    // rank q holds ids [q id_end / n, (q + 1) id_end / n): q = floor(id n / id_end), in 128 bits
    const Uint128 wide = static_cast<Uint128>(s.id[r]) * static_cast<unsigned>(n);
    int q = id_end > 0 ? static_cast<int>(wide / id_end) : 0;
    q = std::min(q, n - 1);
    buckets[q].push_back(pack(s, r));
  }
  std::vector<Migrant> in = n == 1 ? std::move(buckets[0]) : exchange_all(buckets, comm);
  std::sort(in.begin(), in.end(), [](const Migrant& a, const Migrant& b) { return a.id < b.id; });
  ParticleState out;
  out.has_pos_prev = with_history && s.has_pos_prev;
  out.has_vel_rho_prev = with_history && s.has_vel_rho_prev;
  out.has_tau = with_history && s.has_tau;
  out.has_normal = with_history && s.has_normal;
  for (auto* v : {&out.pos, &out.pos_prev}) v->reserve(3 * in.size());
  for (const Migrant& m : in) append(out, m);
  out.owned = out.size();
  std::uint64_t mine = out.owned, before = 0;
  if (n > 1) {
    MPI_Exscan(&mine, &before, 1, MPI_UINT64_T, MPI_SUM, comm);
    if (me == 0) before = 0;
  }
  *offset = before;
  return out;
}

}  // namespace sph::solver
