// gaplan gen: prints a scenario of a suite.

#include <filesystem>
#include <tuple>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "data_lookup.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/io/map_io.hpp"
#include "gaplan/io/pedestrian_io.hpp"
#include "gaplan/suite/barn.hpp"
#include "gaplan/suite/clutter.hpp"
#include "gaplan/suite/crowds.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/rooms.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan::cli {
namespace {

namespace fs = std::filesystem;

// The index of `label` among the suite's row labels (the first row when empty).
std::size_t rowIndex(const SuiteDef& suite, const std::string& label) {
  if (label.empty()) return 0;
  std::string known;
  for (std::size_t i = 0; i < suite.rows.size(); ++i) {
    if (suite.rows[i].label == label) return i;
    known += (i ? ", " : "") + suite.rows[i].label;
  }
  throw InputError(
      fmt::format("--row {}: no such row of suite {} (rows: {})", label, suite.name, known));
}

// Writes the scenario to `out` ("" : stdout); a generated static grid goes beside it
// as OUT_STEM.map.yaml and .map.pgm, all committed together.
void writeScenario(Scenario s, const std::string& out) {
  const bool grid = s.world.hasStatics() && !s.world.statics->grid.empty() && s.static_map.empty();
  if (!grid) {
    const std::string text = scenarioToJson(s) + "\n";
    if (out.empty())
      fmt::print("{}", text);
    else
      writeFileAtomically(out, text);
    return;
  }
  if (out.empty())
    throw InputError(
        fmt::format("gen: the scenario's static map is written beside it as a map_server map; "
                    "give --out FILE.json"));
  const fs::path o(out);
  const std::string stem = o.stem().string();
  const std::string yaml = (o.parent_path() / (stem + ".map.yaml")).string();
  const std::string pgm = (o.parent_path() / (stem + ".map.pgm")).string();
  refuseClashes({}, {{"--out", out}, {"--out (map)", yaml}, {"--out (image)", pgm}});
  AtomicFile fy(yaml), fp(pgm), fj(out);
  fp.write(occupancyPgm(s.world.statics->grid));
  fy.write(rosMapYaml(s.world.statics->grid, stem + ".map.pgm"));
  s.static_map = stem + ".map.yaml";
  fj.write(scenarioToJson(s) + "\n");
  fp.commit();
  fy.commit();
  fj.commit();
}

struct GenOpts {
  std::string suite = "table1";
  int obstacles = 80;
  std::uint64_t seed = 1;
  int run = 0;
  std::string scene;           // crowds
  std::string data;            // crowds
  std::string goal_knowledge;  // empty: the suite's (position)
  int max_steps = 0;           // 0: the suite's
  std::string row;             // clutter, clutter-dynamic, rooms
  std::string maps;            // rooms
  std::string robot = "holonomic";
  std::string sensing = "exact";
  std::string out;
};

// The options that only some suites take (to refuse them elsewhere).
struct GenFlags {
  CLI::Option *obstacles = nullptr, *scene = nullptr, *data = nullptr, *row = nullptr,
              *maps = nullptr;
};

GenFlags addGenOptions(CLI::App& sub, GenOpts& o) {
  GenFlags f;
  sub.add_option("--suite", o.suite,
                 "Suite name (table1, crowds, scale, clutter, clutter-dynamic, rooms, barn)")
      ->check(CLI::IsMember(
          {"table1", "crowds", "scale", "clutter", "clutter-dynamic", "rooms", "barn"}));
  f.obstacles = sub.add_option("--obstacles", o.obstacles,
                               "Number of obstacles (20, 80, 200 are the paper's rows)")
                    ->check(CLI::Range(0, 1000000));
  sub.add_option("--seed", o.seed, "Suite seed")->check(seedRange());
  sub.add_option("--run", o.run, "Run index within the row")->check(CLI::Range(0, 100000000));
  f.scene = sub.add_option("--scene", o.scene,
                           "crowds: the scene (biwi_eth, biwi_hotel, crowds_zara01, ...)");
  f.data =
      sub.add_option("--data", o.data,
                     "crowds, barn: folder of the pedestrian files or the BARN worlds (default: "
                     "the install's or the source tree's data/pedestrians, data/barn)");
  sub.add_option("--goal-knowledge", o.goal_knowledge, "What the planner knows of the goal")
      ->check(CLI::IsMember({"position", "bearing", "none"}));
  f.row = sub.add_option(
      "--row", o.row,
      "clutter, clutter-dynamic: fill15, fill20, fill25, fill30; rooms: 4, 12 (moving discs), "
      "corridor (people walking towards the robot); "
      "barn: tune, report (--run k: the row's k-th world by BARN index); "
      "default the first");
  f.maps = sub.add_option("--maps", o.maps,
                          "rooms: folder of rooms.yaml (default: the install's or the source "
                          "tree's data/maps)");
  sub.add_option("--robot", o.robot,
                 "Robot model: holonomic (the suite's) or unicycle with the suite's limits, as "
                 "bench --robot")
      ->check(CLI::IsMember({"holonomic", "unicycle"}));
  sub.add_option("--sensing", o.sensing,
                 "Sensor: exact (the suite's), noisy or laser, as bench --sensing")
      ->check(CLI::IsMember({"exact", "noisy", "laser"}));
  sub.add_option(
      "-o,--out", o.out,
      "Write the scenario here instead of printing it (clutter: needed; its map goes beside it as "
      "STEM.map.yaml and STEM.map.pgm)");
  sub.add_option("--max-steps", o.max_steps, "Steps before a run counts as failed (0: the suite's)")
      ->check(CLI::Range(0, ScenarioLimits::kMaxSteps));  // what a file may hold
  return f;
}

// An option another suite takes is refused, not ignored: `--suite table1 --row 200`
// would print a scenario of 80 obstacles.
void refuseOtherSuites(const GenOpts& o, const GenFlags& f) {
  const std::string& su = o.suite;
  const bool grid = su == "clutter" || su == "clutter-dynamic" || su == "rooms" || su == "barn";
  for (const auto& [opt, fits, which] :
       {std::tuple{f.obstacles, su == "table1" || su == "scale", "table1, scale"},
        std::tuple{f.scene, su == "crowds", "crowds"},
        std::tuple{f.data, su == "crowds" || su == "barn", "crowds, barn"},
        std::tuple{f.row, grid, "clutter, clutter-dynamic, rooms, barn"},
        std::tuple{f.maps, su == "rooms", "rooms"}})
    if (opt->count() > 0 && !fits)
      throw InputError(
          fmt::format("gen --suite {}: {} is for {} only", su, opt->get_name(), which));
}

// The rooms map named from where the scenario is written (absolute on stdout).
std::string roomsMapName(const std::string& map_path, const std::string& out) {
  std::error_code ec;
  const fs::path abs = fs::absolute(map_path, ec);
  std::string name = abs.string();
  if (!out.empty()) {
    const fs::path dir = fs::absolute(fs::path(out), ec).parent_path();
    if (auto rel = fs::relative(abs, dir, ec); !ec && !rel.empty()) name = rel.string();
  }
  return name;
}

// The suite --suite names and the index of the --row asked for in it.
SuiteDef genSuite(const GenOpts& o, std::size_t& row_index) {
  SuiteDef suite;
  row_index = 0;
  if (o.suite == "crowds") {
    if (o.scene.empty()) throw InputError("gen --suite crowds: give --scene");
    LoadedRecording rec = loadCrowdScene(pedestrianDataDir(o.data), o.scene);
    if (!rec.recording) throw InputError(rec.error);
    suite = crowdsSuiteDef({std::move(*rec.recording)}, o.seed);
  } else if (o.suite == "clutter" || o.suite == "clutter-dynamic") {
    suite = clutterSuite(o.seed, o.suite == "clutter-dynamic");
    row_index = rowIndex(suite, o.row);
  } else if (o.suite == "barn") {
    suite = barnSuite(loadBarn(o.data), o.seed);
    row_index = rowIndex(suite, o.row);
  } else if (o.suite == "rooms") {
    const RoomsMap rooms = loadRoomsMap(o.maps);
    suite = roomsSuite(rooms.map, roomsMapName(rooms.path, o.out), o.seed);
    row_index = rowIndex(suite, o.row);
  } else {
    suite = table1Suite(o.seed, {o.obstacles});
    if (o.suite == "scale")
      suite.make = [n = o.obstacles, seed = o.seed](std::size_t, int run) {
        return scaleScenario(n, seed, run);
      };
  }
  return suite;
}

int runGen(const GenOpts& o, const GenFlags& f) {
  refuseOtherSuites(o, f);
  // The scenario bench runs (benchScenario), so that `--robot unicycle` and
  // `--sensing noisy` give the file of one run of `bench` with those flags.
  BenchOptions opt;
  opt.robot = o.robot == "unicycle" ? RobotModel::kUnicycle : RobotModel::kHolonomic;
  opt.sensing = sensingPresetOf(o.sensing);
  std::size_t row_index = 0;
  const SuiteDef suite = genSuite(o, row_index);
  Scenario s = benchScenario(suite, opt, row_index, o.run);
  if (o.goal_knowledge == "bearing") s.robot.goal_knowledge = GoalKnowledge::kBearing;
  if (o.goal_knowledge == "none") s.robot.goal_knowledge = GoalKnowledge::kNone;
  if (o.max_steps > 0) s.max_steps = o.max_steps;
  writeScenario(std::move(s), o.out);
  return 0;
}

}  // namespace

void addGen(CLI::App& app, Action& action) {
  auto o = std::make_shared<GenOpts>();
  auto* sub = app.add_subcommand("gen", "Print the scenario that one run of a suite uses");
  const GenFlags flags = addGenOptions(*sub, *o);
  sub->callback([o, &action, flags] { action = [o, flags] { return runGen(*o, flags); }; });
}

}  // namespace gaplan::cli
