#pragma once
// The local cost map: an S x S grid centred on the robot (the paper's equation 1),
// with time layers when the fitness is space-time.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "gaplan/costmap/costmap_params.hpp"
#include "gaplan/costmap/static_field.hpp"
#include "gaplan/geometry/numeric.hpp"
#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

// The map's shape for these parameters, a robot step and a sensor range: what
// LocalMap::build sizes its buffers by (and what the budget estimates from).
struct MapShape {
  double resolution = 1.0;  // world units per cell
  int size = 0;             // S
  int layers = 1;
};
MapShape mapShape(const CostMapParams& params, double step, double sensor_range);

class LocalMap {
 public:
  // Fills the map for this cycle. Buffers grow only when S or the layer count does.
  // With a static field (built for problem.statics), static geometry is lethal and
  // inflated, and the border penalty is the navigation function's way round to the
  // goal instead of the straight line. The problem's static points are lethal too: every
  // cell within the robot's radius plus the inflation of one (as an obstacle of no size
  // is), in every layer.
  void build(const PlanningProblem& problem, const CostMapParams& params,
             const StaticField* field = nullptr);

  // Whether the static geometry (or a wall) makes c lethal; false without a field.
  bool staticLethal(Cell c) const {
    return !static_.empty() && static_[static_cast<std::size_t>(c.y) * size_ + c.x] != 0;
  }
  // The way down the navigation function from the centre: 8-neighbour steps to the
  // cell of smallest way round, through cells that are not lethal, until the border,
  // the goal cell or no neighbour is lower. `out` gets the cells from the centre;
  // false (and `out` just the centre) without a field that knows the goal.
  bool descentPath(std::vector<Cell>& out) const;

  int size() const { return size_; }
  int layers() const { return layers_; }
  double resolution() const { return res_; }
  Cell centre() const { return {half_, half_}; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < size_ && c.y < size_; }
  // The local destinations: the map's border; without the goal's position, the border
  // of the part inside the world (the map's own border may lie past a wall).
  bool isBorder(Cell c) const {
    return c.x >= lo_.x && c.x <= hi_.x && c.y >= lo_.y && c.y <= hi_.y &&
           (c.x == lo_.x || c.y == lo_.y || c.x == hi_.x || c.y == hi_.y);
  }
  // The border cells, numbered 0 .. borderCount() - 1 (each once).
  int borderCount() const;
  Cell borderCell(int k) const;
  // The clipped map: the cells where the robot's centre may be, and the centre.
  Cell clipLow() const { return lo_; }
  Cell clipHigh() const { return hi_; }
  Vec2 toWorld(Cell c) const { return origin_ + Vec2{c.x * res_, c.y * res_}; }
  Cell toCell(Vec2 p) const;  // nearest cell, may lie outside

  // map(p) at time layer `layer` (0 = now): Path + Obstacles + ObstacleClear. Layers
  // after 0 hold only the cells a path can reach by then (see layerWindow).
  float cost(int layer, Cell c) const {
    return cost_[(static_cast<std::size_t>(layer) * size_ + c.y) * size_ + c.x];
  }
  // The part of map(p) that no time changes: walls, static geometry and Path(p).
  float baseCost(Cell c) const { return base_[static_cast<std::size_t>(c.y) * size_ + c.x]; }
  // baseCost at a point rather than a cell: what a robot's centre exactly at p pays.
  // Walls, Path(p) and, with the field the map was built with, the static geometry
  // from its clearance at p (contact, the inflation band as tight_cost, the soft
  // inflation), so a point beside a tight cell is not charged for the cell's centre.
  // Static points are read from their cells (no field holds them). Rollouts read it:
  // a drive that hugs a cheap path would otherwise cross tight cells at its corners and
  // pay tight_cost that no robot there pays. obstacle_cost off the map.
  double staticCostAt(Vec2 p) const;
  // The border penalty of a path that ends in c.
  float endCost(Cell c) const {
    if (end_full_ || c.x == 0 || c.y == 0 || c.x == size_ - 1 || c.y == size_ - 1 ||
        (goal_cell_ && c == *goal_cell_))
      return end_[static_cast<std::size_t>(c.y) * size_ + c.x];
    return straightEndCost(c);
  }
  // The goal's cell when it lies on the map: a path that reaches it ends there.
  std::optional<Cell> goalCell() const { return goal_cell_; }
  Vec2 goal() const { return goal_; }
  // Of the border cells (and the goal cell), the one with the smallest end cost.
  Cell bestEnd() const { return best_end_; }
  // Overrides the border penalty of c (planner-side goal models, e.g. exploring without
  // a known goal). Call updateBestEnd() after the last change so bestEnd() agrees.
  void setEndCost(Cell c, float e) {
    if (!end_full_) fillEndCosts();
    end_[static_cast<std::size_t>(c.y) * size_ + c.x] = e;
  }
  void updateBestEnd();

