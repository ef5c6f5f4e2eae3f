#pragma once
// The `rooms` suite: the floor plan data/maps/rooms.yaml (scripts/draw_rooms_map.py:
// a hall with a U-shaped dead end facing the start, a door, a corridor, six rooms)
// crossed from the hall into a room, among moving discs.

#include <cstdint>
#include <memory>
#include <string>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/harness.hpp"

namespace gaplan {

// The rows: moving discs (radius 0.25 m, 0.3 to 0.8 m/s, starting in free space), then
// the row "corridor": kRoomsWalkers people walking the corridor towards the robot.
inline constexpr int kRoomsDiscs[] = {4, 12};
inline constexpr int kRoomsWalkers = 5;

// Run `run` with `discs` moving discs on `map` (the rooms map as loaded; the
// scenario's static_map is `map_file`, for writing it). The start is at the hall's
// west end (1.2, 5.5 to 6.5); the goal is the centre of room run % 6. The robot
// is the clutter suites' (0.2 m, 2 m/s, 0.05 s, sensor 3 m). Deterministic.
Scenario roomsScenario(std::shared_ptr<const StaticMap> map, const std::string& map_file, int discs,
                       std::uint64_t seed, int run);

// Run `run` of the row "corridor": no discs; kRoomsWalkers people (radius 0.3 m, 1.0 to
// 1.4 m/s) walk the corridor (y 5 to 7) west, from its east end (x = 19.6) to its west
// end (x = 8.3), where their tracks end (they leave by the door); on lanes y = 5.4, 6.0
// and 6.6 at random, setting off 0 to 3 s apart from t = 0 to 1.5 s, so that they meet
// the robot in the corridor on its way to its room (the start and goal as above).
// Pedestrian tracks: every sensor estimates their velocity (the tracker), as in the
// crowds. Deterministic.
Scenario roomsCorridorScenario(std::shared_ptr<const StaticMap> map, const std::string& map_file,
                               std::uint64_t seed, int run);

SuiteDef roomsSuite(std::shared_ptr<const StaticMap> map, const std::string& map_file,
                    std::uint64_t seed);

}  // namespace gaplan
