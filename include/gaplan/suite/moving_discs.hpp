#pragma once
// Moving discs added to a suite's scenario, each starting in free space: clear of
// the static geometry and away from the robot's start and goal.

#include "gaplan/geometry/random.hpp"
#include "gaplan/sim/scenario.hpp"

namespace gaplan {

struct MovingDiscSpec {
  int count = 0;
  double radius = 0.2;     // world units, > 0
  double min_speed = 0.3;  // world units per s, uniform in [min_speed, max_speed)
  double max_speed = 0.8;
  // Heading: within 30 degrees of +x or -x (crossing a corridor along y), else uniform.
  bool across = false;
  // A disc's centre starts at least this far (plus its radius and the robot's) from
  // the robot's start and goal, and with a gap of `clearance` to the static geometry.
  double keep_away = 1.5;
  double clearance = 0.05;
  // Draws per disc before giving up (std::runtime_error): a world with no room left.
  int max_draws = 100000;
};

// Appends spec.count constant-velocity discs (ids after the largest there), bouncing
// off the static geometry (bounceOffStatics over the scenario's max_steps: set it first).
void addMovingDiscs(Scenario& s, const MovingDiscSpec& spec, Rng& rng);

}  // namespace gaplan
