#include "gaplan/ga/exploration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaplan {

void ExplorationMemory::reset() {
  nx_ = ny_ = 0;
  cycle_ = 0;
  has_target_ = false;
  has_last_ = false;
  heading_ = {1.0, 0.0};
}

void ExplorationMemory::observe(const PlanningProblem& pr) {
  const Bounds& b = pr.bounds;
  const bool same = nx_ > 0 && b.min.x == bounds_.min.x && b.min.y == bounds_.min.y &&
                    b.max.x == bounds_.max.x && b.max.y == bounds_.max.y;
  if (!same) {
    bounds_ = b;
    const double w = std::max(b.max.x - b.min.x, 1e-9), h = std::max(b.max.y - b.min.y, 1e-9);
    // A third of the sensor range: fine enough that "seen" follows the sensor's disc,
    // coarse enough that the grid stays small; never more than kMaxSide per side.
    cell_ = std::max({pr.sensor_range / 3.0, w / kMaxSide, h / kMaxSide});
    nx_ = std::clamp(static_cast<int>(std::ceil(w / cell_)), 1, kMaxSide);
    ny_ = std::clamp(static_cast<int>(std::ceil(h / cell_)), 1, kMaxSide);
    origin_ = b.min;
    seen_at_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
    has_target_ = false;
  }
  ++cycle_;
  if (has_last_) {
    const Vec2 d = pr.robot - last_robot_;
    const double n = norm(d);
    if (n > 1e-9) heading_ = d / n;
  }
  last_robot_ = pr.robot;
  has_last_ = true;

  const double r = pr.sensor_range;
  const int x0 = std::max(0, static_cast<int>(std::floor((pr.robot.x - r - origin_.x) / cell_)));
  const int x1 =
      std::min(nx_ - 1, static_cast<int>(std::floor((pr.robot.x + r - origin_.x) / cell_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((pr.robot.y - r - origin_.y) / cell_)));
  const int y1 =
      std::min(ny_ - 1, static_cast<int>(std::floor((pr.robot.y + r - origin_.y) / cell_)));
  const double r2 = r * r;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const Vec2 d = centreOf(ix, iy) - pr.robot;
      if (dot(d, d) <= r2) seen_at_[indexOf(ix, iy)] = cycle_;
    }
  }
  // The robot's own cell counts as seen even when cells are larger than the sensor range.
  const int rx =
      std::clamp(static_cast<int>(std::floor((pr.robot.x - origin_.x) / cell_)), 0, nx_ - 1);
  const int ry =
      std::clamp(static_cast<int>(std::floor((pr.robot.y - origin_.y) / cell_)), 0, ny_ - 1);
  seen_at_[indexOf(rx, ry)] = cycle_;
}

Vec2 ExplorationMemory::target(const PlanningProblem& pr) {
  if (nx_ == 0) return pr.robot;
  if (has_target_ && seen_at_[indexOf(tx_, ty_)] < 0) return centreOf(tx_, ty_);
  double best = std::numeric_limits<double>::infinity();
  std::int32_t oldest = std::numeric_limits<std::int32_t>::max();
  bool any_unseen = false;
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const std::int32_t s = seen_at_[indexOf(ix, iy)];
      const Vec2 d = centreOf(ix, iy) - pr.robot;
      const double dist = norm(d);
      if (s < 0) {
        // Ahead counts as its distance, behind as twice it: persistence of heading.
        const double c = dist > 1e-9 ? dot(d, heading_) / dist : 1.0;
        const double score = dist * (1.5 - 0.5 * c);
        if (!any_unseen || score < best) {
          best = score;
          tx_ = ix;
          ty_ = iy;
        }
        any_unseen = true;
      } else if (!any_unseen && (s < oldest || (s == oldest && dist < best))) {
        // Everything seen so far: revisit what was seen longest ago (the goal may have
        // been missed behind an obstacle).
        oldest = s;
        best = dist;
        tx_ = ix;
        ty_ = iy;
      }
    }
  }
  has_target_ = any_unseen;
  return centreOf(tx_, ty_);
}

bool ExplorationMemory::seen(Vec2 p) const {
  if (nx_ == 0) return false;
  const int ix = static_cast<int>(std::floor((p.x - origin_.x) / cell_));
  const int iy = static_cast<int>(std::floor((p.y - origin_.y) / cell_));
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return false;
  return seen_at_[indexOf(ix, iy)] >= 0;
}

}  // namespace gaplan
