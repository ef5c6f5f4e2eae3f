#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gaplan/geometry/bezier.hpp"
#include "gaplan/geometry/numeric.hpp"
#include "gaplan/geometry/random.hpp"
#include "gaplan/geometry/sweep.hpp"

namespace gaplan {
namespace {

TEST(Bezier, StraightLineIsEveryCellOnTheRow) {
  std::vector<Cell> out;
  ASSERT_TRUE(appendBezier({0, 0}, {2.0, 0.0}, {4, 0}, out, 100));
  const std::vector<Cell> want{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  EXPECT_EQ(out, want);
}

TEST(Bezier, DiagonalTakesNoCorners) {
  std::vector<Cell> out;
  ASSERT_TRUE(appendBezier({0, 0}, {2.0, 2.0}, {4, 4}, out, 100));
  const std::vector<Cell> want{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  EXPECT_EQ(out, want);
}

TEST(Bezier, RandomCurvesAreEightConnectedAndEndWhereAsked) {
  Rng rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Cell a{rng.belowInt(31), rng.belowInt(31)}, b{rng.belowInt(31), rng.belowInt(31)};
    const Vec2 c{rng.uniform(0, 30), rng.uniform(0, 30)};
    std::vector<Cell> out;
    ASSERT_TRUE(appendBezier(a, c, b, out, 1000));
    EXPECT_EQ(out.front(), a);
    EXPECT_EQ(out.back(), b);
    EXPECT_TRUE(isEightConnected(out) || (a == b && out.size() == 1));
    for (const Cell q : out) {
      // Convex hull of the control points (rounded): the curve stays in the map.
      EXPECT_GE(q.x, 0);
      EXPECT_LE(q.x, 30);
      EXPECT_GE(q.y, 0);
      EXPECT_LE(q.y, 30);
    }
  }
}

TEST(Bezier, RespectsMaxSize) {
  std::vector<Cell> out;
  EXPECT_FALSE(appendBezier({0, 0}, {5.0, 0.0}, {10, 0}, out, 5));
  EXPECT_LE(out.size(), 5u);
}

// The rasteriser as it was before the fast path (every coordinate through
// roundHalfAway, pushCell a call): the reference the fast one must equal cell for cell.
bool referenceBezier(Cell p0, Vec2 ctrl, Cell p2, std::vector<Cell>& out, std::size_t max_size) {
  auto roundInt = [](double v) { return static_cast<int>(roundHalfAway(v)); };
  auto push = [&](Cell c, std::size_t floor_index) {
    while (out.size() >= 2 && out.size() - 1 > floor_index &&
           chebyshev(out[out.size() - 2], c) <= 1)
      out.pop_back();
    if (!out.empty() && out.back() == c) return true;
    if (out.size() >= max_size) return false;
    out.push_back(c);
    return true;
  };
  if (out.empty()) {
    if (max_size == 0) return false;
    out.push_back(p0);
  }
  const std::size_t floor_index = out.size() - 1;
  const Vec2 a{double(p0.x), double(p0.y)}, c{double(p2.x), double(p2.y)};
  const double reach = std::max({std::fabs(ctrl.x - a.x), std::fabs(ctrl.y - a.y),
                                 std::fabs(c.x - ctrl.x), std::fabs(c.y - ctrl.y)});
  const int samples = std::max(1, static_cast<int>(std::ceil(std::min(2.0 * reach, 1e9))));
  Cell last = p0;
  for (int i = 1; i <= samples; ++i) {
    const Vec2 q = bezierPoint(a, ctrl, c, double(i) / samples);
    const Cell cell = (i == samples) ? p2 : Cell{roundInt(q.x), roundInt(q.y)};
    if (cell == last) continue;
    if (chebyshev(cell, last) > 1) {
      const int dx = cell.x - last.x, dy = cell.y - last.y;
      const int n = std::max(std::abs(dx), std::abs(dy));
      for (int k = 1; k < n; ++k) {
        const double s = static_cast<double>(k) / n;
        if (!push({last.x + roundInt(dx * s), last.y + roundInt(dy * s)}, floor_index))
          return false;
      }
    }
    if (!push(cell, floor_index)) return false;
    last = cell;
  }
  return true;
}

TEST(Bezier, EqualsTheReferenceRasteriser) {
  // The GA's curves: cells of a 61-cell map, control points anywhere on it or on a
  // half-cell grid (a mutation's control point, whose samples often fall on halves);
  // then curves off the map (negative or huge coordinates take the general rounding).
  // Each with a random prefix in `out` and a cap that sometimes cuts the curve short.
  Rng rng(11);
  int cut = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int kind = trial % 4;
    const int span = kind == 3 ? 200 : 61, shift = kind == 3 ? -100 : 0;
    auto cell = [&] { return Cell{shift + rng.belowInt(span), shift + rng.belowInt(span)}; };
    const Cell a = cell(), b = cell();
    Vec2 ctrl{shift + rng.uniform(0, span - 1), shift + rng.uniform(0, span - 1)};
    if (kind == 1) ctrl = {0.5 * rng.belowInt(2 * span - 1), 0.5 * rng.belowInt(2 * span - 1)};
    if (kind == 2) ctrl = {double(a.x + b.x) * 0.5 + rng.belowInt(3) - 1, double(a.y + b.y) * 0.5};
    if (trial % 97 == 0) ctrl.x = 3e9;  // past 2^30: the general rounding
    std::vector<Cell> want, got;
    const int prefix = rng.belowInt(3);
    for (int k = 0; k < prefix; ++k) want.push_back(cell());
    if (prefix > 0) want.push_back(a);
    got = want;
    std::size_t cap = rng.below(4) == 0 ? want.size() + rng.below(40) : 100000;
    if (ctrl.x > 1e9) cap = want.size() + 200;  // a billion samples: stop early
    const bool ok_want = referenceBezier(a, ctrl, b, want, cap);
    const bool ok_got = appendBezier(a, ctrl, b, got, cap);
    ASSERT_EQ(ok_got, ok_want) << trial;
    ASSERT_EQ(got, want) << trial;
    cut += ok_want ? 0 : 1;
  }
  EXPECT_GT(cut, 500);  // the cap's early return was exercised
}

TEST(Line, EightConnected) {
  std::vector<Cell> out{{0, 0}};
  appendLine({0, 0}, {7, -3}, out);
  EXPECT_EQ(out.size(), 8u);
  EXPECT_TRUE(isEightConnected(out));
  EXPECT_EQ(out.back(), (Cell{7, -3}));
}

// Brute force over a fine parameter grid.
double bruteMin(Vec2 d0, Vec2 d1) {
  double best = 1e300;
  for (int i = 0; i <= 100000; ++i) best = std::min(best, norm(d0 + (d1 - d0) * (i / 100000.0)));
  return best;
}

TEST(Sweep, MinDistanceMatchesBruteForce) {
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 d0{rng.uniform(-5, 5), rng.uniform(-5, 5)},
        d1{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    EXPECT_NEAR(sweepMinDistance(d0, d1).distance, bruteMin(d0, d1), 1e-6);
  }
}

TEST(Sweep, ContactIntervalHandWorked) {
  // Passing from (-2, 0.6) to (2, 0.6) against reach 1: |x| < 0.8 at s in (0.3, 0.7).
  const auto iv = sweepContact({-2, 0.6}, {2, 0.6}, 1.0);
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->lo, 0.3, 1e-12);
  EXPECT_NEAR(iv->hi, 0.7, 1e-12);
  EXPECT_FALSE(sweepContact({-2, 1.0}, {2, 1.0}, 1.0));  // grazing is not contact
  EXPECT_FALSE(sweepContact({-2, 1.5}, {2, 1.5}, 1.0));
  const auto still = sweepContact({0.5, 0}, {0.5, 0}, 1.0);
  ASSERT_TRUE(still);
  EXPECT_EQ(still->lo, 0.0);
  EXPECT_EQ(still->hi, 1.0);
}

TEST(Sweep, ContactAgreesWithBruteForce) {
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 d0{rng.uniform(-3, 3), rng.uniform(-3, 3)},
        d1{rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const double reach = rng.uniform(0.1, 2.0);
    const bool brute = bruteMin(d0, d1) < reach - 1e-9;
    const bool none = bruteMin(d0, d1) > reach + 1e-9;
    const auto iv = sweepContact(d0, d1, reach);
    if (brute) {
      EXPECT_TRUE(iv);
    }
    if (none) {
      EXPECT_FALSE(iv);
    }
  }
}

TEST(Rng, SameSeedSameStreamAndUniformInRange) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    EXPECT_LT(a.below(7), 7u);
    b.below(7);
  }
}

}  // namespace
}  // namespace gaplan

