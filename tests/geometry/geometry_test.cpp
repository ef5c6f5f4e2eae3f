#include <gtest/gtest.h>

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
    const Vec2 d0{rng.uniform(-5, 5), rng.uniform(-5, 5)}, d1{rng.uniform(-5, 5), rng.uniform(-5, 5)};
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
    const Vec2 d0{rng.uniform(-3, 3), rng.uniform(-3, 3)}, d1{rng.uniform(-3, 3), rng.uniform(-3, 3)};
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
  std::vector<double> v{0.0, -0.0, 0.49999999999999994, -0.49999999999999994, 4503599627370495.5,
                        4503599627370497.0, 1e300, -1e300, INFINITY, -INFINITY};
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

}  // namespace
}  // namespace gaplan
