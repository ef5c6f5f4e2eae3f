// The render module: well-formed SVG for edge cases (empty history, empty bench,
// markup in titles), the recorder's choice of maps and of what the planner believed,
// the command arrows' steps and scale, and exact colour and tick values.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <regex>
#include <tuple>
#include <string>
#include <vector>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/render/charts.hpp"
#include "gaplan/render/recorder.hpp"
#include "gaplan/render/replay_html.hpp"
#include "gaplan/render/run_svg.hpp"
#include "gaplan/suite/table1.hpp"
#include "gaplan/world/sensing.hpp"
#include "gaplan/world/static_map.hpp"

namespace gaplan {
namespace {

// Every start tag is closed in order (enough for what the module writes: no CDATA,
// no comments).
bool wellFormed(const std::string& s) {
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z][A-Za-z0-9]*)[^<>]*?(/?)>)");
  std::size_t last = s.find("?>") + 2;
  for (auto it = std::sregex_iterator(s.begin() + static_cast<long>(last), s.end(), tag);
       it != std::sregex_iterator(); ++it) {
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

// A 20 x 20 world drawn 760 px wide: scale 38 px per m, x -> 58 + 38 x, y -> 812 - 38 y.
// The robot drives +1 m per step along y = 5 for 10 steps; obstacle 7 (radius 1) comes
// the other way along y = 8 from x = 10 at 1 m/s, so they pass at step 5, x = 5:
// centres 3 m apart, gap 3 - 1 - 0 = 2 m.
struct PassingRun {
  Scenario s;
  Recording rec;
  RunResult r;
  PassingRun() {
    s.world.bounds = {{0, 0}, {20, 20}};
    s.robot.start = {0, 5};
    s.robot.goal = {10, 5};
    Obstacle o;
    o.id = 7;
    o.radius = 1.0;
    o.position = {10, 8};
    o.velocity = {-1, 0};
    s.obstacles.push_back(o);
    for (int k = 0; k < 10; ++k) {
      RecordedStep st;
      st.step = k;
      st.time = k;
      st.robot = {static_cast<double>(k), 5};
      st.next = {k + 1.0, 5};
      rec.steps.push_back(st);
    }
    r.steps = 10;
  }
};

std::string group(const std::string& svg, const std::string& cls) {
  const auto a = svg.find("<g class=\"" + cls + "\"");
  if (a == std::string::npos) return {};
  return svg.substr(a, svg.find("</g>", a) - a);
}

TEST(Render, ObstaclesAreDrawnWhereTheyCameClosest) {
  const PassingRun run;
  const std::string svg = runSvg(run.s, run.rec, run.r);
  EXPECT_TRUE(wellFormed(svg));
  // At step 5: (5, 8) -> (248, 508), radius 38 px, filled with the time colour of 5 / 10.
  const std::string closest = group(svg, "obstacles-closest");
  // viridis(0.5) = halfway between its 3rd and 4th stops: (0.1495, 0.565, 0.538) x 255 = #269089.
  EXPECT_NE(closest.find("<circle cx=\"248\" cy=\"508\" r=\"38\" fill=\"#269089\""),
            std::string::npos)
      << closest;
  EXPECT_NE(closest.find("obstacle 7: closest at t = 5 s, gap 2"), std::string::npos);
  // Its velocity arrow: 3 s of (-1, 0) m/s, from (5, 8) to (2, 8) -> x 134.
  EXPECT_NE(group(svg, "velocity").find("<line x1=\"248\" y1=\"508\" x2=\"134\" y2=\"508\""),
            std::string::npos);
  // Faint at the end (t = 10 s: x = 0 -> px 58), and the trail ends in an arrowhead.
  EXPECT_NE(group(svg, "obstacles-at-end").find("<circle cx=\"58\" cy=\"508\""), std::string::npos);
  EXPECT_NE(group(svg, "trails").find("marker-end=\"url(#trail-head)\""), std::string::npos);
  // Axes in metres and a scale bar of a round length near a fifth of the world: 5 m.
  EXPECT_NE(svg.find(">x (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">5 m</text>"), std::string::npos);
  EXPECT_EQ(svg.find("class=\"statics\""), std::string::npos);  // no static geometry, no layer
}

TEST(Render, StaticGeometryIsDrawnUnderEverything) {
  PassingRun run;
  auto map = std::make_shared<StaticMap>();
  // A 4 x 3 grid of 1 m cells from (1, 1): row 0 holds cells 0-1, row 2 cells 1-3.
  map->grid.origin = {1, 1};
  map->grid.resolution = 1.0;
  map->grid.width = 4;
  map->grid.height = 3;
  map->grid.occupied = {1, 1, 0, 0,  //
                        0, 0, 0, 0,  //
                        0, 1, 1, 1};
  map->polygons.push_back({{{6, 6}, {9, 6}, {7.5, 9}}});
  run.s.world.statics = map;
  const std::string svg = runSvg(run.s, run.rec, run.r);
  EXPECT_TRUE(wellFormed(svg));
  const std::string g = group(svg, "statics");
  ASSERT_FALSE(g.empty());
  EXPECT_LT(svg.find("class=\"statics\""), svg.find("class=\"trails\""));  // first: under the rest
  // Row 0: [1, 3] x [1, 2] -> x 96, y 736 (its top, y = 2), 76 x 38 px; row 2: [2, 5] x [3, 4].
  EXPECT_NE(g.find("<rect x=\"96\" y=\"736\" width=\"76.05\" height=\"38.05\"/>"),
            std::string::npos)
      << g;
  EXPECT_NE(g.find("<rect x=\"134\" y=\"660\" width=\"114.05\" height=\"38.05\"/>"),
            std::string::npos)
      << g;
  std::size_t rects = 0;
  for (auto p = g.find("<rect"); p != std::string::npos; p = g.find("<rect", p + 1)) ++rects;
  EXPECT_EQ(rects, 2u);  // one per run of occupied cells, not one per cell
  EXPECT_NE(g.find("<polygon points=\"286,584 400,584 343,470 \"/>"), std::string::npos) << g;
  EXPECT_NE(svg.find("wall / static map"), std::string::npos);

  const std::string html = replayHtml(run.s, run.rec, run.r, "statics");
  EXPECT_NE(html.find("\"statics\":{\"origin\":[1,1],\"res\":1,\"rows\":[[0,0,2],[2,1,4]],"
                      "\"polygons\":[[6,6,9,6,7.5,9]]}"),
            std::string::npos);
  EXPECT_NE(replayHtml(PassingRun().s, run.rec, run.r, "none").find("\"statics\":null"),
            std::string::npos);
}

TEST(Render, ThePageAndThePictureShareTheirColours) {
  const PassingRun run;
  const std::string html = replayHtml(run.s, run.rec, run.r, "colours");
  const std::string svg = runSvg(run.s, run.rec, run.r);
  for (const char* colour :
       {"#2ca02c", "#c000c0", "#e00000"}) {  // start, goal, contact (palette.hpp)
    EXPECT_NE(html.find(colour), std::string::npos) << colour;
    EXPECT_NE(svg.find(colour), std::string::npos) << colour;
  }
  // The path's time colours are svg::viridis in both: the page carries them.
  EXPECT_NE(html.find("\"viridis\":[\"#440154\""),
            std::string::npos);                  // viridis(0): (0.267, 0.005, 0.329) x 255
  EXPECT_EQ(html.find('@'), std::string::npos);  // every template key was filled
}

// A straight drive along y = 5 in the 20 x 20 world (38 px per m): step k starts at
// x = 0.5 k and commands (0.5, 0) m/s for one second; `turn_at` and `speed_up_at` (when
// >= 0) change the command from that step on.
Recording straightDrive(int n, double time_step = 1.0) {
  Recording rec;
  for (int k = 0; k < n; ++k) {
    RecordedStep st;
    st.step = k;
    st.time = k * time_step;
    st.robot = {0.5 * k, 5};
    st.next = {0.5 * (k + 1), 5};
    st.command.velocity = {0.5, 0};
    rec.steps.push_back(st);
  }
  return rec;
}

// The <line>s of the command layer, as "x1 y1 x2 y2".
std::vector<std::string> commandArrows(const std::string& svg) {
  const std::string g = group(svg, "command");
  std::vector<std::string> out;
  const std::regex line(R"re(<line x1="([^"]*)" y1="([^"]*)" x2="([^"]*)" y2="([^"]*)")re");
  for (auto it = std::sregex_iterator(g.begin(), g.end(), line); it != std::sregex_iterator(); ++it)
    out.push_back(
        fmt::format("{} {} {} {}", (*it)[1].str(), (*it)[2].str(), (*it)[3].str(), (*it)[4].str()));
  return out;
}

TEST(Render, CommandArrowsEveryTenthStepAtOneSecond) {
  PassingRun run;
  run.s.obstacles.clear();
  run.rec = straightDrive(25);
  run.r.steps = 25;
  const std::vector<std::string> a = commandArrows(runSvg(run.s, run.rec, run.r));
  // ceil(25 / 10) = 3, at steps 0, 10, 20: from x = 0, 5, 10 m (px 58, 248, 438) at y = 5
  // (px 622), each 1 s x 0.5 m/s = 0.5 m = 19 px long.
  EXPECT_EQ(a, (std::vector<std::string>{"58 622 77 622", "248 622 267 622", "438 622 457 622"}));
  // The same steps on the replay page, which draws each arrow over arrowSeconds.
  const std::string html = replayHtml(run.s, run.rec, run.r, "arrows");
  EXPECT_NE(html.find("\"arrowSeconds\":1,\"arrows\":[0,10,20]"), std::string::npos);
  EXPECT_NE(html.find("on the path every 10 steps"), std::string::npos);
  EXPECT_EQ(html.find('@'), std::string::npos);
}

TEST(Render, ASharpChangeAddsAnArrowAtThatStep) {
  PassingRun run;
  run.s.obstacles.clear();
  run.rec = straightDrive(25);
  run.r.steps = 25;
  // Step 13 turns 90 degrees (over 30): an arrow there. Step 16 turns a further 20 degrees
  // (under 30) and step 17 keeps it: none. Step 18 doubles the speed, 0.5 -> 1 m/s (a
  // change of 0.5, over a quarter of the top speed 1 m/s): an arrow. Step 19 goes from
  // 1 to 0.8 m/s (0.2, under 0.25): none.
  const double c20 = std::cos(std::numbers::pi / 9), s20 = std::sin(std::numbers::pi / 9);
  for (int k = 13; k < 25; ++k) {
    Vec2& v = run.rec.steps[static_cast<std::size_t>(k)].command.velocity;
    const double speed = k < 18 ? 0.5 : (k < 19 ? 1.0 : 0.8);
    v = k < 16 ? Vec2{0, speed} : Vec2{-s20 * speed, c20 * speed};
  }
  const std::vector<std::string> a = commandArrows(runSvg(run.s, run.rec, run.r));
  ASSERT_EQ(a.size(), 5u) << fmt::format("{}", fmt::join(a, " | "));
  // Step 13: from x = 6.5 m (px 305) up 0.5 m (19 px); step 18: from x = 9 m (px 400),
  // 1 m/s at 110 degrees: (-0.342, 0.940) m -> (-13, -35.71) px.
  EXPECT_EQ(a[2], "305 622 305 603");
  EXPECT_EQ(a[3], "400 622 387 586.29");
  EXPECT_EQ(a[4].substr(0, 8), "438 622 ");  // step 20, the tenth-step arrow
  EXPECT_NE(replayHtml(run.s, run.rec, run.r, "sharp").find("\"arrows\":[0,10,13,18,20]"),
            std::string::npos);
}

TEST(Render, ShortStepsSpaceTheArrowsBySeconds) {
  PassingRun run;
  run.s.obstacles.clear();
  run.s.time_step = 0.05;  // ten steps are 0.5 s, shorter than an arrow: one every 20 steps
  run.rec = straightDrive(45, 0.05);
  run.r.steps = 45;
  EXPECT_EQ(commandArrows(runSvg(run.s, run.rec, run.r)).size(), 3u);  // steps 0, 20, 40
  EXPECT_NE(replayHtml(run.s, run.rec, run.r, "short").find("\"arrows\":[0,20,40]"),
            std::string::npos);
}

TEST(Render, ARunAtRestDrawsNoCommandArrow) {
  const PassingRun run;  // its commands are all zero
  const std::string svg = runSvg(run.s, run.rec, run.r);
  EXPECT_TRUE(commandArrows(svg).empty());
  // The heading is drawn at the arrows' step all the same: step 0 only of 10.
  const std::string h = group(svg, "heading");
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), 2) << h;  // the opening tag's line and one wedge
}

// The recorder keeps what the planner was told only when some of it was an estimate.
Recording recordRun(const Scenario& s) {
  GaPlanner planner(GaParams{}, 1);
  RecorderOptions ro;
  ro.plans = false;
  Recorder rec(planner, ro);
  RunOptions opts;
  opts.on_step = std::ref(rec);
  simulate(s, planner, opts);
  return rec.recording();
}

TEST(Render, NoisySensingRecordsAndShowsWhatThePlannerBelieved) {
  Scenario noisy = table1Scenario(80, 1, 0);
  noisy.sensing = SensingSpec{};
  noisy.sensing->position_noise = 0.3;
  noisy.sensing->seed = 5;
  const Recording rec = recordRun(noisy);
  int with_belief = 0, off_truth = 0;
  for (const RecordedStep& st : rec.steps) {
    // Each step with something in view: an estimate per obstacle the planner was told of,
    // in the same order as the ids, noisy (never exact) and, some, off the truth.
    if (st.visible.empty()) continue;
    ASSERT_EQ(st.believed.size(), st.visible.size()) << "step " << st.step;
    ++with_belief;
    for (std::size_t i = 0; i < st.visible.size(); ++i) {
      const ObservedObstacle& b = st.believed[i];
      EXPECT_EQ(b.id, st.visible[i]);
      EXPECT_FALSE(b.exact());
      const auto truth = std::find_if(noisy.obstacles.begin(), noisy.obstacles.end(),
                                      [&](const Obstacle& o) { return o.id == b.id; });
      ASSERT_NE(truth, noisy.obstacles.end());
      EXPECT_EQ(b.radius, truth->radius);
      const auto at = stateAt(*truth, noisy.world, st.time);
      if (at && distance(at->p, b.position) > 1e-6) ++off_truth;
    }
  }
  EXPECT_GT(with_belief, 10);
  EXPECT_GT(off_truth, 10);
  RunResult r;
  r.steps = static_cast<int>(rec.steps.size());
  const std::string html = replayHtml(noisy, rec, r, "noisy");
  EXPECT_NE(html.find("\"belief\":["), std::string::npos);
  EXPECT_NE(html.find("id=\"show-belief\" type=\"checkbox\" checked"), std::string::npos);
  EXPECT_NE(html.find("obstacle as the planner believed it"), std::string::npos);
  EXPECT_EQ(html.find('@'), std::string::npos);

  // The same world seen exactly: nothing kept, no layer, no toggle.
  Scenario exact = noisy;
  exact.sensing.reset();
  const Recording rec_exact = recordRun(exact);
  for (const RecordedStep& st : rec_exact.steps) EXPECT_TRUE(st.believed.empty());
  r.steps = static_cast<int>(rec_exact.steps.size());
  const std::string page = replayHtml(exact, rec_exact, r, "exact");
  EXPECT_EQ(page.find("\"belief\":["), std::string::npos);
  EXPECT_EQ(page.find("id=\"show-belief\""), std::string::npos);
  EXPECT_EQ(page.find("believed it"), std::string::npos);
}

TEST(Render, BenchBarsOfZeroSayZeroAndTheStepsAxisIsZoomed) {
  BenchResult b;
  b.suite = "table1";
  b.runs = 1;
  for (const auto& [name, steps, coll] : {std::tuple{"ga", 93, 0}, std::tuple{"straight", 89, 5}}) {
    PlannerResult p;
    p.name = name;
    RowResult row;
    row.label = "200";
    RunRecord r;
    r.steps = steps;
    r.collisions = coll;
    r.plan_ms = {1};
    row.runs = {r};
    p.rows.push_back(row);
    b.planners.push_back(p);
  }
  const std::string s = benchSvg(b);
  EXPECT_TRUE(wellFormed(s));
  EXPECT_NE(s.find("<title>ga 200: 0</title>"), std::string::npos);
  // Every bar is labelled, the zero one too: 93, 89 steps; 0, 5 episodes; 1, 1 ms.
  std::vector<std::string> values;
  const std::regex label(R"(class="bar-value"[^>]*>([^<]*)<)");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), label); it != std::sregex_iterator();
       ++it)
    values.push_back((*it)[1]);
  EXPECT_EQ(values, (std::vector<std::string>{"93", "89", "0", "5", "1", "1"}));
  // Steps from 89 to 93: ticks of 1, so the axis starts at 88 (one step below 89), not 0.
  EXPECT_NE(s.find("axis from 88"), std::string::npos);
}

TEST(Render, LongSceneNamesAreSlanted) {
  BenchResult b;
  b.suite = "crowds";
  b.runs = 1;
  PlannerResult p;
  p.name = "ga";
  for (const char* scene :
       {"biwi_eth", "biwi_hotel", "crowds_zara01", "crowds_zara02", "students003"}) {
    RowResult row;
    row.label = scene;
    RunRecord r;
    r.steps = 30;
    row.runs = {r};
    p.rows.push_back(row);
  }
  b.planners.push_back(p);
  const std::string s = benchSvg(b);
  EXPECT_TRUE(wellFormed(s));
  EXPECT_NE(s.find("rotate(-35"), std::string::npos);
  EXPECT_NE(s.find(">scene</text>"), std::string::npos);
}

TEST(Render, TheMinIsDrawnOverTheMean) {
  const std::string s =
      convergenceSvg({{5, 5}, {4, 4}}, "converged");  // min == mean: the lines coincide
  EXPECT_LT(s.find("class=\"mean\""), s.find("class=\"min\""));
  EXPECT_NE(s.find("class=\"min-points\""), std::string::npos);
}

}  // namespace
}  // namespace gaplan
