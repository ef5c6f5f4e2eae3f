#include "gaplan/render/run_svg.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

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
double colourBar(std::string& o, double x, double y, const std::string& label, std::string_view id, Colour colour,
                 const std::string& top) {
  using svg::num;
  const double bar_w = 150, bar_h = 12;
  o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x), num(y), label);
  y += 8;
  o += fmt::format("<defs><linearGradient id=\"{}\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">", id);
  for (int i = 0; i <= 10; ++i)
    o += fmt::format("<stop offset=\"{}\" stop-color=\"{}\"/>", num(i / 10.0), colour(i / 10.0));
  o += "</linearGradient></defs>\n";
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"url(#{})\" stroke=\"#333\"/>\n",
                   num(x), num(y), num(bar_w), num(bar_h), id);
  o += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">0</text><text x=\"{}\" y=\"{}\" font-size=\"11\" "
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
  int n;         // steps recorded
  double t_end;  // s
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
        o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>", num(f.px(p.x) - cell / 2),
                         num(f.py(p.y) - cell / 2), num(cell + 0.05), num(cell + 0.05), svg::heat(v));
      }
      o += '\n';
    }
    o += "</g>\n";
  }

}

void drawTrails(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // Obstacle trails over the run, and their discs at the end.
  const int stride = std::max(1, (n + 1 + opt.max_trail_points - 1) / std::max(1, opt.max_trail_points));
  o += "<g class=\"obstacles\">\n";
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
    if (!pts.empty())
      o += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#8a8a8a\" stroke-opacity=\"0.55\" "
                       "stroke-width=\"1\"/>\n",
                       pts);
    if (last)
      o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#6b6b6b\" fill-opacity=\"0.45\" "
                       "stroke=\"#444\" stroke-width=\"0.6\"/>\n",
                       num(f.px(last->p.x)), num(f.py(last->p.y)), num(std::max(1.0, ob.radius * scale)));
  }
  o += "</g>\n";

}

void drawRobotPath(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // The robot's path, each step coloured by its time.
  o += "<g class=\"robot-path\" stroke-width=\"2.6\" stroke-linecap=\"round\">\n";
  for (int k = 0; k < n; ++k) {
    const RecordedStep& st = rec.steps[static_cast<std::size_t>(k)];
    o += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\"/>\n", num(f.px(st.robot.x)),
                     num(f.py(st.robot.y)), num(f.px(st.next.x)), num(f.py(st.next.y)),
                     svg::viridis(n > 1 ? static_cast<double>(k) / (n - 1) : 0.0));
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
      o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"#1a1a1a\" "
                       "stroke-width=\"1\" stroke-dasharray=\"3 2\"/>\n",
                       num(f.px(st->p.x)), num(f.py(st->p.y)), num(std::max(1.0, ob.radius * scale)));
    }
    if (map->step < n) {
      const RecordedStep& st = rec.steps[static_cast<std::size_t>(map->step)];
      std::string pts;
      for (const Vec2 p : st.plan) pts += fmt::format("{},{} ", num(f.px(p.x)), num(f.py(p.y)));
      if (!pts.empty())
        o += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#0050d0\" stroke-width=\"1.8\" "
                         "stroke-dasharray=\"5 3\"/>\n",
                         pts);
      o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"#0050d0\" "
                       "stroke-width=\"1\" stroke-dasharray=\"2 3\"/>\n",
                       num(f.px(st.robot.x)), num(f.py(st.robot.y)), num(s.robot.sensor_range * scale));
    }
    o += "</g>\n";
  }

}

// Contacts, start and goal.
void drawMarks(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  o += "<g class=\"contacts\" stroke=\"#e00000\" stroke-width=\"1.8\" fill=\"none\">\n";
  for (const RecordedStep& st : rec.steps) {
    if (!st.contact) continue;
    const double x = f.px(st.next.x), y = f.py(st.next.y);
    o += fmt::format("<circle cx=\"{0}\" cy=\"{1}\" r=\"6\"/><path d=\"M{2} {3} L{4} {5} M{2} {5} L{4} {3}\"/>\n",
                     num(x), num(y), num(x - 4), num(y - 4), num(x + 4), num(y + 4));
  }
  o += "</g>\n";
  // Start and goal.
  o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"#2ca02c\" stroke=\"#000\"/>\n",
                   num(f.px(s.robot.start.x)), num(f.py(s.robot.start.y)));
  const double gx = f.px(s.robot.goal.x), gy = f.py(s.robot.goal.y);
  o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"#c000c0\" stroke-dasharray=\"2 2\"/>\n",
                   num(gx), num(gy), num(std::max(3.0, s.goalTolerance() * scale)));
  o += fmt::format("<path d=\"M{} {} l4 8 l-8 -5.5 h9 l-8 5.5 z\" fill=\"#c000c0\" stroke=\"#000\" "
                   "stroke-width=\"0.6\" transform=\"translate(0 -4)\"/>\n",
                   num(gx), num(gy - 4));
  o += "</g>\n";

}

