#pragma once
// Doubles to grid indices without undefined behaviour: a cast of a double outside
// int's range is UB (and in practice a negative index), so every conversion of a
// world coordinate or a derived count to an index clamps first, in double.

#include <algorithm>
#include <cmath>

namespace gaplan {

// v clamped to [lo, hi] and truncated; NaN gives lo.
inline int clampToInt(double v, int lo, int hi) {
  if (!(v >= lo)) return lo;  // also NaN
  if (v >= hi) return hi;
  return static_cast<int>(v);
}

// A cell index for a coordinate that may be far off the grid: floor(v), held well
// inside int so that neighbours (index +- a map's width) cannot overflow.
inline int cellIndex(double v) {
  constexpr int kFar = 1 << 28;
  return clampToInt(std::floor(v), -kFar, kFar);
}

// std::round(v) (halves away from zero) without the libm call the hot loops paid for
// (the GA rasterises a few thousand points a cycle): truncation is an exact cast below
// 2^52, and v minus it is exact, so the result equals std::round for every double.
inline double roundHalfAway(double v) {
  if (!(std::fabs(v) < 4.5e15)) return std::round(v);  // already whole, or NaN
  const double t = static_cast<double>(static_cast<long long>(v));
  const double f = v - t;
  // copysign: -0.3 rounds to -0.0, as in libm (the cast gave +0.0).
  return std::copysign(f >= 0.5 ? t + 1.0 : (f <= -0.5 ? t - 1.0 : t), v);
}

// roundHalfAway(v) as an int, for v in [0, 2^31 - 1) only (callers check the range
// once per loop, not per value): there truncation is floor and v minus it is exact, so
// this is the same value in about half the instructions (no sign fix-up, no double
// result). The GA rasterises about two thousand points a planning cycle.
inline int roundNonNegative(double v) {
  const int t = static_cast<int>(v);
  return v - t >= 0.5 ? t + 1 : t;
}

// The nearest cell (halves away from zero, as std::lround), held as cellIndex is.
inline int cellRound(double v) {
  constexpr int kFar = 1 << 28;
  return clampToInt(roundHalfAway(v), -kFar, kFar);
}

}  // namespace gaplan
