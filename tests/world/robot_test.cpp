#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaplan/geometry/random.hpp"
#include "gaplan/geometry/sweep.hpp"
#include "gaplan/world/contact.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {
namespace {

constexpr double kPi = std::numbers::pi;

VelocityCommand vw(double v, double w) {
  VelocityCommand c;
  c.v = v;
  c.w = w;
  return c;
}

TEST(RobotModel, UnicycleArcEndsWhereTheClosedFormSays) {
  // A quarter turn at v = 1, w = pi/2 over 1 s: radius R = v / w = 2 / pi, from the
  // origin heading east the arc ends at (R sin(pi/2), R (1 - cos(pi/2))) = (R, R).
  const RobotPose quarter = poseAfter(RobotModel::kUnicycle, {{0, 0}, 0.0}, vw(1.0, kPi / 2), 1.0);
  EXPECT_NEAR(quarter.position.x, 2.0 / kPi, 1e-15);
  EXPECT_NEAR(quarter.position.y, 2.0 / kPi, 1e-15);
  EXPECT_DOUBLE_EQ(quarter.heading, kPi / 2);
  // Heading north, turning right (w = -1) at v = 2 for pi s: half a circle of radius 2
  // about (1 + 2, 1): it ends at (5, 1) heading south.
  const RobotPose half = poseAfter(RobotModel::kUnicycle, {{1, 1}, kPi / 2}, vw(2.0, -1.0), kPi);
  EXPECT_NEAR(half.position.x, 5.0, 1e-14);
  EXPECT_NEAR(half.position.y, 1.0, 1e-14);
  EXPECT_DOUBLE_EQ(half.heading, -kPi / 2);
  // No turn: a straight line; a turn of 1e-12 rad stays within 1e-12 of it.
  const RobotPose line =
      poseAfter(RobotModel::kUnicycle, {{0, 0}, kPi / 4}, vw(std::sqrt(2.0), 0.0), 1.0);
  EXPECT_NEAR(line.position.x, 1.0, 1e-15);
  EXPECT_NEAR(line.position.y, 1.0, 1e-15);
  const RobotPose nearly =
      poseAfter(RobotModel::kUnicycle, {{0, 0}, kPi / 4}, vw(std::sqrt(2.0), 1e-12), 1.0);
  EXPECT_NEAR(nearly.position.x, 1.0, 1e-12);
  EXPECT_NEAR(nearly.position.y, 1.0, 1e-12);
  // Turning on the spot moves nothing.
  const RobotPose spin = poseAfter(RobotModel::kUnicycle, {{3, 4}, 0.0}, vw(0.0, 1.0), 2.0);
  EXPECT_EQ(spin.position, (Vec2{3, 4}));
  EXPECT_DOUBLE_EQ(spin.heading, 2.0);
}

TEST(RobotModel, HolonomicMovesInALineAndFacesItsWay) {
  VelocityCommand c;
  c.velocity = {0.0, -2.0};
  const RobotPose p = poseAfter(RobotModel::kHolonomic, {{1, 1}, 0.3}, c, 0.5);
  EXPECT_EQ(p.position, (Vec2{1, 0}));
  EXPECT_DOUBLE_EQ(p.heading, -kPi / 2);
  EXPECT_DOUBLE_EQ(poseAfter(RobotModel::kHolonomic, {{1, 1}, 0.3}, {}, 0.5).heading,
                   0.3);  // still: unchanged
}

TEST(RobotModel, ClampKeepsEveryLimit) {
  RobotLimits l;
  l.max_angular_speed = 1.0;
  l.max_accel = 0.25;
  l.max_angular_accel = 0.5;
  // From v = 0.5, w = 0, asked v = 2, w = 3 (dt = 1): v to 0.5 + 0.25, w to 0 + 0.5.
  const VelocityCommand u =
      clampCommand(RobotModel::kUnicycle, 1.0, l, vw(0.5, 0.0), vw(2.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(u.v, 0.75);
  EXPECT_DOUBLE_EQ(u.w, 0.5);
  // Near the speed limit the speed limit binds: from 0.9, asked 2: 1.0.
  EXPECT_DOUBLE_EQ(clampCommand(RobotModel::kUnicycle, 1.0, l, vw(0.9, 0.9), vw(2.0, 3.0), 1.0).v,
                   1.0);
  EXPECT_DOUBLE_EQ(clampCommand(RobotModel::kUnicycle, 1.0, l, vw(0.9, 0.9), vw(2.0, 3.0), 1.0).w,
                   1.0);
  // NaN asks for nothing: 0, as far as the acceleration allows.
  EXPECT_DOUBLE_EQ(clampCommand(RobotModel::kUnicycle, 1.0, l, vw(0.9, 0.9), vw(NAN, NAN), 1.0).v,
                   0.65);
  // Holonomic, from (1, 0) asked (0, 1) with max_accel 0.5: the change (-1, 1) is cut to
  // length 0.5: (1 - 0.5 / sqrt 2, 0.5 / sqrt 2).
  VelocityCommand was, want;
  was.velocity = {1, 0};
  want.velocity = {0, 1};
  RobotLimits h;
  h.max_accel = 0.5;
  const VelocityCommand c = clampCommand(RobotModel::kHolonomic, 1.0, h, was, want, 1.0);
  EXPECT_NEAR(c.velocity.x, 1.0 - 0.5 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(c.velocity.y, 0.5 / std::sqrt(2.0), 1e-15);
  // Without limits a holonomic velocity passes unchanged (below max_speed).
  want.velocity = {0.3, -0.4};
  EXPECT_EQ(clampCommand(RobotModel::kHolonomic, 1.0, {}, was, want, 1.0).velocity, want.velocity);
  want.velocity = {3, 4};
  const Vec2 cut = clampCommand(RobotModel::kHolonomic, 1.0, {}, was, want, 1.0).velocity;
  EXPECT_NEAR(cut.x, 0.6, 1e-15);
  EXPECT_NEAR(cut.y, 0.8, 1e-15);
}

// The polyline's position at fraction u of the step (as stepContact moves along it).
Vec2 along(const std::vector<Vec2>& pts, double u) {
  const std::size_t n = pts.size() - 1;
  const double x = u * static_cast<double>(n);
  const std::size_t i = std::min(n - 1, static_cast<std::size_t>(x));
  return pts[i] + (pts[i + 1] - pts[i]) * (x - static_cast<double>(i));
}

TEST(RobotModel, ChordsStayWithinTheirToleranceOfTheArc) {
  for (const auto& [v, w, dt] : {std::tuple{1.0, 1.0, 1.0}, std::tuple{1.5, 2.0, 0.4},
                                 std::tuple{2.0, -3.0, 0.05}, std::tuple{1.0, 6.0, 1.0}}) {
    const VelocityCommand c = vw(v, w);
    const double tol = 1e-3 * v * dt;
    RobotSweep sweep;
    const RobotPose start{{10, 10}, 0.7};
    sweepOf(RobotModel::kUnicycle, start, c, dt, tol, sweep);
    ASSERT_GE(sweep.points.size(), 2u);
    EXPECT_LE(sweep.inflate, tol);
    EXPECT_EQ(sweep.points.back(), poseAfter(RobotModel::kUnicycle, start, c, dt).position);
    double worst = 0;
    for (int k = 0; k <= 10000; ++k) {
      const double u = k / 10000.0;
      worst =
          std::max(worst, distance(along(sweep.points, u),
                                   poseAfter(RobotModel::kUnicycle, start, c, u * dt).position));
    }
    EXPECT_LE(worst, sweep.inflate * (1 + 1e-9)) << v << " " << w;
    EXPECT_GE(worst, 0.5 * sweep.inflate)
        << "the bound is not loose: the sagitta is reached at mid-chord";
  }
  // 12 chords at table1's limits (1 rad/s at 1 unit/s) and a tolerance of 0.001 step.
  EXPECT_EQ(chordsFor(RobotModel::kUnicycle, vw(1.0, 1.0), 1.0, 1e-3), 12);
  EXPECT_EQ(chordsFor(RobotModel::kUnicycle, vw(1.0, 0.0), 1.0, 1e-3), 1);
  EXPECT_EQ(chordsFor(RobotModel::kHolonomic, vw(1.0, 1.0), 1.0, 1e-3), 1);
}

TEST(RobotModel, ArcContactAgreesWithDenseSampling) {
  // Random discs near random arcs: a contact dense sampling finds is never missed, and
  // one the chords report is within twice their tolerance of touching.
  Rng rng(20261215);
  World world{{{-100, -100}, {100, 100}}, Walls::kOpen};
  std::vector<double> breaks;
  RobotSweep sweep;
  int contacts = 0, misses = 0, far_alarms = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const VelocityCommand c = vw(rng.uniform(0.2, 1.5), rng.uniform(-3.0, 3.0));
    const double dt = 1.0;
    const RobotPose start{{0, 0}, rng.uniform(-kPi, kPi)};
    sweepOf(RobotModel::kUnicycle, start, c, dt, 1e-3, sweep);
    Obstacle o;
    o.radius = rng.uniform(0.1, 0.6);
    o.position = {rng.uniform(-2, 2), rng.uniform(-2, 2)};
    o.velocity = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double reach = o.radius + 0.2;
    const StepContact got =
        stepContact(o, world, sweep.points, sweep.inflate, 0.0, dt, reach, false, breaks);
    double dense = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 5000; ++k) {
      const double s = dt * k / 5000.0;
      dense = std::min(dense, distance(poseAfter(RobotModel::kUnicycle, start, c, s).position,
                                       o.position + o.velocity * s));
    }
    if (dense < reach) ++contacts;
    if (dense < reach && !got.any) ++misses;
    // The chords are within `inflate` of the arc and are judged with reach + inflate.
    if (got.any && dense >= reach + 2 * sweep.inflate + 1e-6) ++far_alarms;
    EXPECT_LE(got.min_gap, dense - reach + 1e-9);                      // a lower bound ...
    EXPECT_GE(got.min_gap, dense - reach - 2 * sweep.inflate - 1e-6);  // ... within the tolerance
  }
  EXPECT_GT(contacts, 150);  // the test sees contacts at all
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(far_alarms, 0);
}

TEST(RobotModel, TwoPointSweepIsTheStraightMoveBitForBit) {
  World world{{{0, 0}, {100, 100}}, Walls::kBounce};
  Obstacle o;
  o.radius = 1.0;
  o.position = {97, 50};
  o.velocity = {2.3, -0.7};  // bounces within the step
  std::vector<double> b1, b2;
  const Vec2 pts[2] = {{95.2, 50.1}, {96.1, 50.3}};
  const StepContact a = stepContact(o, world, pts[0], pts[1], 3.0, 1.0, 1.7, false, b1);
  const StepContact s = stepContact(o, world, pts, 0.0, 3.0, 1.0, 1.7, false, b2);
  EXPECT_EQ(a.any, s.any);
  EXPECT_EQ(a.episodes, s.episodes);
  EXPECT_EQ(a.min_gap, s.min_gap);
}

}  // namespace
}  // namespace gaplan
