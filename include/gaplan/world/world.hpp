#pragma once
// The world: a rectangle whose walls either reflect obstacles or let them go.

#include "gaplan/geometry/vec2.hpp"

namespace gaplan {

enum class Walls { kBounce, kOpen };

struct Bounds {
  Vec2 min{0.0, 0.0};
  Vec2 max{100.0, 100.0};

  bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  Vec2 clamp(Vec2 p) const;
  Vec2 size() const { return max - min; }
};

struct World {
  Bounds bounds;
  Walls walls = Walls::kBounce;
};

}  // namespace gaplan
