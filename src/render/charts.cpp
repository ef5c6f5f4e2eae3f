#include "gaplan/render/charts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "svg.hpp"

namespace gaplan {
namespace {

using svg::num;

std::string legendBox(double x, double y,
                      const std::vector<std::pair<std::string, std::string>>& items, bool lines) {
  std::string o;
  double w = 0;
  for (const auto& it : items) w = std::max(w, 7.0 * static_cast<double>(it.first.size()));
  o += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" fill-opacity=\"0.9\" "
      "stroke=\"#999\"/>\n",
      num(x), num(y), num(w + 42), num(items.size() * 20.0 + 8));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double yy = y + 16 + 20.0 * static_cast<double>(i);
    if (lines)
      o += fmt::format(
          "<line x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2.5\"/>",
          num(x + 8), num(x + 30), num(yy - 4), num(yy - 4), items[i].second);
    else
      o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"16\" height=\"12\" fill=\"{}\"/>",
                       num(x + 10), num(yy - 10), items[i].second);
    o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x + 36), num(yy),
                     svg::escape(items[i].first));
  }
  return o;
}

struct Bar {
  double value = 0, whisker = std::numeric_limits<double>::quiet_NaN();  // whisker: absolute top
  bool present = false;
};

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sampleStd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = meanOf(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

std::string convergenceSvg(const std::vector<GenerationStats>& history, std::string_view title) {
  const double W = 760, H = 420;
  svg::Frame f{80, 56, 640, 296, 0, 1, 0, 1};
  std::string o = svg::header(W, H, title);
  o += fmt::format("<text x=\"{}\" y=\"26\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                   num(f.left), svg::escape(title));
  o += fmt::format(
      "<text x=\"{}\" y=\"44\" fill=\"#444\">cost of the population per generation, averaged over "
      "the planning cycles</text>\n",
      num(f.left));
  if (history.empty()) {
    o += f.axes("generation", "cost");
    o += fmt::format(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"#666\">no generations "
        "(this planner has no population)</text>\n",
        num(f.left + f.width / 2), num(f.top + f.height / 2));
    return o + svg::footer();
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& g : history) {
    for (const double v : {g.min, g.mean}) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) hi = lo + 1;
  const double pad = 0.06 * (hi - lo);
  const auto yt = svg::ticks(lo - pad, hi + pad);
  f.y0 = std::min(lo - pad, yt.front());
  f.y1 = hi + pad;
  f.x0 = 1;
  f.x1 = std::max<double>(2, static_cast<double>(history.size()));
  o += f.axes("generation", "cost");
  const std::string colours[2] = {svg::series(0), svg::series(1)};
  // The mean first, wide and pale, then the min on top, narrow with a dot per
  // generation: where they meet (a converged population) the min stays visible.
  for (const int which : {1, 0}) {
    std::string pts, dots;
    for (std::size_t g = 0; g < history.size(); ++g) {
      const double v = which == 0 ? history[g].min : history[g].mean;
      if (!std::isfinite(v)) continue;
      const double x = f.px(static_cast<double>(g + 1)), y = f.py(v);
      pts += fmt::format("{},{} ", num(x), num(y));
      if (which == 0 && history.size() <= 200)
        dots += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"2\"/>", num(x), num(y));
    }
    if (which == 1)
      o += fmt::format(
          "<polyline class=\"mean\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"5\" "
          "stroke-opacity=\"0.55\" stroke-linejoin=\"round\"/>\n",
          pts, colours[1]);
    else
      o += fmt::format(
          "<polyline class=\"min\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"1.6\"/>\n"
          "<g class=\"min-points\" fill=\"{}\">{}</g>\n",
          pts, colours[0], colours[0], dots);
  }
  o += legendBox(f.left + f.width - 170, f.top + 10,
                 {{"min cost (on top)", colours[0]}, {"mean cost", colours[1]}}, true);
  return o + svg::footer();
}

namespace {

// bars[metric][planner][row]; a panel's are bars[metric].
using PanelBars = std::vector<std::vector<Bar>>;

// Rows in the order of the first planner that has them, then any others.
std::vector<std::string> rowLabels(const BenchResult& result) {
  std::vector<std::string> rows;
  for (const auto& p : result.planners)
    for (const auto& r : p.rows)
      if (std::find(rows.begin(), rows.end(), r.label) == rows.end()) rows.push_back(r.label);
  return rows;
}

// The three metrics' bars: average steps and contact episodes (whiskers: + one sample
// std), median planning time.
std::vector<PanelBars> benchBars(const BenchResult& result, const std::vector<std::string>& rows) {
  const int np = static_cast<int>(result.planners.size()), nr = static_cast<int>(rows.size());
  std::vector<PanelBars> bars(3, PanelBars(np, std::vector<Bar>(nr)));
  for (int p = 0; p < np; ++p) {
    for (const RowResult& row : result.planners[p].rows) {
      const int ri =
          static_cast<int>(std::find(rows.begin(), rows.end(), row.label) - rows.begin());
      if (row.runs.empty()) continue;
      std::vector<double> steps, coll, ms;
      for (const RunRecord& run : row.runs) {
        steps.push_back(run.steps);
        coll.push_back(run.collisions);
        ms.insert(ms.end(), run.plan_ms.begin(), run.plan_ms.end());
      }
      bars[0][p][ri] = {meanOf(steps), meanOf(steps) + sampleStd(steps), true};
      bars[1][p][ri] = {meanOf(coll), meanOf(coll) + sampleStd(coll), true};
      // A planner that replays (the oracle) by its time per search, not a median of replays.
      const double plan = row.replays() ? row.msPerSearch() : timingOf(ms).median;
      bars[2][p][ri] = {plan, std::numeric_limits<double>::quiet_NaN(),
                        true};  // p99 would dwarf it
    }
  }
  return bars;
}

// Where the three panels go, px.
struct BenchLayout {
  bool slanted = false;   // row labels at a slant
  double label_room = 0;  // below the panels, for slanted labels
  double panel_w = 300, panel_h = 250, gap = 90, left = 70, top = 92;
};

BenchLayout benchLayout(const std::vector<std::string>& rows) {
  // Long row names (the crowds' scenes) are set at a slant so that they do not overlap.
  std::size_t longest = 0;
  for (const auto& r : rows) longest = std::max(longest, r.size());
  BenchLayout l;
  l.slanted = longest * 7.0 > 300.0 / std::max<std::size_t>(1, rows.size()) - 4;
  l.label_room =
      l.slanted ? 7.0 * static_cast<double>(std::min<std::size_t>(longest, 24)) * 0.6 + 10 : 0;
  return l;
}

// A panel's y axis, from `base` to `top` (data units).
struct PanelAxis {
  double base = 0, top = 0;
};

PanelAxis panelAxis(const PanelBars& bars, bool steps) {
  double hi = 0, lo = std::numeric_limits<double>::infinity();
  for (const auto& planner : bars)
    for (const Bar& b : planner) {
      if (!b.present) continue;
      hi = std::max(hi, b.value);
      lo = std::min(lo, b.value);
      if (std::isfinite(b.whisker)) hi = std::max(hi, b.whisker);
    }
  if (hi <= 0) hi = 1;
  // (1.15: room above the tallest bar for its value and the panel's note.)
  // Steps never fall below the straight line's count, so from 0 every bar looks the
  // same (89 against 93): that axis starts at a round number under the shortest bar.
  double base = 0;
  if (steps && std::isfinite(lo) && lo > 0) {
    const auto t = svg::ticks(0, hi - lo > 0 ? hi - lo : hi, 5);
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    base = std::max(0.0, std::floor((lo - step) / step) * step);
  }
  return {base, hi + 0.15 * (hi - base)};
}

// Row r's label under the panel and its bars, each with its value and whisker.
std::string rowBarsSvg(const BenchResult& result, const PanelBars& bars, const svg::Frame& f,
                       double base, const std::string& row, int r, bool slanted) {
  const int np = static_cast<int>(bars.size());
  const int nr = static_cast<int>(bars.front().size());
  const double group = f.width / nr, bw = group * 0.8 / np;
  std::string o;
  const double lx = f.left + group * (r + 0.5), ly = f.top + f.height + 16;
  if (slanted)
    o += fmt::format(
        "<text class=\"row-label\" x=\"{0}\" y=\"{1}\" text-anchor=\"end\" "
        "transform=\"rotate(-35 {0} {1})\">{2}</text>\n",
        num(lx), num(ly), svg::escape(row));
  else
    o += fmt::format(
        "<text class=\"row-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(lx),
        num(ly), svg::escape(row));
  for (int p = 0; p < np; ++p) {
    const Bar& b = bars[p][r];
    if (!b.present) continue;
    const double x = f.left + group * r + group * 0.1 + bw * p;
    const double v = std::max(base, b.value);
    o += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{} {}: "
        "{}</title></rect>\n",
        num(x), num(f.py(v)), num(std::max(1.0, bw - 2)), num(f.py(base) - f.py(v)), svg::series(p),
        svg::escape(result.planners[p].name), svg::escape(row), svg::tickLabel(b.value));
    // Every bar's value written over it: a 0 reads as 0, not as a planner that was not run.
    if (bw >= 9)
      o += fmt::format(
          "<text class=\"bar-value\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" "
          "font-size=\"{}\">{}</text>\n",
          num(x + (bw - 2) / 2),
          num(f.py(std::isfinite(b.whisker) ? std::max(v, b.whisker) : v) - 3), bw >= 22 ? 10 : 8,
          svg::num(b.value, b.value >= 100  ? 0
                            : b.value >= 10 ? 1
                                            : 2));
    if (std::isfinite(b.whisker) && b.whisker > b.value) {
      const double cx = x + (bw - 2) / 2;
      o += fmt::format(
          "<path d=\"M{0} {1} V{2} M{3} {2} H{4}\" stroke=\"#222\" stroke-width=\"1\"/>\n", num(cx),
          num(f.py(b.value)), num(f.py(b.whisker)), num(cx - 3), num(cx + 3));
    }
  }
  return o;
}

constexpr const char* kPanelTitles[3] = {"average steps", "average contact episodes",
                                         "planning time, median (ms)"};

// Panel m: its title, axes, note and every row's bars.
std::string benchPanel(const BenchResult& result, const std::vector<std::string>& rows,
                       const PanelBars& bars, int m, const BenchLayout& l, bool replayed) {
  const int nr = static_cast<int>(rows.size());
  const PanelAxis axis = panelAxis(bars, m == 0);
  const double base = axis.base, y_top = axis.top;
  const auto yt = svg::ticks(base, y_top);
  svg::Frame f{l.left + m * (l.panel_w + l.gap),
               l.top,
               l.panel_w,
               l.panel_h,
               0,
               static_cast<double>(nr),
               base,
               std::max(y_top, yt.back())};
  std::string o;
  o +=
      fmt::format("<text x=\"{}\" y=\"{}\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
                  num(f.left + f.width / 2), num(l.top - 10), kPanelTitles[m]);
  o += f.axes("", kPanelTitles[m], false);
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                   num(f.left + f.width / 2), num(f.top + f.height + 40 + l.label_room),
                   result.suite == "crowds" ? "scene" : "row (obstacles)");
  // Notes at the panel's top left, above the bars' usual reach.
  std::string note;
  if (base > 0) note = fmt::format("axis from {}", svg::tickLabel(base));
  if (m == 2 && replayed) note = "a planner that replays (the oracle): per search";
  if (!note.empty())
    o += fmt::format(
        "<text class=\"axis-note\" x=\"{}\" y=\"{}\" fill=\"#555\" font-size=\"11\">{}</text>\n",
        num(f.left + 4), num(f.top + 13), note);
  for (int r = 0; r < nr; ++r) o += rowBarsSvg(result, bars, f, base, rows[r], r, l.slanted);
  return o;
}

}  // namespace

