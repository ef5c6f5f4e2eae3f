#include "gaplan/render/run_svg.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "command_arrows.hpp"
#include "palette.hpp"
#include "svg.hpp"

namespace gaplan {
namespace {

constexpr double kLeft = 58, kTop = 52, kBottom = 52, kLegend = 215;

const MapSnapshot* findMap(const Recording& rec, int step) {
  for (const auto& m : rec.maps)
    if (m.step == step) return &m;
  return nullptr;
}

// A labelled colour bar from 0 to `top` at (x, y), coloured by colour(0 .. 1); returns
// the y below it.
template <class Colour>
double colourBar(std::string& o, double x, double y, const std::string& label, std::string_view id,
                 Colour colour, const std::string& top) {
  using svg::num;
  const double bar_w = 150, bar_h = 12;
  o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x), num(y), label);
  y += 8;
  o += fmt::format("<defs><linearGradient id=\"{}\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">", id);
  for (int i = 0; i <= 10; ++i)
    o += fmt::format("<stop offset=\"{}\" stop-color=\"{}\"/>", num(i / 10.0), colour(i / 10.0));
  o += "</linearGradient></defs>\n";
  o += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"url(#{})\" stroke=\"#333\"/>\n",
      num(x), num(y), num(bar_w), num(bar_h), id);
  o += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"11\">0</text><text x=\"{}\" y=\"{}\" font-size=\"11\" "
      "text-anchor=\"end\">{}</text>\n",
      num(x), num(y + bar_h + 13), num(x + bar_w), num(y + bar_h + 13), top);
  return y + bar_h + 34;
}

// What every layer of the picture draws with: the run, the frame and the text so far.
struct Canvas {
  const Scenario& s;
  const Recording& rec;
  const RunResult& r;
  const RunSvgOptions& opt;
  svg::Frame f;
  double scale;
  int n;                   // steps recorded
  double t_end;            // s
  const MapSnapshot* map;  // the cost map drawn, or nullptr
  double map_max;
  std::string& o;
};

void drawCostMap(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // The chosen step's cost map, under everything else. Log scale: the obstacle
  // cost dwarfs the Gaussian and path terms.
  if (map) {
    const double cell = map->resolution * scale;
    o += "<g class=\"costmap\" opacity=\"0.85\">\n";
    for (int y = 0; y < map->size; ++y) {
      for (int x = 0; x < map->size; ++x) {
        const double c = map->cost[static_cast<std::size_t>(y) * map->size + x];
        const double v = map_max > 0 ? std::log1p(std::max(0.0, c)) / std::log1p(map_max) : 0.0;
        const Vec2 p = map->origin + Vec2{x * map->resolution, y * map->resolution};
        o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
                         num(f.px(p.x) - cell / 2), num(f.py(p.y) - cell / 2), num(cell + 0.05),
                         num(cell + 0.05), svg::heat(v));
      }
      o += '\n';
    }
    o += "</g>\n";
  }
}

// Walls, occupied cells and solid polygons, under everything else: a row's run of
// occupied cells is one rectangle, so a 1000 x 1000 map is not a million elements.
void drawStatics(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  if (!s.world.hasStatics()) return;
  const StaticMap& m = *s.world.statics;
  o += fmt::format("<g class=\"statics\" fill=\"{}\" shape-rendering=\"crispEdges\">\n",
                   palette::kStatic);  // no seams between rows
  const OccupancyGrid& g = m.grid;
  int row = 0;  // a line per row of the grid
  // Init-captures: clang 14 cannot capture a structured binding (a C++20 rule it lacks).
  g.forEachRun([&, &o = o, &f = f, scale = scale](int y, int x, int x1) {
    for (; row < y; ++row) o += '\n';
    const Vec2 lo = g.cellMin(x, y), hi = g.cellMin(x1, y + 1);
    o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>", num(f.px(lo.x)),
                     num(f.py(hi.y)), num((hi.x - lo.x) * scale + 0.05),
                     num((hi.y - lo.y) * scale + 0.05));
  });
  for (; row < g.height; ++row) o += '\n';
  for (const Polygon& poly : m.polygons) {
    std::string pts;
    for (const Vec2 v : poly.vertices) pts += fmt::format("{},{} ", num(f.px(v.x)), num(f.py(v.y)));
    o += fmt::format("<polygon points=\"{}\"/>\n", pts);
  }
  o += "</g>\n";
}

// Where each obstacle came closest to the robot: the step k of the run (sampled every
// `stride` steps, the trails' sampling) with the least gap between the two discs.
struct Approach {
  int step = -1;
  double gap = 0.0;
  ObstacleState at;
};

