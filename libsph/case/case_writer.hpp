#pragma once
// Writes the run directory's case.xml: the input document with every constant and the
// simulation domain made explicit, so a run is reproducible from the directory alone.

#include <array>
#include <string>

#include "case/case_def.hpp"
#include "case/xml_doc.hpp"

namespace sph {

/// Makes the document explicit: hswl, speedsystem, speedsound, h, b, massbound and massfluid
/// get their resolved values (auto="false"), constants and parameters left out get their
/// default written in, and the simulation domain becomes numbers. What was written is kept.
void resolve_into_document(XmlDoc& doc, const CaseDef& c, const ResolvedConstants& constants,
                           const std::array<Vec3, 2>& domain);

/// The simulation domain (DualSPHysics): "default" is the particles' bounds [lower, upper]
/// padded by 0.05 h; offsets and percentages (of the padded extent) widen it per
/// <simulationdomain>. In 2D the y settings are ignored.
std::array<Vec3, 2> resolve_domain(const SimulationDomain& domain, Vec3 lower, Vec3 upper, double h,
                                   int dim);

}  // namespace sph
