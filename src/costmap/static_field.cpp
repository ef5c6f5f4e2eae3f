#include "gaplan/costmap/static_field.hpp"

#include <algorithm>
#include <cmath>

#include "gaplan/geometry/numeric.hpp"

namespace gaplan {

void StaticField::build(const StaticMap& map, const Bounds& bounds, double robot_radius,
                        double resolution, double limit) {
  map_ = &map;
  bounds_ = bounds;
  radius_ = robot_radius;
  asked_res_ = resolution;
  limit_ = limit;
  has_goal_ = false;
  const Vec2 size = bounds.size();
  res_ = resolution > 0 ? resolution : 1.0;
  // Coarsen until the raster fits (in double: a tiny resolution must not overflow).
  while (std::ceil(size.x / res_) * std::ceil(size.y / res_) > static_cast<double>(kMaxCells))
    res_ *= 1.25;
  w_ = std::max(1, clampToInt(std::ceil(size.x / res_), 1, 1 << 22));
  h_ = std::max(1, clampToInt(std::ceil(size.y / res_), 1, 1 << 22));
  const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
  clear_.resize(n);
  free_.resize(n);
  dist_.assign(n, std::numeric_limits<float>::infinity());
  // The clearance: the grid's exact distance transform a row at a time, then each
  // polygon over the cells within the limit of its box, in the order and with the
  // calls StaticMap::distance makes (so the values are its values).
  const RasterShape raster{bounds.min, res_, w_, h_};
  if (!map.grid.empty()) grid_distance_.prepare(map.grid, raster);
  row_.resize(static_cast<std::size_t>(w_));
  const double reach = std::max(limit, 0.0);
  boxes_.clear();
  for (const Polygon& poly : map.polygons) boxes_.push_back(polygonBox(poly, reach));
  for (int y = 0; y < h_; ++y) writeClearanceRow(y, reach);
  open_ = free_;
  state_.assign(n, kUnknown);
  static_parent_.resize(n);
  shut_.clear();
  changed_.clear();
  changed_.reserve(n);  // a reroute may lose every cell: no allocation in a cycle
  moves_ = movesFor(static_cast<float>(res_));
}

StaticField::CellBox StaticField::polygonBox(const Polygon& poly, double reach) const {
  if (poly.vertices.size() < 3) return {1, 0, 1, 0};  // empty
  Vec2 lo = poly.vertices.front(), hi = lo;
  for (const Vec2 v : poly.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  // A cell to spare each way: the distance query itself rejects what is too far.
  const auto first = [&](double v, double o) { return cellIndex((v - reach - o) / res_) - 1; };
  const auto last = [&](double v, double o) { return cellIndex((v + reach - o) / res_) + 1; };
  return {std::max(0, first(lo.x, bounds_.min.x)), std::min(w_ - 1, last(hi.x, bounds_.min.x)),
          std::max(0, first(lo.y, bounds_.min.y)), std::min(h_ - 1, last(hi.y, bounds_.min.y))};
}

void StaticField::writeClearanceRow(int y, double reach) {
  const StaticMap& map = *map_;
  if (map.grid.empty())
    std::fill(row_.begin(), row_.end(), reach);
  else
    grid_distance_.row(y, limit_, row_);
  for (double& d : row_) d = std::max(d, 0.0);
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    const CellBox& b = boxes_[k];
    if (y < b.y0 || y > b.y1) continue;
    for (int x = b.x0; x <= b.x1; ++x) {
      double& d = row_[static_cast<std::size_t>(x)];
      const Vec2 c = bounds_.min + Vec2{(x + 0.5) * res_, (y + 0.5) * res_};
      if (d > 0) d = map.polygonSegmentDistance(k, c, c, d);
    }
  }
  for (int x = 0; x < w_; ++x) {
    const double d = row_[static_cast<std::size_t>(x)];
    const Vec2 c = bounds_.min + Vec2{(x + 0.5) * res_, (y + 0.5) * res_};
    clear_[at(x, y)] = static_cast<float>(d);
    // As the simulator judges: a disc touching the boundary is in contact; one whose
    // gap to geometry is smaller than its radius too.
    free_[at(x, y)] = d >= radius_ && inWorld(c) ? 1 : 0;
  }
}

std::array<StaticField::Move, 16> StaticField::movesFor(float r) {
  const float d1 = r, d2 = r * 1.41421356f, d5 = r * 2.23606798f;
  // In opposite pairs: move k ^ 1 undoes move k.
  return {{{1, 0, d1},
           {-1, 0, d1},
           {0, 1, d1},
           {0, -1, d1},
           {1, 1, d2},
           {-1, -1, d2},
           {1, -1, d2},
           {-1, 1, d2},
           {2, 1, d5},
           {-2, -1, d5},
           {2, -1, d5},
           {-2, 1, d5},
           {1, 2, d5},
           {-1, -2, d5},
           {-1, 2, d5},
           {1, -2, d5}}};
}

bool StaticField::cellOf(Vec2 p, int& x, int& y) const {
  if (!map_) return false;
  const double fx = (p.x - bounds_.min.x) / res_, fy = (p.y - bounds_.min.y) / res_;
  if (!(fx >= 0 && fy >= 0 && fx <= w_ && fy <= h_)) return false;
  x = std::min(w_ - 1, clampToInt(fx, 0, w_ - 1));
  y = std::min(h_ - 1, clampToInt(fy, 0, h_ - 1));
  return true;
}

double StaticField::clearance(Vec2 p) const {
  if (!map_) return limit_;
  // Bilinear between the four nearest cell centres: the clearance is 1-Lipschitz, so
  // this errs far less than the nearest cell (half a cell's diagonal).
  const double fx = (p.x - bounds_.min.x) / res_ - 0.5, fy = (p.y - bounds_.min.y) / res_ - 0.5;
  if (!(fx >= -0.5 && fy >= -0.5 && fx <= w_ - 0.5 && fy <= h_ - 0.5)) return 0.0;
  const int x0 = std::clamp(cellIndex(fx), 0, w_ - 1), y0 = std::clamp(cellIndex(fy), 0, h_ - 1);
  const int x1 = std::min(x0 + 1, w_ - 1), y1 = std::min(y0 + 1, h_ - 1);
  const double ax = std::clamp(fx - x0, 0.0, 1.0), ay = std::clamp(fy - y0, 0.0, 1.0);
  const double lo = clear_[at(x0, y0)] * (1 - ax) + clear_[at(x1, y0)] * ax;
  const double hi = clear_[at(x0, y1)] * (1 - ax) + clear_[at(x1, y1)] * ax;
  return lo * (1 - ay) + hi * ay;
}

bool StaticField::inWorld(Vec2 p) const {
  const double wall = bounds_.inset(p);
  return radius_ == 0 ? wall >= 0 : wall > radius_;
}

bool StaticField::free(Vec2 p) const {
  if (!map_) return true;
  return inWorld(p) && clearance(p) >= radius_;
}

double StaticField::toGoal(Vec2 p) const {
  int x = 0, y = 0;
  if (!has_goal_ || !cellOf(p, x, y)) return kUnreachable;
  return dist_[at(x, y)];
}

double StaticField::toGoalStatic(Vec2 p) const {
  int x = 0, y = 0;
  if (!has_goal_ || !cellOf(p, x, y)) return kUnreachable;
  return static_dist_[at(x, y)];
}

void StaticField::setGoal(Vec2 goal) {
  if (!map_ || (has_goal_ && goal == goal_)) return;
  has_goal_ = true;
  goal_ = goal;
  rerouted_ = false;
  changed_.clear();
  navigate();
  static_dist_ = dist_;
  startWatch(kUnreachable);
}

bool StaticField::canMove(int x, int y, const Move& m) const {
  const int nx = x + m.dx, ny = y + m.dy;
  if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_ || !open_[at(nx, ny)]) return false;
  if (m.dx == 0 || m.dy == 0) return true;
  // Diagonal and knight moves cut through the cells beside them: those must be free too.
  const int sx = m.dx > 0 ? 1 : -1, sy = m.dy > 0 ? 1 : -1;
  if (std::abs(m.dx) == 1 && std::abs(m.dy) == 1)
    return open_[at(x + sx, y)] && open_[at(x, y + sy)];
  if (std::abs(m.dx) == 2) return open_[at(x + sx, y)] && open_[at(x + sx, y + sy)];
  return open_[at(x, y + sy)] && open_[at(x + sx, y + sy)];
}

