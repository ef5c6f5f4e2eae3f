// gaplan run: drives one scenario to the end.

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/baselines/oracle.hpp"
#include "gaplan/io/result_io.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/render/charts.hpp"
#include "gaplan/render/recorder.hpp"
#include "gaplan/render/replay_html.hpp"
#include "gaplan/render/run_svg.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/suite/bench.hpp"
#include "gaplan_ros/run_bag.hpp"
#include "progress.hpp"

namespace gaplan::cli {
namespace {

struct RunOpts {
  std::string file;
  std::string planner;
  std::uint64_t seed = 0;
  bool json = false;
  std::string trace;
  std::vector<std::string> params;
  std::string svg;
  int map_step = -1;
  std::string convergence_svg;
  std::string html;
  std::string bag;
  bool quiet = false;
  ResourceBudget budget;
};

// The scenario file with the command line's planner, seed and parameters, after checking
// that no output is the input or another output (before anything is read or made).
Scenario runScenario(const RunOpts& o, bool planner_given, bool seed_given) {
  std::vector<NamedPath> outputs;
  for (const auto& [option, path] : {std::pair{"--trace", &o.trace}, std::pair{"--svg", &o.svg},
                                     std::pair{"--convergence-svg", &o.convergence_svg},
                                     std::pair{"--html", &o.html}, std::pair{"--bag", &o.bag}})
    if (!path->empty()) outputs.push_back({option, *path});
  refuseClashes({{"scenario", o.file}}, outputs);
  LoadedScenario loaded = loadScenario(o.file);
  if (!loaded.scenario) throw InputError(loaded.error);
  Scenario s = std::move(*loaded.scenario);
  if (planner_given && o.planner != s.planner.name) {
    s.planner.name = o.planner;
    s.planner.params.clear();  // the file's parameters belong to its own planner
  }
  if (seed_given) s.planner.seed = o.seed;
  for (const auto& p : o.params) s.planner.params.push_back(parseParamArg(p));
  return s;
}

// The scenario's planner, and the run checked against the budget before it starts.
MadePlanner runPlanner(const RunOpts& o, const Scenario& s, bool planner_given) {
  MadePlanner made = makePlanner(s.planner.name, s.planner.params, s);
  if (!made.planner) {
    if (findPlanner(s.planner.name))
      throw InputError(made.error);  // names the file's key or the flag
    throw InputError(planner_given ? fmt::format("--planner {}: {}", o.planner, made.error)
                                   : fmt::format("{}: /planner/name: {}", o.file, made.error));
  }
  RunRecording recording;
  recording.trace = !o.trace.empty();
  recording.plans = !o.html.empty() || !o.svg.empty();
  if (auto e = checkRunBudget(s, o.budget, recording); !e.empty())
    throw InputError(fmt::format("{}: {}{}", o.file, e, budgetHint(e)));
  if (o.map_step >= s.max_steps)
    throw InputError(fmt::format("--map-step {}: the scenario has at most {} steps (0 to {})",
                                 o.map_step, s.max_steps, s.max_steps - 1));
  return made;
}

// Every output, opened before the run (a bad path fails first) and committed only when
// all of them have been made.
struct RunOutputs {
  std::unique_ptr<AtomicFile> trace, svg, conv, html;
  std::unique_ptr<ros_bridge::RunBag> bag;
  std::unique_ptr<RemovedOnSignal> bag_guard;
};

RunOutputs openOutputs(const RunOpts& o, const Scenario& s) {
  RunOutputs out;
  if (!o.trace.empty()) out.trace = std::make_unique<AtomicFile>(o.trace);
  if (!o.svg.empty()) out.svg = std::make_unique<AtomicFile>(o.svg);
  if (!o.convergence_svg.empty()) out.conv = std::make_unique<AtomicFile>(o.convergence_svg);
  if (!o.html.empty()) out.html = std::make_unique<AtomicFile>(o.html);
  try {
    if (!o.bag.empty()) out.bag = std::make_unique<ros_bridge::RunBag>(o.bag, s);
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("--bag {}: {}", o.bag, e.what()));
  }
  if (out.bag) out.bag_guard = std::make_unique<RemovedOnSignal>(out.bag->tempPath());
  return out;
}

// The pictures of the finished run (--svg, --convergence-svg, --html), then every output
// committed.
void writeOutputs(const RunOpts& o, const Scenario& s, const MadePlanner& made,
                  const Recording& recording, const RunResult& r, RunOutputs& out) {
  const std::string title = fmt::format("{}{}planner {}, seed {}", s.name,
                                        s.name.empty() ? "" : ": ", s.planner.name, s.planner.seed);
  if (out.svg) {
    if (o.map_step >= 0) {
      if (!made.planner->localMap())
        throw InputError(fmt::format("--map-step: planner {} builds no cost map", s.planner.name));
      if (o.map_step >= r.steps)
        throw InputError(fmt::format("--map-step {}: the run ended after {} steps (0 to {})",
                                     o.map_step, r.steps, r.steps - 1));
    }
    RunSvgOptions so;
    so.map_step = o.map_step;
    out.svg->write(runSvg(s, recording, r, so));
  }
  if (out.conv)
    out.conv->write(
        convergenceSvg(r.convergence, fmt::format("convergence: {}{}planner {}", s.name,
                                                  s.name.empty() ? "" : ", ", s.planner.name)));
  if (out.html) out.html->write(replayHtml(s, recording, r, title));
  for (auto* f : {out.trace.get(), out.svg.get(), out.conv.get(), out.html.get()})
    if (f) f->commit();
  if (out.bag) out.bag->commit();
}

// The run's one-line report on stdout (or, with --json, its JSON object).
void printRun(const RunOpts& o, const Scenario& s, const MadePlanner& made, const RunResult& r) {
  if (o.json) {
    fmt::print("{}\n", runResultToJson(s, s.planner.name, r));
    return;
  }
  const Timing t = timingOf(r.plan_ms);
  const double clearance = reportedClearance(r);
  // The oracle searches once (or a few times) and replays: its time is per search.
  std::string plan =
      fmt::format("plan {:.3f} ms median / {:.3f} p99 / {:.3f} max", t.median, t.p99, t.max);
  if (const auto* oracle = dynamic_cast<const OraclePlanner*>(made.planner.get())) {
    double total = 0;
    for (const double ms : r.plan_ms) total += ms;
    const auto n = oracle->searches();
    plan = fmt::format("plan {:.3f} ms per search ({} search{}, replayed between)",
                       n > 0 ? total / static_cast<double>(n) : 0.0, n, n == 1 ? "" : "es");
  }
  fmt::print(
      "{}: planner {} seed {}: {} in {} steps, path {:.2f}, {} contact episodes ({} steps in "
      "contact), min clearance {}, {}, prepared in {:.3f} ms\n",
      escapeControl(s.name.empty() ? o.file : s.name), escapeControl(s.planner.name),
      s.planner.seed, r.reached ? "reached the goal" : "did not reach the goal", r.steps,
      r.path_length, r.collisions, r.collision_steps,
      std::isfinite(clearance) ? fmt::format("{:.3f}", clearance) : "none (no obstacle in range)",
      plan, r.prepare_ms);
}

// gaplan run itself: the scenario, its planner, the outputs, the run, the report.
int driveScenario(const RunOpts& o, bool planner_given, bool seed_given) {
  const Scenario s = runScenario(o, planner_given, seed_given);
  MadePlanner made = runPlanner(o, s, planner_given);
  RunOutputs out = openOutputs(o, s);

  RecorderOptions ro;
  ro.plans = static_cast<bool>(out.html) || o.map_step >= 0;
  ro.map_step = o.map_step;
  ro.map_budget = out.html ? 4'000'000 : 0;
  ro.expected_steps = s.max_steps;
  Recorder recorder(*made.planner, ro);
  const bool record = out.svg || out.html;
  Progress progress(s.max_steps, !o.quiet, "steps (at most)");
  RunOptions opts;
  double trace_bytes = 0;  // its estimate leaves out the obstacles seen: counted here
  opts.on_step = [&](const StepRecord& r) {
    if (out.trace) {
      const std::string line = traceLine(r) + "\n";
      trace_bytes += static_cast<double>(line.size());
      if (trace_bytes > static_cast<double>(o.budget.bytes))
        throw InputError(
            fmt::format("--trace {}: the trace passed the output limit of {} bytes at step {}{}",
                        o.trace, o.budget.bytes, r.step, budgetHint("memory")));
      out.trace->write(line);
    }
    if (record) recorder(r);
    if (out.bag) (*out.bag)(r, made.planner->localMap());
    progress.tick();
  };
  const RunResult r = simulate(s, *made.planner, opts);
  progress.finish();
  writeOutputs(o, s, made, recorder.recording(), r, out);
  printRun(o, s, made, r);
  return 0;
}

}  // namespace

