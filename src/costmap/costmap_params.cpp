#include "gaplan/costmap/costmap_params.hpp"

#include <cmath>

namespace gaplan {
namespace {
bool finiteAtLeast(double v, double lo) { return std::isfinite(v) && v >= lo; }
}  // namespace

std::string CostMapParams::validate() const {
  if (size != 0 && (size < 5 || size > 1001 || size % 2 == 0))
    return "size: must be 0 (auto) or an odd number in [5, 1001]";
  if (!finiteAtLeast(resolution, 0.0)) return "resolution: must be >= 0 (0 = one robot step)";
  if (!(std::isfinite(obstacle_cost) && obstacle_cost > 0)) return "obstacle_cost: must be > 0";
  if (!finiteAtLeast(inflation, 0.0)) return "inflation: must be >= 0";
  if (!finiteAtLeast(gauss_height, 0.0)) return "gauss_height: must be >= 0";
  if (!(std::isfinite(gauss_sigma) && gauss_sigma > 0)) return "gauss_sigma: must be > 0";
  if (!finiteAtLeast(gauss_lookahead, 0.0)) return "gauss_lookahead: must be >= 0";
  if (!finiteAtLeast(step_cost, 0.0)) return "step_cost: must be >= 0";
  if (!finiteAtLeast(path_weight, 0.0)) return "path_weight: must be >= 0";
  if (!finiteAtLeast(border_weight, 0.0)) return "border_weight: must be >= 0";
  if (!finiteAtLeast(prediction_growth, 0.0)) return "prediction_growth: must be >= 0";
  if (layers < 0 || layers > 256) return "layers: must be in [0, 256]";
  return {};
}

}  // namespace gaplan