bool StaticField::goalCell(std::size_t& i) const {
  int gx = 0, gy = 0;
  if (!cellOf(goal_, gx, gy)) return false;
  i = at(gx, gy);
  return true;
}

void StaticField::navigate() {
  std::fill(dist_.begin(), dist_.end(), std::numeric_limits<float>::infinity());
  std::size_t goal = 0;
  if (!goalCell(goal)) return;  // the goal is outside the world: nothing reaches it
  seeds_.clear();
  dist_[goal] = 0.0f;
  seeds_.push_back({0.0f, static_cast<std::uint32_t>(goal)});
  std::fill(static_parent_.begin(), static_parent_.end(), kNoParent);
  search(static_parent_);
}

void StaticField::search(std::span<std::uint8_t> parent) {
  // Dijkstra with a bucket queue (Dial's): buckets half a cell wide, so a move (at least
  // a cell long) always lands in a later bucket than the cell it leaves, and every cell
  // of a bucket is final when the bucket is reached; a move of at most 2.24 cells lands
  // at most 6 buckets ahead, so a ring of kRing buckets holds all. The seeds join in
  // order of distance. The distances are the fixed point whatever the order within a
  // bucket: the same as a binary heap's.
  std::sort(seeds_.begin(), seeds_.end(), [](const Node& a, const Node& b) { return a.d < b.d; });
  const double per = 2.0 / res_;
  const auto bucketOf = [per](float d) { return static_cast<std::int64_t>(d * per); };
  std::size_t next = 0, queued = 0;
  std::int64_t b = seeds_.empty() ? 0 : bucketOf(seeds_.front().d);
  while (next < seeds_.size() || queued > 0) {
    for (; next < seeds_.size() && bucketOf(seeds_[next].d) == b; ++next) {
      ring_[static_cast<std::size_t>(b % kRing)].push_back(seeds_[next].i);
      ++queued;
    }
    std::vector<std::uint32_t>& bucket = ring_[static_cast<std::size_t>(b % kRing)];
    // By index: the bucket may grow while it is walked (an iterator would not survive).
    for (std::size_t q = 0; q < bucket.size(); ++q) {  // NOLINT(modernize-loop-convert)
      const std::uint32_t i = bucket[q];
      if (bucketOf(dist_[i]) != b) continue;  // since improved (into a later bucket's ring)
      const float d = dist_[i];
      const int x = static_cast<int>(i % static_cast<std::uint32_t>(w_)),
                y = static_cast<int>(i / static_cast<std::uint32_t>(w_));
      for (std::size_t k = 0; k < moves_.size(); ++k) {
        const Move& m = moves_[k];
        if (!canMove(x, y, m)) continue;
        // In a reroute this improves no kept cell: shutting cells makes no way shorter.
        const std::size_t ni = at(x + m.dx, y + m.dy);
        const float nd = d + m.len;
        if (nd < dist_[ni]) {
          dist_[ni] = nd;
          if (!parent.empty()) parent[ni] = static_cast<std::uint8_t>(k);
          ring_[static_cast<std::size_t>(bucketOf(nd) % kRing)].push_back(
              static_cast<std::uint32_t>(ni));
          ++queued;
        }
      }
    }
    queued -= bucket.size();
    bucket.clear();
    if (queued > 0)
      ++b;
    else if (next < seeds_.size())
      b = bucketOf(seeds_[next].d);
  }
  seeds_.clear();
}

