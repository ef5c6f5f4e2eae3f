#pragma once
// A one-step safety filter for any planner: the receding horizon executes only the
// first step of a plan, so that step alone is checked exactly (swept, against the
// constant-velocity prediction of every visible obstacle) and, when it would touch
// one, replaced by the admissible step closest to it.

#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

// An uncertain estimate (sensing, tracks: ObservedObstacle::covariance) counts this many
// standard deviations of its position at the step's end larger, at most one step: the
// filter keeps the executed step clear of where the obstacle may well be, not only of
// where it is expected. Exact sensing has no covariance, so nothing changes there.
inline constexpr double kUncertaintySigmas = 2.0;

// The velocity command check's look-ahead (SafetyParams::escape_cycles).
inline constexpr int kEscapeCycles = 3;

// The most candidate headings the first-step filter tries (SafetyParams::headings is
// clamped to it).
inline constexpr int kMaxFilterHeadings = 128;

// The filter's settings. Fields in this order, so that a designated initializer
// ({.margin = ..., .headings = ...}) can name any of them.
struct SafetyParams {
  // Extra clearance demanded of every checked move, robot steps (max_speed x
  // time_step), >= 0. Larger keeps the robot farther off and replaces more plans.
  double margin = 0.05;
  // Candidate headings tried when the planned step is unsafe, and the directions of a
  // step's ways on, 4 to kMaxFilterHeadings. More finds narrower ways out; the
  // filter's run time is linear in it when it replaces a step.
  int headings = 24;
  // Standard deviations of an uncertain obstacle's predicted position added to its
  // radius in the first step's check, >= 0 (at most a step is added). Larger keeps the
  // step clear of where the obstacle may well be, not only where it is expected.
  double uncertainty_sigmas = kUncertaintySigmas;
  // The same in the velocity command's check (shieldCommand), >= 0 (BENCHMARKS.md,
  // "Where the defaults come from").
  double command_sigmas = 2.0;
  // Cycles after the command's own that its check looks ahead, >= 0 (less reads as 0,
  // at most 1000 are looked at): the command is safe when braking and then standing,
  // or speeding up straight on, to the left or to the right, keeps every gap over that
  // horizon (0: the cycle and the stop only). The first step of a holonomic robot is
  // looked past as far: standing, going on, or a step a cycle in one of `headings`
  // directions must keep clear. Longer refuses more pockets that close; run time
  // linear in it.
  int escape_cycles = kEscapeCycles;
};

// True when the straight move robot -> to over one time step keeps every visible
// obstacle (moving at its observed velocity, grown by `sigmas` of its uncertainty)
// farther than radii + margin.
bool stepIsSafe(const PlanningProblem& pr, Vec2 to, double margin,
                double sigmas = kUncertaintySigmas);

// The same check for a later move: from -> to over the cycle that starts t0 seconds
// after the planning time, against the obstacles predicted to then (their uncertainty
// grown with the time over the cycle). stepIsSafe(pr, to, ...) is moveIsSafe(pr, pr.robot, to, 0,
// ...).
bool moveIsSafe(const PlanningProblem& pr, Vec2 from, Vec2 to, double t0, double margin,
                double sigmas = kUncertaintySigmas);

// Checks path[1]; when unsafe, replaces the plan by {robot, best admissible step}
// (waiting, shorter or turned steps, nearest to the planned point; when nothing is
// admissible, the one that keeps the largest clearance). A holonomic robot's step is
// admissible when, besides keeping clear over its cycle, it leaves a way on that keeps
// clear for escape_cycles more (standing at its end, going on in its direction, or a
// step a cycle along one of `headings` directions): a step into a pocket that closes
// is refused. When no clear step has a way on, the clear one nearest the plan is
// taken (the planned step itself when it is clear). A robot that cannot step any way
// at once is left to shieldCommand. Returns true when it changed the plan. Allocates
// nothing when the path already has capacity for two points.
// Past `until` (the caller's deadline) the way on is no longer looked for: the steps'
// own checks, and the choice among them, still run.
bool shieldFirstStep(const PlanningProblem& pr, const SafetyParams& params, std::vector<Vec2>& path,
                     const Deadline& until = Deadline::none());

// The same for a velocity command (a unicycle's, or a holonomic robot's with an
// acceleration limit): the command is safe when after its cycle one way of going on
// for escape_cycles more (brake at the limits and stand; speed up straight on,
// turning fully left or fully right; each a command held a cycle, clamped to the
// limits as the simulator clamps it) keeps every visible
// obstacle farther than radii (grown by command_sigmas of their uncertainty) + margin
// steps: a robot that cannot sidestep must not wait where a disc will cross. The
// ways that keep moving then brake to rest, kept clear of the boundary (for a robot
// with a radius) and the static geometry, not of the discs: a way on must be able to
// stop before a wall, whose place is known. And a robot already within the margin of
// static geometry is judged by where it goes (as shieldFirstStep judges it); one already
// in contact with it, by not going deeper (rolloutEscape). An unsafe command is
// replaced by the safe one of a grid of reachable commands (5 speeds x 9 turn rates; holonomic: 5
// speeds x 16 headings) nearest to it; when none is safe, the one whose best way on touches last
// (then: with the largest clearance).
// Allocates nothing. Past `until` (the caller's deadline) a command is judged over its
// cycle and the stop only (as with escape_cycles 0); every candidate is still tried.
// One rollout of the check is rolloutEscape (escape_rollout.hpp).
VelocityCommand shieldCommand(const PlanningProblem& pr, const SafetyParams& params,
                              const VelocityCommand& wanted,
                              const Deadline& until = Deadline::none());

}  // namespace gaplan
