#pragma once
// When two discs moving at constant velocities first touch: the closed form the
// velocity-sampling baselines (vo, dwa) score every candidate with.

#include <cmath>
#include <limits>

#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

// The obstacle is at `rel` from the robot and the robot moves at `vel` relative to
// the obstacle (robot velocity minus obstacle velocity). Returns the first t >= 0
// with |rel - vel t| < reach: 0 when they already overlap, infinity when never.
inline double timeToContact(Vec2 rel, Vec2 vel, double reach) {
  const double c = norm2(rel) - reach * reach;
  if (c < 0.0) return 0.0;
  const double a = norm2(vel);
  const double b = dot(rel, vel);  // half of -b of the quadratic a t^2 - 2 b t + c
  if (a == 0.0 || b <= 0.0) return std::numeric_limits<double>::infinity();  // not closing in
  const double disc = b * b - a * c;
  if (disc <= 0.0) return std::numeric_limits<double>::infinity();  // passes outside (or grazes)
  return (b - std::sqrt(disc)) / a;
}

}  // namespace gaplan
