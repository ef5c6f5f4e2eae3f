#include "gaplan/world/obstacle_index.hpp"

#include <algorithm>
#include <cmath>

#include "gaplan/geometry/numeric.hpp"

namespace gaplan {
namespace {

// The grid is capped so that a huge world with a fine pitch cannot take the memory.
constexpr int kMaxCellsPerAxis = 2048;
// An obstacle whose window box covers more cells than this is not filed per cell but
// kept in one list every query returns (a superset is allowed). So the filed items
// stay below kMaxCellsPerObstacle per obstacle: without the cap, discs as large as
// the world filed 2048^2 items each (1.7 GB for 100 of them, and 32-bit offsets
// wrapped past 1,024).
constexpr long long kMaxCellsPerObstacle = 16;

struct Box {
  Vec2 lo, hi;
};

// The box the obstacle's disc stays in during [t0, t1], or false when it does not exist then.
bool windowBox(const Obstacle& o, const World& w, double t0, double t1, Box& box) {
  if (!o.tracked()) {
    const auto s = stateAt(o, w, t0);
    // Folding at the walls is 1-Lipschitz, so the centre stays within |v| (t1 - t0).
    const double reach = norm(o.velocity) * (t1 - t0) + o.radius;
    box = {s->p - Vec2{reach, reach}, s->p + Vec2{reach, reach}};
    return true;
  }
  const double a = std::max(t0, o.track.front().t), b = std::min(t1, o.track.back().t);
  if (a > b) return false;
  const Vec2 pa = stateAt(o, w, a)->p, pb = stateAt(o, w, b)->p;
  box = {{std::min(pa.x, pb.x), std::min(pa.y, pb.y)},
         {std::max(pa.x, pb.x), std::max(pa.y, pb.y)}};
  for (const auto& q : o.track) {
    if (q.t > a && q.t < b) {
      box.lo = {std::min(box.lo.x, q.p.x), std::min(box.lo.y, q.p.y)};
      box.hi = {std::max(box.hi.x, q.p.x), std::max(box.hi.y, q.p.y)};
    }
  }
  box.lo -= Vec2{o.radius, o.radius};
  box.hi += Vec2{o.radius, o.radius};
  return true;
}

}  // namespace

int ObstacleIndex::cellX(double x) const {
  return clampToInt(std::floor((x - origin_.x) / cell_), 0, nx_ - 1);
}

int ObstacleIndex::cellY(double y) const {
  return clampToInt(std::floor((y - origin_.y) / cell_), 0, ny_ - 1);
}

void ObstacleIndex::build(const std::vector<Obstacle>& obstacles, const World& world, double t0,
                          double window, double cell_size) {
  t0_ = t0;
  window_ = window;
  origin_ = world.bounds.min;
  const Vec2 size = world.bounds.size();
  cell_ = std::max({cell_size, size.x / kMaxCellsPerAxis, size.y / kMaxCellsPerAxis});
  nx_ = clampToInt(std::ceil(size.x / cell_), 1, kMaxCellsPerAxis);
  ny_ = clampToInt(std::ceil(size.y / cell_), 1, kMaxCellsPerAxis);
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  start_.assign(cells + 1, 0);
  // Each obstacle's cell range once, then two passes over them (count, then fill):
  // the layout stays flat and the rebuild allocation-free once the buffers have grown.
  ranges_.resize(obstacles.size());
  everywhere_.clear();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    Box box;
    if (!windowBox(obstacles[i], world, t0, t0 + window, box)) {
      ranges_[i] = {1, 0, 0, 0};  // empty: x0 > x1
      continue;
    }
    ranges_[i] = {cellX(box.lo.x), cellX(box.hi.x), cellY(box.lo.y), cellY(box.hi.y)};
    const auto& r = ranges_[i];
    if (static_cast<long long>(r[1] - r[0] + 1) * (r[3] - r[2] + 1) > kMaxCellsPerObstacle) {
      everywhere_.push_back(static_cast<std::uint32_t>(i));
      ranges_[i] = {1, 0, 0, 0};
    }
  }
  for (const auto& r : ranges_)
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x) ++start_[static_cast<std::size_t>(y) * nx_ + x + 1];
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.resize(start_[cells]);
  cursor_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < ranges_.size(); ++i) {
    const auto& r = ranges_[i];
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x)
        items_[cursor_[static_cast<std::size_t>(y) * nx_ + x]++] = static_cast<std::uint32_t>(i);
  }
  if (stamp_.size() != obstacles.size()) {
    stamp_.assign(obstacles.size(), 0);
    query_id_ = 0;
  }
  built_ = true;
}

void ObstacleIndex::query(Vec2 centre, double reach, std::vector<std::uint32_t>& out) const {
  if (!built_) return;
  if (++query_id_ == 0) {  // wrapped: forget every stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_id_ = 1;
  }
  for (const std::uint32_t i : everywhere_) {
    stamp_[i] = query_id_;
    out.push_back(i);
  }
  const int x0 = cellX(centre.x - reach), x1 = cellX(centre.x + reach);
  const int y0 = cellY(centre.y - reach), y1 = cellY(centre.y + reach);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::uint32_t i = items_[k];
        if (stamp_[i] != query_id_) {
          stamp_[i] = query_id_;
          out.push_back(i);
        }
      }
    }
  }
}

}  // namespace gaplan
