#pragma once
// gencase's whole job: a case XML becomes a run directory.

#include <string>
#include <vector>

#include "case/case_def.hpp"
#include "gencase/floating_bodies.hpp"
#include "gencase/normals.hpp"
#include "gencase/particles.hpp"

namespace sph::gencase {

struct GenerateReport {
  CaseDef case_def;
  ResolvedConstants constants;
  std::vector<MkBlock> blocks;
  std::array<std::uint64_t, kParticleTypeCount> counts{};
  std::array<Vec3, 2> domain{};
  std::uint64_t lattice_nodes = 0;
  std::vector<std::string> warnings;
  std::vector<std::string> files;  ///< written, relative to the run directory
  double seconds = 0;
  std::uint64_t particle_bytes = 0;  ///< size of the particle arrays
  bool mdbc = false;  ///< Boundary 2 or DEM contact: normals computed (below) and written
  NormalsReport normals;
  std::vector<FloatingBody> floatings;  ///< one per <floating>, measured from its particles
};

/// Reads `case_path`, draws it, and writes `outdir`/case.xml, `outdir`/initial.h5 and
/// `outdir`/geometry/*.vtp. Each output appears only when complete; on an error nothing new
/// is left under a final name.
GenerateReport generate_case(const std::string& case_path, const std::string& outdir);

/// The human-readable summary gencase prints.
std::string format_report(const GenerateReport& r);

}  // namespace sph::gencase
