#include "gaplan/planning/params.hpp"

#include <cmath>
#include <fmt/format.h>

namespace gaplan {

std::string readNumber(const Param& p, double lo, double hi, double& out) {
  const double* v = std::get_if<double>(&p.value);
  if (!v) return fmt::format("{}: must be a number", p.key);
  if (!std::isfinite(*v) || *v < lo || *v > hi)
    return fmt::format("{}: must be in [{}, {}]", p.key, lo, hi);
  out = *v;
  return {};
}

std::string readInt(const Param& p, int lo, int hi, int& out) {
  const double* v = std::get_if<double>(&p.value);
  if (!v || !std::isfinite(*v) || std::floor(*v) != *v)
    return fmt::format("{}: must be an integer", p.key);
  if (*v < lo || *v > hi) return fmt::format("{}: must be in [{}, {}]", p.key, lo, hi);
  out = static_cast<int>(*v);
  return {};
}

std::string readBool(const Param& p, bool& out) {
  const bool* v = std::get_if<bool>(&p.value);
  if (!v) return fmt::format("{}: must be true or false", p.key);
  out = *v;
  return {};
}

}  // namespace gaplan