std::string benchSvg(const BenchResult& result) {
  const std::vector<std::string> rows = rowLabels(result);
  const int np = static_cast<int>(result.planners.size()), nr = static_cast<int>(rows.size());
  const std::vector<PanelBars> bars = benchBars(result, rows);
  const BenchLayout l = benchLayout(rows);
  const double W = l.left + 3 * l.panel_w + 2 * l.gap + 30,
               H = l.top + l.panel_h + 70 + l.label_room;
  const std::string title =
      fmt::format("suite {}: {} runs per row, seed {}", result.suite, result.runs, result.seed);
  std::string o = svg::header(W, H, title);
  o += fmt::format("<text x=\"{}\" y=\"24\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                   num(l.left), svg::escape(title));
  // Planner legend along the top.
  double lx = l.left;
  for (int p = 0; p < np; ++p) {
    o += fmt::format(
        "<rect x=\"{}\" y=\"38\" width=\"16\" height=\"12\" fill=\"{}\"/><text x=\"{}\" "
        "y=\"49\">{}</text>\n",
        num(lx), svg::series(p), num(lx + 22), svg::escape(result.planners[p].name));
    lx += 40 + 7.5 * static_cast<double>(result.planners[p].name.size());
  }
  o += fmt::format(
      "<text x=\"{}\" y=\"49\" fill=\"#555\">whiskers: +1 sample std over the runs</text>\n",
      num(lx + 10));
  if (np == 0 || nr == 0) {
    o += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#666\">no results</text>\n", num(l.left),
                     num(l.top + 40));
    return o + svg::footer();
  }
  bool replayed = false;
  for (const auto& p : result.planners)
    for (const auto& r : p.rows) replayed = replayed || r.replays();
  for (int m = 0; m < 3; ++m) o += benchPanel(result, rows, bars[m], m, l, replayed);
  return o + svg::footer();
}

}  // namespace gaplan
