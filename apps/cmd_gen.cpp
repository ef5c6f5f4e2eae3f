// gaplan gen: prints a scenario of a suite.

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "crowd_data.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/io/pedestrian_io.hpp"
#include "gaplan/suite/crowds.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan::cli {

void addGen(CLI::App& app, Action& action) {
  struct Opts {
    std::string suite = "table1";
    int obstacles = 80;
    std::uint64_t seed = 1;
    int run = 0;
    std::string scene;  // crowds
    std::string data;   // crowds
    std::string goal_knowledge;  // empty: the suite's (position)
    int max_steps = 0;           // 0: the suite's
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("gen", "Print the scenario that one run of a suite uses");
  sub->add_option("--suite", o->suite, "Suite name (table1, crowds, scale)")
      ->check(CLI::IsMember({"table1", "crowds", "scale"}));
  sub->add_option("--obstacles", o->obstacles, "Number of obstacles (20, 80, 200 are the paper's rows)")
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--seed", o->seed, "Suite seed")->check(seedRange());
  sub->add_option("--run", o->run, "Run index within the row")->check(CLI::Range(0, 100000000));
  sub->add_option("--scene", o->scene, "crowds: the scene (biwi_eth, biwi_hotel, crowds_zara01, ...)");
  sub->add_option("--data", o->data, "crowds: folder of the pedestrian files (default: found above)");
  sub->add_option("--goal-knowledge", o->goal_knowledge, "What the planner knows of the goal")
      ->check(CLI::IsMember({"position", "bearing", "none"}));
  sub->add_option("--max-steps", o->max_steps, "Steps before a run counts as failed (0: the suite's)")
      ->check(CLI::Range(0, ScenarioLimits::kMaxSteps));  // what a file may hold
  sub->callback([o, &action] {
    action = [o] {
      if (o->suite == "crowds") {
        if (o->scene.empty()) throw InputError("gen --suite crowds: give --scene");
        LoadedRecording rec = loadCrowdScene(pedestrianDataDir(o->data), o->scene);
        if (!rec.recording) throw InputError(rec.error);
        fmt::print("{}\n", scenarioToJson(crowdsRunScenario(*rec.recording, o->run)));
        return 0;
      }
      Scenario s = o->suite == "scale" ? scaleScenario(o->obstacles, o->seed, o->run)
                                       : table1Scenario(o->obstacles, o->seed, o->run);
      if (o->goal_knowledge == "bearing") s.robot.goal_knowledge = GoalKnowledge::kBearing;
      if (o->goal_knowledge == "none") s.robot.goal_knowledge = GoalKnowledge::kNone;
      if (o->max_steps > 0) s.max_steps = o->max_steps;
      fmt::print("{}\n", scenarioToJson(s));
      return 0;
    };
  });
}

}  // namespace gaplan::cli
