#include "gaplan/planning/problem_check.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/planning/planner.hpp"

namespace gaplan {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The same numbers for a problem from a front end as for a file (planning
// cannot include io).
static_assert(ProblemLimits::kMaxCoordinate == ScenarioLimits::kMaxCoordinate);
static_assert(ProblemLimits::kMaxSpeed == ScenarioLimits::kMaxSpeed);
static_assert(ProblemLimits::kMaxMapHalfCells == ScenarioLimits::kMaxMapHalfCells);
static_assert(ProblemLimits::kMaxObstacles == ScenarioLimits::kMaxObstacles);

// A valid problem: robot at (10, 50) heading for (90, 50) in the default 100 x
// 100 bounds.
struct Fixture {
  std::vector<ObservedObstacle> obstacles{{1, {20, 50}, {-1, 0}, 1.0}, {2, {30, 40}, {0, 1}, 2.0}};
  PlanningProblem pr;
  Fixture() {
    pr.robot = {10, 50};
    pr.goal.position = {90, 50};
    pr.obstacles = obstacles;
  }
};

// The message starts with the field.
::testing::AssertionResult refuses(const PlanningProblem& pr, const std::string& field) {
  const std::string e = validateProblem(pr);
  if (e.rfind(field + ": ", 0) == 0) return ::testing::AssertionSuccess() << e;
  return ::testing::AssertionFailure() << "expected \"" << field << ": ...\", got \"" << e << "\"";
}

TEST(ValidateProblem, AcceptsAValidProblem) {
  Fixture f;
  EXPECT_EQ(validateProblem(f.pr), "");
  f.pr.goal.tolerance = 0.5;
  EXPECT_EQ(validateProblem(f.pr), "");
  f.pr.goal.knowledge = GoalKnowledge::kBearing;
  f.pr.goal.bearing = {0.6, 0.8};
  EXPECT_EQ(validateProblem(f.pr), "");
  f.pr.goal.knowledge = GoalKnowledge::kNone;
  f.pr.goal.position = {kNan, kNan};  // unused without kPosition
  EXPECT_EQ(validateProblem(f.pr), "");
}

TEST(ValidateProblem, RefusesANegativeGoalTolerance) {
  Fixture f;
  f.pr.goal.tolerance = -0.5;
  EXPECT_TRUE(refuses(f.pr, "goal.tolerance"));
}

TEST(ValidateProblem, RefusesNonFiniteNumbersByName) {
  for (double bad : {kNan, kInf, -kInf}) {
    {
      Fixture f;
      f.pr.robot.x = bad;
      EXPECT_TRUE(refuses(f.pr, "robot"));
    }
    {
      Fixture f;
      f.pr.goal.position.y = bad;
      EXPECT_TRUE(refuses(f.pr, "goal.position"));
    }
    {
      Fixture f;
      f.pr.goal.tolerance = bad;
      EXPECT_TRUE(refuses(f.pr, "goal.tolerance"));
    }
    {
      Fixture f;
      f.pr.max_speed = bad;
      EXPECT_TRUE(refuses(f.pr, "max_speed"));
    }
    {
      Fixture f;
      f.pr.time_step = bad;
      EXPECT_TRUE(refuses(f.pr, "time_step"));
    }
    {
      Fixture f;
      f.pr.sensor_range = bad;
      EXPECT_TRUE(refuses(f.pr, "sensor_range"));
    }
    {
      Fixture f;
      f.pr.robot_radius = bad;
      EXPECT_TRUE(refuses(f.pr, "robot_radius"));
    }
    {
      Fixture f;
      f.pr.time = bad;
      EXPECT_TRUE(refuses(f.pr, "time"));
    }
    {
      Fixture f;
      f.pr.bounds.max.x = bad;
      EXPECT_TRUE(refuses(f.pr, "bounds.max"));
    }
    {
      Fixture f;
      f.obstacles[1].position.x = bad;
      EXPECT_TRUE(refuses(f.pr, "obstacles[1].position"));
    }
    {
      Fixture f;
      f.obstacles[0].velocity.y = bad;
      EXPECT_TRUE(refuses(f.pr, "obstacles[0].velocity"));
    }
    {
      Fixture f;
      f.obstacles[1].radius = bad;
      EXPECT_TRUE(refuses(f.pr, "obstacles[1].radius"));
    }
  }
}

TEST(ValidateProblem, RefusesWhatAFileRefuses) {
  {
    Fixture f;  // 1e300 and just past the coordinate limit
    f.pr.robot = {1e300, 50};
    EXPECT_TRUE(refuses(f.pr, "robot"));
    f.pr.robot = {ProblemLimits::kMaxCoordinate * 1.0000001, 50};
    EXPECT_TRUE(refuses(f.pr, "robot"));
  }
  {
    Fixture f;  // sensor_range / step = 15 / 1e-300
    f.pr.max_speed = 1e-300;
    EXPECT_TRUE(refuses(f.pr, "sensor_range"));
  }
  {
    Fixture f;  // 500 / (1 x 1) = 500 half cells is the largest map
    f.pr.sensor_range = 500;
    EXPECT_EQ(validateProblem(f.pr), "");
    f.pr.sensor_range = 500.5;
    EXPECT_TRUE(refuses(f.pr, "sensor_range"));
  }
  {
    Fixture f;
    f.pr.max_speed = 2e6;
    EXPECT_TRUE(refuses(f.pr, "max_speed"));
    f.pr.max_speed = 0;
    EXPECT_TRUE(refuses(f.pr, "max_speed"));
    f.pr.max_speed = -1;
    EXPECT_TRUE(refuses(f.pr, "max_speed"));
  }
  {
    Fixture f;
    f.pr.time_step = 0;
    EXPECT_TRUE(refuses(f.pr, "time_step"));
    f.pr.time_step = 2e6;
    EXPECT_TRUE(refuses(f.pr, "time_step"));
  }
  {
    Fixture f;
    f.pr.sensor_range = 0;
    EXPECT_TRUE(refuses(f.pr, "sensor_range"));
  }
  {
    Fixture f;
    f.pr.robot_radius = -0.5;
    EXPECT_TRUE(refuses(f.pr, "robot_radius"));
  }
  {
    Fixture f;
    f.pr.time = -1;
    EXPECT_TRUE(refuses(f.pr, "time"));
  }
  {
    Fixture f;
    f.obstacles[0].radius = 0;
    EXPECT_TRUE(refuses(f.pr, "obstacles[0].radius"));
    f.obstacles[0].radius = 2e9;
    EXPECT_TRUE(refuses(f.pr, "obstacles[0].radius"));
  }
  {
    Fixture f;  // speed sqrt(2) x 1e6 > 1e6 although each component is at the limit
    f.obstacles[1].velocity = {1e6, 1e6};
    EXPECT_TRUE(refuses(f.pr, "obstacles[1].velocity"));
  }
  {
    Fixture f;
    f.obstacles[1].position = {-2e9, 0};
    EXPECT_TRUE(refuses(f.pr, "obstacles[1].position"));
  }
}

TEST(ValidateProblem, RefusesBadBoundsAndPointsOutsideThem) {
  {
    Fixture f;
    f.pr.bounds.min = {100, 0};  // min.x == max.x
    EXPECT_TRUE(refuses(f.pr, "bounds"));
  }
  {
    Fixture f;
    f.pr.robot = {-1, 50};
    EXPECT_TRUE(refuses(f.pr, "robot"));
  }
  {
    Fixture f;
    f.pr.goal.position = {101, 50};
    EXPECT_TRUE(refuses(f.pr, "goal.position"));
  }
  {
    Fixture f;
    f.pr.goal.knowledge = GoalKnowledge::kBearing;
    f.pr.goal.bearing = {1, 1};
    EXPECT_TRUE(refuses(f.pr, "goal.bearing"));
    f.pr.goal.bearing = {kNan, 0};
    EXPECT_TRUE(refuses(f.pr, "goal.bearing"));
  }
}

TEST(ValidateProblem, RefusesAStepUnderThePrecisionOfTheCoordinates) {
  Fixture f;  // robot at 1e8: steps below 1e8 x 1e-9 = 0.1 are refused
  f.pr.bounds = {{0, 0}, {1e9, 1e9}};
  f.pr.robot = {1e8, 50};
  f.pr.max_speed = 0.05;
  f.pr.sensor_range = 10;  // 200 half cells, within the map limit
  EXPECT_TRUE(refuses(f.pr, "max_speed"));
  f.pr.max_speed = 0.2;
  EXPECT_EQ(validateProblem(f.pr), "");
}

TEST(ValidateProblem, MessageNamesTheValue) {
  Fixture f;
  f.obstacles[1].radius = -3;
  EXPECT_EQ(validateProblem(f.pr), "obstacles[1].radius: must be > 0 and <= 1000000000 (got -3)");
  f.obstacles[1].radius = kNan;
  EXPECT_EQ(validateProblem(f.pr), "obstacles[1].radius: must be finite (got nan)");
}

// validateRobot sees the robot's own fields only: a cycle's bad time, step, bounds, goal or
// obstacle passes it (validateProblem refuses each), a bad robot field does not.
TEST(ValidateRobot, ChecksTheRobotsOwnFieldsOnly) {
  Fixture f;
  EXPECT_EQ(validateRobot(f.pr), "");
  f.pr.time = kNan;
  f.pr.time_step = 0;
  f.pr.bounds = {{100, 100}, {0, 0}};
  f.pr.goal.position = {kNan, 0};
  f.obstacles[0].radius = -1;
  EXPECT_EQ(validateRobot(f.pr), "");
  EXPECT_TRUE(refuses(f.pr, "time"));  // the first of them validateProblem meets
  auto refusedBy = [](const PlanningProblem& pr, const std::string& field) {
    return validateRobot(pr).rfind(field + ": ", 0) == 0;
  };
  {
    Fixture g;
    g.pr.robot = {kInf, 0};
    EXPECT_TRUE(refusedBy(g.pr, "robot"));
  }
  {
    Fixture g;
    g.pr.robot_radius = -1;
    EXPECT_TRUE(refusedBy(g.pr, "robot_radius"));
  }
  {
    Fixture g;
    g.pr.max_speed = 0;
    EXPECT_TRUE(refusedBy(g.pr, "max_speed"));
  }
  {
    Fixture g;
    g.pr.sensor_range = kNan;
    EXPECT_TRUE(refusedBy(g.pr, "sensor_range"));
  }
  {
    Fixture g;
    g.pr.goal.tolerance = -0.1;
    EXPECT_TRUE(refusedBy(g.pr, "goal.tolerance"));
  }
  {
    Fixture g;
    g.pr.heading = kNan;
    EXPECT_TRUE(refusedBy(g.pr, "heading"));
  }
  {
    Fixture g;
    g.pr.velocity.w = kInf;
    EXPECT_TRUE(refusedBy(g.pr, "velocity"));
  }
  {
    Fixture g;
    g.pr.limits.max_angular_accel = 0;
    EXPECT_EQ(validateRobot(g.pr), "limits.max_angular_accel: must be > 0 (got 0)");
  }
}

TEST(ResampleAtSteps, PointsOneStepApartThenTheEnd) {
  std::vector<Vec2> out;
  resampleAtSteps({{0, 0}, {2.5, 0}}, 1.0, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[1], (Vec2{1, 0}));
  EXPECT_EQ(out[2], (Vec2{2, 0}));
  EXPECT_EQ(out[3], (Vec2{2.5, 0}));
}

TEST(ResampleAtSteps, ABadStepGivesJustTheStart) {
  for (double step : {0.0, -1.0, kNan, kInf}) {
    std::vector<Vec2> out;
    resampleAtSteps({{0, 0}, {5, 0}}, step, out);
    ASSERT_EQ(out.size(), 1u) << step;
    EXPECT_EQ(out[0], (Vec2{0, 0}));
  }
}

TEST(ResampleAtSteps, ATinyStepStopsAtTheLimit) {
  // 1 / 1e-300 points would never end; the first kMaxResampledPoints are one
  // step apart.
  std::vector<Vec2> out;
  resampleAtSteps({{0, 0}, {1, 0}}, 1e-300, out);
  EXPECT_EQ(out.size(), kMaxResampledPoints);
  // A step below the slack that was absolute (1e-12): a zero-length segment
  // emits nothing.
  out.clear();
  resampleAtSteps({{3, 4}, {3, 4}}, 1e-13, out);
  EXPECT_EQ(out.size(), 1u);
  // A far robot: 1e300 apart, the step at 1.
  out.clear();
  resampleAtSteps({{1e300, 0}, {0, 0}}, 1.0, out);
  EXPECT_EQ(out.size(), kMaxResampledPoints);
  for (const Vec2& p : out) ASSERT_TRUE(isFinite(p));
}

}  // namespace
}  // namespace gaplan
