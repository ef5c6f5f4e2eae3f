// gaplan gen: prints a scenario of a suite.

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan::cli {

void addGen(CLI::App& app, Action& action) {
  struct Opts {
    std::string suite = "table1";
    int obstacles = 80;
    std::uint64_t seed = 1;
    int run = 0;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("gen", "Print the scenario that one run of a suite uses");
  sub->add_option("--suite", o->suite, "Suite name (table1)")->check(CLI::IsMember({"table1"}));
  sub->add_option("--obstacles", o->obstacles, "Number of obstacles (20, 80, 200 are the paper's rows)")
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--seed", o->seed, "Suite seed");
  sub->add_option("--run", o->run, "Run index within the row")->check(CLI::Range(0, 100000000));
  sub->callback([o, &action] {
    action = [o] {
      const Scenario s = table1Scenario(o->obstacles, o->seed, o->run);
      fmt::print("{}\n", scenarioToJson(s));
      return 0;
    };
  });
}

}  // namespace gaplan::cli
