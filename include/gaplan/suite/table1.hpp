#pragma once
// The paper's benchmark suite: a 100 x 100 bouncing world crossed from (5.5, 50)
// to (94.5, 50) among N moving discs.

#include <cstdint>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/bench.hpp"

namespace gaplan {

// The density the paper used for N obstacles: 0.01, 0.04, 0.12 for 20, 80, 200; 0.04 otherwise.
double table1Density(int obstacles);

// The paper's Table 1 (Koryakovskiy et al.): steps and collisions per row, for tables
// that print ours beside it.
struct PaperRow {
  int obstacles;
  Stat steps, collisions;
};
inline constexpr PaperRow kPaperTable1[] = {{20, {89, 95, 91.2, 1.69}, {0, 0, 0.0, 0.00}},
                                            {80, {97, 187, 120.4, 25.67}, {0, 1, 0.2, 0.42}},
                                            {200, {143, 301, 211.3, 53.49}, {1, 18, 9.1, 5.63}}};

// Run `run` of the row with `obstacles` discs, from `seed`. Deterministic in its arguments.
Scenario table1Scenario(int obstacles, std::uint64_t seed, int run);

}  // namespace gaplan

namespace gaplan {

// The scaling suite: the table1 crossing (89 steps, through the middle of the world)
// in a square world grown so that `obstacles` discs of the medium row's radius keep
// density 0.04. Only the few near the robot matter; the rest test the spatial index.
Scenario scaleScenario(int obstacles, std::uint64_t seed, int run);

}  // namespace gaplan
