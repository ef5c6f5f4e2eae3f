#pragma once
// The world's side of a run: where the robot is and how it moves under a command, where
// the obstacles are, what a laser sees and what the robot touches. The simulator
// (sim/simulator.hpp) adds a planner and the sensing on top; a ROS simulator
// (gaplan_sim_node) drives it with the commands a navigation stack sends, over steps of
// its own length. Buffers are sized once; a step allocates nothing once they have grown.

#include <cstdint>
#include <span>
#include <vector>

#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/obstacle_index.hpp"
#include "gaplan/world/robot.hpp"

namespace gaplan {

class Episode {
 public:
  // `sc` must outlive the episode. `laser_range`: the farthest a laser that may be cast
  // reaches (0: none), so the obstacles looked at cover it.
  Episode(const Scenario& sc, double laser_range);

  // The obstacles that can matter from `from` (a sensor's time, at most t) to t + dt: an
  // index covering that time (rebuilt when it does not), then those within reach of the
  // robot (its sensor, its step, the laser), in file order.
  void look(double from, double t, double dt, double latency);
  const std::vector<std::uint32_t>& candidates() const { return candidates_; }
  // The obstacles of the index within the same reach of `centre` (where the robot was
  // when a late detection was taken), in the index's order.
  void near(Vec2 centre, std::vector<std::uint32_t>& out) const {
    index_.query(centre, reach_, out);
  }

  // The discs a scan at t can hit (the candidates within `range` of the robot, where
  // they are at t). Counts an obstacle within the sensor range as seen
  // (RunResult::any_obstacle_seen, the clearance's "in range").
  void discsAt(double t, double range, std::vector<ScanDisc>& out);
  // The scan from the robot now (a full cast among discsAt's discs and the static map).
  void castScan(double t, LaserScanner& scanner, SensingNoise& noise, LaserScan& out);

  // Drives `wanted` over dt from the robot's state: clamped to the robot's limits from
  // the velocity of the last drive, swept (a line or an arc in chords), kept inside the
  // world. `plan_path`: a holonomic plan's points, whose next one a step of exactly
  // time_step reaches bit for bit (simulator.cpp says why); empty for any other command.
  void drive(const VelocityCommand& wanted, double dt, std::span<const Vec2> plan_path);
  // Contacts over the last drive (world/contact.hpp), from t: episodes per obstacle and per
  // static structure into the result. `k` numbers the drives (each a new one). True when
  // the robot touched anything.
  bool countContacts(int k, double t, double dt);
  // The drive's end becomes the robot's state; its length adds to the path.
  void commit();

  Vec2 robot() const { return robot_; }
  double heading() const { return heading_; }
  const VelocityCommand& velocity() const { return velocity_; }  // driven over the last drive
  const VelocityCommand& command() const { return command_; }    // of the drive not committed
  Vec2 next() const { return sweep_.points.back(); }
  double nextHeading() const { return next_heading_; }
  // What the run has counted so far (contacts, clearance, path length, any_obstacle_seen);
  // the simulator fills in the rest.
  RunResult& result() { return res_; }
  const RunResult& result() const { return res_; }

 private:
  bool countStaticContacts(Vec2 next);
  void countEpisode(std::size_t k, bool hit, bool at_end);

  const Scenario& sc_;
  RunResult res_;
  Vec2 robot_;
  double heading_ = 0.0, next_heading_ = 0.0;
  VelocityCommand velocity_, command_;
  RobotSweep sweep_;
  double arc_tolerance_ = 0.0;
  double cell_ = 1.0, window_ = 0.0, reach_ = 0.0;
  ObstacleIndex index_;
  // Per obstacle: in contact at the end of the last drive; the drive that last looked at it.
  std::vector<std::uint8_t> in_contact_;
  std::vector<int> touched_;
  std::vector<std::uint32_t> candidates_, contact_list_, next_contacts_;
  std::vector<ScanDisc> scan_discs_;
  std::vector<double> breaks_;
  Bounds inner_;  // where the robot's centre may be
  // Per static structure (0: the boundary, 1: the grid, 2 + i: polygon i): in contact at
  // the end of the last drive.
  std::vector<std::uint8_t> static_contact_;
};

}  // namespace gaplan
