// sweepMinGap: the smallest gap between two linearly moving points less a margin that
// grows linearly, against hand-worked cases and dense sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gaplan/geometry/sweep.hpp"

namespace gaplan {
namespace {

TEST(SweepMinGap, HandWorked) {
  // Through the origin, |2 - 4s| - s: -0.5 at s = 0.5 (after it 3s - 2 rises).
  EXPECT_DOUBLE_EQ(sweepMinGap({2, 0}, {-2, 0}, 0.0, 1.0), -0.5);
  // Not moving apart, the margin grows: its end, 1 - 0.5.
  EXPECT_DOUBLE_EQ(sweepMinGap({1, 0}, {1, 0}, 0.0, 0.5), 0.5);
  // A shrinking margin on a standing gap: its start, 1 - 0.5.
  EXPECT_DOUBLE_EQ(sweepMinGap({1, 0}, {1, 0}, 0.5, 0.0), 0.5);
  // No growth: sweepMinDistance's answer (passing 1 from the origin).
  EXPECT_DOUBLE_EQ(sweepMinGap({-3, 1}, {3, 1}, 0.0, 0.0), 1.0);
  // Passing 1 from the origin while the margin grows 0 -> 2 over the pass: with
  // s = 1/2 + u, f = sqrt(1 + 36 u^2) - 1 - 2u, least where 36 u / sqrt(1 + 36 u^2) = 2,
  // u = 1 / (6 sqrt 8): sqrt(1 + 1/8) - 1 - 1 / (3 sqrt 8).
  EXPECT_NEAR(sweepMinGap({-3, 1}, {3, 1}, 0.0, 2.0),
              std::sqrt(1.125) - 1.0 - 1.0 / (3.0 * std::sqrt(8.0)), 1e-12);
}

TEST(SweepMinGap, EqualsDenseSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), g(0.0, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 d0{u(rng), u(rng)}, d1{u(rng), u(rng)};
    const double g0 = g(rng), g1 = trial % 5 == 0 ? g0 : g(rng);
    constexpr int kSamples = 20000;
    double brute = INFINITY;
    for (int i = 0; i <= kSamples; ++i) {
      const double s = static_cast<double>(i) / kSamples;
      brute = std::min(brute, norm(d0 + (d1 - d0) * s) - g0 - (g1 - g0) * s);
    }
    const double got = sweepMinGap(d0, d1, g0, g1);
    // The true minimum is at most the samples' and within a half sample's change of it
    // (the function changes by at most |d1 - d0| + |g1 - g0| per unit of s).
    const double slack = (norm(d1 - d0) + std::abs(g1 - g0)) * 0.5 / kSamples + 1e-12;
    EXPECT_LE(got, brute + 1e-12) << trial;
    EXPECT_GE(got, brute - slack) << trial;
  }
}

}  // namespace
}  // namespace gaplan
