#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/io/pedestrian_io.hpp"
#include "gaplan/suite/crowds.hpp"

namespace gaplan {
namespace {

// tests/data/pedestrians_small.txt, clock 0.4 s per 10 frames (t = frame / 25):
//   1: frames 0..40,  (0, 1) -> (2, 1),   +x at 1.25 m/s, t in [0, 1.6]
//   2: frames 10..50, (4, 2) -> (2, 2),   -x at 1.25 m/s, t in [0.4, 2.0]
//   3: frames 20..60, (1, 3) -> (3, 3),   +x at 1.25 m/s, t in [0.8, 2.4]
//   4: frame 0 only at (9, 9), so the extent is [0, 9] x [0, 9]
//   5: frames 50..60, (5, 0) -> (5, 0.1): stands
constexpr double kEps = 1e-12;
const std::string kSmall = std::string(GAPLAN_TEST_DATA) + "/pedestrians_small.txt";

PedestrianRecording small() {
  LoadedRecording r = loadRecording(kSmall, RecordingClock{0.4, 10.0});
  EXPECT_EQ(r.error, "");
  return *r.recording;
}

void expectPoint(const TrackPoint& q, double t, double x, double y) {
  EXPECT_NEAR(q.t, t, kEps);
  EXPECT_NEAR(q.p.x, x, kEps);
  EXPECT_NEAR(q.p.y, y, kEps);
}

TEST(CrowdsRead, HandWorkedTracks) {
  const PedestrianRecording r = small();
  EXPECT_EQ(r.name, "pedestrians_small");
  ASSERT_EQ(r.tracks.size(), 5u);
  EXPECT_EQ(r.tracks[0].id, 1);
  ASSERT_EQ(r.tracks[0].points.size(), 5u);
  expectPoint(r.tracks[0].points[0], 0.0, 0.0, 1.0);
  expectPoint(r.tracks[0].points[3], 1.2, 1.5, 1.0);  // frame 30: 30 / 10 x 0.4 s
  ASSERT_EQ(r.tracks[1].points.size(), 5u);
  expectPoint(r.tracks[1].points[0], 0.4, 4.0, 2.0);
  expectPoint(r.tracks[1].points[4], 2.0, 2.0, 2.0);
  ASSERT_EQ(r.tracks[3].points.size(), 1u);
  expectPoint(r.tracks[3].points[0], 0.0, 9.0, 9.0);
  EXPECT_NEAR(r.begin, 0.0, kEps);
  EXPECT_NEAR(r.end, 2.4, kEps);
  EXPECT_EQ(r.extent.min, (Vec2{0.0, 0.0}));
  EXPECT_EQ(r.extent.max, (Vec2{9.0, 9.0}));
}

TEST(CrowdsRead, ClockOfBiwiEth) {
  // 10 frames at 15 fps: 2/3 s per annotated frame; the others 0.4 s.
  EXPECT_DOUBLE_EQ(knownClock("/a/b/biwi_eth.txt")->frame_seconds, 10.0 / 15.0);
  EXPECT_DOUBLE_EQ(knownClock("students003.txt")->frame_seconds, 0.4);
  EXPECT_DOUBLE_EQ(knownClock("biwi_hotel")->frame_seconds, 0.4);
  EXPECT_FALSE(knownClock("mine.txt").has_value());
  const auto r = parseRecording("20\t7\t1.0\t2.0\n", "eth.txt", *knownClock("biwi_eth.txt"));
  ASSERT_TRUE(r.recording);
  EXPECT_NEAR(r.recording->tracks[0].points[0].t, 4.0 / 3.0, kEps);  // frame 20 = 2 steps of 2/3 s
}

TEST(CrowdsRead, ErrorsNameFileAndLine) {
  const RecordingClock c;
  EXPECT_EQ(parseRecording("0\t1\t2\t3\n0\t1\t2\n", "f.txt", c).error,
            "f.txt:2: expected 4 fields (frame, pedestrian_id, x, y), got 3");
  EXPECT_EQ(parseRecording("0\t1\tabc\t3\n", "f.txt", c).error,
            "f.txt:1: x: not a number: \"abc\"");
  EXPECT_EQ(parseRecording("0\t1\tnan\t3\n", "f.txt", c).error,
            "f.txt:1: x: not a number: \"nan\"");
  EXPECT_EQ(parseRecording("1.5\t1\t0\t3\n", "f.txt", c).error,
            "f.txt:1: frame: must be an integer (got 1.5)");
  EXPECT_EQ(parseRecording("0 1 0 0\n\n10 2 0 0\n0 1 1 1\n", "f.txt", c).error,
            "f.txt:4: pedestrian 1 appears twice in frame 0 (first on line 1)");
  EXPECT_EQ(parseRecording("\n  \n", "f.txt", c).error,
            "f.txt: no pedestrian rows (expected lines \"frame pedestrian_id x y\")");
  EXPECT_EQ(parseRecording("0 1 0 0\n", "f.txt", RecordingClock{0.0, 10.0}).error,
            "f.txt: frame_seconds: must be > 0");
  // Times past the coordinate limit (frame 10 at 1e300 s a frame), and a track faster
  // than a scenario file's limit (1e7 m in 0.4 s): what a scenario file refuses too.
  EXPECT_EQ(parseRecording("0 1 0 0\n10 1 1 0\n", "f.txt", RecordingClock{1e300, 10.0}).error,
            "f.txt:2: frame: 10 is 1e+300 s on the recording's clock (frame / frame_step x "
            "frame_seconds), beyond "
            "the limit 1e+09 s");
  EXPECT_EQ(parseRecording("0 1 0 0\n10 1 1e7 0\n", "f.txt", c).error,
            "f.txt:2: pedestrian 1 moves faster than 1e+06 m/s from frame 0 (line 1)");
  // Just under it is read (a relative 1e-9 is left for a window's rounding of times).
  EXPECT_TRUE(parseRecording("0 1 0 0\n10 1 3.9999e5 0\n", "f.txt", c).recording);
  EXPECT_EQ(loadRecording("/nonexistent/p.txt", c).error,
            "/nonexistent/p.txt: cannot read: no such file");
  EXPECT_EQ(loadRecording(GAPLAN_TEST_DATA, c).error,
            std::string(GAPLAN_TEST_DATA) + ": cannot read: not a regular file");
  // Rows out of order are sorted per pedestrian; CRLF and spaces are fine.
  const auto r = parseRecording("10 1 1 0\r\n0 1 0 0\r\n", "f.txt", c);
  ASSERT_TRUE(r.recording);
  expectPoint(r.recording->tracks[0].points[0], 0.0, 0.0, 0.0);
  expectPoint(r.recording->tracks[0].points[1], 0.4, 1.0, 0.0);
}

TEST(CrowdsWindow, ClipsAndInterpolatesExactly) {
  const PedestrianRecording r = small();
  const Scenario s = crowdScenario(r, {0.6, 1.4, std::nullopt, std::nullopt});
  // Present in [0.6, 1.4]: 1, 2, 3 (4 only at t = 0, 5 from t = 2.0).
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].id, 1);
  EXPECT_EQ(s.obstacles[2].id, 3);
  for (const auto& o : s.obstacles) EXPECT_DOUBLE_EQ(o.radius, 0.3);
  // 1: x = 1.25 t; cut at 0.6 (x 0.75) and 1.4 (x 1.75), track points 0.8 and 1.2 kept.
  const auto& a = s.obstacles[0].track;
  ASSERT_EQ(a.size(), 4u);
  expectPoint(a[0], 0.0, 0.75, 1.0);
  expectPoint(a[1], 0.2, 1.0, 1.0);
  expectPoint(a[2], 0.6, 1.5, 1.0);
  expectPoint(a[3], 0.8, 1.75, 1.0);
  // 2: x = 4 - 1.25 (t - 0.4): 3.75 at 0.6, 2.75 at 1.4.
  const auto& b = s.obstacles[1].track;
  ASSERT_EQ(b.size(), 4u);
  expectPoint(b[0], 0.0, 3.75, 2.0);
  expectPoint(b[3], 0.8, 2.75, 2.0);
  // 3 appears at 0.8 (its first point, not interpolated), then 1.2, then cut at 1.4.
  const auto& c = s.obstacles[2].track;
  ASSERT_EQ(c.size(), 3u);
  expectPoint(c[0], 0.2, 1.0, 3.0);
  expectPoint(c[1], 0.6, 1.5, 3.0);
  expectPoint(c[2], 0.8, 1.75, 3.0);
  // The constants and the world: extent [0, 9]^2 plus 2 m, open walls.
  EXPECT_DOUBLE_EQ(s.time_step, 0.4);
  EXPECT_DOUBLE_EQ(s.robot.radius, 0.3);
  EXPECT_DOUBLE_EQ(s.robot.max_speed, 1.5);
  EXPECT_DOUBLE_EQ(s.robot.sensor_range, 6.0);
  EXPECT_EQ(s.world.walls, Walls::kOpen);
  EXPECT_EQ(s.world.bounds.min, (Vec2{-2.0, -2.0}));
  EXPECT_EQ(s.world.bounds.max, (Vec2{11.0, 11.0}));
}

