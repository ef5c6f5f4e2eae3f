#pragma once
// Closed forms for two bodies moving linearly over an interval: the relative
// position goes from d0 (s = 0) to d1 (s = 1).

#include <optional>

#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

struct SweepMin {
  double distance;  // smallest |d(s)| over s in [0, 1]
  double s;         // where it is reached
};

SweepMin sweepMinDistance(Vec2 d0, Vec2 d1);

struct Interval {
  double lo;
  double hi;
};

// The part of s in [0, 1] where |d(s)| < reach, or nothing. Distance is convex in
// s along a line, so the contact set is one interval.
std::optional<Interval> sweepContact(Vec2 d0, Vec2 d1, double reach);

}  // namespace gaplan
