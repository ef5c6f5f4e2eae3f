#pragma once
// Scenario files (format "gaplan-scenario/1"): strict reading and exact writing.
// Every bad input becomes one message "FILE: /json/pointer: what is wrong".

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "gaplan/planning/problem_check.hpp"
#include "gaplan/sim/scenario.hpp"

namespace gaplan {

// Limits enforced before memory is taken (documented in docs/scenario-format.md).
struct ScenarioLimits {
  static constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;  // 1 GiB
  static constexpr std::size_t kMaxObstacles =
      ProblemLimits::kMaxObstacles;  // the limits a planner checks too
  // Over all tracks: 24 bytes each once read (240 MB), at most 600 MB while one
  // track's vector doubles; a 1 GiB file of them peaks at 1.7 GB (docs/bad-inputs.md).
  static constexpr std::size_t kMaxTrackPoints = 10'000'000;
  // One key, string or number, and one run of white space, brackets and commas: 1 MiB.
  static constexpr std::size_t kMaxTokenBytes = std::size_t{1} << 20;
  static constexpr std::size_t kMaxParams = 256;  // keys of planner/params
  // Obstacle ids: [-kMaxId - 1, kMaxId] (2^62), room to number the rest after the largest.
  static constexpr std::int64_t kMaxId = std::numeric_limits<std::int64_t>::max() / 2;
  static constexpr int kMaxSteps = Scenario::kMaxSteps;
  static constexpr int kMaxDepth = 64;  // JSON nesting
  // JSON values in a file (every number, string, array, object): the largest files
  // the other limits admit have about 60 M (5 M obstacles with tracks and ids, 10 M
  // track points); parsing 10^8 takes about 10 s.
  static constexpr std::size_t kMaxValues = 100'000'000;
  static constexpr double kMaxCoordinate = ProblemLimits::kMaxCoordinate;
  static constexpr double kMaxSpeed = ProblemLimits::kMaxSpeed;
  static constexpr double kMaxMapHalfCells =
      ProblemLimits::kMaxMapHalfCells;  // sensor_range / step
  // static_polygons: each is checked for self-intersection pair by pair (n^2 / 2
  // edge pairs), so a polygon has at most 1,000 vertices (0.5 M pairs) and all of
  // them at most 100,000 (at most 5 x 10^7 pairs, about 0.2 s); they take 10 MB.
  static constexpr std::size_t kMaxPolygons = 10'000;
  static constexpr std::size_t kMaxPolygonVertices = 1'000;
  static constexpr std::size_t kMaxStaticVertices = 100'000;
};

struct LoadedScenario {
  std::optional<Scenario> scenario;
  std::string error;  // "" when loaded; else "NAME: /pointer: message"
};

// Parses scenario JSON text; `name` is the file name used in messages, and its
// folder is where a relative "static_map" is looked for (map_io.hpp reads it).
LoadedScenario parseScenario(std::string_view text, std::string_view name);
// Reads and parses a file (a regular file no larger than kMaxFileBytes).
LoadedScenario loadScenario(const std::string& path);

// The scenario as JSON text that parseScenario reads back to the same values, bit for bit
// (read from the same folder: "static_map" is written as s.static_map names it). A
// static grid needs its file: one without s.static_map (a generated one; write it
// with occupancyPgm and rosMapYaml first) throws std::invalid_argument.
std::string scenarioToJson(const Scenario& s, int indent = 2);

// Checks a scenario built in code against the same rules as a file ("" when valid,
// else "/pointer: message"): also the static geometry (simple polygons, a map not far
// larger than the world, start and goal clear of it by the robot's radius).
std::string validateScenario(const Scenario& s);

}  // namespace gaplan
