#pragma once
// A scenario from a window of a pedestrian recording: the pedestrians present as
// track obstacles, and a start and goal that cross the scene against its main flow.

#include <optional>
#include <string>
#include <vector>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/suite/pedestrians.hpp"

namespace gaplan {

// A time window of a recording, and optionally where the robot starts and ends.
struct CrowdWindow {
  double from = 0.0;                // T0, s on the recording's clock
  double to = 0.0;                  // T1 > T0
  std::optional<Vec2> start, goal;  // both or neither; default: crossing against the flow
};

// "" when the window can be turned into a scenario, else why not.
std::string validateWindow(const PedestrianRecording& rec, const CrowdWindow& w);

// A pedestrian's track clipped to [from, to] (closed), endpoints interpolated, times
// shifted so `from` is t = 0; empty when the pedestrian is absent from the window.
std::vector<TrackPoint> clipTrack(const std::vector<TrackPoint>& track, double from, double to);

// The dominant walking direction in a window: the principal axis of the pedestrians'
// net displacements over the window (sign-free), oriented towards the side most
// pedestrians walk to. `walkers` counts pedestrians that moved at all.
struct FlowDirection {
  Vec2 axis{1.0, 0.0};  // unit; the majority walks along +axis
  int with = 0;         // pedestrians whose displacement has a positive component on axis
  int against = 0;      // ... a negative one
  int walkers = 0;
};
FlowDirection flowDirection(const PedestrianRecording& rec, double from, double to);

// The robot, the world and the constants every crowd scenario shares.
struct CrowdParams {
  static constexpr double kPedestrianRadius = 0.3;  // m
  static constexpr double kRobotRadius = 0.3;       // m
  static constexpr double kMaxSpeed = 1.5;          // m/s
  static constexpr double kSensorRange = 6.0;       // m
  static constexpr double kTimeStep = 0.4;          // s
  static constexpr double kWorldMargin = 2.0;       // m around the scene's extent
  static constexpr double kEndMargin = 0.5;         // m between start / goal and the extent's edge
  static constexpr double kTimeSlack = 3.0;         // max_steps = this x the straight-line steps;
                                                    // the default crossing takes at most
                                                    // window / kTimeSlack at max speed
};

// The scenario of a window: the pedestrians present in it as track obstacles (clipped,
// shifted to start at t = 0), world = the scene's extent plus kWorldMargin (walls open),
// and, unless the window gives them, a start and goal that cross the busy middle of the
// scene along its main axis against the majority flow. Planner "ga", seed 1.
// Call validateWindow first; an invalid window gives an unspecified scenario.
Scenario crowdScenario(const PedestrianRecording& rec, const CrowdWindow& w);

}  // namespace gaplan
