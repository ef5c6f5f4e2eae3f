#include "gaplan/costmap/local_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gaplan/geometry/numeric.hpp"

namespace gaplan {
namespace {
constexpr double kSqrt2 = 1.4142135623730951;
}

double discGrowth(const CostMapParams& params, const AxisCovariance& c, double speed, double ahead,
                  double fixed, double resolution) {
  // The fixed rate is the floor; an uncertain estimate grows by its sigmas, up to the cap.
  const double sigmas = params.uncertainty_sigmas * predictedSigma(c, ahead) / resolution;
  double grow = std::max(fixed, std::min(params.uncertainty_cap, sigmas));
  // A velocity not known (its sigma over twice its estimate: a track just born, or
  // lost): the disc it can reach.
  if (params.reach_time > 0.0 && c.vv > 0.0 && c.vv > 4.0 * speed * speed)
    grow = std::max(grow, std::sqrt(c.vv) * std::min(ahead, params.reach_time) / resolution);
  return grow;
}

MapShape mapShape(const CostMapParams& params, double step, double sensor_range) {
  MapShape m;
  m.resolution = params.resolution > 0 ? params.resolution : step;
  // In double first: a resolution far below the sensor range must not overflow int.
  m.size = params.size > 0
               ? params.size
               : 2 * clampToInt(std::ceil(sensor_range / m.resolution - 1e-9), 2, 500) + 1;
  m.layers =
      params.fitness == Fitness::kPaper ? 1 : (params.layers > 0 ? params.layers : m.size / 2 + 2);
  return m;
}

Cell LocalMap::toCell(Vec2 p) const {
  const Vec2 q = (p - origin_) / res_;
  return {cellRound(q.x), cellRound(q.y)};
}

void LocalMap::build(const PlanningProblem& pr, const CostMapParams& params,
                     const StaticField* field) {
  p_ = params;
  setShape(pr);
  const bool knows_goal = pr.goal.knowledge == GoalKnowledge::kPosition;
  goal_ = pr.goal.position;
  goal_cell_.reset();
  if (knows_goal) {
    const Cell g = toCell(goal_);
    if (inside(g)) goal_cell_ = g;
  }
  clipDestinations(pr.bounds, pr.robot_radius, knows_goal);
  writeWalls(pr.bounds, pr.robot_radius);
  path_term_ = knows_goal && params.path_weight > 0;
  if (path_term_) addPathTerm();  // after the walls: writeWalls copies rows
  writeEndCosts(pr.goal);

  field_ = field && field->built() ? field : nullptr;
  if (field_)
    applyStatic(*field, knows_goal && field->hasGoal());
  else {
    static_.clear();
    nav_.clear();
  }
  if (!pr.static_points.empty()) applyStaticPoints(pr.static_points);
  updateBestEnd();
  predictBounces(pr);
  fillLayers(pr.obstacles);
}

void LocalMap::predictBounces(const PlanningProblem& pr) {
  bounce_corners_.clear();
  bounce_spans_.clear();
  if (!p_.bounce_prediction || !pr.hasStatics() || layers_ < 2) return;
  // As far as the layers see, and a layer more (a rollout's last cycles).
  const double horizon = layers_ * dt_ * steps_per_layer_;
  for (const auto& o : pr.obstacles) {
    const std::size_t first = bounce_corners_.size();
    // One bounce (three corners: the start, the bounce, the end), then straight on, in a
    // few hundred substeps (a fifth of the disc each) at most. A second reflection of an
    // estimated velocity is mostly wrong: on the tune seeds of clutter-dynamic as a noisy
    // unicycle up to six bounces had 136 contact episodes and one 109 (straight, 123),
    // and with exact sensing 16 and 13 (straight, 80) (docs/tuning-log.md).
    bouncePath(o.position, o.velocity, o.radius, *pr.statics, nullptr, horizon, 512, 3,
               bounce_corners_);
    bounce_spans_.emplace_back(first, bounce_corners_.size());
  }
}

void LocalMap::setShape(const PlanningProblem& pr) {
  const double step = pr.step();
  const MapShape shape = mapShape(p_, step, pr.sensor_range);
  res_ = shape.resolution;
  steps_per_cell_ = res_ / step;
  dt_ = pr.time_step;
  robot_radius_ = pr.robot_radius;
  size_ = shape.size;
  half_ = size_ / 2;
  layers_ = shape.layers;
  steps_per_layer_ =
      layers_ > 1 && p_.horizon > 0 ? std::max(1.0, p_.horizon / (dt_ * (layers_ - 1))) : 1.0;
  layers_per_cell_ = steps_per_cell_ / steps_per_layer_;
  origin_ = pr.robot - Vec2{half_ * res_, half_ * res_};
  const std::size_t plane = static_cast<std::size_t>(size_) * size_;
  base_.resize(plane);
  end_.resize(plane);
  cost_.resize(plane * layers_);
  window_.resize(static_cast<std::size_t>(layers_));
}

void LocalMap::clipDestinations(const Bounds& b, double r, bool knows_goal) {
  if (knows_goal) {
    // The paper's destinations: the map's own border (cells past a wall cost as walls).
    // Clipping here measurably hurt the snapshot planners: ends next to a wall are
    // short paths whose straight-line remainder skips every obstacle on the way.
    lo_ = {0, 0};
    hi_ = {size_ - 1, size_ - 1};
    return;
  }
  // Bearing or nothing known: the stand-in target may lie past a wall (a goal in a
  // corner), so the destinations are the border of the part inside the world.
  auto first = [&](double lo, double o) { return cellIndex(std::ceil((lo - o) / res_ - 1e-9)); };
  auto last = [&](double hi, double o) { return cellIndex(std::floor((hi - o) / res_ + 1e-9)); };
  lo_ = {std::clamp(first(b.min.x + r, origin_.x), 0, half_),
         std::clamp(first(b.min.y + r, origin_.y), 0, half_)};
  hi_ = {std::clamp(last(b.max.x - r, origin_.x), half_, size_ - 1),
         std::clamp(last(b.max.y - r, origin_.y), half_, size_ - 1)};
}

void LocalMap::writeWalls(const Bounds& b, double r) {
  // Walls: cells where the robot's centre may not be. The rest is a rectangle.
  // Whether a cell is a wall depends on its row's and its column's world coordinate
  // (toWorld's origin + index * resolution) alone: every row inside the bounds is the
  // first such row again, copied, and the end costs are written where they are stored.
  // Tested per cell, this loop over S^2 cells was 9 % of a GA cycle's instructions.
  const float wall = static_cast<float>(p_.obstacle_cost);
  const double x_lo = b.min.x + r, x_hi = b.max.x - r, y_lo = b.min.y + r, y_hi = b.max.y - r;
  inner_ = {{x_lo, y_lo}, {x_hi, y_hi}};
  const float* inner = nullptr;  // the first row inside the bounds, once written
  for (int y = 0; y < size_; ++y) {
    const double wy = origin_.y + y * res_;
    float* row = base_.data() + static_cast<std::size_t>(y) * size_;
    if (wy < y_lo || wy > y_hi) {
      std::fill(row, row + size_, wall);
    } else if (inner) {
      std::copy(inner, inner + size_, row);
    } else {
      for (int x = 0; x < size_; ++x) {
        const double wx = origin_.x + x * res_;
        row[x] = (wx < x_lo || wx > x_hi) ? wall : 0.0f;
      }
      inner = row;
    }
  }
}

void LocalMap::addPathTerm() {
  for (int y = 0; y < size_; ++y)
    for (int x = 0; x < size_; ++x)
      base_[static_cast<std::size_t>(y) * size_ + x] +=
          static_cast<float>(p_.path_weight * distance(toWorld({x, y}), goal_) / res_);
}

void LocalMap::writeEndCosts(const GoalInfo& goal) {
  std::fill(end_.begin(), end_.end(), 0.0f);
  if (goal.knowledge == GoalKnowledge::kBearing) {
    // Only the direction is known: reward progress along it, measured as the distance
    // to a stand-in goal twice the map's reach ahead (not the real distance, which is
    // unknown). Straight ahead this is half - progress; unlike the progress alone it
    // also ranks border cells of equal progress, so bestEnd() lies on the bearing
    // (with progress alone every cell of a side tied and bestEnd() was a corner).
    const double ahead = 2.0 * half_;
    for (int y = 0; y < size_; ++y)
      for (int x = 0; x < size_; ++x) {
        const Vec2 d = Vec2{double(x - half_), double(y - half_)};
        end_[static_cast<std::size_t>(y) * size_ + x] = static_cast<float>(
            p_.border_weight * (half_ - ahead + distance(d, goal.bearing * ahead)));
      }
  }
  const bool knows_goal = goal.knowledge == GoalKnowledge::kPosition;
  if (knows_goal) {
    // The border's straight-line end costs; the interior's are computed when read
    // (endCost).
    auto border = [&](int x, int y) {
      end_[static_cast<std::size_t>(y) * size_ + x] =
          static_cast<float>(p_.border_weight * distance(toWorld({x, y}), goal_) / res_);
    };
    for (int x = 0; x < size_; ++x) {
      border(x, 0);
      border(x, size_ - 1);
    }
    for (int y = 1; y + 1 < size_; ++y) {
      border(0, y);
      border(size_ - 1, y);
    }
  }
  if (goal_cell_) end_[static_cast<std::size_t>(goal_cell_->y) * size_ + goal_cell_->x] = 0.0f;
  end_full_ = !knows_goal;
}

void LocalMap::fillLayers(std::span<const ObservedObstacle> obstacles) {
  const std::size_t plane = static_cast<std::size_t>(size_) * size_;
  for (int l = 0; l < layers_; ++l) {
    // A path reaches layer l only l steps out, so the cells of layer l > 0 lie within
    // Chebyshev distance l (in steps) of the centre: only those are filled. Layer 0,
    // the snapshot, is filled whole (pictures and the A* baseline read it), and so is
    // the last layer, which every cell further along the path reads.
    int h = half_;
    if (l > 0 && l < layers_ - 1)
      h = clampToInt(std::ceil((l + 0.5) * steps_per_layer_ / steps_per_cell_) + 1, 0, half_);
    window_[l] = h;
    const std::size_t off = plane * static_cast<std::size_t>(l);
    for (int y = half_ - h; y <= half_ + h; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * size_;
      std::copy(base_.begin() + static_cast<std::ptrdiff_t>(row + half_ - h),
                base_.begin() + static_cast<std::ptrdiff_t>(row + half_ + h + 1),
                cost_.begin() + static_cast<std::ptrdiff_t>(off + row + half_ - h));
    }
    const double ahead = l * dt_ * steps_per_layer_;  // seconds of prediction for this layer
    // Past the horizon (the last layer) obstacles are predicted too poorly to plan
    // around: only walls and Path(p) count there, unless asked otherwise.
    if (l == layers_ - 1 && layers_ > 1 && !p_.beyond_horizon) continue;
    const double fixed = p_.prediction_growth * l * steps_per_layer_;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const ObservedObstacle& o = obstacles[i];
      Vec2 v;
      const Vec2 at = predictedAt(i, o.position, o.velocity, ahead, &v);
      addObstacle(l, at, v, o.radius,
                  discGrowth(p_, o.covariance, norm(o.velocity), ahead, fixed, res_));
    }
  }
}