void StaticField::reroute() {
  std::size_t goal = 0;
  if (!goalCell(goal)) return;
  // Which cells lose their way: those shut, those whose last move of the static way
  // is no longer open (it cut past a shut cell: within two cells of one), and
  // everything the static way reaches through them (the search tree's branches below).
  const auto lose = [&](std::size_t i) {
    state_[i] = kLost;
    changed_.push_back(static_cast<std::uint32_t>(i));
  };
  const auto xOf = [&](std::size_t i) {
    return static_cast<int>(i % static_cast<std::size_t>(w_));
  };
  const auto yOf = [&](std::size_t i) {
    return static_cast<int>(i / static_cast<std::size_t>(w_));
  };
  for (const std::uint32_t i : shut_)
    if (i != goal && state_[i] != kLost && std::isfinite(static_dist_[i])) lose(i);
  for (const std::uint32_t i : shut_)
    for (int y = std::max(0, yOf(i) - 2); y <= std::min(h_ - 1, yOf(i) + 2); ++y)
      for (int x = std::max(0, xOf(i) - 2); x <= std::min(w_ - 1, xOf(i) + 2); ++x) {
        const std::size_t j = at(x, y);
        const std::uint8_t k = static_parent_[j];
        if (k == kNoParent || state_[j] == kLost) continue;
        if (!canMove(x - moves_[k].dx, y - moves_[k].dy, moves_[k])) lose(j);
      }
  // By index: losing a cell appends to changed_ while it is walked.
  for (std::size_t q = 0; q < changed_.size(); ++q) {  // NOLINT(modernize-loop-convert)
    const std::size_t i = changed_[q];
    for (std::size_t k = 0; k < moves_.size(); ++k) {
      const int x = xOf(i) + moves_[k].dx, y = yOf(i) + moves_[k].dy;
      if (x < 0 || y < 0 || x >= w_ || y >= h_) continue;
      const std::size_t j = at(x, y);
      if (static_parent_[j] == k && state_[j] != kLost) lose(j);
    }
  }
  // Search them again, from the kept cells around them.
  for (const std::uint32_t i : changed_) dist_[i] = std::numeric_limits<float>::infinity();
  seeds_.clear();
  for (const std::uint32_t i : changed_) {
    if (!open_[i]) continue;  // shut
    const int x = xOf(i), y = yOf(i);
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t k = 0; k < moves_.size(); ++k) {
      const Move& m = moves_[k];  // to the neighbour; k ^ 1 leads back
      const int ux = x + m.dx, uy = y + m.dy;
      if (ux < 0 || uy < 0 || ux >= w_ || uy >= h_) continue;
      const std::size_t u = at(ux, uy);
      if (state_[u] == kLost || (!open_[u] && u != goal) || !canMove(ux, uy, moves_[k ^ 1]))
        continue;
      best = std::min(best, dist_[u] + m.len);
    }
    if (std::isfinite(best)) {
      dist_[i] = best;
      seeds_.push_back({best, i});
    }
  }
  search({});
  for (const std::uint32_t i : changed_) state_[i] = kUnknown;
}

