// The population and its operators (the paper's steps 2, 4 and 5): initial 3-point
// Bezier paths and the warm start's seeds, mutation of a middle gene, crossover where
// two paths share a cell or cross between cells, taboo, selection (keep 3 of 4, the
// worst replaced), restarts, and the duplicate check that keeps every path different.

#include <algorithm>
#include <climits>
#include <cmath>

#include "gaplan/ga/ga_planner.hpp"
#include "gaplan/geometry/bezier.hpp"

namespace gaplan {

int GaPlanner::randomDelay() {
  return params_.max_wait > 0 && rng_.uniform() < 0.3 ? rng_.belowInt(params_.max_wait + 1) : 0;
}

int GaPlanner::mutateDelay(int delay) {
  if (params_.max_wait == 0 || rng_.uniform() >= params_.wait_mutation) return delay;
  return std::clamp(delay + (rng_.below(2) ? 1 : -1), 0, params_.max_wait);
}

Vec2 GaPlanner::clampToMap(Vec2 p) const {
  const double hi = map_.size() - 1;
  return {std::clamp(p.x, 0.0, hi), std::clamp(p.y, 0.0, hi)};
}

void GaPlanner::randomPath(Cell end, std::vector<Cell>& out) {
  const Cell start = map_.centre();
  const int half = map_.size() / 2;  // cells, rounded down
  const double spread = params_.control_spread * half;
  const Vec2 mid{(start.x + end.x) * 0.5, (start.y + end.y) * 0.5};
  curvePath(end, mid + Vec2{rng_.uniform(-spread, spread), rng_.uniform(-spread, spread)}, out);
}

void GaPlanner::curvePath(Cell end, Vec2 control, std::vector<Cell>& out) {
  out.clear();
  const Cell start = map_.centre();
  const Vec2 ctrl = clampToMap(control);
  if (!appendBezier(start, ctrl, end, out, maxLength())) {
    out.clear();
    out.push_back(start);
    appendLine(start, end, out);
  }
  removeLoops(out);
}

int GaPlanner::nextStamp() {
  // Stamps instead of clearing S x S flags per path: a new id marks a new path.
  if (stamp_id_ == INT_MAX) {
    std::fill(stamp_.begin(), stamp_.end(), CellStamp{});
    std::fill(diag_.begin(), diag_.end(), DiagStamp{});
    stamp_id_ = 0;
  }
  return ++stamp_id_;
}

void GaPlanner::removeLoops(std::vector<Cell>& path) {
  const int id = nextStamp();
  const int s = map_.size();
  std::size_t w = 0;
  for (std::size_t r = 0; r < path.size(); ++r) {
    const Cell c = path[r];
    CellStamp& st = stamp_[static_cast<std::size_t>(c.y) * s + c.x];
    if (st.id == id) {
      // Back at a cell already on the path: cut the loop out.
      const std::size_t keep = static_cast<std::size_t>(st.index);
      for (std::size_t q = keep + 1; q < w; ++q)
        stamp_[static_cast<std::size_t>(path[q].y) * s + path[q].x].id = 0;
      w = keep + 1;
    } else {
      st = {id, static_cast<int>(w)};
      path[w++] = c;
    }
  }
  path.resize(w);
}

namespace {
// FNV-1a over the cells and the wait: duplicates are found by hash, then compared.
std::uint64_t pathHash(const std::vector<Cell>& cells, int delay) {
  std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint32_t>(delay);
  for (const Cell c : cells) {
    h = (h ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32 |
              static_cast<std::uint32_t>(c.y))) *
        1099511628211ull;
  }
  return h;
}
}  // namespace

bool GaPlanner::isDuplicate(const std::vector<Cell>& cells, int delay, std::uint64_t hash, int skip,
                            int filled) const {
  const int n = filled >= 0 ? filled : static_cast<int>(pop_.size());
  for (int i = 0; i < n; ++i) {
    if (i == skip) continue;
    const Individual& o = pop_[i];
    if (o.hash == hash && o.delay == delay && o.cells == cells) return true;
  }
  return false;
}

