#include "gaplan/world/world.hpp"

#include <algorithm>

namespace gaplan {

Vec2 Bounds::clamp(Vec2 p) const {
  return {std::clamp(p.x, min.x, max.x), std::clamp(p.y, min.y, max.y)};
}

}  // namespace gaplan
