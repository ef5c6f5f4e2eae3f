#include "gaplan/io/bench_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace gaplan {

using json = nlohmann::ordered_json;

namespace {

json statJson(const Stat& s) { return {{"best", s.best}, {"worst", s.worst}, {"avg", s.avg}, {"std", s.std}}; }

json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

std::string benchToJson(const BenchResult& b, bool with_runs) {
  json j;
  j["suite"] = b.suite;
  j["runs"] = b.runs;
  j["seed"] = b.seed;
  json planners = json::object();
  for (const auto& p : b.planners) {
    json rows = json::array();
    for (const auto& r : p.rows) {
      const Timing t = r.planMs();
      json row = {{"label", r.label},
                  {"obstacles", r.obstacles},
                  {"density", r.density},
                  {"count", r.runs.size()},
                  {"reached", r.reached()},
                  {"steps", statJson(r.steps())},
                  {"collisions", statJson(r.collisions())},
                  {"path_length", statJson(r.pathLength())},
                  {"plan_ms", {{"median", t.median}, {"p99", t.p99}}}};
      json conv = json::array();
      for (const auto& g : r.convergence()) conv.push_back({g.min, g.mean});
      row["convergence"] = conv;
      if (with_runs) {
        json runs = json::array();
        for (const auto& rr : r.runs) {
          json c = json::array();
          for (const auto& g : rr.convergence) c.push_back({g.min, g.mean});
          runs.push_back({{"run", rr.run},
                          {"reached", rr.reached},
                          {"steps", rr.steps},
                          {"collisions", rr.collisions},
                          {"collision_steps", rr.collision_steps},
                          {"path_length", rr.path_length},
                          {"min_clearance", finiteOrNull(rr.min_clearance)},
                          {"convergence", c},
                          {"plan_ms", rr.plan_ms}});
        }
        row["per_run"] = runs;
      }
      rows.push_back(row);
    }
    planners[p.name] = {{"rows", rows}};
  }
  j["planners"] = planners;
  return j.dump();
}

LoadedBench benchFromJson(std::string_view text, std::string_view name) {
  LoadedBench out;
  try {
    const json j = json::parse(text.begin(), text.end());
    BenchResult& b = out.bench;
    b.suite = j.at("suite").get<std::string>();
    b.runs = j.at("runs").get<int>();
    b.seed = j.at("seed").get<std::uint64_t>();
    for (const auto& [pname, pj] : j.at("planners").items()) {
      PlannerResult p;
      p.name = pname;
      for (const auto& rj : pj.at("rows")) {
        RowResult r;
        r.label = rj.at("label").get<std::string>();
        r.obstacles = rj.at("obstacles").get<int>();
        r.density = rj.at("density").get<double>();
        if (!rj.contains("per_run")) throw std::runtime_error("rows have no per_run records (written without them?)");
        for (const auto& x : rj.at("per_run")) {
          RunRecord rr;
          rr.run = x.at("run").get<int>();
          rr.reached = x.at("reached").get<bool>();
          rr.steps = x.at("steps").get<int>();
          rr.collisions = x.at("collisions").get<int>();
          rr.collision_steps = x.at("collision_steps").get<int>();
          rr.path_length = x.at("path_length").get<double>();
          rr.min_clearance = x.at("min_clearance").is_null() ? std::numeric_limits<double>::infinity()
                                                             : x.at("min_clearance").get<double>();
          for (const auto& g : x.at("convergence")) rr.convergence.push_back({g.at(0).get<double>(), g.at(1).get<double>()});
          rr.plan_ms = x.at("plan_ms").get<std::vector<double>>();
          r.runs.push_back(std::move(rr));
        }
        p.rows.push_back(std::move(r));
      }
      b.planners.push_back(std::move(p));
    }
  } catch (const std::exception& e) {
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    out.error = fmt::format("{}: not a gaplan bench result: {}", name, what);
  }
  return out;
}

std::string mergeBench(const std::vector<BenchResult>& parts, BenchResult& out) {
  if (parts.empty()) return "nothing to merge";
  out = parts.front();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const BenchResult& b = parts[k];
    if (b.suite != out.suite || b.seed != out.seed || b.runs != out.runs)
      return fmt::format("part {} is another sweep (suite {}, seed {}, runs {}; expected {}, {}, {})", k + 1,
                         b.suite, b.seed, b.runs, out.suite, out.seed, out.runs);
    if (b.planners.size() != out.planners.size()) return fmt::format("part {} has other planners", k + 1);
    for (std::size_t p = 0; p < b.planners.size(); ++p) {
      auto& dst = out.planners[p];
      const auto& src = b.planners[p];
      if (src.name != dst.name || src.rows.size() != dst.rows.size())
        return fmt::format("part {} has other planners or rows", k + 1);
      for (std::size_t r = 0; r < src.rows.size(); ++r) {
        if (src.rows[r].label != dst.rows[r].label) return fmt::format("part {} has other rows", k + 1);
        dst.rows[r].runs.insert(dst.rows[r].runs.end(), src.rows[r].runs.begin(), src.rows[r].runs.end());
      }
    }
  }
  for (auto& p : out.planners) {
    for (auto& r : p.rows) {
      std::sort(r.runs.begin(), r.runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
      for (std::size_t i = 1; i < r.runs.size(); ++i)
        if (r.runs[i].run == r.runs[i - 1].run)
          return fmt::format("run {} of planner {} row {} is in two parts", r.runs[i].run, p.name, r.label);
    }
  }
  return {};
}

}  // namespace gaplan
