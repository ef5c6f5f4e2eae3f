#pragma once
// Parameters of the paper's GA. Ranges, units and the keys of scenario files and
// --param are declared once, in gaParamTable(); defaults were chosen by measurement
// (BENCHMARKS.md for the current figures, docs/tuning-log.md for how they were chosen).

#include <string>

#include "gaplan/costmap/costmap_params.hpp"
#include "gaplan/planning/safety.hpp"

namespace gaplan {

struct GaParams {
  // Each field: meaning; unit and range (the range is enforced by gaParamTable(), which
  // also makes `gaplan planners` and docs/api.md); effect on plans and on run time. The
  // measurements behind each default are in docs/tuning-log.md, by parameter name.

  // The local map: size S, resolution, the three cost terms, the border penalty
  // (costmap_params.hpp). Inflation 0: the safety filter checks the executed step
  // exactly, so the map need not keep paths further off.
  CostMapParams map = [] {
    CostMapParams m;
    m.inflation = 0.0;
    return m;
  }();
  // N, paths in the population; count, 4-1000. More finds rarer paths; each generation
  // costs O(N).
  int population = 20;
  // t, generations per planning cycle at most; count, 0-10000. 0 returns the initial
  // population's best (no evolution). Cost linear.
  int generations = 25;
  // Stop once the best path has not improved for this many generations in a row;
  // generations, 0-10000 (0: never early). Lower is faster and searches less;
  // deterministic, unlike a time budget.
  int stall_generations = 3;
  // Restarts: when the best has stalled and still costs more than the last cycle's best
  // (the world took away what the last plan promised), all but the restart_keep best
  // paths are drawn anew and evolution goes on, within `generations`; times a cycle,
  // 0-1000 (0: off). A stalled population of N has often lost the paths it needs; each
  // restart costs at most the generations it adds. Off by default: it shortens table1's
  // runs but adds contacts wherever the prediction is uncertain (BENCHMARKS.md).
  int restarts = 0;
  // The best paths a restart keeps (so the best is never lost); count, 1-1000, fewer than
  // population (else no restart happens). Fewer: more new paths, less of the old search.
  int restart_keep = 5;
  // A time budget of the GA's own per planning cycle; ms, 0-1e6 (0: none, the caller's
  // Deadline still applies). Bounds a cycle's time; makes runs depend on the machine.
  double budget_ms = 0.0;
  // n, how many of the best paths may be chosen as parent A; count, 1-1000, at most
  // population. Lower exploits, higher explores.
  int elite = 10;
  // MAX_ITER, selections (the paper's step 5.1) per generation; count, 1-10000. Cost
  // linear.
  int max_iter = 10;
  // k, iterations a crossed parent stays taboo; iterations, 0-10000. Higher spreads
  // crossover over more parents.
  int taboo = 3;
  // A mutation moves the middle Bezier gene by up to this on each axis; cells, 1-1001.
  // Larger jumps further, refines less.
  int mutation_radius = 4;
  // Share of the initial random paths aimed at the best end cell (the rest end at random
  // border cells); 0-1. Higher heads for the goal, lower explores the border.
  double goal_bias = 0.25;
  // Initial control points lie within this share of the half map around the chord's
  // midpoint; 0-1. Higher bends initial curves more.
  double control_spread = 0.6;
  // Whether the initial population holds the straight chord to the best end cell (the
  // degenerate 3-point curve; the paper does not say).
  bool seed_chord = true;
  // Initial paths to the best end cell bent to alternating sides of the chord, by evenly
  // spaced offsets up to control_spread; count, 0-1000. Gives the population both ways
  // round what lies on the chord.
  int side_seeds = 8;
  // A path may start after up to this many steps of waiting in place; steps, 0-20. Only
  // the space-time fitness gains by waiting. Cost: a wider search.
  int max_wait = 3;
  // Unicycle: the turn to a path's first move counts as this many times the whole steps
  // it takes at max_angular_speed, as waits; factor, 0-100 (0: paths are scored as if
  // the robot could go any way at once). Higher prefers paths along the heading.
  double turn_cost = 0.0;
  // Chance that a mutation also changes the wait by one step; 0-1.
  double wait_mutation = 0.3;
  // Driven plans: for a robot that cannot step any way at once (a unicycle, or a
  // holonomic robot with max_accel), the plan is chosen as the robot will drive it. The
  // drive_paths cheapest paths, each smoothed as a plan is, are rolled out with the
  // robot's model and limits from its present velocity and heading at each speed
  // profile (full speed, slower, stopping anywhere, backing up: GaPlanner::profiles),
  // scored in space-time on the map, and the cheapest rollout is the plan; the command
  // sent is its first control. false: the best path's cells, driven after the fact by
  // the pursuit tracker (before driven plans). No effect on a holonomic robot without
  // max_accel (its plan is its move). Cost: drive_paths x profiles rollouts a cycle.
  bool drive = true;
  // Cycles at rest, with no moving obstacle within a rollout's reach, after which the
  // cycle's plan is the tracker's (as drive=false) until the robot moves again; cycles,
  // 0-1000 (0: never). At rest among static things only, a driven plan that chose to
  // stay would choose it again every cycle: the rollouts follow the GA's cells, and in
  // a gap about the robot's width they all touch where the safety filter's exact check
  // refuses, while the tracker's command, which that filter steers, finds the way
  // through. Lower hands over sooner; waiting for a person to pass is never cut short.
  int drive_patience = 5;
  // Paths rolled out, the cheapest first; count, 1-1000. More finds a drivable path the
  // cells' cost ranks lower; cost linear.
  int drive_paths = 4;
  // The first this many of GaPlanner::profiles() are tried; count, 1-8.
  int drive_profiles = 8;
  // Escape arcs rolled out beside the paths: the robot's heading turning steadily by
  // +-45, +-90, +-22.5 or +-180 degrees over the rollout (the first n of these), at
  // full and half speed, the rest scored along the cheapest path; count, 0-8 (0: off).
  // They let the drive leave the evolved paths, to step aside from a person coming at
  // it; each costs two rollouts a cycle. BENCHMARKS.md, "Driven plans".
  int drive_arcs = 8;
  // Cycles a rollout drives before the rest of its path is scored as cells; cycles,
  // 0-256 (0: as far as the map predicts, its layers - 1 times the cycles a layer
  // spans: CostMapParams::horizon). A rollout ends early at its path's end. Longer models more of
  // the drive; cost linear.
  int rollout_steps = 0;
  // A rollout keeps clear of moving obstacles, not only out of them: each cycle within
  // `clearance` of an obstacle's predicted disc (grown as on the map) costs up to
  // clearance_cost, falling with the square of the gap to 0 at `clearance`. Per cycle (a
  // cycle of time costs about 1), 0-1e6 (0: off); robot steps, 0-100. Higher passes
  // people wider and later; cost linear in the obstacles within a rollout's reach.
  double clearance_cost = 0.0;
  double clearance = 1.0;
  // Smoothing of the returned path: shortcut the best path's cells along straight lines
  // wherever that does not raise its map cost, up to this far ahead; cells, 0-1000 (0:
  // off). 8-connected cells zigzag; the robot need not. Cost: one line per shortcut tried.
  int smooth_lookahead = 8;
  // Safety filter: check the first step exactly (swept against the visible obstacles'
  // prediction) and replace it by the nearest admissible step when it would touch one
  // (planning/safety.hpp). Off in GaParams::paper().
  bool safety_filter = true;
  // Clearance the filter demands; robot steps, 0-10. Larger keeps further off, passes
  // fewer gaps.
  double safety_margin = 0.05;
  // Sigmas of an uncertain obstacle's predicted position the safety filter adds; sigmas,
  // 0-100 (planning/safety.hpp). Larger trusts a tracker's estimate less.
  double safety_sigmas = kUncertaintySigmas;
  // The same in the velocity command's check (SafetyParams::command_sigmas); sigmas, 0-100.
  double command_sigmas = SafetyParams{}.command_sigmas;
  // Cycles the safety filter looks past the cycle for a way on (SafetyParams::escape_cycles);
  // cycles, 0-100. Longer refuses steps that lead into a trap; cost linear.
  int escape_cycles = kEscapeCycles;
  // The final approach: once the goal is within this many steps, the fewest steps to it
  // are searched exactly (planning/final_approach.hpp) and replace the GA's plan when
  // they arrive no later; steps, 0-ApproachParams::kMaxSteps (0: off). Only for a robot
  // that can step any way at once (holonomic, no acceleration limit): the search's moves
  // model no other. Longer trusts the prediction for longer; cost exponential-ish in it,
  // bounded by the search's node cap.
  int approach_steps = 6;
  // Wait repair: a plan that starts by waiting is replaced by the fewest safe steps to
  // where it is this many moves after its waits, when they get there sooner
  // (shortenWaits); moves, 0-8 (0: off). For a robot that can step any way at once, as
  // the final approach. Cost: one bounded search in a cycle that waits. Off by default,
  // as restarts (BENCHMARKS.md).
  int skip_waits = 0;
  // Warm start: seed the population with the previous cycle's best path, shifted by the
  // step taken, and mutants of it. Keeps plans consistent from cycle to cycle.
  bool warm_start = true;
  // Warm start also seeds this many of the previous cycle's next best paths; count, 0-10.
  int warm_start_paths = 2;

  // "" when every field is in its declared range, else "key: must be ... (got v)".
  std::string validate() const;

  // The paper's GA as closely as it can be read: one snapshot map with directed
  // Gaussians, no waiting, no warm start, no smoothing of the returned path.
  static GaParams paper();
};

}  // namespace gaplan

#include "gaplan/planning/params.hpp"

namespace gaplan {
// The GA's parameters (with its map's), in the order tables show them.
const ParamTable<GaParams>& gaParamTable();
// Applies named values (scenario "params", --param) to a GaParams; returns "" or
// "ORIGIN: what is wrong". Unknown keys are errors.
std::string applyGaParams(const ParamSet& set, GaParams& p, std::string_view planner = "ga");
}  // namespace gaplan
