#include "gaplan/render/tables.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <algorithm>

#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

std::string statText(const Stat& s, int prec) {
  return fmt::format("{:>7.{}f} {:>7.{}f} {:>7.2f} {:>7.2f}", s.best, prec, s.worst, prec, s.avg,
                     s.std);
}

}  // namespace

std::string benchTableText(const BenchResult& b) {
  std::string out = fmt::format(
      "suite {}  seed {}  runs {}  (contact episodes per run: a contact with one obstacle, however "
      "many steps "
      "it lasts, is one; steps of a run that misses the goal count as max_steps)\n",
      b.suite, b.seed, b.runs);
  // table1's rows are densities; a crowd row is a recorded scene (its windows hold
  // different numbers of pedestrians, so it has no one count or density to show).
  const bool scenes = b.suite == "crowds";
  const std::string head = fmt::format(
      "{:<14} {:>7} | {:>7} {:>7} {:>7} {:>7} | {:>7} {:>7} {:>7} {:>7} | {:>7} | {:>8} {:>8}",
      scenes ? "scene" : "row", scenes ? "" : "density", "best", "worst", "avg", "std", "best",
      "worst", "avg", "std", "reached", "ms med", "ms p99");
  auto block = [&](const std::string& title) {
    out += fmt::format("\n{}\n{:<22} | {:^31} | {:^31} |\n{}\n", title, "", "steps",
                       "contact episodes", head);
  };
  if (b.suite == "table1") {
    block("paper (Koryakovskiy et al., Table 1)");
    for (const auto& r : kPaperTable1)
      out += fmt::format("{:<14} {:>7.2f} | {} | {} | {:>7} | {:>8} {:>8}\n", r.obstacles,
                         table1Density(r.obstacles), statText(r.steps, 0),
                         statText(r.collisions, 0), "-", "-", "-");
  }
  // Static suites: the reference every planner's steps are measured by.
  if (!b.planners.empty()) {
    const auto& rows = b.planners.front().rows;
    if (std::any_of(rows.begin(), rows.end(), [](const RowResult& r) { return r.hasShortest(); })) {
      block("shortest collision-free path (the robot's disc on a fine grid, no moving obstacles)");
      for (const auto& r : rows)
        out += fmt::format("{:<14} {:>7.2f} | {} | {:^31} | {:>7} | {:>8} {:>8}\n", r.label,
                           r.density, statText(r.shortestSteps(), 1), "-", "-", "-", "-");
    }
  }
  for (const auto& p : b.planners) {
    const bool replays =
        std::any_of(p.rows.begin(), p.rows.end(), [](const RowResult& r) { return r.replays(); });
    block("planner " + p.name + (p.name == "oracle" ? " (knows the future; slow by design)" : "") +
          (replays ? "\n  ms: per search it made (it searches once, then replays the plan; median "
                     "and p99 "
                     "of every cycle would count the replays)"
                   : ""));
    for (const auto& r : p.rows) {
      if (r.replays()) {
        const std::string second =
            scenes ? std::string(7, ' ') : fmt::format("{:>7.2f}", r.density);
        out += fmt::format("{:<14} {} | {} | {} | {:>3}/{:<3} | {:>8.3f} {:>8}\n", r.label, second,
                           statText(r.steps(), 0), statText(r.collisions(), 0), r.reached(),
                           r.runs.size(), r.msPerSearch(), "replayed");
        continue;
      }
      const Timing t = r.planMs();
      const std::string second = scenes ? std::string(7, ' ') : fmt::format("{:>7.2f}", r.density);
      out += fmt::format("{:<14} {} | {} | {} | {:>3}/{:<3} | {:>8.3f} {:>8.3f}\n", r.label, second,
                         statText(r.steps(), 0), statText(r.collisions(), 0), r.reached(),
                         r.runs.size(), t.median, t.p99);
    }
  }
  return out;
}

std::string convergenceText(const BenchResult& b) {
  std::string out;
  for (const auto& p : b.planners) {
    for (const auto& r : p.rows) {
      const auto c = r.convergence();
      if (c.empty()) continue;
      out += fmt::format(
          "\nconvergence {} row {} (generation: min mean, averaged over cycles and runs)\n", p.name,
          r.label);
      for (std::size_t g = 0; g < c.size(); ++g)
        out += fmt::format("{:>3} {:>12.3f} {:>12.3f}\n", g, c[g].min, c[g].mean);
    }
  }
  return out;
}

}  // namespace gaplan
