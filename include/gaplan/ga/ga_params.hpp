#pragma once
// Parameters of the paper's GA. Defaults were chosen by measurement on the
// table1 suite (see BENCHMARKS.md); each line says what it costs. Ranges, units
// and the keys of scenario files and --param are declared once, in gaParamTable().

#include <string>

#include "gaplan/costmap/costmap_params.hpp"
#include "gaplan/planning/safety.hpp"

namespace gaplan {

struct GaParams {
  // The local map (S, resolution, the three terms, the border penalty). No inflation:
  // the safety filter checks the executed step exactly and looks for a way on after it,
  // so the map need not keep paths a tenth of a cell further off; with it (0.1) table1's
  // high density took 92.05 / 91.97 avg steps against 91.33 / 91.51 (seeds 1 and 2026,
  // 300 runs each), with 0 contacts either way. On the crowds: noisy sensing 116 contact
  // episodes over three seeds against 134; exact sensing 12 against 8, and 57 against 53
  // as a unicycle, within the crowds' noise (BENCHMARKS.md, "The way on").
  CostMapParams map = [] {
    CostMapParams m;
    m.inflation = 0.0;
    return m;
  }();
  // N, paths in the population. Cost O(N) per generation. 20: on table1's tuning seeds
  // (1, 7; 200 obstacles) 20 paths planned as well as 40 (92.0 / 91.9 against 92.9 /
  // 92.3 avg steps) in 0.8x the time, now that crossover makes new paths and the side
  // seeds give the population both ways around the chord (BENCHMARKS.md).
  int population = 20;
  // t, generations per planning cycle, at most. Cost linear. 0 turns evolution off
  // (the initial population's best is returned).
  int generations = 25;
  // Anytime: stop once the best path has not improved for this many generations in a
  // row (0: never stop early). Deterministic, unlike a time budget.
  int stall_generations = 3;
  // Restarts: when the best path has stalled and costs more than the last cycle's best
  // did (by the GA's own measure the step taken gained nothing: the world took away what
  // the last plan promised), all but the restart_keep best paths are replaced by new
  // random 3-point curves and evolution goes on, at most this many times a cycle, within
  // `generations` (so only with stall_generations > 0). A stalled population of 20 has
  // lost the paths it would need: on one table1 cycle 8 seeds of the GA found best costs
  // from 72.7 to 94.5 where 71.9 exists (scripts/one_cycle.py). Open worlds only, and only
  // where trust_uncertain allows: among static geometry 2 of 120 clutter runs livelocked
  // (seed 2026). 1, without the wait repair: table1's high density 91.15 avg steps
  // against 91.38 without on the 6 seeds it was chosen on (60 runs each), 91.31 against
  // 91.56 on 8 it was not (30 runs each), 0 contacts; 2 gave 91.08 on the first 6, but a
  // p99 cycle of 0.24 to 0.29 ms (BENCHMARKS.md, "Restarts and the wait repair"). 0: off.
  int restarts = 1;
  // The best paths a restart keeps (so the best is never lost); fewer than population,
  // else there is no restart. 3 planned as well (91.06 against 91.15 on the tuning seeds
  // without the wait repair, 90.95 against 90.94 with it), 10 worse (91.23).
  int restart_keep = 5;
  // Anytime: a time budget of its own per planning cycle, ms (0: none; the caller's
  // Deadline still applies). A budget makes runs depend on the machine's speed.
  double budget_ms = 0.0;
  // n, how many of the best paths may be chosen as A.
  int elite = 10;
  // MAX_ITER, selections (step 5.1) per generation. Cost linear.
  int max_iter = 10;
  // k, iterations a crossed parent stays taboo.
  int taboo = 3;
  // Mutation moves the middle gene by up to this many cells on each axis.
  int mutation_radius = 4;
  // Share of the initial paths aimed at the best end cell (the rest end at random
  // border cells).
  double goal_bias = 0.25;
  // Initial control points lie within this share of the half map around the chord's
  // midpoint.
  double control_spread = 0.6;
  // Whether the initial population holds the straight chord to the best end cell (the
  // degenerate 3-point curve). The paper does not say; ga-paper measures both.
  bool seed_chord = true;
  // Diversity: this many initial paths to the best end cell bend to alternating sides
  // of the chord, by evenly spaced offsets up to control_spread of the half map, so
  // the population holds both ways around what lies on the chord.
  int side_seeds = 8;
  // Waiting: a path may start after up to this many steps of waiting in place.
  // Only useful with the space-time fitness (a snapshot map gains nothing by waiting).
  int max_wait = 3;
  // A unicycle's turn to a path's first move counts as this many times the whole steps
  // it takes at max_angular_speed, as waits in the space-time fitness (0: paths are
  // scored as if the robot could go any way at once). Off by measurement: at 1 the GA as
  // a unicycle arrives sooner on the crowds (31.47 against 32.67 steps, 149 against 145
  // of 150 windows) but touches more pedestrians (61 contact episodes against 53; noisy
  // sensing 106 and 103 against 88 and 91 on seeds 1 and 4242; BENCHMARKS.md, "Safety
  // in time").
  double turn_cost = 0.0;
  // Chance that a mutation also changes the wait by one step.
  double wait_mutation = 0.3;
  // Smoothing of the returned path: shortcut the best path's cells along straight
  // lines wherever that does not raise its map cost (8-connected cells zigzag; the
  // robot need not). Up to this many cells ahead; 0 turns it off.
  int smooth_lookahead = 8;
  // Safety filter: check the first step exactly (swept against the visible obstacles'
  // constant-velocity prediction) and replace it by the nearest admissible step when it
  // would touch one (include/gaplan/planning/safety.hpp). Off in GaParams::paper().
  bool safety_filter = true;
  // Clearance the filter demands, in robot steps.
  double safety_margin = 0.05;
  // Sigmas of an uncertain obstacle's position the safety filter adds (planning/safety.hpp).
  double safety_sigmas = kUncertaintySigmas;
  // The same in the velocity command's check (SafetyParams::command_sigmas).
  double command_sigmas = SafetyParams{}.command_sigmas;
  // Cycles the safety filter looks past the cycle for a way on, after the velocity command
  // or a holonomic first step (SafetyParams::escape_cycles).
  int escape_cycles = kEscapeCycles;
  // The final approach: once the goal is within this many steps, the fewest steps to
  // it are searched exactly (planning/final_approach.hpp: waits, full steps in 16
  // headings, the move straight at the goal, points of the arrival disc; each move
  // checked as the safety filter checks the first) and replace the GA's plan when they
  // arrive no later. 0: off. Holonomic robots without an acceleration limit only.
  // 6: on table1's 200 obstacles (seeds 1, 2026, 4242) 91.63 / 91.30 / 91.03 avg steps
  // against 92.03 / 92.30 / 91.37 off, and the crowds no worse (27 contact episodes
  // against 28; noisy 52 against 56). Longer approaches gain a little more on table1
  // but trust a pedestrian's constant velocity for longer: 8 gave 34 episodes on the
  // crowds (BENCHMARKS.md, "Search matters").
  int approach_steps = 6;
  // Wait repair: a plan that starts by waiting is replaced by the fewest safe steps to
  // where it is this many moves after its waits, when they get there sooner
  // (shortenWaits; holonomic robots without an acceleration limit, no static map, and
  // only where trust_uncertain allows). 0: off. 1: table1's high density 90.94 / 91.05
  // avg steps against 91.15 / 91.31 with restarts alone (their tuning and fresh seeds;
  // BENCHMARKS.md, "Restarts and the wait repair"); 2 and 3 gave 91.02 and 91.06 on the
  // first.
  int skip_waits = 1;
  // Whether the two searches that lean on the constant-velocity prediction (restarts and
  // the wait repair) also run with an uncertain obstacle in view: a tracker's or a noisy
  // sensor's estimate, a nonzero covariance (pedestrian tracks always have one). Off by
  // measurement: the paths they find thread gaps that an uncertain prediction does not
  // keep open. With it, noisy table1 gains 1 to 1.7 avg steps but touches (1 contact
  // episode in 30 runs on seed 4242: 0.033 a run), the unicycle on exact crowds has 67
  // contact episodes against 56, and the crowds otherwise come out about even (noisy,
  // seeds 1, 4242, 777: 362 contact-free arrivals of 450 against 365, 115 episodes against
  // 116; BENCHMARKS.md, "Restarts and the wait repair").
  bool trust_uncertain = false;
  // Warm start: seed the population with the previous cycle's best path, shifted by
  // the step taken, and mutants of it.
  bool warm_start = true;
  // Warm start also seeds this many of the previous cycle's next best paths.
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
