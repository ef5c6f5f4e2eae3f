#pragma once
// What the static map means to a disc robot, on a raster over the whole world built
// once: per cell the clearance (distance from the cell's centre to static geometry,
// capped) and, once a goal is set, the navigation function: the geodesic distance to
// the goal through cells where the robot's centre may be. A local destination is then
// the border cell with the shortest way round, not the cell nearest in a straight
// line, which leads into pockets.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "gaplan/costmap/costmap_params.hpp"
#include "gaplan/costmap/grid_distance.hpp"
#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/static_map.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

class StaticField {
 public:
  // The most raster cells (the resolution coarsens to stay within it): 4 Mi cells,
  // 80 MiB of buffers (20 bytes a cell: clearance, free and open cells, the two
  // distances, a reroute's marks and list, the static way's moves).
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;

  // Whether build() would give the field it holds now (same map, bounds, radius,
  // resolution and clearance limit): planners call it each cycle and rebuild only
  // when the answer is no.
  bool matches(const StaticMap* map, const Bounds& bounds, double robot_radius, double resolution,
               double limit) const {
    return map == map_ && bounds.min == bounds_.min && bounds.max == bounds_.max &&
           robot_radius == radius_ && resolution == asked_res_ && limit == limit_;
  }
  // Rasterises the clearance of `map` over `bounds` at `resolution` (coarser when the
  // world would need more than kMaxCells), up to `limit` (world units): the grid's by
  // its exact distance transform (costmap/grid_distance.hpp, linear in cells), each
  // polygon's by queries over the cells within the limit of its box. The values are
  // StaticMap::distance's at the cell centres. Forgets the goal.
  void build(const StaticMap& map, const Bounds& bounds, double robot_radius, double resolution,
             double limit);

  // The navigation function towards `goal` (Dijkstra over the 16-neighbourhood: its
  // metric is within 2.7 % of the Euclidean one; knight moves need both cells they
  // cut through free). Runs only when the goal differs from the last one.
  void setGoal(Vec2 goal);
  bool hasGoal() const { return has_goal_; }

  // A way the static field gives can be shut by something that moves: a disc in a
  // corridor one robot wide, bouncing between its walls. Planners that follow the field
  // then wait in front of it for as long as it stays (their predictions reach a few
  // cycles ahead, and past them the corridor looks open). So the field watches the
  // robot's progress down it: after `patience` cycles without getting `progress`
  // closer to the goal, it reroutes around the discs the robot sees then, as if they
  // were static (a costmap's obstacle layer; move_base's replanning when stuck), and
  // keeps that way until the robot is past where they were or stalls again (then it
  // reroutes from what it sees then, which may be the first way again). Only with a
  // goal; a stall with no way round keeps the field as it is. patience <= 0: never.
  void follow(Vec2 robot, std::span<const ObservedObstacle> seen, int patience, double progress);
  // Whether the field is rerouted around seen discs now.
  bool rerouted() const { return rerouted_; }

  bool built() const { return map_ != nullptr; }
  // Forgets the map (a planner's reset: the next run's map may reuse the address).
  void clear() {
    map_ = nullptr;
    has_goal_ = false;
    rerouted_ = false;
  }
  double resolution() const { return res_; }
  // The raster: width x height cells from the bounds' min corner, and per cell
  // (row-major) the clearance at its centre, capped at the limit.
  int width() const { return w_; }
  int height() const { return h_; }
  std::span<const float> clearances() const { return clear_; }
  // Per cell: 1 where the robot's centre may be; the distance to the goal (around the
  // seen discs while rerouted) and through the static geometry alone (toGoal,
  // toGoalStatic); the cells the last stall shut (follow).
  std::span<const std::uint8_t> freeCells() const { return free_; }
  std::span<const float> toGoalCells() const { return dist_; }
  std::span<const float> toGoalStaticCells() const { return static_dist_; }
  std::span<const std::uint32_t> shutCells() const { return shut_; }
  // Clearance at p (nearest raster cell), at most the limit; 0 outside the world.
  double clearance(Vec2 p) const;
  // Geodesic distance from p (nearest raster cell) to the goal, world units; infinite
  // where the robot's centre cannot be or the goal cannot be reached. Around the seen
  // discs while rerouted (follow).
  double toGoal(Vec2 p) const;
  // The same through the static geometry alone.
  double toGoalStatic(Vec2 p) const;
  // Whether the robot's centre may be at p (clearance >= radius, inside the world
  // shrunk by the radius).
  bool free(Vec2 p) const;
  // Whether the robot's disc at p stays off the world's boundary (as the simulator judges).
  bool inWorld(Vec2 p) const;

  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  // A point to head for from p: down the navigation function (raster steps to the
  // lowest of the 8 neighbours) for up to `lookahead` world units, the farthest point
  // of that way the robot's disc reaches in a straight line from p without touching
  // static geometry. p itself when there is no goal or no way down.
  Vec2 waypoint(Vec2 p, double lookahead) const;