TEST(CrowdsWindow, EdgesOfTracks) {
  const std::vector<TrackPoint> tr = {{1.0, {0, 0}}, {2.0, {2, 0}}};
  EXPECT_TRUE(clipTrack(tr, 2.5, 3.0).empty());
  EXPECT_TRUE(clipTrack(tr, 0.0, 0.5).empty());
  EXPECT_TRUE(clipTrack({}, 0.0, 1.0).empty());
  // Touching the end: one point, at the window's start.
  const auto end = clipTrack(tr, 2.0, 3.0);
  ASSERT_EQ(end.size(), 1u);
  expectPoint(end[0], 0.0, 2.0, 0.0);
  // Inside one segment: both ends interpolated, x = 2 (t - 1).
  const auto mid = clipTrack(tr, 1.25, 1.5);
  ASSERT_EQ(mid.size(), 2u);
  expectPoint(mid[0], 0.0, 0.5, 0.0);
  expectPoint(mid[1], 0.25, 1.0, 0.0);
}

TEST(CrowdsWindow, ValidatesTheWindow) {
  const PedestrianRecording r = small();
  EXPECT_EQ(validateWindow(r, {0.0, 1.0, std::nullopt, std::nullopt}), "");
  EXPECT_NE(validateWindow(r, {1.0, 1.0, std::nullopt, std::nullopt}), "");
  EXPECT_NE(validateWindow(r, {5.0, 9.0, std::nullopt, std::nullopt}), "");
  EXPECT_NE(validateWindow(r, {0.0, 1.0, Vec2{1, 1}, std::nullopt}), "");
  EXPECT_NE(validateWindow(r, {0.0, 1.0, Vec2{1, 1}, Vec2{1, 1}}), "");
  // max_steps is 3 x the straight crossing at 0.6 m a step: 2e6 m is 1e7 steps, the
  // most; a metre more is refused (an int would have overflowed at 4e8 m).
  EXPECT_EQ(validateWindow(r, {0.0, 1.0, Vec2{-1e6, 0}, Vec2{1e6, 0}}), "");
  EXPECT_EQ(
      validateWindow(r, {0.0, 1.0, Vec2{-1e6, 0}, Vec2{1e6 + 1, 0}}),
      "the robot's crossing (2e+06 m) would take more than 10000000 steps, a scenario's most");
  EXPECT_EQ(crowdScenario(r, {0.0, 1.0, Vec2{-300, 0}, Vec2{300, 0}}).max_steps, 3000);
  // A window that starts long before the recording: its times (from its start) would
  // pass the coordinate limit, and a file refuses those.
  EXPECT_EQ(
      validateWindow(r, {-1e20, 1.0, std::nullopt, std::nullopt}),
      "the window starts 1e+20 s before the recording's last time it covers; at most 1e+09 s");
}

