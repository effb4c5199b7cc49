#include "solver/motion/object_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "case/xml_doc.hpp"

namespace sph::solver {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr std::size_t kMaxPieces = 2'000'000;  ///< stored segment instances per chain
constexpr std::size_t kPiecesWithoutHorizon = 10'000;

Vec3 unit(const Vec3& v) {
  return v / norm(v);
}

const char* kind_name(SegmentKind k) {
  switch (k) {
    case SegmentKind::kWait:
      return "wait";
    case SegmentKind::kNull:
      return "mvnull";
    case SegmentKind::kRect:
      return "mvrect";
    case SegmentKind::kRectAce:
      return "mvrectace";
    case SegmentKind::kRot:
      return "mvrot";
    case SegmentKind::kRotAce:
      return "mvrotace";
    case SegmentKind::kRectSinu:
      return "mvrectsinu";
    case SegmentKind::kRotSinu:
      return "mvrotsinu";
    case SegmentKind::kRectFile:
      return "mvrectfile";
    case SegmentKind::kRotFile:
      return "mvrotfile";
  }
  return "?";
}

}  // namespace

Vec3 MotionTable::at(double t) const {
  if (t <= time.front()) return value.front();
  if (t >= time.back()) return value.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin() - 1);
  const double f = (t - time[k]) / (time[k + 1] - time[k]);
  return value[k] + (value[k + 1] - value[k]) * f;
}

Vec3 MotionTable::slope(double t) const {
  if (t < time.front() || t >= time.back()) return {};
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin() - 1);
  return (value[k + 1] - value[k]) / (time[k + 1] - time[k]);
}

ObjectMotion::ObjectMotion(int mkbound, std::vector<MotionSegment> segments,
                           std::vector<MotionEvent> events, double horizon)
    : mkbound_(mkbound), segments_(std::move(segments)) {
  std::stable_sort(events.begin(), events.end(),
                   [](const MotionEvent& a, const MotionEvent& b) { return a.start < b.start; });
  for (const MotionEvent& e : events) {
    Chain ch;
    ch.event = e;
    // Walk the `next` links once: a loop must take time, and note whether anything rotates.
    std::vector<int> order;
    int at = index_of(e.mov);
    while (at >= 0 && std::find(order.begin(), order.end(), at) == order.end()) {
      order.push_back(at);
      ch.rotates = ch.rotates || segments_[at].is_rotation();
      at = segments_[at].next ? index_of(segments_[at].next) : -1;
    }
    if (at >= 0) {  // a loop back to `at`
      double loop_time = 0;
      for (auto it = std::find(order.begin(), order.end(), at); it != order.end(); ++it) {
        loop_time += std::max(0.0, segments_[*it].duration);
      }
      if (!(loop_time > 0)) {
        throw std::invalid_argument("the segments from id=" + std::to_string(segments_[at].id) +
                                    " loop back through `next` without taking any time (line " +
                                    std::to_string(segments_[at].line) + ")");
      }
    }
    ch.resume.done = false;
    ch.resume.segment = index_of(e.mov);
    ch.resume.start = e.start;
    const std::size_t cap = horizon > 0 ? kMaxPieces : kPiecesWithoutHorizon;
    while (!ch.resume.done && (horizon <= 0 || ch.resume.start <= horizon)) {
      if (ch.pieces.size() >= cap) {
        if (horizon > 0) {
          throw std::invalid_argument("the motion started at line " + std::to_string(e.line) +
                                      " needs more than " + std::to_string(kMaxPieces) +
                                      " segments before t=" + format_double(horizon) +
                                      " s: its looping segments are too short");
        }
        break;
      }
      const std::optional<Piece> p = next_piece(e, ch.resume);
      if (!p) break;
      ch.pieces.push_back(*p);
    }
    if (ch.resume.done) {
      ch.end = ch.pieces.empty() ? e.start : ch.pieces.back().end;
    } else {
      ch.end = std::numeric_limits<double>::infinity();
    }
    chains_.push_back(std::move(ch));
  }
  // Overlapping events compose exactly only when they commute: translations do, rotations not.
  for (std::size_t i = 0; i < chains_.size(); ++i) {
    for (std::size_t j = i + 1; j < chains_.size(); ++j) {
      if (chains_[j].event.start < chains_[i].end && (chains_[i].rotates || chains_[j].rotates)) {
        throw std::invalid_argument(
            "the <begin> at line " + std::to_string(chains_[j].event.line) +
            " starts while the motion begun at line " + std::to_string(chains_[i].event.line) +
            " is still running, and one of them rotates: simultaneous rotations are "
            "not supported yet");
      }
    }
  }
}

