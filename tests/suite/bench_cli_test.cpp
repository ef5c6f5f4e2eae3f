#include <gtest/gtest.h>

#include "gaplan/render/tables.hpp"
#include "gaplan/suite/harness.hpp"

namespace gaplan {
namespace {

TEST(BenchCli, Shards) {
  int k = -1, m = -1;
  EXPECT_EQ(parseShard("1/4", k, m), "");
  EXPECT_EQ(k, 1);
  EXPECT_EQ(m, 4);
  for (const char* bad :
       {"4/4", "-1/2", "1/0", "1/", "/2", "1/2/3", "a/b", " 1/2", "1/2 ", "0x1/2", "+1/2"})
    EXPECT_EQ(parseShard(bad, k, m),
              std::string("--shard ") + bad + ": expected K/M with 0 <= K < M")
        << bad;
  // Runs 0..9 in 3 shards: 0,3,6,9 / 1,4,7 / 2,5,8.
  EXPECT_EQ(runsInShard(10, 0, 3), 4);
  EXPECT_EQ(runsInShard(10, 1, 3), 3);
  EXPECT_EQ(runsInShard(10, 2, 3), 3);
  EXPECT_EQ(runsInShard(2, 3, 4), 0);
}

TEST(BenchCli, PlannerLists) {
  std::vector<PlannerVariant> v;
  EXPECT_EQ(parsePlannerList("ga,vo:margin=0.2,", v), "");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].label, "vo:margin=0.2");
  EXPECT_EQ(v[1].params.front().origin, "--planner vo:margin=0.2: margin");
  EXPECT_EQ(parsePlannerList("", v), "--planner: no planner given");
  EXPECT_EQ(parsePlannerList("ga,ga", v), "--planner: \"ga\" is given twice");
  EXPECT_EQ(parsePlannerList("ga,,vo", v), "--planner: planner \"\": empty name");
  EXPECT_EQ(checkTable1Rows({20, 1000001}), "--rows: 1000001 is out of range");
  EXPECT_EQ(convergencePictureName("table1", "ga:population=20", "80"),
            "table1-convergence-ga_population_20-80.svg");
}

// A hand-made result: two runs of 89 and 93 steps (std of {89, 93} = 2.83), one contact.
TEST(BenchCli, TableTextAndConvergencePick) {
  BenchResult b;
  b.suite = "crowds";
  b.runs = 2;
  b.seed = 5;
  PlannerResult ga{"ga", {}};
  RowResult row;
  row.label = "zara";
  RunRecord r0, r1;
  r0.run = 0, r0.reached = true, r0.steps = 89, r0.collisions = 1;
  r1.run = 1, r1.reached = false, r1.steps = 93;
  r0.convergence = {{2.0, 4.0}, {1.0, 3.0}};
  r1.convergence = {{4.0, 6.0}, {3.0, 5.0}};
  row.runs = {r0, r1};
  ga.rows.push_back(row);
  PlannerResult straight{"straight", {row}};
  for (auto& r : straight.rows[0].runs) r.convergence.clear();
  b.planners = {straight, ga};
  const std::string text = benchTableText(b);
  // A crowd row names its scene, with no density (0.00 for every scene before).
  EXPECT_NE(text.find("zara                   |      89      93   91.00    2.83 |       0       1  "
                      "  0.50    0.71 |   1/2"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\nscene                  |"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.00 |      89"), std::string::npos) << text;
  EXPECT_EQ(text.find("paper"), std::string::npos);  // the paper's table only beside table1

  // A planner that searches once and replays (the oracle): ms per search, marked replayed.
  // 3 + 1 ms over 2 searches = 2 ms per search.
  PlannerResult oracle{"oracle", {row}};
  oracle.rows[0].runs[0].plan_ms = {3.0, 0.0, 0.0};
  oracle.rows[0].runs[0].searches = 1;
  oracle.rows[0].runs[1].plan_ms = {1.0, 0.0};
  oracle.rows[0].runs[1].searches = 1;
  BenchResult o = b;
  o.planners = {oracle};
  const std::string otext = benchTableText(o);
  EXPECT_NE(otext.find("|   1/2   |    2.000 replayed\n"), std::string::npos) << otext;
  EXPECT_NE(otext.find("ms: per search it made"), std::string::npos) << otext;
  const auto pick = pickConvergence(b, "");
  ASSERT_TRUE(pick.row);
  EXPECT_EQ(pick.planner->name, "ga");
  EXPECT_FALSE(pickConvergence(b, "nosuch").row);
  EXPECT_EQ(convergenceText(b),
            "\nconvergence ga row zara (generation: min mean, averaged over cycles and runs)\n"
            "  0        3.000        5.000\n  1        2.000        4.000\n");
}

}  // namespace
}  // namespace gaplan
