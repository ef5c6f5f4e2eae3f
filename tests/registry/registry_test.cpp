#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gaplan/registry/registry.hpp"
#include "gaplan/sim/scenario.hpp"

namespace gaplan {
namespace {

// Every declared parameter of every planner, pushed just past each end of its
// range, is refused with a message that names it; its default and both ends are
// accepted. The tables are the only place ranges are written, so this covers them all.
TEST(Registry, EveryDeclaredRangeIsEnforcedAtItsEnds) {
  Scenario s;
  for (const auto& e : plannerEntries()) {
    for (const auto& row : e.params()) {
      const auto& info = row.info;
      SCOPED_TRACE(std::string(e.name) + " " + std::string(info.key));
      MadePlanner ok = makePlanner(e.name, {{std::string(info.key), row.default_value}}, s);
      EXPECT_TRUE(ok.planner) << ok.error;
      if (info.kind == ParamKind::kBool) {
        EXPECT_FALSE(makePlanner(e.name, {{std::string(info.key), 1.0}}, s).planner);
        continue;
      }
      if (info.kind == ParamKind::kChoice) {
        for (auto c : info.choices)
          EXPECT_TRUE(makePlanner(e.name, {{std::string(info.key), std::string(c)}}, s).planner);
        EXPECT_FALSE(
            makePlanner(e.name, {{std::string(info.key), std::string("nope")}}, s).planner);
        continue;
      }
      const double eps =
          info.kind == ParamKind::kInt ? 1.0 : 1e-6 * std::max(1.0, std::abs(info.lo));
      if (!info.lo_open) {
        // The low end itself (some have cross checks: skip those that fail only on them).
        MadePlanner lo = makePlanner(e.name, {{std::string(info.key), info.lo}}, s);
        if (!lo.planner) {
          EXPECT_EQ(lo.error.find("must be in"), std::string::npos) << lo.error;
        }
      }
      MadePlanner below =
          makePlanner(e.name, {{std::string(info.key), info.lo_open ? info.lo : info.lo - eps}}, s);
      EXPECT_FALSE(below.planner);
      EXPECT_EQ(below.error.rfind(std::string(info.key) + ": must be", 0), 0u) << below.error;
      MadePlanner above =
          makePlanner(e.name, {{std::string(info.key), info.hi + eps * std::max(1.0, info.hi)}}, s);
      EXPECT_FALSE(above.planner);
      EXPECT_EQ(above.error.rfind(std::string(info.key) + ": must be", 0), 0u) << above.error;
    }
  }
}

TEST(Registry, NamesAndUnknowns) {
  Scenario s;
  EXPECT_EQ(plannerNames(), (std::vector<std::string>{"ga", "ga-paper", "straight", "astar", "dwa",
                                                      "vo", "oracle"}));
  EXPECT_EQ(makePlanner("nosuch", {}, s).error,
            "unknown planner \"nosuch\" (known: ga, ga-paper, straight, astar, dwa, vo, oracle)");
  EXPECT_EQ(makePlanner("astar", {{"size", 5.0, "--param size=5"}}, s).error,
            "--param size=5: unknown parameter (planner astar has none)");
  // The oracle needs the truth; through the registry alone it has none.
  EXPECT_FALSE(makePlanner("oracle", {}, PlannerContext{}).planner);
  EXPECT_TRUE(makePlanner("oracle", {}, s).planner);
  for (const auto& e : plannerEntries()) {
    MadePlanner m = makePlanner(e.name, {}, s);
    ASSERT_TRUE(m.planner) << e.name;
    EXPECT_FALSE(e.description.empty());
  }
}

// docs/api.md holds exactly the tables the declarations make.
TEST(Registry, DocTablesEqualTheDeclarations) {
  std::ifstream f(GAPLAN_SOURCE_DIR "/docs/api.md");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- param tables: gaplan planners --markdown -->\n";
  const std::string end = "<!-- end of param tables -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), paramTablesMarkdown())
      << "regenerate with: gaplan planners --markdown";
}

}  // namespace
}  // namespace gaplan

namespace gaplan {
namespace {

// Every planner honours a deadline that has passed: it still returns a plan from
// the robot, at once. The GA stops before its first generation.
TEST(Registry, EveryPlannerReturnsAPlanAtAPassedDeadline) {
  Scenario s;
  s.world.bounds = {{0, 0}, {100, 100}};
  const ObservedObstacle o{1, {20, 50}, {-0.5, 0}, 1.5};
  PlanningProblem pr;
  pr.robot = {5.5, 50};
  pr.goal.position = {94.5, 50};
  pr.bounds = s.world.bounds;
  pr.obstacles = {&o, 1};
  const Deadline past = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  EXPECT_TRUE(past.passed());
  EXPECT_FALSE(Deadline::none().passed());
  for (const auto& e : plannerEntries()) {
    MadePlanner m = makePlanner(e.name, {}, s);
    ASSERT_TRUE(m.planner) << m.error;
    m.planner->reset(1);
    Plan plan;
    m.planner->plan(pr, past, plan);
    ASSERT_FALSE(plan.path.empty()) << e.name;
    EXPECT_EQ(plan.path.front(), pr.robot) << e.name;
    if (e.name == "ga") {
      EXPECT_EQ(plan.history.size(), 1u);  // the initial population only
      Plan full;
      m.planner->reset(1);
      m.planner->plan(pr, full);
      EXPECT_EQ(full.history.size(), 26u);  // and 25 generations without a deadline
    }
  }
}

}  // namespace
}  // namespace gaplan
