#pragma once
/// Carrying P1 XFEM fields from the fluid domain of one time step to that of the next (thesis
/// §3.4.2, Eq. 3.39): when a body moves, the dof map changes, and the previous velocity u^n, known on
/// Ω^{f,n}, is needed on Ω^{f,n+1} for the time derivative and the convection of step n+1.
///
///   Π^n u^n(x) = u^n(x)     where x was fluid before and is fluid now,
///              = E^n(u^n)(x) where x is newly uncovered (natural extension),
///              undefined    where x is covered now.
///
/// Each dof of the current domain gets its value in one of three ways.
///   kept      The previous copy of the same vertex that continues the same fluid keeps its value.
///             Copies are matched by geometry, not by number: the fluid of each current active cell
///             (K, k) is intersected with that of the previous active cells (K, k') of the same
///             background cell (FluidOverlap), each intersection votes with its measure for the
///             previous copy that (K, k') uses at the vertex, and the copy with the largest vote
///             wins. On P1 this is Eq. (3.39) itself: a previous active cell's polynomial on the
///             whole background cell (kept meaningful outside its fluid by the ghost penalty) is
///             u^n on its fluid part and its natural extension on the rest.
///   extended  A dof without a vote (its vertex was hidden, or its side of a wall is new to it)
///             takes the natural extension E^n: the previous polynomial of the old active cell that
///             gave a neighbouring kept dof its value (a neighbour: a dof sharing a current active
///             cell, hence on the same side of every wall), evaluated at the dof's vertex; of
///             several such cells, the one whose centroid is nearest to the vertex.
///   extrapolated  The same, over two or more layers of dofs: no kept dof is a neighbour, because
///             the body moved by more than about a cell in one step. The polynomial is carried
///             further (still exact for linear fields, less accurate for others); the count tells
///             that the time step is too large for the motion.
/// Hidden dofs of the current domain are 0; previous dofs that no current dof keeps are dropped
/// (the fluid there was covered). A dof that no layer reaches (fluid that has no connection to the
/// previous fluid) is 0 and counted as unreached.
///
/// Vertex copies keep their side of a wall as long as no fluid point crosses it in one step, that
/// is, while the wall moves by less than its discrete thickness per step: a fluid point that a wall
/// jumps over belongs to the other side, Eq. (3.39) being pointwise. The discrete thickness is that
/// of the interpolant on the refinement leaves, thinner than the wall where a leaf straddles its
/// middle; with the default refinement (depth 3), a wall h/6 thick keeps its sides apart at steps
/// up to 0.75 of its thickness and mixes them from 0.8 on, which statistics().contested reports.
///
/// The transfer is planned once per step and applied to every field on the same dof maps (velocity,
/// pressure, the older velocity of BDF2). Sample use in a time step (two domains, swapped):
///   std::swap(previous, current);
///   bodies.set_time(t_next);
///   current.update(bodies);
///   transfer.plan(previous, current);
///   u_old = transfer.carry(u_old, dim);     // fem::BlockLayout{previous.n_dofs(), dim}
#include "cut/fluid_domain.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace wmbp::cut {

/// How a dof of the current domain got its value.
enum class DofOrigin : std::uint8_t {
  kept,          ///< the value of the previous copy of its vertex in the same fluid
  extended,      ///< natural extension from a neighbouring kept dof's previous cell (Eq. 3.39)
  extrapolated,  ///< the same carried over two or more layers (the body moved more than a cell)
  unreached,     ///< no path through the current fluid to the previous fluid: 0
  hidden,        ///< a hidden dof of the current domain: 0
};

/// What a transfer did, for the time-step diagnostics. Counts of dofs.
struct TransferStatistics {
  Index kept = 0;
  Index extended = 0;
  Index extrapolated = 0;
  Index unreached = 0;
  Index hidden = 0;
  /// Previous dofs (not hidden) whose value no current dof keeps: covered by a body, or a copy
  /// whose fluid merged into another's.
  Index dropped = 0;
  /// Layers of dofs the extension went through (0: nothing to extend; >= 2: extrapolation).
  int layers = 0;
  /// Kept dofs whose fluid overlaps the fluid of several previous copies of their vertex (the
  /// largest overlap wins): copies merging around the end of a wall, or a wall that moved by more
  /// than its discrete thickness in one step and so carried fluid points from one side to the
  /// other. 0 while a wall without ends moves by less than its thickness per step.
  Index contested = 0;
};

template <int dim>
class FieldTransfer {
 public:
  /// Plans the transfer from `previous` to `current`, two fluid domains on the same mesh (throws
  /// std::invalid_argument otherwise). Neither needs to outlive the call. Reuses its memory.
  void plan(const FluidDomain<dim>& previous, const FluidDomain<dim>& current);

  Index n_previous_dofs() const { return n_previous_dofs_; }
  Index n_current_dofs() const { return static_cast<Index>(origin_.size()); }
  const TransferStatistics& statistics() const { return statistics_; }
  DofOrigin origin(Index current_dof) const { return origin_[current_dof]; }

  /// The field on the current dofs from the field on the previous ones. Both in fem::BlockLayout
  /// with `components` blocks (component-major: component c of dof i at c * n_dofs + i), e.g. dim
  /// for the velocity, 1 for the pressure. Throws std::invalid_argument for wrong sizes.
  void carry(std::span<const double> previous_field, int components, std::span<double> current_field) const;
  Eigen::VectorXd carry(const Eigen::VectorXd& previous_field, int components) const;

 private:
  /// A previous copy proposed for a current dof, with the measure of fluid behind the proposal.
  struct Vote {
    Index current_dof;
    Index previous_dof;
    double weight;
    ActiveIndex previous_cell;
  };
  /// The leading proposal of a dof: votes for the same copy are summed; the previous active cell
  /// with the largest single vote is the one whose polynomial the dof's neighbours extend.
  struct Candidate {
    Index previous_dof = mesh::no_index;
    double weight = 0.0;
    ActiveIndex previous_cell = mesh::no_index;
    double cell_weight = 0.0;
  };

  void collect_votes(const FluidDomain<dim>& previous, const FluidDomain<dim>& current);
  void vote(const Vote& proposal);
  void settle_contested_votes();
  void keep_voted_copies(const FluidDomain<dim>& current);
  /// Returns the number of layers.
  int extend_layer_by_layer(const FluidDomain<dim>& previous, const FluidDomain<dim>& current);
  void write_rows(const FluidDomain<dim>& previous, const FluidDomain<dim>& current);
  void tally_statistics(const FluidDomain<dim>& previous, int layers);

  Index n_previous_dofs_ = 0;
  std::vector<Candidate> candidates_;
  /// Votes for another copy than a dof's leading candidate (rare: a wall's end, a merging split).
  std::vector<Vote> contested_;
  std::vector<DofOrigin> origin_;
  /// The previous active cell whose polynomial gives each current dof its value.
  std::vector<ActiveIndex> source_cell_;
  /// Layer in which each current dof got its value (0 kept), -1 while it has none.
  std::vector<int> layer_;
  /// (dof, current active cell using it) for the dofs still without a value, by dof.
  std::vector<std::pair<Index, ActiveIndex>> pending_;
  /// The transfer as a sparse matrix in compressed rows: current dof i = Σ weights · previous dofs.
  std::vector<Index> row_begin_;
  std::vector<Index> columns_;
  std::vector<double> weights_;
  TransferStatistics statistics_;
};

extern template class FieldTransfer<2>;
extern template class FieldTransfer<3>;

}  // namespace wmbp::cut
