#pragma once
// The oracle: knows every obstacle's whole future and searches space-time for the
// fewest steps to the goal without a contact. The limit any planner that sees only
// the present could reach. Slow by design: it plans once, at the first cycle (or
// when the robot is not where its plan says), and then serves that plan.
//
// The search: A* over (x, y, t) with t in whole cycles. From each state the robot
// may wait or move one full step in `directions` evenly spaced directions (or
// straight onto the goal when it is that close). A state is closed on a fine grid
// x cycle. Every move is checked exactly against every obstacle over the whole
// cycle, both moving linearly between breakpoints (wall bounces, track points),
// the way the simulator counts contacts. The cost is (contacts, steps) in that
// order, so when no contact-free path exists within the budget it still returns
// the path with the fewest contacts, and failing that the state closest to the goal.
//
// A unicycle (the problem's model) is searched over what it can drive: a state is
// also its heading and the command it drove last, and from each the robot may keep,
// raise or lower its speed by a cycle's acceleration (backwards too) at five turn
// rates across what the angular acceleration reaches, clamped and swept as the
// simulator drives it (world/robot.hpp), so the robot lands where the plan says and
// the plan's commands are sent as they are. Its states are closed on the same grid x
// cycle, and by heading (16 sectors), speed (half a cycle's change) and turn rate (5
// bands). It is the bound of what a unicycle that knew the future could do, at the
// search's resolution: a finer one could find more.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/params.hpp"
#include "gaplan/costmap/static_field.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/world/robot.hpp"
#include "gaplan/world/truth.hpp"

namespace gaplan {

struct OracleParams {
  // Pitch of the closed-set grid, steps, [0.01, 1]. Two states in the same cell at the
  // same cycle count as one. Finer keeps more distinct paths (fewer missed gaps) and
  // costs more nodes.
  double resolution = 0.25;
  // Move directions, 4-256, evenly spaced from +x. More finds shorter paths through
  // narrower gaps; run time linear per node (BENCHMARKS.md, "Where the defaults come
  // from").
  int directions = 16;
  // Clearance kept beyond contact, world units, [0, 10]: covers the rounding between
  // the planned points and where the simulator puts the robot.
  double margin = 1e-6;
  // Search budget, 1000 to 5e7: the most states kept, over the whole run (a search that
  // runs out of them returns its best path so far; once they are spent the robot
  // stays). Memory at most 128 bytes each (oracleNeed); a unicycle's state holds its
  // drive too, so it keeps 0.7 of them in the same memory.
  int max_nodes = 4000000;
  // Cycles searched ahead, 0-100000; 0: up to the scenario's max_steps. Fewer cycles
  // cost less memory and time, and miss what happens after them.
  int horizon = 0;

  std::string validate() const;
};

// Its parameters, declared once (ranges, units, docs).
const ParamTable<OracleParams>& oracleParamTable();
// Applies named values (scenario "params", --param); returns "" or "ORIGIN: what is wrong".
std::string applyOracleParams(const ParamSet& set, OracleParams& p);

// What the oracle will hold at most on a problem of this shape (its layers of
// obstacle positions and their grid, its nodes, open list and closed set).
Need oracleNeed(const OracleParams& p, const ProblemShape& shape);

class OraclePlanner final : public Planner {
 public:
  explicit OraclePlanner(WorldTruth knowledge, OracleParams params = {});

  std::string_view name() const override { return "oracle"; }
  void reset(std::uint64_t seed) override;
  // Its field is over the world it knows (the truth), not the problem's map.
  void prepare(const PlanningProblem& problem) override;
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;

  const OracleParams& params() const { return params_; }
  // The last search: the planned positions from its start cycle on, whether it
  // reached the goal, its contacts and the states it kept.
  const std::vector<Vec2>& plannedPath() const { return path_; }
  int planStart() const { return path_start_; }
  bool planReachesGoal() const { return reaches_goal_; }
  int planContacts() const { return plan_contacts_; }
  std::size_t searches() const { return searches_; }
  std::size_t lastNodes() const { return nodes_.size(); }
  // States kept over the run so far (at most max_nodes).
  std::size_t runNodes() const { return run_nodes_; }

