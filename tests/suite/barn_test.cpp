// The barn suite: the reader refuses what is not a BARN world file, the grid holds
// exactly the file's cells, the split is by index, and every world of
// data/barn/worlds.json has a way through for the suite's robot.
#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "gaplan/io/barn_io.hpp"
#include "gaplan/suite/barn.hpp"
#include "gaplan/suite/shortest_path.hpp"

namespace gaplan {
namespace {

const std::string kWorlds = std::string(GAPLAN_SOURCE_DIR) + "/data/barn/worlds.json";

TEST(BarnIo, RefusesWhatIsNotAWorldFile) {
  const auto err = [](const char* text) { return parseBarnWorlds(text, "w.json").error; };
  EXPECT_EQ(err("[1]"), "w.json: worlds: expected an object from BARN index to cells");
  EXPECT_EQ(err(R"({"worlds":{}})"), "w.json: worlds: no world");
  EXPECT_EQ(err(R"({"worlds":{"300":[]}})"),
            "w.json: worlds: key \"300\" is not a BARN index 0-299");
  EXPECT_EQ(err(R"({"worlds":{"07":[]}})"), "w.json: worlds: key \"07\" is not a BARN index 0-299");
  EXPECT_EQ(err(R"({"worlds":{"7":[[1]]}})"),
            "w.json: worlds.7[0]: expected [col, row], two integers");
  EXPECT_EQ(err(R"({"worlds":{"7":[[1.5, 2]]}})"),
            "w.json: worlds.7[0]: expected [col, row], two integers");
  EXPECT_EQ(err(R"({"worlds":{"7":[[0,0],[30,2]]}})"),
            "w.json: worlds.7[1]: [30, 2] is off the grid (col 0-29, row 0-93)");
  // The start (-2.25, 3.0) lies on the corner of columns 14, 15 and rows 19, 20.
  EXPECT_EQ(err(R"({"worlds":{"7":[[15,20]]}})"),
            "w.json: worlds.7[0]: [15, 20] covers the robot's start");
  EXPECT_EQ(err(R"({"worlds":{"7":[[14,86]]}})"),
            "w.json: worlds.7[0]: [14, 86] covers the robot's goal");
  // 0.2 m from the start's corner point: column 16 begins at x = -2.1, 0.15 m away.
  EXPECT_EQ(err(R"({"worlds":{"7":[[17,20]]}})"), "");
}

TEST(BarnSuite, TheGridHoldsExactlyTheFileCells) {
  const LoadedBarn b = parseBarnWorlds(R"({"worlds":{"4":[[0,0],[29,5],[3,63]]}})", "w");
  ASSERT_EQ(b.error, "");
  const Scenario s = barnScenario(b.worlds[0], 1);
  EXPECT_EQ(s.name, "barn-4");
  const OccupancyGrid& g = s.world.statics->grid;
  ASSERT_EQ(g.width, 30);
  ASSERT_EQ(g.height, 94);
  std::set<std::size_t> want = {0, 5 * 30 + 29, 63 * 30 + 3};
  for (std::size_t i = 0; i < g.occupied.size(); ++i)
    EXPECT_EQ(g.occupied[i] != 0, want.count(i) == 1) << i;
  // Cell (3, 63) spans x in [-4.05, -3.9], y in [9.45, 9.6].
  EXPECT_DOUBLE_EQ(s.world.statics->distance({-4.0, 9.5}, 1.0), 0.0);
  EXPECT_NEAR(s.world.statics->distance({-3.85, 9.5}, 1.0), 0.05, 1e-12);
  EXPECT_EQ(s.max_steps, 2000);
  EXPECT_DOUBLE_EQ(s.robot.start.y, 3.0);
  EXPECT_DOUBLE_EQ(s.robot.goal.y, 13.0);
}

TEST(BarnSuite, SplitByIndexAndEveryWorldHasAWayThrough) {
  LoadedBarn b = loadBarnWorlds(kWorlds);
  ASSERT_EQ(b.error, "");
  ASSERT_EQ(b.worlds.size(), 200u);
  int tune = 0, report = 0;
  for (const BarnWorld& w : b.worlds) {
    EXPECT_NE(w.index % 3, 0) << w.index;
    tune += inBarnSplit(w.index, BarnSplit::kTune);
    report += inBarnSplit(w.index, BarnSplit::kReport);
  }
  EXPECT_EQ(tune, 100);
  EXPECT_EQ(report, 100);
  auto worlds = std::make_shared<const std::vector<BarnWorld>>(std::move(b.worlds));
  const SuiteDef suite = barnSuite(worlds, 1);
  ASSERT_EQ(suite.rows.size(), 2u);
  EXPECT_EQ(suite.make(0, 0).name, "barn-1");
  EXPECT_EQ(suite.make(1, 0).name, "barn-2");
  EXPECT_EQ(suite.make(0, 99).name, "barn-298");
  EXPECT_EQ(suite.make(1, 100).name, "barn-2");  // wraps round
  for (std::size_t row = 0; row < 2; ++row)
    for (int run = 0; run < 100; ++run) {
      const Scenario s = suite.make(row, run);
      const ShortestPath sp = shortestPath(s.world, s.robot.start, s.robot.goal, s.robot.radius);
      EXPECT_TRUE(sp.found) << s.name;
      EXPECT_GE(sp.length, 10.0 - 1e-9) << s.name;  // never shorter than the straight line
    }
}

}  // namespace
}  // namespace gaplan
