// libFuzzer target: a whole short run. Parse, then simulate with every planner the
// file may name, with caps that keep one input fast (steps, map size, GA effort).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/sim/scenario.hpp"
#include "gaplan/sim/simulator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  gaplan::LoadedScenario loaded = gaplan::parseScenario(text, "fuzz.json");
  if (!loaded.scenario) return 0;
  gaplan::Scenario& s = *loaded.scenario;
  s.max_steps = std::min(s.max_steps, 30);
  s.robot.sensor_range = std::min(s.robot.sensor_range, 25.0 * s.step());
  if (s.planner.name.rfind("ga", 0) == 0) {
    s.planner.params.push_back({"population", 12.0});
    s.planner.params.push_back({"generations", 4.0});
    s.planner.params.push_back({"max_iter", 5.0});
    s.planner.params.push_back({"elite", 4.0});
  }
  gaplan::MadePlanner made = gaplan::makePlanner(s.planner.name, s.planner.params, s);
  if (!made.planner) return 0;
  const double step = s.step();
  gaplan::RunOptions opts;
  opts.on_step = [&](const gaplan::StepRecord& r) {
    if (!(gaplan::distance(r.robot, r.next) <= step * (1 + 1e-9))) std::abort();
    if (!s.world.bounds.contains(r.next)) std::abort();
  };
  const gaplan::RunResult r = gaplan::simulate(s, *made.planner, opts);
  if (r.steps < 0 || r.steps > s.max_steps || r.collisions < 0 || !std::isfinite(r.path_length))
    std::abort();
  return 0;
}
