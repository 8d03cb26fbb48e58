#include "fem/sparse_assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace wmbp::fem {

void SparsityBuilder::couple(std::span<const Index> dofs) {
  for (const Index d : dofs)
    if (d < 0 || d >= n_dofs_) throw std::out_of_range(fmt::format("dof {} outside [0, {})", d, n_dofs_));
  dofs_.insert(dofs_.end(), dofs.begin(), dofs.end());
  offsets_.push_back(dofs_.size());
}

Eigen::SparseMatrix<double> SparsityBuilder::build() const {
  // Groups around each dof (a CSR by counting), then the union of their dofs with a marker array.
  std::vector<std::size_t> group_start(std::size_t(n_dofs_) + 1, 0);
  for (const Index d : dofs_) ++group_start[d + 1];
  for (Index d = 0; d < n_dofs_; ++d) group_start[d + 1] += group_start[d];
  std::vector<Index> groups_of_dof(dofs_.size());
  std::vector<std::size_t> fill(group_start.begin(), group_start.end() - 1);
  for (std::size_t g = 0; g + 1 < offsets_.size(); ++g)
    for (std::size_t k = offsets_[g]; k < offsets_[g + 1]; ++k) groups_of_dof[fill[dofs_[k]]++] = static_cast<Index>(g);

  std::vector<Index> outer(std::size_t(n_dofs_) + 1, 0);
  std::vector<Index> inner;
  std::vector<Index> marker(n_dofs_, mesh::no_index);
  for (Index column = 0; column < n_dofs_; ++column) {
    const std::size_t first = inner.size();
    for (std::size_t k = group_start[column]; k < group_start[column + 1]; ++k) {
      const Index g = groups_of_dof[k];
      for (std::size_t m = offsets_[g]; m < offsets_[g + 1]; ++m)
        if (marker[dofs_[m]] != column) {
          marker[dofs_[m]] = column;
          inner.push_back(dofs_[m]);
        }
    }
    std::sort(inner.begin() + first, inner.end());
    outer[column + 1] = static_cast<Index>(inner.size());
  }

  Eigen::SparseMatrix<double> pattern(n_dofs_, n_dofs_);
  pattern.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), pattern.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), pattern.innerIndexPtr());
  std::fill_n(pattern.valuePtr(), inner.size(), 0.0);
  return pattern;
}

template <int dim>
void couple_cells(SparsityBuilder& pattern, const DofMap<dim>& dofs, const BlockLayout& layout) {
  for (Index c = 0; c < dofs.mesh().n_cells(); ++c) pattern.couple(layout.all_components(dofs.cell_dofs(c)));
}

template <int dim>
void couple_facet_neighbours(SparsityBuilder& pattern, const DofMap<dim>& dofs, std::span<const Index> facets,
                             const BlockLayout& layout) {
  std::vector<Index> joint;
  for (const Index f : facets) {
    const auto& facet = dofs.mesh().facet(f);
    if (facet.on_boundary()) continue;
    joint.clear();
    for (const Index cell : facet.cells) {
      const auto cell_dofs = dofs.cell_dofs(cell);
      joint.insert(joint.end(), cell_dofs.begin(), cell_dofs.end());
    }
    pattern.couple(layout.all_components(joint));
  }
}

MatrixAssembler::MatrixAssembler(Eigen::SparseMatrix<double>& matrix) : matrix_(&matrix) {
  if (!matrix.isCompressed()) throw std::logic_error("MatrixAssembler needs a compressed matrix");
}

/// Calls visit(i, j, position) with the position of entry (rows[i], cols[j]) in the value array:
/// the local rows sorted once, each column of the pattern walked forward once for all of them.
template <class Visit>
void MatrixAssembler::for_each_position(std::span<const Index> rows, std::span<const Index> cols, Visit&& visit) {
  const Index* outer = matrix_->outerIndexPtr();
  const Index* inner = matrix_->innerIndexPtr();
  row_order_.resize(rows.size());
  std::iota(row_order_.begin(), row_order_.end(), 0);
  std::ranges::sort(row_order_, {}, [&](int i) { return rows[i]; });
  for (std::size_t j = 0; j < cols.size(); ++j) {
    const Index* entry = inner + outer[cols[j]];
    const Index* column_end = inner + outer[cols[j] + 1];
    for (const int i : row_order_) {
      // a repeated row (shared dofs of a joint facet basis) finds the same entry again
      while (entry != column_end && *entry < rows[i]) ++entry;
      if (entry == column_end || *entry != rows[i])
        throw std::logic_error(fmt::format("entry ({}, {}) is not in the sparsity pattern", rows[i], cols[j]));
      visit(std::size_t(i), j, Index(entry - inner));
    }
  }
}

