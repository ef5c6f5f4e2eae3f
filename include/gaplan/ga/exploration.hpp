#pragma once
// Goal knowledge "none": what the sensor has covered so far, on a coarse grid over the
// world, and the unseen place the robot heads for next (a frontier target, kept until
// it has been seen, so the robot does not dither between equally unseen directions).

#include <cstdint>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

class ExplorationMemory {
 public:
  // Cells per side at most: memory and the cost of choosing a target are O(kMaxSide^2).
  static constexpr int kMaxSide = 128;

  // Forget the run: nothing seen, no target.
  void reset();
  // Marks what the sensor covers now. The grid is sized on the first call of a run (or
  // when the world's bounds change); later calls allocate nothing.
  void observe(const PlanningProblem& problem);
  // The unseen place to head for: the current target while it is still unseen, else the
  // unseen cell that is nearest, with cells behind the robot's heading counting up to
  // twice as far. When everything has been seen: the cell seen longest ago.
  Vec2 target(const PlanningProblem& problem);

  bool seen(Vec2 p) const;  // false outside the grid or before observe()
  int side() const { return nx_ > ny_ ? nx_ : ny_; }
  double cellSize() const { return cell_; }

 private:
  std::size_t indexOf(int ix, int iy) const { return static_cast<std::size_t>(iy) * nx_ + ix; }
  Vec2 centreOf(int ix, int iy) const {
    return origin_ + Vec2{(ix + 0.5) * cell_, (iy + 0.5) * cell_};
  }

  Bounds bounds_;
  Vec2 origin_;
  double cell_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> seen_at_;  // per cell: cycle it was last covered, -1 never
  std::int32_t cycle_ = 0;
  bool has_target_ = false;
  int tx_ = 0, ty_ = 0;
  bool has_last_ = false;
  Vec2 last_robot_, heading_{1.0, 0.0};
};

}  // namespace gaplan
