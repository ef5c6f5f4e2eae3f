#include "gaplan/ga/ga_params.hpp"

#include "gaplan/planning/final_approach.hpp"

#include <array>
#include <cmath>

namespace gaplan {
namespace {

constexpr std::array<std::string_view, 2> kFitnessNames{"paper", "spacetime"};

using G = GaParams;
// clang-format off
const ParamTable<GaParams> kTable{
  intParam<G>("population", [](G& p) -> int& { return p.population; }, 4, 1000, "",
              "N, paths in the population; cost O(N) per generation"),
  intParam<G>("generations", [](G& p) -> int& { return p.generations; }, 0, 10000, "",
              "t, generations per planning cycle; cost linear"),
  intParam<G>("stall_generations", [](G& p) -> int& { return p.stall_generations; }, 0, 10000, "",
              "stop once the best path has not improved for this many generations; 0: never early"),
  intParam<G>("restarts", [](G& p) -> int& { return p.restarts; }, 0, 1000, "",
              "when the best has stalled and costs more than last cycle's, replace all but the restart_keep "
              "best paths by new random ones and go on, at most this many times a cycle; 0: off"),
  intParam<G>("restart_keep", [](G& p) -> int& { return p.restart_keep; }, 1, 1000, "",
              "the best paths a restart keeps"),
  numberParam<G>("budget_ms", [](G& p) -> double& { return p.budget_ms; }, 0, 1e6, "ms",
                 "time budget per planning cycle (0: none, only the caller's deadline); makes runs machine-dependent"),
  intParam<G>("elite", [](G& p) -> int& { return p.elite; }, 1, 1000, "",
              "n, how many of the best paths may be chosen as parent A; at most population"),
  intParam<G>("max_iter", [](G& p) -> int& { return p.max_iter; }, 1, 10000, "",
              "MAX_ITER, selections per generation; cost linear"),
  intParam<G>("taboo", [](G& p) -> int& { return p.taboo; }, 0, 10000, "",
              "k, iterations a crossed parent stays taboo"),
  intParam<G>("mutation_radius", [](G& p) -> int& { return p.mutation_radius; }, 1, 1001, "cells",
              "a mutation moves the middle gene by up to this on each axis"),
  numberParam<G>("goal_bias", [](G& p) -> double& { return p.goal_bias; }, 0, 1, "",
                 "share of initial paths aimed at the best end cell"),
  numberParam<G>("control_spread", [](G& p) -> double& { return p.control_spread; }, 0, 1, "",
                 "initial control points lie within this share of the half map around the chord's midpoint"),
  boolParam<G>("seed_chord", [](G& p) -> bool& { return p.seed_chord; },
               "the initial population holds the straight chord to the best end cell"),
  intParam<G>("side_seeds", [](G& p) -> int& { return p.side_seeds; }, 0, 1000, "",
              "initial paths to the best end bent to alternating sides of the chord (diversity)"),
  intParam<G>("max_wait", [](G& p) -> int& { return p.max_wait; }, 0, 20, "steps",
              "a path may start with up to this many steps of waiting (space-time fitness only)"),
  numberParam<G>("turn_cost", [](G& p) -> double& { return p.turn_cost; }, 0, 100, "",
                 "unicycle: the turn to a path's first move counts as this many times the whole steps it takes, "
                 "as waits (0: off, the default by measurement)"),
  numberParam<G>("wait_mutation", [](G& p) -> double& { return p.wait_mutation; }, 0, 1, "",
                 "chance a mutation also changes the wait by one step"),
  boolParam<G>("drive", [](G& p) -> bool& { return p.drive; },
               "a robot that cannot step any way at once (unicycle, max_accel): choose the plan by rollouts of "
               "the robot's model from its state at several speed profiles, and send the rollout's first command "
               "(false: the best path's cells, driven by the pursuit tracker)"),
  intParam<G>("drive_patience", [](G& p) -> int& { return p.drive_patience; }, 0, 1000, "cycles",
              "driven plans: cycles at rest with nothing moving in reach before the tracker plans (0: never)"),
  intParam<G>("drive_paths", [](G& p) -> int& { return p.drive_paths; }, 1, 1000, "",
              "driven plans: the cheapest paths rolled out"),
  intParam<G>("drive_profiles", [](G& p) -> int& { return p.drive_profiles; }, 1, 8, "",
              "driven plans: the first this many speed profiles are tried"),
  intParam<G>("drive_arcs", [](G& p) -> int& { return p.drive_arcs; }, 0, 8, "",
              "driven plans: escape arcs rolled out beside the paths (turning steadily, at full and half speed)"),
  intParam<G>("rollout_steps", [](G& p) -> int& { return p.rollout_steps; }, 0, 256, "cycles",
              "cycles a rollout drives before the rest of its path is scored as cells; 0: as far as the map "
              "predicts"),
  numberParam<G>("clearance_cost", [](G& p) -> double& { return p.clearance_cost; }, 0, 1e6, "",
                 "a rollout's cost per cycle next to a moving obstacle's predicted disc, falling to 0 at "
                 "`clearance` (0: off)"),
  numberParam<G>("clearance", [](G& p) -> double& { return p.clearance; }, 0, 100, "steps",
                 "how far from a moving obstacle's predicted disc clearance_cost reaches"),
  intParam<G>("smooth_lookahead", [](G& p) -> int& { return p.smooth_lookahead; }, 0, 1000, "cells",
              "shortcut the best path along straight lines up to this far ahead when that does not raise its cost; 0: off"),
  intParam<G>("approach_steps", [](G& p) -> int& { return p.approach_steps; }, 0, ApproachParams::kMaxSteps, "steps",
              "once the goal is this near, search the fewest safe steps to it exactly and take them when they "
              "arrive no later than the GA's plan; 0: off"),
  intParam<G>("skip_waits", [](G& p) -> int& { return p.skip_waits; }, 0, 8, "moves",
              "a plan that starts by waiting is replaced by the fewest safe steps to where it is this many "
              "moves after its waits, when they get there sooner; 0: off"),
  boolParam<G>("warm_start", [](G& p) -> bool& { return p.warm_start; },
               "seed the population with the last cycle's best path, shifted by the step taken"),
  intParam<G>("warm_start_paths", [](G& p) -> int& { return p.warm_start_paths; }, 0, 10, "",
              "with warm start, also seed this many of the last cycle's next best paths"),
  boolParam<G>("safety_filter", [](G& p) -> bool& { return p.safety_filter; },
               "check the executed first step exactly (swept against the visible obstacles' prediction) and "
               "replace it by the nearest admissible step when it would touch one"),
  numberParam<G>("safety_sigmas", [](G& p) -> double& { return p.safety_sigmas; }, 0, 100, "sigmas",
                 "sigmas of an uncertain obstacle's predicted position (sensing, tracks) the safety filter adds, at most a step"),
  numberParam<G>("command_sigmas", [](G& p) -> double& { return p.command_sigmas; }, 0, 100, "sigmas",
                 "the same in the check of the velocity command (unicycle, acceleration limits)"),
  intParam<G>("escape_cycles", [](G& p) -> int& { return p.escape_cycles; }, 0, 100, "cycles",
              "the safety filter looks this far past the cycle for a way on that keeps clear: after the "
              "velocity command (brake and stand, or speed up straight, left or right and then brake to rest "
              "short of walls and static geometry), or after a holonomic "
              "step (stand, go on, or step along a heading); 0: the cycle (and the stop) only"),
  numberParam<G>("safety_margin", [](G& p) -> double& { return p.safety_margin; }, 0, 10, "steps",
                 "clearance the safety filter demands"),
  // The local map (CostMapParams, GaParams::map).
  intParam<G>("size", [](G& p) -> int& { return p.map.size; }, 0, 1001, "cells",
              "S, cells per side, 0 or odd; 0: just enough for the sensor range. Cost O(S^2)"),
  numberParam<G>("resolution", [](G& p) -> double& { return p.map.resolution; }, 0, 1e9, "world units",
                 "per cell; 0: one robot step"),
  choiceParam<G>("fitness", kFitnessNames, [](const G& p) { return p.map.fitness == Fitness::kPaper ? 0 : 1; },
                 [](G& p, int i) { p.map.fitness = i == 0 ? Fitness::kPaper : Fitness::kSpaceTime; },
                 "snapshot map, or the k-th path cell scored against where obstacles will be k steps ahead"),
  numberParam<G>("obstacle_cost", [](G& p) -> double& { return p.map.obstacle_cost; }, 0, 1e12, "",
                 "added inside each obstacle disc grown by the robot radius and inflation", true),
  numberParam<G>("inflation", [](G& p) -> double& { return p.map.inflation; }, 0, 1e6, "cells",
                 "extra clearance (cutting corners between cell centres)"),
  numberParam<G>("gauss_height", [](G& p) -> double& { return p.map.gauss_height; }, 0, 1e12, "",
                 "peak of the directed Gaussian around each obstacle (0: off)"),
  numberParam<G>("gauss_sigma", [](G& p) -> double& { return p.map.gauss_sigma; }, 0, 1e6, "cells",
                 "its width across the motion and behind", true),
  numberParam<G>("gauss_lookahead", [](G& p) -> double& { return p.map.gauss_lookahead; }, 0, 1e6, "steps",
                 "its stretch ahead, times the obstacle's speed in cells per step"),
  numberParam<G>("step_cost", [](G& p) -> double& { return p.map.step_cost; }, 0, 1e12, "",
                 "cost of one cell of travel (a diagonal costs sqrt 2)"),
  numberParam<G>("path_weight", [](G& p) -> double& { return p.map.path_weight; }, 0, 1e12, "",
                 "weight of each cell's distance to the goal"),
  numberParam<G>("border_weight", [](G& p) -> double& { return p.map.border_weight; }, 0, 1e12, "",
                 "weight of the end cell's distance to the goal, in cells"),
  numberParam<G>("prediction_growth", [](G& p) -> double& { return p.map.prediction_growth; }, 0, 1e6,
                 "cells per step", "space-time: predicted discs grow by this per step of lookahead"),
  numberParam<G>("uncertainty_sigmas", [](G& p) -> double& { return p.map.uncertainty_sigmas; }, 0, 1e6,
                 "sigmas", "predicted discs grow by this many sigmas of the estimate's predicted position "
                 "(sensing, tracks) where that passes prediction_growth"),
  numberParam<G>("uncertainty_cap", [](G& p) -> double& { return p.map.uncertainty_cap; }, 0, 1e6, "cells",
                 "the most a predicted disc grows by uncertainty_sigmas"),
  numberParam<G>("reach_time", [](G& p) -> double& { return p.map.reach_time; }, 0, 60, "s",
                 "for this long a predicted disc whose velocity is not known (its sigma over twice its estimate: "
                 "a newborn or lost track) grows past the cap by one sigma a second, its reachable disc; 0: off"),
  intParam<G>("layers", [](G& p) -> int& { return p.map.layers; }, 0, 256, "",
              "space-time: time layers (cells further along use the last); 0: S / 2 + 2"),
  numberParam<G>("horizon", [](G& p) -> double& { return p.map.horizon; }, 0, 1e6, "s",
                 "space-time: the least time the layers span (a short cycle: a layer spans several cycles); "
                 "0: a layer a cycle"),
  boolParam<G>("bounce_prediction", [](G& p) -> bool& { return p.map.bounce_prediction; },
               "space-time: predicted discs bounce off the static geometry instead of passing through it"),
  boolParam<G>("beyond_horizon", [](G& p) -> bool& { return p.map.beyond_horizon; },
               "space-time: whether cells past the last layer see the obstacles predicted there (false: only "
               "walls and Path)"),
  numberParam<G>("static_cost", [](G& p) -> double& { return p.map.static_cost; }, 0, 1e12, "",
                 "static map: inflation cost next to the lethal cells, falling to 0 over static_inflation"),
  numberParam<G>("tight_cost", [](G& p) -> double& { return p.map.tight_cost; }, 0, 1e12, "",
                 "static map: cost of a cell too close to static geometry at its centre but not everywhere"),
  numberParam<G>("static_inflation", [](G& p) -> double& { return p.map.static_inflation; }, 0, 100, "cells",
                 "static map: how far past the lethal cells the inflation cost reaches"),
  intParam<G>("reroute_patience", [](G& p) -> int& { return p.map.reroute_patience; }, 0, 1000000, "cycles",
              "static map: cycles without progress down the field before it reroutes around the discs in sight (0: never)"),
};
// clang-format on

// What one parameter's range cannot say.
std::string crossChecks(const GaParams& p) {
  if (p.elite > p.population)
    return fmt::format("elite: must be <= population ({}) (got {})", p.population, p.elite);
  if (p.map.size != 0 && p.map.size % 2 == 0)
    return fmt::format("size: must be 0 or odd (got {})", p.map.size);
  if (p.map.size != 0 && p.map.size < 5)
    return fmt::format("size: must be 0 or at least 5 (got {})", p.map.size);
  return {};
}

}  // namespace

const ParamTable<GaParams>& gaParamTable() { return kTable; }

std::string GaParams::validate() const {
  if (auto e = validateParams(kTable, *this); !e.empty()) return e;
  return crossChecks(*this);
}

GaParams GaParams::paper() {
  GaParams p;
  p.map.fitness = Fitness::kPaper;
  p.map.gauss_height = 2.0;
  p.map.gauss_sigma = 1.0;
  p.map.gauss_lookahead = 4.0;
  p.map.inflation = 0.5;
  p.max_wait = 0;
  p.warm_start = false;
  p.smooth_lookahead = 0;
  p.safety_filter = false;
  p.approach_steps = 0;
  p.skip_waits = 0;
  p.drive = false;  // the paper's robot steps any way at once; its plan is its cells
  // The paper runs all t generations from a random 3-point population (N = 40, this
  // project's first reading: the paper gives no N).
  p.population = 40;
  p.stall_generations = 0;
  p.restarts = 0;
  // Equation 1 read literally: Path(p), the distance to the goal, on every cell the path
  // passes; the end cell's own Path term is then its border penalty. Measured against
  // the end-cell-only reading on seed 1: 102.6 against 114.4 avg steps, 1 contact
  // against 3 (scripts/ga_paper_readings.sh, BENCHMARKS.md).
  p.map.path_weight = 1.0;
  p.map.border_weight = 0.0;
  p.side_seeds = 0;
  return p;
}

std::string applyGaParams(const ParamSet& set, GaParams& p, std::string_view planner) {
  if (auto e = applyParams(kTable, set, p, planner); !e.empty()) return e;
  std::string e = crossChecks(p);
  if (e.empty()) return e;
  // Name a value that was given: the field itself, or else what it was checked against
  // (elite's default against a population given too small).
  const std::string field = e.substr(0, e.find(':'));
  for (const auto& q : set)
    if (q.key == field) return (q.origin.empty() ? q.key : q.origin) + e.substr(field.size());
  for (const auto& q : set)
    if (q.key == "population" && field == "elite")
      return fmt::format("{}: {}", q.origin.empty() ? q.key : q.origin, e);
  return e;
}

}  // namespace gaplan