void LocalMap::applyStatic(const StaticField& field, bool nav) {
  const std::size_t plane = static_cast<std::size_t>(size_) * size_;
  static_.assign(plane, 0);
  if (nav) {
    nav_.resize(plane);
    end_full_ = true;  // the way round, written for every cell below
  } else {
    nav_.clear();
  }
  const double r = robot_radius_;
  const double lethal = r + p_.inflation * res_;
  const double soft = p_.static_inflation * res_;
  const float wall = static_cast<float>(p_.obstacle_cost);
  // The clearance is 1-Lipschitz, so no point of a cell is clearer than its centre by
  // more than half the cell's diagonal: a cell whose centre is closer than that to
  // touching is blocked for sure (lethal). One nearer to free than that is tight: a gap
  // narrower than a cell may pass through it (the field is finer than the map), so it
  // costs tight_cost, and the safety filter keeps the executed step exact.
  const double blocked = r - 0.7072 * res_;
  for (int y = 0; y < size_; ++y)
    for (int x = 0; x < size_; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * size_ + x;
      const Vec2 w = toWorld({x, y});
      const double clr = field.clearance(w);
      if (clr < blocked || !field.inWorld(w)) {
        static_[i] = 1;
        if (base_[i] < wall) base_[i] += wall;
      } else if (clr < lethal) {
        base_[i] += static_cast<float>(p_.tight_cost);
      } else if (soft > 0 && clr < lethal + soft) {
        const double f = 1.0 - (clr - lethal) / soft;
        base_[i] += static_cast<float>(p_.static_cost * f * f);
      }
      if (!nav) continue;
      // The border penalty: the way round instead of the straight line. Cells the
      // goal cannot be reached from keep a penalty above every reachable one.
      const double g = field.toGoal(w);
      nav_[i] = static_cast<float>(std::isfinite(g) ? g / res_ : 1e7);
      end_[i] = static_cast<float>(p_.border_weight * nav_[i]);
    }
  if (goal_cell_) end_[static_cast<std::size_t>(goal_cell_->y) * size_ + goal_cell_->x] = 0.0f;
}

