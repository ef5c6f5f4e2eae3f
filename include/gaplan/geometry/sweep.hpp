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

// The smallest of |d(s)| - (g0 + (g1 - g0) s) over s in [0, 1]: the gap left when a
// margin grows linearly over the interval (an uncertain obstacle's radius grown by
// the sigmas of its predicted position, small now and larger at the end). Exact: the
// function is convex and its stationary point has a closed form.
double sweepMinGap(Vec2 d0, Vec2 d1, double g0, double g1);

struct Interval {
  double lo;
  double hi;
};

// The part of s in [0, 1] where |d(s)| < reach, or nothing. Distance is convex in
// s along a line, so the contact set is one interval.
std::optional<Interval> sweepContact(Vec2 d0, Vec2 d1, double reach);

}  // namespace gaplan
