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

double sweepMinGap(Vec2 d0, Vec2 d1, double g0, double g1) {
  const Vec2 b = d1 - d0;
  const double c = g1 - g0, B = norm2(b), p = dot(d0, b);
  auto f = [&](double s) { return norm(d0 + b * s) - g0 - c * s; };
  double s;
  if (c * c >= B) {
    // |d(s)| changes by at most |b| per unit of s, the margin by |c| >= |b|: monotone.
    s = c > 0 ? 1.0 : 0.0;
  } else {
    // f'(s) = (p + B s) / |d(s)| - c = 0; squared, with the root whose p + B s has c's
    // sign: s = (-p + c sqrt((A B - p^2) / (B - c^2))) / B.
    const double cross = std::max(0.0, norm2(d0) * B - p * p);
    s = std::clamp((-p + c * std::sqrt(cross / (B - c * c))) / B, 0.0, 1.0);
  }
  // The ends too: exact anyway, and safe against rounding near a degenerate root.
  return std::min({f(s), f(0.0), f(1.0)});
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
