#include "gaplan/geometry/sweep.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan {

SweepMin sweepMinDistance(Vec2 d0, Vec2 d1) {
  const Vec2 dd = d1 - d0;
  const double a = norm2(dd);
  double s = 0.0;
  if (a > 0.0) s = std::clamp(-dot(d0, dd) / a, 0.0, 1.0);
  return {norm(d0 + dd * s), s};
}

std::optional<Interval> sweepContact(Vec2 d0, Vec2 d1, double reach) {
  if (reach <= 0.0) return std::nullopt;
  const Vec2 dd = d1 - d0;
  const double a = norm2(dd), b = 2.0 * dot(d0, dd), c = norm2(d0) - reach * reach;
  if (a == 0.0) {
    if (c < 0.0) return Interval{0.0, 1.0};
    return std::nullopt;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc <= 0.0) return std::nullopt;  // touching at one instant is not contact
  const double sq = std::sqrt(disc);
  const double lo = std::max(0.0, (-b - sq) / (2.0 * a));
  const double hi = std::min(1.0, (-b + sq) / (2.0 * a));
  if (lo >= hi) return std::nullopt;
  return Interval{lo, hi};
}

}  // namespace gaplan
