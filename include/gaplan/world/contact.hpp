#pragma once
// The swept contact test between the robot and one obstacle over one step: both
// move linearly between the obstacle's breakpoints (wall bounces, track points),
// and each piece is tested in closed form (geometry/sweep.hpp). The simulator counts
// contacts with it and the oracle plans with it, so both judge a move the same way.

#include <limits>
#include <span>
#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/world/obstacle.hpp"
#include "gaplan/world/world.hpp"

namespace gaplan {

struct StepContact {
  bool exists = false;  // the obstacle exists during part of the step
  bool any = false;     // the discs overlap somewhere in the step
  int episodes = 0;     // contacts that begin in the step
  bool at_end = false;  // still in contact at the step's end
  double min_gap = std::numeric_limits<double>::infinity();  // smallest edge gap (< 0: overlap)
};

// The robot goes from `from` (at time t) to `to` (at t + dt); discs touch within
// `reach` (the sum of the radii, plus any margin). `in_contact_before`: the pair was
// in contact at t, so a contact that starts at the step's first instant continues an
// episode. `breaks` is scratch (no allocation once it has grown). With `gaps` false
// the smallest gap is not computed (the oracle needs only contacts).
StepContact stepContact(const Obstacle& o, const World& w, Vec2 from, Vec2 to, double t, double dt,
                        double reach, bool in_contact_before, std::vector<double>& breaks,
                        bool gaps = true);

// The same for a robot that follows a polyline: `points` at equal times from t to
// t + dt (two points: the move above, bit for bit), each piece at constant speed, the
// robot within `inflate` of it (a unicycle's arc cut into chords, world/robot.hpp).
// Contacts are judged with reach + inflate, so none is missed (one within `inflate`
// of touching counts), and min_gap is a lower bound within `inflate` of the exact one.
StepContact stepContact(const Obstacle& o, const World& w, std::span<const Vec2> points,
                        double inflate, double t, double dt, double reach, bool in_contact_before,
                        std::vector<double>& breaks, bool gaps = true);

}  // namespace gaplan