Vec2 robotAt(const Canvas& c, int k) {
  const auto& steps = c.rec.steps;
  if (steps.empty()) return c.s.robot.start;
  return k < c.n ? steps[static_cast<std::size_t>(k)].robot : steps.back().next;
}

Approach closestApproach(const Canvas& c, const Obstacle& ob, int stride) {
  Approach best;
  for (int k = 0; k <= c.n; k = (k < c.n && k + stride > c.n) ? c.n : k + stride) {
    const auto st = stateAt(ob, c.s.world, k * c.s.time_step);
    if (st) {
      const double gap = distance(st->p, robotAt(c, k)) - ob.radius - c.s.robot.radius;
      if (best.step < 0 || gap < best.gap) best = {k, gap, *st};
    }
    if (k == c.n) break;
  }
  return best;
}

// Seconds of travel an obstacle's velocity arrow shows: long enough to read at walking
// speeds (one arrow per obstacle; the robot's command arrows show arrows::kSeconds).
constexpr double kArrowSeconds = 3.0;

void drawTrails(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // Each obstacle: its trail over the run with an arrowhead at its end (the direction
  // of travel), a faint disc where it is at the end, and a solid disc where it came
  // closest to the robot, coloured by that moment's time (the robot path's colour
  // then), with a velocity arrow. Obstacles that never came into sensor range are
  // drawn at that moment in outline only, without an arrow.
  const int stride =
      std::max(1, (n + 1 + opt.max_trail_points - 1) / std::max(1, opt.max_trail_points));
  o += fmt::format(
      "<defs><marker id=\"trail-head\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" "
      "markerWidth=\"6\" "
      "markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M0 1 L9 5 L0 9 z\" fill=\"{}\"/>"
      "</marker><marker id=\"command-head\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" "
      "markerWidth=\"5\" markerHeight=\"5\" orient=\"auto\"><path d=\"M0 0 L10 5 L0 10 z\" "
      "fill=\"{}\"/>"
      "</marker><marker id=\"velocity-head\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" "
      "markerWidth=\"5\" markerHeight=\"5\" orient=\"auto\"><path d=\"M0 0 L10 5 L0 10 z\" "
      "fill=\"#111\"/></marker></defs>\n",
      palette::kTrail, palette::kCommand);
  std::string trails = "<g class=\"trails\">\n", ends = "<g class=\"obstacles-at-end\">\n",
              closest = "<g class=\"obstacles-closest\">\n", arrows = "<g class=\"velocity\">\n";
  for (const Obstacle& ob : s.obstacles) {
    std::string pts;
    std::optional<ObstacleState> last;
    for (int k = 0; k <= n; k += stride) {
      const auto st = stateAt(ob, s.world, k * s.time_step);
      if (!st) continue;
      pts += fmt::format("{},{} ", num(f.px(st->p.x)), num(f.py(st->p.y)));
      last = st;
    }
    if (const auto st = stateAt(ob, s.world, t_end); st && n % stride != 0) {
      pts += fmt::format("{},{} ", num(f.px(st->p.x)), num(f.py(st->p.y)));
      last = st;
    }
    const double rad = std::max(1.0, ob.radius * scale);
    if (!pts.empty())
      trails += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-opacity=\"0.6\" "
          "stroke-width=\"1\" marker-end=\"url(#trail-head)\"/>\n",
          pts, palette::kTrail);
    if (last)
      ends += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" fill-opacity=\"0.12\" stroke=\"{}\" "
          "stroke-opacity=\"0.35\" stroke-width=\"0.6\"/>\n",
          num(f.px(last->p.x)), num(f.py(last->p.y)), num(rad), palette::kObstacle,
          palette::kObstacle);
    const Approach a = closestApproach(canvas, ob, stride);
    if (a.step < 0) continue;
    const double cx = f.px(a.at.p.x), cy = f.py(a.at.p.y);
    if (a.gap > s.robot.sensor_range) {
      closest += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"0.8\" "
          "stroke-opacity=\"0.7\"/>\n",
          num(cx), num(cy), num(rad), palette::kObstacle);
      continue;
    }
    closest += fmt::format(
        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" fill-opacity=\"0.8\" stroke=\"#222\" "
        "stroke-width=\"0.8\"><title>obstacle {}: closest at t = {} s, gap {}</title></circle>\n",
        num(cx), num(cy), num(rad), svg::viridis(n > 0 ? static_cast<double>(a.step) / n : 0.0),
        ob.id, num(a.step * s.time_step, 2), num(a.gap, 2));
    const Vec2 tip = a.at.p + a.at.v * kArrowSeconds;
    if (distance(tip, a.at.p) * scale >= 2.0)
      arrows += fmt::format(
          "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#111\" stroke-width=\"1.1\" "
          "marker-end=\"url(#velocity-head)\"/>\n",
          num(cx), num(cy), num(f.px(tip.x)), num(f.py(tip.y)));
  }
  o += trails + "</g>\n" + ends + "</g>\n" + closest + "</g>\n" + arrows + "</g>\n";
}

