// gaplan bench: every planner on the same scenarios of a suite; gaplan merge: shards into one.

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "data_lookup.hpp"
#include "gaplan/io/bench_io.hpp"
#include "gaplan/io/pedestrian_io.hpp"
#include "gaplan/render/charts.hpp"
#include "gaplan/render/tables.hpp"
#include "gaplan/suite/barn.hpp"
#include "gaplan/suite/clutter.hpp"
#include "gaplan/suite/crowds.hpp"
#include "gaplan/suite/rooms.hpp"
#include "gaplan/suite/harness.hpp"
#include "progress.hpp"

namespace gaplan::cli {

namespace {

struct BenchOpts {
  std::string suite = "table1";
  std::string data;
  std::string maps;
  int runs = 30;
  std::uint64_t seed = 1;
  std::string planners = "ga";
  int jobs = 1;
  std::string json;
  std::string shard;
  std::vector<int> rows{20, 80, 200};
  bool quiet = false;
  bool convergence = false;
  std::string convergence_svg;
  std::string convergence_row;
  std::string svg_dir;
  std::string sensing = "exact";
  std::string robot = "holonomic";
  ResourceBudget budget;
};

void addBenchOptions(CLI::App& sub, BenchOpts& o) {
  sub.add_option("--suite", o.suite,
                 "Suite: table1 (the paper's), crowds (ETH/UCY recordings), clutter, "
                 "clutter-dynamic (BARN's cellular automaton), rooms (a floor plan), barn "
                 "(BARN's 200 worlds: rows tune, report)")
      ->check(CLI::IsMember({"table1", "crowds", "clutter", "clutter-dynamic", "rooms", "barn"}));
  sub.add_option(
      "--maps", o.maps,
      "rooms: folder of rooms.yaml (default: the install's or the source tree's data/maps)");
  sub.add_option(
      "--data", o.data,
      "Folder of the pedestrian recordings or the BARN worlds (default: the install's or the "
      "source tree's data/pedestrians, data/barn)");
  sub.add_option("--runs", o.runs, "Runs per row")->check(CLI::Range(1, 1000000));
  sub.add_option("--seed", o.seed, "Suite seed")->check(seedRange());
  sub.add_option(
      "--planner", o.planners,
      "Comma-separated planners; a variant adds parameters: ga:warm_start=false:population=20");
  sub.add_option("--jobs", o.jobs, "Scenarios run in parallel (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  sub.add_option("--json", o.json, "Write the result (with every run) to this file");
  sub.add_option("--shard", o.shard,
                 "K/M: run every M-th run starting at K (merge shards with gaplan merge)");
  sub.add_option("--sensing", o.sensing,
                 "Sensor of every scenario: exact (as the suite makes it), noisy (position "
                 "noise 0.05 m, or 0.05 "
                 "of a step in table1; dropout 0.1; latency 1 cycle; estimated velocities) or "
                 "laser (720 beams over 360 degrees, range noise 0.01, max range the sensor "
                 "range; the planners see the tracks and static points made of the scan)")
      ->check(CLI::IsMember({"exact", "noisy", "laser"}));
  sub.add_option("--rows", o.rows, "table1 rows (obstacle counts)")->delimiter(',');
  sub.add_option(
         "--robot", o.robot,
         "Robot model of every scenario: holonomic (the suite's), or unicycle with the suite's "
         "TurtleBot- or Jackal-like limits (BENCHMARKS.md)")
      ->check(CLI::IsMember({"holonomic", "unicycle"}));
  sub.add_flag("--convergence", o.convergence,
               "Also print the GA's min and mean cost per generation");
  sub.add_flag("--quiet", o.quiet, "No progress output");
  sub.add_option("--convergence-svg", o.convergence_svg,
                 "Write the paper's Figure 2 (min and mean GA cost per generation, averaged over "
                 "the cycles of "
                 "a row) for the first planner that has generations");
  sub.add_option("--convergence-row", o.convergence_row,
                 "With --convergence-svg: the row (default: the first)");
  sub.add_option(
      "--svg", o.svg_dir,
      "Write pictures to this folder: <suite>.svg (planners per row: steps, collisions, planning "
      "time) and <suite>-convergence-<planner>-<row>.svg");
  addBudgetOptions(sub, o.budget);
}

// The sweep's options from the command line (the shard checked).
BenchOptions benchOptions(const BenchOpts& o) {
  BenchOptions opt;
  opt.budget = o.budget;
  opt.runs = o.runs;
  opt.jobs = o.jobs;
  opt.sensing = sensingPresetOf(o.sensing);
  opt.robot = o.robot == "unicycle" ? RobotModel::kUnicycle : RobotModel::kHolonomic;
  if (!o.shard.empty())
    if (auto e = parseShard(o.shard, opt.shard_index, opt.shard_count); !e.empty())
      throw InputError(e);
  return opt;
}

// The suite --suite names, with its data read.
SuiteDef benchSuite(const BenchOpts& o) {
  if (o.suite == "crowds") {
    LoadedCrowds crowds = loadCrowds(pedestrianDataDir(o.data));
    if (!crowds.error.empty()) throw InputError(crowds.error);
    return crowdsSuiteDef(std::move(crowds.recordings), o.seed);
  }
  if (o.suite == "clutter" || o.suite == "clutter-dynamic")
    return clutterSuite(o.seed, o.suite == "clutter-dynamic");
  if (o.suite == "barn") return barnSuite(loadBarn(o.data), o.seed);
  if (o.suite == "rooms") {
    RoomsMap rooms = loadRoomsMap(o.maps);
    return roomsSuite(std::move(rooms.map), rooms.path, o.seed);
  }
  return table1Suite(o.seed, o.rows);
}

void checkConvergenceRow(const BenchOpts& o, const SuiteDef& suite) {
  if (o.convergence_row.empty() ||
      std::any_of(suite.rows.begin(), suite.rows.end(),
                  [&](const SuiteRow& r) { return r.label == o.convergence_row; }))
    return;
  std::string labels;
  for (const auto& r : suite.rows) {
    if (!labels.empty()) labels += ", ";
    labels += r.label;
  }
  throw InputError(fmt::format("--convergence-row: the suite {} has no row \"{}\" (its rows: {})",
                               suite.name, o.convergence_row, labels));
}

// --convergence-svg: the chosen row's GA convergence.
void writeConvergence(const BenchOpts& o, const BenchResult& result, AtomicFile& out) {
  const ConvergencePick pick = pickConvergence(result, o.convergence_row);
  if (!pick.row)
    throw InputError(
        o.convergence_row.empty()
            ? std::string("--convergence-svg: no planner in the run has generations (a GA)")
            : "--convergence-svg: no GA row \"" + o.convergence_row + "\"");
  out.write(convergenceSvg(pick.row->convergence(),
                           fmt::format("{} row {}, planner {}: min and mean cost per generation",
                                       result.suite, pick.row->label, pick.planner->name)));
}

// --svg: the suite's chart and every row's convergence, into the folder.
void writeSvgFolder(const std::string& folder, const BenchResult& result) {
  const std::filesystem::path dir(folder);
  writeFileAtomically((dir / (result.suite + ".svg")).string(), benchSvg(result));
  for (const auto& p : result.planners)
    for (const auto& r : p.rows)
      if (const auto c = r.convergence(); !c.empty())
        writeFileAtomically((dir / convergencePictureName(result.suite, p.name, r.label)).string(),
                            convergenceSvg(c, fmt::format("convergence: {} row {}, planner {}",
                                                          result.suite, r.label, p.name)));
}

int runBenchCommand(const BenchOpts& o) {
  BenchOptions opt = benchOptions(o);
  std::vector<PlannerVariant> planners;
  if (auto e = parsePlannerList(o.planners, planners); !e.empty()) throw InputError(e);
  if (auto e = checkTable1Rows(o.rows); !e.empty()) throw InputError(e);
  const SuiteDef suite = benchSuite(o);
  checkConvergenceRow(o, suite);
  // Outputs are checked and opened before the runs, so a bad path costs no time.
  std::vector<NamedPath> outputs;
  if (!o.json.empty()) outputs.push_back({"--json", o.json});
  if (!o.convergence_svg.empty()) outputs.push_back({"--convergence-svg", o.convergence_svg});
  if (!o.svg_dir.empty())
    outputs.push_back(
        {"--svg", (std::filesystem::path(o.svg_dir) / (suite.name + ".svg")).string()});
  refuseClashes({}, outputs);
  std::unique_ptr<AtomicFile> json_out, conv_out;
  if (!o.json.empty()) json_out = std::make_unique<AtomicFile>(o.json);
  if (!o.convergence_svg.empty()) conv_out = std::make_unique<AtomicFile>(o.convergence_svg);
  if (!o.svg_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.svg_dir, ec);
    if (ec || !std::filesystem::is_directory(o.svg_dir))
      throw InputError(fmt::format("--svg {}: cannot make the folder", o.svg_dir));
  }
  Progress progress(
      static_cast<long long>(runsInShard(opt.runs, opt.shard_index, opt.shard_count)) *
          static_cast<long long>(suite.rows.size()) * static_cast<long long>(planners.size()),
      !o.quiet);
  opt.on_run_done = [&progress] { progress.tick(); };
  BenchResult result;
  if (auto e = runBench(suite, planners, opt, result); !e.empty())
    throw InputError(e.find(" budget of ") != std::string::npos ? e + budgetHint(e) : e);
  progress.finish();
  // Every check before the first line on stdout: a refused run prints nothing.
  if (conv_out) writeConvergence(o, result, *conv_out);
  fmt::print("{}", benchTableText(result));
  if (o.convergence) fmt::print("{}", convergenceText(result));
  if (json_out) json_out->write(benchToJson(result) + "\n");
  for (auto* f : {json_out.get(), conv_out.get()})
    if (f) f->commit();
  if (!o.svg_dir.empty()) writeSvgFolder(o.svg_dir, result);
  return 0;
}

}  // namespace

void addBench(CLI::App& app, Action& action) {
  auto o = std::make_shared<BenchOpts>();
  auto* sub = app.add_subcommand("bench", "Run planners on a suite and print the paper's table");
  addBenchOptions(*sub, *o);
  sub->callback([o, &action] { action = [o] { return runBenchCommand(*o); }; });
}

void addMerge(CLI::App& app, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* sub =
      app.add_subcommand("merge", "Combine bench shards (--shard K/M) into one result on stdout");
  sub->add_option("files", *files, "Bench JSON files")->required();
  sub->callback([files, &action] {
    action = [files] {
      LoadedBench merged = mergeBenchFiles(*files);
      if (!merged.error.empty()) throw InputError(merged.error);
      fmt::print("{}\n", benchToJson(merged.bench));
      return 0;
    };
  });
}

void addReport(CLI::App& app, Action& action) {
  auto o = std::make_shared<std::pair<std::string, bool>>();
  auto* sub = app.add_subcommand(
      "report", "Print the table of a bench or merge JSON file (as gaplan bench prints it)");
  sub->add_option("file", o->first, "Bench JSON file (gaplan bench --json, gaplan merge)")
      ->required();
  sub->add_flag("--convergence", o->second, "Also print the GA's min and mean cost per generation");
  sub->callback([o, &action] {
    action = [o] {
      // Read and checked as merge reads a shard: a hand-edited file is refused, not printed.
      LoadedBench loaded = loadBench(o->first);
      if (!loaded.error.empty()) throw InputError(loaded.error);
      if (loaded.bench.shard_count > 1)
        throw InputError(
            fmt::format("{}: /shard: shard {}/{} holds part of the sweep; merge the shards first "
                        "(gaplan merge)",
                        o->first, loaded.bench.shard_index, loaded.bench.shard_count));
      fmt::print("{}", benchTableText(loaded.bench));
      if (o->second) fmt::print("{}", convergenceText(loaded.bench));
      return 0;
    };
  });
}

}  // namespace gaplan::cli
