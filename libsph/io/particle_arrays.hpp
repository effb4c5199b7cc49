#pragma once
// Particles as stored in run-directory files: one row per particle, structure of arrays.

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace sph {

/// Particle type codes as stored in the `type` dataset.
enum class ParticleType : std::uint8_t { kFixed = 0, kMoving = 1, kFloating = 2, kFluid = 3 };
inline constexpr int kParticleTypeCount = 4;
const char* particle_type_name(ParticleType t);

/// The element types of the datasets a particle file may hold beyond its columns.
enum class ElementType { kF64, kF32, kU64, kU32, kU16, kU8 };

/// The ElementType of a C++ element type.
template <class T>
constexpr ElementType element_type_of() {
  if constexpr (std::is_same_v<T, double>) return ElementType::kF64;
  if constexpr (std::is_same_v<T, float>) return ElementType::kF32;
  if constexpr (std::is_same_v<T, std::uint64_t>) return ElementType::kU64;
  if constexpr (std::is_same_v<T, std::uint32_t>) return ElementType::kU32;
  if constexpr (std::is_same_v<T, std::uint16_t>) return ElementType::kU16;
  if constexpr (std::is_same_v<T, std::uint8_t>) return ElementType::kU8;
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, float> ||
                    std::is_same_v<T, std::uint64_t> || std::is_same_v<T, std::uint32_t> ||
                    std::is_same_v<T, std::uint16_t> || std::is_same_v<T, std::uint8_t>,
                "no ElementType for this type");
}

/// Root attributes of a particle file (docs/FORMATS.md).
struct ParticleFileHeader {
  static constexpr int kFormatVersion = 1;
  int format_version = kFormatVersion;
  int dim = 3;
  double dp = 0;
  double h = 0;
  double time = 0;
  std::int64_t step = 0;
  std::array<std::uint64_t, kParticleTypeCount> counts{};  ///< global counts per ParticleType
  std::string kernel = "wendland";                         ///< "wendland" or "cubic"
  double rho0 = 1000;
  double cs = 0;
  double gamma = 7;
  double b = 0;
  double mass_bound = 0;
  double mass_fluid = 0;

  std::uint64_t total() const { return counts[0] + counts[1] + counts[2] + counts[3]; }
};

/// A set of particle rows in memory (a whole file, or one rank's slab of it).
struct ParticleArrays {
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> type;  ///< ParticleType codes
  std::vector<std::uint16_t> mk;
  std::vector<double> pos;  ///< x0 y0 z0 x1 y1 z1 ...
  std::vector<float> vel;   ///< 3 per particle
  std::vector<float> rho;
  /// Optional (empty when the file has none): mDBC's normal of each particle, 3 per particle,
  /// the vector from a boundary particle to its ghost node (twice its distance to the boundary
  /// surface, pointing into the fluid); zero for fluid particles and for boundary particles
  /// that no fluid can reach. resize() and reserve() leave it alone.
  std::vector<float> normal;

  std::size_t size() const { return id.size(); }
  void resize(std::size_t n);
  void reserve(std::size_t n);
};

}  // namespace sph
