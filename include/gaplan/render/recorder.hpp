#pragma once
// What pictures and the replay page need from a run, collected step by step
// through RunOptions::on_step (the simulator itself keeps nothing).

#include <cstdint>
#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

// Layer 0 (now) of a local cost map, copied out of the planner.
struct MapSnapshot {
  int step = -1;            // the step whose plan used this map
  int size = 0;             // S, cells per side
  double resolution = 1.0;  // world units per cell
  Vec2 origin;              // world position of the centre of cell (0, 0)
  std::vector<float> cost;  // S x S, row-major: cost[y * S + x]

  bool empty() const { return size == 0; }
};

// Copies layer 0 of `map`.
MapSnapshot snapshotOf(const LocalMap& map, int step);

struct RecordedStep {
  int step = 0;
  double time = 0.0;
  Vec2 robot;                 // at the start of the step
  Vec2 next;                  // at its end
  double heading = 0.0;       // rad, at the start of the step
  double next_heading = 0.0;  // at its end
  VelocityCommand command;    // what the robot drove over the step
  bool contact = false;
  double cost = 0.0;                  // the plan's own score
  std::vector<Vec2> plan;             // the planned path (empty unless RecorderOptions::plans)
  std::vector<std::int64_t> visible;  // ids of the obstacles in sensor range
  // What the planner was told of them (the tracker's estimates, late detections predicted
  // on), kept only when one of them was uncertain (ObservedObstacle::exact() false: noisy
  // sensing, pedestrian tracks). Empty when all were exact: they were the truth.
  std::vector<ObservedObstacle> believed;
};

struct Recording {
  std::vector<RecordedStep> steps;
  std::vector<MapSnapshot> maps;  // ascending by step
};

struct RecorderOptions {
  bool plans = true;  // keep every step's planned path
  int map_step = -1;  // keep the cost map of this step (< 0: none)
  // Keep cost maps for the replay page, every k-th step with k chosen from the
  // first map's size so that all kept maps hold about this many cells (0: none).
  long long map_budget = 0;
  int expected_steps = 1000;  // the scenario's max_steps, to choose k
};

// Use as RunOptions::on_step: `RunOptions o; o.on_step = std::ref(recorder);`.
class Recorder {
 public:
  explicit Recorder(const Planner& planner, RecorderOptions options = {})
      : planner_(&planner), options_(options) {}

  void operator()(const StepRecord& rec);
  const Recording& recording() const { return rec_; }

 private:
  const Planner* planner_;
  RecorderOptions options_;
  Recording rec_;
  int map_every_ = 0;  // chosen at the first step when map_budget > 0
};

}  // namespace gaplan
