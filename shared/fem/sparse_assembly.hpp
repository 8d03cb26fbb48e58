#pragma once
/// Assembly into Eigen sparse matrices with a pattern built once: a time step refills the values
/// of the same pattern (setZero, then add local matrices) without allocating or sorting.
#include "fem/dof_map.hpp"

#include <Eigen/SparseCore>

#include <span>
#include <vector>

namespace wmbp::fem {

/// Collects groups of dofs that couple with each other (the dofs of a cell, or of the two cells
/// of a facet) and builds the structurally symmetric sparsity pattern in O(nnz).
class SparsityBuilder {
 public:
  explicit SparsityBuilder(Index n_dofs) : n_dofs_(n_dofs) {}

  /// Every dof of the list couples with every other one.
  void couple(std::span<const Index> dofs);

  /// The pattern as a compressed column-major matrix of explicit zeros, rows sorted in each column.
  Eigen::SparseMatrix<double> build() const;

 private:
  Index n_dofs_;
  std::vector<Index> dofs_;
  std::vector<std::size_t> offsets_{0};
};

/// Couples the dofs of each cell, all components of the layout with each other.
template <int dim>
void couple_cells(SparsityBuilder& pattern, const DofMap<dim>& dofs, const BlockLayout& layout);

/// Couples the dofs of the two cells of each listed interior facet (jump terms such as continuous
/// interior and ghost penalty, thesis Eqs. 3.32-3.33); boundary facets in the list are skipped.
template <int dim>
void couple_facet_neighbours(SparsityBuilder& pattern, const DofMap<dim>& dofs,
                             std::span<const Index> facets, const BlockLayout& layout);

/// Adds local matrices into a matrix with a fixed compressed pattern. The local rows are visited in
/// ascending order, so each column of the pattern is walked once, forward, to find all of them
/// (rather than a binary search per entry: the scatter was a fifth of a pump step). Adding outside
/// the pattern throws std::logic_error.
class MatrixAssembler {
 public:
  explicit MatrixAssembler(Eigen::SparseMatrix<double>& matrix);

  /// matrix(rows[i], cols[j]) += local(i, j).
  void add(std::span<const Index> rows, std::span<const Index> cols, const Eigen::Ref<const Eigen::MatrixXd>& local);
  /// matrix(dofs[i], dofs[j]) += local(i, j).
  void add(std::span<const Index> dofs, const Eigen::Ref<const Eigen::MatrixXd>& local) { add(dofs, dofs, local); }

  /// Appends where the entries (rows[i], cols[j]) lie in the matrix's value array, at
  /// positions[start + j * rows.size() + i]: a pass that adds at the same rows again, into a matrix
  /// of the same pattern, can then use add_at and skip the search.
  void append_positions(std::span<const Index> rows, std::span<const Index> cols, std::vector<Index>& positions);
  /// value[positions[j * local.rows() + i]] += local(i, j), positions from append_positions.
  void add_at(std::span<const Index> positions, const Eigen::Ref<const Eigen::MatrixXd>& local);

 private:
  template <class Visit>
  void for_each_position(std::span<const Index> rows, std::span<const Index> cols, Visit&& visit);

  Eigen::SparseMatrix<double>* matrix_;
  std::vector<int> row_order_;  // local row indices by ascending global row (scratch)
};

/// global(dofs[i]) += local(i).
void add_local_vector(Eigen::VectorXd& global, std::span<const Index> dofs, const Eigen::Ref<const Eigen::VectorXd>& local);

/// Strong Dirichlet conditions u(dofs[k]) = values[k] by row and column elimination: the known
/// values are moved to the right-hand side, the rows and columns of the constrained dofs are
/// zeroed except the diagonal (kept, or 1 if it is zero) and rhs(d) = A(d,d) values[k]. A symmetric
/// matrix stays symmetric. The pattern is kept (eliminated entries become explicit zeros) so the
/// matrix can be refilled. Needs a structurally symmetric pattern (SparsityBuilder's).
void apply_dirichlet(Eigen::SparseMatrix<double>& matrix, Eigen::VectorXd& rhs, std::span<const Index> dofs,
                     std::span<const double> values);

extern template void couple_cells(SparsityBuilder&, const DofMap<2>&, const BlockLayout&);
extern template void couple_cells(SparsityBuilder&, const DofMap<3>&, const BlockLayout&);
extern template void couple_facet_neighbours(SparsityBuilder&, const DofMap<2>&, std::span<const Index>, const BlockLayout&);
extern template void couple_facet_neighbours(SparsityBuilder&, const DofMap<3>&, std::span<const Index>, const BlockLayout&);

}  // namespace wmbp::fem