void drawRobotPath(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // The robot's path, each step coloured by its time.
  o += "<g class=\"robot-path\" stroke-width=\"2.6\" stroke-linecap=\"round\">\n";
  for (int k = 0; k < n; ++k) {
    const RecordedStep& st = rec.steps[static_cast<std::size_t>(k)];
    o += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\"/>\n",
                     num(f.px(st.robot.x)), num(f.py(st.robot.y)), num(f.px(st.next.x)),
                     num(f.py(st.next.y)),
                     svg::viridis(n > 1 ? static_cast<double>(k) / (n - 1) : 0.0));
  }
  o += "</g>\n";
}

// A wedge pointing along `heading` at p (pixels), `size` pixels long.
std::string headingWedge(Vec2 p, double heading, double size) {
  // The picture's y axis points down: the angle is mirrored.
  const Vec2 u{std::cos(heading), -std::sin(heading)}, n{-u.y, u.x};
  const Vec2 tip = p + u * size, l = p - u * (0.35 * size) + n * (0.45 * size),
             r = p - u * (0.35 * size) - n * (0.45 * size);
  return fmt::format("<path d=\"M{} {} L{} {} L{} {} Z\"/>", svg::num(tip.x), svg::num(tip.y),
                     svg::num(l.x), svg::num(l.y), svg::num(r.x), svg::num(r.y));
}

// The heading (a wedge) and, over it, the commanded velocity (an arrow of
// arrows::kSeconds) at the steps arrows::commandSteps chooses: every arrows::stride(s)
// steps and where the command changed sharply. A zero command has a wedge, no arrow.
void drawHeadings(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  if (n == 0) return;
  const std::vector<int> at = arrows::commandSteps(s, rec);
  o += fmt::format("<g class=\"heading\" fill=\"{}\" fill-opacity=\"0.85\">\n", palette::kHeading);
  for (const int k : at) {
    const RecordedStep& st = rec.steps[static_cast<std::size_t>(k)];
    o += headingWedge({f.px(st.robot.x), f.py(st.robot.y)}, st.heading,
                      std::max(7.0, 1.6 * s.robot.radius * scale)) +
         "\n";
  }
  o += "</g>\n";
  o += fmt::format("<g class=\"command\" stroke=\"{}\" stroke-width=\"1.4\">\n", palette::kCommand);
  for (const int k : at) {
    const RecordedStep& st = rec.steps[static_cast<std::size_t>(k)];
    const Vec2 tip = st.robot + arrows::commandVelocity(s, st) * arrows::kSeconds;
    if (tip == st.robot) continue;
    o += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" marker-end=\"url(#command-head)\"/>\n",
        num(f.px(st.robot.x)), num(f.py(st.robot.y)), num(f.px(tip.x)), num(f.py(tip.y)));
  }
  o += "</g>\n";
}

void drawMapStep(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // At the cost map's step: the obstacles then, the robot then and its plan (over the path).
  if (map) {
    const double tm = map->step * s.time_step;
    o += "<g class=\"map-step\">\n";
    for (const Obstacle& ob : s.obstacles) {
      const auto st = stateAt(ob, s.world, tm);
      if (!st) continue;
      o += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"#1a1a1a\" "
          "stroke-width=\"1\" stroke-dasharray=\"3 2\"/>\n",
          num(f.px(st->p.x)), num(f.py(st->p.y)), num(std::max(1.0, ob.radius * scale)));
    }
    if (map->step < n) {
      const RecordedStep& st = rec.steps[static_cast<std::size_t>(map->step)];
      std::string pts;
      for (const Vec2 p : st.plan) pts += fmt::format("{},{} ", num(f.px(p.x)), num(f.py(p.y)));
      if (!pts.empty())
        o += fmt::format(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\" "
            "stroke-dasharray=\"5 3\"/>\n",
            pts, palette::kPlan);
      o += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"1\" stroke-dasharray=\"2 3\"/>\n",
          num(f.px(st.robot.x)), num(f.py(st.robot.y)), num(s.robot.sensor_range * scale),
          palette::kSensor);
    }
    o += "</g>\n";
  }
}