TEST(CrowdsWindow, WhatItWritesAFileHolds) {
  // A start as far out as a window takes (its margin reaches the coordinate limit), and
  // the scenario reads back from its own file (every generator's output must).
  const PedestrianRecording r = small();
  EXPECT_EQ(validateWindow(r, {0.0, 1.0, Vec2{-1e9 + 1, 0}, Vec2{0, 0}}),
            "the robot's start and goal must be within 999999998 m of 0");
  EXPECT_EQ(validateWindow(r, {0.0, 1.0, Vec2{-1e9 + 2, 0}, Vec2{-1e9 + 100, 0}}), "");
  const Scenario s = crowdScenario(r, {0.0, 1.0, Vec2{-1e9 + 2, 0}, Vec2{-1e9 + 100, 0}});
  EXPECT_EQ(s.world.bounds.min.x, -1e9);
  const LoadedScenario back = parseScenario(scenarioToJson(s), "s.json");
  EXPECT_EQ(back.error, "");
  ASSERT_TRUE(back.scenario);
  EXPECT_EQ(back.scenario->world.bounds.min.x, -1e9);
  EXPECT_EQ(back.scenario->max_steps, s.max_steps);
}

TEST(CrowdsFlow, SmallFile) {
  // In [0.6, 1.4] 1 and 3 walk +x (1.0 m and 0.75 m), 2 walks -x: the axis is x, the
  // majority +x. 5 stands (0.1 m) and is no walker.
  const FlowDirection f = flowDirection(small(), 0.6, 1.4);
  EXPECT_EQ(f.walkers, 3);
  EXPECT_EQ(f.with, 2);
  EXPECT_EQ(f.against, 1);
  EXPECT_NEAR(f.axis.x, 1.0, kEps);
  EXPECT_NEAR(f.axis.y, 0.0, kEps);
  EXPECT_EQ(flowDirection(small(), 1.8, 2.4).walkers, 1);  // 3 walks 0.75 m, 2 only 0.25 m
}

