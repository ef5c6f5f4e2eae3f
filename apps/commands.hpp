#pragma once
// The subcommands of `gaplan`; each registers its flags and its action.

#include <CLI/CLI.hpp>
#include <functional>

namespace gaplan::cli {

using Action = std::function<int()>;

// Each adds a subcommand to `app` and returns what to run when it is chosen.
void addGen(CLI::App& app, Action& action);
void addRun(CLI::App& app, Action& action);
void addBench(CLI::App& app, Action& action);
void addMerge(CLI::App& app, Action& action);
void addReport(CLI::App& app, Action& action);
void addImportTracks(CLI::App& app, Action& action);
void addImportMap(CLI::App& app, Action& action);
void addPlanners(CLI::App& app, Action& action);
void addTrackerError(CLI::App& app, Action& action);

}  // namespace gaplan::cli
