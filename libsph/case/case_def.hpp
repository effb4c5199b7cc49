#pragma once
// The case model: what a DualSPHysics-style case XML says, resolved into explicit numbers.
// Every tool reads this; only gencase reads the geometry commands (it keeps the XML for that).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "case/parameters.hpp"
#include "core/vec3.hpp"

namespace sph {

/// A value that is either given in the XML or computed ("auto").
struct AutoValue {
  bool automatic = true;
  double value = 0;  ///< the given value, or the resolved one once resolve_constants ran
};

/// <constantsdef>: physical constants, as given and as resolved.
struct Constants {
  int lattice_bound = 1;
  int lattice_fluid = 1;
  Vec3 gravity{0, 0, -9.81};
  double rhop0 = 1000;
  double gamma = 7;
  double cflnumber = 0.2;
  int rhopgradient = 2;  ///< 1 rho0 everywhere, 2 hydrostatic water column, 3 from max water height
  AutoValue hswl;
  AutoValue speedsystem;
  double coefsound = 20;
  AutoValue speedsound;
  std::optional<double> coefh;  ///< exactly one of coefh, hdp
  std::optional<double> hdp;
  // Resolved (written back to case.xml; read as given when present):
  std::optional<double> h;
  std::optional<double> b;
  std::optional<double> massbound;
  std::optional<double> massfluid;
};

/// <geometry><definition>: the lattice.
struct LatticeDefinition {
  double dp = 0;
  Vec3 pointref{};
  Vec3 pointmin{};
  Vec3 pointmax{};
  int dim() const { return pointmin.y == pointmax.y ? 2 : 3; }
};

/// One coordinate of <simulationdomain>: "default", "default+0.1", "default-10%" or a number.
struct DomainValue {
  bool relative = true;  ///< to the particles' bounds
  double offset = 0;     ///< number, or fraction of the extent when percent
  bool percent = false;
  double absolute = 0;  ///< when !relative

  /// Resolves against the particles' bound `bound` on an axis of extent `extent`.
  double resolve(double bound, double extent) const {
    return relative ? bound + (percent ? offset * extent : offset) : absolute;
  }
};

struct SimulationDomain {
  std::array<DomainValue, 3> posmin{};
  std::array<DomainValue, 3> posmax{};
};

/// An <objreal ref=MKBOUND> of <motion>: which boundary mk moves (its motion is read by the
/// solver).
struct MotionObject {
  int mkbound = 0;
  int line = 0;
};

/// A floating body's imposed velocity or external load over time (<linearvel>, <angularvel>,
/// <linearforce>, <angularforce>): rows of a time and up to three components. A constant is one
/// row. Between rows each component is linear where both rows give it (otherwise absent); before
/// the first row and after the last the end row holds; two rows at one time make a jump (the
/// later one holds from that time). An absent component leaves a velocity free and adds no load.
struct FloatingSeries {
  std::vector<double> time;
  std::vector<std::array<std::optional<double>, 3>> value;
  std::string file;  ///< the CSV it was read from, as named in the XML ("" when inline)

  bool empty() const { return time.empty(); }
  std::array<std::optional<double>, 3> at(double t) const;
  /// at(t) with absent components 0 (a load).
  Vec3 load_at(double t) const;
};

/// A <floating mkbound=..> of <floatings> (DualSPHysics 5.x): a rigid body made of the particles
/// of one boundary mk, moved by the fluid (docs/CASE_XML.md, "Floating bodies"). What the XML
/// leaves out is computed by gencase from the body's particles and written into the run
/// directory's case.xml, so that the solver reads every value.
struct FloatingDef {
  int mkbound = 0;
  int line = 0;
  std::optional<double> rhopbody;  ///< the body's density (mass = rhopbody dp^dim n)
  std::optional<double> massbody;  ///< the body's mass
  std::optional<double> masspart;  ///< each particle's mass (massbody / n)
  std::optional<Vec3> center;      ///< centre of mass
  /// Inertia tensor about the centre of mass, row-major (diagonal from <inertia x y z>).
  std::optional<std::array<double, 9>> inertia;
  std::array<int, 3> translation_dof{1, 1, 1};  ///< 1: free, 0: fixed (world axes)
  std::array<int, 3> rotation_dof{1, 1, 1};
  Vec3 linearvelini{}, angularvelini{};
  /// Imposed velocities (<linearvel>, <angularvel>): a given component replaces the computed
  /// one; external forces (<linearforce>, <angularforce>) add to the fluid's.
  FloatingSeries linearvel, angularvel;
  FloatingSeries linearforce, angularforce;
  std::string property;  ///< a material of the contact model (Floating_Materials.xml)
};

/// A contact material of <casedef><properties> (DualSPHysics's Floating_Materials.xml: a
/// <propertyfile> or inline <property name> elements), for the floating bodies' DEM contact.
struct ContactMaterial {
  std::string name;
  double young = 0;        ///< Young's modulus [Pa]
  double poisson = 0;      ///< Poisson ratio
  double restitution = 0;  ///< coefficient of restitution
  double friction = 0;     ///< kinetic friction coefficient (Kfric)
  std::string file;        ///< where it was defined (a materials file or the case)
  int line = 0;
};

/// A <link mkbound=".." property=".."/> of <properties><links>.
struct MaterialLink {
  std::vector<int> mkbound;
  std::string property;
  int line = 0;
};

/// The whole case.
struct CaseDef {
  std::string path;         ///< the XML it was read from
  int mkbound_count = 240;  ///< <mkconfig boundcount>
  int mkfluid_count = 9;    ///< <mkconfig fluidcount>
  Constants constants;
  LatticeDefinition lattice;
  std::vector<MotionObject> motions;
  std::vector<FloatingDef> floatings;
  std::vector<ContactMaterial> contact_materials;
  std::vector<MaterialLink> material_links;
  Parameters parameters;
  SimulationDomain domain;

  int dim() const { return lattice.dim(); }
  bool is_moving_bound(int mkbound) const;
  /// The <floating> of boundary mk `mkbound`, or null.
  const FloatingDef* floating_of(int mkbound) const;
  /// The contact material of boundary mk `mkbound` (its floating's property, else its link),
  /// or null.
  const ContactMaterial* contact_material_of(int mkbound) const;
};

/// Physical constants fully resolved (DualSPHysics's formulas; docs/FORMATS.md).
struct ResolvedConstants {
  int dim = 3;
  double dp = 0;
  double h = 0;
  double hswl = 0;
  double speedsystem = 0;
  double cs = 0;  ///< speed of sound
  double b = 0;
  double gamma = 7;
  double rho0 = 1000;
  double massbound = 0;
  double massfluid = 0;
  double gravity_norm = 9.81;
};

/// What the particles tell the constants: the fluid's vertical extent.
struct FluidExtent {
  bool has_fluid = false;
  double fluid_top = 0;     ///< highest fluid particle z
  double fluid_bottom = 0;  ///< lowest fluid particle z
};

/// Resolves h, hswl, speed of sound, B and masses from what the case gives and what the
/// particles tell; values already given (a resolved case.xml) are kept as they are.
ResolvedConstants resolve_constants(const CaseDef& c, const FluidExtent& extent);

}  // namespace sph