// A synthetic flow: 7 walk along `dir` and 3 against it, side by side, 1.2 m/s, 20 s;
// a wide field so the crossing is limited by time, not by the extent.
PedestrianRecording synthetic(double angle) {
  PedestrianRecording r;
  r.name = "synthetic";
  const Vec2 dir{std::cos(angle), std::sin(angle)}, side{-dir.y, dir.x};
  for (int i = 0; i < 10; ++i) {
    PedestrianTrack p;
    p.id = i + 1;
    const double sign = i < 7 ? 1.0 : -1.0;
    const Vec2 lane = Vec2{50, 50} + side * (1.5 * (i - 4.5));
    for (int k = 0; k <= 50; ++k) {
      const double t = 0.4 * k;
      p.points.push_back({t, lane + dir * (sign * 1.2 * (t - 10.0))});
    }
    r.tracks.push_back(p);
  }
  r.extent = {{0, 0}, {100, 100}};
  r.begin = 0.0;
  r.end = 20.0;
  return r;
}

TEST(CrowdsFlow, SyntheticMainDirection) {
  const double angle = std::numbers::pi / 6;  // 30 degrees
  const FlowDirection f = flowDirection(synthetic(angle), 0.0, 20.0);
  EXPECT_EQ(f.walkers, 10);
  EXPECT_EQ(f.with, 7);
  EXPECT_EQ(f.against, 3);
  EXPECT_NEAR(f.axis.x, std::cos(angle), 1e-12);
  EXPECT_NEAR(f.axis.y, std::sin(angle), 1e-12);
  // The majority reversed: the axis turns round.
  const FlowDirection g = flowDirection(synthetic(angle + std::numbers::pi), 0.0, 20.0);
  EXPECT_NEAR(g.axis.x, -std::cos(angle), 1e-12);
  EXPECT_NEAR(g.axis.y, -std::sin(angle), 1e-12);
}

