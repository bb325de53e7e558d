// Kuhn-Munkres (Hungarian) minimum-cost assignment for rectangular cost matrices: seed 004
// Sec. 2.2 matches the markers projected with the previous pose to the detected blobs with it
// (seed 004 ref. [17], Kuhn 1955 / Munkres 1957). The shortest-augmenting-path form with row and
// column potentials, O(rows^2 cols) for rows <= cols.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace vtr {

/// A minimum-cost assignment of an m x n cost matrix.
struct Assignment {
  /// For each row i, the column assigned to it, or -1 when m > n left the row unassigned.
  std::vector<int> row_to_col;
  /// For each column j, the row assigned to it, or -1 when n > m left the column unassigned.
  std::vector<int> col_to_row;
  /// Sum of cost(i, row_to_col[i]) over the assigned rows (units of the costs).
  double total_cost = 0.0;
};

/// Kuhn-Munkres: assigns min(m, n) rows to distinct columns so that the summed cost is minimal.
/// Every row is assigned when m <= n, every column when m > n. Ties are broken deterministically.
/// Costs may have any sign. Throws std::invalid_argument when a cost is not finite. An empty
/// matrix gives an empty assignment.
Assignment hungarian_assignment(const Eigen::MatrixXd& cost);

}  // namespace vtr
