#pragma once
// The floating bodies' mass, centre of mass and inertia from their particles, for the values
// a <floating> leaves out (docs/CASE_XML.md, "Floating bodies"), and their writing into the
// run directory's case.xml.

#include <array>
#include <cstdint>
#include <vector>

#include "case/case_def.hpp"
#include "case/xml_doc.hpp"
#include "gencase/particles.hpp"

namespace sph::gencase {

struct FloatingBody {
  int mkbound = 0;
  std::uint16_t mk = 0;  ///< stored mk
  std::uint64_t count = 0;
  double massbody = 0, masspart = 0;
  Vec3 center{};
  std::array<double, 9> inertia{};  ///< about the centre, row-major
};

/// One per <floating>, in the case's order. Mass: <massbody>, else <masspart> n, else rhopbody
/// dp^dim n; masspart = massbody / n. Centre: the particles' mean position. Inertia: each
/// particle as a cube of side dp and of mass masspart (its point term m (|r|^2 I - r r^T) plus
/// m dp^2 / 6 on the diagonal), so that a filled box gets the inertia of the solid box. Given
/// values are kept. Throws InputError (the <floating>'s line) for a body without particles
/// and for a massbody and a masspart that disagree.
std::vector<FloatingBody> measure_floating_bodies(const GeneratedParticles& p, const CaseDef& c,
                                                  double dp);

/// Writes each body's massbody, masspart, centre and inertia (<inertiafull>, unless an
/// <inertia> or <inertiafull> is given) into its <floating> of `doc`.
void write_floating_bodies(XmlDoc& doc, const std::vector<FloatingBody>& bodies);

/// Replaces each <propertyfile> of <casedef><properties> by the <property> elements of its file
/// (the case reader has checked them), so that the run directory's case.xml holds the contact
/// materials itself.
void inline_property_files(XmlDoc& doc);

}  // namespace sph::gencase