double LocalMap::staticCostAt(Vec2 p) const {
  const Cell c = toCell(p);
  const double wall = p_.obstacle_cost;
  if (!inside(c) || !inner_.contains(p)) return wall;
  const std::size_t i = static_cast<std::size_t>(c.y) * size_ + c.x;
  if (!static_.empty() && static_[i] == 2) return wall;
  double cost = path_term_ ? p_.path_weight * distance(p, goal_) / res_ : 0.0;
  if (!field_) return cost;
  // applyStatic's classes, at p itself.
  const double clr = field_->clearance(p);
  const double lethal = robot_radius_ + p_.inflation * res_;
  const double soft = p_.static_inflation * res_;
  // The field's clearance is interpolated between its raster's centres, within half a
  // raster cell's diagonal of the truth: nearer than that to touching is contact for
  // sure, and from there to the inflation band it may be (tight, as applyStatic's class
  // of the same name), which the safety filter's exact check settles.
  const double blocked = robot_radius_ - 0.7072 * 0.5 * field_->resolution();
  if (clr < blocked || !field_->inWorld(p)) return cost + wall;
  if (clr < lethal) return cost + p_.tight_cost;
  if (soft > 0 && clr < lethal + soft) {
    const double f = 1.0 - (clr - lethal) / soft;
    cost += p_.static_cost * f * f;
  }
  return cost;
}

