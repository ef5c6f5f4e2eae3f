#pragma once
// The optimal assignment of rows to columns (the Hungarian method, Kuhn and Munkres,
// in the shortest-augmenting-path form of Jonker and Volgenant): what the laser tracker
// pairs tracks with detections by. Exact: the smallest total cost over every assignment
// of each row to its own column.

#include <span>
#include <vector>

namespace gaplan {

// Buffers sized by the largest problem solved so far; solve() allocates nothing once
// they have grown. O(rows^2 x cols).
class Assignment {
 public:
  // cost: rows x cols, row-major, rows <= cols, every entry finite (a pair that may not
  // be made gets a cost larger than any assignment that avoids it). Writes each row's
  // column into row_to_col (resized to rows) and returns the total cost (infinite, and
  // every row -1, when rows > cols).
  double solve(std::span<const double> cost, int rows, int cols, std::vector<int>& row_to_col);
  // Sizes the buffers for problems up to rows x cols (solve() then allocates nothing).
  void reserve(int rows, int cols);

 private:
  std::vector<double> u_, v_, min_;
  std::vector<int> match_, way_;
  std::vector<char> used_;
};

}  // namespace gaplan
