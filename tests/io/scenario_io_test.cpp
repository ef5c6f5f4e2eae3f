#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <numbers>

#include "gaplan/geometry/random.hpp"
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

TEST(ScenarioIo, RobotModelKeysRoundTripAndDefaultsWriteNone) {
  Scenario s = table1Scenario(20, 11, 4);
  const std::string plain = scenarioToJson(s);
  EXPECT_EQ(plain.find("model"), std::string::npos);  // today's files write as before
  EXPECT_EQ(plain.find("heading"), std::string::npos);
  EXPECT_EQ(plain.find("max_accel"), std::string::npos);
  s.robot.model = RobotModel::kUnicycle;
  s.robot.heading = -0.25;
  s.robot.limits = {1.0, 0.5, 1.5};
  const std::string text = scenarioToJson(s);
  const LoadedScenario l = parseScenario(text, "uni.json");
  ASSERT_TRUE(l.scenario) << l.error;
  EXPECT_EQ(scenarioToJson(*l.scenario), text);
  EXPECT_EQ(l.scenario->robot.model, RobotModel::kUnicycle);
  EXPECT_EQ(l.scenario->robot.heading, -0.25);
  EXPECT_EQ(l.scenario->robot.limits.max_angular_speed, 1.0);
  EXPECT_EQ(l.scenario->robot.limits.max_accel, 0.5);
  EXPECT_EQ(l.scenario->robot.limits.max_angular_accel, 1.5);
  // Absent: holonomic, towards the goal, no limit; a holonomic robot takes max_accel.
  const LoadedScenario d = parseScenario(
      R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
          "robot": {"start": [1, 1], "goal": [1, 5], "max_accel": 2}})",
      "h.json");
  ASSERT_TRUE(d.scenario) << d.error;
  EXPECT_EQ(d.scenario->robot.model, RobotModel::kHolonomic);
  EXPECT_TRUE(std::isnan(d.scenario->robot.heading));
  EXPECT_DOUBLE_EQ(d.scenario->robot.startHeading(),
                   std::numbers::pi / 2);  // (1, 1) towards (1, 5)
  EXPECT_EQ(d.scenario->robot.limits.max_accel, 2.0);
  EXPECT_FALSE(std::isfinite(d.scenario->robot.limits.max_angular_speed));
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
  EXPECT_EQ(parseScenario(base, "f.json").error,
            "f.json: /obstacles/0/velocity/1: must be a number, not a string");
}

// Scenario text with values drawn from the whole accepted range, their edges most
// often (ids at the id limits or left to be numbered, goal_tolerance absent or at
// 10^9 with a step of 10^12, seeds up to 2^63 - 1 also written as doubles).
std::string randomScenarioText(std::uint64_t seed) {
  using nlohmann::json;
  Rng rng(Rng::mix(seed, 0x10ad));
  const auto pick = [&](std::initializer_list<double> edges, double lo, double hi) {
    const std::size_t k = rng.below(edges.size() + 1);
    return k < edges.size() ? *(edges.begin() + k) : rng.uniform(lo, hi);
  };
  constexpr double L = ScenarioLimits::kMaxCoordinate;
  const double lo = pick({-L, 0, -1e-300}, -L, L - 1);
  const double hi = pick({L}, lo + 1e-6 * (std::abs(lo) + 1), L);
  json j = {
      {"format", "gaplan-scenario/1"},
      {"world",
       {{"min", {lo, lo}}, {"max", {hi, hi}}, {"walls", rng.uniform() < 0.5 ? "open" : "bounce"}}}};
  if (rng.uniform() < 0.5) j["name"] = "n" + std::to_string(seed);
  j["time_step"] = pick({1e6, 1e-9, 1}, 1e-3, 10);
  j["max_steps"] =
      rng.uniform() < 0.5 ? json(ScenarioLimits::kMaxSteps) : json(1 + rng.belowInt(1000));
  json r = {{"start", {lo, hi}},
            {"goal", {hi, lo}},
            {"max_speed", pick({1e6, 1e-9}, 0.1, 10)},
            {"sensor_range", pick({1e-9, 1}, 1e-3, 5)}};
  if (rng.uniform() < 0.5) r["goal_tolerance"] = pick({0, L}, 0, 10);
  if (rng.uniform() < 0.5) r["radius"] = pick({0, L}, 0, 3);
  j["robot"] = r;
  constexpr std::int64_t kId = ScenarioLimits::kMaxId;
  json os = json::array();
  const std::int64_t ids[] = {-kId - 1, kId - 8, 0, -1, 7};
  for (int i = 0, n = rng.belowInt(8); i < n; ++i) {
    json o = {{"radius", pick({L, 1e-300}, 0.1, 3)}};
    if (rng.uniform() < 0.6) o["id"] = ids[rng.belowInt(5)] + i;
    if (rng.uniform() < 0.5) {
      o["position"] = {pick({lo, hi}, lo, hi), pick({lo, hi}, lo, hi)};
      o["velocity"] = {pick({1e6, -1e6, 0}, -1, 1), 0.0};
    } else {
      json tr = json::array();
      double t = pick({-L, 0}, -5, 5);
      for (int k = 0, m = 1 + rng.belowInt(4); k < m; ++k, t += rng.uniform(0.5, 2))
        tr.push_back({t, lo, hi});
      o["track"] = tr;
    }
    os.push_back(o);
  }
  j["obstacles"] = os;
  const std::uint64_t seeds[] = {0, 1, std::numeric_limits<std::int64_t>::max(), 1ull << 53};
  json pl = {{"name", "straight"}};
  const std::uint64_t sd = seeds[rng.belowInt(4)];
  pl["seed"] = rng.uniform() < 0.3 && sd <= (1ull << 53) ? json(static_cast<double>(sd)) : json(sd);
  j["planner"] = pl;
  return j.dump();
}