// The goal: a star with a white halo, so it stays visible on the path's last (yellow) colour.
std::string goalStar(double x, double y) {
  return fmt::format(
      "<path d=\"M{0} {1} l4 8 l-8 -5.5 h9 l-8 5.5 z\" fill=\"none\" stroke=\"#fff\" "
      "stroke-width=\"3.5\" stroke-linejoin=\"round\" transform=\"translate(0 -4)\"/>"
      "<path d=\"M{0} {1} l4 8 l-8 -5.5 h9 l-8 5.5 z\" fill=\"{2}\" stroke=\"#000\" "
      "stroke-width=\"0.6\" transform=\"translate(0 -4)\"/>\n",
      svg::num(x), svg::num(y), palette::kGoal);
}

// Contacts, start and goal, and a scale bar.
void drawMarks(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  o += fmt::format("<g class=\"contacts\" stroke=\"{}\" stroke-width=\"1.8\" fill=\"none\">\n",
                   palette::kContact);
  for (const RecordedStep& st : rec.steps) {
    if (!st.contact) continue;
    const double x = f.px(st.next.x), y = f.py(st.next.y);
    o += fmt::format(
        "<circle cx=\"{0}\" cy=\"{1}\" r=\"6\"/><path d=\"M{2} {3} L{4} {5} M{2} {5} L{4} "
        "{3}\"/>\n",
        num(x), num(y), num(x - 4), num(y - 4), num(x + 4), num(y + 4));
  }
  o += "</g>\n";
  o += fmt::format(
      "<circle class=\"start\" cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"{}\" stroke=\"#000\"/>\n",
      num(f.px(s.robot.start.x)), num(f.py(s.robot.start.y)), palette::kStart);
  const double gx = f.px(s.robot.goal.x), gy = f.py(s.robot.goal.y);
  o += fmt::format(
      "<g class=\"goal\"><circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"{}\" "
      "stroke-dasharray=\"2 2\"/>\n{}</g>\n",
      num(gx), num(gy), num(std::max(3.0, s.goalTolerance() * scale)), palette::kGoal,
      goalStar(gx, gy - 4));
  o += "</g>\n";  // the world's clip ends here: the scale bar may sit on the frame
  // Scale bar, bottom left inside the frame: the round length the x axis ticks by (about a
  // fifth of the width).
  const std::vector<double> t = svg::ticks(0.0, f.x1 - f.x0, 5);
  const double len = t.size() > 1 ? t[1] - t[0] : (f.x1 - f.x0) / 5.0;
  const double bx = f.left + 12, by = f.top + f.height - 14, bw = len * scale;
  o += fmt::format(
      "<g class=\"scale-bar\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"20\" fill=\"#fff\" "
      "fill-opacity=\"0.8\"/><path d=\"M{} {} v4 h{} v-4\" fill=\"none\" stroke=\"#000\" "
      "stroke-width=\"1.5\"/><text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\">{} "
      "m</text>"
      "</g>\n",
      num(bx - 4), num(by - 14), num(bw + 8), num(bx), num(by), num(bw), num(bx + bw / 2),
      num(by - 2), svg::tickLabel(len));
}