 private:
  struct Move {
    int dx, dy;
    float len;
  };
  bool cellOf(Vec2 p, int& x, int& y) const;
  bool goalCell(std::size_t& i) const;
  // Whether the robot's centre may go from (x, y) by m through open_ cells.
  bool canMove(int x, int y, const Move& m) const;
  // The navigation function into dist_ through open_, from the goal.
  void navigate();
  // Dijkstra from the cells in seeds_ (their distances in dist_); the move that last
  // improved each cell into `parent` when it is not empty.
  void search(std::span<std::uint8_t> parent);
  // follow()'s way round the shut_ cells, from the static way: only the cells the
  // static way reaches through a shut one (or by a move that cuts past one) lose their
  // distance and are searched again, from the kept cells around them; changed_ lists
  // them. The distances are those navigate() would give over open_ (the same fixed
  // point: each cell the least, in float, of a neighbour's distance plus the move), at
  // a cost in the lost cells, not the field's.
  void reroute();
  // dist_ back to static_dist_, in the changed_ cells only.
  void restoreStatic();
  void startWatch(double distance);
  std::size_t at(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + x;
  }

  const StaticMap* map_ = nullptr;
  Bounds bounds_;
  double radius_ = 0.0, asked_res_ = 0.0, res_ = 1.0, limit_ = 0.0;
  int w_ = 0, h_ = 0;
  std::vector<float> clear_;  // per cell
  std::vector<std::uint8_t> free_;
  std::vector<float> dist_;         // per cell, to the goal (rerouted or not)
  std::vector<float> static_dist_;  // per cell, to the goal through static geometry alone
  bool has_goal_ = false;
  Vec2 goal_;
  // follow(): the free cells, less the seen discs' (shut_) while a reroute searches;
  // the cells whose distance the reroute changed; the best distance to the goal of the
  // way followed now and for how many cycles it has not improved; while rerouted, the
  // static distance the robot must get below (the least at the discs' cells).
  std::vector<std::uint8_t> open_;
  std::vector<std::uint32_t> shut_, changed_;
  // reroute()'s mark per cell: lost (in changed_) or not.
  static constexpr std::uint8_t kUnknown = 0, kLost = 1;
  std::vector<std::uint8_t> state_;
  // Per cell, the move (index in moves_) by which the static way reaches it last.
  static constexpr std::uint8_t kNoParent = 0xff;
  std::vector<std::uint8_t> static_parent_;
  std::array<Move, 16> moves_{};
  double best_ = 0.0;
  int stalled_ = 0;
  bool rerouted_ = false;
  double past_ = 0.0;
  // Dijkstra's seeds and its ring of buckets (search()), kept between goals.
  struct Node {
    float d;
    std::uint32_t i;
  };
  std::vector<Node> seeds_;
  static constexpr std::int64_t kRing = 8;
  std::array<std::vector<std::uint32_t>, kRing> ring_;
  // build(): the grid's distance transform, one row of clearance, the polygons' cells.
  GridDistance grid_distance_;
  std::vector<double> row_;
  struct CellBox {
    int x0, x1, y0, y1;
  };
  std::vector<CellBox> boxes_;
  // build()'s pieces: the cells within `reach` of a polygon's box (empty for fewer than
  // three vertices); row y of clear_ and free_, from the grid's distance and the
  // polygons'; the 16 moves for a raster of resolution r.
  CellBox polygonBox(const Polygon& poly, double reach) const;
  void writeClearanceRow(int y, double reach);
  static std::array<Move, 16> movesFor(float r);
};

// What a planner asks of its field: the raster's resolution and the clearance it needs
// to know, world units (StaticField::build).
struct StaticFieldSpec {
  double resolution = 0.0;
  double limit = 0.0;
};

// Brings `field` up to the problem's static map: built when the map, bounds, radius,
// resolution or limit changed, the goal set when its position is known (a planner's
// prepare(), and the start of each cycle). Returns whether there is a field to use
// (false without static geometry, and then clears it).
bool prepareStaticField(StaticField& field, const PlanningProblem& problem, StaticFieldSpec spec);
// prepareStaticField, then follow() with `patience` and a step of progress (a cycle).
bool updateStaticField(StaticField& field, const PlanningProblem& problem, StaticFieldSpec spec,
                       int patience = kReroutePatience);

// The field of a planner that steers by a heading (dwa, vo): half a step's cells, the
// clearance known to two steps beyond the robot's radius.
inline StaticFieldSpec headingFieldSpec(const PlanningProblem& problem) {
  return {0.5 * problem.step(), problem.robot_radius + 2.0 * problem.step()};
}

// Where a planner that steers by a heading (dwa, vo) should head: with a field that
// knows the goal, towards its waypoint `lookahead` ahead, at the way round's
// distance; otherwise goalHeading(problem).
std::optional<GoalHeading> guidedHeading(const PlanningProblem& problem, const StaticField& field,
                                         double lookahead);

// The first t in [0, horizon] at which a disc moving from p at velocity v comes
// closer than `reach` to the static geometry: 0 when it already does, infinity when
// it does not within the horizon (found by bisection to 1/1024 of the horizon, erring early).
double staticTimeToContact(const StaticMap& map, Vec2 p, Vec2 v, double reach, double horizon);

}  // namespace gaplan