void LocalMap::applyStaticPoints(std::span<const Vec2> points) {
  const std::size_t plane = static_cast<std::size_t>(size_) * size_;
  if (static_.size() != plane) static_.assign(plane, 0);
  const float wall = static_cast<float>(p_.obstacle_cost);
  // A cell is lethal when its centre lies within rc of a point: addObstacle's disc for a
  // radius of 0 (robot radius plus inflation, in cells).
  const double rc = robot_radius_ / res_ + p_.inflation;
  const double rc2 = rc * rc;
  for (const Vec2 p : points) {
    const Vec2 q = (p - origin_) / res_;
    const int x0 = clampToInt(std::floor(q.x - rc), 0, size_);
    const int x1 = clampToInt(std::ceil(q.x + rc), -1, size_ - 1);
    const int y0 = clampToInt(std::floor(q.y - rc), 0, size_);
    const int y1 = clampToInt(std::ceil(q.y + rc), -1, size_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - q.x, dy = y - q.y;
        if (dx * dx + dy * dy >= rc2) continue;
        const std::size_t i = static_cast<std::size_t>(y) * size_ + x;
        if (static_[i]) continue;
        static_[i] = 2;
        if (base_[i] < wall) base_[i] += wall;
      }
  }
}

bool LocalMap::descentPath(std::vector<Cell>& out) const {
  out.clear();
  Cell c = centre();
  out.push_back(c);
  if (nav_.empty()) return false;
  auto navAt = [&](Cell q) { return nav_[static_cast<std::size_t>(q.y) * size_ + q.x]; };
  const std::size_t cap = static_cast<std::size_t>(4 * size_);
  while (out.size() < cap && !isBorder(c) && !(goal_cell_ && c == *goal_cell_)) {
    Cell best = c;
    float best_v = navAt(c);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell q{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !inside(q) || staticLethal(q)) continue;
        // A diagonal between two lethal cells would cut a corner.
        if (dx != 0 && dy != 0 && staticLethal({c.x + dx, c.y}) && staticLethal({c.x, c.y + dy}))
          continue;
        const float v = navAt(q);
        if (v < best_v) {
          best_v = v;
          best = q;
        }
      }
    if (best == c) break;
    c = best;
    out.push_back(c);
  }
  return out.size() >= 2;
}

