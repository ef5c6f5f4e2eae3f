#pragma once
// Planner parameters as named values, the way a scenario file or a command line
// gives them. Each planner applies a ParamSet to its own ...Params struct.

#include <string>
#include <variant>
#include <vector>

namespace gaplan {

using ParamValue = std::variant<double, bool, std::string>;

struct Param {
  std::string key;
  ParamValue value;
};

using ParamSet = std::vector<Param>;

// Helpers for planners' apply functions: each returns an error text or "".
std::string readNumber(const Param& p, double lo, double hi, double& out);
std::string readInt(const Param& p, int lo, int hi, int& out);
std::string readBool(const Param& p, bool& out);

}  // namespace gaplan