// Every scenario that loads writes back to text that loads to the same values.
TEST(ScenarioIo, WhatLoadsRoundTrips) {
  int loaded = 0;
  for (std::uint64_t k = 0; k < 3000; ++k) {
    const std::string text = randomScenarioText(k);
    const LoadedScenario a = parseScenario(text, "a");
    if (!a.scenario) continue;
    ++loaded;
    const std::string again = scenarioToJson(*a.scenario);
    const LoadedScenario b = parseScenario(again, "b");
    ASSERT_TRUE(b.scenario) << "seed " << k << ": " << b.error << "\n" << text;
    EXPECT_EQ(scenarioToJson(*b.scenario), again) << "seed " << k;
    const Scenario &x = *a.scenario, &y = *b.scenario;
    EXPECT_EQ(x.planner.seed, y.planner.seed);
    EXPECT_EQ(x.goalTolerance(), y.goalTolerance());
    ASSERT_EQ(x.obstacles.size(), y.obstacles.size());
    for (std::size_t i = 0; i < x.obstacles.size(); ++i) {
      EXPECT_EQ(x.obstacles[i].id, y.obstacles[i].id) << "seed " << k;
      EXPECT_EQ(x.obstacles[i].track.size(), y.obstacles[i].track.size());
    }
  }
  EXPECT_GT(loaded, 1000);  // the generator mostly makes valid files
}

// The cases of issue 14.8 by name.
TEST(ScenarioIo, LoadAndWriteAgreeAtTheLimits) {
  const std::string head =
      R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
      "robot": {"start": [1, 1], "goal": [9, 9], "max_speed": 1000000, "sensor_range": 1e9}, "time_step": 10000,)";
  // The default goal tolerance, half a step (5e9 here, 5e11 at the largest step),
  // is not written when it passes the file's 10^9.
  for (const char* tail :
       {R"("obstacles": [{"id": 4611686018427387902, "radius": 1, "position": [2, 2],
                                             "velocity": [0, 0]}, {"radius": 1, "position": [3, 3], "velocity": [0, 0]}]})",
        R"("planner": {"seed": 9223372036854775807}})",
        R"("planner": {"seed": 9.2233720368547748e18}})"}) {
    const LoadedScenario a = parseScenario(head + tail, "a");
    ASSERT_TRUE(a.scenario) << a.error;
    const LoadedScenario b = parseScenario(scenarioToJson(*a.scenario), "b");
    ASSERT_TRUE(b.scenario) << b.error;
    EXPECT_EQ(scenarioToJson(*a.scenario), scenarioToJson(*b.scenario));
  }
  EXPECT_EQ(parseScenario(head + R"("planner": {"seed": 9223372036854775807.0}})", "f").error,
            "f: /planner/seed: must be in [0, 9223372036854775807]");
}

TEST(ScenarioIo, LaserSensingRoundTripsWithDefaults) {
  const LoadedScenario d = parseScenario(
      R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
          "robot": {"start": [1, 1], "goal": [9, 9], "sensor_range": 4},
          "sensing": {"model": "laser"}})",
      "laser");
  ASSERT_TRUE(d.scenario) << d.error;
  const SensingSpec& sp = *d.scenario->sensing;
  EXPECT_EQ(sp.model, SensingModel::kLaser);
  EXPECT_EQ(sp.laser.beams, 720);
  EXPECT_EQ(sp.laser.range_noise, 0.01);
  EXPECT_EQ(sp.laser.max_range, 4.0);  // the robot's sensor range
  EXPECT_EQ(sp.laser.fov, 2.0 * std::numbers::pi);
  Scenario s = *d.scenario;
  s.sensing->laser.beams = 1081;
  s.sensing->laser.fov = 4.71238898;
  s.sensing->laser.range_noise = 0.03;
  s.sensing->laser.max_range = 30.0;
  s.sensing->seed = 77;
  const std::string text = scenarioToJson(s);
  const LoadedScenario l = parseScenario(text, "again");
  ASSERT_TRUE(l.scenario) << l.error;
  const SensingSpec& r = *l.scenario->sensing;
  EXPECT_EQ(r.model, SensingModel::kLaser);
  EXPECT_EQ(r.laser.beams, 1081);
  EXPECT_EQ(r.laser.fov, 4.71238898);
  EXPECT_EQ(r.laser.range_noise, 0.03);
  EXPECT_EQ(r.laser.max_range, 30.0);
  EXPECT_EQ(r.seed, 77u);
  EXPECT_EQ(scenarioToJson(*l.scenario), text);
  // 2 pi as typed is the full circle.
  const LoadedScenario typed = parseScenario(
      R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
          "robot": {"start": [1, 1], "goal": [9, 9]}, "sensing": {"model": "laser", "fov": 6.2832}})",
      "typed");
  ASSERT_TRUE(typed.scenario) << typed.error;
  EXPECT_TRUE(typed.scenario->sensing->laser.fullCircle());
}