void GaPlanner::setPath(int i, const std::vector<Cell>& cells, int delay) {
  Individual& ind = pop_[static_cast<std::size_t>(i)];
  ind.cells.assign(cells.begin(), cells.end());
  ind.delay = delay;
  ind.cost = score(ind.cells, delay);
  ind.hash = pathHash(ind.cells, delay);
  ind.used = false;
  ind.taboo_until = -1;
}

void GaPlanner::markPath(const std::vector<Cell>& a) {
  // Stamps a's cells (with their index) and its diagonal moves (with their block's
  // diagonal), so that each partner is checked in one pass over its own cells.
  marked_ = nextStamp();
  const int id = marked_;
  const int s = map_.size();
  const std::size_t la = a.size();
  for (std::size_t k = 1; k < la; ++k) {  // the shared start is never a cut
    CellStamp& st = stamp_[static_cast<std::size_t>(a[k].y) * s + a[k].x];
    if (st.id != id) st = {id, static_cast<int>(k)};
  }
  for (std::size_t k = 0; k + 1 < la; ++k) {
    const Cell u = a[k], v = a[k + 1];
    if (u.x == v.x || u.y == v.y) continue;
    const std::size_t blk = static_cast<std::size_t>(std::min(u.y, v.y)) * s + std::min(u.x, v.x);
    diag_[blk] = {id, static_cast<int>(k), (v.x - u.x) == (v.y - u.y) ? 1 : -1};
  }
}

bool GaPlanner::findFirstCut(const std::vector<Cell>& a, const std::vector<Cell>& b,
                             CutScan& stopped) {
  return startCutScan(a, b, stopped) && scanCuts(a, b, 0, false, CutsWanted::kFirst, stopped);
}

void GaPlanner::findAllCuts(const std::vector<Cell>& a, const std::vector<Cell>& b) {
  CutScan scan;
  if (startCutScan(a, b, scan)) scanCuts(a, b, 0, false, CutsWanted::kAll, scan);
}

void GaPlanner::findAllCuts(const std::vector<Cell>& a, const std::vector<Cell>& b,
                            const CutScan& stopped) {
  // Every cut before the one found was refused and that one is in cuts_, so the scan
  // goes on after it: at the same j's move when the cut was the cell's, else at j + 1.
  CutScan scan = stopped;
  if (stopped.diagonal_done)
    scanCuts(a, b, stopped.j + 1, false, CutsWanted::kAll, scan);
  else
    scanCuts(a, b, stopped.j, true, CutsWanted::kAll, scan);
}

bool GaPlanner::startCutScan(const std::vector<Cell>& a, const std::vector<Cell>& b,
                             CutScan& scan) {
  const std::size_t la = a.size(), lb = b.size();
  cuts_.clear();
  if (la < 2 || lb < 2) return false;
  // The shared prefix (p cells) and suffix (q cells): cutting at index i == j < p gives
  // back the parents (a[0..i] == b[0..j]); so does cutting where the remainders agree
  // (la - i == lb - j and i >= la - q). Every other cut gives two new paths.
  std::size_t p = 0, q = 0;
  while (p < la && p < lb && a[p] == b[p]) ++p;
  if (p == la && p == lb) return false;  // the same path
  while (q < la && q < lb && a[la - 1 - q] == b[lb - 1 - q]) ++q;
  scan = {0, p, q, false};
  return true;
}