namespace gaplan {
namespace {

TEST(Numeric, RoundHalfAwayIsStdRound) {
  // Every half and its two neighbouring doubles, out to 2^53 and beyond, and
  // the special values: the inline version must agree with libm bit for bit.
  std::vector<double> v{0.0,
                        -0.0,
                        0.49999999999999994,
                        -0.49999999999999994,
                        4503599627370495.5,
                        4503599627370497.0,
                        1e300,
                        -1e300,
                        INFINITY,
                        -INFINITY};
  for (double h = 0.5; h < 1e7; h = h * 1.37 + 1.0) {
    const double half = std::floor(h) + 0.5;
    for (const double x : {half, std::nextafter(half, 0.0), std::nextafter(half, 1e9)}) {
      v.push_back(x);
      v.push_back(-x);
    }
  }
  for (const double x : v) {
    const double got = roundHalfAway(x), want = std::round(x);
    EXPECT_EQ(got, want) << x;
    EXPECT_EQ(std::signbit(got), std::signbit(want)) << x;
  }
  EXPECT_TRUE(std::isnan(roundHalfAway(NAN)));
}

TEST(Numeric, RoundNonNegativeIsRoundHalfAway) {
  // Every half up to 2^30 and beyond (sparser further out), its neighbours, zeros.
  std::vector<double> v{0.0, -0.0, 0.49999999999999994, 0.5, 1.0, 2147483645.5, 2147483646.0};
  for (double h = 0.5; h < 2.1e9; h = h * 1.01 + 1.0) {
    const double half = std::floor(h) + 0.5;
    for (const double x :
         {half, std::nextafter(half, 0.0), std::nextafter(half, 1e10), std::floor(h)})
      v.push_back(x);
  }
  for (const double x : v) EXPECT_EQ(roundNonNegative(x), static_cast<int>(roundHalfAway(x))) << x;
}

}  // namespace
}  // namespace gaplan
