#pragma once
// <shapeout>: the boundary geometry as VTK XML poly data (.vtp), one cell data array "mk".

#include <string>
#include <vector>

#include "gencase/mainlist.hpp"
#include "io/particle_arrays.hpp"

namespace sph::gencase {

/// Writes the shapes' surfaces (`dp`: the versions grown by dp/2) to `path` atomically.
void write_shapes_vtp(const std::string& path, const std::vector<ShapeRecord>& shapes, bool dp);

/// mDBC: the boundary particles with a normal as points with point data "normal" (vector,
/// particle to ghost node), "mk" and "id", for inspection in ParaView (Glyph filter), written
/// to `path` atomically.
void write_normals_vtp(const std::string& path, const ParticleArrays& a);

}  // namespace sph::gencase
