// gaplan run: drives one scenario to the end.

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/io/result_io.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/sim/planner_factory.hpp"
#include "gaplan/sim/simulator.hpp"

namespace gaplan::cli {

void addRun(CLI::App& app, Action& action) {
  struct Opts {
    std::string file;
    std::string planner;
    std::uint64_t seed = 0;
    bool json = false;
    std::string trace;
    std::vector<std::string> params;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("run", "Drive a scenario file to the end and report the run");
  sub->add_option("scenario", o->file, "Scenario file (gaplan-scenario/1 JSON)")->required();
  auto* planner_opt = sub->add_option("--planner", o->planner, "Planner name (default: the scenario's)");
  auto* seed_opt = sub->add_option("--seed", o->seed, "Planner seed (default: the scenario's)");
  sub->add_flag("--json", o->json, "Print the result as one JSON object");
  sub->add_option("--trace", o->trace, "Write one JSON line per step to this file");
  sub->add_option("--param", o->params, "Planner parameter key=value (repeatable; overrides the file's)");
  sub->callback([o, planner_opt, seed_opt, &action] {
    const bool planner_given = planner_opt->count() > 0, seed_given = seed_opt->count() > 0;
    action = [o, planner_given, seed_given] {
      LoadedScenario loaded = loadScenario(o->file);
      if (!loaded.scenario) throw InputError(loaded.error);
      Scenario s = std::move(*loaded.scenario);
      if (planner_given && o->planner != s.planner.name) {
        s.planner.name = o->planner;
        s.planner.params.clear();  // the file's parameters belong to its own planner
      }
      if (seed_given) s.planner.seed = o->seed;
      for (const auto& p : o->params) s.planner.params.push_back(parseParamArg(p));
      MadePlanner made = makePlanner(s.planner.name, s.planner.params, s);
      if (!made.planner) throw InputError(fmt::format("{}: /planner: {}", o->file, made.error));

      std::unique_ptr<AtomicFile> trace;
      if (!o->trace.empty()) trace = std::make_unique<AtomicFile>(o->trace);
      RunOptions opts;
      if (trace) opts.on_step = [&](const StepRecord& r) { trace->write(traceLine(r) + "\n"); };
      const RunResult r = simulate(s, *made.planner, opts);
      if (trace) trace->commit();
      if (o->json) {
        fmt::print("{}\n", runResultToJson(s, s.planner.name, r));
      } else {
        const Timing t = timingOf(r.plan_ms);
        fmt::print("{}: planner {} seed {}: {} in {} steps, path {:.2f}, {} collisions ({} steps in contact), "
                   "min clearance {:.3f}, plan {:.3f} ms median / {:.3f} p99\n",
                   s.name.empty() ? o->file : s.name, s.planner.name, s.planner.seed,
                   r.reached ? "reached the goal" : "did not reach the goal", r.steps, r.path_length,
                   r.collisions, r.collision_steps, r.min_clearance, t.median, t.p99);
      }
      return 0;
    };
  });
}

}  // namespace gaplan::cli
