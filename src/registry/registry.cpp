#include "gaplan/registry/registry.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gaplan/baselines/astar.hpp"
#include "gaplan/baselines/dwa.hpp"
#include "gaplan/baselines/oracle.hpp"
#include "gaplan/baselines/straight.hpp"
#include "gaplan/baselines/vo.hpp"
#include "gaplan/ga/ga_planner.hpp"

namespace gaplan {
namespace {

std::vector<ParamRow> none() { return {}; }

// A planner without parameters refuses any.
template <class T>
MadePlanner makePlain(const ParamSet& params, std::string_view name) {
  MadePlanner m;
  if (!params.empty())
    m.error = detail::unknownKey(params.front(), name, {});
  else
    m.planner = std::make_unique<T>();
  return m;
}

MadePlanner makeGa(const ParamSet& params, const PlannerContext& c, GaParams p,
                   std::string_view name) {
  MadePlanner m;
  m.error = applyGaParams(params, p, name);
  if (m.error.empty()) m.planner = std::make_unique<GaPlanner>(p, c.seed);
  return m;
}

// Planners whose constructor takes only their parameters.
template <class T, class P>
MadePlanner makeWith(const ParamSet& params, std::string (*apply)(const ParamSet&, P&)) {
  MadePlanner m;
  P p;
  m.error = apply(params, p);
  if (m.error.empty()) m.planner = std::make_unique<T>(p);
  return m;
}

// A planner whose plan is a straight run of at most `points` points and that keeps
// nothing else worth counting.
Need pathOnly(double points) {
  Need n;
  n.path_points = points;
  n.bytes = points * sizeof(Vec2);
  n.what = "its plan";
  return n;
}

template <class P>
P applied(const ParamSet& params, P p, std::string (*apply)(const ParamSet&, P&)) {
  apply(params, p);  // make() has reported any error
  return p;
}

Need gaEstimate(const ParamSet& ps, const ProblemShape& s, GaParams p, std::string_view name) {
  applyGaParams(ps, p, name);
  return gaNeed(p, s);
}

// clang-format off
const PlannerEntry kEntries[] = {
  {"ga", "the paper's GA with a space-time fitness, waiting, warm start, smoothing and a safety filter", false,
   [] { return paramRows(gaParamTable(), GaParams{}); },
   [](const ParamSet& ps, const PlannerContext& c) { return makeGa(ps, c, GaParams{}, "ga"); },
   [](const ParamSet& ps, const ProblemShape& s) { return gaEstimate(ps, s, GaParams{}, "ga"); }},
  {"ga-paper", "the paper's GA as closely as it can be read: one snapshot map with directed Gaussians", false,
   [] { return paramRows(gaParamTable(), GaParams::paper()); },
   [](const ParamSet& ps, const PlannerContext& c) { return makeGa(ps, c, GaParams::paper(), "ga-paper"); },
   [](const ParamSet& ps, const ProblemShape& s) { return gaEstimate(ps, s, GaParams::paper(), "ga-paper"); }},
  {"straight", "drives at the goal and ignores obstacles (the floor)", false, none,
   [](const ParamSet& ps, const PlannerContext&) { return makePlain<StraightPlanner>(ps, "straight"); },
   // One point a step over at most the sensor range.
   [](const ParamSet&, const ProblemShape& s) { return pathOnly(std::ceil(s.sensor_range / s.step()) + 2); }},
  {"astar", "A* over the GA's local map (snapshot)", false, none,
   [](const ParamSet& ps, const PlannerContext&) { return makePlain<AstarPlanner>(ps, "astar"); },
   [](const ParamSet&, const ProblemShape& s) { return astarNeed(AstarPlanner::defaultMap(), s); }},
  {"dwa", "dynamic window approach for a point robot", false,
   [] { return paramRows(dwaParamTable(), DwaParams{}); },
   [](const ParamSet& ps, const PlannerContext&) { return makeWith<DwaPlanner, DwaParams>(ps, applyDwaParams); },
   [](const ParamSet& ps, const ProblemShape& s) { return dwaNeed(applied(ps, DwaParams{}, applyDwaParams), s); }},
  {"vo", "velocity obstacles for moving discs (non-reciprocal)", false,
   [] { return paramRows(voParamTable(), VoParams{}); },
   [](const ParamSet& ps, const PlannerContext&) { return makeWith<VoPlanner, VoParams>(ps, applyVoParams); },
   [](const ParamSet& ps, const ProblemShape&) {
     return pathOnly(applied(ps, VoParams{}, applyVoParams).path_steps + 1.0);
   }},
  {"oracle", "space-time A* that knows every obstacle's future (a unicycle's over the commands it can drive): the limit, slow by design", true,
   [] { return paramRows(oracleParamTable(), OracleParams{}); },
   [](const ParamSet& ps, const PlannerContext& c) {
     MadePlanner m;
     OracleParams p;
     m.error = applyOracleParams(ps, p);
     if (m.error.empty() && !c.truth) m.error = "planner oracle needs the scenario's truth (it knows the future)";
     if (m.error.empty()) m.planner = std::make_unique<OraclePlanner>(*c.truth, p);
     return m;
   },
   [](const ParamSet& ps, const ProblemShape& s) { return oracleNeed(applied(ps, OracleParams{}, applyOracleParams), s); }},
};
// clang-format on

}  // namespace

std::span<const PlannerEntry> plannerEntries() { return kEntries; }

const PlannerEntry* findPlanner(std::string_view name) {
  for (const auto& e : kEntries)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& e : kEntries) names.emplace_back(e.name);
  return names;
}

Need plannerNeed(std::string_view name, const ParamSet& params, const ProblemShape& shape) {
  const PlannerEntry* e = findPlanner(name);
  if (!e) return {};
  Need n = e->estimate(params, shape);
  n.what = fmt::format("planner {}: {}", name, n.what);
  return n;
}

MadePlanner makePlanner(std::string_view name, const ParamSet& params,
                        const PlannerContext& context) {
  if (const PlannerEntry* e = findPlanner(name)) return e->make(params, context);
  MadePlanner m;
  m.error =
      fmt::format("unknown planner \"{}\" (known: {})", name, fmt::join(plannerNames(), ", "));
  return m;
}

std::string paramTablesMarkdown() {
  std::string out;
  for (const auto& e : kEntries) {
    const auto rows = e.params();
    if (rows.empty()) continue;
    out += fmt::format(
        "| `{}` | default | range | unit | meaning, effect on run time |\n|---|---|---|---|---|\n",
        e.name);
    for (const auto& r : rows)
      out += fmt::format("| `{}` | {} | {} | {} | {} |\n", r.info.key, valueText(r.default_value),
                         rangeText(r.info), r.info.unit, r.info.doc);
    out += "\n";
  }
  return out;
}

}  // namespace gaplan
