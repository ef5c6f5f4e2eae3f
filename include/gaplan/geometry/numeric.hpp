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

// The nearest cell (halves away from zero, as std::lround), held as cellIndex is.
inline int cellRound(double v) {
  constexpr int kFar = 1 << 28;
  return clampToInt(std::round(v), -kFar, kFar);
}

}  // namespace gaplan
