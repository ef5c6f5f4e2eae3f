#pragma once
// What the static map means to a disc robot, on a raster over the whole world built
// once: per cell the clearance (distance from the cell's centre to static geometry,
// capped) and, once a goal is set, the navigation function: the geodesic distance to
// the goal through cells where the robot's centre may be. A local destination is then
// the border cell with the shortest way round, not the cell nearest in a straight
// line, which leads into pockets.

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/observation.hpp"
#include "gaplan/world/static_map.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

class StaticField {
 public:
  // The most raster cells (the resolution coarsens to stay within it): 4 Mi cells,
  // 40 MiB of buffers.
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;

  // Whether build() would give the field it holds now (same map, bounds, radius,
  // resolution and clearance limit): planners call it each cycle and rebuild only
  // when the answer is no.
  bool matches(const StaticMap* map, const Bounds& bounds, double robot_radius, double resolution,
               double limit) const {
    return map == map_ && bounds.min == bounds_.min && bounds.max == bounds_.max && robot_radius == radius_ &&
           resolution == asked_res_ && limit == limit_;
  }
  // Rasterises the clearance of `map` over `bounds` at `resolution` (coarser when the
  // world would need more than kMaxCells), up to `limit` (world units). Forgets the goal.
  void build(const StaticMap& map, const Bounds& bounds, double robot_radius, double resolution, double limit);

  // The navigation function towards `goal` (Dijkstra over the 16-neighbourhood: its
  // metric is within 2.7 % of the Euclidean one; knight moves need both cells they
  // cut through free). Runs only when the goal differs from the last one.
  void setGoal(Vec2 goal);
  bool hasGoal() const { return has_goal_; }

  bool built() const { return map_ != nullptr; }
  // Forgets the map (a planner's reset: the next run's map may reuse the address).
  void clear() {
    map_ = nullptr;
    has_goal_ = false;
  }
  double resolution() const { return res_; }
  // Clearance at p (nearest raster cell), at most the limit; 0 outside the world.
  double clearance(Vec2 p) const;
  // Geodesic distance from p (nearest raster cell) to the goal, world units; infinite
  // where the robot's centre cannot be or the goal cannot be reached.
  double toGoal(Vec2 p) const;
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
  bool cellOf(Vec2 p, int& x, int& y) const;
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + x; }

  const StaticMap* map_ = nullptr;
  Bounds bounds_;
  double radius_ = 0.0, asked_res_ = 0.0, res_ = 1.0, limit_ = 0.0;
  int w_ = 0, h_ = 0;
  std::vector<float> clear_;    // per cell
  std::vector<std::uint8_t> free_;
  std::vector<float> dist_;     // per cell, to the goal
  bool has_goal_ = false;
  Vec2 goal_;
  // Dijkstra's heap, kept between goals.
  struct Node {
    float d;
    std::uint32_t i;
  };
  std::vector<Node> heap_;
};

// Brings `field` up to date with the problem's static map (built when the map, bounds,
// radius, resolution or limit changed; the goal set when its position is known).
// Returns whether there is a field to use (false without static geometry).
bool updateStaticField(StaticField& field, const PlanningProblem& problem, double resolution, double limit);

// Where a planner that steers by a heading (dwa, vo) should head: with a field that
// knows the goal, towards its waypoint `lookahead` ahead, at the way round's
// distance; otherwise goalHeading(problem).
std::optional<GoalHeading> guidedHeading(const PlanningProblem& problem, const StaticField& field, double lookahead);

// The first t in [0, horizon] at which a disc moving from p at velocity v comes
// closer than `reach` to the static geometry: 0 when it already does, infinity when
// it does not within the horizon (found by bisection to 1/1024 of the horizon, erring early).
double staticTimeToContact(const StaticMap& map, Vec2 p, Vec2 v, double reach, double horizon);

}  // namespace gaplan