TEST(ScenarioIo, LaserSensingErrorsNameTheField) {
  auto err = [](const std::string& sensing) {
    return parseScenario(
               R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
        "robot": {"start": [1, 1], "goal": [9, 9]}, "sensing": )" +
                   sensing + "}",
               "f.json")
        .error;
  };
  EXPECT_EQ(err(R"({"model": "sonar"})"),
            "f.json: /sensing/model: must be \"detections\" or \"laser\"");
  EXPECT_EQ(err(R"({"model": "laser", "beams": 0})"),
            "f.json: /sensing/beams: must be in [1, 36000]");
  EXPECT_EQ(err(R"({"model": "laser", "beams": 2.5})"),
            "f.json: /sensing/beams: must be an integer, not a fraction");
  EXPECT_EQ(err(R"({"model": "laser", "beams": "many"})"),
            "f.json: /sensing/beams: must be an integer, not a string");
  EXPECT_EQ(err(R"({"model": "laser", "range_noise": -0.1})"),
            "f.json: /sensing/range_noise: must be >= 0 and <= 1000000000 (got -0.1)");
  EXPECT_EQ(err(R"({"model": "laser", "max_range": 0})"),
            "f.json: /sensing/max_range: must be > 0 and <= 1000000000 (got 0)");
  EXPECT_EQ(err(R"({"model": "laser", "fov": 7})"),
            "f.json: /sensing/fov: must be > 0 and <= 6.283285307179586 (got 7)");
  EXPECT_EQ(err(R"({"model": "laser", "position_noise": 0.1})"),
            "f.json: /sensing/position_noise: is not for model \"laser\" (its keys: beams, "
            "range_noise, max_range, fov, seed)");
  EXPECT_EQ(err(R"({"beams": 360})"),
            "f.json: /sensing/beams: is for model \"laser\" only (give \"model\": \"laser\")");
  EXPECT_EQ(err(R"({"model": "laser", "angle": 1})"),
            "f.json: /sensing/angle: unknown key (allowed here: model, position_noise, dropout, "
            "latency, velocity, seed, beams, range_noise, max_range, fov)");
}

}  // namespace
}  // namespace gaplan

namespace gaplan {
namespace {

TEST(ScenarioIo, SensingRoundTripsAndIsOptional) {
  Scenario s = table1Scenario(20, 11, 4);
  EXPECT_EQ(scenarioToJson(s).find("sensing"), std::string::npos);  // none: none written
  const LoadedScenario none = parseScenario(scenarioToJson(s), "none");
  ASSERT_TRUE(none.scenario) << none.error;
  EXPECT_FALSE(none.scenario->sensing.has_value());
  s.sensing = SensingSpec{.position_noise = 0.05,
                          .dropout = 0.1,
                          .latency = 1,
                          .velocity = VelocitySource::kEstimated,
                          .seed = 9007199254740993ULL};
  const std::string text = scenarioToJson(s);
  const LoadedScenario l = parseScenario(text, "sensing");
  ASSERT_TRUE(l.scenario) << l.error;
  ASSERT_TRUE(l.scenario->sensing.has_value());
  const SensingSpec& r = *l.scenario->sensing;
  EXPECT_EQ(r.position_noise, 0.05);
  EXPECT_EQ(r.dropout, 0.1);
  EXPECT_EQ(r.latency, 1);
  EXPECT_EQ(r.velocity, VelocitySource::kEstimated);
  EXPECT_EQ(r.seed, 9007199254740993ULL);  // past 2^53: read as an integer, not a double
  EXPECT_EQ(scenarioToJson(*l.scenario), text);
  // Every key is optional: an empty object is a noiseless, given, on-time sensor.
  const LoadedScenario e = parseScenario(
      R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]},
          "robot": {"start": [1, 1], "goal": [9, 9]}, "sensing": {}})",
      "empty");
  ASSERT_TRUE(e.scenario) << e.error;
  ASSERT_TRUE(e.scenario->sensing.has_value());
  EXPECT_EQ(e.scenario->sensing->velocity, VelocitySource::kGiven);
  EXPECT_EQ(e.scenario->sensing->latency, 0);
}

}  // namespace
}  // namespace gaplan
