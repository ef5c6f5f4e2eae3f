#include "gaplan/ga/ga_params.hpp"

#include <cmath>

namespace gaplan {

std::string GaParams::validate() const {
  if (auto m = map.validate(); !m.empty()) return m;
  if (population < 4 || population > 1000) return "population: must be in [4, 1000]";
  if (generations < 0 || generations > 10000) return "generations: must be in [0, 10000]";
  if (elite < 1 || elite > population) return "elite: must be in [1, population]";
  if (max_iter < 1 || max_iter > 10000) return "max_iter: must be in [1, 10000]";
  if (taboo < 0 || taboo > 10000) return "taboo: must be in [0, 10000]";
  if (mutation_radius < 1 || mutation_radius > 1001) return "mutation_radius: must be in [1, 1001]";
  if (!(goal_bias >= 0 && goal_bias <= 1)) return "goal_bias: must be in [0, 1]";
  if (!(control_spread >= 0 && control_spread <= 1)) return "control_spread: must be in [0, 1]";
  if (max_wait < 0 || max_wait > 20) return "max_wait: must be in [0, 20]";
  if (warm_start_paths < 0 || warm_start_paths > 10) return "warm_start_paths: must be in [0, 10]";
  if (smooth_lookahead < 0 || smooth_lookahead > 1000) return "smooth_lookahead: must be in [0, 1000]";
  if (!(wait_mutation >= 0 && wait_mutation <= 1)) return "wait_mutation: must be in [0, 1]";
  return {};
}

}  // namespace gaplan

namespace gaplan {

GaParams GaParams::paper() {
  GaParams p;
  p.map.fitness = Fitness::kPaper;
  p.map.gauss_height = 2.0;
  p.map.gauss_sigma = 1.0;
  p.map.gauss_lookahead = 4.0;
  p.map.inflation = 0.5;
  p.max_wait = 0;
  p.warm_start = false;
  p.smooth_lookahead = 0;
  p.safety_filter = false;
  return p;
}

std::string applyGaParams(const ParamSet& set, GaParams& p) {
  for (const auto& q : set) {
    const std::string& k = q.key;
    std::string e;
    auto& m = p.map;
    if (k == "population") e = readInt(q, 4, 1000, p.population);
    else if (k == "generations") e = readInt(q, 0, 10000, p.generations);
    else if (k == "elite") e = readInt(q, 1, 1000, p.elite);
    else if (k == "max_iter") e = readInt(q, 1, 10000, p.max_iter);
    else if (k == "taboo") e = readInt(q, 0, 10000, p.taboo);
    else if (k == "mutation_radius") e = readInt(q, 1, 1001, p.mutation_radius);
    else if (k == "goal_bias") e = readNumber(q, 0, 1, p.goal_bias);
    else if (k == "control_spread") e = readNumber(q, 0, 1, p.control_spread);
    else if (k == "warm_start") e = readBool(q, p.warm_start);
    else if (k == "max_wait") e = readInt(q, 0, 20, p.max_wait);
    else if (k == "warm_start_paths") e = readInt(q, 0, 10, p.warm_start_paths);
    else if (k == "safety_filter") e = readBool(q, p.safety_filter);
    else if (k == "safety_margin") e = readNumber(q, 0, 10, p.safety_margin);
    else if (k == "smooth_lookahead") e = readInt(q, 0, 1000, p.smooth_lookahead);
    else if (k == "wait_mutation") e = readNumber(q, 0, 1, p.wait_mutation);
    else if (k == "size") e = readInt(q, 0, 1001, m.size);
    else if (k == "resolution") e = readNumber(q, 0, 1e9, m.resolution);
    else if (k == "obstacle_cost") e = readNumber(q, 1e-9, 1e12, m.obstacle_cost);
    else if (k == "inflation") e = readNumber(q, 0, 1e6, m.inflation);
    else if (k == "gauss_height") e = readNumber(q, 0, 1e12, m.gauss_height);
    else if (k == "gauss_sigma") e = readNumber(q, 1e-6, 1e6, m.gauss_sigma);
    else if (k == "gauss_lookahead") e = readNumber(q, 0, 1e6, m.gauss_lookahead);
    else if (k == "step_cost") e = readNumber(q, 0, 1e12, m.step_cost);
    else if (k == "path_weight") e = readNumber(q, 0, 1e12, m.path_weight);
    else if (k == "border_weight") e = readNumber(q, 0, 1e12, m.border_weight);
    else if (k == "prediction_growth") e = readNumber(q, 0, 1e6, m.prediction_growth);
    else if (k == "layers") e = readInt(q, 0, 256, m.layers);
    else if (k == "beyond_horizon") e = readBool(q, m.beyond_horizon);
    else if (k == "fitness") {
      const auto* s = std::get_if<std::string>(&q.value);
      if (s && *s == "paper") m.fitness = Fitness::kPaper;
      else if (s && *s == "spacetime") m.fitness = Fitness::kSpaceTime;
      else e = "fitness: must be \"paper\" or \"spacetime\"";
    } else {
      e = k + ": unknown parameter of planner ga";
    }
    if (!e.empty()) return e;
  }
  return p.validate();
}

}  // namespace gaplan