int ObjectMotion::index_of(int id) const {
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    if (segments_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

bool ObjectMotion::displaces() const {
  return std::any_of(segments_.begin(), segments_.end(),
                     [](const MotionSegment& s) { return s.displaces(); });
}

std::optional<ObjectMotion::Piece> ObjectMotion::next_piece(const MotionEvent& e, Cursor& c) const {
  if (c.done || c.segment < 0) {
    c.done = true;
    return std::nullopt;
  }
  const MotionSegment& s = segments_[static_cast<std::size_t>(c.segment)];
  if (e.finish >= 0 && e.finish < c.start) {  // the event's finish came before this segment
    c.done = true;
    return std::nullopt;
  }
  Piece p;
  p.segment = c.segment;
  p.start = c.start;
  p.before = c.before;
  p.flash = s.duration < 0;
  double end = p.flash ? c.start : c.start + s.duration;
  bool cut = false;
  if (e.finish >= 0 && e.finish < end) {
    end = e.finish;
    cut = true;
  }
  p.end = end;
  p.length = p.flash ? -s.duration : end - c.start;
  // The state a segment starts from (DualSPHysics resets it, then takes its own values or,
  // without <velini>/<phase>, the previous segment's).
  const State& prev = c.state;
  State& st = p.initial;
  switch (s.kind) {
    case SegmentKind::kRect:
      st.vel = s.vel;
      break;
    case SegmentKind::kRectAce:
      st.vel = s.vel_prev ? prev.vel : s.vel;
      break;
    case SegmentKind::kRot:
      st.ang_vel = s.ang_vel;
      break;
    case SegmentKind::kRotAce:
      st.ang_vel = s.vel_prev ? prev.ang_vel : s.ang_vel;
      break;
    case SegmentKind::kRectSinu:
      st.phase = s.phase_prev ? prev.phase : s.phase;
      break;
    case SegmentKind::kRotSinu:
      st.phase1 = s.phase_prev ? prev.phase1 : s.phase.x;
      break;
    case SegmentKind::kWait:
    case SegmentKind::kNull:
    case SegmentKind::kRectFile:
    case SegmentKind::kRotFile:
      break;
  }
  c.before = local_transform(p, p.length) * p.before;
  if (cut || s.next == 0) {
    c.done = true;
  } else {
    c.state = end_state(p);
    if (!p.flash) c.start += s.duration;
    c.segment = index_of(s.next);
  }
  return p;
}

ObjectMotion::State ObjectMotion::end_state(const Piece& p) const {
  const MotionSegment& s = segments_[static_cast<std::size_t>(p.segment)];
  State st = p.initial;
  const double tau = p.length;
  switch (s.kind) {
    case SegmentKind::kRectAce:
      st.vel = st.vel + s.ace * tau;
      break;
    case SegmentKind::kRotAce:
      st.ang_vel += s.ang_ace * tau;
      break;
    case SegmentKind::kRectSinu:
      for (int i = 0; i < 3; ++i) {
        if (s.ampl[i] != 0)
          st.phase[i] += kTwoPi * s.freq[i] * tau;  // DualSPHysics: only moving axes
      }
      break;
    case SegmentKind::kRotSinu:
      st.phase1 += kTwoPi * s.freq.x * tau;
      break;
    default:
      break;
  }
  return st;
}

RigidTransform ObjectMotion::local_transform(const Piece& p, double tau) const {
  const MotionSegment& s = segments_[static_cast<std::size_t>(p.segment)];
  const State& st = p.initial;
  switch (s.kind) {
    case SegmentKind::kWait:
    case SegmentKind::kNull:
      return RigidTransform::identity();
    case SegmentKind::kRect:
      return RigidTransform::translation(st.vel * tau);
    case SegmentKind::kRectAce:
      return RigidTransform::translation(st.vel * tau + s.ace * (0.5 * tau * tau));
    case SegmentKind::kRectSinu: {
      Vec3 d{};
      for (int i = 0; i < 3; ++i) {
        if (s.ampl[i] != 0)
          d[i] = s.ampl[i] *
                 (std::sin(st.phase[i] + kTwoPi * s.freq[i] * tau) - std::sin(st.phase[i]));
      }
      return RigidTransform::translation(d);
    }
    case SegmentKind::kRectFile:
      return RigidTransform::translation(s.table->at(tau) - s.table->value.front());
    case SegmentKind::kRot:
    case SegmentKind::kRotAce:
    case SegmentKind::kRotSinu:
    case SegmentKind::kRotFile: {
      double angle = 0;
      if (s.kind == SegmentKind::kRotFile) angle = s.table->at(tau).x - s.table->value.front().x;
      if (s.kind == SegmentKind::kRot) angle = st.ang_vel * tau;
      if (s.kind == SegmentKind::kRotAce) angle = st.ang_vel * tau + 0.5 * s.ang_ace * tau * tau;
      if (s.kind == SegmentKind::kRotSinu) {
        angle = s.ampl.x * (std::sin(st.phase1 + kTwoPi * s.freq.x * tau) - std::sin(st.phase1));
      }
      // DualSPHysics turns by the right-hand rule about axisp2 -> axisp1.
      return RigidTransform::rotation(s.axis_p1, unit(s.axis_p2 - s.axis_p1), -angle);
    }
  }
  return RigidTransform::identity();
}

RigidVelocity ObjectMotion::local_velocity(const Piece& p, double tau) const {
  const MotionSegment& s = segments_[static_cast<std::size_t>(p.segment)];
  const State& st = p.initial;
  RigidVelocity v;
  switch (s.kind) {
    case SegmentKind::kWait:
    case SegmentKind::kNull:
      break;
    case SegmentKind::kRect:
      v.linear = st.vel;
      break;
    case SegmentKind::kRectAce:
      v.linear = st.vel + s.ace * tau;
      break;
    case SegmentKind::kRectSinu:
      for (int i = 0; i < 3; ++i) {
        if (s.ampl[i] != 0) {
          v.linear[i] =
              s.ampl[i] * kTwoPi * s.freq[i] * std::cos(st.phase[i] + kTwoPi * s.freq[i] * tau);
        }
      }
      break;
    case SegmentKind::kRectFile:
      v.linear = s.table->slope(tau);
      break;
    case SegmentKind::kRot:
    case SegmentKind::kRotAce:
    case SegmentKind::kRotSinu:
    case SegmentKind::kRotFile: {
      double rate = st.ang_vel;
      if (s.kind == SegmentKind::kRotFile) rate = s.table->slope(tau).x;
      if (s.kind == SegmentKind::kRotAce) rate = st.ang_vel + s.ang_ace * tau;
      if (s.kind == SegmentKind::kRotSinu) {
        rate = s.ampl.x * kTwoPi * s.freq.x * std::cos(st.phase1 + kTwoPi * s.freq.x * tau);
      }
      v.omega = unit(s.axis_p2 - s.axis_p1) * -rate;
      v.centre = s.axis_p1;
      break;
    }
  }
  return v;
}

std::optional<ObjectMotion::Piece> ObjectMotion::piece_at(const Chain& ch, double t,
                                                          bool inclusive) const {
  auto before_t = [&](double start) { return inclusive ? start <= t : start < t; };
  std::optional<Piece> found;
  // Last stored piece that began before t (pieces are in time order).
  const auto it = std::partition_point(ch.pieces.begin(), ch.pieces.end(),
                                       [&](const Piece& p) { return before_t(p.start); });
  if (it != ch.pieces.begin()) found = *(it - 1);
  if (!ch.resume.done && (ch.pieces.empty() || t >= ch.pieces.back().end)) {
    Cursor c = ch.resume;  // beyond the stored pieces: walk on without storing
    while (const std::optional<Piece> q = next_piece(ch.event, c)) {
      if (!before_t(q->start)) break;
      found = q;
    }
  }
  return found;
}

RigidTransform ObjectMotion::chain_transform(const Chain& ch, double t) const {
  const std::optional<Piece> p = piece_at(ch, t, false);
  if (!p) return RigidTransform::identity();
  const double tau = p->flash ? p->length : std::min(t - p->start, p->length);
  return local_transform(*p, tau) * p->before;
}

RigidVelocity ObjectMotion::chain_velocity(const Chain& ch, double t) const {
  const std::optional<Piece> p = piece_at(ch, t, true);
  if (!p || p->flash || t >= p->end) return {};
  return local_velocity(*p, t - p->start);
}

RigidTransform ObjectMotion::transform(double t) const {
  RigidTransform total;
  for (const Chain& ch : chains_) total = chain_transform(ch, t) * total;
  return total;
}

RigidVelocity ObjectMotion::velocity(double t) const {
  RigidVelocity v;
  for (const Chain& ch : chains_) {
    const RigidVelocity c = chain_velocity(ch, t);
    if (!c.is_zero()) v = v + c;
  }
  return v;
}

std::string ObjectMotion::describe() const {
  std::string kinds;
  for (const MotionSegment& s : segments_) {
    const std::string k = kind_name(s.kind);
    if (kinds.find(k) == std::string::npos) kinds += (kinds.empty() ? "" : ", ") + k;
  }
  std::string starts;
  for (const Chain& ch : chains_) {
    starts += (starts.empty() ? "" : ", ") + format_double(ch.event.start);
  }
  return "mkbound " + std::to_string(mkbound_) + ": <objreal> with " +
         std::to_string(segments_.size()) + " segment(s) (" + kinds +
         "), started at t = " + (starts.empty() ? "never" : starts) + " s";
}

}  // namespace sph::solver
