#include "gaplan/planning/planner.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan {

void resampleAtSteps(const std::vector<Vec2>& points, double step, std::vector<Vec2>& out,
                     std::size_t max_points) {
  if (points.empty()) return;
  out.push_back(points.front());
  // A zero step would loop for ever, a NaN one would compare false everywhere.
  if (!(step > 0) || !std::isfinite(step)) return;
  // The slack of 1e-12 (absolute for steps from 1e-6 up, as it always was) shrinks with
  // smaller steps: an absolute one at or above the step emitted points without end.
  const double slack = std::min(1e-12, 1e-6 * step);
  std::size_t budget =
      std::clamp<std::size_t>(max_points, 1, kMaxResampledPoints) - 1;  // the first point is in
  double carried = 0.0;  // arc length since the last emitted point
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1], b = points[i];
    const double seg = distance(a, b);
    double along = 0.0;
    while (carried + (seg - along) >= step - slack) {
      if (budget == 0) return;
      along += step - carried;
      carried = 0.0;
      if (along > seg) along = seg;
      out.push_back(seg > 0 ? a + (b - a) * (along / seg) : b);
      --budget;
    }
    carried += seg - along;
  }
  if (carried > slack && budget > 0) out.push_back(points.back());
}

}  // namespace gaplan