void StaticField::restoreStatic() {
  for (const std::uint32_t i : changed_) dist_[i] = static_dist_[i];
  changed_.clear();
}

void StaticField::startWatch(double distance) {
  best_ = distance;
  stalled_ = 0;
}

void StaticField::follow(Vec2 robot, std::span<const ObservedObstacle> seen, int patience,
                         double progress) {
  if (!has_goal_ || patience <= 0) return;
  if (rerouted_ && toGoalStatic(robot) < past_) {
    // Past where the discs were: the static way again (it no longer leads through them).
    restoreStatic();
    rerouted_ = false;
    startWatch(toGoal(robot));
    return;
  }
  const double d = toGoal(robot);
  if (d <= best_ - progress || !std::isfinite(d)) {
    startWatch(d);
    return;
  }
  if (++stalled_ < patience) return;
  // Stalled: shut the cells where the robot's centre would touch a seen disc as it is
  // now, bar the robot's own neighbourhood (it stands there), and find the way round
  // from the static way.
  restoreStatic();
  shut_.clear();
  double past = kUnreachable;
  for (const ObservedObstacle& o : seen) {
    const double reach = radius_ + o.radius;
    const Vec2 lo = (o.position - Vec2{reach, reach} - bounds_.min) / res_;
    const Vec2 hi = (o.position + Vec2{reach, reach} - bounds_.min) / res_;
    if (!(hi.x >= 0 && hi.y >= 0 && lo.x < w_ && lo.y < h_)) continue;  // off the raster (or NaN)
    const int x0 = clampToInt(std::floor(lo.x), 0, w_ - 1),
              x1 = clampToInt(std::floor(hi.x), 0, w_ - 1);
    const int y0 = clampToInt(std::floor(lo.y), 0, h_ - 1),
              y1 = clampToInt(std::floor(hi.y), 0, h_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 c = bounds_.min + Vec2{(x + 0.5) * res_, (y + 0.5) * res_};
        if (distance(c, o.position) >= reach || distance(c, robot) <= radius_ + res_ ||
            !open_[at(x, y)])
          continue;
        open_[at(x, y)] = 0;
        shut_.push_back(static_cast<std::uint32_t>(at(x, y)));
        past = std::min(past, static_cast<double>(static_dist_[at(x, y)]));
      }
  }
  if (std::isfinite(past)) reroute();
  for (const std::uint32_t i : shut_) open_[i] = 1;  // free again for the next reroute
  if (std::isfinite(past) && std::isfinite(toGoal(robot))) {
    rerouted_ = true;
    past_ = past;
    startWatch(toGoal(robot));
    return;
  }
  // Nothing in the way, or no way round it: the static way, and wait.
  restoreStatic();
  rerouted_ = false;
  startWatch(toGoal(robot));
}

