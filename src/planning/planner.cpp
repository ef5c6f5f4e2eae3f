#include "gaplan/planning/planner.hpp"

namespace gaplan {

void resampleAtSteps(const std::vector<Vec2>& points, double step, std::vector<Vec2>& out) {
  if (points.empty()) return;
  out.push_back(points.front());
  double carried = 0.0;  // arc length since the last emitted point
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1], b = points[i];
    const double seg = distance(a, b);
    double along = 0.0;
    while (carried + (seg - along) >= step - 1e-12) {
      along += step - carried;
      carried = 0.0;
      if (along > seg) along = seg;
      out.push_back(a + (b - a) * (along / seg));
    }
    carried += seg - along;
  }
  if (carried > 1e-12) out.push_back(points.back());
}

}  // namespace gaplan