 private:
  struct Node {
    Vec2 p;
    int k;         // cycle
    int parent;    // index in nodes_, -1 for the start
    int contacts;  // along the path to here
  };
  struct OpenItem {
    int contacts;
    int f;        // steps so far + lower bound of steps left
    double left;  // distance left to the goal: the tie-break
    int node;
  };
  // A unicycle node's heading and the command it drove to get there (parallel to nodes_).
  struct Drive {
    double heading;
    double v;
    double w;
  };
  void search(Vec2 start, int k0, double step, double robot_radius, const Bounds& bounds,
              const Deadline& deadline, std::size_t node_limit);
  void searchUnicycle(const PlanningProblem& pr, int k0, const Deadline& deadline,
                      std::size_t node_limit);
  template <class Expand>
  void runSearch(int k0, int k1, const Deadline& deadline, std::size_t node_limit,
                 std::size_t successors, Expand&& expand);
  // Contacts of a swept drive (points at equal times over cycle k) with the obstacles.
  int sweepContacts(std::span<const Vec2> points, double inflate, int k, int layer,
                    double robot_radius);
  // search()'s start: the closed set and the nodes emptied, the nodes reserved whole.
  void clearSearch(std::size_t node_limit);
  // search()'s end: the path from the start to node `end`, kept as the plan to follow.
  void keepPath(int end, bool reaches_goal, int k0);
  void prepareLayers(int k0, int k1, double step, double robot_radius);
  int moveContacts(Vec2 p, Vec2 q, int k, int layer, double robot_radius);
  // Calls f(index) for each obstacle of the cycle's grid near p (its cell and the 8 around).
  template <class F>
  void forObstaclesNear(Vec2 p, int layer, F&& f) const;
  // The last cycle a search from cycle k0 looks at (the horizon, or max_steps).
  int searchEnd(int k0) const;
  // Appends the state (p at cycle k, from `parent`) and opens it, ordered from cycle k0.
  void pushNode(Vec2 p, int k, int parent, int contacts, int k0, double step);
  int lowerBound(Vec2 p, double step) const;
  // Closed set: cell x cycle -> fewest contacts seen; returns true when (key, contacts) is new or
  // better.
  bool visit(std::uint64_t key, int contacts);
  void growTable();

  WorldTruth know_;
  StaticField field_;  // the way round: a tighter lower bound among static geometry
  OracleParams params_;
  double dt_ = 1.0, vmax_obstacles_ = 0.0, rmax_ = 0.0;

  // Obstacle positions at each cycle of the searched window, and a uniform grid of
  // them per cycle (CSR), so a move only looks at obstacles that can reach it.
  int layer_k0_ = 0, layers_ = 0;
  std::vector<Vec2> pos_;               // layers x obstacles
  std::vector<std::uint8_t> exact_;     // layers x obstacles: 1 = bounces in the cycle
  std::vector<std::uint32_t> tracked_;  // track obstacles: always checked piecewise
  double grid_cell_ = 1.0;
  Vec2 grid_origin_;
  int gx_ = 1, gy_ = 1;
  std::vector<std::uint32_t> grid_start_, grid_items_, grid_cursor_;
  std::vector<double> breaks_;

  std::vector<Node> nodes_;
  std::vector<OpenItem> open_;
  std::vector<std::uint64_t> table_keys_;  // 0 = empty
  std::vector<int> table_contacts_;
  std::size_t table_used_ = 0;

  std::vector<Drive> drives_;  // a unicycle search's, per node
  RobotSweep sweep_;           // scratch: one drive's sweep
  std::vector<Vec2> path_;     // planned positions at cycles path_start_, path_start_ + 1, ...
  // A unicycle's plan: the command from cycle path_start_ + j to the next (else empty).
  std::vector<VelocityCommand> commands_;
  int path_start_ = -1;
  bool reaches_goal_ = false;
  int plan_contacts_ = 0;
  std::size_t searches_ = 0;
  std::size_t run_nodes_ = 0;
};

}  // namespace gaplan
