#pragma once
// The receding-horizon loop: observe, plan, move one step, let obstacles move,
// count contacts over the whole step (world/contact.hpp).

#include <functional>
#include <span>
#include <vector>

#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/world/laser_perception.hpp"
#include "gaplan/world/tracker.hpp"

namespace gaplan {

struct RunResult {
  bool reached = false;
  int steps = 0;              // cycles taken (max_steps when the goal was not reached)
  double path_length = 0.0;   // world units driven
  int collisions = 0;         // contact episodes, per obstacle and per static structure: the sum of
  int collisions_moving = 0;  //   those with moving (or static-disc) obstacles
  int collisions_static = 0;  //   and those with static geometry and the world's boundary
  int collision_steps = 0;    // steps with any contact
  // Smallest gap between the robot's and an obstacle's disc over the run, over the
  // obstacles in sensor range (< 0: overlap; infinite when none was ever in range).
  double min_clearance = 0;
  bool any_obstacle_seen = false;
  std::vector<double> plan_ms;  // wall-clock time of each planning cycle
  double prepare_ms = 0.0;  // wall-clock time of the planner's prepare(), before the first cycle
  std::vector<GenerationStats> convergence;  // per generation, averaged over the cycles
  Vec2 final_position;
};

// What the simulator reports after each step (for traces and pictures).
struct StepRecord {
  int step = 0;
  double time = 0.0;  // when the plan was made
  Vec2 robot;         // where the robot was then
  Vec2 next;          // where it was at the end of the step
  RobotModel model = RobotModel::kHolonomic;
  double heading = 0.0;       // rad, at the step's start
  double next_heading = 0.0;  // at its end
  VelocityCommand
      command;  // what the robot drove over the step (the plan's, clamped to its limits)
  const Plan* plan = nullptr;
  std::span<const ObservedObstacle> visible;
  const LaserScan* scan = nullptr;  // the cycle's scan, with laser sensing (else null)
  bool contact = false;
};

struct RunOptions {
  // Called after every step (traces, pictures: render/recorder.hpp). Optional.
  std::function<void(const StepRecord&)> on_step;
  // Each planning cycle's deadline, ms after it starts; 0: none. A deadline makes
  // the run depend on the machine's speed, so the same seed no longer repeats it
  // exactly; benchmarks and tests leave it at 0.
  double plan_budget_ms = 0.0;
};

// Drives `scenario` with `planner` (reset with the scenario's seed, then prepared with
// the first cycle's problem: its static map's field is built before the first cycle,
// and timed apart from the cycles).
RunResult simulate(const Scenario& scenario, Planner& planner, const RunOptions& options = {});

// The tracker the simulator runs for a scenario's estimated obstacles (world/tracker.hpp):
// the detection noise (its sensing's position_noise, at least 0.02 of a step: exact
// detections too are trusted only so far), an acceleration sigma of 0.05 steps per time
// step squared (0.19 m/s^2 in the crowds), a birth velocity sigma of the robot's speed,
// coasting 3 cycles. Chosen on the ETH/UCY tracks with gaplan tracker-error
// (BENCHMARKS.md, "Sensing (issue 11)").
TrackerParams trackerParamsOf(const Scenario& s);
// The same for a robot of that speed and cycle whose detections have that noise, without
// a scenario (a ROS node's).
TrackerParams trackerParamsFor(double max_speed, double time_step, double position_noise);

// What the simulator's laser perception (world/laser_perception.hpp) is given for a
// scenario with laser sensing, from the laser's max_range R and range noise sigma and the
// robot (set by reasoning, not tuned): clusters break at gaps over max(3 sigma, 0.02 R)
// (plus 3 beams' spacing at the range), returns within max(3 sigma, 0.01 R) of the map are
// the map's, discs have radii in [0.01 R, 0.25 R]; the filter is trackerParamsOf's with a
// centre error of at least 0.01 R, the gate's radius at least half a step; 3 hits confirm
// a track; a track slower than 0.1 of the robot's speed is static; static points are
// kept 0.01 R apart.
LaserPerceptionParams laserPerceptionParamsOf(const Scenario& s);
// The same from the laser, the robot's speed and its cycle, without a scenario (gaplan_node
// reads a scan's max_range from each message).
LaserPerceptionParams laserPerceptionParamsFor(const LaserSpec& laser, double max_speed,
                                               double time_step, double position_noise = 0.0);

// The shape the planners' estimates read (planning/budget.hpp).
ProblemShape shapeOf(const Scenario& s);

// What a run records for its outputs, beside what the simulator keeps.
struct RunRecording {
  bool trace = false;  // a trace file: one line per step, written as the run goes
  bool plans =
      false;  // every step's plan kept in memory, then a page written (render/recorder.hpp)
};

// A run's needs, upper bounds computed before it starts.
struct RunNeed {
  int steps = 0;
  double memory = 0.0;  // bytes: the scenario, the simulator, the planner and the recording
  double trace_bytes =
      0.0;           // the trace's size, not counting visible obstacles (checked as it is written)
  Need planner;      // the planner's own part
  std::string what;  // the largest part, for messages
};
// Bytes of one step's trace line (io/result_io.hpp traceLine) besides its plan points
// and obstacles, and of each plan point (two shortest round-trip doubles).
inline constexpr double kTraceBytesPerStep = 320, kTraceBytesPerPoint = 52;
// A step's recording in memory and its share of the replay page's text (built whole,
// then copied once), besides its plan points; and per plan point.
inline constexpr double kRecordBytesPerStep = 512, kRecordBytesPerPoint = 112;

RunNeed runNeed(const Scenario& s, const RunRecording& recording = {});
// "" when the run fits the budget, else one message that names the limit and the
// value: max_steps against budget.steps, the memory against budget.bytes (naming the
// planner's largest part), the trace's size against budget.bytes.
std::string checkRunBudget(const Scenario& s, const ResourceBudget& budget,
                           const RunRecording& recording = {});

// Summary statistics of plan_ms.
struct Timing {
  double median = 0.0, p99 = 0.0, max = 0.0;
};
Timing timingOf(std::vector<double> samples);

}  // namespace gaplan
