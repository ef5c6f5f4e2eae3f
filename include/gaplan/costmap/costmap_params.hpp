#pragma once
// Parameters of the local cost map (the paper's equation 1). Their ranges are
// declared once, in the GA's parameter table (gaParamTable(), ga_params.cpp),
// where they are set and validated. Distances are in
// map cells; a cell is one robot step (max_speed x time_step) unless `resolution`
// says otherwise, so the same numbers fit a 1 m/s point robot and a 1.5 m/s
// robot among pedestrians.

#include "gaplan/world/observation.hpp"

namespace gaplan {

// The default reroute patience, cycles (every planner that follows the static field;
// BENCHMARKS.md, "Where the defaults come from").
inline constexpr int kReroutePatience = 10;

enum class Fitness {
  kPaper,      // one snapshot map: every path cell scored against obstacles as they are now
  kSpaceTime,  // the k-th cell of a path is scored against where obstacles will be k steps ahead
};

struct CostMapParams {
  // S, cells per side (odd), 0-1001. 0: just enough to cover the sensor range. Larger
  // sees farther; map build and scoring cost O(S^2).
  int size = 0;
  // World units per cell, >= 0. 0: one robot step. Smaller is finer and slower.
  double resolution = 0.0;
  // Which fitness the map serves (see Fitness).
  Fitness fitness = Fitness::kSpaceTime;
  // Obstacles(p), no unit, >= 0: added to every cell whose centre is inside an obstacle
  // disc grown by the robot radius and `inflation` cells. The paper's "prohibitive"
  // cost: it must dwarf a path's travel cost, or paths cut through obstacles.
  double obstacle_cost = 1000.0;
  // Extra clearance, cells, >= 0: covers the robot cutting corners between cell
  // centres. Larger keeps paths farther off and closes narrow gaps.
  double inflation = 0.1;
  // ObstacleClear(p), the directed Gaussian: peak height at the disc's edge, >= 0.
  // 0 (off) by default: with the space-time fitness the prediction already keeps paths
  // off where obstacles go. The paper's snapshot fitness needs it (GaParams::paper()).
  // Higher keeps paths wider of obstacles, at the cost of steps.
  double gauss_height = 0.0;
  // its width across the obstacle's motion and behind it, cells, >= 0,
  double gauss_sigma = 1.0;
  // and its stretch ahead, steps, >= 0: sigma_ahead = gauss_sigma + gauss_lookahead x
  // (obstacle speed in cells per step).
  double gauss_lookahead = 2.0;
  // Path(p): cost of one cell of travel, >= 0 (times the step length, so a diagonal
  // costs sqrt 2). Higher favours shorter paths over wider berths.
  double step_cost = 1.0;
  // Path(p): weight of each cell's distance to the goal (the per-cell reading), >= 0.
  double path_weight = 0.0;
  // Border penalty: weight of the end cell's distance to the goal, in cells, >= 0 (the
  // end-cell reading). With step_cost 1 and this 1, a path's cost estimates its
  // total steps to the goal.
  double border_weight = 1.0;
  // Space-time fitness: predicted discs grow by this many cells per step of lookahead,
  // >= 0 (the prediction's uncertainty),
  double prediction_growth = 0.02;
  // or, where the obstacle's estimate is uncertain (sensing, pedestrian tracks), by this
  // many standard deviations of its predicted position, >= 0 (ObservedObstacle::
  // covariance, predictedSigma) when that is more. 0: the fixed rate alone. Exact
  // sensing has no covariance, so there only the fixed rate counts.
  double uncertainty_sigmas = 2.0;
  // and by at most this many cells, >= 0 (a newborn track's velocity is uncertain by the
  // robot's speed, and a disc grown by all of it seconds ahead would close the map).
  double uncertainty_cap = 1.0;
  // An obstacle whose velocity is not known (its sigma over twice its estimate: a track
  // just born, whose velocity starts at rest uncertain by
  // TrackerParams::birth_speed_sigma, or one coasting on lost detections) may walk
  // anywhere within its reachable disc: for the first `reach_time` seconds of prediction
  // its disc grows, past the cap, by the distance one sigma of its velocity covers, and
  // keeps that growth after. Seconds, 0-60; 0: off. A track whose velocity is known
  // better is left to the sigmas and the cap (a reachable disc for every track whose
  // sigma is beyond its speed cost contacts with the laser's tracks in the rooms).
  // Longer keeps clear of a newborn track for longer, at the price of a map closed
  // around it. 0.35 s: as a noisy unicycle at 0.05 s a cycle it cut the contacts in
  // clutter-dynamic by about a quarter and the rooms' a little on the tune seeds; the
  // laser's and the crowds' (0.4 s a cycle) changed little or not at all
  // (docs/tuning-log.md, "Escape arcs"; BENCHMARKS.md, "Driven plans").
  double reach_time = 0.35;
  // and the map holds this many time layers, 0-256 (cells beyond use the last). 0:
  // S / 2 + 2. Fewer layers are faster and plan around less of the (unsure) prediction.
  int layers = 10;
  // Space-time: the least time the layers span, seconds, >= 0. With a cycle so short
  // that layers - 1 cycles would see less far (0.45 s at 0.05 s a cycle: a person 3 m
  // off reaches the robot unseen by the map), each layer spans several cycles, so the
  // last predicted layer is `horizon` ahead; the discs are then placed at the layers'
  // times (a path cell's time rounds to the nearest layer's). 0: a layer a cycle.
  double horizon = 3.0;
  // Space-time: whether a predicted disc bounces off the static geometry once (a mirror
  // reflection about the normal where its disc first touches it, bouncePath) instead of
  // passing through it, in the map's layers and the driven plans' rollouts. Moving
  // things do not walk through walls, and among clutter a disc's straight-line
  // prediction is wrong most near the robot: on the tune seeds of clutter-dynamic 33 of
  // 40 spells in contact began within a second of the disc's bounce
  // (scripts/contact_bounces.py). Without static geometry (the
  // crowds, table1) nothing changes. The safety filter's checks, a few cycles long,
  // keep the straight line. Numbers: BENCHMARKS.md, "Driven plans".
  bool bounce_prediction = true;
  // Space-time: whether path cells past the last layer see the obstacles predicted
  // there. false: only walls and Path(p), since a constant-velocity prediction that
  // far ahead misleads more than it helps.
  bool beyond_horizon = false;
  // Static geometry (a static map): cells whose centre is closer to it than the robot
  // radius plus `inflation` cells cost obstacle_cost (lethal); beyond, an inflation
  // cost falls from `static_cost` (>= 0) to 0 over `static_inflation` cells (0-100; a
  // costmap's inflation layer), so paths keep off walls where there is room.
  double static_cost = 1.0;
  double static_inflation = 2.0;
  // A tight cell: its centre is too close to static geometry, but a point of it may not
  // be (a gap narrower than a cell). Its cost per cell, >= 0: lower lets paths squeeze
  // through such gaps sooner.
  double tight_cost = 30.0;
  // Cycles without progress down the static field before it reroutes around the discs
  // the robot sees (StaticField::follow: a disc shutting a corridor), 0-1000000; 0:
  // never. Shorter gives up on a blocked corridor sooner.
  int reroute_patience = kReroutePatience;
};

// How far, in cells, a predicted disc grows `ahead` seconds on: `fixed` (the fixed rate's
// growth by then, prediction_growth x the steps ahead), or the estimate's sigmas up to
// the cap, or its reachable disc within reach_time, whichever is most. The map's layers
// and the drive's rollouts both use it, so a rollout sees the discs the GA's paths were
// scored against.
double discGrowth(const CostMapParams& params, const AxisCovariance& c, double speed, double ahead,
                  double fixed, double resolution);

}  // namespace gaplan