TEST(CrowdsScenario, RobotCrossesAgainstTheFlow) {
  const double angle = std::numbers::pi / 6;
  const PedestrianRecording r = synthetic(angle);
  const Scenario s = crowdScenario(r, {0.0, 20.0, std::nullopt, std::nullopt});
  const Vec2 d = s.robot.goal - s.robot.start;
  const double len = norm(d);
  // Against the 7: the robot heads along -dir.
  EXPECT_NEAR(d.x / len, -std::cos(angle), 1e-9);
  EXPECT_NEAR(d.y / len, -std::sin(angle), 1e-9);
  // Fits the window with slack: 1.5 m/s x 20 s / 3 = 10 m; 3x the straight steps.
  EXPECT_NEAR(len, 10.0, 1e-9);
  EXPECT_EQ(s.max_steps, static_cast<int>(std::ceil(3.0 * 10.0 / 0.6)));
  EXPECT_TRUE(s.world.bounds.contains(s.robot.start));
  EXPECT_TRUE(s.world.bounds.contains(s.robot.goal));
  // Through the busy middle: the crossing's midpoint is within the lanes (within 8 m of
  // their centre across the flow), here offset only to keep the start clear.
  const Vec2 mid = (s.robot.start + s.robot.goal) * 0.5;
  EXPECT_LT(std::abs(cross(Vec2{std::cos(angle), std::sin(angle)}, mid - Vec2{50, 50})), 8.0);
  // The start is clear of every pedestrian at t = 0 (0.6 m contact + one step).
  for (const auto& o : s.obstacles) {
    const auto st = stateAt(o, s.world, 0.0);
    if (st) {
      EXPECT_GT(distance(st->p, s.robot.start), 1.2);
    }
  }
}

TEST(CrowdsScenario, RobotOverride) {
  const PedestrianRecording r = small();
  const Scenario s = crowdScenario(r, {0.0, 2.4, Vec2{-5, 1}, Vec2{4, 1}});
  EXPECT_EQ(s.robot.start, (Vec2{-5, 1}));
  EXPECT_EQ(s.robot.goal, (Vec2{4, 1}));
  EXPECT_EQ(s.world.bounds.min, (Vec2{-7, -2}));  // the world grows to hold the start
  EXPECT_EQ(s.max_steps, 45);                     // 9 m = 15 steps, x 3
}

TEST(CrowdsScenario, LibraryRoundTripRuns) {
  const Scenario s = crowdScenario(small(), {0.0, 2.4, Vec2{0, 0}, Vec2{6, 0}});
  EXPECT_EQ(validateScenario(s), "");
  const LoadedScenario back = parseScenario(scenarioToJson(s), "mem");
  ASSERT_TRUE(back.scenario) << back.error;
  EXPECT_EQ(scenarioToJson(*back.scenario), scenarioToJson(s));
  MadePlanner p = makePlanner("straight", {}, *back.scenario);
  ASSERT_TRUE(p.planner);
  const RunResult res = simulate(*back.scenario, *p.planner);
  EXPECT_TRUE(res.reached);
  EXPECT_EQ(res.steps, 10);  // 6 m at 0.6 m per step
}

