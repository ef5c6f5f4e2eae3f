#pragma once
// One rollout of the velocity command check (shieldCommand): the command held for its
// cycle, then one way of going on for a few cycles more, judged in chords against the
// visible obstacles, the world's boundary and the static geometry. shieldCommand takes a
// command as safe when one of its four rollouts stays clear; a test calls one here to
// check its answer by hand.

#include <limits>

#include "gaplan/world/observation.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {

// How a rollout goes on after the command's cycle: a robot that cannot stop or turn at
// once is only safe in a command from which some way of going on stays clear (a robot
// that stops where a disc is coming is not safe, a robot that could still turn away is).
enum class Escape {
  kStop,      // brake at the limits (speed and turn to 0), then stay at rest
  kStraight,  // speed up to max_speed (unicycle: turning to w = 0; holonomic: straight on)
  kLeft,      // unicycle: full speed, full turn rate to the left; holonomic: 90 deg left
  kRight,     // the same to the right
};

struct RolloutParams {
  // Cycles after the command's own that the rollout looks at (>= 0). kStop brakes for
  // as long as it takes to rest (at most 64 cycles more) and then stands out the rest.
  int cycles = 0;
  // Standard deviations of an uncertain obstacle's predicted position added to its
  // radius (>= 0; at most a step is added). 0: the obstacles as observed.
  double sigmas = 0.0;
  // The gap a piece must keep more than, in world units (>= 0): the safety margin.
  double need = 0.0;
};

// What a rollout saw, up to and including its first piece within `need`.
struct EscapeRollout {
  // Seconds after the planning time at which that piece ends (infinity: none touched).
  double touch = std::numeric_limits<double>::infinity();
  // The smallest gap (world units, radii and the arc's bow off the chord taken off) of
  // the pieces looked at; negative: overlap. For a robot that starts in contact with the
  // fixed geometry, that geometry's gaps count with the relief that makes its present
  // gap just over `need` (rolloutEscape).
  double clearance = std::numeric_limits<double>::infinity();
};

// The command `c` (already within the limits) held a cycle, then `escape` for
// params.cycles more, each cycle's command clamped to the limits from the last one as
// the simulator clamps and holds it, in four chords a cycle (a unicycle's chord counts
// its arc's distance from it: chordError). Judged against the discs over the horizon;
// the ways that keep moving then brake to rest against the boundary and the static
// geometry only (a way on must stop short of a wall; not at rest after 64 cycles of
// braking counts as touching). The first chord is judged by its second half when the
// robot already starts within `need` (of a disc or the static geometry): a way out of
// contact must count as one. A robot that starts in contact with the fixed geometry (the
// boundary, the static map or points) is held there to the gap it has instead of `need`:
// staying, sliding along it and backing away are clear, going deeper touches (a way out
// at the acceleration limit takes more than a quarter cycle). Stops at the first chord
// within `need`. Allocates nothing.
EscapeRollout rolloutEscape(const PlanningProblem& pr, const VelocityCommand& c, Escape escape,
                            const RolloutParams& params);

}  // namespace gaplan
