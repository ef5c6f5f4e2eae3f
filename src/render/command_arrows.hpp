#pragma once
// Private to the render module: which steps of a run draw their commanded velocity,
// chosen once so that the run picture and the replay page draw the same arrows.

#include <vector>

#include "gaplan/render/recorder.hpp"
#include "gaplan/sim/scenario.hpp"

namespace gaplan::arrows {

// An arrow is the commanded velocity times this: where the robot would be one second on.
inline constexpr double kSeconds = 1.0;
// An arrow every this many steps at least, more when ten steps take less than kSeconds
// (so that arrows do not overlap along a straight drive).
inline constexpr int kEvery = 10;
// A command changes sharply from the step before when its speed changes by more than
// kSharpSpeed of the robot's top speed, or when, both speeds being at least kMoving of
// the top speed, its direction turns by more than kSharpTurn rad (30 degrees).
inline constexpr double kSharpSpeed = 0.25;
inline constexpr double kMoving = 0.1;
inline constexpr double kSharpTurn = 0.5235987755982988;

// The commanded velocity in the world frame (world/robot.hpp): a holonomic robot's
// velocity; a unicycle's forward speed along its chord over the step (the heading
// turned by half the step's turn).
Vec2 commandVelocity(const Scenario& s, const RecordedStep& st);

// The steps (ascending) whose command is drawn: every stride(s)-th step from 0, and
// each step whose command changed sharply from the step before.
std::vector<int> commandSteps(const Scenario& s, const Recording& rec);

// The steps between two regular arrows: kEvery, or the steps of kSeconds when more.
int stride(const Scenario& s);

}  // namespace gaplan::arrows