TEST(CrowdsSuite, WindowsAreDeterministicAndSpread) {
  // A long made-up recording: one walker per second, each for 10 s.
  PedestrianRecording r;
  r.name = "long";
  r.clock = {0.4, 10.0};
  for (int i = 0; i < 300; ++i) {
    PedestrianTrack p;
    p.id = i;
    for (int k = 0; k <= 25; ++k) p.points.push_back({i + 0.4 * k, {0.4 * k, (i % 10) * 1.0}});
    r.tracks.push_back(p);
  }
  r.extent = {{0, 0}, {10, 9}};
  r.begin = 0.0;
  r.end = 309.0;
  const CrowdWindow w0 = crowdsWindow(r, 0), w1 = crowdsWindow(r, 1);
  EXPECT_DOUBLE_EQ(w0.to - w0.from, CrowdsSuiteParams::kWindowSeconds);
  EXPECT_NE(w0.from, w1.from);
  EXPECT_EQ(crowdsWindow(r, 1).from, w1.from);
  EXPECT_GE(w1.from, r.begin);
  EXPECT_LE(w1.to, r.end);
  EXPECT_EQ(scenarioToJson(crowdsRunScenario(r, 3)), scenarioToJson(crowdsRunScenario(r, 3)));
  EXPECT_NE(crowdsRunScenario(r, 3).planner.seed, crowdsRunScenario(r, 4).planner.seed);
  EXPECT_NE(loadCrowds("/nonexistent").error, "");
  EXPECT_NE(loadCrowdScene("/nonexistent", "nosuch").error.find("not a crowds scene"),
            std::string::npos);
}

// ---- the command line (found beside this test binary: build/tests -> build/apps) ----

std::string cliPath() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const auto cli = exe.parent_path().parent_path() / "apps" / "gaplan";
  return std::filesystem::exists(cli, ec) ? cli.string() : std::string();
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CrowdsCli, ImportTracksRoundTrip) {
  const std::string g = cliPath();
  if (g.empty()) GTEST_SKIP() << "gaplan binary not found beside the tests";
  const auto dir =
      std::filesystem::temp_directory_path() / ("gaplan_crowds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "s.json").string(), err = (dir / "err").string();
  ASSERT_EQ(sh(g + " import-tracks " + kSmall +
               " --frame-seconds 0.4 --from 0.6 --to 1.4 --robot 0,0,6,0 > " + out),
            0);
  const LoadedScenario s = loadScenario(out);
  ASSERT_TRUE(s.scenario) << s.error;
  EXPECT_EQ(s.scenario->obstacles.size(), 3u);
  EXPECT_EQ(s.scenario->robot.goal, (Vec2{6, 0}));
  EXPECT_EQ(sh(g + " run " + out + " --planner straight --json > " + (dir / "r.json").string()), 0);
  EXPECT_NE(slurp((dir / "r.json").string()).find("\"reached\":true"), std::string::npos);
  // By name in --data, without the extension, and the default robot.
  EXPECT_EQ(
      sh(g + " import-tracks pedestrians_small --frame-seconds 0.4 --from 0 --to 2.4 --data " +
         GAPLAN_TEST_DATA + " -o " + out),
      0);
  EXPECT_TRUE(loadScenario(out).scenario);
  // Bad input: exit 2, one "error:" line.
  for (const std::string bad : {" --from 2 --to 1", " --from 0 --to 1 --robot 1,2,3",
                                " --from 50 --to 60", " --from 0 --to 1 --frame-seconds -1"}) {
    EXPECT_EQ(sh(g + " import-tracks " + kSmall +
                 (bad.find("frame") == std::string::npos ? " --frame-seconds 0.4" : "") + bad +
                 " > /dev/null 2> " + err),
              2)
        << bad;
    EXPECT_EQ(slurp(err).rfind("error: ", 0), 0u) << slurp(err);
  }
  EXPECT_EQ(
      sh(g + " import-tracks /nonexistent/x.txt --from 0 --to 1 --frame-seconds 0.4 2> " + err), 2);
  EXPECT_NE(slurp(err).find("x.txt: cannot read"), std::string::npos) << slurp(err);
  EXPECT_EQ(sh(g + " import-tracks " + kSmall + " --from 0 --to 1 2> " + err), 2);  // unknown clock
  EXPECT_NE(slurp(err).find("give --frame-seconds"), std::string::npos) << slurp(err);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gaplan