void drawLegend(const Canvas& canvas) {
  using svg::num;
  const auto& [s, rec, r, opt, f, scale, n, t_end, map, map_max, o] = canvas;
  // Legend.
  const double lx = f.left + f.width + 24;
  double ly = f.top + 6;
  auto entry = [&](const std::string& mark, std::string_view text) {
    o += fmt::format("<g transform=\"translate({} {})\">{}<text x=\"24\" y=\"4\">{}</text></g>\n", num(lx),
                     num(ly), mark, svg::escape(text));
    ly += 22;
  };
  entry("<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"#2ca02c\" stroke=\"#000\"/>", "start");
  entry("<path d=\"M8 -6 l4 8 l-8 -5.5 h9 l-8 5.5 z\" fill=\"#c000c0\" stroke=\"#000\" stroke-width=\"0.6\"/>",
        "goal");
  entry("<line x1=\"0\" x2=\"16\" y1=\"0\" y2=\"0\" stroke=\"#8a8a8a\"/>"
        "<circle cx=\"16\" cy=\"0\" r=\"4\" fill=\"#6b6b6b\" fill-opacity=\"0.45\" stroke=\"#444\"/>",
        "obstacle trail, disc at end");
  entry("<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"none\" stroke=\"#e00000\" stroke-width=\"1.8\"/>"
        "<path d=\"M4 -4 L12 4 M4 4 L12 -4\" stroke=\"#e00000\" stroke-width=\"1.8\"/>",
        fmt::format("contact ({})", r.collision_steps));
  if (map) {
    entry("<line x1=\"0\" x2=\"16\" y1=\"0\" y2=\"0\" stroke=\"#0050d0\" stroke-width=\"1.8\" "
          "stroke-dasharray=\"5 3\"/>",
          fmt::format("plan at step {}", map->step));
    entry("<circle cx=\"8\" cy=\"0\" r=\"6\" fill=\"none\" stroke=\"#1a1a1a\" stroke-dasharray=\"3 2\"/>",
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

std::string runSvg(const Scenario& s, const Recording& rec, const RunResult& r, const RunSvgOptions& opt) {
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
  o += fmt::format("<text x=\"{}\" y=\"20\" font-size=\"15\" font-weight=\"bold\">{}</text>\n", num(kLeft),
                   svg::escape(title));
  o += fmt::format("<text x=\"{}\" y=\"38\" fill=\"#444\">{} in {} steps, path {:.1f}, {} collisions, "
                   "{} obstacles</text>\n",
                   num(kLeft), r.reached ? "reached the goal" : "did not reach the goal", r.steps,
                   r.path_length, r.collisions, s.obstacles.size());
  o += fmt::format("<defs><clipPath id=\"world\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>"
                   "</clipPath></defs>\n",
                   num(f.left), num(f.top), num(f.width), num(f.height));
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f7f7f4\"/>\n", num(f.left),
                   num(f.top), num(f.width), num(f.height));
  o += f.axes("x", "y");
  o += "<g clip-path=\"url(#world)\">\n";

  const MapSnapshot* map = opt.map_step >= 0 ? findMap(rec, opt.map_step) : nullptr;
  double map_max = 0.0;
  if (map)
    for (const float v : map->cost) map_max = std::max(map_max, static_cast<double>(v));
  Canvas c{s, rec, r, opt, f, scale, n, t_end, map, map_max, o};
  for (auto layer : {drawCostMap, drawTrails, drawRobotPath, drawMapStep, drawMarks, drawLegend}) layer(c);
  o += svg::footer();
  return o;
}

}  // namespace gaplan
