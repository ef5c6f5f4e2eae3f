#include <gtest/gtest.h>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

TEST(ScenarioIo, GeneratedScenariosRoundTripBitForBit) {
  for (int n : {0, 20, 200}) {
    const Scenario s = table1Scenario(n, 11, 4);
    const std::string text = scenarioToJson(s);
    const LoadedScenario l = parseScenario(text, "gen");
    ASSERT_TRUE(l.scenario) << l.error;
    EXPECT_EQ(scenarioToJson(*l.scenario), text);
    ASSERT_EQ(l.scenario->obstacles.size(), s.obstacles.size());
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_EQ(l.scenario->obstacles[i].position, s.obstacles[i].position);
      EXPECT_EQ(l.scenario->obstacles[i].velocity, s.obstacles[i].velocity);
    }
  }
}

TEST(ScenarioIo, DefaultsAsDocumented) {
  const LoadedScenario l = parseScenario(
      R"({"format": "gaplan-scenario/1", "world": {"min": [-10, -10], "max": [10, 10]},
          "robot": {"start": [-5, 0], "goal": [5, 0], "max_speed": 2},
          "obstacles": [{"radius": 1, "position": [0, 3], "velocity": [0, 0]},
                        {"id": 9, "radius": 1, "track": [[0, 1, 1]]}]})",
      "x.json");
  ASSERT_TRUE(l.scenario) << l.error;
  const Scenario& s = *l.scenario;
  EXPECT_EQ(s.world.walls, Walls::kBounce);
  EXPECT_EQ(s.time_step, 1.0);
  EXPECT_EQ(s.max_steps, 1000);
  EXPECT_EQ(s.robot.radius, 0.0);
  EXPECT_EQ(s.robot.sensor_range, 15.0);
  EXPECT_EQ(s.goalTolerance(), 1.0);  // half of max_speed x time_step
  EXPECT_EQ(s.robot.goal_knowledge, GoalKnowledge::kPosition);
  EXPECT_EQ(s.planner.name, "ga");
  EXPECT_EQ(s.planner.seed, 1u);
  EXPECT_EQ(s.obstacles[0].id, 10);  // numbered after the largest given id
  EXPECT_EQ(s.obstacles[1].id, 9);
}

TEST(ScenarioIo, ErrorsNameTheFileAndThePointer) {
  const char* base = R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
      "robot": {"start": [1, 1], "goal": [9, 9]}, "obstacles": [{"radius": 1, "position": [2, 2],
      "velocity": [0, "fast"]}]})";
  EXPECT_EQ(parseScenario(base, "f.json").error, "f.json: /obstacles/0/velocity/1: must be a number, not a string");
}

}  // namespace
}  // namespace gaplan
