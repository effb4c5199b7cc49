#pragma once
// The motion of one <objreal>: DualSPHysics motion segments (wait, mvrect, mvrectace, mvrot,
// mvrotace, mvrectsinu, mvrotsinu, mvrectfile, mvrotfile, mvnull) chained by `next` and
// started by <begin> events, evaluated in closed form as T(t) so that a step needs no state
// beyond the time.
//
// Semantics (DualSPHysics JMotion, read from its source):
// - <begin mov start [finish]> starts segment `mov` at `start`; `finish` (optional) stops the
//   whole chain it started at that time.
// - A segment lasts `duration` seconds, then its `next` (if any) starts. A negative duration is
//   an instantaneous segment: the displacement of |duration| seconds of that movement is applied
//   at once (DualSPHysics's "flash"; it is not "forever": a never-ending motion is a loop
//   through `next`).
// - mvrectace/mvrotace without <velini> start from the velocity the previous segment ended with
//   (mvrect's, or an accelerated segment's final velocity; 0 after any other kind); the
//   sinusoidal kinds without <phase> continue the previous sinusoid's phase in the same way.
// - Sinusoids displace by A (sin(phase + 2 pi f tau) - sin(phase)): they start where the body is.
// - The file kinds read a table of time against position (mvrectfile) or angle (mvrotfile)
//   whose time is the segment's own (tau), interpolated linearly and applied relative to the
//   table's first row; before its first time and after its last the body holds there.
// - Rotations turn by the right-hand rule about the direction axisp2 -> axisp1 (that is,
//   clockwise seen from axisp2): JMatrix4::MatrixRot's convention.
// - Increments are applied in time order: a later segment moves the body as the earlier ones
//   left it; rotation axes are fixed in space.

#include <memory>
#include <optional>
#include <vector>

#include "solver/motion/body_motion.hpp"

namespace sph::solver {

enum class SegmentKind {
  kWait,
  kNull,
  kRect,
  kRectAce,
  kRot,
  kRotAce,
  kRectSinu,
  kRotSinu,
  kRectFile,
  kRotFile
};

/// A motion file's table: increasing times and a value per time (mvrectfile: x y z [m];
/// mvrotfile: the angle in x [rad]).
struct MotionTable {
  std::vector<double> time;
  std::vector<Vec3> value;
  /// The value at `t` (linear; held before the first and after the last time) and the slope.
  Vec3 at(double t) const;
  Vec3 slope(double t) const;
};

/// One motion segment as read from case.xml, in SI units (angles in radians).
struct MotionSegment {
  int id = 0;
  int next = 0;  ///< 0: none
  int line = 0;  ///< in case.xml, for messages
  SegmentKind kind = SegmentKind::kWait;
  double duration = 0;                       ///< s; < 0: instantaneous (see above)
  Vec3 vel{};                                ///< mvrect vel, mvrectace velini [m/s]
  Vec3 ace{};                                ///< mvrectace [m/s^2]
  bool vel_prev = false;                     ///< accelerated kinds without <velini>
  Vec3 freq{};                               ///< mvrectsinu per axis [Hz]; mvrotsinu uses freq.x
  Vec3 ampl{};                               ///< mvrectsinu [m]; mvrotsinu ampl.x [rad]
  Vec3 phase{};                              ///< [rad]; mvrotsinu uses phase.x
  bool phase_prev = false;                   ///< sinusoidal kinds without <phase>
  double ang_vel = 0;                        ///< mvrot vel, mvrotace velini [rad/s]
  double ang_ace = 0;                        ///< mvrotace [rad/s^2]
  Vec3 axis_p1{}, axis_p2{};                 ///< rotation axis points
  std::shared_ptr<const MotionTable> table;  ///< the file kinds

  bool is_rotation() const {
    return kind == SegmentKind::kRot || kind == SegmentKind::kRotAce ||
           kind == SegmentKind::kRotSinu || kind == SegmentKind::kRotFile;
  }
  bool displaces() const { return kind != SegmentKind::kWait && kind != SegmentKind::kNull; }
};

/// A <begin>: segment `mov` starts at `start`; `finish` < 0 means no finish.
struct MotionEvent {
  int mov = 0;
  double start = 0;
  double finish = -1;
  int line = 0;
};

class ObjectMotion : public BodyMotion {
 public:
  /// Checks the chains (a loop without duration, events that overlap with rotations) and
  /// precomputes the segments up to `horizon` seconds (later times are walked to on demand).
  /// Segment references must already be valid (the reader checks them). Throws
  /// std::invalid_argument with a message on an inconsistent chain; the reader turns it into an
  /// InputError.
  ObjectMotion(int mkbound, std::vector<MotionSegment> segments, std::vector<MotionEvent> events,
               double horizon);

  RigidTransform transform(double t) const override;
  RigidVelocity velocity(double t) const override;
  std::string describe() const override;

  int mkbound() const { return mkbound_; }
  /// False when no segment displaces the body (only mvnull and wait).
  bool displaces() const;

 private:
  struct State {  // what a segment hands to the next (DualSPHysics's active-movement state)
    Vec3 vel{};
    double ang_vel = 0;
    Vec3 phase{};
    double phase1 = 0;
  };
  struct Piece {        // one segment instance in time
    int segment = 0;    ///< index into segments_
    double start = 0;   ///< when it begins
    double end = 0;     ///< when it ends (== start for an instantaneous one)
    double length = 0;  ///< movement time it covers (|duration| when instantaneous)
    bool flash = false;
    State initial;
    RigidTransform before;  ///< the chain's transform when the piece begins
  };
  struct Cursor {  // where a chain continues after its last stored piece
    bool done = true;
    int segment = 0;
    double start = 0;
    State state;
    RigidTransform before;
  };
  struct Chain {
    MotionEvent event;
    std::vector<Piece> pieces;
    Cursor resume;
    double end = 0;  ///< when the chain stops (infinity for an open loop)
    bool rotates = false;
  };

  int index_of(int id) const;
  /// The next piece of a chain from `c`, advancing `c`; nullopt when the chain is over.
  std::optional<Piece> next_piece(const MotionEvent& e, Cursor& c) const;
  RigidTransform local_transform(const Piece& p, double tau) const;
  RigidVelocity local_velocity(const Piece& p, double tau) const;
  State end_state(const Piece& p) const;
  RigidTransform chain_transform(const Chain& ch, double t) const;
  RigidVelocity chain_velocity(const Chain& ch, double t) const;
  /// The piece of `ch` that holds time t (last with start < t, or start <= t when `inclusive`),
  /// walking past the stored pieces when needed; nullopt before the first.
  std::optional<Piece> piece_at(const Chain& ch, double t, bool inclusive) const;

  int mkbound_;
  std::vector<MotionSegment> segments_;
  std::vector<Chain> chains_;  ///< one per event, by start time
};

}  // namespace sph::solver