float LocalMap::straightEndCost(Cell c) const {
  return static_cast<float>(p_.border_weight * distance(toWorld(c), goal_) / res_);
}

void LocalMap::fillEndCosts() {
  for (int y = 1; y + 1 < size_; ++y)
    for (int x = 1; x + 1 < size_; ++x) {
      const Cell c{x, y};
      if (!(goal_cell_ && c == *goal_cell_))
        end_[static_cast<std::size_t>(y) * size_ + x] = straightEndCost(c);
    }
  end_full_ = true;
}

int LocalMap::borderCount() const {
  const int w = hi_.x - lo_.x, h = hi_.y - lo_.y;
  if (w == 0 || h == 0) return (w + 1) * (h + 1);  // a line (or the centre alone)
  return 2 * (w + h);
}

Cell LocalMap::borderCell(int k) const {
  const int w = hi_.x - lo_.x, h = hi_.y - lo_.y;
  if (w == 0) return {lo_.x, lo_.y + k};
  if (h == 0) return {lo_.x + k, lo_.y};
  // Anticlockwise from the low corner: bottom, right, top, left.
  if (k < w) return {lo_.x + k, lo_.y};
  k -= w;
  if (k < h) return {hi_.x, lo_.y + k};
  k -= h;
  if (k < w) return {hi_.x - k, hi_.y};
  k -= w;
  return {lo_.x, hi_.y - k};
}

void LocalMap::updateBestEnd() {
  best_end_ = goal_cell_.value_or(borderCell(0));
  if (goal_cell_) return;
  float best = std::numeric_limits<float>::infinity();
  const int n = borderCount();
  for (int k = 0; k < n; ++k) {
    const Cell c = borderCell(k);
    const float e = endCost(c) + base_[static_cast<std::size_t>(c.y) * size_ + c.x];
    if (e < best) {
      best = e;
      best_end_ = c;
    }
  }
}

