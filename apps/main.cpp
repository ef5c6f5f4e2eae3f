// gaplan: a local path planner among moving obstacles (the paper's GA and baselines).

#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/gaplan.hpp"

namespace {

// One bad input, one line: the message's control characters are escaped, since
// it quotes keys, names and paths as given.
void errorLine(std::string_view message) {
  std::fprintf(stderr, "error: %s\n", gaplan::cli::escapeControl(message).c_str());
}

}  // namespace

// Building the command line reads no input and throws only std::bad_alloc, which
// std::terminate reports; every error of an input is caught below.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  CLI::App app{
      fmt::format("gaplan {}: plans a robot's path among moving obstacles with the genetic "
                  "algorithm of Koryakovskiy, Nguyen and Lee, and compares it with baselines.",
                  gaplan::version())};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(gaplan::version()));
  // Every subcommand's help shows each option's default (the value before parsing).
  app.option_defaults()->always_capture_default();
  gaplan::cli::Action action;
  gaplan::cli::addGen(app, action);
  gaplan::cli::addRun(app, action);
  gaplan::cli::addBench(app, action);
  gaplan::cli::addMerge(app, action);
  gaplan::cli::addReport(app, action);
  gaplan::cli::addImportTracks(app, action);
  gaplan::cli::addImportMap(app, action);
  gaplan::cli::addPlanners(app, action);
  gaplan::cli::addTrackerError(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    errorLine(e.what());
    return 2;
  }
  try {
    return action ? action() : 2;
  } catch (const gaplan::cli::InputError& e) {
    errorLine(e.message);
    return 2;
  } catch (const std::bad_alloc&) {
    std::fputs("error: out of memory\n", stderr);  // a command without an input file
    return 2;
  } catch (const std::exception& e) {
    errorLine(std::string("internal: ") + e.what());
    return 3;
  }
}
