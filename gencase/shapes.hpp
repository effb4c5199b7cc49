#pragma once
// Shapes drawn onto the node grid. Coordinates are world coordinates after the pen's
// transformation. Curved and rotated shapes are classified by a signed distance d to their
// surface (negative inside): full mode takes d <= 0, solid d <= -dp/2, face -dp/2 < d <= dp/2.
// Axis-aligned boxes snap their ends to the nearest node instead (GenCase's rule).

#include <array>
#include <vector>

#include "gencase/pen.hpp"
#include "gencase/stl_mesh.hpp"

namespace sph::gencase {

/// Box faces, as in <boxfill>: left/right = x min/max, front/back = y min/max, bottom/top = z.
enum BoxFace : unsigned {
  kFaceLeft = 1,
  kFaceRight = 2,
  kFaceFront = 4,
  kFaceBack = 8,
  kFaceBottom = 16,
  kFaceTop = 32,
  kFaceAll = 63
};

struct BoxShape {
  Vec3 point{};  ///< corner (local coordinates, before the transformation)
  Vec3 size{};   ///< may be negative along an axis
  bool solid = true;
  unsigned faces = 0;  ///< when !solid
};

struct CylinderShape {
  Vec3 p1{}, p2{};  ///< axis ends
  double radius = 0;
  bool mask_first = false;   ///< omit the cover at p1 (face mode)
  bool mask_second = false;  ///< omit the cover at p2
};

struct SphereShape {
  Vec3 centre{};
  double radius = 0;
};

DrawResult draw_box(NodeGrid& grid, const Pen& pen, const BoxShape& box);
DrawResult draw_cylinder(NodeGrid& grid, const Pen& pen, const CylinderShape& cyl);
DrawResult draw_sphere(NodeGrid& grid, const Pen& pen, const SphereShape& sphere);
/// A mesh already transformed to world coordinates; `fill` selects the inside (autofill).
DrawResult draw_mesh(NodeGrid& grid, const Pen& pen, const TriangleMesh& mesh,
                     const MeshQuery& query, bool fill);

/// The triangles of a shape's surface in world coordinates (for shapeout); `grow` moves the
/// surface outwards (dp/2 for the "dp" shape mode).
TriangleMesh box_surface(const Pen& pen, const BoxShape& box, double grow);
TriangleMesh cylinder_surface(const Pen& pen, const CylinderShape& cyl, double grow);
TriangleMesh sphere_surface(const Pen& pen, const SphereShape& sphere, double grow);

}  // namespace sph::gencase