bool GaPlanner::scanCuts(const std::vector<Cell>& a, const std::vector<Cell>& b, std::size_t j0,
                         bool skip_cell, CutsWanted wanted, CutScan& scan) {
  const std::size_t la = a.size(), lb = b.size();
  const std::size_t p = scan.p, q = scan.q;
  const bool first_only = wanted == CutsWanted::kFirst;
  const int id = marked_;
  const int s = map_.size();
  const std::size_t cap = maxLength();
  auto consider = [&](std::size_t i, std::size_t j) {
    if (i == j && i < p) return false;
    if (la - i == lb - j && i + q >= la) return false;
    // Children a[0..i] + b[j+1..] and b[0..j] + a[i+1..] must fit the cap.
    if (i + 1 + (lb - j - 1) > cap || j + 1 + (la - i - 1) > cap) return false;
    cuts_.push_back({static_cast<int>(i), static_cast<int>(j)});
    return true;
  };
  auto found = [&](std::size_t j, bool diagonal) {
    scan.j = j;
    scan.diagonal_done = diagonal;
    return true;
  };
  // A cut where b's cell j lies on a (stamped) or where b's move j -> j + 1 crosses a
  // diagonal of a; true when it is the first one wanted.
  auto cellCut = [&](std::size_t j) {
    const Cell u = b[j];
    const CellStamp st = stamp_[static_cast<std::size_t>(u.y) * s + u.x];
    return st.id == id && consider(static_cast<std::size_t>(st.index), j) && first_only;
  };
  auto diagonalCut = [&](std::size_t j) {
    const Cell u = b[j], v = b[j + 1];
    if (u.x == v.x || u.y == v.y) return false;
    const DiagStamp& d =
        diag_[static_cast<std::size_t>(std::min(u.y, v.y)) * s + std::min(u.x, v.x)];
    const int kind = (v.x - u.x) == (v.y - u.y) ? 1 : -1;
    // The same diagonal shares both cells (a cell cut); the other one crosses it.
    return d.id == id && d.kind == -kind && consider(static_cast<std::size_t>(d.index), j) &&
           first_only;
  };
  // The first and the last j apart, so that the loop between tests nothing else: the
  // first cell may be the shared start or already checked, the last has no move after it.
  std::size_t j = j0;
  if (j < lb) {
    if (j >= 1 && !skip_cell && cellCut(j)) return found(j, false);
    if (j + 1 < lb && diagonalCut(j)) return found(j, true);
    ++j;
  }
  for (; j + 1 < lb; ++j) {
    if (cellCut(j)) return found(j, false);
    if (diagonalCut(j)) return found(j, true);
  }
  if (j < lb && cellCut(j)) return found(j, false);
  return !cuts_.empty();
}

const std::vector<GaPlanner::Cut>& GaPlanner::cutPoints(const std::vector<Cell>& a,
                                                        const std::vector<Cell>& b) {
  markPath(a);
  findAllCuts(a, b);
  return cuts_;
}

bool GaPlanner::crossover(const std::vector<Cell>& a, const std::vector<Cell>& b,
                          std::vector<Cell>& c1, std::vector<Cell>& c2) {
  cutPoints(a, b);
  return crossAtCuts(a, b, c1, c2);
}

bool GaPlanner::crossAtCuts(const std::vector<Cell>& a, const std::vector<Cell>& b,
                            std::vector<Cell>& c1, std::vector<Cell>& c2) {
  // Removing a loop can turn a child back into a parent (its tail revisits the other
  // parent's shared prefix): such a cut is dropped and another one drawn.
  while (!cuts_.empty()) {
    const std::size_t pick = rng_.below(cuts_.size());
    const auto [i, j] = cuts_[pick];
    c1.assign(a.begin(), a.begin() + i + 1);
    c1.insert(c1.end(), b.begin() + j + 1, b.end());
    c2.assign(b.begin(), b.begin() + j + 1);
    c2.insert(c2.end(), a.begin() + i + 1, a.end());
    removeLoops(c1);
    removeLoops(c2);
    if (c1 != a && c1 != b && c2 != a && c2 != b) return true;
    cuts_[pick] = cuts_.back();
    cuts_.pop_back();
  }
  return false;
}

