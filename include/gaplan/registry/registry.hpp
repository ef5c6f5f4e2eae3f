#pragma once
// The planner registry: every planner's name, description, declared parameters
// and factory, in one table. The simulator knows only the Planner interface; adding
// a planner touches its own files and one line of registry.cpp.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/params.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/world/truth.hpp"

namespace gaplan {

// What a factory may use beyond the parameters.
struct PlannerContext {
  std::uint64_t seed = 1;
  // The scenario's truth, for planners that know the future (copied by them; its
  // obstacles must outlive the planner). nullptr: not available.
  const WorldTruth* truth = nullptr;
};

// One declared parameter with its default, for listings and docs.
struct ParamRow {
  ParamInfo info;
  ParamValue default_value;
};

struct MadePlanner {
  std::unique_ptr<Planner> planner;
  std::string error;  // "" on success, else "ORIGIN: what is wrong" or an unknown name
};

struct PlannerEntry {
  std::string_view name;
  std::string_view description;  // one line
  bool knows_future = false;     // needs PlannerContext::truth
  std::vector<ParamRow> (*params)();
  MadePlanner (*make)(const ParamSet& params, const PlannerContext& context);
  // What the planner will hold at most on a problem of this shape, with these
  // parameters (already accepted by make), before it allocates any of it.
  Need (*estimate)(const ParamSet& params, const ProblemShape& shape);
};

// Every planner, in the order tables show them.
std::span<const PlannerEntry> plannerEntries();
// nullptr when no planner has that name.
const PlannerEntry* findPlanner(std::string_view name);
std::vector<std::string> plannerNames();

// The estimate of a planner by name (its `what` starts "planner NAME: "); a name not
// in the registry needs nothing.
Need plannerNeed(std::string_view name, const ParamSet& params, const ProblemShape& shape);

// Makes a planner by name; unknown names and bad parameters come back as errors.
MadePlanner makePlanner(std::string_view name, const ParamSet& params,
                        const PlannerContext& context);

// Rows of a parameter table with the defaults of `defaults`.
template <class P>
std::vector<ParamRow> paramRows(const ParamTable<P>& table, const P& defaults) {
  std::vector<ParamRow> rows;
  for (const auto& d : table) rows.push_back({d.info, d.get(defaults)});
  return rows;
}

// The parameter tables of docs/api.md, in Markdown: one table per planner that has
// parameters (a test checks the docs hold exactly this).
std::string paramTablesMarkdown();

}  // namespace gaplan
