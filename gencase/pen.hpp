#pragma once
// What the next shape draws (set by setmkfluid/setmkbound/setmkvoid, setdrawmode and the
// transformation commands), and what a drawing did.

#include <cstdint>
#include <string>

#include "gencase/node_grid.hpp"
#include "gencase/transform.hpp"

namespace sph::gencase {

enum class DrawMode { kFull, kSolid, kFace };

enum class PenKind { kNone, kFluid, kBound, kVoid };

struct Pen {
  PenKind kind = PenKind::kNone;
  int mk_local = 0;            ///< mkfluid or mkbound as written in the XML
  NodeCode code = kEmptyNode;  ///< the stored mk (DualSPHysics numbering), 0 for void
  DrawMode mode = DrawMode::kFull;
  Transform transform;
};

/// What one drawing command did, for the summary and the checks.
struct DrawResult {
  std::uint64_t nodes = 0;  ///< nodes written
  bool clipped = false;     ///< part of the shape lies outside the domain
  bool outside = false;     ///< the whole shape lies outside the domain
};

}  // namespace sph::gencase
