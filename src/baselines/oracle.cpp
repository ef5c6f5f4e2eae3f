#include "gaplan/baselines/oracle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "gaplan/geometry/sweep.hpp"
#include "gaplan/planning/pursuit.hpp"
#include "gaplan/world/contact.hpp"

namespace gaplan {
namespace {

// A min-heap on (contacts, f, distance left, node): fewest contacts first, then the
// A* order, then the state nearest the goal; the node index makes it total.
struct OpenGreater {
  template <class T>
  bool operator()(const T& a, const T& b) const {
    if (a.contacts != b.contacts) return a.contacts > b.contacts;
    if (a.f != b.f) return a.f > b.f;
    if (a.left != b.left) return a.left > b.left;
    return a.node > b.node;
  }
};

// Static geometry is never worth touching: a search does not take a move that touches
// it, unless the robot already touches it where the move starts (so that it can get out).
struct StaticGuard {
  const StaticMap* map;  // null: no static geometry
  double reach;          // the robot's radius and the margin
  bool touches(double gap) const { return gap < reach || (reach == 0 && gap == 0); }
  bool touchesAt(Vec2 p) const { return touches(map->distance(p, reach + 1.0)); }
  bool touchesOn(Vec2 p, Vec2 q) const { return touches(map->segmentDistance(p, q, reach + 1.0)); }
};

// Whether the robot's disc at p stays inside the bounds.
bool insideBounds(const Bounds& b, double r, Vec2 p) {
  return p.x >= b.min.x + r && p.x <= b.max.x - r && p.y >= b.min.y + r && p.y <= b.max.y - r;
}

std::uint64_t hashKey(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  return k;
}

// The per-cycle grid of obstacles: cells of at least `reach` (a move only touches
// obstacles in its own cell and the 8 around it), coarsened until a cycle has at most
// max(16384, 2 x obstacles) cells and at most 4096 a side, so an empty or a sparse
// huge world costs no more than its obstacles (coarser cells hold more candidates;
// every candidate is checked exactly, so the answer is the same).
struct GridShape {
  double cell = 1.0;
  int gx = 1, gy = 1;
};
GridShape gridShape(Vec2 size, double reach, std::size_t obstacles) {
  const double cap = std::max(16384.0, 2.0 * static_cast<double>(obstacles));
  GridShape g;
  g.cell = std::max(1e-6, reach);
  for (;;) {
    const double nx = std::ceil(size.x / g.cell) + 1, ny = std::ceil(size.y / g.cell) + 1;
    if (nx <= 4096 && ny <= 4096 && nx * ny <= cap) {
      g.gx = static_cast<int>(nx);
      g.gy = static_cast<int>(ny);
      return g;
    }
    g.cell *= std::max({1.01, nx / 4096, ny / 4096, std::sqrt(nx * ny / cap)});
  }
}

// How far an obstacle that can touch a move starts from the robot.
double moveReach(double step, double robot_radius, double rmax, double margin, double vmax,
                 double dt) {
  return step + robot_radius + rmax + margin + vmax * dt;
}

// Closed-set slots at most: the table doubles when half full, from 2^16.
// The search's closed set: a grid of `pitch` over the world, per cycle from k0; a key
// is never 0 (the hash table's empty slot).
struct ClosedGrid {
  ClosedGrid(const Bounds& bounds, double cell_pitch, int first_cycle)
      : b(bounds),
        pitch(cell_pitch),
        k0(first_cycle),
        nx(static_cast<std::uint64_t>(std::ceil(bounds.size().x / cell_pitch)) + 2),
        ny(static_cast<std::uint64_t>(std::ceil(bounds.size().y / cell_pitch)) + 2) {}
  std::uint64_t key(Vec2 p, int k) const {
    const auto ix = static_cast<std::uint64_t>(std::max(0.0, std::floor((p.x - b.min.x) / pitch)));
    const auto iy = static_cast<std::uint64_t>(std::max(0.0, std::floor((p.y - b.min.y) / pitch)));
    return ((static_cast<std::uint64_t>(k - k0) * ny + std::min(iy, ny - 1)) * nx +
            std::min(ix, nx - 1)) +
           1;
  }
  Bounds b;
  double pitch;
  int k0;
  std::uint64_t nx, ny;
};

double tableSlots(int max_nodes) {
  return static_cast<double>(std::max<std::uint64_t>(
      1 << 16, std::bit_ceil(2 * (static_cast<std::uint64_t>(max_nodes) + 1))));
}

}  // namespace

namespace {
using O = OracleParams;
// clang-format off
const ParamTable<OracleParams> kTable{
  numberParam<O>("resolution", [](O& p) -> double& { return p.resolution; }, 0.01, 1, "steps",
                 "pitch of the closed-set grid; finer keeps more distinct paths and costs more nodes"),
  intParam<O>("directions", [](O& p) -> int& { return p.directions; }, 4, 256, "",
              "move directions, evenly spaced; cost linear per node"),
  numberParam<O>("margin", [](O& p) -> double& { return p.margin; }, 0, 10, "world units",
                 "clearance kept beyond contact"),
  intParam<O>("max_nodes", [](O& p) -> int& { return p.max_nodes; }, 1000, 50000000, "",
              "search budget: the most states kept over the run, at most 128 bytes each"),
  intParam<O>("horizon", [](O& p) -> int& { return p.horizon; }, 0, 100000, "cycles",
              "cycles searched ahead; 0: up to the scenario's max_steps"),
};
// clang-format on
}  // namespace

const ParamTable<OracleParams>& oracleParamTable() { return kTable; }

std::string OracleParams::validate() const { return validateParams(kTable, *this); }

std::string applyOracleParams(const ParamSet& set, OracleParams& p) {
  return applyParams(kTable, set, p, "oracle");
}

Need oracleNeed(const OracleParams& p, const ProblemShape& s) {
  // Cycles searched at most: from cycle 0 to the horizon or the run's end.
  const double layers = (p.horizon > 0 ? std::min(s.max_steps, p.horizon) : s.max_steps) + 1.0;
  const double n = static_cast<double>(s.obstacles);
  const GridShape g = gridShape(s.bounds.size(),
                                moveReach(s.step(), s.robot_radius, s.max_obstacle_radius, p.margin,
                                          s.max_obstacle_speed, s.time_step),
                                s.obstacles);
  const double plane = static_cast<double>(g.gx) * g.gy;
  // Per cycle and obstacle: a position, a flag and a grid entry; per cycle and cell two
  // offsets (start and cursor); per node a node and an open item (both reserved), and
  // closed-set slots of a key and a count (the old table and the new while it grows).
  const double layer_bytes = layers * n * (sizeof(Vec2) + 1 + 4) + layers * plane * 8 + n * 4;
  const double search_bytes = p.max_nodes * (32.0 + 24.0) + 1.5 * tableSlots(p.max_nodes) * 12;
  Need need;
  need.bytes = layer_bytes + search_bytes;
  need.path_points = layers;
  need.what = layer_bytes >= search_bytes
                  ? fmt::format(
                        "{} cycles x {} obstacles and a grid of {} x {} cells per cycle "
                        "({}; set its horizon to search fewer cycles)",
                        layers, s.obstacles, g.gx, g.gy, bytesText(layer_bytes))
                  : fmt::format("max_nodes {} ({})", p.max_nodes, bytesText(search_bytes));
  return need;
}

OraclePlanner::OraclePlanner(WorldTruth knowledge, OracleParams params)
    : know_(std::move(knowledge)), params_(params) {
  for (std::size_t i = 0; i < know_.obstacles.size(); ++i) {
    const Obstacle& o = know_.obstacles[i];
    vmax_obstacles_ = std::max(vmax_obstacles_, maxSpeed(o));
    rmax_ = std::max(rmax_, o.radius);
    if (o.tracked()) tracked_.push_back(static_cast<std::uint32_t>(i));
  }
}

void OraclePlanner::reset(std::uint64_t) {
  path_.clear();
  commands_.clear();
  path_start_ = -1;
  reaches_goal_ = false;
  plan_contacts_ = 0;
  searches_ = 0;
  run_nodes_ = 0;
  layers_ = 0;
  field_.clear();
}

int OraclePlanner::lowerBound(Vec2 p, double step) const {
  double left = distance(p, know_.goal) - know_.goal_tolerance;
  // Among static geometry the way round is longer; the raster's distance errs by up
  // to 2.7 % and a cell at either end, so it is shrunk by those to stay a lower bound.
  if (field_.hasGoal()) {
    const double way = field_.toGoal(p);
    if (std::isfinite(way))
      left = std::max(left, way / 1.03 - 2.0 * field_.resolution() - know_.goal_tolerance);
  }
  return left <= 0 ? 0 : static_cast<int>(std::ceil(left / step - 1e-9));
}

void OraclePlanner::prepareLayers(int k0, int k1, double step, double robot_radius) {
  const std::size_t n = know_.obstacles.size();
  layer_k0_ = k0;
  layers_ = k1 - k0 + 1;
  const std::size_t cells = static_cast<std::size_t>(layers_) * n;
  pos_.resize(cells);
  exact_.resize(cells);
  for (int l = 0; l < layers_; ++l) {
    const double t = (k0 + l) * dt_;
    for (std::size_t i = 0; i < n; ++i) {
      const Obstacle& o = know_.obstacles[i];
      const std::size_t at = static_cast<std::size_t>(l) * n + i;
      if (o.tracked()) {
        pos_[at] = Vec2{std::numeric_limits<double>::quiet_NaN(), 0.0};
        exact_[at] = 1;
        continue;
      }
      pos_[at] = stateAt(o, know_.world, t)->p;
      breaks_.clear();
      appendBreakpoints(o, know_.world, t, t + dt_, breaks_);
      exact_[at] = breaks_.empty() ? 0 : 1;
    }
  }
  // A move can only touch an obstacle that starts its cycle within this of the
  // robot, so a grid of this pitch needs the robot's cell and its 8 neighbours.
  const Bounds& b = know_.world.bounds;
  const GridShape g = gridShape(
      b.size(), moveReach(step, robot_radius, rmax_, params_.margin, vmax_obstacles_, dt_), n);
  grid_cell_ = g.cell;
  grid_origin_ = b.min;
  gx_ = g.gx;
  gy_ = g.gy;
  const std::size_t plane = static_cast<std::size_t>(gx_) * gy_;
  grid_start_.assign(plane * layers_ + 1, 0);
  grid_items_.resize(cells);
  auto cellOf = [&](Vec2 p) {
    const int cx =
        std::clamp(static_cast<int>(std::floor((p.x - grid_origin_.x) / grid_cell_)), 0, gx_ - 1);
    const int cy =
        std::clamp(static_cast<int>(std::floor((p.y - grid_origin_.y) / grid_cell_)), 0, gy_ - 1);
    return static_cast<std::size_t>(cy) * gx_ + cx;
  };
  for (int l = 0; l < layers_; ++l)
    for (std::size_t i = 0; i < n; ++i)
      if (!know_.obstacles[i].tracked()) ++grid_start_[plane * l + cellOf(pos_[l * n + i]) + 1];
  for (std::size_t c = 1; c < grid_start_.size(); ++c) grid_start_[c] += grid_start_[c - 1];
  grid_cursor_.assign(grid_start_.begin(), grid_start_.end() - 1);
  for (int l = 0; l < layers_; ++l)
    for (std::size_t i = 0; i < n; ++i)
      if (!know_.obstacles[i].tracked())
        grid_items_[grid_cursor_[plane * l + cellOf(pos_[l * n + i])]++] =
            static_cast<std::uint32_t>(i);
}

// Every obstacle of the cycle's grid (`layer`) in p's cell and the 8 around it: those a
// move from p may touch (the cells are at least a move and two radii wide).
template <class F>
void OraclePlanner::forObstaclesNear(Vec2 p, int layer, F&& f) const {
  const std::size_t plane = static_cast<std::size_t>(gx_) * gy_;
  const int cx =
      std::clamp(static_cast<int>(std::floor((p.x - grid_origin_.x) / grid_cell_)), 0, gx_ - 1);
  const int cy =
      std::clamp(static_cast<int>(std::floor((p.y - grid_origin_.y) / grid_cell_)), 0, gy_ - 1);
  for (int y = std::max(0, cy - 1); y <= std::min(gy_ - 1, cy + 1); ++y)
    for (int x = std::max(0, cx - 1); x <= std::min(gx_ - 1, cx + 1); ++x) {
      const std::size_t c = plane * layer + static_cast<std::size_t>(y) * gx_ + x;
      for (std::uint32_t j = grid_start_[c]; j < grid_start_[c + 1]; ++j) f(grid_items_[j]);
    }
}

int OraclePlanner::moveContacts(Vec2 p, Vec2 q, int k, int layer, double robot_radius) {
  const std::size_t n = know_.obstacles.size();
  const double t = k * dt_;
  // The simulator's own test (world/contact.hpp), piece by piece between breakpoints.
  auto piecewise = [&](const Obstacle& o) {
    return stepContact(o, know_.world, p, q, t, dt_, robot_radius + o.radius + params_.margin,
                       false, breaks_, false)
        .any;
  };
  int contacts = 0;
  const Vec2* now = pos_.data() + static_cast<std::size_t>(layer) * n;
  const Vec2* next = now + n;
  const std::uint8_t* exact = exact_.data() + static_cast<std::size_t>(layer) * n;
  forObstaclesNear(p, layer, [&](std::uint32_t i) {
    const Obstacle& o = know_.obstacles[i];
    if (exact[i]) {
      contacts += piecewise(o) ? 1 : 0;
    } else if (sweepContact(now[i] - p, next[i] - q, robot_radius + o.radius + params_.margin)) {
      ++contacts;
    }
  });
  for (const std::uint32_t i : tracked_) contacts += piecewise(know_.obstacles[i]) ? 1 : 0;
  return contacts;
}

int OraclePlanner::sweepContacts(std::span<const Vec2> points, double inflate, int k, int layer,
                                 double robot_radius) {
  const double t = k * dt_;
  // The simulator's own test of a swept drive (world/contact.hpp).
  auto touches = [&](const Obstacle& o) {
    return stepContact(o, know_.world, points, inflate, t, dt_,
                       robot_radius + o.radius + params_.margin, false, breaks_, false)
        .any;
  };
  int contacts = 0;
  forObstaclesNear(points.front(), layer,
                   [&](std::uint32_t i) { contacts += touches(know_.obstacles[i]) ? 1 : 0; });
  for (const std::uint32_t i : tracked_) contacts += touches(know_.obstacles[i]) ? 1 : 0;
  return contacts;
}

void OraclePlanner::growTable() {
  std::vector<std::uint64_t> keys;
  std::vector<int> contacts;
  keys.swap(table_keys_);
  contacts.swap(table_contacts_);
  const std::size_t cap = std::max<std::size_t>(1 << 16, keys.size() * 2);
  table_keys_.assign(cap, 0);
  table_contacts_.assign(cap, 0);
  table_used_ = 0;
  for (std::size_t s = 0; s < keys.size(); ++s)
    if (keys[s] != 0) visit(keys[s], contacts[s]);
}

bool OraclePlanner::visit(std::uint64_t key, int contacts) {
  if ((table_used_ + 1) * 2 > table_keys_.size()) growTable();
  const std::size_t mask = table_keys_.size() - 1;
  for (std::size_t s = hashKey(key) & mask;; s = (s + 1) & mask) {
    if (table_keys_[s] == key) {
      if (table_contacts_[s] <= contacts) return false;
      table_contacts_[s] = contacts;
      return true;
    }
    if (table_keys_[s] == 0) {
      table_keys_[s] = key;
      table_contacts_[s] = contacts;
      ++table_used_;
      return true;
    }
  }
}

int OraclePlanner::searchEnd(int k0) const {
  const int k_end =
      params_.horizon > 0 ? std::min(know_.max_steps, k0 + params_.horizon) : know_.max_steps;
  return std::max(k0, k_end);
}

void OraclePlanner::pushNode(Vec2 p, int k, int parent, int contacts, int k0, double step) {
  const int idx = static_cast<int>(nodes_.size());
  nodes_.push_back({p, k, parent, contacts});
  open_.push_back({contacts, (k - k0) + lowerBound(p, step), distance(p, know_.goal), idx});
  std::push_heap(open_.begin(), open_.end(), OpenGreater{});
}

// The loop both searches share: the fewest contacts first, then the A* order; the
// fallback is the state with the fewest contacts, then closest to the goal, then the
// earliest. It stops at the goal, or when the deadline passes or the budget would not
// hold `successors` more states, and hands every other state before the horizon to
// `expand`, which pushes what follows it; then keeps the path.
template <class Expand>
void OraclePlanner::runSearch(int k0, int k1, const Deadline& deadline, std::size_t node_limit,
                              std::size_t successors, Expand&& expand) {
  int found = -1, best = 0;
  double best_left = std::numeric_limits<double>::infinity();
  std::size_t pops = 0;
  while (!open_.empty()) {
    if ((++pops & 1023) == 0 && deadline.passed()) break;  // out of time: the fallback below
    std::pop_heap(open_.begin(), open_.end(), OpenGreater{});
    const OpenItem item = open_.back();
    open_.pop_back();
    const Node node = nodes_[item.node];
    if (item.left <= know_.goal_tolerance) {
      found = item.node;
      break;
    }
    const Node& bn = nodes_[best];
    if (node.contacts < bn.contacts || (node.contacts == bn.contacts && item.left < best_left)) {
      best = item.node;
      best_left = item.left;
    }
    if (node.k >= k1) continue;
    if (nodes_.size() + successors > node_limit) break;  // budget spent
    expand(item, node);
  }
  keepPath(found >= 0 ? found : best, found >= 0, k0);
}

void OraclePlanner::search(Vec2 start, int k0, double step, double robot_radius, const Bounds& b,
                           const Deadline& deadline, std::size_t node_limit) {
  ++searches_;
  const int k1 = searchEnd(k0);
  prepareLayers(k0, k1, step, robot_radius);

  const ClosedGrid closed{b, params_.resolution * step, k0};
  const StaticGuard statics{know_.world.hasStatics() ? know_.world.statics.get() : nullptr,
                            robot_radius + params_.margin};
  clearSearch(node_limit);
  visit(closed.key(start, k0), 0);
  pushNode(start, k0, -1, 0, k0, step);

  const int nd = params_.directions;
  runSearch(k0, k1, deadline, node_limit, static_cast<std::size_t>(nd) + 2,
            [&](const OpenItem& item, const Node& node) {
              const int layer = node.k - layer_k0_;
              auto expand = [&](Vec2 q) {
                if (!insideBounds(b, robot_radius, q)) return;
                if (statics.map && statics.touchesOn(node.p, q) && !statics.touchesAt(node.p))
                  return;
                const std::uint64_t key = closed.key(q, node.k + 1);
                const int c = node.contacts + moveContacts(node.p, q, node.k, layer, robot_radius);
                if (visit(key, c)) pushNode(q, node.k + 1, item.node, c, k0, step);
              };
              expand(node.p);  // wait
              if (item.left <= step) expand(know_.goal);
              for (int d = 0; d < nd; ++d) {
                const double ang = 2.0 * std::numbers::pi * d / nd;
                expand(node.p + Vec2{std::cos(ang), std::sin(ang)} * step);
              }
            });
}

void OraclePlanner::searchUnicycle(const PlanningProblem& pr, int k0, const Deadline& deadline,
                                   std::size_t node_limit) {
  ++searches_;
  const double step = pr.step(), rr = pr.robot_radius, dt = pr.time_step;
  const Bounds& b = know_.world.bounds;
  const int k1 = searchEnd(k0);
  prepareLayers(k0, k1, step, rr);
  const ClosedGrid closed{b, params_.resolution * step, k0};
  const RobotLimits& lim = pr.limits;
  const double vmax = pr.max_speed;
  const double wmax = std::isfinite(lim.max_angular_speed) ? lim.max_angular_speed : 0.0;
  // A cycle's change of speed and of turn rate; without a limit, the whole range.
  const double dv = std::isfinite(lim.max_accel) && lim.max_accel * dt > 0.0
                        ? std::min(lim.max_accel * dt, 2.0 * vmax)
                        : 2.0 * vmax;
  const double dw = std::isfinite(lim.max_angular_accel) ? lim.max_angular_accel * dt : 2.0 * wmax;
  // The closed set's drive: 16 heading sectors, speed at half of dv, turn rate in 5 bands.
  const int v_off = static_cast<int>(std::ceil(2.0 * vmax / dv));
  const std::uint64_t nv = 2 * static_cast<std::uint64_t>(v_off) + 1;
  auto driveKey = [&](Vec2 q, int k, double h, double v, double w) {
    double a = std::fmod(h, 2.0 * std::numbers::pi);
    if (a < 0) a += 2.0 * std::numbers::pi;
    const auto hb =
        static_cast<std::uint64_t>(std::min(15.0, std::floor(a / (2.0 * std::numbers::pi) * 16)));
    const auto vb = static_cast<std::uint64_t>(
        std::clamp(static_cast<int>(std::lround(v / (0.5 * dv))) + v_off, 0, 2 * v_off));
    const auto wb = static_cast<std::uint64_t>(
        wmax > 0 ? std::clamp(static_cast<int>(std::lround((w / wmax + 1.0) * 2.0)), 0, 4) : 2);
    return ((closed.key(q, k) * 16 + hb) * nv + vb) * 5 + wb;
  };
  auto inside = [&](Vec2 p) { return insideBounds(b, rr, p); };
  const StaticGuard statics{know_.world.hasStatics() ? know_.world.statics.get() : nullptr,
                            rr + params_.margin};
  clearSearch(node_limit);
  drives_.reserve(node_limit);
  auto push = [&](Vec2 p, int k, int parent, int contacts, const Drive& d) {
    drives_.push_back(d);  // before the node: pushNode heaps it, drives_ is read by index
    pushNode(p, k, parent, contacts, k0, step);
  };
  const Drive d0{pr.heading, pr.velocity.v, pr.velocity.w};
  visit(driveKey(pr.robot, k0, d0.heading, d0.v, d0.w), 0);
  push(pr.robot, k0, -1, 0, d0);

  constexpr int kTurns = 5;
  runSearch(
      k0, k1, deadline, node_limit, std::size_t{3 * kTurns + 2},
      [&](const OpenItem& item, const Node& node) {
        const Drive from = drives_[static_cast<std::size_t>(item.node)];
        const int layer = node.k - layer_k0_;
        const RobotPose at{node.p, from.heading};
        VelocityCommand was;
        was.v = from.v;
        was.w = from.w;
        const double w_lo = std::max(-wmax, from.w - dw), w_hi = std::min(wmax, from.w + dw);
        // Where it starts is the same for every command (out of a contact, anything goes).
        const bool guard = statics.map && !statics.touchesAt(node.p);
        for (int i = -1; i <= 1; ++i)
          for (int j = 0; j < kTurns; ++j) {
            VelocityCommand want;
            want.v = from.v + i * dv;
            want.w = w_lo + (w_hi - w_lo) * j / (kTurns - 1.0);
            const VelocityCommand c = clampCommand(RobotModel::kUnicycle, vmax, lim, was, want, dt);
            sweepOf(RobotModel::kUnicycle, at, c, dt, kSweepTolerance * step, sweep_);
            const std::vector<Vec2>& pts = sweep_.points;
            if (!std::all_of(pts.begin(), pts.end(), inside)) continue;
            if (guard) {
              bool hit = false;
              for (std::size_t m = 0; m + 1 < pts.size() && !hit; ++m)
                hit = statics.touchesOn(pts[m], pts[m + 1]);
              if (hit) continue;
            }
            const Vec2 q = pts.back();
            const double h = poseAfter(RobotModel::kUnicycle, at, c, dt).heading;
            const std::uint64_t key = driveKey(q, node.k + 1, h, c.v, c.w);
            const int n = node.contacts + sweepContacts(pts, sweep_.inflate, node.k, layer, rr);
            if (visit(key, n)) push(q, node.k + 1, item.node, n, {h, c.v, c.w});
          }
      });
}

void OraclePlanner::clearSearch(std::size_t node_limit) {
  std::fill(table_keys_.begin(), table_keys_.end(), 0);
  table_used_ = 0;
  nodes_.clear();
  open_.clear();
  drives_.clear();
  static_assert(sizeof(Node) == 32 && sizeof(OpenItem) == 24, "oracleNeed counts these sizes");
  // Reserved whole (pages are touched only as nodes come), so no doubling overshoots
  // the estimate.
  nodes_.reserve(node_limit);
  open_.reserve(node_limit);
}

void OraclePlanner::keepPath(int end, bool reaches_goal, int k0) {
  reaches_goal_ = reaches_goal;
  plan_contacts_ = nodes_[end].contacts;
  path_.clear();
  commands_.clear();
  for (int i = end; i >= 0; i = nodes_[i].parent) {
    path_.push_back(nodes_[i].p);
    if (!drives_.empty() && nodes_[i].parent >= 0) {
      VelocityCommand c;
      c.v = drives_[static_cast<std::size_t>(i)].v;
      c.w = drives_[static_cast<std::size_t>(i)].w;
      commands_.push_back(c);
    }
  }
  std::reverse(path_.begin(), path_.end());
  std::reverse(commands_.begin(), commands_.end());
  path_start_ = k0;
  run_nodes_ += nodes_.size();
}

void OraclePlanner::prepare(const PlanningProblem& pr) {
  if (!know_.world.hasStatics()) return;
  const StaticFieldSpec s{0.5 * pr.step(), pr.robot_radius + 2.0 * pr.step()};
  if (!field_.matches(know_.world.statics.get(), know_.world.bounds, pr.robot_radius, s.resolution,
                      s.limit))
    field_.build(*know_.world.statics, know_.world.bounds, pr.robot_radius, s.resolution, s.limit);
  field_.setGoal(know_.goal);
}

bool OraclePlanner::plan(const PlanningProblem& pr, const Deadline& deadline, Plan& out) {
  out.clear();
  out.path.push_back(pr.robot);
  dt_ = pr.time_step;
  const double step = pr.step();
  const int k = static_cast<int>(std::lround(pr.time / dt_));
  const long idx = static_cast<long>(k) - path_start_;
  const bool on_plan =
      path_start_ >= 0 && idx >= 0 && idx + 1 < static_cast<long>(path_.size()) &&
      distance(pr.robot, path_[static_cast<std::size_t>(idx)]) <= 1e-6 * step + 1e-12;
  std::size_t from = static_cast<std::size_t>(idx);
  if (!on_plan) {
    // max_nodes bounds the whole run: repeated searches (a robot that cannot follow
    // any plan, such as one inside a huge disc) must not cost max_nodes each.
    const std::size_t limit = static_cast<std::size_t>(params_.max_nodes) -
                              std::min<std::size_t>(run_nodes_, params_.max_nodes);
    if (limit < static_cast<std::size_t>(params_.directions) + 3) {
      path_.assign(1, pr.robot);  // spent: stay
      commands_.clear();
      path_start_ = k;
      reaches_goal_ = false;
      return false;
    }
    prepare(pr);
    if (pr.model == RobotModel::kUnicycle)  // its drive held too: 80 bytes a state, not 56
      searchUnicycle(pr, k, deadline, limit * 7 / 10);
    else
      search(pr.robot, k, step, pr.robot_radius, know_.world.bounds, deadline, limit);
    from = 0;
  }
  for (std::size_t j = from + 1; j < path_.size(); ++j) out.path.push_back(path_[j]);
  out.cost = static_cast<double>(path_.size() - 1 - from);
  // A unicycle's plan is its commands, swept as the simulator sweeps them.
  if (from < commands_.size())
    out.command = commands_[from];
  else
    out.command = trackPath(pr, out.path);
  return out.path.size() > 1;
}

}  // namespace gaplan
