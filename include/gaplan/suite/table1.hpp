#pragma once
// The paper's benchmark suite: a 100 x 100 bouncing world crossed from (5.5, 50)
// to (94.5, 50) among N moving discs.

#include <cstdint>

#include "gaplan/sim/scenario.hpp"

namespace gaplan {

// The density the paper used for N obstacles: 0.01, 0.04, 0.12 for 20, 80, 200; 0.04 otherwise.
double table1Density(int obstacles);

// Run `run` of the row with `obstacles` discs, from `seed`. Deterministic in its arguments.
Scenario table1Scenario(int obstacles, std::uint64_t seed, int run);

}  // namespace gaplan

namespace gaplan {

// The scaling suite: the table1 crossing (89 steps, through the middle of the world)
// in a square world grown so that `obstacles` discs of the medium row's radius keep
// density 0.04. Only the few near the robot matter; the rest test the spatial index.
Scenario scaleScenario(int obstacles, std::uint64_t seed, int run);

}  // namespace gaplan
