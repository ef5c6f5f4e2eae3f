// gaplan planners: what planners there are and their declared parameters.

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/registry/registry.hpp"

namespace gaplan::cli {

void addPlanners(CLI::App& app, Action& action) {
  struct Opts {
    std::string name;
    bool markdown = false;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand(
      "planners", "List the planners, or one planner's parameters (key, default, range)");
  sub->add_option("name", o->name, "A planner: print its parameters");
  sub->add_flag("--markdown", o->markdown,
                "Every planner's parameter table in Markdown (as in docs/api.md)");
  sub->callback([o, &action] {
    action = [o] {
      if (o->markdown) {
        fmt::print("{}", paramTablesMarkdown());
        return 0;
      }
      if (o->name.empty()) {
        for (const auto& e : plannerEntries()) fmt::print("{:<10} {}\n", e.name, e.description);
        return 0;
      }
      const PlannerEntry* e = findPlanner(o->name);
      if (!e)
        throw InputError(fmt::format("planners {}: unknown planner (known: {})", o->name,
                                     fmt::join(plannerNames(), ", ")));
      fmt::print("{}: {}\n", e->name, e->description);
      const auto rows = e->params();
      if (rows.empty()) fmt::print("no parameters\n");
      for (const auto& r : rows)
        fmt::print("  {:<18} {:<10} {:<26} {}{}{}\n", r.info.key, valueText(r.default_value),
                   rangeText(r.info), r.info.unit, r.info.unit.empty() ? "" : "; ", r.info.doc);
      return 0;
    };
  });
}

}  // namespace gaplan::cli