void drawLegend(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // Legend.
  const double lx = f.left + f.width + 24;
  double ly = f.top + 6;
  auto entry = [&, &o = o](const std::string& mark, std::string_view text) {
    o += fmt::format("<g transform=\"translate({} {})\">{}<text x=\"24\" y=\"4\">{}</text></g>\n",
                     num(lx), num(ly), mark, svg::escape(text));
    ly += 22;
  };
  entry(fmt::format("<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"{}\" stroke=\"#000\"/>",
                    palette::kStart),
        "start");
  entry(goalStar(8, -2), "goal");
  if (s.world.hasStatics())
    entry(fmt::format("<rect x=\"2\" y=\"-6\" width=\"12\" height=\"12\" fill=\"{}\"/>",
                      palette::kStatic),
          "wall / static map");
  entry(fmt::format("<line x1=\"0\" x2=\"16\" y1=\"0\" y2=\"0\" stroke=\"{}\" "
                    "marker-end=\"url(#trail-head)\"/>",
                    palette::kTrail),
        "obstacle trail, to its end");
  entry(fmt::format(
            "<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"{}\" fill-opacity=\"0.8\" stroke=\"#222\"/>",
            svg::viridis(0.5)),
        "closest to robot (fill: time)");
  entry(
      "<line x1=\"0\" y1=\"0\" x2=\"17\" y2=\"0\" stroke=\"#111\" "
      "marker-end=\"url(#velocity-head)\"/>",
      fmt::format("its velocity x {} s", num(kArrowSeconds, 1)));
  entry(fmt::format("<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"none\" stroke=\"{}\"/>",
                    palette::kObstacle),
        "closest, never in range");
  entry(fmt::format("<g fill=\"{}\">{}</g>", palette::kHeading, headingWedge({4, 0}, 0.0, 10)),
        fmt::format("robot heading ({})",
                    s.robot.model == RobotModel::kUnicycle ? "unicycle" : "holonomic"));
  entry(fmt::format("<line x1=\"0\" y1=\"0\" x2=\"17\" y2=\"0\" stroke=\"{}\" "
                    "marker-end=\"url(#command-head)\"/>",
                    palette::kCommand),
        fmt::format("commanded velocity x {} s", num(arrows::kSeconds, 1)));
  entry(fmt::format(
            "<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"{0}\" fill-opacity=\"0.12\" stroke=\"{0}\" "
            "stroke-opacity=\"0.35\"/>",
            palette::kObstacle),
        "obstacle at the end");
  entry(fmt::format(
            "<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"none\" stroke=\"{0}\" stroke-width=\"1.8\"/>"
            "<path d=\"M4 -4 L12 4 M4 4 L12 -4\" stroke=\"{0}\" stroke-width=\"1.8\"/>",
            palette::kContact),
        fmt::format("contact: {} episode{}", r.collisions, r.collisions == 1 ? "" : "s"));
  if (r.collision_steps > 0) entry("", fmt::format("  ({} steps in contact)", r.collision_steps));
  if (map) {
    entry(
        fmt::format("<line x1=\"0\" x2=\"16\" y1=\"0\" y2=\"0\" stroke=\"{}\" stroke-width=\"1.8\" "
                    "stroke-dasharray=\"5 3\"/>",
                    palette::kPlan),
        fmt::format("plan at step {}", map->step));
    entry(
        "<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"none\" stroke=\"#1a1a1a\" stroke-dasharray=\"3 "
        "2\"/>",
        fmt::format("obstacles at step {}", map->step));
  }
  // Colour bars: time, and the cost map's scale.
  ly += 6;
  ly = colourBar(o, lx, ly, "robot path, time (s)", "timebar", svg::viridis, svg::num(t_end, 1));
  if (map)
    colourBar(o, lx, ly, fmt::format("cost map, step {} (log)", map->step), "heatbar", svg::heat,
              svg::tickLabel(map_max));
}

}  // namespace

std::string runSvg(const Scenario& s, const Recording& rec, const RunResult& r,
                   const RunSvgOptions& opt) {
  using svg::num;
  const Bounds& b = s.world.bounds;
  const Vec2 size = b.size();
  const double scale = std::max(100, opt.width) / std::max(size.x, size.y);
  svg::Frame f{kLeft, kTop, size.x * scale, size.y * scale, b.min.x, b.max.x, b.min.y, b.max.y};
  const double W = kLeft + f.width + 24 + kLegend, H = kTop + f.height + kBottom;
  const std::string title =
      opt.title.empty() ? fmt::format("{}{}planner {}, seed {}", s.name, s.name.empty() ? "" : ": ",
                                      s.planner.name, s.planner.seed)
                        : opt.title;
  const int n = static_cast<int>(rec.steps.size());
  const double t_end = n * s.time_step;

  std::string o = svg::header(W, H, title);
  o += fmt::format("<text x=\"{}\" y=\"20\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                   num(kLeft), svg::escape(title));
  o += fmt::format(
      "<text x=\"{}\" y=\"38\" fill=\"#444\">{} in {} steps, path {:.1f} m, {} contact episodes, "
      "{} obstacles</text>\n",
      num(kLeft), r.reached ? "reached the goal" : "did not reach the goal", r.steps, r.path_length,
      r.collisions, s.obstacles.size());
  o += fmt::format(
      "<defs><clipPath id=\"world\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>"
      "</clipPath></defs>\n",
      num(f.left), num(f.top), num(f.width), num(f.height));
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
                   num(f.left), num(f.top), num(f.width), num(f.height), palette::kWorld);
  o += f.axes("x (m)", "y (m)");
  o += "<g clip-path=\"url(#world)\">\n";

  const MapSnapshot* map = opt.map_step >= 0 ? findMap(rec, opt.map_step) : nullptr;
  double map_max = 0.0;
  if (map)
    for (const float v : map->cost) map_max = std::max(map_max, static_cast<double>(v));
  Canvas c{s, rec, r, opt, f, scale, n, t_end, map, map_max, o};
  for (auto layer : {drawStatics, drawCostMap, drawTrails, drawRobotPath, drawHeadings, drawMapStep,
                     drawMarks, drawLegend})
    layer(c);
  o += svg::footer();
  return o;
}

}  // namespace gaplan
