#pragma once
/// Which fluid of the previous time step a fluid component of the current step covers, cell by
/// cell: the measure of the fluid that a current active cell (K, k) shares with each previous
/// active cell (K, k') of the same background cell K. It tells which previous component a current
/// one continues when a body moves across K, so that the copies of a vertex can be matched by
/// geometry rather than by number (the numbering of the copies depends on the order of the cells,
/// not on the side of a wall they lie on).
///
/// The measures are exact where one side is a whole cell (the other side's fluid measure) or where
/// the previous cut is unrefined (the current pieces clipped by the previous linear interpolant of
/// the vertex values, which is what the previous cut clipped K by). Where the previous cut was
/// refined, its fluid is piecewise linear on leaves that the cut does not keep, and the measure is
/// that of the degree-2 quadrature points of the current pieces found inside previous pieces: exact
/// for pieces wholly inside or outside, off by a fraction of a leaf's measure otherwise.
#include "cut/fluid_domain.hpp"
#include "cut/piece_locator.hpp"
#include "cut/simplex_cut.hpp"

#include <span>
#include <vector>

namespace wmbp::cut {

/// A previous active cell and the measure of the fluid it shares with a current one [m^dim].
struct SharedFluid {
  ActiveIndex previous;
  double measure;
};

template <int dim>
class FluidOverlap {
 public:
  /// The two domains, on the same mesh, must outlive this object and not change while it is used.
  /// Throws std::invalid_argument if they lie on different meshes.
  FluidOverlap(const FluidDomain<dim>& previous, const FluidDomain<dim>& current);

  /// The previous active cells of the background cell of `current` that share fluid of positive
  /// measure with it, by ascending component. Valid until the next call.
  std::span<const SharedFluid> shared_with(ActiveIndex current);

 private:
  /// Measure of the current component's pieces on the fluid side of the previous interpolant.
  double clipped_by_previous_interpolant(Index cell, ComponentId component);
  /// Adds to shared_ the sampled measures of the previous components of a refined previous cut.
  void sample_previous_pieces(Index cell, ComponentId component);
  void add(Index cell, ComponentId previous_component, double measure);

  const FluidDomain<dim>* previous_;
  const FluidDomain<dim>* current_;
  CellCutter<dim> clipper_;
  CellCut<dim> clipped_;
  PieceLocator<dim> locator_;
  /// The background cell whose previous pieces locator_ holds.
  Index located_cell_ = mesh::no_index;
  std::vector<double> sampled_;
  std::vector<SharedFluid> shared_;
};

extern template class FluidOverlap<2>;
extern template class FluidOverlap<3>;

}  // namespace wmbp::cut