void MatrixAssembler::add(std::span<const Index> rows, std::span<const Index> cols,
                          const Eigen::Ref<const Eigen::MatrixXd>& local) {
  double* values = matrix_->valuePtr();
  for_each_position(rows, cols, [&](std::size_t i, std::size_t j, Index position) {
    values[position] += local(Eigen::Index(i), Eigen::Index(j));
  });
}

void MatrixAssembler::append_positions(std::span<const Index> rows, std::span<const Index> cols,
                                       std::vector<Index>& positions) {
  const std::size_t start = positions.size();
  positions.resize(start + rows.size() * cols.size());
  for_each_position(rows, cols, [&](std::size_t i, std::size_t j, Index position) {
    positions[start + j * rows.size() + i] = position;
  });
}

void MatrixAssembler::add_at(std::span<const Index> positions, const Eigen::Ref<const Eigen::MatrixXd>& local) {
  if (Eigen::Index(positions.size()) != local.size())
    throw std::logic_error(fmt::format("{} positions for a {}x{} local matrix", positions.size(), local.rows(), local.cols()));
  double* values = matrix_->valuePtr();
  for (Eigen::Index j = 0; j < local.cols(); ++j)
    for (Eigen::Index i = 0; i < local.rows(); ++i) values[positions[j * local.rows() + i]] += local(i, j);
}

void add_local_vector(Eigen::VectorXd& global, std::span<const Index> dofs, const Eigen::Ref<const Eigen::VectorXd>& local) {
  for (std::size_t i = 0; i < dofs.size(); ++i) global[dofs[i]] += local[Eigen::Index(i)];
}

void apply_dirichlet(Eigen::SparseMatrix<double>& matrix, Eigen::VectorXd& rhs, std::span<const Index> dofs,
                     std::span<const double> values) {
  if (dofs.size() != values.size())
    throw std::invalid_argument(fmt::format("{} Dirichlet dofs but {} values", dofs.size(), values.size()));
  std::vector<char> constrained(matrix.rows(), 0);
  Eigen::VectorXd prescribed = Eigen::VectorXd::Zero(matrix.rows());
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    constrained[dofs[k]] = 1;
    prescribed[dofs[k]] = values[k];
  }
  for (Eigen::Index column = 0; column < matrix.outerSize(); ++column)
    for (Eigen::SparseMatrix<double>::InnerIterator entry(matrix, column); entry; ++entry) {
      const Eigen::Index row = entry.row();
      if (row == column) continue;
      if (constrained[column]) {
        if (!constrained[row]) rhs[row] -= entry.value() * prescribed[column];
        entry.valueRef() = 0.0;
      } else if (constrained[row]) {
        entry.valueRef() = 0.0;
      }
    }
  for (const Index d : dofs) {
    double& diagonal = matrix.coeffRef(d, d);
    if (diagonal == 0.0) diagonal = 1.0;
    rhs[d] = diagonal * prescribed[d];
  }
  // A dof outside every coupling group has no diagonal entry; coeffRef inserted one.
  if (!matrix.isCompressed()) matrix.makeCompressed();
}

template void couple_cells(SparsityBuilder&, const DofMap<2>&, const BlockLayout&);
template void couple_cells(SparsityBuilder&, const DofMap<3>&, const BlockLayout&);
template void couple_facet_neighbours(SparsityBuilder&, const DofMap<2>&, std::span<const Index>, const BlockLayout&);
template void couple_facet_neighbours(SparsityBuilder&, const DofMap<3>&, std::span<const Index>, const BlockLayout&);

}  // namespace wmbp::fem
