// The render module: well-formed SVG for edge cases (empty history, empty bench,
// markup in titles), the recorder's choice of maps, and exact colour and tick values.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/render/charts.hpp"
#include "gaplan/render/recorder.hpp"
#include "gaplan/render/replay_html.hpp"
#include "gaplan/render/run_svg.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

// Every start tag is closed in order (enough for what the module writes: no CDATA,
// no comments).
bool wellFormed(const std::string& s) {
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z][A-Za-z0-9]*)[^<>]*?(/?)>)");
  std::size_t last = s.find("?>") + 2;
  for (auto it = std::sregex_iterator(s.begin() + static_cast<long>(last), s.end(), tag); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    if (m[1] == "/") {
      if (open.empty() || open.back() != m[2]) return false;
      open.pop_back();
    } else if (m[3] != "/") {
      open.push_back(m[2]);
    }
  }
  return open.empty();
}

TEST(Render, ConvergenceOfNothingSaysSo) {
  const std::string s = convergenceSvg({}, "empty");
  EXPECT_TRUE(wellFormed(s));
  EXPECT_NE(s.find("no generations"), std::string::npos);
}

TEST(Render, ConvergenceDrawsOnePointPerGeneration) {
  const std::string s = convergenceSvg({{10, 30}, {8, 20}, {7, 9}}, "three");
  EXPECT_TRUE(wellFormed(s));
  const auto at = s.find("class=\"min\" points=\"");
  ASSERT_NE(at, std::string::npos);
  const auto end = s.find('"', at + 20);
  const std::string pts = s.substr(at + 20, end - at - 20);
  EXPECT_EQ(std::count(pts.begin(), pts.end(), ','), 3);
}

TEST(Render, TitlesAreEscaped) {
  const std::string s = convergenceSvg({{1, 2}}, "a <b> & \"c\"");
  EXPECT_TRUE(wellFormed(s));
  EXPECT_NE(s.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(s.find("<b>"), std::string::npos);
}

TEST(Render, BenchOfNothingAndOfTwoPlanners) {
  BenchResult empty;
  empty.suite = "table1";
  EXPECT_TRUE(wellFormed(benchSvg(empty)));

  BenchResult b;
  b.suite = "table1";
  b.runs = 2;
  for (const char* name : {"ga", "straight"}) {
    PlannerResult p;
    p.name = name;
    RowResult row;
    row.label = "20";
    RunRecord r1, r2;
    r1.steps = 90, r2.steps = 110;  // mean 100, sample std 14.142
    r1.plan_ms = {1, 2, 3};
    row.runs = {r1, r2};
    p.rows.push_back(row);
    b.planners.push_back(p);
  }
  const std::string s = benchSvg(b);
  EXPECT_TRUE(wellFormed(s));
  EXPECT_NE(s.find("<title>ga 20: 100</title>"), std::string::npos);
  EXPECT_NE(s.find("<title>straight 20: 2</title>"), std::string::npos);  // median of 1, 2, 3 ms
}

TEST(Render, RecorderKeepsTheChosenMapAndARunPicture) {
  const Scenario s = table1Scenario(20, 1, 0);
  GaPlanner planner(GaParams{}, 1);
  RecorderOptions ro;
  ro.map_step = 4;
  Recorder rec(planner, ro);
  RunOptions opts;
  opts.on_step = std::ref(rec);
  const RunResult r = simulate(s, planner, opts);
  ASSERT_EQ(rec.recording().steps.size(), static_cast<std::size_t>(r.steps));
  ASSERT_EQ(rec.recording().maps.size(), 1u);
  const MapSnapshot& m = rec.recording().maps[0];
  EXPECT_EQ(m.step, 4);
  EXPECT_EQ(m.cost.size(), static_cast<std::size_t>(m.size) * m.size);
  RunSvgOptions so;
  so.map_step = 4;
  const std::string svg = runSvg(s, rec.recording(), r, so);
  EXPECT_TRUE(wellFormed(svg));
  EXPECT_NE(svg.find("class=\"costmap\""), std::string::npos);
  // One line per step of the robot's path.
  const auto a = svg.find("class=\"robot-path\""), z = svg.find("</g>", a);
  const std::string path = svg.substr(a, z - a);
  std::size_t lines = 0;
  for (auto p = path.find("<line"); p != std::string::npos; p = path.find("<line", p + 1)) ++lines;
  EXPECT_EQ(lines, static_cast<std::size_t>(r.steps));

  const std::string html = replayHtml(s, rec.recording(), r, "t </script>");
  EXPECT_EQ(html.find("t </script>"), std::string::npos);  // the title cannot end the script
}

TEST(Render, RecorderBudgetSpacesTheMaps) {
  const Scenario s = table1Scenario(20, 1, 0);
  GaPlanner planner(GaParams{}, 1);
  RecorderOptions ro;
  ro.plans = false;
  ro.expected_steps = 100;
  ro.map_budget = 31 * 31 * 10;  // S = 31: room for 10 maps in 100 steps -> every 10th step
  Recorder rec(planner, ro);
  RunOptions opts;
  opts.on_step = std::ref(rec);
  simulate(s, planner, opts);
  ASSERT_GE(rec.recording().maps.size(), 2u);
  EXPECT_EQ(rec.recording().maps[0].size, 31);
  EXPECT_EQ(rec.recording().maps[1].step, 10);
  EXPECT_TRUE(rec.recording().steps[0].plan.empty());
}

}  // namespace
}  // namespace gaplan