  // Cycles a layer spans (>= 1; more than 1 when CostMapParams::horizon asks the layers
  // to see further than a layer a cycle would): layer l is l x this cycles ahead.
  double stepsPerLayer() const { return steps_per_layer_; }
  // Layer l is filled within this Chebyshev distance of the centre.
  int layerWindow(int layer) const { return window_[static_cast<std::size_t>(layer)]; }

  // The layer a path cell falls in, from the path length up to it (in cells).
  // Inline: pathCost and the GA's smoothing call it for every path cell.
  int layerAt(double arc_cells) const {
    if (layers_ == 1) return 0;
    const double steps = arc_cells * layers_per_cell_;
    // A path's arc is never negative: there the cheaper rounding gives the same layer.
    if (steps >= 0.0 && steps < 1e9) return std::min(roundNonNegative(steps), layers_ - 1);
    return clampToInt(roundHalfAway(steps), 0, layers_ - 1);
  }

  // The fitness of a path (cells from the centre) that starts after waiting `delay`
  // steps in the centre: the sum of the map over its cells after the start, each at
  // its time layer, plus step_cost per cell of length and per step waited, plus the
  // end penalty. A path that enters the goal cell stops there. Lower is better.
  double pathCost(const std::vector<Cell>& path, int delay = 0) const;

  // Number of path cells that count (up to and including the goal cell).
  std::size_t effectiveLength(const std::vector<Cell>& path) const;

  // Where the map predicts obstacle i of the problem it was built for (at `position`,
  // moving at `velocity`: the problem's) t seconds on: bounced off the static geometry
  // (CostMapParams::bounce_prediction) over the map's layers and one more, else, and
  // past that, straight on. Its velocity there in *velocity_at, when given.
  Vec2 predictedAt(std::size_t i, Vec2 position, Vec2 velocity, double t,
                   Vec2* velocity_at = nullptr) const {
    if (i < bounce_spans_.size() && bounce_spans_[i].second > bounce_spans_[i].first) {
      const auto& [a, b] = bounce_spans_[i];
      const ObstacleState s =
          bouncedAt(std::span<const TrackPoint>(bounce_corners_).subspan(a, b - a), t);
      if (velocity_at) *velocity_at = s.v;
      return s.p;
    }
    if (velocity_at) *velocity_at = velocity;
    return position + velocity * t;
  }

 private:
  // build()'s steps, in this order: the grid's size and resolution and the buffers
  // sized to them; the destinations (lo_, hi_); the walls, then Path(p), into base_; the
  // end costs; after the static geometry, every layer from base_ and the obstacles.
  void setShape(const PlanningProblem& problem);
  void clipDestinations(const Bounds& bounds, double robot_radius, bool knows_goal);
  void writeWalls(const Bounds& bounds, double robot_radius);
  void addPathTerm();
  void writeEndCosts(const GoalInfo& goal);
  void fillLayers(std::span<const ObservedObstacle> obstacles);
  // Each obstacle's bounced path over the layers (predictedAt), when asked and there is
  // static geometry; else none.
  void predictBounces(const PlanningProblem& problem);
  void addObstacle(int layer, Vec2 centre, Vec2 velocity, double radius, double growth);
  // The straight-line border penalty of c, as build() writes it on the border.
  float straightEndCost(Cell c) const;
  void fillEndCosts();
  void applyStatic(const StaticField& field, bool nav);
  void applyStaticPoints(std::span<const Vec2> points);

  CostMapParams p_;
  int size_ = 0, half_ = 0, layers_ = 1;
  double res_ = 1.0, steps_per_cell_ = 1.0, dt_ = 1.0, robot_radius_ = 0.0;
  double steps_per_layer_ = 1.0, layers_per_cell_ = 1.0;
  Vec2 origin_, goal_;
  Cell lo_, hi_;  // the map clipped to the world (inclusive), always holding the centre
  std::optional<Cell> goal_cell_;
  Cell best_end_;
  std::vector<float> base_;  // layer-independent: walls and Path(p)
  std::vector<float> cost_;  // layers x S x S
  std::vector<float> end_;   // S x S, meaningful on the border and the goal cell
  // Whether end_ holds every cell. With the goal's position and no way round it holds
  // the map's border and the goal cell: the straight line's hypot for each of the other
  // S^2 - 4 S cells was 7.6 % of a GA cycle's instructions, and paths end on the border.
  bool end_full_ = true;
  std::vector<int> window_;  // per layer: the half-width around the centre that is filled
  // predictBounces: the corners of every obstacle's bounced path, and obstacle i's range
  // [first, second) of them (empty: straight on).
  std::vector<TrackPoint> bounce_corners_;
  std::vector<std::pair<std::size_t, std::size_t>> bounce_spans_;
  // S x S: 1 where static geometry is lethal (with a field), 2 where only a static point is.
  std::vector<std::uint8_t> static_;
  const StaticField* field_ = nullptr;  // the field of the last build, if any
  Bounds inner_;                        // the world shrunk by the robot's radius
  bool path_term_ = false;              // whether base_ holds Path(p)
  std::vector<float> nav_;              // S x S with a field and a goal: the way round, cells
};

}  // namespace gaplan
