#pragma once
// The dispatch point: the case's run-time options (dimension, kernel, viscosity, density
// diffusion) become one instantiation of the interaction loop behind this interface, called
// once per pass, so the loop itself holds no option tests.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "case/case_def.hpp"
#include "core/scratch_arena.hpp"
#include "neighbour/cell_list.hpp"
#include "solver/physics/interaction.hpp"
#include "solver/physics/materials.hpp"

namespace sph::solver {

class Interactor {
 public:
  virtual ~Interactor() = default;
  /// Copies the particles of `cells` (cell-list position k from state row row_of_sorted[k],
  /// or row k when it is empty) into the loop's arrays, with their pressure: once per cell
  /// list and pass, however many compute() calls follow.
  virtual void load(const ParticleState& s, const CellList& cells,
                    std::span<const std::uint32_t> row_of_sorted) = 0;
  /// Computes the targets of `rows` (see PassRows; its row_of_sorted the one given to load())
  /// over the particles of `cells` loaded last, into `out` (begin_pass() first; several calls
  /// may fill one pass).
  virtual void compute(const CellList& cells, const PassRows& rows, Derivatives& out,
                       InteractionCount* count) = 0;
  /// A whole pass over the owned rows of `s`, sorted as `cells` says (no halo).
  void compute(const ParticleState& s, const CellList& cells, Derivatives& out,
               InteractionCount* count) {
    out.begin_pass(s.owned);
    load(s, cells, {});
    compute(cells, PassRows{}, out, count);
  }
  /// Gives the loop's arrays back to their arena (the next load() takes them again): between
  /// steps they hold nothing the step needs, and the same memory serves the sort and the
  /// output meanwhile.
  virtual void release() = 0;
  /// Takes the loop's arrays from `scratch` from now on (by default from an arena of the
  /// interactor's own), so they share memory with the other phases of a step. Not while
  /// loaded (release() first); `scratch` must outlive the interactor's use of it.
  virtual void share_scratch(ScratchArena& scratch) = 0;
  virtual const PhysicsConstants& constants() const = 0;
  /// The materials the loop reads (MaterialTable::standard of the case's masses and equation
  /// of state, then what features add). Changed only between passes (not while loaded).
  MaterialTable& materials() { return materials_; }
  const MaterialTable& materials() const { return materials_; }
  std::string kernel_name, viscosity_name, diffusion_name;

 protected:
  MaterialTable materials_;
};

/// Fills the loop's arrays of `hot` from n rows of `s` (HotParticles::fill) with the
/// materials' masses and equations of state: one evaluator when all share one EOS (the
/// multiplication-only one for gamma 7), one per material otherwise. One function for every
/// instantiation of the loop.
void fill_hot(HotParticles& hot, const ParticleState& s, std::size_t n,
              std::span<const std::uint32_t> row_of_sorted, const Vec3& origin,
              const MaterialTable& materials, ScratchArena& scratch);

/// The physics constants of a case, in the loop's precision.
PhysicsConstants physics_constants(const CaseDef& c, const ResolvedConstants& k);

/// The global grid the interaction loop searches: the case's (resolved) simulation domain in
/// cells of h with two cells on each side (span 2: 5^dim cells of h hold fewer candidates than
/// 3^dim cells of 2h); in 2D the x-z plane.
CellGrid interaction_grid(const CaseDef& c, const ResolvedConstants& k);

/// Chooses the instantiation for the case.
std::unique_ptr<Interactor> make_interactor(const CaseDef& c, const ResolvedConstants& k);

}  // namespace sph::solver
