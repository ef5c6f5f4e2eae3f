#include "gaplan/world/assignment.hpp"

#include <algorithm>
#include <limits>

namespace gaplan {

void Assignment::reserve(int rows, int cols) {
  const auto n = static_cast<std::size_t>(std::max(rows, 0)) + 1;
  const auto m = static_cast<std::size_t>(std::max(cols, 0)) + 1;
  u_.reserve(n);
  v_.reserve(m);
  min_.reserve(m);
  match_.reserve(m);
  way_.reserve(m);
  used_.reserve(m);
}

double Assignment::solve(std::span<const double> cost, int rows, int cols,
                         std::vector<int>& row_to_col) {
  row_to_col.assign(static_cast<std::size_t>(rows), -1);
  if (rows <= 0) return 0.0;
  if (rows > cols) return std::numeric_limits<double>::infinity();  // no assignment exists
  const auto m = static_cast<std::size_t>(cols) + 1;
  // 1-based: row 0 and column 0 are the method's sentinels.
  u_.assign(static_cast<std::size_t>(rows) + 1, 0.0);
  v_.assign(m, 0.0);
  match_.assign(m, 0);  // the row matched to each column, 0: none
  way_.assign(m, 0);
  min_.resize(m);
  used_.resize(m);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto a = [&](int i, int j) {
    return cost[static_cast<std::size_t>(i - 1) * static_cast<std::size_t>(cols) +
                static_cast<std::size_t>(j - 1)];
  };
  for (int i = 1; i <= rows; ++i) {
    // Grow a shortest path of reduced costs from row i until it reaches a free column.
    match_[0] = i;
    std::size_t j0 = 0;
    std::fill(min_.begin(), min_.end(), kInf);
    std::fill(used_.begin(), used_.end(), 0);
    do {
      used_[j0] = 1;
      const int i0 = match_[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j < m; ++j) {
        if (used_[j]) continue;
        const double cur = a(i0, static_cast<int>(j)) - u_[static_cast<std::size_t>(i0)] - v_[j];
        if (cur < min_[j]) {
          min_[j] = cur;
          way_[j] = static_cast<int>(j0);
        }
        if (min_[j] < delta) {
          delta = min_[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j < m; ++j) {
        if (used_[j]) {
          u_[static_cast<std::size_t>(match_[j])] += delta;
          v_[j] -= delta;
        } else {
          min_[j] -= delta;
        }
      }
      j0 = j1;
    } while (match_[j0] != 0);
    do {  // flip the path
      const auto j1 = static_cast<std::size_t>(way_[j0]);
      match_[j0] = match_[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  double total = 0.0;
  for (std::size_t j = 1; j < m; ++j)
    if (match_[j] != 0) {
      row_to_col[static_cast<std::size_t>(match_[j] - 1)] = static_cast<int>(j - 1);
      total += a(match_[j], static_cast<int>(j));
    }
  return total;
}

}  // namespace gaplan
