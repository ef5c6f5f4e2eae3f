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

// The rows: moving discs (radius 0.25 m, 0.3 to 0.8 m/s, starting in free space).
inline constexpr int kRoomsDiscs[] = {4, 12};

// Run `run` with `discs` moving discs on `map` (the rooms map as loaded; the
// scenario's static_map is `map_file`, for writing it). The start is at the hall's
// west end (1.2, 5.5 to 6.5); the goal is the centre of room run % 6. The robot
// is the clutter suites' (0.2 m, 2 m/s, 0.05 s, sensor 3 m). Deterministic.
Scenario roomsScenario(std::shared_ptr<const StaticMap> map, const std::string& map_file, int discs,
                       std::uint64_t seed, int run);

SuiteDef roomsSuite(std::shared_ptr<const StaticMap> map, const std::string& map_file,
                    std::uint64_t seed);

}  // namespace gaplan
