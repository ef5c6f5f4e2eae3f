#include "gaplan/planning/pursuit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gaplan {
namespace {

// A unicycle at the origin facing +x, 1 s cycles at 1 unit/s (a step is 1), no limits
// besides max_speed unless a test sets them; lookahead 2 steps.
PlanningProblem unicycleAtOrigin() {
  PlanningProblem pr;
  pr.model = RobotModel::kUnicycle;
  pr.max_speed = 1.0;
  pr.time_step = 1.0;
  pr.bounds = {{-10, -10}, {10, 10}};
  return pr;
}

// The path (0,0) -> (1, y/2) -> (2, y), y = +-1: path[1] is more than a step away, so
// the speed is 1; (2, y) is the first point at least 2 steps away, the lookahead point.
// alpha = atan2(y, 2), |alpha| = 0.4636 < pi/4: no turn on the spot. The arc through it,
// tangent to the heading, has radius R with 4 + (y - R)^2 = R^2: R = 2.5, curvature
// 2 sin(alpha) / |d| = 2 (1 / sqrt 5) / sqrt 5 = 0.4, so w = v k = +-0.4.
std::vector<Vec2> arcPath(double y) { return {{0, 0}, {1, 0.5 * y}, {2, y}}; }

TEST(Pursuit, UnicycleTurnsOntoTheArcThroughTheLookaheadPointBothWays) {
  const PlanningProblem pr = unicycleAtOrigin();
  for (const double y : {1.0, -1.0}) {
    SCOPED_TRACE(y);
    const VelocityCommand c = trackPath(pr, arcPath(y));
    EXPECT_DOUBLE_EQ(c.v, 1.0);
    EXPECT_DOUBLE_EQ(c.w, 0.4 * y);  // left (counter-clockwise) for y > 0
    // Driven for the arc's length to (2, y) (R times the angle 2 alpha), it ends there.
    const double s = 2.5 * 2.0 * std::atan2(1.0, 2.0);
    const RobotPose end = poseAfter(RobotModel::kUnicycle, {{0, 0}, 0.0}, c, s);
    EXPECT_NEAR(end.position.x, 2.0, 1e-12);
    EXPECT_NEAR(end.position.y, y, 1e-12);
  }
}

TEST(Pursuit, ALimitShortensTheCommandAlongItsArc) {
  // The arc above wants (v, w) = (1, 0.4). A turn-rate limit of 0.2 scales both by 0.5:
  // (0.5, 0.2), the same curvature 0.4 (clamping each part alone gives (1, 0.2), 0.2).
  PlanningProblem pr = unicycleAtOrigin();
  pr.limits.max_angular_speed = 0.2;
  for (const double y : {1.0, -1.0}) {
    SCOPED_TRACE(y);
    const VelocityCommand c = trackPath(pr, arcPath(y));
    EXPECT_DOUBLE_EQ(c.v, 0.5);
    EXPECT_DOUBLE_EQ(c.w, 0.2 * y);
  }
  // From rest with max_accel 0.25 (so v <= 0.25 this cycle): (0.25, 0.1), curvature 0.4.
  pr = unicycleAtOrigin();
  pr.limits.max_accel = 0.25;
  const VelocityCommand c = trackPath(pr, arcPath(1.0));
  EXPECT_DOUBLE_EQ(c.v, 0.25);
  EXPECT_DOUBLE_EQ(c.w, 0.1);
}

TEST(Pursuit, APointBehindTurnsOnTheSpot) {
  // Lookahead point (0, 2): alpha = pi/2 > rotate_angle (pi/4), so v = 0, w = alpha / dt.
  const PlanningProblem pr = unicycleAtOrigin();
  const VelocityCommand c = trackPath(pr, std::vector<Vec2>{{0, 0}, {0, 1}, {0, 2}});
  EXPECT_EQ(c.v, 0.0);
  EXPECT_DOUBLE_EQ(c.w, std::atan2(1.0, 0.0));
}

}  // namespace
}  // namespace gaplan