bool GaPlanner::mutate(const std::vector<Cell>& in, std::vector<Cell>& out) {
  const std::size_t n = in.size();
  if (n < 3) return false;
  // Three different genes i < j < k; the middle one moves, and a Bezier through it
  // re-joins i and k.
  const std::size_t i = rng_.below(n - 2);
  const std::size_t k = i + 2 + rng_.below(n - i - 2);
  const std::size_t j = i + 1 + rng_.below(k - i - 1);
  const int r = params_.mutation_radius;
  const Vec2 moved = clampToMap({static_cast<double>(in[j].x + rng_.belowInt(2 * r + 1) - r),
                                 static_cast<double>(in[j].y + rng_.belowInt(2 * r + 1) - r)});
  // The quadratic through `moved` at its middle has this control point.
  const Vec2 p0{double(in[i].x), double(in[i].y)}, p2{double(in[k].x), double(in[k].y)};
  const Vec2 ctrl = clampToMap(moved * 2.0 - (p0 + p2) * 0.5);
  out.assign(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  if (!appendBezier(in[i], ctrl, in[k], out, maxLength())) return false;
  if (out.size() + (n - k - 1) > maxLength()) return false;
  out.insert(out.end(), in.begin() + static_cast<std::ptrdiff_t>(k) + 1, in.end());
  removeLoops(out);
  return true;
}

bool GaPlanner::seedFrom(const std::vector<Vec2>& previous, std::vector<Cell>& out) {
  out.clear();
  if (previous.size() < 2) return false;
  const Cell centre = map_.centre();
  out.push_back(centre);
  // Continue from the previous path's point nearest the robot's new position.
  const Vec2 robot = map_.toWorld(centre);
  std::size_t m = 0;
  double best = INFINITY;
  for (std::size_t q = 0; q < previous.size(); ++q) {
    const double d = distance(previous[q], robot);
    if (d < best) {
      best = d;
      m = q;
    }
  }
  for (std::size_t q = m + 1; q < previous.size(); ++q) {
    const Cell c = map_.toCell(previous[q]);
    if (!map_.inside(c)) break;
    if (c == out.back()) continue;
    if (out.size() + static_cast<std::size_t>(chebyshev(c, out.back())) > maxLength()) return false;
    appendLine(out.back(), c, out);
  }
  if (out.size() < 2) return false;
  // Reach the border again along the last direction.
  const Cell last = out.back();
  if (!map_.isBorder(last) && !(map_.goalCell() && last == *map_.goalCell())) {
    const Cell lo = map_.clipLow(), hi = map_.clipHigh();
    // Ended in the walls: no way to a border cell along it.
    if (last.x < lo.x || last.y < lo.y || last.x > hi.x || last.y > hi.y) return false;
    const Cell prev = out[out.size() - 2];
    const Cell dir{last.x - prev.x, last.y - prev.y};
    Cell c = last;
    while (!map_.isBorder(c) && out.size() < maxLength()) {
      c = {std::clamp(c.x + dir.x, lo.x, hi.x), std::clamp(c.y + dir.y, lo.y, hi.y)};
      out.push_back(c);
    }
    if (!map_.isBorder(out.back())) return false;
  }
  removeLoops(out);
  return out.size() >= 2;
}

void GaPlanner::initialise(const PlanningProblem& problem) {
  const bool statics =
      updateStaticField(field_, problem, fieldSpec(problem), params_.map.reroute_patience);
  map_.build(problem, params_.map, statics ? &field_ : nullptr);
  setDriveState(problem);
  heading_ = problem.heading;
  turn_per_step_ = problem.model == RobotModel::kUnicycle && params_.turn_cost > 0 &&
                           std::isfinite(problem.limits.max_angular_speed)
                       ? problem.limits.max_angular_speed * problem.time_step
                       : 0.0;
  if (problem.goal.knowledge == GoalKnowledge::kNone) setExplorationEnds(problem);
  ensureBuffers();
  int filled = 0;
  if (params_.warm_start) seedWarmStart(filled);
  seedCurves(filled);
  for (auto& ind : pop_) {
    ind.cost = score(ind.cells, ind.delay);
    ind.used = false;
    ind.taboo_until = -1;
  }
}

bool GaPlanner::admit(int& filled, int delay) {
  // Keeps path `filled` when it is new; a copy would only crowd out a different path.
  Individual& ind = pop_[filled];
  ind.delay = delay;
  ind.hash = pathHash(ind.cells, delay);
  if (isDuplicate(ind.cells, delay, ind.hash, -1, filled)) return false;
  ++filled;
  return true;
}

void GaPlanner::seedWarmStart(int& filled) {
  const int n = params_.population;
  if (!seedFrom(previous_, pop_[0].cells)) return;
  admit(filled, std::max(0, previous_delay_ - 1));
  for (int m = 0; m < 3 && filled < n; ++m) {
    if (mutate(pop_[0].cells, pop_[filled].cells)) admit(filled, mutateDelay(pop_[0].delay));
  }
  for (int r = 0; r < runners_up_count_ && filled < n; ++r) {
    if (seedFrom(runners_up_[r], pop_[filled].cells))
      admit(filled, std::max(0, runners_up_delay_[r] - 1));
  }
}

void GaPlanner::seedCurves(int& filled) {
  const int border = map_.borderCount();
  const int n = params_.population;
  const Cell centre = map_.centre(), goal_end = map_.bestEnd();
  if (filled < n && params_.seed_chord) {
    // The straight chord to the best end cell: the degenerate 3-point curve, so the
    // obvious answer is always in the population.
    auto& cells = pop_[filled].cells;
    cells.clear();
    cells.push_back(centre);
    appendLine(centre, goal_end, cells);
    admit(filled, 0);
  }
  // Among static geometry, the way down the navigation function: a path that threads
  // the gaps the chord and the 3-point curves may all miss.
  if (filled < n && map_.descentPath(pop_[filled].cells)) admit(filled, 0);
  // Both ways around the chord: control points on alternating sides of it, evenly
  // spaced out to the random paths' spread (the middle of a quadratic Bezier moves half
  // as far as its control point).
  const Vec2 mid{(centre.x + goal_end.x) * 0.5, (centre.y + goal_end.y) * 0.5};
  const Vec2 chord{double(goal_end.x - centre.x), double(goal_end.y - centre.y)};
  const double chord_len = norm(chord);
  const Vec2 side =
      chord_len > 0 ? Vec2{-chord.y / chord_len, chord.x / chord_len} : Vec2{0.0, 1.0};
  const int half = map_.size() / 2;  // cells, rounded down
  const double spread = params_.control_spread * half;
  const int pairs = (params_.side_seeds + 1) / 2;
  for (int k = 0; k < params_.side_seeds && filled < n; ++k) {
    const int pair = k / 2 + 1;  // the k-th seed bends by the pair-th offset
    const double offset = spread * pair / pairs * (k % 2 == 0 ? 1.0 : -1.0);
    curvePath(goal_end, mid + side * (2.0 * offset), pop_[filled].cells);
    admit(filled, 0);
  }
  // The rest: random 3-point curves, to the best end or to any border cell. A copy of
  // a path already drawn is drawn again, a few times at most.
  int retries = 0;
  while (filled < n) {
    const Cell end =
        rng_.uniform() < params_.goal_bias ? goal_end : map_.borderCell(rng_.belowInt(border));
    randomPath(end, pop_[filled].cells);
    const int delay = randomDelay();
    if (!admit(filled, delay) && ++retries > 2 * n) {
      pop_[filled].hash = pathHash(pop_[filled].cells, delay);
      ++filled;  // a tiny map may not hold N different paths
    }
  }
}

const GaPlanner::Individual& GaPlanner::best() const {
  std::size_t b = 0;
  for (std::size_t i = 1; i < pop_.size(); ++i)
    if (pop_[i].cost < pop_[b].cost) b = i;
  return pop_[b];
}

GenerationStats GaPlanner::populationStats() const {
  GenerationStats s{pop_.front().cost, 0.0};
  for (const auto& ind : pop_) {
    s.min = std::min(s.min, ind.cost);
    s.mean += ind.cost;
  }
  s.mean /= static_cast<double>(pop_.size());
  return s;
}

void GaPlanner::restart(int keep) {
  const int n = params_.population;
  for (int i = 0; i < n; ++i) order_[i] = i;
  std::sort(order_.begin(), order_.begin() + n, [&](int x, int y) {
    return pop_[x].cost < pop_[y].cost || (pop_[x].cost == pop_[y].cost && x < y);
  });
  // Half the new paths aim at the best end, half at any border cell (a scratch build's
  // quarter and all planned no better on table1's tuning seeds).
  const Cell goal_end = map_.bestEnd();
  for (int r = keep; r < n; ++r) {
    const int i = order_[r];
    const Cell end =
        rng_.uniform() < 0.5 ? goal_end : map_.borderCell(rng_.belowInt(map_.borderCount()));
    randomPath(end, mutant_);
    const int delay = randomDelay();
    // A copy of a path in the population would only crowd out a different one: the old
    // path stays.
    if (isDuplicate(mutant_, delay, pathHash(mutant_, delay), i)) continue;
    setPath(i, mutant_, delay);
  }
}

void GaPlanner::beginGeneration() {
  // Step 4: every path unused and not taboo; the costs are kept up to date as paths
  // change, so they need no recomputing here.
  for (auto& ind : pop_) {
    ind.used = false;
    ind.taboo_until = -1;
  }
  const int n = params_.population;
  for (int i = 0; i < n; ++i) order_[i] = i;
}

GaPlanner::Step GaPlanner::select(int it) {
  const int n = params_.population;
  Step step;
  auto available = [&](const Individual& ind) { return !ind.used && ind.taboo_until <= it; };
  // The costs side by side: the sort and the search for the worst read them often.
  for (int i = 0; i < n; ++i) sort_cost_[i] = pop_[i].cost;
  const double* cost = sort_cost_.data();
  auto before = [&](int x, int y) { return cost[x] < cost[y] || (cost[x] == cost[y] && x < y); };
  // Each selection changes at most three paths, so the order is nearly sorted:
  // insertion sort restores it in about linear time.
  for (int i = 1; i < n; ++i) {
    const int v = order_[i];
    int j = i - 1;
    for (; j >= 0 && before(v, order_[j]); --j) order_[j + 1] = order_[j];
    order_[j + 1] = v;
  }
  // 5.1: the best unused path among the n best, and its best unused partner: the
  // cheapest that crosses it somewhere a cut gives two new paths.
  int a = -1;
  for (int r = 0; r < params_.elite; ++r) {
    if (available(pop_[order_[r]])) {
      a = order_[r];
      break;
    }
  }
  if (a < 0) return step;
  Individual& A = pop_[a];
  int b = -1;
  CutScan found;  // where the scan of b stopped at its first cut
  markPath(A.cells);
  for (int r = 0; r < n && b < 0; ++r) {
    const int c = order_[r];
    if (c != a && available(pop_[c]) && findFirstCut(A.cells, pop_[c].cells, found)) b = c;
  }
  A.used = true;
  step.a = a;
  if (b < 0) return mutationStep(a, step);
  return crossoverStep(a, b, found, it, step);
}

GaPlanner::Step GaPlanner::mutationStep(int a, Step step) {
  Individual& A = pop_[a];
  // 5.3: mutate A; the mutant replaces it only when better (and new).
  step.kind = Step::kMutation;
  if (mutate(A.cells, mutant_)) {
    const int delay = mutateDelay(A.delay);
    const double c = score(mutant_, delay);
    if (c < A.cost) {
      const std::uint64_t h = pathHash(mutant_, delay);
      if (!isDuplicate(mutant_, delay, h, a)) {
        A.cells.swap(mutant_);
        A.delay = delay;
        A.cost = c;
        A.hash = h;
        A.used = false;
        step.inserted = 1;
      }
    }
  }
  return step;
}

GaPlanner::Step GaPlanner::crossoverStep(int a, int b, const CutScan& found, int it, Step step) {
  const int n = params_.population;
  Individual& A = pop_[a];
  const double* cost = sort_cost_.data();
  auto before = [&](int x, int y) { return cost[x] < cost[y] || (cost[x] == cost[y] && x < y); };
  // 5.4: crossover, then mutation of each child; keep the 3 best of the four.
  Individual& B = pop_[b];
  B.used = true;
  step.b = b;
  step.kind = Step::kCrossover;
  auto keepParent = [&](Individual& p) {
    p.used = false;
    p.taboo_until = it + 1 + params_.taboo;
  };
  findAllCuts(A.cells, B.cells, found);  // A is still marked: every cut, to draw one
  if (!crossAtCuts(A.cells, B.cells, child_[0], child_[1])) {
    // Every cut gave back a parent after removing loops: both are free again.
    step.kind = Step::kNoCut;
    A.used = B.used = false;
    return step;
  }
  double cc[2];
  int cd[2] = {A.delay, B.delay};  // a child waits like the parent it starts with
  std::uint64_t ch[2];
  for (int q = 0; q < 2; ++q) {
    if (mutate(child_[q], mutant_)) child_[q].swap(mutant_);
    cd[q] = mutateDelay(cd[q]);
    ch[q] = pathHash(child_[q], cd[q]);
    // A child that is already in the population (a parent included) is no new path:
    // it counts as worse than anything, so it is never kept.
    const bool copy = isDuplicate(child_[q], cd[q], ch[q]) ||
                      (q == 1 && ch[1] == ch[0] && cd[1] == cd[0] && child_[1] == child_[0]);
    cc[q] = copy ? INFINITY : score(child_[q], cd[q]);
  }
  int w = -1;
  for (int i = 0; i < n; ++i) {
    if (i == a || i == b) continue;
    if (w < 0 || before(w, i)) w = i;
  }
  auto take = [&](Individual& slot, int q) {
    slot.cells.swap(child_[q]);
    slot.cost = cc[q];
    slot.delay = cd[q];
    slot.hash = ch[q];
    slot.used = false;
    slot.taboo_until = -1;
    ++step.inserted;
  };
  // The one of the four left out: the worse child, unless a parent is worse still.
  const int worse_child = cc[1] > cc[0] ? 1 : 0;
  const double parent_worst = std::max(A.cost, B.cost);
  if (cc[worse_child] >= parent_worst) {
    // Both parents survive with the better child, which overwrites the worst path.
    keepParent(A);
    keepParent(B);
    if (std::isfinite(cc[1 - worse_child]) && w >= 0) {
      take(pop_[w], 1 - worse_child);
      step.replaced = w;
    }
  } else {
    // The worse parent gives way to one child; the other child overwrites the worst.
    Individual& loser = A.cost >= B.cost ? A : B;
    Individual& keeper = A.cost >= B.cost ? B : A;
    keepParent(keeper);
    take(loser, worse_child);
    if (w >= 0) {
      take(pop_[w], 1 - worse_child);
      step.replaced = w;
    }
  }
  return step;
}

GenerationStats GaPlanner::generation() {
  beginGeneration();
  for (int it = 0; it < params_.max_iter; ++it) {
    if (select(it).kind == Step::kStop) break;
  }
  return populationStats();
}

}  // namespace gaplan