void addRun(CLI::App& app, Action& action) {
  auto o = std::make_shared<RunOpts>();
  auto* sub = app.add_subcommand("run", "Drive a scenario file to the end and report the run");
  // Not ->required(): without it the callback says how to get a scenario, not only that one is
  // missing.
  sub->add_option("scenario", o->file, "Scenario file (gaplan-scenario/1 JSON)");
  auto* planner_opt =
      sub->add_option("--planner", o->planner, "Planner name (default: the scenario's)");
  auto* seed_opt = sub->add_option("--seed", o->seed, "Planner seed (default: the scenario's)")
                       ->check(seedRange());
  sub->add_flag("--json", o->json, "Print the result as one JSON object");
  sub->add_option("--trace", o->trace, "Write one JSON line per step to this file");
  sub->add_option("--param", o->params,
                  "Planner parameter key=value (repeatable; overrides the file's)");
  auto* svg_opt = sub->add_option(
      "--svg", o->svg,
      "Write a picture of the run (SVG): obstacle trails, the robot's path by time, "
      "contacts");
  sub->add_option("--map-step", o->map_step,
                  "With --svg: also draw the local cost map of step K as a heat map")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()))
      ->needs(svg_opt);
  sub->add_option(
      "--convergence-svg", o->convergence_svg,
      "Write the GA's min and mean cost per generation, averaged over the cycles (SVG)");
  sub->add_option("--html", o->html,
                  "Write a self-contained replay page (HTML): play, pause, step, slider, toggles");
  sub->add_option(
      "--bag", o->bag,
      "Write the run as a ROS 1 bag: robot, plan, obstacles, cost map, cmd_vel, odom, tf "
      "(docs/ros.md)");
  sub->add_flag("--quiet", o->quiet,
                "No progress bar (it is drawn only when stderr is a terminal)");
  addBudgetOptions(*sub, o->budget);
  sub->callback([o, planner_opt, seed_opt, &action] {
    if (o->file.empty())
      throw CLI::ValidationError(
          "run: no scenario file; usage: gaplan run SCENARIO.json [--svg run.svg] (make one with "
          "`gaplan gen > "
          "s.json`; gaplan run --help lists the options)");
    const bool planner_given = planner_opt->count() > 0, seed_given = seed_opt->count() > 0;
    action = namingInput(o->file, [o, planner_given, seed_given] {
      return driveScenario(*o, planner_given, seed_given);
    });
  });
}

}  // namespace gaplan::cli