void LocalMap::addObstacle(int layer, Vec2 centre, Vec2 velocity, double radius, double growth) {
  const Vec2 q = (centre - origin_) / res_;
  const double rc = (radius + robot_radius_) / res_ + p_.inflation + growth;
  const int lo = half_ - window_[layer], hi = half_ + window_[layer];
  float* plane = cost_.data() + static_cast<std::size_t>(layer) * size_ * size_;
  if (p_.gauss_height <= 0.0) {
    // No Gaussian (the default): only the disc's cells change, so loop over its rows'
    // spans instead of the 3-sigma box (4x fewer cells at table1's sizes, and no exp).
    // Each span is widened by a cell and every cell still passes the exact test below,
    // so rounding in the span's sqrt cannot change which cells are inside.
    const float inside = static_cast<float>(p_.obstacle_cost + p_.gauss_height);
    const double r2_lo = rc * rc * (1.0 - 1e-12), r2_hi = rc * rc * (1.0 + 1e-12);
    const int y0 = clampToInt(std::floor(q.y - rc), lo, hi + 1);
    const int y1 = clampToInt(std::ceil(q.y + rc), lo - 1, hi);
    for (int y = y0; y <= y1; ++y) {
      const double dy = y - q.y;
      const double h2 = rc * rc - dy * dy;
      if (h2 < 0.0) continue;
      const double h = std::sqrt(h2);
      const int x0 = clampToInt(std::floor(q.x - h) - 1.0, lo, hi + 1);
      const int x1 = clampToInt(std::ceil(q.x + h) + 1.0, lo - 1, hi);
      float* row = plane + static_cast<std::size_t>(y) * size_;
      for (int x = x0; x <= x1; ++x) {
        // The test is the box loop's (hypot < rc); squared distances settle every cell
        // but those within 1e-12 of the edge, which go through hypot as before.
        const double dx = x - q.x, d2 = dx * dx + dy * dy;
        const bool in = d2 < r2_lo || (d2 <= r2_hi && norm(Vec2{dx, dy}) < rc);
        if (in) row[x] += inside;
      }
    }
    return;
  }
  const Vec2 vc = velocity * (dt_ / res_);  // cells per step
  const double speed = norm(vc);
  const Vec2 dir = speed > 1e-12 ? vc / speed : Vec2{1.0, 0.0};
  const double sig = p_.gauss_sigma;
  const double sig_ahead = p_.gauss_sigma + p_.gauss_lookahead * speed;
  // The Gaussian is cut at 3 sigma: a rectangle in the obstacle's frame, from 3 sigma
  // behind to 3 sigma_ahead in front and 3 sigma to each side (plus the disc).
  const double back = rc + 3.0 * sig, front = rc + 3.0 * sig_ahead, side = rc + 3.0 * sig;
  const Vec2 perp{-dir.y, dir.x};
  Vec2 bl{INFINITY, INFINITY}, bh{-INFINITY, -INFINITY};
  for (const double u : {-back, front}) {
    for (const double w : {-side, side}) {
      const Vec2 c = q + dir * u + perp * w;
      bl = {std::min(bl.x, c.x), std::min(bl.y, c.y)};
      bh = {std::max(bh.x, c.x), std::max(bh.y, c.y)};
    }
  }
  const int x0 = clampToInt(std::floor(bl.x), lo, hi + 1);
  const int x1 = clampToInt(std::ceil(bh.x), lo - 1, hi);
  const int y0 = clampToInt(std::floor(bl.y), lo, hi + 1);
  const int y1 = clampToInt(std::ceil(bh.y), lo - 1, hi);
  if (x0 > x1 || y0 > y1) return;
  const double inv_side = 1.0 / (2.0 * sig * sig);
  const double inv_ahead = 1.0 / (2.0 * sig_ahead * sig_ahead);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Vec2 d{x - q.x, y - q.y};
      const double dist = norm(d);
      double c;
      if (dist < rc) {
        c = p_.obstacle_cost + p_.gauss_height;
      } else {
        // The Gaussian starts at the grown disc's edge, stretched along the motion.
        const double rho = dist - rc;
        const Vec2 e = d * (rho / dist);
        const double u = dot(e, dir), w = cross(dir, e);
        const double z = u * u * (u > 0 ? inv_ahead : inv_side) + w * w * inv_side;
        if (z > 4.5) continue;  // beyond 3 sigma
        c = p_.gauss_height * std::exp(-z);
      }
      plane[static_cast<std::size_t>(y) * size_ + x] += static_cast<float>(c);
    }
  }
}

double LocalMap::pathCost(const std::vector<Cell>& path, int delay) const {
  double total = 0.0;
  const Cell start = path.front();
  // Waiting in the start cell costs time, and whatever comes by meanwhile.
  for (int w = 1; w <= delay; ++w)
    total += p_.step_cost + cost(layerAt(w / steps_per_cell_), start);
  double arc = delay / steps_per_cell_;
  const std::size_t n = path.size();
  const int last = layers_ - 1;
  const bool has_goal = goal_cell_.has_value();
  const Cell goal = goal_cell_.value_or(Cell{-1, -1});
  std::size_t k = 1;
  // While the path is inside the layered horizon, each cell's layer follows its arc;
  // once the arc reaches the last layer it stays there (the arc only grows), so the
  // rest reads one plane with no layer arithmetic. Same sums in the same order.
  for (; k < n; ++k) {
    const Cell a = path[k - 1], c = path[k];
    const double d = (a.x != c.x && a.y != c.y) ? kSqrt2 : 1.0;
    arc += d;
    const int layer = layerAt(arc);
    total += p_.step_cost * d + cost(layer, c);
    if (has_goal && c == goal) return total;
    if (layer == last) {
      ++k;
      break;
    }
  }
  const float* plane = cost_.data() + static_cast<std::size_t>(last) * size_ * size_;
  for (; k < n; ++k) {
    const Cell a = path[k - 1], c = path[k];
    const double d = (a.x != c.x && a.y != c.y) ? kSqrt2 : 1.0;
    total += p_.step_cost * d + plane[static_cast<std::size_t>(c.y) * size_ + c.x];
    if (has_goal && c == goal) return total;
  }
  return total + endCost(path[n - 1]);
}

std::size_t LocalMap::effectiveLength(const std::vector<Cell>& path) const {
  if (goal_cell_) {
    for (std::size_t k = 1; k < path.size(); ++k)
      if (path[k] == *goal_cell_) return k + 1;
  }
  return path.size();
}

}  // namespace gaplan