bool prepareStaticField(StaticField& field, const PlanningProblem& pr, StaticFieldSpec spec) {
  if (!pr.statics || pr.statics->empty()) {
    field.clear();
    return false;
  }
  if (!field.matches(pr.statics, pr.bounds, pr.robot_radius, spec.resolution, spec.limit))
    field.build(*pr.statics, pr.bounds, pr.robot_radius, spec.resolution, spec.limit);
  if (pr.goal.knowledge == GoalKnowledge::kPosition) field.setGoal(pr.goal.position);
  return true;
}

bool updateStaticField(StaticField& field, const PlanningProblem& pr, StaticFieldSpec spec,
                       int patience) {
  if (!prepareStaticField(field, pr, spec)) return false;
  if (pr.goal.knowledge == GoalKnowledge::kPosition)
    field.follow(pr.robot, pr.obstacles, patience, pr.step());
  return true;
}

Vec2 StaticField::waypoint(Vec2 p, double lookahead) const {
  int x = 0, y = 0;
  if (!has_goal_ || !cellOf(p, x, y) || !std::isfinite(dist_[at(x, y)])) return p;
  Vec2 best = p;
  double walked = 0.0;
  while (walked < lookahead) {
    int bx = x, by = y;
    float bv = dist_[at(x, y)];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
        if (dist_[at(nx, ny)] < bv) {
          bv = dist_[at(nx, ny)];
          bx = nx;
          by = ny;
        }
      }
    if (bx == x && by == y) break;
    walked += (bx != x && by != y) ? res_ * 1.4142135623730951 : res_;
    x = bx;
    y = by;
    // Is it in sight (with a quarter cell to spare, so the straight line does not
    // graze a corner)? The way bends, so the first point out of sight ends the search.
    const Vec2 c = bounds_.min + Vec2{(x + 0.5) * res_, (y + 0.5) * res_};
    const double reach = radius_ + 0.25 * res_;
    if (map_->segmentDistance(p, c, reach) < reach) break;
    best = c;
    if (dist_[at(x, y)] == 0) break;
  }
  return best;
}

std::optional<GoalHeading> guidedHeading(const PlanningProblem& pr, const StaticField& field,
                                         double lookahead) {
  if (!field.built() || !field.hasGoal() || pr.goal.knowledge != GoalKnowledge::kPosition)
    return goalHeading(pr);
  const double way = field.toGoal(pr.robot);
  const Vec2 to_goal = pr.goal.position - pr.robot;
  // In sight of the goal (or off the raster): the goal itself.
  if (!std::isfinite(way) || norm(to_goal) <= lookahead ||
      pr.statics->segmentDistance(pr.robot, pr.goal.position, pr.robot_radius) >= pr.robot_radius)
    return goalHeading(pr);
  const Vec2 d = field.waypoint(pr.robot, lookahead) - pr.robot;
  const double n = norm(d);
  if (n == 0) return goalHeading(pr);
  return GoalHeading{d / n, way};
}

double staticTimeToContact(const StaticMap& map, Vec2 p, Vec2 v, double reach, double horizon) {
  if (map.distance(p, reach) < reach) return 0.0;
  if (map.segmentDistance(p, p + v * horizon, reach) >= reach)
    return std::numeric_limits<double>::infinity();
  double lo = 0.0, hi = horizon;  // free at lo, touching by hi
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (map.segmentDistance(p, p + v * mid, reach) < reach)
      hi = mid;
    else
      lo = mid;
  }
  return lo;
}

}  // namespace gaplan
